{ Hundreds of tiny motions one after another: 200 joint moves of 0.001 deg each, and 20
  straight lines of 0.1 mm; each is planned and sampled like any other. }
frame start;
start <- barm;
for k <- 1 step 1 until 200 do
  move barm to joints(k*0.001*deg, 45*deg, -180*deg, 0*deg, 45*deg, 0*deg);
print("joint 1 at", joints(barm), "after", now);
start <- barm;
for k <- 1 step 1 until 20 do
  move barm to here + 0.1*mm*zhat linearly;
print("risen", pos(barm) - pos(start), "after", now);
