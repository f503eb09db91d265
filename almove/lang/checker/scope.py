"""Symbols and block scopes: what a name means where it is used, declared and looked up."""

from __future__ import annotations

import enum
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from ...errors import ClauseError, NameResolutionError, Span, TypeMismatchError
from ...values.dimension import DIMENSION_WORDS, DIMENSIONLESS, LENGTH, TIME, Dimension
from ...values.units import UNIT_WORDS
from .. import ast
from ..arms import ModelInfo
from .. import types as T
from ..types import KIND_OF_TYPE, Kind, SType
from .builtins import BUILTIN_FUNCTIONS
from .words import WORDS, suggest

if TYPE_CHECKING:
    from .moves import Mover


@dataclass
class Variable:
    kind: Kind
    dim: T.Dim | None  # None: a scalar or vector whose first assignment is yet to come
    span: Span | None = None
    constant: bool = False
    generation: int = 0
    dim_from: Span | None = None  # the first assignment that gave the variable its dimension
    arm: ModelInfo | None = None  # for an arm
    hand_of: str | None = None  # for a hand: the name of its arm
    entries: tuple[T.Dim, ...] | None = None  # for joints: each entry's dimension, if known

    @property
    def stype(self) -> SType:
        return SType(self.kind, self.dim, self.entries)


@dataclass
class Procedure:
    decl: ast.ProcDecl
    params: list[SType]
    result: SType | None
    generation: int = 0


Symbol = Variable | Procedure


@dataclass
class Scope:
    parent: Scope | None = None
    symbols: dict[str, Symbol] = field(default_factory=dict)
    units: dict[Dimension, tuple[str, float]] = field(default_factory=dict)

    def lookup(self, name: str) -> Symbol | None:
        scope: Scope | None = self
        while scope is not None:
            if name in scope.symbols:
                return scope.symbols[name]
            scope = scope.parent
        return None

    def unit(self, dim: Dimension) -> tuple[str, float] | None:
        scope: Scope | None = self
        while scope is not None:
            if dim in scope.units:
                return scope.units[dim]
            scope = scope.parent
        return None

    def visible_names(self) -> set[str]:
        names: set[str] = set()
        scope: Scope | None = self
        while scope is not None:
            names |= scope.symbols.keys()
            scope = scope.parent
        return names


def prelude_scope(default_arm: ModelInfo | None = None) -> Scope:
    """The predeclared names: unit words, constants and the default arm ``barm`` (with its
    hand ``bhand``)."""
    scope = Scope()
    for name, (_, dim) in UNIT_WORDS.items():
        scope.symbols[name] = Variable(Kind.SCALAR, dim, constant=True)
    for name in ("xhat", "yhat", "zhat", "x", "y", "z"):
        scope.symbols[name] = Variable(Kind.VECTOR, DIMENSIONLESS, constant=True)
    scope.symbols["nilvect"] = Variable(Kind.VECTOR, LENGTH, constant=True)
    scope.symbols["pi"] = Variable(Kind.SCALAR, DIMENSIONLESS, constant=True)
    scope.symbols["now"] = Variable(Kind.SCALAR, TIME, constant=True)  # the program clock [ext]
    scope.symbols["nilrot"] = Variable(Kind.ROT, None, constant=True)
    scope.symbols["niltrans"] = Variable(Kind.TRANS, None, constant=True)
    scope.symbols["station"] = Variable(Kind.FRAME, None, constant=True)
    if default_arm is not None:
        scope.symbols["barm"] = Variable(Kind.ARM, None, constant=True, arm=default_arm)
    scope.symbols["bhand"] = Variable(Kind.HAND, None, constant=True, hand_of="barm")
    return scope


class Use(enum.Enum):
    """What a statement does with a variable it names: the verb of its messages."""

    ASSIGN = "assign to"
    SIGNAL = "signal"
    WAIT = "wait on"
    AFFIX = "affix"
    UNFIX = "unfix"

    @property
    def example(self) -> ast.TypeName:
        """The type of a declaration to suggest for an unknown name."""
        return {Use.SIGNAL: ast.TypeName.EVENT, Use.WAIT: ast.TypeName.EVENT, Use.AFFIX: ast.TypeName.FRAME,
                Use.UNFIX: ast.TypeName.FRAME}.get(self, ast.TypeName.SCALAR)


@dataclass
class Context:
    """Where the checker is: inside which procedure, inside a monitor, inside a move (of
    which arm: ``here`` is its tool frame)."""

    procedure: Procedure | None = None
    in_monitor: bool = False
    moving: Mover | None = None


class Names:
    """Declaring and looking up names: what a name may be used as, with a did-you-mean hint
    for one that is not declared."""

    def _declare_symbol(self, ident: ast.Ident, symbol: Symbol, scope: Scope) -> None:
        existing = scope.symbols.get(ident.name)
        if existing is not None and existing.generation == self.generation:
            where = ""
            span = existing.span if isinstance(existing, Variable) else existing.decl.span
            if span is not None:
                where = f" (line {span.line})"
            raise NameResolutionError(f"'{ident.name}' is already declared in this block{where}",
                                      ident.span, hint="choose another name, or assign to the one declared")
        symbol.generation = self.generation
        scope.symbols[ident.name] = symbol

    def _dimension_word(self, word: ast.Ident | None, kind: Kind) -> Dimension | None:
        if word is None:
            return None
        if kind not in T.DIMENSIONED:
            raise TypeMismatchError(f"a dimension word such as '{word.name}' applies to scalars and "
                                    f"vectors, not to a {kind.value}", word.span)
        if word.name not in DIMENSION_WORDS:
            raise NameResolutionError(f"'{word.name}' is not a dimension word", word.span,
                                      hint=suggest(word.name, DIMENSION_WORDS, "dimension words are "
                                                    + ", ".join(DIMENSION_WORDS)))
        return DIMENSION_WORDS[word.name]

    def _declare(self, d: ast.Decl, scope: Scope) -> None:
        kind = KIND_OF_TYPE[d.type]
        dim = self._dimension_word(d.dimension, kind)
        for ident in d.names:
            self._declare_symbol(ident, Variable(kind, dim, ident.span), scope)

    def _lookup(self, ident: ast.Ident, scope: Scope, example: ast.TypeName = ast.TypeName.SCALAR) -> Symbol:
        symbol = scope.lookup(ident.name)
        if symbol is None:
            candidates = scope.visible_names() | set(BUILTIN_FUNCTIONS) | WORDS
            raise NameResolutionError(f"unknown name '{ident.name}'", ident.span,
                                      hint=suggest(ident.name, candidates,
                                                   f"declare it first, e.g. `{example.value} {ident.name};`"))
        return symbol

    def _variable(self, ident: ast.Ident, scope: Scope, use: Use) -> Variable:
        symbol = self._lookup(ident, scope, use.example)
        if isinstance(symbol, Procedure):
            raise NameResolutionError(f"cannot {use.value} '{ident.name}': it is a procedure", ident.span)
        if use is Use.ASSIGN:
            if symbol.kind in (Kind.ARM, Kind.HAND):
                raise TypeMismatchError(f"cannot assign to the {symbol.kind.value} '{ident.name}'",
                                        ident.span, hint="arms and hands move by move, open and close "
                                                         "statements")
            if symbol.constant:
                raise NameResolutionError(f"cannot assign to '{ident.name}': it is a predeclared constant",
                                          ident.span, hint=f"declare a variable of your own, e.g. "
                                                           f"`{symbol.kind.value} my_{ident.name};`")
            if symbol.kind is Kind.EVENT:
                raise TypeMismatchError(f"cannot assign to the event '{ident.name}'", ident.span,
                                        hint="events change only by signal and wait")
        return symbol

    def _is_arm(self, ident: ast.Ident, scope: Scope) -> bool:
        var = scope.lookup(ident.name)
        return isinstance(var, Variable) and var.kind is Kind.ARM

    def _frame_variable(self, ident: ast.Ident, scope: Scope, use: Use) -> Variable:
        var = self._variable(ident, scope, use)
        if var.kind in (Kind.ARM, Kind.HAND):
            raise TypeMismatchError(f"the part of an affixment is a frame variable; '{ident.name}' is "
                                    f"{'an arm' if var.kind is Kind.ARM else 'a hand'}", ident.span,
                                    hint="affix the part to the arm: `affix part to barm;`")
        if var.kind is not Kind.FRAME or var.constant:
            raise TypeMismatchError(f"only frame variables can be affixed; '{ident.name}' is "
                                    f"{'a constant' if var.constant else var.stype.describe()}", ident.span)
        return var

    def _procedure(self, ident: ast.Ident, scope: Scope) -> Procedure:
        symbol = scope.lookup(ident.name)
        if symbol is None and ident.name in BUILTIN_FUNCTIONS:
            raise ClauseError(f"'{ident.name}' is a function: its value must be used", ident.span,
                              hint=f"assign it, e.g. `s <- {ident.name}(...)`, or print it")
        symbol = symbol or self._lookup(ident, scope)
        if not isinstance(symbol, Procedure):
            raise NameResolutionError(f"'{ident.name}' is a variable, not a procedure", ident.span,
                                      hint="assignment is written '<-'")
        return symbol
