-- Every path point is inside the joint's limit of 99.5 degrees, but the spline through them,
-- with the 4 seconds split over the segments in proportion to their minimum times, overshoots
-- it between the via points (it peaks near 99.7 degrees). Stretching time cannot help: the
-- path keeps its shape.
arm a = onelink(qmax = 99.5*deg) from joints(0*deg);
move a to joints(0*deg) via joints(90*deg), joints(99*deg) with duration = 4*seconds;
print("not reached");
