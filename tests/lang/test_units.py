"""almove.lang.units: the units a program is written in (its outermost `units` statement)."""

from __future__ import annotations

import pytest

import almove
from almove.lang.parser import parse
from almove.lang.units import SI_UNITS, program_units


@pytest.mark.parametrize(("source", "expected"), [
    ("print(1);", SI_UNITS),
    ("units cm, deg;", {"length": "cm", "angle": "deg"}),
    ("units degrees;", {"length": "m", "angle": "degrees"}),
    ("units cm, mm;", {"length": "mm", "angle": "rad"}),  # in one statement the later word holds
    ("begin units mm; end; units inches;", {"length": "inches", "angle": "rad"}),  # least nested
    ("units cm; units mm;", {"length": "cm", "angle": "rad"}),  # first among equally nested
    ("begin units cm, deg; begin units mm, rad; end; end", {"length": "cm", "angle": "deg"}),
    ("procedure p; begin units mm; end; begin units deg; end",
     {"length": "mm", "angle": "deg"}),
    ("move barm to here on now > 1*seconds do begin units ft; end;", {"length": "ft", "angle": "rad"}),
])
def test_the_outermost_units_statement_names_the_programs_units(source, expected):
    assert program_units(parse(source)) == expected


def test_deep_nesting_is_searched_without_recursion():
    source = "begin " * 3000 + "units cm;" + " end;" * 3000
    assert program_units(parse(source))["length"] == "cm"


def test_a_run_reports_its_units():
    result = almove.Session().run("units cm, deg; print(1);")
    assert result.units == {"length": "cm", "angle": "deg"}
    assert almove.Session().run("print(1);").units == {"length": "m", "angle": "rad"}
