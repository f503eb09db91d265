"""Dimensions: values that must agree, and bare numbers that take the unit of a ``units`` statement."""

from __future__ import annotations

from ...errors import DimensionError, TypeMismatchError
from ...values.dimension import ANGLE, DIMENSIONLESS, LENGTH, TIME, Dimension
from ...values.units import UNIT_WORDS, UNITS_STATEMENT_DIMENSIONS
from .. import ast
from .. import types as T
from ..types import ANY, Kind, SType
from .scope import Scope


_UNIT_EXAMPLE = {LENGTH: ("cm", "2*cm"), ANGLE: ("deg", "30*deg")}


def _unit_word(dim: Dimension) -> str:
    for word, (factor, d) in UNIT_WORDS.items():
        if d == dim and factor == 1.0:
            return word
    return "seconds" if dim == TIME else dim.si_unit()


def _hint_for(dim: T.Dim) -> str | None:
    if not isinstance(dim, Dimension) or dim.is_dimensionless:
        return None
    return f"write it with a unit, as `{example(dim)}`"


def example(dim: Dimension) -> str:
    """A value of dimension ``dim`` written with unit words: `2*deg/seconds^2`."""
    if dim in _UNIT_EXAMPLE:
        return _UNIT_EXAMPLE[dim][1]
    words = (("kg", dim.mass), ("cm", dim.length), ("deg", dim.angle), ("seconds", dim.time))
    num = [w if e == 1 else f"{w}^{e}" for w, e in words if e > 0]
    den = [w if e == -1 else f"{w}^{-e}" for w, e in words if e < 0]
    text = "2*" + ("*".join(num) if num else "1")
    if den:
        text += "/" + ("/".join(den))
    return text


class Dimensions:
    """Dimensions that must agree; a bare number where a length or an angle is needed takes
    the unit of the ``units`` statement in force (a :class:`~almove.lang.ast.Coerce` node)."""

    def _unit(self, dim: Dimension, scope: Scope) -> float | None:
        unit = scope.unit(dim) if dim in UNITS_STATEMENT_DIMENSIONS else None
        return unit[1] if unit else None

    def _bare(self, e: ast.Expr, target: Dimension, what: str, message: str | None = None) -> ast.Expr:
        """A dimensionless ``e`` where ``target`` is needed: scaled by the unit in force."""
        unit = self._unit(target, self._scope)
        if unit is None:
            word, example = _UNIT_EXAMPLE.get(target, (None, None))
            if word and isinstance(e, ast.Construct) and e.type is ast.TypeName.VECTOR:
                example = f"vector(...)*{word}"
            hint = (f"give it a unit, as `{example}`, or say which unit bare numbers are in: "
                    f"`units {word};`") if word else f"give it a unit, e.g. `*{_unit_word(target)}`"
            raise DimensionError(message or f"{what} needs {target.describe()}, but this is a bare number",
                                 e.span, hint=hint)
        return ast.Coerce(e, target, unit, span=e.span)

    def _agree(self, e: ast.Expr, st: SType, target: T.Dim | None, what: str) -> ast.Expr:
        """``e`` (of type ``st``) where a value of dimension ``target`` is needed."""
        if target is None or st.dim == target:
            return e
        if st.dim is ANY or target is ANY:
            if target is not ANY and target in UNITS_STATEMENT_DIMENSIONS:
                return ast.Coerce(e, target, self._unit(target, self._scope), span=e.span)
            return e
        if st.dim == DIMENSIONLESS and target in UNITS_STATEMENT_DIMENSIONS:
            return self._bare(e, target, what)
        raise DimensionError(f"{what} is {SType(st.kind, target).describe()}, but this is "
                             f"{st.describe()}", e.span,
                             hint=_hint_for(target) if st.dim == DIMENSIONLESS else None)

    def _require(self, e: ast.Expr, st: SType, kind: Kind, dim: Dimension, what: str) -> ast.Expr:
        self._expect_kind(e, st, (kind,), what)
        if st.dim == DIMENSIONLESS and dim not in UNITS_STATEMENT_DIMENSIONS:
            raise DimensionError(f"{what} needs {dim.describe()}, but this is a bare number", e.span,
                                 hint=f"give it a unit, e.g. `{example(dim)}`")
        return self._agree(e, st, dim, what)

    def _unify(self, left: ast.Expr, lt: SType, right: ast.Expr, rt: SType, verb: str
               ) -> tuple[ast.Expr, ast.Expr, T.Dim]:
        """Two operands that must have one dimension (``+``, ``-``, comparisons, min, max)."""
        if lt.dim == rt.dim:
            return left, right, lt.dim
        if lt.dim is ANY or rt.dim is ANY:
            return left, right, ANY
        if lt.dim == DIMENSIONLESS and rt.dim in UNITS_STATEMENT_DIMENSIONS:
            message = f"cannot {verb} a bare number and {rt.describe()}"
            return self._bare(left, rt.dim, "", message), right, rt.dim
        if rt.dim == DIMENSIONLESS and lt.dim in UNITS_STATEMENT_DIMENSIONS:
            message = f"cannot {verb} {lt.describe()} and a bare number"
            return left, self._bare(right, lt.dim, "", message), lt.dim
        raise DimensionError(f"cannot {verb} {lt.describe()} and {rt.describe()}",
                             left.span.to(right.span) if left.span else None,
                             hint="both sides must have the same dimension")

    def _expect_kind(self, e: ast.Expr, st: SType, kinds: tuple[Kind, ...], what: str,
                     hint: str | None = None) -> None:
        if st.kind not in kinds:
            wanted = " or ".join(k.value for k in kinds)
            raise TypeMismatchError(f"{what} must be a {wanted}, not {st.describe()}", e.span, hint=hint)
