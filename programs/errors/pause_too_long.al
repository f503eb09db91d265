-- A pause follows the rule of durations: at most 1e9 s.
pause 1e12*seconds;
