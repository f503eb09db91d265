{ The motion statement AL is known for (Craig 7.7, seeds/003 slide 7.49): the PUMA 560's tool
  from where it is through the via points B and A to C, 5 to 14 cm apart, on straight lines
  whose corners are rounded by blends.
  - `with duration = 6*seconds` takes exactly 6 s: the one time law along the whole path is the
    fastest smooth one, run slower;
  - with no duration clause the motion takes its free time: the time-optimal law under every
    joint's velocity and acceleration limit, smoothed (its acceleration continuous);
  - `with profile = time_optimal` [ext] runs the time-optimal law itself.
  The monitor prints where the tool is at the middle of the 6 s. }
frame a, b, c;
time scalar t0;
move barm to joints(0*deg, 45*deg, -160*deg, 0*deg, 25*deg, 0*deg);
a <- barm * frame(nilrot, vector(5, 3, -4)*cm);
b <- barm * frame(nilrot, vector(10, -2, 3)*cm);
c <- barm * frame(nilrot, vector(2, 8, 9)*cm);
t0 <- now;
move barm to c via b, a with duration = 6*seconds linearly
  on now = t0 + 3*seconds do print("half way, 3 s:", pos(barm));
print("at C:", |pos(barm) - pos(c)| < 1e-9*m);
move barm to joints(0*deg, 45*deg, -160*deg, 0*deg, 25*deg, 0*deg);
move barm to c via b, a linearly;
move barm to joints(0*deg, 45*deg, -160*deg, 0*deg, 25*deg, 0*deg);
move barm to c via b, a linearly with profile = time_optimal;
