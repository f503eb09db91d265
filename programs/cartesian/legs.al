{ A pick-and-place with departure and approach legs: one time law along the whole path, so each
  leg is only as slow as its own needs (the lift and the set-down are short, the travel fast),
  and the move takes about as long as the three moves one after another, which stop at the
  lift-off and set-down points (the move's corners are rounded on the travel side, which is
  longer than the two straight corners, and the tool does not stop). }
frame pick, place;
time scalar t0;
pick <- frame(rot(xhat, 180*deg), vector(50, -20, 30)*cm);
place <- frame(rot(zhat, 90*deg) * rot(xhat, 180*deg), vector(50, 20, 30)*cm);
move barm to pick;
t0 <- now;
move barm to place linearly with departure = 5*cm*zhat with approach = 5*cm*zhat;
print("one move:", now - t0);
move barm to pick;
t0 <- now;
move barm to pick + 5*cm*zhat linearly;
move barm to place + 5*cm*zhat linearly;
move barm to place linearly;
print("three moves:", now - t0);
