{ Moves to where the arm already is: in joint space (with and without a duration, with
  each profile), to its own tool frame and tool point, and linearly. Each motion is planned
  and sampled without a division by a zero distance; the arm ends where it started. }
frame start;
joints home, side;
start <- barm;
home <- joints(0*deg, 45*deg, -180*deg, 0*deg, 45*deg, 0*deg);
side <- joints(10*deg, 45*deg, -180*deg, 0*deg, 45*deg, 0*deg);
move barm to home;
move barm to home with duration = 1*seconds;
move barm to home with profile = trapezoid;
move barm to home with profile = lspb;
move barm to home with profile = quintic;
move barm to home with duration = 0*seconds;
move barm to here;
move barm to pos(barm);
move barm to here with departure = nilvect with approach = nilvect;
move barm to side;
move barm to here linearly with duration = 1*seconds;
move barm to home;
move barm to pos(barm) linearly with speed = 0.1*m/seconds;
print("still at the start:", |pos(barm) - pos(start)| < 1e-9*m, angle(orient(inv(start) * barm)) < 1e-9*rad);
print("clock", now);
