{ A `where duration` shorter than the segment can be run: the error says which segment, what the
  arm would exceed, and the time that fits. }
frame b;
b <- barm + 20*cm*yhat;
move barm to b + 10*cm*zhat via b where duration = 0.1*seconds linearly;
