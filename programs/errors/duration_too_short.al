-- A duration shorter than the resolution of the time axis (1e-9 s), other than 0 s, is an error.
move barm to joints(10*deg, 45*deg, -180*deg, 0*deg, 45*deg, 0*deg) with duration = 1e-300*seconds;
