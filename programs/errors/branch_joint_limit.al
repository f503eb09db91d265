{ A branch error caused by a joint limit says so (Craig's problem 3, seeds/003 slide 7.42:
  joint limits restrict the solutions that reach a point). A UR5 declared with Robotics
  Toolbox's default limits of +-180 degrees instead of the real arm's +-360, turned towards +x:
  on a 40 cm line in front of it, tool pointing down, joint 1 turns up to +180 degrees, and the
  rest of the line is reachable only on other branches. programs/robots/ur5_line_in_front.al
  runs the same line with the built-in limits. }
arm barm = ur5(qmin = -180*deg, qmax = 180*deg) from joints(140*deg, -90*deg, 90*deg, -90*deg, -90*deg, 0*deg);
frame a, b;
a <- frame(rot(xhat, 180*deg), vector(40, -20, 30)*cm);
b <- frame(rot(xhat, 180*deg), vector(40, 20, 30)*cm);
move barm to a;
print(joints(barm));
move barm to b linearly;
print("not reached");
