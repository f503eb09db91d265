"""Conveniences for a robot programmer [ext] (docs/language.md): ``J[i]``, one joint of a joints
value counted from 1; ``|J|``, the largest absolute entry; arms as procedure parameters."""

from __future__ import annotations

import math

import pytest

import almove
from almove.errors import (ArithmeticFault, DimensionError, JointLimitError, RuntimeDimensionError,
                           StaticError, TypeMismatchError)
from almove.lang.ast import Index, Param, TypeName
from almove.lang.parser import parse

DEG = math.pi / 180


def run(src: str, session: almove.Session | None = None) -> str:
    return (session or almove.Session()).run(src).output


def error(src: str, cls: type) -> Exception:
    with pytest.raises(cls) as info:
        almove.Session().run(src)
    assert type(info.value) is cls
    if issubclass(cls, StaticError):  # `almove check` finds it too
        with pytest.raises(cls):
            almove.Session().check(src)
    return info.value


def spanned(src: str, e) -> str:
    return src[e.span.start:e.span.end]


# --- J[i] ----------------------------------------------------------------------------------------


def test_the_parser_reads_an_index_after_any_atom():
    (stmt,) = parse("x <- qd(barm)[i + 1]^2;").body
    assert isinstance(stmt.value.base, Index)


def test_an_entry_has_its_joints_dimension():
    out = run("arm s = stanford_arm; print(joints(barm)[2], joints(s)[3], qd(s)[3], qdd(barm)[6]);")
    assert out == "0.785398163 rad 0.6 m 0 m/s 0 rad/s^2\n"


def test_the_checker_types_an_entry():
    # joints(barm)[2] is an angle: a length added to it is a dimension error before anything runs
    src = "print(joints(barm)[2] + 1*cm);"
    assert error(src, DimensionError).message == "cannot add an angle (rad) and a length (m)"
    # a bare number takes the unit of the entry's dimension
    assert run("units deg; print(joints(barm)[2] = 45);") == "true\n"


def test_an_index_may_be_computed():
    out = run("scalar i; for i <- 1 step 1 until 6 do if joints(barm)[i] = 0*deg then print(i);")
    assert out == "1\n4\n6\n"


@pytest.mark.parametrize(("src", "cls", "message", "where"), [
    ("print(joints(barm)[7]);", TypeMismatchError,
     "joints(barm) has 6 joints, counted from 1: there is no joint 7", "7"),
    ("print(joints(barm)[0]);", TypeMismatchError,
     "joints(barm) has 6 joints, counted from 1: there is no joint 0", "0"),
    ("joints j; j <- joints(1*deg, 2*deg); print(j[3]);", TypeMismatchError,
     "'j' has 2 joints, counted from 1: there is no joint 3", "3"),
    ("print(joints(barm)[1.5]);", TypeMismatchError, "an index is a whole number, not 1.5", "1.5"),
    ("print(joints(barm)[2*cm]);", DimensionError, "an index is a whole number, not a length (m)", "2*cm"),
    ("print(pos(barm)[1]);", TypeMismatchError,
     "'[...]' takes one entry of a joints value, not of a vector of length (m)", "pos(barm)"),
    ("scalar i; i <- 7; print(joints(barm)[i]);", ArithmeticFault,
     "this joints value has 6 joints, counted from 1: there is no joint 7", "joints(barm)[i]"),
    ("scalar i; i <- 1.5; print(joints(barm)[i]);", ArithmeticFault,
     "an index is a whole number, not 1.5", "joints(barm)[i]"),
])
def test_an_index_out_of_range(src, cls, message, where):
    e = error(src, cls)
    assert e.message == message and spanned(src, e) == where


# --- |J| -----------------------------------------------------------------------------------------


def test_the_magnitude_of_joints_is_the_largest_absolute_entry():
    assert run("print(|joints(barm)|, |joints(10*deg, -30*deg)|, |qd(barm)|);") == \
        "3.14159265 rad 0.523598776 rad 0 rad/s\n"


def test_a_monitor_on_the_fastest_joint():
    result = almove.Session().run("arm o = onelink from joints(0*deg);\n"
                                  "move o to joints(90*deg) on |qd(o)| > 10*deg/seconds do stop;\n"
                                  "print(|qd(o)| > 10*deg/seconds, joints(o)[1] < 90*deg);")
    assert result.output == "false true\n"
    (motion,) = result.plan.motions
    assert "stopped by a monitor" in motion.notes[-1]


def test_the_magnitude_of_joints_of_two_kinds():
    src = "arm s = stanford_arm; print(|qd(s)|);"
    e = error(src, DimensionError)
    assert e.message == ("|...| of joints is the largest of its entries, so they must have one dimension, but in "
                         "qd(s) joint 1 is an angular velocity (rad/s) and joint 3 a velocity (m/s)")
    assert e.hint == "take one joint, e.g. |qd(s)[1]|" and spanned(src, e) == "qd(s)"
    assert run("arm s = stanford_arm; print(|qd(s)[3]|);") == "0 m/s\n"
    # where the arm is known only when it runs, so is the check
    e = error("procedure p(arm a); print(|joints(a)|); arm s = stanford_arm; p(s);", RuntimeDimensionError)
    assert e.message.startswith("|...| of joints is the largest of its entries")


# --- arm parameters ------------------------------------------------------------------------------


def test_the_parser_reads_a_group_of_arm_parameters():
    (proc,) = parse("procedure go(arm a, b; frame f); move a to f;").body
    assert [(p.name.name, p.type) for p in proc.params] == [("a", TypeName.ARM), ("b", TypeName.ARM),
                                                            ("f", TypeName.FRAME)]
    assert isinstance(proc.params[0], Param)


def test_a_procedure_moves_the_arm_it_is_given():
    lines: list[str] = []
    session = almove.Session(write=lines.append, report=lines.append)
    run("units cm, deg;\n"
              "arm o = onelink from joints(0);\n"
              "arm p = planar2r from joints(0, 90);\n"
              "procedure turn(arm a; angle scalar q);\n"
              "begin move a to joints(q, joints(a)[2]); print(joints(a)); end;\n"
              "procedure one(arm a; angle scalar q); move a to joints(q);\n"
              "turn(p, 30); one(o, 45);", session)
    assert "".join(lines).splitlines() == ["move p (line 5): joint space, spline, 1 segment, 0.793 s",
                                "joints(0.523598776 rad, 1.57079633 rad)",
                                "move o (line 6): joint space, spline, 1 segment, 0.971 s"]
    assert session.arms["o"].q == pytest.approx([45 * DEG])


def test_an_arm_parameter_reads_as_its_tool_frame_and_takes_the_units_in_force():
    src = ("units cm;\n"
           "procedure lift(arm a; distance scalar h); move a to a + h*zhat linearly;\n"
           "distance scalar procedure height(arm a); return(pos(a) . zhat);\n"
           "distance scalar z0; z0 <- height(barm); lift(barm, 5); lift(arm, 5);\n"
           "print(abs(height(barm) - z0 - 10*cm) < 1e-9*m);")
    assert run(src).endswith("true\n")


def test_a_prismatic_joint_of_an_arm_parameter():
    session = almove.Session()
    run("units cm, deg; arm s = stanford_arm;"
        "procedure reach(arm a); move a to joints(0, 30, 60, 0, 45, 0); reach(s);", session)
    assert session.arms["s"].q[2] == pytest.approx(0.6)


@pytest.mark.parametrize(("src", "cls", "message"), [
    ("procedure go(arm a); print(a); frame f; f <- station; go(f);", TypeMismatchError,
     "'a' of 'go' is an arm, so it takes the name of an arm, not a frame"),
    ("procedure go(arm a); print(a); go(bhand);", TypeMismatchError,
     "'a' of 'go' is an arm, so it takes the name of an arm, not a hand"),
    ("procedure go(arm a); a <- station;", TypeMismatchError, "cannot assign to the arm 'a'"),
    ("procedure go(arm a); move a to here with velocity <= 2;", DimensionError,
     "with velocity needs an angular velocity (rad/s) or a velocity (m/s), but this is a bare number"),
    ("procedure go(arm a); move a to joints(1*seconds);", DimensionError,
     "joint 1 in the target takes an angle (rad) or a length (m), not a time (s)"),
])
def test_what_the_checker_finds_of_an_arm_parameter(src, cls, message):
    assert error(src, cls).message == message


def test_what_depends_on_the_model_is_checked_when_it_runs():
    e = error("procedure go(arm a); move a to joints(1*deg, 2*deg); go(barm);", JointLimitError)
    assert e.message == "the target has 2 joint values, but the arm has 6 joints"
