{ A Cartesian pick-and-place on the PUMA 560: the part is lifted straight up 5 cm off the pick
  point (with departure), carried on a straight line and set down straight onto the place
  point from 5 cm above it (with approach), turning a quarter turn on the way. The lift and the
  set-down are straight to their ends; the corners at the lift-off and set-down points are
  rounded on the travel side only, so the tool does not stop there. The part, affixed to the
  arm, follows the tool. The monitor prints the tool every half second. }
frame pick, place, part;
time scalar next;
pick <- frame(rot(xhat, 180*deg), vector(50, -20, 30)*cm);
place <- frame(rot(zhat, 90*deg) * rot(xhat, 180*deg), vector(50, 20, 30)*cm);
part <- pick;

move barm to pick;
open bhand to 4*cm;
close bhand to 2*cm;
affix part to barm;
next <- now;
move barm to place linearly with departure = 5*cm*zhat with approach = 5*cm*zhat
  with duration = 5*seconds
  on now >= next do begin print(now, "tool", pos(barm)); next <- next + 0.5*seconds end;
open bhand to 4*cm;
unfix part from barm;
print("part placed at", pos(part), "turned", angle(orient(inv(pick) * part)), "about", axis(orient(inv(pick) * part)));
print("on the place point:", |pos(part) - pos(place)| < 1e-9*m, angle(orient(inv(place) * part)) < 1e-9*rad);
