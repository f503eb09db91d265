{ Joint-space paths through and onto the PUMA 560's wrist singularity (joint 5 = 0, where
  joints 4 and 6 line up): from 45 deg to -45 deg, through a via point at 0, to 0 and away,
  and a short straight line that starts at the singular pose. }
move barm to joints(0*deg, 45*deg, -180*deg, 0*deg, -45*deg, 0*deg);
print("through 0:", joints(barm));
move barm to joints(0*deg, 45*deg, -180*deg, 30*deg, 45*deg, -30*deg)
  via joints(0*deg, 45*deg, -180*deg, 15*deg, 0*deg, -15*deg);
print("via the singular pose:", joints(barm));
move barm to joints(0*deg, 45*deg, -180*deg, 30*deg, 0*deg, 0*deg);
print("onto it:", joints(barm));
move barm to joints(0*deg, 45*deg, -180*deg, 0*deg, 0*deg, 30*deg) with profile = trapezoid;
move barm to joints(0*deg, 45*deg, -180*deg, 0*deg, 45*deg, 0*deg) with profile = quintic;
print("away:", joints(barm));
