{ A blend longer than half the segment it shares with the next blend. }
frame b;
b <- barm + 10*cm*yhat;
move barm to b + 10*cm*zhat via b, b + 10*cm*zhat + 4*cm*yhat linearly with blend = 6*cm;
