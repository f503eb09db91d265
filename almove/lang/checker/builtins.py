"""The built-in functions: sin, pos, hand, qd, ..."""

from __future__ import annotations

from dataclasses import replace
from typing import TYPE_CHECKING

from ...errors import DimensionError, TypeMismatchError
from ...values.dimension import ANGLE, DIMENSIONLESS, LENGTH
from .. import ast
from .. import types as T
from ..types import ANY, Kind, SType

if TYPE_CHECKING:
    from .scope import Context, Scope


BUILTIN_FUNCTIONS = ("sin", "cos", "tan", "asin", "acos", "atan2", "sqrt", "abs", "min", "max",
                     "pos", "orient", "axis", "angle", "inv", "cross", "unit", "hand", "qd", "qdd")


class Builtins:
    """Calls of the built-in functions."""

    def _builtin(self, e: ast.Call, name: str, scope: Scope, ctx: Context) -> tuple[ast.Expr, SType]:
        S, V = Kind.SCALAR, Kind.VECTOR
        if name in ("hand", "qd", "qdd"):
            if len(e.args) != 1 or not isinstance(e.args[0], ast.Name):
                raise TypeMismatchError(f"{name}(...) takes the name of an arm", e.span,
                                        hint=f"for example {name}(barm)")
            self._arm(ast.Ident(e.args[0].name, span=e.args[0].span), scope)
            # qd(A), qdd(A): the arm's joint rates and accelerations now [ext]
            return e, SType(Kind.HAND) if name == "hand" else T.JOINTS
        if name in ("min", "max"):
            args = self._args(e, scope, ctx, None, name)
            if not args:
                raise TypeMismatchError(f"{name} needs at least one argument", e.span)
            first, ft = args[0]
            self._expect_kind(first, ft, (S,), f"each argument of {name}")
            out, dim = [first], ft.dim
            for a, st in args[1:]:
                self._expect_kind(a, st, (S,), f"each argument of {name}")
                _, a, dim = self._unify(first, T.scalar(dim), a, st, f"take the {name} of")
                out.append(a)
            out = [self._agree(a, st, dim, f"each argument of {name}") for a, (_, st) in zip(out, args)]
            return replace(e, args=tuple(out)), T.scalar(dim)
        if name == "atan2":
            (y, yt), (x, xt) = self._args(e, scope, ctx, 2, name)
            self._expect_kind(y, yt, (S,), "each argument of atan2")
            self._expect_kind(x, xt, (S,), "each argument of atan2")
            y, x, _ = self._unify(y, yt, x, xt, "take atan2 of")
            return replace(e, args=(y, x)), T.scalar(ANGLE)
        if name == "cross":
            (v, vt), (w, wt) = self._args(e, scope, ctx, 2, name)
            self._expect_kind(v, vt, (V,), "each argument of cross")
            self._expect_kind(w, wt, (V,), "each argument of cross")
            return replace(e, args=(v, w)), T.vector(T.dim_mul(vt.dim, wt.dim))
        ((a, at),) = self._args(e, scope, ctx, 1, name)
        if name in ("sin", "cos", "tan"):
            self._expect_kind(a, at, (S,), f"the argument of {name}")
            if at.dim == DIMENSIONLESS:
                # A bare number is in the angle unit of `units`, else in radians.
                a = ast.Coerce(a, ANGLE, self._unit(ANGLE, scope) or 1.0, span=a.span)
            else:
                a = self._agree(a, at, ANGLE, f"the argument of {name}")
            return replace(e, args=(a,)), T.scalar(DIMENSIONLESS)
        if name in ("asin", "acos"):
            self._expect_kind(a, at, (S,), f"the argument of {name}")
            a = self._agree(a, at, DIMENSIONLESS, f"the argument of {name}")
            return replace(e, args=(a,)), T.scalar(ANGLE)
        if name == "sqrt":
            self._expect_kind(a, at, (S,), "the argument of sqrt")
            if at.dim is ANY:
                return replace(e, args=(a,)), T.scalar(ANY)
            root = at.dim.root(2)
            if root is None:
                raise DimensionError(f"the square root of {at.describe()} has no dimension", a.span)
            return replace(e, args=(a,)), T.scalar(root)
        if name == "abs":
            self._expect_kind(a, at, (S,), "the argument of abs")
            return replace(e, args=(a,)), at
        if name in ("pos", "orient"):
            self._expect_kind(a, at, (Kind.FRAME, Kind.TRANS), f"the argument of {name}")
            return replace(e, args=(a,)), T.vector(LENGTH) if name == "pos" else T.ROT
        if name in ("axis", "angle"):
            self._expect_kind(a, at, (Kind.ROT,), f"the argument of {name}",
                              hint=f"{name}(orient(f)) for a frame f")
            return replace(e, args=(a,)), T.vector(DIMENSIONLESS) if name == "axis" else T.scalar(ANGLE)
        if name == "inv":
            self._expect_kind(a, at, (Kind.FRAME, Kind.TRANS, Kind.ROT), "the argument of inv")
            return replace(e, args=(a,)), at
        if name == "unit":
            self._expect_kind(a, at, (V,), "the argument of unit")
            return replace(e, args=(a,)), T.vector(DIMENSIONLESS)
        raise AssertionError(name)
