-- A function is not a field of a value: the position of the tool is pos(barm). '.' is the dot
-- product of two vectors.
print(barm.pos);
