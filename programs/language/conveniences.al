{ Conveniences for a robot programmer [ext] (docs/language.md): one joint of a joints value,
  counted from 1 like q1..qN; |J|, the largest absolute entry of a joints value (|qd(a)| is the
  speed of the fastest joint); and arms as procedure parameters. }
units cm, deg;
arm s = stanford_arm from joints(0, 30, 60, 0, 45, 0);

-- J[i] has the dimension of joint i: the Stanford arm's third joint slides.
print(joints(barm)[2], joints(s)[3]);
scalar i;
for i <- 1 step 1 until 6 do
  if joints(barm)[i] = 0 then print("joint", i, "of barm is at 0");
joints j;
j <- joints(10, 20, 30);
print(j[2] + 5*deg);

-- |J|: the largest absolute entry, here of the PUMA's home pose (joint 3 at -180 deg).
print(|joints(barm)|, |qd(barm)|);

-- Arms as parameters, as in `procedure NAME(arm a; frame f)`: the arm itself, not its tool frame.
arm u = ur5 at frame(nilrot, vector(100, 0, 0));
procedure lift(arm a; distance scalar h);
  move a to a + h*zhat linearly;
angular_velocity scalar procedure fastest(arm a);
  return(|qd(a)|);
procedure swing(arm a; angle scalar q1);
begin
  time scalar start;
  start <- now;
  move a to joints(q1, joints(a)[2], joints(a)[3], joints(a)[4], joints(a)[5], joints(a)[6])
    on fastest(a) > 20*deg/seconds do stop;
  print("stopped after", now - start, "with joint 1 at", joints(a)[1]);
end;
lift(barm, 5);
lift(s, 5);
swing(barm, 90);
swing(u, -90);
