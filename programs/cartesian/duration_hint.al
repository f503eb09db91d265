{ The duration that duration_too_short.al's hint gives, pasted: it runs, and takes exactly that. }
frame a, b, c;
move barm to joints(0*deg, 45*deg, -160*deg, 0*deg, 25*deg, 0*deg);
a <- barm * frame(nilrot, vector(5, 3, -4)*cm);
b <- barm * frame(nilrot, vector(10, -2, 3)*cm);
c <- barm * frame(nilrot, vector(2, 8, 9)*cm);
move barm to c via b, a linearly with duration = 1.436*seconds;
