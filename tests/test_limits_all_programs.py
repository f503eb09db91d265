"""Every programs/**/*.al, run as its golden runs it (from its own directory, default options),
has every sample of every arm's trajectory within the arm's limits (almove/execution/validate.py).

A program that ends in an error gives no Result (``Session.run`` raises, or the command stops
before it runs, as for a file that is not UTF-8), so there is no trajectory to check: its case is skipped, naming the error. Each program runs once per suite
(the ``program_run`` fixture of conftest.py), for this test and tests/test_programs.py alike.
"""

from __future__ import annotations

from pathlib import Path

import pytest

import almove
from almove.execution.validate import validate

PROGRAMS = Path(__file__).resolve().parent.parent / "programs"
CASES = sorted(PROGRAMS.rglob("*.al"))

#: Programs whose run breaks a limit (a defect in almove), with the numbers; none at present.
KNOWN_VIOLATIONS: dict[str, str] = {}


def test_there_are_programs_to_validate():
    assert len(CASES) >= 10


def case(program: Path):
    name = str(program.relative_to(PROGRAMS))
    known = KNOWN_VIOLATIONS.get(name)
    marks = [pytest.mark.xfail(strict=True, reason=known)] if known else []
    return pytest.param(program, id=name, marks=marks)


@pytest.mark.parametrize("program", [case(p) for p in CASES])
def test_every_sample_is_within_the_limits(program, program_run):
    run = program_run(program)
    if run.error is not None and not isinstance(run.error, almove.AlmoveError):
        raise run.error
    if run.result is None:
        ends = type(run.error).__name__ if run.error else f"exit {run.outcome.exit} before it ran"
        pytest.skip(f"ends in {ends}: no Result to validate")
    violations = validate(run.result.trajectories, run.session.models)
    shown = "\n".join(map(str, violations[:10]))
    assert not violations, f"{len(violations)} samples beyond the limits, the first:\n{shown}"
