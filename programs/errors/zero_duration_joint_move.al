-- A move that moves the arm cannot take no time; only a move to where the arm is can.
move barm to joints(0*deg, 45*deg, -180*deg, 0*deg, 45*deg, 0*deg) with duration = 0*seconds;
move barm to joints(10*deg, 45*deg, -180*deg, 0*deg, 45*deg, 0*deg) with duration = 0*seconds;
