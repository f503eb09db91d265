"""The interpreter layer: the session, the interpreter, the arms and their models."""

#: The statements one run may execute before it is stopped (``--max-steps``).
DEFAULT_MAX_STEPS = 1_000_000
