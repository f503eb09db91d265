"""The Session as the faces use it (almove/interp/session.py): errors located once, by the
session, as new objects; the bytes of a program file; the public accessors the REPL and the
validator's callers read."""

from __future__ import annotations

import pytest

import almove
from almove.errors import DimensionError, ExecutionError, SourceEncodingError, StaticError


def test_a_static_error_is_raised_as_a_located_copy_of_the_checker_s():
    with pytest.raises(DimensionError) as info:
        almove.Session().check("print(1*cm + 1*seconds);", filename="prog.al")
    error = info.value
    assert (error.filename, error.source) == ("prog.al", "print(1*cm + 1*seconds);")
    original = error.__cause__
    assert type(original) is DimensionError and original is not error
    assert (original.filename, original.source) == ("<string>", None)  # never changed once raised
    assert (original.message, original.span, original.hint) == (error.message, error.span, error.hint)


def test_a_runtime_error_carries_the_output_before_it_and_keeps_its_fields():
    with pytest.raises(ExecutionError) as info:
        almove.Session().run('print("before"); print(1/0);', filename="run.al")
    error = info.value
    assert (error.filename, error.output) == ("run.al", "before\n")
    assert error.__cause__.output == "" and error.__cause__.filename == "<string>"
    assert str(error).startswith("run.al:1:")


def test_the_bytes_of_a_program_file_are_decoded_by_the_session():
    session = almove.Session()
    assert session.run(b'\xef\xbb\xbfprint("caf\xc3\xa9");\n').output == "caf\u00e9\n"  # BOM dropped
    with pytest.raises(SourceEncodingError) as info:
        session.check(b'print("caf\xe9");\n', filename="latin1.al")
    error = info.value
    assert isinstance(error, StaticError) and error.filename == "latin1.al"
    assert error.source == 'print("caf\ufffd");\n'  # the line shown as best it decodes
    assert (error.span.line, error.span.column) == (1, 11)


def test_planned_holds_every_motion_of_every_run_in_order():
    session = almove.Session()
    assert session.planned.motions == ()
    session.run("arm a = onelink; move a to joints(30*deg) with duration = 1*seconds;")
    second = session.run("move a to joints(60*deg) with duration = 2*seconds;")
    assert [m.duration for m in session.planned.motions] == [1.0, 2.0]
    assert session.planned.motions[1:] == second.plan.motions  # a run's plan is its own motions


def test_models_gives_each_arm_s_model_with_its_limits():
    session = almove.Session()
    session.run("arm a = planar2r; move barm to here;")
    models = session.models
    assert list(models) == list(session.arms) and set(models) == {"a", "barm"}
    assert models["a"] is session.arms["a"].model and models["a"].dof == 2
    assert models["barm"].vmax.shape == (6,)


def test_names_are_the_declarations_and_the_predeclared_names():
    session = almove.Session()
    assert {"barm", "bhand", "cm", "deg"} <= session.names()
    assert "s" not in session.names()
    session.run("scalar s;")
    assert "s" in session.names()
    session.check("scalar t;")  # a check changes nothing
    assert "t" not in session.names()
