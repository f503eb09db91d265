"""Every programs/**/NAME.al with a NAME.golden beside it: the exact stdout, stderr and exit
status of `almove run NAME.al` from the program's directory (see almove/golden.py).

Each program runs once per suite (the ``program_run`` fixture of conftest.py), for this test and
tests/test_limits_all_programs.py alike."""

from __future__ import annotations

import difflib
from pathlib import Path

import pytest

from almove.golden import golden_path

PROGRAMS = Path(__file__).resolve().parent.parent / "programs"
CASES = sorted(p for p in PROGRAMS.rglob("*.al") if golden_path(p).exists())


def test_there_are_golden_programs():
    assert len(CASES) >= 10


@pytest.mark.parametrize("program", CASES, ids=lambda p: str(p.relative_to(PROGRAMS)))
def test_golden(program, program_run):
    actual = program_run(program).outcome.render()
    expected = golden_path(program).read_text(encoding="utf-8")
    diff = "".join(difflib.unified_diff(expected.splitlines(keepends=True), actual.splitlines(keepends=True),
                                        fromfile=f"{golden_path(program)} (expected)", tofile=f"{program} (actual)"))
    assert actual == expected, f"output differs from {golden_path(program).name} " \
                               f"(after a deliberate change: almove test --update {program}):\n{diff}"
