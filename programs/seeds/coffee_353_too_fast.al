{ Seed 001 (Hlavac), the coffee 'bot's 3-5-3 trajectory asked to take 0.5 s under an
  acceleration limit of 10 m/s^2 (393.7 in/s^2). The profile's acceleration peaks at the
  lift-off and at the set-down point, at 572.022 in/s^2 (14.5294 m/s^2) at both, since the path
  is symmetric: of two equal peaks the error names the earlier, at lift-off (t = 0.102 s), and
  suggests the shortest duration that fits. }
arm c = oneslide(amax = 10*m/seconds^2) from joints(0*inches);
move c to joints(9.5*inches) with departure = 1*inches*xhat with approach = -1*inches*xhat
  with profile = poly353 with duration = 0.5*seconds;
