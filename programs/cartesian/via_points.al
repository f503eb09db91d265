{ Cartesian via points on the PUMA 560 (Craig 7.4, seeds/003 slides 7.34-7.38): the tool from A
  through B and C to D, the corners of a 10 cm square in the station's y-z plane, each segment
  pinned to 1 s. Three ways through the corners:
  - lspb (the default): straight lines, each corner rounded by a blend curve that starts 2 cm
    (a fifth of the shorter neighbouring segment) before the via point and ends 2 cm after it;
    the tool passes near the via point, at the middle of its blend at the pinned time, and the
    summary line says how near;
  - lspb_exact: blends that pass through the via points;
  - cubic: a straight line per segment, stopping at each via point.
  At each via point's time the monitor prints the distance from that via point and the
  joint rates (all zero where the cubic stops). }
frame a, b, c, d;
time scalar t0;
a <- barm;
b <- a + 10*cm*yhat;
c <- b + 10*cm*zhat;
d <- c - 10*cm*yhat;

t0 <- now;
move barm to d via b where duration = 1*seconds, c where duration = 1*seconds
  linearly with duration = 3*seconds
  on now = t0 + 1*seconds do print("lspb", now, "from B", |pos(barm) - pos(b)|)
  on now = t0 + 2*seconds do print("lspb", now, "from C", |pos(barm) - pos(c)|);
print("at D:", |pos(barm) - pos(d)| < 1e-9*m);

move barm to a directly;
t0 <- now;
move barm to d via b where duration = 1*seconds, c where duration = 1*seconds
  linearly with duration = 3*seconds with profile = lspb_exact
  on now = t0 + 1*seconds do print("lspb_exact", now, "at B:", |pos(barm) - pos(b)| < 1e-9*m)
  on now = t0 + 2*seconds do print("lspb_exact", now, "at C:", |pos(barm) - pos(c)| < 1e-9*m);

move barm to a directly;
t0 <- now;
move barm to d via b where duration = 1*seconds, c where duration = 1*seconds
  linearly with duration = 3*seconds with profile = cubic
  on now = t0 + 1*seconds do print("cubic", now, "at B:", |pos(barm) - pos(b)| < 1e-9*m, qd(barm))
  on now = t0 + 2*seconds do print("cubic", now, "at C:", |pos(barm) - pos(c)| < 1e-9*m, qd(barm));
print("at D:", |pos(barm) - pos(d)| < 1e-9*m);
