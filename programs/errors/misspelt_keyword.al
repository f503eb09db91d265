-- A word near a keyword that may stand there is taken for a misspelt keyword.
frame f;
f <- barm + 5*cm*zhat;
move barm to f linear;
