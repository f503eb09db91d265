-- Joints are counted from 1, like q1..q6: the PUMA 560 has no joint 7 (nor a joint 0).
print(joints(barm)[7]);
