-- A path point computed at run time that overflows is named, not sent to inverse kinematics.
frame far;
far <- frame(nilrot, vector(1.7e308, 0, 0)*m);
move barm to far with approach = vector(1.7e308, 0, 0)*m;
