"""Shared fixtures and settings of the suite.

- A fresh session, and a helper that runs AL source and returns its output.
- Hypothesis: no deadline anywhere (a loaded machine is slow, not wrong), no example database
  (a failure prints the blob that reproduces it), nothing written into the tree (its cache of
  constants goes to ~/.cache/almove-tests/hypothesis), and derandomized when the environment
  variable ``CI`` is set to anything but ``""``, ``0``, ``false`` or ``no``, so that CI draws
  the same examples every run (docs/commands.md, "The test suite").
- Subprocesses (``sys.executable -m almove ...``) import the same almove as the tests do: the
  checkout's, first on ``PYTHONPATH``, not whatever copy is installed.
- One run per program under programs/ (``program_run``), shared by the golden test and the
  limits test; under pytest-xdist (``--dist loadgroup``) the tests of one program share an
  ``xdist_group``, so they share a worker and each program runs once per suite.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from unittest import mock

import pytest
from hypothesis import settings

import almove
from almove.golden import Outcome, run_for_golden
from almove.interp.session import Session

# -- hypothesis ----------------------------------------------------------------------------

# Hypothesis keeps other files too (a cache of the constants in the code under test): outside
# the tree, unless HYPOTHESIS_STORAGE_DIRECTORY says where.
os.environ.setdefault("HYPOTHESIS_STORAGE_DIRECTORY", str(
    Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "almove-tests" / "hypothesis"))
# (From Hypothesis' own defaults, not from its "ci" profile, which it loads itself where CI is set.)
settings.register_profile("almove", settings.get_profile("default"), deadline=None, database=None,
                          print_blob=True, derandomize=False)
settings.register_profile("almove-ci", settings.get_profile("almove"), derandomize=True)


def _in_ci() -> bool:
    return os.environ.get("CI", "").strip().lower() not in ("", "0", "false", "no")


settings.load_profile("almove-ci" if _in_ci() else "almove")

# -- subprocesses import this checkout -----------------------------------------------------

SOURCE_ROOT = Path(almove.__file__).resolve().parent.parent
os.environ["PYTHONPATH"] = os.pathsep.join(
    [str(SOURCE_ROOT)] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p])


# -- sessions ------------------------------------------------------------------------------


@pytest.fixture
def session() -> almove.Session:
    return almove.Session()


@pytest.fixture
def run():
    """``run(source) -> printed text`` in a fresh session."""

    def _run(source: str, **kwargs) -> str:
        return almove.Session(**kwargs).run(source, filename="test.al").output

    return _run


# -- one run per program -------------------------------------------------------------------

@dataclass(frozen=True)
class ProgramRun:
    """``almove run NAME.al`` from the program's own directory, run once: its ``outcome`` (exit
    status, stdout, stderr, as golden files record them) and, from the ``Session.run`` inside
    it, the ``session`` and either its ``result`` or the ``error`` it raised."""

    outcome: Outcome
    session: Session | None
    result: almove.Result | None
    error: BaseException | None


def _run_program(program: Path) -> ProgramRun:
    calls: list[tuple[Session, almove.Result | None, BaseException | None]] = []
    original = Session.run

    def recorded(self, *args, **kwargs):
        try:
            result = original(self, *args, **kwargs)
        except BaseException as e:
            calls.append((self, None, e))
            raise
        calls.append((self, result, None))
        return result

    with mock.patch.object(Session, "run", recorded):
        outcome = run_for_golden(program)
    if len(calls) > 1:
        raise AssertionError(f"almove run {program.name} ran {len(calls)} sessions, not one")
    session, result, error = calls[0] if calls else (None, None, None)
    return ProgramRun(outcome, session, result, error)


@pytest.fixture(scope="session")
def program_run():
    """``program_run(path) -> ProgramRun``, each program run once per test process."""
    runs: dict[Path, ProgramRun] = {}

    def get(program: Path) -> ProgramRun:
        program = program.resolve()
        if program not in runs:
            runs[program] = _run_program(program)
        return runs[program]

    return get


def pytest_configure(config):
    config.addinivalue_line("markers", "xdist_group(name): run the tests of one group on one xdist worker")


def pytest_collection_modifyitems(items):
    """A test of one program through ``program_run`` joins that program's xdist group."""
    for item in items:
        program = getattr(item, "callspec", None) and item.callspec.params.get("program")
        if isinstance(program, Path) and "program_run" in item.fixturenames:
            item.add_marker(pytest.mark.xdist_group(f"program:{program.resolve()}"))
