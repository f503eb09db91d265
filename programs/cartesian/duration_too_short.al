{ A Cartesian motion given less time than its time-optimal law needs: a LimitError that names the
  joint, the time and the limit, with the shortest duration that fits (rounded up to the
  millisecond), which runs when pasted (duration_hint.al). }
frame a, b, c;
move barm to joints(0*deg, 45*deg, -160*deg, 0*deg, 25*deg, 0*deg);
a <- barm * frame(nilrot, vector(5, 3, -4)*cm);
b <- barm * frame(nilrot, vector(10, -2, 3)*cm);
c <- barm * frame(nilrot, vector(2, 8, 9)*cm);
move barm to c via b, a linearly with duration = 0.5*seconds;
