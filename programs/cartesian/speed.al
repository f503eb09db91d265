{ with speed = v [ext]: the tool's top speed on a Cartesian path, a bound on it that the time law
  keeps together with the joint limits. With a cubic or quintic time law the segment takes the
  time at which the law peaks at v: 1.5 D/v for the cubic (20 cm at 0.1 m/s: 3 s), 1.875 D/v
  for the quintic (3.75 s); the default law (lspb) cruises at v, accelerating and braking within
  the joint limits (20 cm at 0.1 m/s: a little over 2 s); the half circle of radius 10 cm at
  0.05 m/s, 31.4 cm long, cruises at 0.05 m/s. The monitor measures the tool's speed between
  consecutive samples and keeps the largest: v, less what sampling at 100 Hz shaves off the peak. }
distance vector last;
time scalar before, start;
velocity scalar v, top;

procedure measure;
begin
  if now > before then
  begin
    v <- |pos(barm) - last| / (now - before);
    if v > top then top <- v;
  end;
  last <- pos(barm);
  before <- now;
end;

top <- 0*m/seconds; last <- pos(barm); before <- now; start <- now;
move barm to barm + 20*cm*yhat linearly with speed = 0.1*m/seconds with profile = cubic on true do measure;
print("cubic: top speed", top, "in", now - start);

top <- 0*m/seconds; last <- pos(barm); before <- now; start <- now;
move barm to barm - 20*cm*yhat linearly with speed = 0.1*m/seconds with profile = lspb on true do measure;
print("lspb: top speed", top, "in", now - start);

top <- 0*m/seconds; last <- pos(barm); before <- now; start <- now;
move barm to barm + 20*cm*yhat linearly with speed = 0.1*m/seconds with profile = quintic on true do measure;
print("quintic: top speed", top, "in", now - start);

top <- 0*m/seconds; last <- pos(barm); before <- now; start <- now;
move barm to barm - 20*cm*yhat via barm + vector(0, -10, 10)*cm circularly with speed = 0.05*m/seconds
  on true do measure;
print("half circle of radius 10 cm: top speed", top, "in", now - start);
