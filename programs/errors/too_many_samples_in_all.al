-- The limit of 10,000,000 samples is for the whole run: each pause fits, both do not.
pause 6e4*seconds;
print("the first pause fits");
pause 6e4*seconds;
