{ Bare numbers in a joints value kept in a variable take the unit of their joint where the value
  meets the arm's joints, as in a joints(...) written there: with `units cm, deg;` degrees for a
  revolute joint and centimetres for a prismatic one. `almove check` finds what does not fit. }
units cm, deg;
joints j;
j <- joints(10, 50, -170, 0, 50, 0);
print(j);
move barm to j;
print(joints(barm));
arm s = stanford_arm;
j <- joints(10, 20, 50, 30, 40, 50);
move s to j;
print(joints(s));
arm t = stanford_arm(qmax = j) from j;
print(joints(t) = joints(s));
