-- A run records at most 10,000,000 samples: a motion of 1e7 s at 100 samples per second
-- would take a thousand million, and is refused before any is made (exit 70).
move barm to joints(10*deg, 45*deg, -180*deg, 0*deg, 45*deg, 0*deg) with duration = 1e7*seconds;
