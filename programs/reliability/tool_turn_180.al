{ Half a turn of the tool about its own axis (the tool's z axis), in joint space and
  linearly (the orientation turns by exactly pi, where the axis of the smallest rotation is
  ambiguous), and back; the position stays where it is. }
frame start, turned;
start <- barm;
turned <- frame(rot(zhat wrt barm, 180*deg) * orient(barm), pos(barm));
print("turn", angle(orient(inv(start) * turned)));
move barm to turned linearly;
print("linearly:", |pos(barm) - pos(start)| < 1e-6*m, angle(orient(inv(turned) * barm)) < 1e-6*rad);
move barm to start linearly with duration = 2*seconds;
print("back:", angle(orient(inv(start) * barm)) < 1e-6*rad);
move barm to turned;
print("joint space:", |pos(barm) - pos(start)| < 1e-6*m, angle(orient(inv(turned) * barm)) < 1e-6*rad);
move barm to start * trans(rot(zhat, 180*deg), nilvect);
print("by a trans:", angle(orient(inv(turned) * barm)) < 1e-6*rad);
move barm to start;
print("back:", angle(orient(inv(start) * barm)) < 1e-6*rad);
