{ Corner blends (`with blend = D` [ext]): the tool leaves the line D before the via point and
  joins the next line D after it, on a smooth curve (a quintic whose curvature is zero where it
  meets the lines). Without the clause the blend is a fifth of the shorter neighbouring segment,
  at most 3 cm; `with blend = 0*cm` passes through the via point and stops there; lspb_exact
  blends pass through the via point without stopping. A 20 cm square corner on the PUMA 560;
  the monitor keeps how near the tool comes to the via point. }
frame a, b, c;
distance scalar nearest;
a <- barm;
b <- a + 20*cm*yhat;
c <- b + 20*cm*zhat;
nearest <- 1*m;
move barm to c via b linearly on |pos(barm) - pos(b)| < nearest do nearest <- |pos(barm) - pos(b)|;
print("default blend (3 cm): nearest", nearest);
move barm to a;
nearest <- 1*m;
move barm to c via b linearly with blend = 1*cm on |pos(barm) - pos(b)| < nearest do nearest <- |pos(barm) - pos(b)|;
print("1 cm blend: nearest", nearest);
move barm to a;
move barm to c via b linearly with blend = 0*cm on pos(barm) = pos(b) do print("stops at B, joint rates", qd(barm));
move barm to a;
move barm to c via b linearly with profile = lspb_exact;
