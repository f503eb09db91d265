"""The built-in functions: sin, pos, hand, qd, ..."""

from __future__ import annotations

import enum
from dataclasses import replace
from typing import TYPE_CHECKING

from ...errors import DimensionError, TypeMismatchError
from ...values.dimension import ANGLE, DIMENSIONLESS, LENGTH, TIME
from .. import ast
from .. import types as T
from ..types import ANY, Kind, SType

if TYPE_CHECKING:
    from .scope import Context, Scope


class Builtin(enum.Enum):
    """The built-in functions (docs/language.md, "Operators and functions"; docs/robots.md)."""

    SIN = "sin"
    COS = "cos"
    TAN = "tan"
    ASIN = "asin"
    ACOS = "acos"
    ATAN2 = "atan2"
    SQRT = "sqrt"
    ABS = "abs"
    MIN = "min"
    MAX = "max"
    POS = "pos"
    ORIENT = "orient"
    AXIS = "axis"
    ANGLE = "angle"
    INV = "inv"
    CROSS = "cross"
    UNIT = "unit"
    HAND = "hand"
    QD = "qd"
    QDD = "qdd"


BUILTIN_FUNCTIONS = frozenset(b.value for b in Builtin)


class Builtins:
    """Calls of the built-in functions."""

    def _builtin(self, e: ast.Call, name: str, scope: Scope, ctx: Context) -> tuple[ast.Expr, SType]:
        S, V = Kind.SCALAR, Kind.VECTOR
        fn = Builtin(name)
        match fn:
            case Builtin.HAND | Builtin.QD | Builtin.QDD:
                return self._arm_function(e, fn, scope)
            case Builtin.MIN | Builtin.MAX:
                return self._extreme(e, name, scope, ctx)
            case Builtin.ATAN2:
                (y, yt), (x, xt) = self._args(e, scope, ctx, 2, name)
                self._expect_kind(y, yt, (S,), "each argument of atan2")
                self._expect_kind(x, xt, (S,), "each argument of atan2")
                y, x, _ = self._unify(y, yt, x, xt, "take atan2 of")
                return replace(e, args=(y, x)), T.scalar(ANGLE)
            case Builtin.CROSS:
                (v, vt), (w, wt) = self._args(e, scope, ctx, 2, name)
                self._expect_kind(v, vt, (V,), "each argument of cross")
                self._expect_kind(w, wt, (V,), "each argument of cross")
                return replace(e, args=(v, w)), T.vector(T.dim_mul(vt.dim, wt.dim))
        ((a, at),) = self._args(e, scope, ctx, 1, name)
        match fn:
            case Builtin.SIN | Builtin.COS | Builtin.TAN:
                self._expect_kind(a, at, (S,), f"the argument of {name}")
                if at.dim == DIMENSIONLESS:
                    # A bare number is in the angle unit of `units`, else in radians.
                    a = ast.Coerce(a, ANGLE, self._unit(ANGLE, scope) or 1.0, span=a.span)
                else:
                    a = self._agree(a, at, ANGLE, f"the argument of {name}")
                return replace(e, args=(a,)), T.scalar(DIMENSIONLESS)
            case Builtin.ASIN | Builtin.ACOS:
                self._expect_kind(a, at, (S,), f"the argument of {name}")
                a = self._agree(a, at, DIMENSIONLESS, f"the argument of {name}")
                return replace(e, args=(a,)), T.scalar(ANGLE)
            case Builtin.SQRT:
                self._expect_kind(a, at, (S,), "the argument of sqrt")
                if at.dim is ANY:
                    return replace(e, args=(a,)), T.scalar(ANY)
                root = at.dim.root(2)
                if root is None:
                    raise DimensionError(f"the square root of {at.describe()} has no dimension", a.span)
                return replace(e, args=(a,)), T.scalar(root)
            case Builtin.ABS:
                self._expect_kind(a, at, (S,), "the argument of abs")
                return replace(e, args=(a,)), at
            case Builtin.POS | Builtin.ORIENT:
                self._expect_kind(a, at, (Kind.FRAME, Kind.TRANS), f"the argument of {name}")
                return replace(e, args=(a,)), T.vector(LENGTH) if fn is Builtin.POS else T.ROT
            case Builtin.AXIS | Builtin.ANGLE:
                self._expect_kind(a, at, (Kind.ROT,), f"the argument of {name}",
                                  hint=f"{name}(orient(f)) for a frame f")
                return replace(e, args=(a,)), T.vector(DIMENSIONLESS) if fn is Builtin.AXIS else T.scalar(ANGLE)
            case Builtin.INV:
                self._expect_kind(a, at, (Kind.FRAME, Kind.TRANS, Kind.ROT), "the argument of inv")
                return replace(e, args=(a,)), at
            case Builtin.UNIT:
                self._expect_kind(a, at, (V,), "the argument of unit")
                return replace(e, args=(a,)), T.vector(DIMENSIONLESS)
        raise AssertionError(fn)

    def _arm_function(self, e: ast.Call, fn: Builtin, scope: Scope) -> tuple[ast.Expr, SType]:
        """``hand(A)``; ``qd(A)``, ``qdd(A)``: the arm's joint rates and accelerations now [ext]."""
        name = fn.value
        if len(e.args) != 1 or not isinstance(e.args[0], ast.Name):
            raise TypeMismatchError(f"{name}(...) takes the name of an arm", e.span,
                                    hint=f"for example {name}(barm)")
        arm = self._arm(ast.Ident(e.args[0].name, span=e.args[0].span), scope).arm
        if fn is Builtin.HAND:
            return e, SType(Kind.HAND)
        per = 1 if fn is Builtin.QD else 2
        return e, T.joints(None if arm is None else tuple(d / TIME**per for d in arm.joint_dims))

    def _extreme(self, e: ast.Call, name: str, scope: Scope, ctx: Context) -> tuple[ast.Expr, SType]:
        """``min(a, ...)``, ``max(a, ...)``: scalars of one dimension."""
        args = self._args(e, scope, ctx, None, name)
        if not args:
            raise TypeMismatchError(f"{name} needs at least one argument", e.span)
        first, ft = args[0]
        self._expect_kind(first, ft, (Kind.SCALAR,), f"each argument of {name}")
        out, dim = [first], ft.dim
        for a, st in args[1:]:
            self._expect_kind(a, st, (Kind.SCALAR,), f"each argument of {name}")
            _, a, dim = self._unify(first, T.scalar(dim), a, st, f"take the {name} of")
            out.append(a)
        out = [self._agree(a, st, dim, f"each argument of {name}") for a, (_, st) in zip(out, args)]
        return replace(e, args=tuple(out)), T.scalar(dim)
