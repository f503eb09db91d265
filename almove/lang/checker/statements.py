"""Statements: declarations, assignments, control flow, procedures and their calls."""

from __future__ import annotations

from dataclasses import replace

from ...errors import ClauseError, DimensionError, NameResolutionError, Span, TypeMismatchError
from ...values.dimension import DIMENSIONLESS, LENGTH, TIME
from ...values.units import UNIT_WORDS, UNITS_STATEMENT_DIMENSIONS
from .. import ast
from .. import types as T
from ..types import ANY, KIND_OF_TYPE, Kind, SType
from .scope import Context, Procedure, Scope, Use, Variable
from .words import counted, suggest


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


class Statements:
    """Statements, in text order, each in the scope of its block."""

    def _stmts(self, stmts: tuple[ast.Stmt, ...], scope: Scope, ctx: Context) -> tuple[ast.Stmt, ...]:
        return tuple(self._stmt(s, scope, ctx) for s in stmts)

    def _stmt(self, s: ast.Stmt, scope: Scope, ctx: Context) -> ast.Stmt:
        self.current = s.span
        match s:
            case ast.Decl():
                self._declare(s, scope)
                return s
            case ast.Assign(target, value):
                var = self._variable(target, scope, Use.ASSIGN)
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
                var = self._variable(event, scope, Use.SIGNAL if isinstance(s, ast.Signal) else Use.WAIT)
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
                self._frame_variable(part, scope, Use.AFFIX)
                if self._is_arm(base, scope):
                    if rigid:
                        raise ClauseError(f"a part affixed to the arm '{base.name}' can follow it, but the arm "
                                          "cannot follow the part: affix it nonrigidly", s.span,
                                          hint=f"to move the arm by the part, write `move {part.name} to F`")
                else:
                    self._frame_variable(base, scope, Use.AFFIX)
                if part.name == base.name:
                    raise ClauseError(f"'{part.name}' cannot be affixed to itself", s.span)
                if at is not None:
                    at, st = self._expr(at, scope, ctx)
                    self._expect_kind(at, st, (Kind.TRANS,), "the 'at' of affix",
                                      hint="give the pose of the part relative to the base as a trans")
                return replace(s, at=at)
            case ast.Unfix(part, base):
                self._frame_variable(part, scope, Use.UNFIX)
                if not self._is_arm(base, scope):
                    self._frame_variable(base, scope, Use.UNFIX)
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

    def _assign_value(self, var: Variable, target: ast.Ident, value: ast.Expr, st: SType) -> ast.Expr:
        if st.kind is not var.kind:
            raise TypeMismatchError(f"cannot assign {st.describe()} to '{target.name}', which is "
                                    f"{var.stype.describe() if var.dim is not None or var.kind not in T.DIMENSIONED else 'a ' + var.kind.value}",
                                    value.span)
        if var.kind is Kind.JOINTS:
            # The entries' dimensions are those of the first assignment in the text, until one
            # disagrees; from there on they are checked when the program runs.
            if var.dim_from is None:
                var.entries, var.dim_from = st.entries, value.span
            elif var.entries != st.entries:
                var.entries = None
            return value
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

    def _printable(self, e: ast.Expr, scope: Scope, ctx: Context) -> ast.Expr:
        e, st = self._expr(e, scope, ctx)
        return e

    def _return(self, s: ast.Return, value: ast.Expr | None, scope: Scope, ctx: Context) -> ast.Stmt:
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
                                      hint=suggest(unit.name, UNIT_WORDS, "for example `units cm, deg;`"))
        factor, dim = UNIT_WORDS[unit.name]
        if dim not in UNITS_STATEMENT_DIMENSIONS:
            raise DimensionError(f"'units' sets the unit of bare lengths and angles; '{unit.name}' is "
                                 f"{dim.describe()}", unit.span, hint="for example `units cm, deg;`")
        scope.units[dim] = (unit.name, factor)

    def _condition(self, e: ast.Expr, scope: Scope, ctx: Context, where: str) -> ast.Expr:
        e, st = self._expr(e, scope, ctx)
        if st.kind is not Kind.BOOLEAN:
            raise TypeMismatchError(f"the condition of '{where}' must be true or false, not "
                                    f"{st.describe()}", e.span, hint="compare it, e.g. `d > 2*cm`")
        return e

    def _for(self, s: ast.For, scope: Scope, ctx: Context) -> ast.Stmt:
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

    def _procedure_decl(self, s: ast.ProcDecl, scope: Scope, ctx: Context) -> ast.Stmt:
        params: list[SType] = []
        inner = Scope(scope)
        for p in s.params:
            kind = KIND_OF_TYPE[p.type]
            dim = self._dimension_word(p.dimension, kind)
            if kind in T.DIMENSIONED and dim is None:
                dim = ANY
            params.append(SType(kind, dim))
            # An arm parameter's model is known when the procedure is called [ext].
            self._declare_symbol(p.name, Variable(kind, dim, p.name.span, constant=kind is Kind.ARM), inner)
        result = None
        if s.result is not None:
            kind = KIND_OF_TYPE[s.result.type]
            result = SType(kind, self._dimension_word(s.result.dimension, kind))
        proc = Procedure(s, params, result)
        self._declare_symbol(s.name, proc, scope)
        body = self._stmt(s.body, inner, Context(procedure=proc))
        return replace(s, body=body)

    def _call_args(self, proc: Procedure, name: ast.Ident, args: tuple[ast.Expr, ...],
                   span: Span | None, scope: Scope, ctx: Context) -> tuple[ast.Expr, ...]:
        if len(args) != len(proc.params):
            raise TypeMismatchError(f"'{name.name}' takes {counted(len(proc.params), 'argument')}, "
                                    f"not {len(args)}", span)
        checked = []
        for arg, param, decl in zip(args, proc.params, proc.decl.params):
            if param.kind is Kind.ARM and isinstance(arg, ast.Name) and self._is_arm(ast.Ident(arg.name), scope):
                checked.append(arg)  # the arm itself, not its tool frame
                continue
            arg, st = self._expr(arg, scope, ctx)
            if param.kind is Kind.ARM:
                raise TypeMismatchError(f"'{decl.name.name}' of '{name.name}' is an arm, so it takes the name "
                                        f"of an arm, not {st.describe()}", arg.span, hint="for example barm")
            if st.kind is not param.kind:
                raise TypeMismatchError(f"'{decl.name.name}' of '{name.name}' is a {param.kind.value}, "
                                        f"not {st.describe()}", arg.span)
            if param.kind in T.DIMENSIONED:
                arg = self._agree(arg, st, param.dim, f"'{decl.name.name}' of '{name.name}'")
            checked.append(arg)
        return tuple(checked)
