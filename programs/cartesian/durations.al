{ Duration clauses on a Cartesian line of 30 cm on the PUMA 560: with none the motion takes its
  free time; `<= T` takes the free time when it is at most T, else exactly T; `>= T` takes the
  free time when it is at least T, else exactly T; `= T` exactly T, for every T from the
  time-optimal law's (`with profile = time_optimal`) up. }
frame a, b;
a <- barm;
b <- a + 30*cm*yhat - 10*cm*zhat;
move barm to b linearly;
move barm to a linearly with duration <= 5*seconds;
move barm to b linearly with duration <= 0.65*seconds;
move barm to a linearly with duration >= 0.5*seconds;
move barm to b linearly with duration >= 5*seconds;
move barm to a linearly with profile = time_optimal;
move barm to b linearly with duration = 0.64*seconds;
