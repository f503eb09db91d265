"""The syntax tree of AL programs: frozen dataclasses, each with a span kept out of equality
so that tests can compare whole trees.

Names are lower-cased by the parser (AL is case-insensitive). The checker returns the same
kind of tree with :class:`Coerce` nodes inserted where a bare number takes the unit of a
``units`` statement.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Union

from ..errors import Span
from ..values.dimension import Dimension

if TYPE_CHECKING:
    from .arms import ArmSpec


def _span() -> Span | None:
    return field(default=None, compare=False, repr=False, kw_only=True)


class TypeName(enum.Enum):
    SCALAR = "scalar"
    VECTOR = "vector"
    ROT = "rot"
    FRAME = "frame"
    TRANS = "trans"
    BOOLEAN = "boolean"
    STRING = "string"
    EVENT = "event"
    JOINTS = "joints"
    ARM = "arm"  # of procedure parameters only [ext]; an arm is declared by `arm NAME = MODEL`


class BinaryOp(enum.Enum):
    ADD = "+"
    SUB = "-"
    MUL = "*"
    DIV = "/"
    DOT = "."


class CompareOp(enum.Enum):
    EQ = "="
    NE = "<>"
    LT = "<"
    LE = "<="
    GT = ">"
    GE = ">="


class LogicOp(enum.Enum):
    AND = "and"
    OR = "or"


class Relation(enum.Enum):
    """The relation of a clause: ``with duration = T``, ``<= T``, ``>= T``."""

    EQ = "="
    LE = "<="
    GE = ">="


@dataclass(frozen=True)
class Ident:
    name: str
    span: Span | None = _span()


# --- expressions ---------------------------------------------------------------------------


@dataclass(frozen=True)
class Number:
    value: float
    span: Span | None = _span()


@dataclass(frozen=True)
class String:
    value: str
    span: Span | None = _span()


@dataclass(frozen=True)
class Boolean:
    value: bool
    span: Span | None = _span()


@dataclass(frozen=True)
class Name:
    name: str
    span: Span | None = _span()


@dataclass(frozen=True)
class Here:
    """``here`` / ``⊗``: the current tool frame of the arm being moved."""

    span: Span | None = _span()


@dataclass(frozen=True)
class Negate:
    operand: Expr
    span: Span | None = _span()


@dataclass(frozen=True)
class Binary:
    op: BinaryOp
    left: Expr
    right: Expr
    span: Span | None = _span()


@dataclass(frozen=True)
class Power:
    base: Expr
    exponent: Expr
    span: Span | None = _span()


@dataclass(frozen=True)
class Compare:
    op: CompareOp
    left: Expr
    right: Expr
    span: Span | None = _span()


@dataclass(frozen=True)
class Logic:
    op: LogicOp
    left: Expr
    right: Expr
    span: Span | None = _span()


@dataclass(frozen=True)
class Not:
    operand: Expr
    span: Span | None = _span()


@dataclass(frozen=True)
class Wrt:
    """``v wrt f``: the direction ``v`` given in the axes of ``f``, rotated into the station."""

    vector: Expr
    frame: Expr
    span: Span | None = _span()


@dataclass(frozen=True)
class Magnitude:
    operand: Expr
    span: Span | None = _span()


@dataclass(frozen=True)
class Index:
    """``J[i]``: entry ``i`` of the joints value ``J``, counted from 1 like q1..qN [ext]."""

    operand: Expr
    index: Expr
    span: Span | None = _span()


@dataclass(frozen=True)
class Call:
    """A built-in function (``sin``, ``pos``, ...) or a function procedure."""

    name: Ident
    args: tuple[Expr, ...]
    span: Span | None = _span()


@dataclass(frozen=True)
class Construct:
    """``vector(...)``, ``rot(...)``, ``frame(...)``, ``trans(...)``, ``joints(...)``."""

    type: TypeName
    args: tuple[Expr, ...]
    span: Span | None = _span()


@dataclass(frozen=True)
class Coerce:
    """Inserted by the checker: a value that must have dimension ``dim``; a dimensionless
    value is multiplied by ``unit`` (the unit of the ``units`` statement in force), or is an
    error if ``unit`` is None."""

    operand: Expr
    dim: Dimension
    unit: float | None
    span: Span | None = _span()


@dataclass(frozen=True)
class CoerceJoints:
    """Inserted by the checker where a joints value meets the joints of an arm: entry i should
    have dimension ``dims[i]``, and a dimensionless entry is multiplied by the unit of the
    ``units`` statement in force for that dimension (``units``: (dimension, unit) pairs), as a
    bare number in ``joints(...)`` written there would be. ``dims`` is None where the arm is
    known only when the program runs (a procedure's arm parameter): the joints of the arm being
    moved. Entries of other dimensions are left to the run-time check of the arm's joints."""

    operand: Expr
    dims: tuple[Dimension, ...] | None
    units: tuple[tuple[Dimension, float], ...]
    span: Span | None = _span()


Expr = Union[Number, String, Boolean, Name, Here, Negate, Binary, Power, Compare, Logic, Not,
             Wrt, Magnitude, Index, Call, Construct, Coerce, CoerceJoints]


# --- statements ----------------------------------------------------------------------------


@dataclass(frozen=True)
class Decl:
    """``[dimension word] TYPE name, ...``"""

    type: TypeName
    names: tuple[Ident, ...]
    dimension: Ident | None = None
    span: Span | None = _span()


@dataclass(frozen=True)
class Assign:
    target: Ident
    value: Expr
    span: Span | None = _span()


@dataclass(frozen=True)
class CallStmt:
    name: Ident
    args: tuple[Expr, ...]
    span: Span | None = _span()


@dataclass(frozen=True)
class Print:
    args: tuple[Expr, ...]
    span: Span | None = _span()


@dataclass(frozen=True)
class Abort:
    args: tuple[Expr, ...]
    span: Span | None = _span()


@dataclass(frozen=True)
class Return:
    value: Expr | None
    span: Span | None = _span()


@dataclass(frozen=True)
class Units:
    units: tuple[Ident, ...]
    span: Span | None = _span()


@dataclass(frozen=True)
class Pause:
    duration: Expr
    span: Span | None = _span()


@dataclass(frozen=True)
class Signal:
    event: Ident
    span: Span | None = _span()


@dataclass(frozen=True)
class Wait:
    event: Ident
    span: Span | None = _span()


@dataclass(frozen=True)
class Stop:
    span: Span | None = _span()


@dataclass(frozen=True)
class Affix:
    part: Ident
    base: Ident
    at: Expr | None = None
    rigid: bool = False
    span: Span | None = _span()


@dataclass(frozen=True)
class Unfix:
    part: Ident
    base: Ident
    span: Span | None = _span()


@dataclass(frozen=True)
class ModelArg:
    """A parameter of an arm's model: ``vmax = 2*rad/seconds`` or a bare string (a URDF
    file name)."""

    name: Ident | None
    value: Expr
    span: Span | None = _span()


@dataclass(frozen=True)
class ArmDecl:
    """``arm NAME = MODEL(ARGS) [at AT] [from START]``. The checker sets ``spec``: the model
    and its parameters, read once (:mod:`almove.lang.arms`) and checked."""

    name: Ident
    model: Ident
    args: tuple[ModelArg, ...] = ()
    at: Expr | None = None
    start: Expr | None = None
    spec: ArmSpec | None = field(default=None, repr=False, kw_only=True)
    span: Span | None = _span()


@dataclass(frozen=True)
class WhereItem:
    name: Ident
    relation: Relation
    value: Expr
    span: Span | None = _span()


@dataclass(frozen=True)
class ViaPoint:
    point: Expr
    where: tuple[WhereItem, ...] = ()
    span: Span | None = _span()


class Flag(enum.Enum):
    LINEARLY = "linearly"
    CIRCULARLY = "circularly"
    DIRECTLY = "directly"


@dataclass(frozen=True)
class WithClause:
    name: Ident
    relation: Relation
    value: Expr
    span: Span | None = _span()


@dataclass(frozen=True)
class FlagClause:
    flag: Flag
    span: Span | None = _span()


@dataclass(frozen=True)
class Monitor:
    """``on CONDITION do STATEMENT``, checked at every sample of a motion."""

    condition: Expr
    action: Stmt
    span: Span | None = _span()


Clause = Union[WithClause, FlagClause, Monitor]


@dataclass(frozen=True)
class Move:
    mover: Ident
    target: Expr
    via: tuple[ViaPoint, ...] = ()
    clauses: tuple[Clause, ...] = ()
    span: Span | None = _span()


@dataclass(frozen=True)
class Open:
    hand: Expr
    opening: Expr
    span: Span | None = _span()


@dataclass(frozen=True)
class Close:
    hand: Expr
    opening: Expr | None = None
    span: Span | None = _span()


@dataclass(frozen=True)
class Center:
    arm: Expr
    span: Span | None = _span()


@dataclass(frozen=True)
class If:
    condition: Expr
    then: Stmt
    otherwise: Stmt | None = None
    span: Span | None = _span()


@dataclass(frozen=True)
class While:
    condition: Expr
    body: Stmt
    span: Span | None = _span()


@dataclass(frozen=True)
class DoUntil:
    body: tuple[Stmt, ...]
    condition: Expr
    span: Span | None = _span()


@dataclass(frozen=True)
class For:
    var: Ident
    start: Expr
    step: Expr
    until: Expr
    body: Stmt
    span: Span | None = _span()


@dataclass(frozen=True)
class Block:
    body: tuple[Stmt, ...]
    label: str | None = None
    end_label: str | None = None
    span: Span | None = _span()


@dataclass(frozen=True)
class Cobegin:
    branches: tuple[Stmt, ...]
    span: Span | None = _span()


@dataclass(frozen=True)
class Param:
    name: Ident
    type: TypeName
    dimension: Ident | None = None
    span: Span | None = _span()


@dataclass(frozen=True)
class ResultType:
    type: TypeName
    dimension: Ident | None = None
    span: Span | None = _span()


@dataclass(frozen=True)
class ProcDecl:
    name: Ident
    params: tuple[Param, ...]
    body: Stmt
    result: ResultType | None = None
    span: Span | None = _span()


Stmt = Union[Decl, Assign, CallStmt, Print, Abort, Return, Units, Pause, Signal, Wait, Stop,
             Affix, Unfix, ArmDecl, Move, Open, Close, Center, If, While, DoUntil, For, Block,
             Cobegin, ProcDecl]

MOTION_STATEMENTS = (Move, Open, Close, Center)


@dataclass(frozen=True)
class Program:
    body: tuple[Stmt, ...]
    span: Span | None = _span()
