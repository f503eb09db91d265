"""Joints values that meet an arm's joints away from where they are written (a variable, a
function's result): the checker knows each entry's dimension, so check and run agree, and bare
numbers take the unit of their joint from the ``units`` statement in force where they meet it."""

from __future__ import annotations

import math

import pytest

import almove
from almove.errors import DimensionError, StaticError, TypeMismatchError
from almove.interp.models import ModelCatalog
from almove.lang import ast
from almove.lang.checker import Checker
from almove.lang.parser import parse
from almove.values.dimension import ANGLE

DEG = math.pi / 180


def check(src: str) -> ast.Program:
    return Checker(ModelCatalog(), "puma560").check(parse(src))


def static_error(src: str, cls: type[StaticError]) -> StaticError:
    with pytest.raises(cls) as info:
        check(src)
    assert type(info.value) is cls
    # `almove run` finds it before anything runs, as `almove check` does
    with pytest.raises(cls):
        almove.Session().run(src)
    return info.value


def coercions(program: ast.Program) -> list[ast.CoerceJoints]:
    found = []

    def walk(x):
        if isinstance(x, ast.CoerceJoints):
            found.append(x)
        if hasattr(x, "__dataclass_fields__"):
            for name in x.__dataclass_fields__:
                if name != "span":
                    walk(getattr(x, name))
        elif isinstance(x, tuple):
            for item in x:
                walk(item)

    walk(program)
    return found


ISSUE = "units cm, deg; joints j; j <- joints(10, 50, -170, 0, 50, 0); move barm to j;"


def test_bare_numbers_in_a_joints_variable_take_the_units_where_it_meets_the_arm():
    (node,) = coercions(check(ISSUE))
    assert node.dims == (ANGLE,) * 6 and dict(node.units) == {ANGLE: DEG}  # the units of its joints
    session = almove.Session()
    session.run(ISSUE)
    written_here = almove.Session()
    written_here.run("units cm, deg; move barm to joints(10, 50, -170, 0, 50, 0);")
    assert session.arms["barm"].q == pytest.approx(written_here.arms["barm"].q, abs=1e-12)
    assert session.arms["barm"].q[2] == pytest.approx(-170 * DEG)


def test_a_prismatic_joint_takes_the_length_unit():
    session = almove.Session()
    session.run("units cm, deg; arm s = stanford_arm; joints j; j <- joints(10, 20, 50, 30, 40, 50);"
                "move s to j; arm t = stanford_arm from j;")
    assert session.arms["s"].q[2] == pytest.approx(0.5)
    assert session.arms["t"].q == pytest.approx(session.arms["s"].q)


def test_joints_with_units_need_no_coercion():
    assert coercions(check("joints j; j <- joints(barm); move barm to j;")) == []
    assert coercions(check("units deg; joints j; j <- joints(1*deg, 2*deg, 3*deg, 4*deg, 5*deg, 6*deg);"
                           "move barm to j;")) == []


@pytest.mark.parametrize(("src", "cls", "message"), [
    ("joints j; j <- joints(10, 50, -170, 0, 50, 0); move barm to j;", DimensionError,
     "joint 1 (revolute) in the target needs an angle (rad), but 'j' gives a bare number"),
    ("units deg; joints j; j <- joints(10, 50, -170, 0, 50); move barm to j;", TypeMismatchError,
     "the target needs 6 joint values (one per joint), but 'j' has 5"),
    ("units cm, deg; joints j; j <- joints(1, 2*cm, 3, 4, 5, 6); move barm to j;", DimensionError,
     "joint 2 (revolute) in the target takes an angle (rad), but 'j' gives a length (m)"),
    ("units deg; arm s = stanford_arm; joints j; j <- joints(1, 2, 3, 4, 5, 6); move s to j;", DimensionError,
     "joint 3 (prismatic) in the target needs a length (m), but 'j' gives a bare number"),
    ("joints j; j <- joints(2); arm o = onelink(vmax = j);", DimensionError,
     "joint 1 in the parameter 'vmax' needs an angular velocity (rad/s), but 'j' gives a bare number"),
    ("joints j; j <- joints(1, 2); arm p = planar2r from j;", DimensionError,
     "joint 1 (revolute) in the start of arm 'p' needs an angle (rad), but 'j' gives a bare number"),
    ("units deg; joints j; j <- joints(1, 2); move barm to here via j;", TypeMismatchError,
     "via point 1 needs 6 joint values (one per joint), but 'j' has 2"),
])
def test_what_the_checker_finds(src, cls, message):
    assert static_error(src, cls).message == message


def test_the_error_is_at_the_value_with_a_hint():
    src = "joints j;\nj <- joints(10, 50, -170, 0, 50, 0);\nmove barm to j;"
    e = static_error(src, DimensionError)
    assert (e.span.line, src[e.span.start:e.span.end]) == (3, "j")
    assert e.hint == ("give the joint values units where they are written, e.g. joints(30*deg, 5*cm), "
                      "or say which unit bare numbers are in: `units deg;`")


def test_assignments_that_disagree_leave_the_check_to_the_run():
    # The first assignment gave j six entries; the second two: from there the run checks.
    src = "units deg; joints j; j <- joints(barm); j <- joints(1*deg, 2*deg); move barm to j;"
    check(src)
    with pytest.raises(almove.errors.JointLimitError, match="has 2 joint values, but the arm has 6"):
        almove.Session().run(src)


def test_a_joints_parameter_is_checked_when_it_runs():
    src = "units deg; procedure go(joints j); move barm to j; go(joints(10, 50, -170, 0, 50, 0));"
    (node,) = coercions(check(src))
    assert node.dims == (ANGLE,) * 6
    session = almove.Session()
    session.run(src)
    assert session.arms["barm"].q[1] == pytest.approx(50 * DEG)
