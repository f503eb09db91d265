{ Via points that repeat the start, each other or the target: segments of zero length in
  joint space (each profile) and in Cartesian space (lspb, lspb_exact, cubic). }
joints home, side;
frame start, up;
home <- joints(0*deg, 45*deg, -180*deg, 0*deg, 45*deg, 0*deg);
side <- joints(10*deg, 45*deg, -180*deg, 0*deg, 45*deg, 0*deg);
move barm to side via home, home, side, side;
move barm to home via home, side, side with profile = cubic;
move barm to side via side, home, home with profile = quintic;
move barm to home via home, side, side, home with profile = trapezoid;
move barm to side via home, home with profile = lspb;
move barm to home via home, side, side with profile = lspb_exact;
move barm to home via home, home;
print("joints", joints(barm));
start <- barm;
up <- start + 5*cm*zhat;
move barm to up via start, up, up linearly;
move barm to start via up, up linearly with profile = lspb_exact;
move barm to up via up, up linearly with profile = cubic;
move barm to start via start, up linearly with profile = cubic;
print("back at the start:", |pos(barm) - pos(start)| < 1e-9*m);
