-- A number literal too large for a double-precision float is a static error (exit 65):
-- nothing runs, not even the first print.
print("before");
print(1e999);
