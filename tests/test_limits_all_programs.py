"""Every programs/**/*.al, run as its golden runs it (from its own directory, default options),
has every sample of every arm's trajectory within the arm's limits (almove/execution/validate.py).

A program that ends in an error gives no Result (``Session.run`` raises), so there is no
trajectory to check: its case is skipped, naming the error.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

import almove
from almove.execution.validate import validate
from almove.lang.parser import decode_source

PROGRAMS = Path(__file__).resolve().parent.parent / "programs"
CASES = sorted(PROGRAMS.rglob("*.al"))

#: Programs whose run breaks a limit (a defect in almove), with the numbers; none at present.
KNOWN_VIOLATIONS: dict[str, str] = {}


def test_there_are_programs_to_validate():
    assert len(CASES) >= 10


def run_in_own_directory(program: Path) -> tuple[almove.Session, almove.Result]:
    """``almove run NAME.al`` from the program's directory, as almove/golden.py runs it."""
    session = almove.Session()
    cwd = os.getcwd()
    os.chdir(program.parent)
    try:
        return session, session.run(decode_source(program.read_bytes()), filename=program.name)
    finally:
        os.chdir(cwd)


def case(program: Path):
    name = str(program.relative_to(PROGRAMS))
    known = KNOWN_VIOLATIONS.get(name)
    marks = [pytest.mark.xfail(strict=True, reason=known)] if known else []
    return pytest.param(program, id=name, marks=marks)


@pytest.mark.parametrize("program", [case(p) for p in CASES])
def test_every_sample_is_within_the_limits(program):
    try:
        session, result = run_in_own_directory(program)
    except almove.AlmoveError as e:
        pytest.skip(f"ends in {type(e).__name__}: no Result to validate")
    violations = validate(result.trajectories, session.models)
    shown = "\n".join(map(str, violations[:10]))
    assert not violations, f"{len(violations)} samples beyond the limits, the first:\n{shown}"
