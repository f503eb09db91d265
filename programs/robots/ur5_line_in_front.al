{ The built-in UR5's joints turn +-360 degrees, as on the real arm. The arm starts turned
  towards +x (joint 1 at 140 degrees); a 40 cm line in front of it, tool pointing down, turns
  joint 1 on through 180 degrees. (With Robotics Toolbox's default limits of +-180 degrees the
  same line is a branch error: programs/errors/branch_joint_limit.al.) The closed form gives all
  eight solutions of each pose; the one nearest the configuration before is followed. }
arm barm = ur5 from joints(140*deg, -90*deg, 90*deg, -90*deg, -90*deg, 0*deg);
frame a, b;
a <- frame(rot(xhat, 180*deg), vector(40, -20, 30)*cm);
b <- frame(rot(xhat, 180*deg), vector(40, 20, 30)*cm);
move barm to a;
print(joints(barm));
move barm to b linearly;
print(joints(barm));
print(pos(barm));
move barm to a linearly;
print(joints(barm));
