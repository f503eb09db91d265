{ Craig's idiom (seeds/003 slide 7.50): `where duration = 3*seconds` on the via point B gives the
  segment that ends at B 3 s. The tool passes the middle of B's blend at 3 s (the monitor
  prints how far from B the tool is then: the blend's distance from the corner) and goes on to C
  as fast as the limits allow; `with duration` on the whole motion shares the time left among
  the other segments. }
frame a, b, c;
time scalar t0;
move barm to joints(0*deg, 45*deg, -160*deg, 0*deg, 25*deg, 0*deg);
a <- barm * frame(nilrot, vector(5, 3, -4)*cm);
b <- barm * frame(nilrot, vector(10, -2, 3)*cm);
c <- barm * frame(nilrot, vector(2, 8, 9)*cm);
t0 <- now;
move barm to c via b where duration = 3*seconds linearly
  on now = t0 + 3*seconds do print("at 3 s, from B:", |pos(barm) - pos(b)|);
move barm to joints(0*deg, 45*deg, -160*deg, 0*deg, 25*deg, 0*deg);
t0 <- now;
move barm to c via b where duration = 1*seconds, a linearly with duration = 4*seconds
  on now = t0 + 1*seconds do print("at 1 s, from B:", |pos(barm) - pos(b)|);
