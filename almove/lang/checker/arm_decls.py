"""Arm declarations and the joints of arms: a value for every joint, of each joint's dimension."""

from __future__ import annotations

from dataclasses import replace

from ...errors import DimensionError, NameResolutionError, Span, TypeMismatchError, UnsupportedError
from ...values.dimension import ANGLE, DIMENSIONLESS, LENGTH, TIME
from .. import ast
from ..arms import Limit, ModelInfo, Setting, read_arm
from ..types import ANY, Kind, SType
from .dimensions import example
from .scope import Context, Scope, Variable
from .words import counted, suggest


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
        spec = read_arm(s, self.base_dir)
        info = self.models.describe(spec.model, spec.urdf, spec.model_span)
        settings = tuple(replace(setting, value=self._model_parameter(setting, info, scope, ctx))
                         for setting in spec.settings)
        at = s.at
        if at is not None:
            at, st = self._expr(at, scope, ctx)
            self._expect_kind(at, st, (Kind.FRAME,), "the base ('at') of an arm",
                              hint="a frame in the station, e.g. frame(nilrot, vector(0, 0, 0.5)*m)")
        start = s.start
        if start is not None:
            start = self._per_joint(start, scope, ctx, info, 0, f"the start of arm '{s.name.name}'",
                                    joints_only=True)
        self._declare_symbol(s.name, Variable(Kind.ARM, None, s.name.span, constant=True, arm=info), scope)
        if s.name.name == "yarm":  # AL's second arm and its hand
            scope.symbols["yhand"] = Variable(Kind.HAND, None, s.name.span, constant=True, hand_of="yarm",
                                              generation=self.generation)
        return replace(s, at=at, start=start, spec=replace(spec, settings=settings, info=info))

    def _model_parameter(self, setting: Setting, info: ModelInfo, scope: Scope, ctx: Context) -> ast.Expr:
        name = setting.name
        what = f"the parameter '{name}'"
        if setting.limit is not None:
            return self._per_joint(setting.value, scope, ctx, info, setting.limit.per, what)
        dims = {"hand_max": LENGTH, **info.parameters}
        if name not in dims:
            known = [limit.value for limit in Limit] + list(dims)
            raise NameResolutionError(f"{info.model} has no parameter '{name}'", setting.name_span,
                                      hint=suggest(name, known, "its parameters are " + ", ".join(known)))
        value, st = self._expr(setting.value, scope, ctx)
        self._expect_kind(value, st, (Kind.SCALAR,), what)
        return self._agree(value, st, dims[name], what)

    def _per_joint(self, e: ast.Expr, scope: Scope, ctx: Context, info: ModelInfo | None, per: int,
                   what: str, joints_only: bool = False) -> ast.Expr:
        """A value for every joint of an arm of model ``info``, per second ``per`` times: one
        scalar for all (when the joints are alike) or ``joints(...)`` with one entry per joint,
        each of its joint's dimension. For an arm known only when the program runs (``info``
        None: a procedure's arm parameter) each entry is an angle or a length (per second
        ``per`` times), and the run checks them against the arm's joints."""
        dims = None if info is None else tuple(d / TIME**per for d in info.joint_dims)
        if isinstance(e, ast.Construct) and e.type is ast.TypeName.JOINTS:
            source = _arm_argument(e, scope)
            if source is not None:
                if dims is not None and source.arm is not None and source.arm.dof != len(dims):
                    raise TypeMismatchError(f"{what} needs {counted(len(dims), 'joint value')}, but "
                                            f"joints({e.args[0].name}) has {source.arm.dof}", e.span)
                return e
            if dims is None:
                return self._any_joints(replace(e, args=tuple(self._any_joint(a, i, per, what, scope, ctx)
                                                              for i, a in enumerate(e.args))), per)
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
            return self._joints_value(value, st, info, per, what)
        if joints_only or st.kind is not Kind.SCALAR:
            raise TypeMismatchError(f"{what} must be {'' if joints_only else 'a scalar or '}joints(...), "
                                    f"not {st.describe()}", value.span)
        if dims is None:
            return self._any_joint(value, None, per, what, scope, ctx)
        if len(set(dims)) > 1:
            raise TypeMismatchError(f"{what}: this arm has revolute and prismatic joints, so give one "
                                    "value per joint", value.span, hint="write joints(v1, v2, ...)")
        return self._agree(value, st, dims[0], what)

    def _joints_value(self, value: ast.Expr, st: SType, info: ModelInfo | None, per: int, what: str) -> ast.Expr:
        """A joints value (not written out as joints(...) here) where the joints of an arm of
        model ``info`` need values per second ``per`` times. Where the checker knows its
        entries, their number and dimensions must fit, and bare numbers take the unit of their
        joint from the ``units`` statement in force here, as in a joints(...) written here (a
        :class:`~almove.lang.ast.CoerceJoints` node)."""
        if info is None:
            return self._any_joints(value, per)
        dims = tuple(d / TIME**per for d in info.joint_dims)
        if st.entries is not None:
            name = f"'{value.name}'" if isinstance(value, ast.Name) else "this joints value"
            if len(st.entries) != len(dims):
                raise TypeMismatchError(f"{what} needs {counted(len(dims), 'joint value')} (one per joint), "
                                        f"but {name} has {len(st.entries)}", value.span)
            for i, (have, need) in enumerate(zip(st.entries, dims)):
                kind = "revolute" if need == ANGLE else "prismatic" if need == LENGTH else None
                label = f"joint {i + 1}{f' ({kind})' if kind else ''} in {what}"
                if have == DIMENSIONLESS and self._unit(need, self._scope) is None:
                    word = {ANGLE: "deg", LENGTH: "cm"}.get(need)
                    hint = (f"give the joint values units where they are written, e.g. joints(30*deg, 5*cm), "
                            f"or say which unit bare numbers are in: `units {word};`" if word else
                            f"write the values here, with units: joints({example(need)}, ...)")
                    raise DimensionError(f"{label} needs {need.describe()}, but {name} gives a bare number",
                                         value.span, hint=hint)
                if have not in (need, ANY, DIMENSIONLESS):
                    raise DimensionError(f"{label} takes {need.describe()}, but {name} gives {have.describe()}",
                                         value.span, hint="a revolute joint takes an angle, a prismatic one a length")
            if all(have == need for have, need in zip(st.entries, dims)):
                return value
        units = tuple((d, unit) for d in (ANGLE, LENGTH) if d in dims and (unit := self._unit(d, self._scope)))
        return ast.CoerceJoints(value, dims, units, span=value.span) if units else value

    def _any_joint(self, e: ast.Expr, i: int | None, per: int, what: str, scope: Scope, ctx: Context) -> ast.Expr:
        """Entry ``i`` of a value per joint (None: one scalar for every joint) for an arm known
        only when the program runs: an angle or a length, per second ``per`` times, or a bare
        position that takes the unit of its joint (see :meth:`_any_joints`)."""
        value, st = self._expr(e, scope, ctx)
        label = what if i is None else f"joint {i + 1} in {what}"
        self._expect_kind(value, st, (Kind.SCALAR,), label)
        angle, length = ANGLE / TIME**per, LENGTH / TIME**per
        if st.dim in (angle, length, ANY) or (st.dim == DIMENSIONLESS and per == 0):
            return value
        wanted = f"{angle.describe()} or {length.describe()}"
        if st.dim == DIMENSIONLESS:
            raise DimensionError(f"{label} needs {wanted}, but this is a bare number", value.span,
                                 hint=f"give it a unit, e.g. `{example(angle)}`")
        raise DimensionError(f"{label} takes {wanted}, not {st.describe()}", value.span)

    def _any_joints(self, value: ast.Expr, per: int) -> ast.Expr:
        """Joint positions for an arm known only when the program runs: bare entries take the
        unit of their joint's kind from the ``units`` statement in force here."""
        units = tuple((d, unit) for d in (ANGLE, LENGTH) if (unit := self._unit(d, self._scope)))
        return ast.CoerceJoints(value, None, units, span=value.span) if per == 0 and units else value
