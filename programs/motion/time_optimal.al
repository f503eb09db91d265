{ `with profile = time_optimal` [ext] in joint space: the joint path is straight lines between
  the path points with blended corners (a fifth of the shorter neighbouring segment, in joint
  space), and the time law along it is the time-optimal one under every joint's velocity and
  acceleration limit. One segment is the synchronised trapezoid; through via points the arm
  does not stop; a duration runs it slower. }
move barm to joints(0*deg, 0*deg, 0*deg, 0*deg, 0*deg, 0*deg);
move barm to joints(30*deg, 60*deg, -50*deg, 0*deg, 30*deg, 10*deg) with profile = time_optimal;
move barm to joints(0*deg, 0*deg, 0*deg, 0*deg, 0*deg, 0*deg) with profile = trapezoid;
move barm to joints(30*deg, 60*deg, -50*deg, 0*deg, 30*deg, 10*deg)
  via joints(10*deg, 30*deg, 20*deg, 40*deg, 10*deg, 0*deg), joints(40*deg, 10*deg, 0*deg, 0*deg, 60*deg, 30*deg)
  with profile = time_optimal;
move barm to joints(0*deg, 0*deg, 0*deg, 0*deg, 0*deg, 0*deg)
  via joints(10*deg, 30*deg, 20*deg, 40*deg, 10*deg, 0*deg), joints(40*deg, 10*deg, 0*deg, 0*deg, 60*deg, 30*deg)
  with profile = spline;
move barm to joints(30*deg, 60*deg, -50*deg, 0*deg, 30*deg, 10*deg) via joints(40*deg, 10*deg, 0*deg, 0*deg, 60*deg, 30*deg)
  with profile = time_optimal with duration = 3*seconds;
print(joints(barm));
