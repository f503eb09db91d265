"""Expressions: the static type of every expression, operators and constructors."""

from __future__ import annotations

from dataclasses import replace

from ...errors import ClauseError, DimensionError, NameResolutionError, TypeMismatchError
from ...values.dimension import ANGLE, DIMENSIONLESS, LENGTH
from .. import ast
from .. import types as T
from ..types import ANY, KIND_OF_TYPE, Kind, SType
from .builtins import BUILTIN_FUNCTIONS
from .scope import Context, Procedure, Scope, Variable
from .words import counted


def _constant_integer(e: ast.Expr) -> int | None:
    match e:
        case ast.Number(value) if value == int(value):
            return int(value)
        case ast.Negate(ast.Number(value)) if value == int(value):
            return -int(value)
    return None


def _joints_text(e: ast.Expr) -> str:
    """How a message names a joints value: ``joints(barm)``, ``qd(barm)``, ``'j'``."""
    match e:
        case ast.Construct(ast.TypeName.JOINTS, (ast.Name(name),)):
            return f"joints({name})"
        case ast.Call(ast.Ident(fn), (ast.Name(name),)):
            return f"{fn}({name})"
        case ast.Name(name):
            return f"'{name}'"
    return "this joints value"


def _operator_hint(op: ast.BinaryOp) -> str | None:
    if op is ast.BinaryOp.DOT:
        return "'.' is the dot product of two vectors"
    return None


class Expressions:
    """The static type of an expression, and the expression with its coercions."""

    def _expr(self, e: ast.Expr, scope: Scope, ctx: Context) -> tuple[ast.Expr, SType]:
        self._scope = scope
        self.current = e.span
        result = self._expr_inner(e, scope, ctx)
        self._scope = scope
        return result

    def _expr_inner(self, e: ast.Expr, scope: Scope, ctx: Context) -> tuple[ast.Expr, SType]:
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
                self._expect_kind(operand, st, (Kind.VECTOR, Kind.SCALAR, Kind.JOINTS), "'|...|'")
                if st.kind is Kind.JOINTS:
                    return replace(e, operand=operand), T.scalar(self._largest(operand, st))
                return replace(e, operand=operand), T.scalar(st.dim)
            case ast.Index():
                return self._index(e, scope, ctx)
            case ast.Construct():
                return self._construct(e, scope, ctx)
            case ast.Call():
                return self._call(e, scope, ctx)
            case ast.Coerce() | ast.CoerceJoints():
                raise AssertionError("the parser never makes Coerce nodes")
        raise AssertionError(f"unhandled expression {e!r}")

    def _name(self, e: ast.Name, name: str, scope: Scope) -> SType:
        if name in BUILTIN_FUNCTIONS and scope.lookup(name) is None:
            raise NameResolutionError(f"'{name}' is a function, not a value", e.span,
                                      hint=f"call it: `{name}(...)`")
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

    def _largest(self, operand: ast.Expr, st: SType) -> T.Dim:
        """The dimension of ``|J|``, the largest absolute entry of a joints value [ext]: its
        entries' one dimension (ANY where the run finds it)."""
        dims = set(st.entries or (ANY,)) - {ANY}
        if len(dims) > 1:
            first = st.entries[0]
            other = next(i for i, d in enumerate(st.entries) if d not in (first, ANY))
            raise DimensionError(f"|...| of joints is the largest of its entries, so they must have one "
                                 f"dimension, but in {_joints_text(operand)} joint 1 is {first.describe()} and "
                                 f"joint {other + 1} {st.entries[other].describe()}", operand.span,
                                 hint=f"take one joint, e.g. |{_joints_text(operand).strip(chr(39))}[1]|")
        return dims.pop() if dims and ANY not in (st.entries or (ANY,)) else ANY

    def _index(self, e: ast.Index, scope: Scope, ctx: Context) -> tuple[ast.Expr, SType]:
        """``J[i]``: entry ``i`` of a joints value, counted from 1 [ext]."""
        operand, st = self._expr(e.operand, scope, ctx)
        if st.kind is not Kind.JOINTS:
            raise TypeMismatchError(f"'[...]' takes one entry of a joints value, not of {st.describe()}", operand.span,
                                    hint="joints(ARM)[i] is joint i of the arm, counted from 1")
        index, it = self._expr(e.index, scope, ctx)
        self._expect_kind(index, it, (Kind.SCALAR,), "an index")
        if it.dim not in (DIMENSIONLESS, ANY):
            raise DimensionError(f"an index is a whole number, not {it.describe()}", index.span)
        n = _constant_integer(index)
        if isinstance(index, ast.Number) and n is None:
            raise TypeMismatchError(f"an index is a whole number, not {index.value:g}", index.span)
        checked = replace(e, operand=operand, index=index)
        if st.entries is None:
            return checked, T.scalar(ANY)
        if n is not None:
            if not 1 <= n <= len(st.entries):
                raise TypeMismatchError(f"{_joints_text(operand)} has {counted(len(st.entries), 'joint')}, "
                                        f"counted from 1: there is no joint {n}", index.span)
            return checked, T.scalar(st.entries[n - 1])
        dims = set(st.entries)
        return checked, T.scalar(dims.pop() if len(dims) == 1 else ANY)

    def _binary(self, e: ast.Binary, scope: Scope, ctx: Context) -> tuple[ast.Expr, SType]:
        left, lt = self._expr(e.left, scope, ctx)
        if e.op is ast.BinaryOp.DOT and isinstance(e.right, ast.Name) and e.right.name in BUILTIN_FUNCTIONS \
                and scope.lookup(e.right.name) is None:
            # `barm.pos`: a function is not a field of a value; '.' is the dot product.
            subject = e.left.name if isinstance(e.left, ast.Name) else "..."
            raise NameResolutionError(f"'{e.right.name}' is a function, not a value", e.right.span,
                                      hint=f"write `{e.right.name}({subject})`: '.' is the dot product of two vectors")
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

    def _power(self, e: ast.Power, base: ast.Expr, exponent: ast.Expr, scope: Scope, ctx: Context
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

    def _args(self, e: ast.Call | ast.Construct, scope: Scope, ctx: Context, count: int | None,
              name: str) -> list[tuple[ast.Expr, SType]]:
        if count is not None and len(e.args) != count:
            raise TypeMismatchError(f"{name} takes {counted(count, 'argument')}, not {len(e.args)}", e.span)
        return [self._expr(a, scope, ctx) for a in e.args]

    def _construct(self, e: ast.Construct, scope: Scope, ctx: Context) -> tuple[ast.Expr, SType]:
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
                    # joints(ARM): the arm's configuration now [ext]
                    return e, T.joints(var.arm.joint_dims if var.arm is not None else None)
                args = self._args(e, scope, ctx, None, name)
                if not args:
                    raise TypeMismatchError("joints(...) needs at least one joint value", e.span)
                for a, st in args:
                    self._expect_kind(a, st, (Kind.SCALAR,), "each joint value")
                    if st.dim not in (ANGLE, LENGTH, DIMENSIONLESS, ANY):
                        raise DimensionError(f"a joint value is an angle or a length, not {st.describe()}",
                                             a.span)
                return replace(e, args=tuple(a for a, _ in args)), T.joints(tuple(st.dim for _, st in args))
        raise TypeMismatchError(f"there is no {name}(...) constructor", e.span)

    def _call(self, e: ast.Call, scope: Scope, ctx: Context) -> tuple[ast.Expr, SType]:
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
