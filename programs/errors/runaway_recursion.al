-- A recursion that goes too deep is reported at the call that went one level too far.
procedure countdown(scalar n);
  if n > 0 then countdown(n - 1);
countdown(100000);
