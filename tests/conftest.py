"""Shared fixtures and settings of the suite.

- A fresh session, and a helper that runs AL source and returns its output.
- Hypothesis: no deadline anywhere (a loaded machine is slow, not wrong), no example database
  (nothing written into the tree; a failure prints the blob that reproduces it), and
  derandomized when the environment variable ``CI`` is set to anything but ``""``, ``0`` or
  ``false``, so that CI draws the same examples every run (docs/commands.md, "The test suite").
- Subprocesses (``sys.executable -m almove ...``) import the same almove as the tests do: the
  checkout's, first on ``PYTHONPATH``, not whatever copy is installed.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from hypothesis import settings

import almove

# -- hypothesis ----------------------------------------------------------------------------

settings.register_profile("almove", deadline=None, database=None, print_blob=True)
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
