"""Static checks: names, scopes, types and dimensions, before anything runs.

:class:`Checker` walks a parsed program in text order with ALGOL block scopes, gives every
expression a static type (:mod:`almove.lang.types`) and returns the program with
:class:`~almove.lang.ast.Coerce` nodes where a bare number takes the unit of a ``units``
statement. Every problem is a :class:`~almove.errors.StaticError` with the span of the
offending text; nothing runs until the whole program passes.

The dimension rule (LANGUAGE.md section 2): a scalar or vector declared with a dimension word
has that dimension; one declared without takes the dimension of the first value assigned to it
in the program text, and every later assignment must agree.
"""

from __future__ import annotations

import copy
import difflib
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Protocol

from ..errors import (ClauseError, DimensionError, ModelError, NameResolutionError, Span,
                      TypeMismatchError, UnsupportedError)
from ..values.dimension import ANGLE, DIMENSION_WORDS, DIMENSIONLESS, LENGTH, TIME, Dimension
from ..values.units import UNIT_WORDS, UNITS_STATEMENT_DIMENSIONS
from . import ast
from . import types as T
from .types import ANY, KIND_OF_TYPE, Kind, SType


# --- arms --------------------------------------------------------------------------------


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


# --- symbols -------------------------------------------------------------------------------


@dataclass
class Variable:
    kind: Kind
    dim: T.Dim | None  # None: a scalar or vector whose first assignment is yet to come
    span: Span | None = None
    constant: bool = False
    generation: int = 0
    dim_from: Span | None = None  # the first assignment that gave the variable its dimension
    arm: ArmInfo | None = None  # for an arm
    hand_of: str | None = None  # for a hand: the name of its arm

    @property
    def stype(self) -> SType:
        return SType(self.kind, self.dim)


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


def prelude_scope(default_arm: ArmInfo | None = None) -> Scope:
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


BUILTIN_FUNCTIONS = ("sin", "cos", "tan", "asin", "acos", "atan2", "sqrt", "abs", "min", "max",
                     "pos", "orient", "axis", "angle", "inv", "cross", "unit", "hand", "qd", "qdd")

#: Words a misspelt name may have meant, besides the names in scope.
_WORDS = {"print", "abort", "return", "pause", "signal", "wait", "affix", "unfix", "units", "move",
          "open", "close", "center", "procedure", "begin", "end", "cobegin", "coend", "while",
          "until", "step", "then", "else"} | {t.value for t in ast.TypeName}

_UNIT_EXAMPLE = {LENGTH: ("cm", "2*cm"), ANGLE: ("deg", "30*deg")}


@dataclass
class _Context:
    """Where the checker is: inside which procedure, inside a monitor, inside a move (of
    which arm: ``here`` is its tool frame)."""

    procedure: Procedure | None = None
    in_monitor: bool = False
    moving: Variable | None = None


#: Clauses of a move: name -> the relations it takes.
WITH_CLAUSES = {
    "duration": ("=", "<=", ">="), "speed_factor": ("=",), "velocity": ("=", "<="),
    "acceleration": ("=", "<="), "speed": ("=", "<="), "profile": ("=",), "synchronized": ("=",),
    "solver": ("=",), "departure": ("=",), "approach": ("=",), "blend": ("=",),
}
WHERE_ITEMS = {"duration": ("=",), "velocity": ("=",)}
PROFILES = ("spline", "cubic", "quintic", "lspb", "lspb_exact", "trapezoid", "poly434", "poly353", "time_optimal")
SOLVERS = ("ik", "rmrc")


class Checker:
    """Checks programs against one persistent global scope (a session's: the REPL's inputs
    see the declarations of earlier ones)."""

    def __init__(self, models: ModelCatalog | None = None, default_robot: str | None = None) -> None:
        """``models`` describes arm models; without it, programs cannot use arms.
        ``default_robot`` is the model of ``barm`` when a program declares no arm."""
        self.models = models
        default = models.describe(default_robot) if models is not None and default_robot else None
        self.globals = Scope(parent=prelude_scope(default))
        #: Where relative URDF paths are found: the program's directory.
        self.base_dir = Path(".")
        self.generation = 0
        # The scope of the expression being checked; coercions read the units in force there.
        self._scope = self.globals
        #: The span of the statement or expression being checked (where a nesting too deep to
        #: check is reported).
        self.current: Span | None = None

    # -- entry point
    def check(self, program: ast.Program, *, commit: bool = True) -> ast.Program:
        """Check ``program`` in the global scope. Its declarations stay in the scope if
        ``commit`` and the check passes; otherwise the scope is left as it was."""
        self.generation += 1
        saved_symbols = {k: copy.copy(v) for k, v in self.globals.symbols.items()}
        saved_units = dict(self.globals.units)
        try:
            body = self._stmts(program.body, self.globals, _Context())
        except BaseException:
            self.globals.symbols, self.globals.units = saved_symbols, saved_units
            raise
        if not commit:
            self.globals.symbols, self.globals.units = saved_symbols, saved_units
        return replace(program, body=body)

    # -- statements
    def _stmts(self, stmts: tuple[ast.Stmt, ...], scope: Scope, ctx: _Context) -> tuple[ast.Stmt, ...]:
        return tuple(self._stmt(s, scope, ctx) for s in stmts)

    def _stmt(self, s: ast.Stmt, scope: Scope, ctx: _Context) -> ast.Stmt:
        self.current = s.span
        match s:
            case ast.Decl():
                self._declare(s, scope)
                return s
            case ast.Assign(target, value):
                var = self._variable(target, scope, "assign to")
                value, st = self._expr(value, scope, ctx)
                return replace(s, value=self._assign_value(var, target, value, st))
            case ast.CallStmt(name, args):
                proc = self._procedure(name, scope)
                return replace(s, args=self._call_args(proc, name, args, s.span, scope, ctx))
            case ast.Print(args):
                return replace(s, args=tuple(self._printable(a, scope, ctx) for a in args))
            case ast.Abort(args):
                return replace(s, args=tuple(self._printable(a, scope, ctx) for a in args))
            case ast.Return(value):
                return self._return(s, value, scope, ctx)
            case ast.Units(units):
                for unit in units:
                    self._set_unit(unit, scope)
                return s
            case ast.Pause(duration):
                duration, st = self._expr(duration, scope, ctx)
                return replace(s, duration=self._require(duration, st, Kind.SCALAR, TIME, "pause"))
            case ast.Signal(event) | ast.Wait(event):
                var = self._variable(event, scope, "signal" if isinstance(s, ast.Signal) else "wait on")
                if var.kind is not Kind.EVENT:
                    raise TypeMismatchError(f"'{event.name}' is {var.stype.describe()}, not an event",
                                            event.span, hint=f"declare it with `event {event.name};`")
                return s
            case ast.Stop():
                if not ctx.in_monitor:
                    raise ClauseError("'stop' ends a motion, so it belongs in a monitor of a move "
                                      "statement", s.span,
                                      hint="write it as `move ... on CONDITION do stop;`; "
                                           "to end the program use abort(\"...\")")
                return s
            case ast.Affix(part, base, at, rigid):
                self._frame_variable(part, scope, "affix")
                if self._is_arm(base, scope):
                    if rigid:
                        raise ClauseError(f"a part affixed to the arm '{base.name}' can follow it, but the arm "
                                          "cannot follow the part: affix it nonrigidly", s.span,
                                          hint=f"to move the arm by the part, write `move {part.name} to F`")
                else:
                    self._frame_variable(base, scope, "affix")
                if part.name == base.name:
                    raise ClauseError(f"'{part.name}' cannot be affixed to itself", s.span)
                if at is not None:
                    at, st = self._expr(at, scope, ctx)
                    self._expect_kind(at, st, (Kind.TRANS,), "the 'at' of affix",
                                      hint="give the pose of the part relative to the base as a trans")
                return replace(s, at=at)
            case ast.Unfix(part, base):
                self._frame_variable(part, scope, "unfix")
                if not self._is_arm(base, scope):
                    self._frame_variable(base, scope, "unfix")
                return s
            case ast.ArmDecl():
                return self._arm_decl(s, scope, ctx)
            case ast.Move():
                return self._move(s, scope, ctx)
            case ast.Open(hand, opening) | ast.Close(hand, opening):
                hand, st = self._expr(hand, scope, ctx)
                word = "open" if isinstance(s, ast.Open) else "close"
                self._expect_kind(hand, st, (Kind.HAND,), f"what '{word}' moves",
                                  hint="a hand: bhand, or hand(ARM)")
                if opening is not None:
                    opening, ot = self._expr(opening, scope, ctx)
                    opening = self._require(opening, ot, Kind.SCALAR, LENGTH, "the opening of a hand")
                return replace(s, hand=hand, opening=opening)
            case ast.Center(arm):
                if not isinstance(arm, ast.Name):
                    raise TypeMismatchError("'center' takes the name of an arm", arm.span)
                self._arm(ast.Ident(arm.name, span=arm.span), scope)
                return s
            case ast.If(condition, then, otherwise):
                condition = self._condition(condition, scope, ctx, "if")
                then = self._stmt(then, Scope(scope), ctx)
                if otherwise is not None:
                    otherwise = self._stmt(otherwise, Scope(scope), ctx)
                return replace(s, condition=condition, then=then, otherwise=otherwise)
            case ast.While(condition, body):
                condition = self._condition(condition, scope, ctx, "while")
                return replace(s, condition=condition, body=self._stmt(body, Scope(scope), ctx))
            case ast.DoUntil(body, condition):
                inner = Scope(scope)
                body = self._stmts(body, inner, ctx)
                return replace(s, body=body, condition=self._condition(condition, inner, ctx, "until"))
            case ast.For():
                return self._for(s, scope, ctx)
            case ast.Block(body, label, end_label):
                if label is not None and end_label is not None and label.lower() != end_label.lower():
                    raise ClauseError(f'this block begins "{label}" but ends "{end_label}"', s.span,
                                      hint="the labels after begin and end must be the same")
                return replace(s, body=self._stmts(body, Scope(scope), ctx))
            case ast.Cobegin(branches):
                moved: dict[str, ast.Stmt] = {}
                for branch in branches:
                    for arm, where in _arms_moved(branch).items():
                        if arm in moved:
                            raise ClauseError(f"two branches of this cobegin move '{arm}' (lines "
                                              f"{moved[arm].span.line} and {where.span.line})", where.span,
                                              hint="an arm can do one thing at a time: move it in one branch")
                        moved[arm] = where
                return replace(s, branches=tuple(self._stmt(b, scope, ctx) for b in branches))
            case ast.ProcDecl():
                return self._procedure_decl(s, scope, ctx)
        raise AssertionError(f"unhandled statement {s!r}")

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
                                      hint=_suggest(word.name, DIMENSION_WORDS, "dimension words are "
                                                    + ", ".join(DIMENSION_WORDS)))
        return DIMENSION_WORDS[word.name]

    def _declare(self, d: ast.Decl, scope: Scope) -> None:
        kind = KIND_OF_TYPE[d.type]
        dim = self._dimension_word(d.dimension, kind)
        for ident in d.names:
            self._declare_symbol(ident, Variable(kind, dim, ident.span), scope)

    def _lookup(self, ident: ast.Ident, scope: Scope, kind: str = "scalar") -> Symbol:
        symbol = scope.lookup(ident.name)
        if symbol is None:
            candidates = scope.visible_names() | set(BUILTIN_FUNCTIONS) | _WORDS
            raise NameResolutionError(f"unknown name '{ident.name}'", ident.span,
                                      hint=_suggest(ident.name, candidates,
                                                    f"declare it first, e.g. `{kind} {ident.name};`"))
        return symbol

    def _variable(self, ident: ast.Ident, scope: Scope, action: str) -> Variable:
        symbol = self._lookup(ident, scope, "event" if action in ("signal", "wait on") else
                              "frame" if action in ("affix", "unfix") else "scalar")
        if isinstance(symbol, Procedure):
            raise NameResolutionError(f"cannot {action} '{ident.name}': it is a procedure", ident.span)
        if action == "assign to":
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

    def _frame_variable(self, ident: ast.Ident, scope: Scope, action: str) -> Variable:
        var = self._variable(ident, scope, action)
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

    def _assign_value(self, var: Variable, target: ast.Ident, value: ast.Expr, st: SType) -> ast.Expr:
        if st.kind is not var.kind:
            raise TypeMismatchError(f"cannot assign {st.describe()} to '{target.name}', which is "
                                    f"{var.stype.describe() if var.dim is not None or var.kind not in T.DIMENSIONED else 'a ' + var.kind.value}",
                                    value.span)
        if var.kind not in T.DIMENSIONED:
            return value
        if var.dim is None:
            var.dim = st.dim  # the dimension rule: the first assignment in the text decides
            var.dim_from = value.span
            return value
        if var.dim_from is not None and st.dim not in (var.dim, ANY, DIMENSIONLESS) and var.dim is not ANY:
            raise DimensionError(f"'{target.name}' is {var.stype.describe()}, but this is {st.describe()}",
                                 value.span, hint=f"'{target.name}' took its dimension from its first "
                                 f"assignment, on line {var.dim_from.line}; declare another variable "
                                 "for this value, or give the declaration a dimension word")
        return self._agree(value, st, var.dim, f"'{target.name}'")

    def _printable(self, e: ast.Expr, scope: Scope, ctx: _Context) -> ast.Expr:
        e, st = self._expr(e, scope, ctx)
        return e

    def _return(self, s: ast.Return, value: ast.Expr | None, scope: Scope, ctx: _Context) -> ast.Stmt:
        proc = ctx.procedure
        if proc is None:
            raise ClauseError("'return' outside a procedure", s.span)
        if proc.result is None:
            if value is not None:
                raise ClauseError(f"procedure '{proc.decl.name.name}' has no result type, so it "
                                  "returns no value", value.span,
                                  hint=f"declare it as `scalar procedure {proc.decl.name.name}` (or another type)")
            return s
        if value is None:
            raise ClauseError(f"'{proc.decl.name.name}' is a {proc.result.kind.value} procedure: "
                              "return needs a value", s.span, hint="write return(e)")
        value, st = self._expr(value, scope, ctx)
        if st.kind is not proc.result.kind:
            raise TypeMismatchError(f"'{proc.decl.name.name}' returns a {proc.result.kind.value}, "
                                    f"not {st.describe()}", value.span)
        if proc.result.kind in T.DIMENSIONED:
            if proc.result.dim is None:
                proc.result = SType(proc.result.kind, st.dim)
            else:
                value = self._agree(value, st, proc.result.dim, f"the result of '{proc.decl.name.name}'")
        return replace(s, value=value)

    def _set_unit(self, unit: ast.Ident, scope: Scope) -> None:
        if unit.name not in UNIT_WORDS:
            raise NameResolutionError(f"'{unit.name}' is not a unit word", unit.span,
                                      hint=_suggest(unit.name, UNIT_WORDS, "for example `units cm, deg;`"))
        factor, dim = UNIT_WORDS[unit.name]
        if dim not in UNITS_STATEMENT_DIMENSIONS:
            raise DimensionError(f"'units' sets the unit of bare lengths and angles; '{unit.name}' is "
                                 f"{dim.describe()}", unit.span, hint="for example `units cm, deg;`")
        scope.units[dim] = (unit.name, factor)

    def _condition(self, e: ast.Expr, scope: Scope, ctx: _Context, where: str) -> ast.Expr:
        e, st = self._expr(e, scope, ctx)
        if st.kind is not Kind.BOOLEAN:
            raise TypeMismatchError(f"the condition of '{where}' must be true or false, not "
                                    f"{st.describe()}", e.span, hint="compare it, e.g. `d > 2*cm`")
        return e

    def _for(self, s: ast.For, scope: Scope, ctx: _Context) -> ast.Stmt:
        start, st_start = self._expr(s.start, scope, ctx)
        step, st_step = self._expr(s.step, scope, ctx)
        until, st_until = self._expr(s.until, scope, ctx)
        for e, st in ((start, st_start), (step, st_step), (until, st_until)):
            self._expect_kind(e, st, (Kind.SCALAR,), "a for loop's bounds and step")
        inner = Scope(scope)
        var = scope.lookup(s.var.name)
        if var is None or (isinstance(var, Variable) and var.constant):
            # An undeclared loop variable is declared for the loop alone.
            var = Variable(Kind.SCALAR, None, s.var.span)
            inner.symbols[s.var.name] = var
        elif not isinstance(var, Variable) or var.kind is not Kind.SCALAR:
            raise TypeMismatchError(f"the loop variable '{s.var.name}' must be a scalar", s.var.span)
        start = self._assign_value(var, s.var, start, st_start)
        step = self._agree(step, st_step, var.dim, "the step")
        until = self._agree(until, st_until, var.dim, "the bound")
        body = self._stmt(s.body, Scope(inner), ctx)
        return replace(s, start=start, step=step, until=until, body=body)

    def _procedure_decl(self, s: ast.ProcDecl, scope: Scope, ctx: _Context) -> ast.Stmt:
        params: list[SType] = []
        inner = Scope(scope)
        for p in s.params:
            kind = KIND_OF_TYPE[p.type]
            dim = self._dimension_word(p.dimension, kind)
            if kind in T.DIMENSIONED and dim is None:
                dim = ANY
            params.append(SType(kind, dim))
            self._declare_symbol(p.name, Variable(kind, dim, p.name.span), inner)
        result = None
        if s.result is not None:
            kind = KIND_OF_TYPE[s.result.type]
            result = SType(kind, self._dimension_word(s.result.dimension, kind))
        proc = Procedure(s, params, result)
        self._declare_symbol(s.name, proc, scope)
        body = self._stmt(s.body, inner, _Context(procedure=proc))
        return replace(s, body=body)

    def _call_args(self, proc: Procedure, name: ast.Ident, args: tuple[ast.Expr, ...],
                   span: Span | None, scope: Scope, ctx: _Context) -> tuple[ast.Expr, ...]:
        if len(args) != len(proc.params):
            raise TypeMismatchError(f"'{name.name}' takes {_count(len(proc.params), 'argument')}, "
                                    f"not {len(args)}", span)
        checked = []
        for arg, param, decl in zip(args, proc.params, proc.decl.params):
            arg, st = self._expr(arg, scope, ctx)
            if st.kind is not param.kind:
                raise TypeMismatchError(f"'{decl.name.name}' of '{name.name}' is a {param.kind.value}, "
                                        f"not {st.describe()}", arg.span)
            if param.kind in T.DIMENSIONED:
                arg = self._agree(arg, st, param.dim, f"'{decl.name.name}' of '{name.name}'")
            checked.append(arg)
        return tuple(checked)

    # -- motion
    def _move(self, s: ast.Move, scope: Scope, ctx: _Context) -> ast.Stmt:
        var = self._lookup(s.mover, scope)
        if isinstance(var, Variable) and var.kind is Kind.FRAME and not var.constant:
            # `move PART to F`: the arm the part is affixed to moves so that the part arrives at F;
            # which arm that is is known when it runs. `here` is then the part's frame.
            arm = Variable(Kind.ARM, None, arm=None)
        else:
            arm = self._arm(s.mover, scope)
        inner = _Context(ctx.procedure, ctx.in_monitor, moving=arm)
        target = self._path_point(s.target, scope, inner, arm, "the target")
        vias = []
        for i, via in enumerate(s.via):
            point = self._path_point(via.point, scope, inner, arm, f"via point {i + 1}")
            items, seen = [], set()
            for item in via.where:
                name = item.name.name
                self._clause_relation(item.name, item.relation, WHERE_ITEMS, "where", item.span)
                if name in seen:
                    raise ClauseError(f"via point {i + 1} has two 'where {name}'", item.span)
                seen.add(name)
                items.append(replace(item, value=self._where_value(name, item.value, scope, inner, arm)))
            vias.append(replace(via, point=point, where=tuple(items)))
        clauses, seen_clauses, flags = [], {}, set()
        for clause in s.clauses:
            match clause:
                case ast.WithClause(name, relation, value):
                    self._clause_relation(name, relation, WITH_CLAUSES, "with", clause.span)
                    if name.name in seen_clauses:
                        raise ClauseError(f"'with {name.name}' is given twice in this move", clause.span)
                    seen_clauses[name.name] = clause
                    clauses.append(replace(clause, value=self._with_value(name.name, value, scope, inner, arm)))
                case ast.FlagClause(flag):
                    if flag in flags:
                        raise ClauseError(f"'{flag.value}' is given twice", clause.span)
                    flags.add(flag)
                    clauses.append(clause)
                case ast.Monitor(condition, action):
                    condition = self._condition(condition, scope, inner, "on")
                    action = self._stmt(action, Scope(scope), _Context(ctx.procedure, True, moving=arm))
                    clauses.append(replace(clause, condition=condition, action=action))
        self._move_consistency(s, seen_clauses, flags, vias)
        return replace(s, target=target, via=tuple(vias), clauses=tuple(clauses))

    def _clause_relation(self, name: ast.Ident, relation: ast.Relation, table: dict, word: str,
                         span: Span | None) -> None:
        if name.name not in table:
            raise ClauseError(f"there is no '{word} {name.name}' clause", name.span,
                              hint=_suggest(name.name, table, f"the {word} clauses are " + ", ".join(table)))
        if relation.value not in table[name.name]:
            allowed = " or ".join(f"'{r}'" for r in table[name.name])
            raise ClauseError(f"'{word} {name.name}' takes {allowed}, not '{relation.value}'", span)

    def _path_point(self, e: ast.Expr, scope: Scope, ctx: _Context, arm: Variable, what: str) -> ast.Expr:
        if isinstance(e, ast.Construct) and e.type is ast.TypeName.JOINTS and arm.arm is not None:
            return self._per_joint(e, scope, ctx, arm.arm.joint_dims, what, joints_only=True)
        value, st = self._expr(e, scope, ctx)
        kinds = (Kind.FRAME, Kind.VECTOR, Kind.JOINTS) if arm.arm is not None else (Kind.FRAME, Kind.VECTOR)
        self._expect_kind(value, st, kinds, what,
                          hint="a frame (a tool pose), a vector (a position) or joints(...)")
        if st.kind is Kind.VECTOR:
            value = self._agree(value, st, LENGTH, f"{what}, a position,")
        return value

    def _where_value(self, name: str, e: ast.Expr, scope: Scope, ctx: _Context, arm: Variable) -> ast.Expr:
        if name == "duration":
            value, st = self._expr(e, scope, ctx)
            return self._require(value, st, Kind.SCALAR, TIME, "where duration")
        if isinstance(e, ast.Construct) and e.type is ast.TypeName.JOINTS:
            if arm.arm is None:
                raise ClauseError("joint rates belong to an arm: move the arm rather than the part", e.span)
            return self._per_joint(e, scope, ctx, tuple(d / TIME for d in arm.arm.joint_dims),
                                   "where velocity", joints_only=True)
        value, st = self._expr(e, scope, ctx)
        self._expect_kind(value, st, (Kind.VECTOR, Kind.JOINTS), "where velocity",
                          hint="a Cartesian velocity, e.g. vector(0, 0.1, 0)*m/seconds, or joints(...) of rates")
        if st.kind is Kind.VECTOR:
            value = self._agree(value, st, LENGTH / TIME, "where velocity")
        return value

    def _with_value(self, name: str, e: ast.Expr, scope: Scope, ctx: _Context, arm: Variable) -> ast.Expr:
        if arm.arm is None and name in ("velocity", "acceleration"):
            raise ClauseError(f"'with {name}' bounds an arm's joints: move the arm rather than the part",
                              e.span)
        dims = arm.arm.joint_dims if arm.arm is not None else ()
        if name in ("profile", "solver"):
            allowed = PROFILES if name == "profile" else SOLVERS
            if not isinstance(e, ast.Name) or e.name not in allowed:
                raise ClauseError(f"'with {name}' takes one of " + ", ".join(allowed), e.span,
                                  hint=_suggest(e.name, allowed, "") if isinstance(e, ast.Name) else None)
            return e
        if name == "velocity":
            return self._per_joint(e, scope, ctx, tuple(d / TIME for d in dims), "with velocity")
        if name == "acceleration":
            return self._per_joint(e, scope, ctx, tuple(d / TIME**2 for d in dims), "with acceleration")
        value, st = self._expr(e, scope, ctx)
        match name:
            case "duration":
                return self._require(value, st, Kind.SCALAR, TIME, "with duration")
            case "speed_factor":
                self._expect_kind(value, st, (Kind.SCALAR,), "with speed_factor")
                return self._agree(value, st, DIMENSIONLESS, "with speed_factor")
            case "synchronized":
                self._expect_kind(value, st, (Kind.BOOLEAN,), "with synchronized")
                return value
            case "speed":
                return self._require(value, st, Kind.SCALAR, LENGTH / TIME, "with speed")
            case "blend":
                return self._require(value, st, Kind.SCALAR, LENGTH, "with blend")
            case "departure" | "approach":
                self._expect_kind(value, st, (Kind.VECTOR, Kind.TRANS), f"with {name}",
                                  hint="a displacement vector, e.g. 5*cm*zhat, or a trans")
                if st.kind is Kind.VECTOR:
                    value = self._agree(value, st, LENGTH, f"with {name}")
                return value
        raise AssertionError(name)

    def _move_consistency(self, s: ast.Move, clauses: dict[str, ast.WithClause], flags: set,
                          vias: list[ast.ViaPoint]) -> None:
        profile = clauses.get("profile")
        name = profile.value.name if profile is not None else None
        if name in ("poly434", "poly353"):
            missing = [c for c in ("departure", "approach") if c not in clauses]
            if missing:
                raise ClauseError(f"a {name} motion needs a lift-off and a set-down point: add "
                                  + " and ".join(f"'with {c} = ...'" for c in missing), profile.span)
            if vias:
                raise ClauseError(f"a {name} motion goes through its lift-off and set-down points "
                                  "only; it takes no via points", vias[0].span)
        if name == "trapezoid" and any(i.name.name == "velocity" for v in vias for i in v.where):
            raise ClauseError("a trapezoid motion stops at every via point, so 'where velocity' "
                              "cannot apply", profile.span, hint="use cubic, quintic or spline")
        if ast.Flag.DIRECTLY in flags and ("departure" in clauses or "approach" in clauses):
            raise ClauseError("'directly' means no departure or approach point, but this move "
                              "gives one", s.span)
        cartesian = flags & {ast.Flag.LINEARLY, ast.Flag.CIRCULARLY}
        if len(cartesian) == 2:
            raise ClauseError("a move is either 'linearly' or 'circularly', not both", s.span)
        if ast.Flag.CIRCULARLY in flags and len(vias) != 1:
            raise ClauseError("a circular move goes from the start through one via point to the target: "
                              f"give exactly one via point (this move has {len(vias)})", s.span)
        if cartesian and name not in (None, "cubic", "quintic", "lspb", "lspb_exact", "time_optimal"):
            raise ClauseError(f"a Cartesian motion times its path with cubic, quintic, lspb, lspb_exact or "
                              f"time_optimal, "
                              f"not {name}", profile.span)
        if cartesian and any(i.name.name == "velocity" for v in vias for i in v.where):
            raise ClauseError("'where velocity' applies to joint-space motion", s.span)
        for only_cartesian in ("speed", "solver", "blend"):
            if only_cartesian in clauses and not cartesian:
                raise ClauseError(f"'with {only_cartesian}' applies to Cartesian motion", clauses[only_cartesian].span,
                                  hint="add 'linearly'")
        if "synchronized" in clauses and name != "trapezoid":
            raise ClauseError("'with synchronized' applies to trapezoid motions", clauses["synchronized"].span,
                              hint="add `with profile = trapezoid`")

    # -- arms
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

    def _arm_decl(self, s: ast.ArmDecl, scope: Scope, ctx: _Context) -> ast.Stmt:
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
                         ctx: _Context) -> ast.Expr:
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
                                      hint=_suggest(name, known, "its parameters are " + ", ".join(known)))
        value, st = self._expr(arg.value, scope, ctx)
        self._expect_kind(value, st, (Kind.SCALAR,), what)
        return self._agree(value, st, dims[name], what)

    def _per_joint(self, e: ast.Expr, scope: Scope, ctx: _Context, dims: tuple[Dimension, ...],
                   what: str, joints_only: bool = False) -> ast.Expr:
        """A value for every joint: one scalar for all (when the joints are alike) or
        ``joints(...)`` with one entry per joint, each of its joint's dimension."""
        if isinstance(e, ast.Construct) and e.type is ast.TypeName.JOINTS:
            source = _arm_argument(e, scope)
            if source is not None:
                if source.arm.dof != len(dims):
                    raise TypeMismatchError(f"{what} needs {_count(len(dims), 'joint value')}, but "
                                            f"joints({e.args[0].name}) has {source.arm.dof}", e.span)
                return e
            if len(e.args) != len(dims):
                raise TypeMismatchError(f"{what} needs {_count(len(dims), 'joint value')} (one per "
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

    # -- dimensions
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
                                 hint=f"give it a unit, e.g. `{_example(dim)}`")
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

    # -- expressions
    def _expr(self, e: ast.Expr, scope: Scope, ctx: _Context) -> tuple[ast.Expr, SType]:
        self._scope = scope
        self.current = e.span
        result = self._expr_inner(e, scope, ctx)
        self._scope = scope
        return result

    def _expr_inner(self, e: ast.Expr, scope: Scope, ctx: _Context) -> tuple[ast.Expr, SType]:
        match e:
            case ast.Number():
                return e, T.scalar(DIMENSIONLESS)
            case ast.String():
                return e, T.STRING
            case ast.Boolean():
                return e, T.BOOLEAN
            case ast.Here():
                if ctx.moving is None:
                    raise ClauseError("'here' is the tool frame of the arm being moved, so it can only "
                                      "appear in a move statement", e.span)
                return e, T.FRAME
            case ast.Name(name):
                symbol = scope.lookup(name)
                if isinstance(symbol, Procedure) and symbol.result is not None and not symbol.params:
                    # A function procedure without parameters is called by its name alone.
                    return self._call(ast.Call(ast.Ident(name, span=e.span), (), span=e.span), scope, ctx)
                return e, self._name(e, name, scope)
            case ast.Negate(operand):
                operand, st = self._expr(operand, scope, ctx)
                self._expect_kind(operand, st, (Kind.SCALAR, Kind.VECTOR), "'-'")
                return replace(e, operand=operand), st
            case ast.Binary():
                return self._binary(e, scope, ctx)
            case ast.Power(base, exponent):
                return self._power(e, base, exponent, scope, ctx)
            case ast.Compare(op, left, right):
                left, lt = self._expr(left, scope, ctx)
                right, rt = self._expr(right, scope, ctx)
                if op in (ast.CompareOp.EQ, ast.CompareOp.NE):
                    if lt.kind is not rt.kind:
                        raise TypeMismatchError(f"cannot compare {lt.describe()} with {rt.describe()}",
                                                e.span)
                else:
                    self._expect_kind(left, lt, (Kind.SCALAR,), f"each side of '{op.value}'")
                    self._expect_kind(right, rt, (Kind.SCALAR,), f"each side of '{op.value}'")
                if lt.kind in T.DIMENSIONED:
                    left, right, _ = self._unify(left, lt, right, rt, "compare")
                return replace(e, left=left, right=right), T.BOOLEAN
            case ast.Logic(op, left, right):
                left, lt = self._expr(left, scope, ctx)
                right, rt = self._expr(right, scope, ctx)
                self._expect_kind(left, lt, (Kind.BOOLEAN,), f"each side of '{op.value}'")
                self._expect_kind(right, rt, (Kind.BOOLEAN,), f"each side of '{op.value}'")
                return replace(e, left=left, right=right), T.BOOLEAN
            case ast.Not(operand):
                operand, st = self._expr(operand, scope, ctx)
                self._expect_kind(operand, st, (Kind.BOOLEAN,), "the operand of 'not'")
                return replace(e, operand=operand), T.BOOLEAN
            case ast.Wrt(vec, frame):
                vec, vt = self._expr(vec, scope, ctx)
                frame, ft = self._expr(frame, scope, ctx)
                self._expect_kind(vec, vt, (Kind.VECTOR,), "the left side of 'wrt'")
                self._expect_kind(frame, ft, (Kind.FRAME, Kind.TRANS, Kind.ROT), "the right side of 'wrt'")
                return replace(e, vector=vec, frame=frame), vt
            case ast.Magnitude(operand):
                operand, st = self._expr(operand, scope, ctx)
                self._expect_kind(operand, st, (Kind.VECTOR, Kind.SCALAR), "'|...|'")
                return replace(e, operand=operand), T.scalar(st.dim)
            case ast.Construct():
                return self._construct(e, scope, ctx)
            case ast.Call():
                return self._call(e, scope, ctx)
            case ast.Coerce():
                raise AssertionError("the parser never makes Coerce nodes")
        raise AssertionError(f"unhandled expression {e!r}")

    def _name(self, e: ast.Name, name: str, scope: Scope) -> SType:
        symbol = self._lookup(ast.Ident(name, span=e.span), scope)
        if isinstance(symbol, Procedure):
            raise TypeMismatchError(f"'{name}' is a procedure, not a value", e.span,
                                    hint=f"call it: `{name}(...)`" if symbol.params else None)
        if symbol.kind is Kind.ARM:
            return T.FRAME  # an arm's name, read as a value, is its tool frame
        if symbol.kind is Kind.HAND:
            self._hand_arm(symbol, e.span, scope)
            return SType(Kind.HAND)
        if symbol.kind in T.DIMENSIONED and symbol.dim is None:
            raise DimensionError(f"'{name}' is used before any value is assigned to it in the "
                                 "program text, so its dimension is not known", e.span,
                                 hint=f"assign it first, or declare it with a dimension word, e.g. "
                                      f"`distance {symbol.kind.value} {name};`")
        return symbol.stype

    def _binary(self, e: ast.Binary, scope: Scope, ctx: _Context) -> tuple[ast.Expr, SType]:
        left, lt = self._expr(e.left, scope, ctx)
        right, rt = self._expr(e.right, scope, ctx)
        op = e.op
        kinds = (lt.kind, rt.kind)
        S, V = Kind.SCALAR, Kind.VECTOR
        result: SType | None = None
        if op in (ast.BinaryOp.ADD, ast.BinaryOp.SUB):
            verb = "add" if op is ast.BinaryOp.ADD else "subtract"
            if kinds in ((S, S), (V, V)):
                left, right, dim = self._unify(left, lt, right, rt, verb)
                result = SType(lt.kind, dim)
            elif lt.kind in (Kind.FRAME, Kind.TRANS) and rt.kind is V:
                right = self._agree(right, rt, LENGTH, f"the vector {'added to' if verb == 'add' else 'taken from'} a {lt.kind.value}")
                result = lt
        elif op is ast.BinaryOp.MUL:
            if kinds == (S, S):
                result = T.scalar(T.dim_mul(lt.dim, rt.dim))
            elif kinds in ((S, V), (V, S)):
                result = T.vector(T.dim_mul(lt.dim, rt.dim))
            elif kinds == (Kind.ROT, Kind.ROT):
                result = T.ROT
            elif kinds == (Kind.ROT, V):
                result = rt
            elif lt.kind in (Kind.FRAME, Kind.TRANS) and rt.kind in (Kind.FRAME, Kind.TRANS):
                result = T.TRANS if kinds == (Kind.TRANS, Kind.TRANS) else T.FRAME
            elif lt.kind in (Kind.FRAME, Kind.TRANS) and rt.kind is V:
                right = self._agree(right, rt, LENGTH, f"a point transformed by a {lt.kind.value}")
                result = T.vector(LENGTH)
            elif kinds == (V, V):
                raise TypeMismatchError("cannot multiply two vectors with '*'", e.span,
                                        hint="use '.' for the dot product or cross(v, w)")
        elif op is ast.BinaryOp.DIV:
            if rt.kind is S and lt.kind in (S, V):
                result = SType(lt.kind, T.dim_div(lt.dim, rt.dim))
        elif op is ast.BinaryOp.DOT:
            if kinds == (V, V):
                result = T.scalar(T.dim_mul(lt.dim, rt.dim))
        if result is None:
            raise TypeMismatchError(f"'{op.value}' cannot combine {lt.describe()} and {rt.describe()}",
                                    e.span, hint=_operator_hint(op))
        return replace(e, left=left, right=right), result

    def _power(self, e: ast.Power, base: ast.Expr, exponent: ast.Expr, scope: Scope, ctx: _Context
               ) -> tuple[ast.Expr, SType]:
        base, bt = self._expr(base, scope, ctx)
        exponent, et = self._expr(exponent, scope, ctx)
        self._expect_kind(base, bt, (Kind.SCALAR,), "the base of '^'")
        self._expect_kind(exponent, et, (Kind.SCALAR,), "the exponent of '^'")
        if et.dim not in (DIMENSIONLESS, ANY):
            raise DimensionError(f"an exponent must be a dimensionless number, not {et.describe()}",
                                 exponent.span)
        if bt.dim in (DIMENSIONLESS, ANY):
            return replace(e, base=base, exponent=exponent), bt
        n = _constant_integer(exponent)
        if n is None:
            raise DimensionError(f"{bt.describe()} can only be raised to a constant whole number",
                                 exponent.span, hint="write the exponent as a number, e.g. `seconds^2`")
        return replace(e, base=base, exponent=exponent), T.scalar(bt.dim ** n)

    def _args(self, e: ast.Call | ast.Construct, scope: Scope, ctx: _Context, count: int | None,
              name: str) -> list[tuple[ast.Expr, SType]]:
        if count is not None and len(e.args) != count:
            raise TypeMismatchError(f"{name} takes {_count(count, 'argument')}, not {len(e.args)}", e.span)
        return [self._expr(a, scope, ctx) for a in e.args]

    def _construct(self, e: ast.Construct, scope: Scope, ctx: _Context) -> tuple[ast.Expr, SType]:
        name = e.type.value
        match e.type:
            case ast.TypeName.VECTOR:
                args = self._args(e, scope, ctx, 3, name)
                for a, st in args:
                    self._expect_kind(a, st, (Kind.SCALAR,), "each component of a vector")
                dims = [st.dim for _, st in args]
                concrete = [d for d in dims if d not in (ANY, DIMENSIONLESS)]
                dim = concrete[0] if concrete else (ANY if ANY in dims else DIMENSIONLESS)
                if dim is ANY:
                    return replace(e, args=tuple(a for a, _ in args)), T.vector(ANY)
                xyz = tuple(self._agree(a, st, dim, "each component of this vector") for a, st in args)
                return replace(e, args=xyz), T.vector(dim)
            case ast.TypeName.ROT:
                (axis, at), (angle, gt) = self._args(e, scope, ctx, 2, name)
                self._expect_kind(axis, at, (Kind.VECTOR,), "the axis of rot")
                angle = self._require(angle, gt, Kind.SCALAR, ANGLE, "the angle of rot")
                return replace(e, args=(axis, angle)), T.ROT
            case ast.TypeName.FRAME | ast.TypeName.TRANS:
                (rot, rt), (vec, vt) = self._args(e, scope, ctx, 2, name)
                self._expect_kind(rot, rt, (Kind.ROT,), f"the first argument of {name}",
                                  hint=f"{name}(ROT, VECTOR), e.g. {name}(nilrot, vector(1, 2, 3)*cm)")
                self._expect_kind(vec, vt, (Kind.VECTOR,), f"the second argument of {name}")
                vec = self._agree(vec, vt, LENGTH, f"the position of a {name}")
                return replace(e, args=(rot, vec)), SType(KIND_OF_TYPE[e.type])
            case ast.TypeName.JOINTS:
                if len(e.args) == 1 and isinstance(e.args[0], ast.Name) and \
                        isinstance(var := scope.lookup(e.args[0].name), Variable) and var.kind is Kind.ARM:
                    return e, T.JOINTS  # joints(ARM): the arm's configuration now [ext]
                args = self._args(e, scope, ctx, None, name)
                if not args:
                    raise TypeMismatchError("joints(...) needs at least one joint value", e.span)
                for a, st in args:
                    self._expect_kind(a, st, (Kind.SCALAR,), "each joint value")
                    if st.dim not in (ANGLE, LENGTH, DIMENSIONLESS, ANY):
                        raise DimensionError(f"a joint value is an angle or a length, not {st.describe()}",
                                             a.span)
                return replace(e, args=tuple(a for a, _ in args)), T.JOINTS
        raise TypeMismatchError(f"there is no {name}(...) constructor", e.span)

    def _call(self, e: ast.Call, scope: Scope, ctx: _Context) -> tuple[ast.Expr, SType]:
        name = e.name.name
        symbol = scope.lookup(name)
        if isinstance(symbol, Procedure):
            if symbol.result is None:
                raise TypeMismatchError(f"procedure '{name}' returns no value, so it cannot be used "
                                        "in an expression", e.span,
                                        hint=f"call it as a statement: `{name}(...);`")
            args = self._call_args(symbol, e.name, e.args, e.span, scope, ctx)
            return replace(e, args=args), symbol.result if symbol.result.dim is not None \
                else SType(symbol.result.kind, ANY)
        if symbol is not None:
            raise TypeMismatchError(f"'{name}' is a variable, not a function", e.name.span)
        if name not in BUILTIN_FUNCTIONS:
            self._lookup(e.name, scope)  # raises: unknown name, with suggestions
        return self._builtin(e, name, scope, ctx)

    def _builtin(self, e: ast.Call, name: str, scope: Scope, ctx: _Context) -> tuple[ast.Expr, SType]:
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


# --- helpers -------------------------------------------------------------------------------


def _arms_moved(stmt: ast.Stmt) -> dict[str, ast.Stmt]:
    """The arms a statement moves directly (move, open, close, center), each with the first
    statement that does."""
    found: dict[str, ast.Stmt] = {}

    def visit(s) -> None:
        match s:
            case ast.Move(mover):
                found.setdefault(mover.name, s)
            case ast.Open(ast.Name(name)) | ast.Close(ast.Name(name)):
                found.setdefault("barm" if name == "bhand" else "yarm" if name == "yhand" else name, s)
            case ast.Open(ast.Call(ast.Ident("hand"), (ast.Name(name),))) | \
                    ast.Close(ast.Call(ast.Ident("hand"), (ast.Name(name),))):
                found.setdefault(name, s)
            case ast.Center(ast.Name(name)):
                found.setdefault(name, s)
            case ast.If(_, then, otherwise):
                visit(then)
                visit(otherwise)
            case ast.While(_, body) | ast.For(body=body):
                visit(body)
            case ast.Block(body) | ast.DoUntil(body) | ast.Cobegin(body):
                for b in body:
                    visit(b)

    visit(stmt)
    return found


def _arm_argument(e: ast.Construct, scope: Scope) -> Variable | None:
    """The arm of ``joints(ARM)``, or None when the construct lists joint values."""
    if len(e.args) == 1 and isinstance(e.args[0], ast.Name):
        var = scope.lookup(e.args[0].name)
        if isinstance(var, Variable) and var.kind is Kind.ARM:
            return var
    return None


def _constant_integer(e: ast.Expr) -> int | None:
    match e:
        case ast.Number(value) if value == int(value):
            return int(value)
        case ast.Negate(ast.Number(value)) if value == int(value):
            return -int(value)
    return None


def _count(n: int, noun: str) -> str:
    return f"{n} {noun}" + ("" if n == 1 else "s")


def _unit_word(dim: Dimension) -> str:
    for word, (factor, d) in UNIT_WORDS.items():
        if d == dim and factor == 1.0:
            return word
    return "seconds" if dim == TIME else dim.si_unit()


def _hint_for(dim: T.Dim) -> str | None:
    if not isinstance(dim, Dimension) or dim.is_dimensionless:
        return None
    return f"write it with a unit, as `{_example(dim)}`"


def _example(dim: Dimension) -> str:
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


def _operator_hint(op: ast.BinaryOp) -> str | None:
    if op is ast.BinaryOp.DOT:
        return "'.' is the dot product of two vectors"
    return None


def _suggest(name: str, candidates, fallback: str) -> str:
    close = difflib.get_close_matches(name, sorted(candidates), n=1, cutoff=0.75)
    return f"did you mean '{close[0]}'?" if close else fallback
