-- A duration is 0 s or from 1e-9 s to 1e9 s (about 32 years): 1e12 s is an error (exit 70).
print("moving");
move barm to joints(10*deg, 45*deg, -180*deg, 0*deg, 45*deg, 0*deg) with duration = 1e12*seconds;
