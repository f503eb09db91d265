"""Static types of AL expressions: a kind and, for scalars and vectors, a dimension.

The checker infers them before anything runs. ``ANY`` is the dimension of a procedure
parameter declared without a dimension word: it agrees with every dimension statically and is
checked at run time instead. A joints value carries the dimension of each entry where the
checker knows them (``joints(10*deg, 5*cm)``, ``joints(barm)``).
"""

from __future__ import annotations

import enum
from dataclasses import dataclass

from ..values.dimension import DIMENSIONLESS, Dimension
from .ast import TypeName


class Kind(enum.Enum):
    SCALAR = "scalar"
    VECTOR = "vector"
    ROT = "rot"
    FRAME = "frame"
    TRANS = "trans"
    BOOLEAN = "boolean"
    STRING = "string"
    EVENT = "event"
    JOINTS = "joints"
    ARM = "arm"
    HAND = "hand"


KIND_OF_TYPE = {t: Kind(t.value) for t in TypeName}
DIMENSIONED = (Kind.SCALAR, Kind.VECTOR)


class _AnyDimension:
    """The dimension of a value whose dimension is only known at run time."""

    _instance = None

    def __new__(cls):
        if cls._instance is None:
            cls._instance = super().__new__(cls)
        return cls._instance

    def __repr__(self) -> str:
        return "ANY"

    def describe(self) -> str:
        return "a quantity of any dimension"


ANY = _AnyDimension()
Dim = Dimension | _AnyDimension


def dim_mul(a: Dim, b: Dim) -> Dim:
    return ANY if ANY in (a, b) else a * b


def dim_div(a: Dim, b: Dim) -> Dim:
    return ANY if ANY in (a, b) else a / b


@dataclass(frozen=True)
class SType:
    kind: Kind
    dim: Dim | None = None
    #: For joints: the dimension of each entry, or None when it is known only at run time (a
    #: procedure's joints parameter, variables assigned joints of different shapes).
    entries: tuple[Dim, ...] | None = None

    def describe(self) -> str:
        if self.kind in DIMENSIONED and self.dim is not None:
            if self.dim is ANY:
                return f"a {self.kind.value}"
            if self.kind is Kind.SCALAR:
                return self.dim.describe()
            return f"a vector of {self.dim.describe().removeprefix('a ').removeprefix('an ')}" \
                if self.dim != DIMENSIONLESS else "a dimensionless vector"
        article = "an" if self.kind.value[0] in "aeiou" else "a"
        return f"{article} {self.kind.value}"


def scalar(dim: Dim) -> SType:
    return SType(Kind.SCALAR, dim)


def vector(dim: Dim) -> SType:
    return SType(Kind.VECTOR, dim)


def joints(entries: tuple[Dim, ...] | None) -> SType:
    return SType(Kind.JOINTS, entries=entries)


BOOLEAN = SType(Kind.BOOLEAN)
STRING = SType(Kind.STRING)
ROT = SType(Kind.ROT)
FRAME = SType(Kind.FRAME)
TRANS = SType(Kind.TRANS)
JOINTS = SType(Kind.JOINTS)
EVENT = SType(Kind.EVENT)
