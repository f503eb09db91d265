"""Arm declarations, read once: ``arm NAME = MODEL(...) [at F] [from J]`` (docs/robots.md).

:func:`read_arm` reads what a declaration says of its arm's model (the model's name, a URDF
file and its tip, the named parameters) into an :class:`ArmSpec`, and raises the static errors
of its shape. The checker describes the model through a :class:`ModelCatalog` and checks the
parameters' expressions; the checked declaration carries the checked spec
(:attr:`~almove.lang.ast.ArmDecl.spec`), and the interpreter only evaluates its expressions and
builds the arm.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

from ..errors import ClauseError, Span, TypeMismatchError
from ..values.dimension import Dimension
from . import ast


@dataclass(frozen=True)
class ModelInfo:
    """What a model catalog knows of a model: the dimension of each joint (an angle for a
    revolute joint, a length for a prismatic one) and the model's own parameters."""

    model: str
    joint_dims: tuple[Dimension, ...]
    parameters: dict[str, Dimension]

    @property
    def dof(self) -> int:
        return len(self.joint_dims)


class ModelCatalog(Protocol):
    def describe(self, model: str, urdf: tuple[str, str | None] | None = None,
                 span: Span | None = None) -> ModelInfo:
        """Raises ModelError, at ``span``, for an unknown model or a URDF that does not load."""


class Limit(enum.Enum):
    """The limits every arm's declaration may set, one value per joint."""

    QMIN = "qmin"
    QMAX = "qmax"
    VMAX = "vmax"
    AMAX = "amax"

    @property
    def per(self) -> int:
        """How many times the limit is per second: 0 for positions, 1 for rates, 2 for
        accelerations."""
        return {Limit.VMAX: 1, Limit.AMAX: 2}.get(self, 0)


_LIMITS = {limit.value: limit for limit in Limit}


@dataclass(frozen=True)
class Setting:
    """A named parameter of an arm's model: a limit, ``hand_max``, or a parameter of the
    model's own (``l1`` of planar2r)."""

    name: str
    value: ast.Expr
    limit: Limit | None
    span: Span | None = None
    name_span: Span | None = None


@dataclass(frozen=True)
class ArmSpec:
    """What an arm declaration says of its model. ``urdf`` is (the file, resolved against the
    program's directory; the tip frame or None) for a URDF arm; ``settings`` are the named
    parameters in the order given; ``info`` is the model as the catalog describes it (set by
    the checker)."""

    model: str
    urdf: tuple[str, str | None] | None = None
    settings: tuple[Setting, ...] = ()
    #: Where a problem with the model itself is reported: its name, or the URDF file name.
    model_span: Span | None = None
    #: Where a problem with the parameters is reported: the parameters, or the declaration.
    span: Span | None = None
    info: ModelInfo | None = None


def read_arm(s: ast.ArmDecl, base_dir: Path) -> ArmSpec:
    """The model of the declaration ``s``; relative URDF paths are in ``base_dir``."""
    args = list(s.args)
    urdf = None
    model_span = s.model.span
    if s.model.name == "urdf":
        urdf, args = _urdf(s, args, base_dir)
        model_span = s.args[0].span
    elif any(a.name is None for a in args):
        raise TypeMismatchError(f"the parameters of {s.model.name} are named, as in "
                                f"{s.model.name}(vmax = 2*rad/seconds)", s.model.span)
    settings: list[Setting] = []
    for arg in args:
        name = arg.name.name
        if any(setting.name == name for setting in settings):
            raise ClauseError(f"the parameter '{name}' is given twice", arg.span)
        settings.append(Setting(name, arg.value, _LIMITS.get(name), arg.span, arg.name.span))
    named = [a for a in s.args if a.name is not None]
    span = named[0].span.to(named[-1].span) if named and named[0].span else s.span
    return ArmSpec(s.model.name, urdf, tuple(settings), model_span, span)


def _urdf(s: ast.ArmDecl, args: list[ast.ModelArg], base_dir: Path
          ) -> tuple[tuple[str, str | None], list[ast.ModelArg]]:
    """``urdf("file", tip = "frame", ...)``: (the file, the tip) and the other parameters."""
    if not args or args[0].name is not None:
        raise TypeMismatchError('urdf(...) needs the file first: urdf("robot.urdf", tip = "tool0")',
                                s.model.span)
    path = str(base_dir / args[0].value.value)
    rest, tip = [], None
    for arg in args[1:]:
        if arg.name is None:
            raise TypeMismatchError("urdf(...) takes one file name", arg.span)
        if arg.name.name == "tip":
            if tip is not None:
                raise ClauseError("the parameter 'tip' is given twice", arg.span)
            if not isinstance(arg.value, ast.String):
                raise TypeMismatchError('the tip of a URDF arm is the name of a frame, a string: '
                                        'tip = "tool0"', arg.value.span)
            tip = arg.value.value
        else:
            rest.append(arg)
    return (path, tip), rest
