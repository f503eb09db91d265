-- `with speed = v` makes the tool cruise at v, which gives the motion its time, so a duration
-- cannot fix the time as well; `with speed <= v` bounds the speed and lets the duration decide.
move barm to here + 10*cm*zhat linearly with speed <= 5*cm/seconds with duration = 4*seconds;
move barm to here - 10*cm*zhat linearly with speed = 5*cm/seconds with duration = 4*seconds;
