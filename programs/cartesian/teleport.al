{ A line of 50 cm in a nanosecond is not a teleport: it is a LimitError. }
move barm to barm + 50*cm*yhat linearly with duration = 1e-9*seconds;
