-- A joints value of bare numbers, kept in a variable, meets the arm's joints at the move, and no
-- `units` statement says which unit they are in (under `units deg;` they would be degrees).
joints j;
j <- joints(10, 50, -170, 0, 50, 0);
move barm to j;
