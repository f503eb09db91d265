-- Values this large overflow inside the arm's model: an error, never a warning (exit 70).
arm a = planar2r(l1 = 1e300*m, l2 = 1e300*m);
