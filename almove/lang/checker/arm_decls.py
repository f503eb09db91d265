"""Arm declarations and the joints of arms: a value for every joint, of each joint's dimension."""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Protocol

from ...errors import (ClauseError, DimensionError, ModelError, NameResolutionError, Span,
                       TypeMismatchError, UnsupportedError)
from ...values.dimension import ANGLE, DIMENSIONLESS, LENGTH, TIME, Dimension
from .. import ast
from ..types import ANY, Kind
from .scope import Context, Scope, Variable
from .words import counted, suggest


@dataclass(frozen=True)
class ArmInfo:
    """What the checker knows of an arm's model: the dimension of each joint (an angle for a
    revolute joint, a length for a prismatic one) and the model's own parameters."""

    model: str
    joint_dims: tuple[Dimension, ...]
    parameters: dict[str, Dimension]

    @property
    def dof(self) -> int:
        return len(self.joint_dims)


class ModelCatalog(Protocol):
    def describe(self, model: str, urdf: tuple[str, str | None] | None = None) -> ArmInfo:
        """Raises ModelError for an unknown model or a URDF that does not load."""


def _arm_argument(e: ast.Construct, scope: Scope) -> Variable | None:
    """The arm of ``joints(ARM)``, or None when the construct lists joint values."""
    if len(e.args) == 1 and isinstance(e.args[0], ast.Name):
        var = scope.lookup(e.args[0].name)
        if isinstance(var, Variable) and var.kind is Kind.ARM:
            return var
    return None


class ArmDeclarations:
    """``arm NAME = MODEL(...) [at F] [from J]``, and values given per joint of an arm."""

    def _arm(self, ident: ast.Ident, scope: Scope) -> Variable:
        var = self._lookup(ident, scope)
        if not isinstance(var, Variable) or var.kind is not Kind.ARM:
            raise TypeMismatchError(f"'{ident.name}' is not an arm", ident.span,
                                    hint="declare one with `arm NAME = MODEL;` (`almove robots` "
                                         "lists the models)")
        return var

    def _hand_arm(self, hand: Variable, span: Span | None, scope: Scope) -> None:
        owner = scope.lookup(hand.hand_of or "")
        if not isinstance(owner, Variable) or owner.kind is not Kind.ARM:
            raise NameResolutionError(f"this hand belongs to '{hand.hand_of}', and there is no arm "
                                      f"'{hand.hand_of}'", span)

    def _arm_decl(self, s: ast.ArmDecl, scope: Scope, ctx: Context) -> ast.Stmt:
        if self.models is None:
            raise UnsupportedError("this checker has no arm models", s.span)
        args = list(s.args)
        urdf = None
        if s.model.name == "urdf":
            urdf, args = self._urdf_args(s, args)
        elif any(a.name is None for a in args):
            raise TypeMismatchError(f"the parameters of {s.model.name} are named, as in "
                                    f"{s.model.name}(vmax = 2*rad/seconds)", s.model.span)
        try:
            info = self.models.describe(s.model.name, urdf)
        except ModelError as e:
            e.span = e.span or (s.model.span if urdf is None else s.args[0].span)
            raise
        checked: list[ast.ModelArg] = []
        if urdf is not None:
            path = ast.String(urdf[0], span=s.args[0].span)
            checked.append(ast.ModelArg(None, path, span=s.args[0].span))
            if urdf[1] is not None:
                tip = next(a for a in s.args if a.name is not None and a.name.name == "tip")
                checked.append(replace(tip, value=ast.String(urdf[1], span=tip.value.span)))
        seen: set[str] = set()
        for arg in args:
            name = arg.name.name
            if name in seen:
                raise ClauseError(f"the parameter '{name}' is given twice", arg.span)
            seen.add(name)
            checked.append(replace(arg, value=self._model_parameter(name, arg, info, scope, ctx)))
        at = s.at
        if at is not None:
            at, st = self._expr(at, scope, ctx)
            self._expect_kind(at, st, (Kind.FRAME,), "the base ('at') of an arm",
                              hint="a frame in the station, e.g. frame(nilrot, vector(0, 0, 0.5)*m)")
        start = s.start
        if start is not None:
            start = self._per_joint(start, scope, ctx, info.joint_dims, f"the start of arm '{s.name.name}'",
                                    joints_only=True)
        self._declare_symbol(s.name, Variable(Kind.ARM, None, s.name.span, constant=True, arm=info), scope)
        if s.name.name == "yarm":  # AL's second arm and its hand
            scope.symbols["yhand"] = Variable(Kind.HAND, None, s.name.span, constant=True, hand_of="yarm",
                                              generation=self.generation)
        return replace(s, args=tuple(checked), at=at, start=start)

    def _urdf_args(self, s: ast.ArmDecl, args: list[ast.ModelArg]):
        if not args or args[0].name is not None:
            raise TypeMismatchError('urdf(...) needs the file first: urdf("robot.urdf", tip = "tool0")',
                                    s.model.span)
        path = str(self.base_dir / args[0].value.value)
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

    def _model_parameter(self, name: str, arg: ast.ModelArg, info: ArmInfo, scope: Scope,
                         ctx: Context) -> ast.Expr:
        what = f"the parameter '{name}'"
        if name in ("qmin", "qmax"):
            return self._per_joint(arg.value, scope, ctx, info.joint_dims, what)
        if name == "vmax":
            return self._per_joint(arg.value, scope, ctx, tuple(d / TIME for d in info.joint_dims), what)
        if name == "amax":
            return self._per_joint(arg.value, scope, ctx, tuple(d / TIME**2 for d in info.joint_dims), what)
        dims = {"hand_max": LENGTH, **info.parameters}
        if name not in dims:
            known = ["qmin", "qmax", "vmax", "amax", *dims]
            raise NameResolutionError(f"{info.model} has no parameter '{name}'", arg.name.span,
                                      hint=suggest(name, known, "its parameters are " + ", ".join(known)))
        value, st = self._expr(arg.value, scope, ctx)
        self._expect_kind(value, st, (Kind.SCALAR,), what)
        return self._agree(value, st, dims[name], what)

    def _per_joint(self, e: ast.Expr, scope: Scope, ctx: Context, dims: tuple[Dimension, ...],
                   what: str, joints_only: bool = False) -> ast.Expr:
        """A value for every joint: one scalar for all (when the joints are alike) or
        ``joints(...)`` with one entry per joint, each of its joint's dimension."""
        if isinstance(e, ast.Construct) and e.type is ast.TypeName.JOINTS:
            source = _arm_argument(e, scope)
            if source is not None:
                if source.arm.dof != len(dims):
                    raise TypeMismatchError(f"{what} needs {counted(len(dims), 'joint value')}, but "
                                            f"joints({e.args[0].name}) has {source.arm.dof}", e.span)
                return e
            if len(e.args) != len(dims):
                raise TypeMismatchError(f"{what} needs {counted(len(dims), 'joint value')} (one per "
                                        f"joint), not {len(e.args)}", e.span)
            entries = []
            for i, (arg, dim) in enumerate(zip(e.args, dims)):
                arg, st = self._expr(arg, scope, ctx)
                self._expect_kind(arg, st, (Kind.SCALAR,), f"joint value {i + 1}")
                kind = "revolute" if dim == ANGLE else "prismatic" if dim == LENGTH else None
                label = f"joint {i + 1}{f' ({kind})' if kind else ''} in {what}"
                if kind and st.dim not in (dim, DIMENSIONLESS, ANY):
                    raise DimensionError(f"{label} takes {dim.describe()}, not {st.describe()}", arg.span,
                                         hint="a revolute joint takes an angle, a prismatic one a length")
                entries.append(self._agree(arg, st, dim, label))
            return replace(e, args=tuple(entries))
        value, st = self._expr(e, scope, ctx)
        if st.kind is Kind.JOINTS:
            return value  # its entries are checked against the joints when it runs
        if joints_only or st.kind is not Kind.SCALAR:
            raise TypeMismatchError(f"{what} must be {'' if joints_only else 'a scalar or '}joints(...), "
                                    f"not {st.describe()}", value.span)
        if len(set(dims)) > 1:
            raise TypeMismatchError(f"{what}: this arm has revolute and prismatic joints, so give one "
                                    "value per joint", value.span, hint="write joints(v1, v2, ...)")
        return self._agree(value, st, dims[0], what)
