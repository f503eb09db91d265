"""docs/errors.md quotes, for each example program, the message its golden file records."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

import almove.errors

ROOT = Path(__file__).resolve().parent.parent
PAGE = (ROOT / "docs" / "errors.md").read_text(encoding="utf-8")
ROWS = re.findall(r"^\| `(\w+)` \| (\d+) \| [^|]* \| `([^`]+)` \| (.*) \|$", PAGE, re.M)


def test_the_page_lists_every_error_class():
    classes = {name for name, *_ in ROWS}
    defined = {name for name, obj in vars(almove.errors).items()
               if isinstance(obj, type) and issubclass(obj, almove.errors.AlmoveError)
               and obj not in (almove.errors.AlmoveError, almove.errors.StaticError,
                               almove.errors.ExecutionError, almove.errors.UnsupportedError)}
    assert defined <= classes
    assert {"CartesianUnreachable", "BranchSwitch"} <= classes


@pytest.mark.parametrize("name, code, program, message", ROWS, ids=[r[2] for r in ROWS])
def test_each_example_is_a_golden_program_with_that_message_and_status(name, code, program, message):
    golden = (ROOT / program).with_suffix(".golden").read_text(encoding="utf-8")
    assert golden.startswith(f"== exit {code}\n")
    assert f": error: {message.replace(chr(92) + '|', '|')}\n" in golden
    cls = getattr(almove.errors, name)
    assert cls.exit_code == int(code)
