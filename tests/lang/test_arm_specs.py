"""Arm declarations read once (:mod:`almove.lang.arms`): the spec the checker checks and the
interpreter builds from, and the errors of a declaration's shape, each with its span."""

from __future__ import annotations

from pathlib import Path

import pytest

from almove.errors import (ArmParameterError, ClauseError, JointLimitError, ModelError, Span,
                           TypeMismatchError)
from almove.interp.models import ModelCatalog
from almove.lang import ast
from almove.lang.arms import ArmSpec, Limit, ModelInfo, read_arm
from almove.lang.checker import Checker
from almove.lang.parser import parse
from almove.values.dimension import ANGLE, LENGTH

SPAN = Span(3, 4, 3, 9, 20, 25)


def decl(src: str) -> ast.ArmDecl:
    (s,) = parse(src).body
    return s


def text(src: str, span: Span) -> str:
    return src[span.start:span.end]


def test_a_built_in_model_with_limits_and_parameters():
    src = "arm p = planar2r(l1 = 50*cm, vmax = 1*rad/seconds, hand_max = 5*cm)"
    spec = read_arm(decl(src), Path("."))
    assert (spec.model, spec.urdf, spec.info) == ("planar2r", None, None)
    assert [(s.name, s.limit) for s in spec.settings] == [("l1", None), ("vmax", Limit.VMAX), ("hand_max", None)]
    assert text(src, spec.model_span) == "planar2r"
    assert text(src, spec.span) == "l1 = 50*cm, vmax = 1*rad/seconds, hand_max = 5*cm"


def test_without_parameters_problems_are_reported_at_the_declaration():
    spec = read_arm(decl("arm a = onelink"), Path("."))
    assert spec.settings == () and spec.span == decl("arm a = onelink").span


def test_limits_count_their_seconds():
    assert [limit.per for limit in Limit] == [0, 0, 1, 2]


def test_a_urdf_file_is_found_beside_the_program_and_its_tip_is_read():
    src = 'arm u = urdf("cell/robot.urdf", vmax = 2*rad/seconds, tip = "tool0")'
    spec = read_arm(decl(src), Path("programs/arms"))
    assert spec.urdf == (str(Path("programs/arms/cell/robot.urdf")), "tool0")
    assert [s.name for s in spec.settings] == ["vmax"]
    assert text(src, spec.model_span) == '"cell/robot.urdf"'


@pytest.mark.parametrize(("src", "cls", "message", "where"), [
    ('arm a = onelink("x")', TypeMismatchError,
     "the parameters of onelink are named, as in onelink(vmax = 2*rad/seconds)", "onelink"),
    ("arm a = onelink(vmax = 1*rad/seconds, vmax = 2*rad/seconds)", ClauseError,
     "the parameter 'vmax' is given twice", "vmax = 2*rad/seconds"),
    ('arm u = urdf(tip = "tool0")', TypeMismatchError,
     'urdf(...) needs the file first: urdf("robot.urdf", tip = "tool0")', "urdf"),
    ('arm u = urdf("a.urdf", "b.urdf")', TypeMismatchError, "urdf(...) takes one file name", '"b.urdf"'),
    ('arm u = urdf("a.urdf", tip = "t", tip = "s")', ClauseError, "the parameter 'tip' is given twice",
     'tip = "s"'),
    ('arm u = urdf("a.urdf", tip = 3)', TypeMismatchError,
     'the tip of a URDF arm is the name of a frame, a string: tip = "tool0"', "3"),
])
def test_the_shape_of_a_declaration(src, cls, message, where):
    with pytest.raises(cls) as info:
        read_arm(decl(src), Path("."))
    assert type(info.value) is cls and info.value.message == message
    assert text(src, info.value.span) == where


def test_the_checked_declaration_carries_the_checked_spec():
    src = "units deg;\narm o = onelink(qmin = -45, vmax = 1*rad/seconds) from joints(30);"
    program = Checker(ModelCatalog(), "puma560").check(parse(src))
    spec = program.body[1].spec
    assert isinstance(spec, ArmSpec)
    assert spec.info == ModelInfo("onelink", (ANGLE,), {"l1": LENGTH})
    qmin = spec.settings[0].value  # the bare -45 in the `units` angle unit
    assert isinstance(qmin, ast.Coerce) and qmin.dim == ANGLE
    assert program.body[1].start.args[0].dim == ANGLE


def test_the_catalog_raises_model_errors_where_the_program_names_the_model(tmp_path):
    models = ModelCatalog()
    with pytest.raises(ModelError) as info:
        models.describe("pumma560", span=SPAN)
    assert info.value.span == SPAN and "did you mean 'puma560'?" in info.value.hint
    with pytest.raises(ModelError) as info:
        models.describe("urdf", (str(tmp_path / "missing.urdf"), None), SPAN)
    assert info.value.span == SPAN and info.value.message.startswith("no URDF file at")
    assert isinstance(info.value.__cause__, ModelError)  # the loader's, without a span


def test_building_raises_at_the_span_it_is_given():
    models = ModelCatalog()
    with pytest.raises(ArmParameterError) as info:
        models.build("planar2r", None, {"l1": -1.0}, {}, "p", SPAN)
    assert info.value.span == SPAN
    import numpy as np

    with pytest.raises(JointLimitError) as info:
        models.build("onelink", None, {}, {"qmin": np.array([1.0]), "qmax": np.array([0.5])}, "o", SPAN)
    assert info.value.span == SPAN
