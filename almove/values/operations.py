"""Operators and built-in functions on run-time values (docs/language.md, "Operators and functions").

The checker has already matched kinds and dimensions; these functions still check dimensions
(cheaply) because values from procedures whose parameters carry no dimension word are only
known at run time. Failures raise :class:`ValueFault` / :class:`DimensionFault`.
"""

from __future__ import annotations

import math

import numpy as np

from .dimension import ANGLE, DIMENSIONLESS, LENGTH, Dimension
from .quantities import (DimensionFault, Frame, Joints, Pose, Rot, Scalar, Trans, ValueFault, Vector,
                         axis_angle, finite, rotation_about)


def _same(a: Dimension, b: Dimension, verb: str) -> Dimension:
    if a != b:
        raise DimensionFault(f"cannot {verb} {a.describe()} and {b.describe()}")
    return a


def _checked(xyz: np.ndarray) -> np.ndarray:
    if not np.all(np.isfinite(xyz)):
        raise ValueFault("the result is not a finite vector")
    return xyz


def _finite_pose(rot: np.ndarray, pos: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    return rot, _checked(pos)


def add(a, b):
    match a, b:
        case Scalar(x, d), Scalar(y, e):
            return Scalar(finite(x + y), _same(d, e, "add"))
        case Vector(x, d), Vector(y, e):
            return Vector(_checked(x + y), _same(d, e, "add"))
        case Pose(), Vector(y, e):
            _same(e, LENGTH, "add")
            return type(a)(a.rot, _checked(a.pos + y))
    raise ValueFault(f"cannot add {type(a).__name__} and {type(b).__name__}")


def sub(a, b):
    match a, b:
        case Scalar(x, d), Scalar(y, e):
            return Scalar(finite(x - y), _same(d, e, "subtract"))
        case Vector(x, d), Vector(y, e):
            return Vector(_checked(x - y), _same(d, e, "subtract"))
        case Pose(), Vector(y, e):
            _same(e, LENGTH, "subtract")
            return type(a)(a.rot, _checked(a.pos - y))
    raise ValueFault(f"cannot subtract {type(b).__name__} from {type(a).__name__}")


def neg(a):
    match a:
        case Scalar(x, d):
            return Scalar(-x, d)
        case Vector(x, d):
            return Vector(-x, d)
    raise ValueFault(f"cannot negate {type(a).__name__}")


def compose(a: Pose, b: Pose) -> tuple[np.ndarray, np.ndarray]:
    """``a * b``: the pose ``b`` given relative to ``a``."""
    return a.rot @ b.rot, a.rot @ b.pos + a.pos


def mul(a, b):
    match a, b:
        case Scalar(x, d), Scalar(y, e):
            return Scalar(finite(x * y), d * e)
        case (Scalar(x, d), Vector(v, e)) | (Vector(v, e), Scalar(x, d)):
            return Vector(_checked(x * v), d * e)
        case Rot(r), Rot(q):
            return Rot(r @ q)
        case Rot(r), Vector(v, d):
            return Vector(_checked(r @ v), d)
        case Trans(), Trans():
            return Trans(*_finite_pose(*compose(a, b)))
        case Pose(), Pose():
            return Frame(*_finite_pose(*compose(a, b)))
        case Pose(), Vector(v, d):
            _same(d, LENGTH, "transform")
            return Vector(_checked(a.rot @ v + a.pos), LENGTH)
    raise ValueFault(f"cannot multiply {type(a).__name__} and {type(b).__name__}")


def div(a, b):
    match a, b:
        case Scalar(x, d), Scalar(y, e):
            if y == 0:
                raise ValueFault("division by zero")
            return Scalar(finite(x / y), d / e)
        case Vector(v, d), Scalar(y, e):
            if y == 0:
                raise ValueFault("division by zero")
            return Vector(_checked(v / y), d / e)
    raise ValueFault(f"cannot divide {type(a).__name__} by {type(b).__name__}")


def dot(a: Vector, b: Vector) -> Scalar:
    return Scalar(finite(float(np.dot(a.xyz, b.xyz))), a.dim * b.dim)


def power(a: Scalar, b: Scalar) -> Scalar:
    _same(b.dim, DIMENSIONLESS, "raise to")
    if a.dim.is_dimensionless:
        if a.value == 0 and b.value < 0:
            raise ValueFault("zero raised to a negative power")
        if a.value < 0 and b.value != int(b.value):
            raise ValueFault("a negative number raised to a fractional power")
        try:
            return Scalar(finite(math.pow(a.value, b.value)), DIMENSIONLESS)
        except OverflowError:
            raise ValueFault("the result is too large") from None
    if b.value != int(b.value):
        raise DimensionFault(f"{a.dim.describe()} can only be raised to a whole number")
    n = int(b.value)
    if a.value == 0 and n < 0:
        raise ValueFault("zero raised to a negative power")
    try:
        return Scalar(finite(math.pow(a.value, n)), a.dim ** n)
    except OverflowError:
        raise ValueFault("the result is too large") from None


def norm(v: np.ndarray) -> float:
    """|v| without overflow or underflow for components near the ends of the float range."""
    scale = float(np.max(np.abs(v)))
    if scale == 0.0 or not math.isfinite(scale):
        return scale
    return scale * float(np.linalg.norm(v / scale))


def magnitude(a) -> Scalar:
    """``|a|``: a vector's length, a scalar's absolute value, and for joints the largest
    absolute entry (the fastest joint of ``|qd(barm)|``), whose entries need one dimension."""
    match a:
        case Vector(v, d):
            return Scalar(finite(norm(v)), d)
        case Scalar(x, d):
            return Scalar(abs(x), d)
        case Joints(values):
            dims = {v.dim for v in values}
            if len(dims) > 1:
                raise DimensionFault("|...| of joints is the largest of its entries, so they must have one "
                                     "dimension, not " + " and ".join(sorted(d.describe() for d in dims)))
            return Scalar(max(abs(v.value) for v in values), values[0].dim)
    raise ValueFault(f"cannot take the magnitude of {type(a).__name__}")


def joint(a: Joints, i: Scalar) -> Scalar:
    """``a[i]``: entry ``i`` of a joints value, counted from 1."""
    if not i.dim.is_dimensionless:
        raise DimensionFault(f"an index is a whole number, not {i.dim.describe()}")
    if not (math.isfinite(i.value) and i.value == int(i.value)):
        raise ValueFault(f"an index is a whole number, not {i.value:.9g}")
    n = len(a.values)
    if not 1 <= i.value <= n:
        raise ValueFault(f"this joints value has {n} joint{'s' * (n != 1)}, counted from 1: there is no "
                         f"joint {i.value:.9g}")
    return a.values[int(i.value) - 1]


def wrt(v: Vector, f) -> Vector:
    rot = f.matrix if isinstance(f, Rot) else f.rot
    return Vector(_checked(rot @ v.xyz), v.dim)


#: Vectors, rots, frames and trans are equal when every component agrees within this
#: (relative to the larger magnitude, at least 1): rounding noise of rotations is not a difference.
SPATIAL_TOLERANCE = 1e-9


def _close(x: np.ndarray, y: np.ndarray) -> bool:
    scale = max(1.0, float(np.max(np.abs(x))), float(np.max(np.abs(y))))
    return bool(np.all(np.abs(x - y) <= SPATIAL_TOLERANCE * scale))


def equal(a, b) -> bool:
    match a, b:
        case Scalar(x, d), Scalar(y, e):
            return _same(d, e, "compare") is not None and x == y
        case Vector(x, d), Vector(y, e):
            return _same(d, e, "compare") is not None and _close(x, y)
        case Rot(r), Rot(q):
            return _close(r, q)
        case Pose(), Pose():
            return type(a) is type(b) and _close(a.rot, b.rot) and _close(a.pos, b.pos)
    return a == b


def order(a: Scalar, b: Scalar) -> float:
    """Negative, zero or positive as ``a`` is below, equal to or above ``b``."""
    _same(a.dim, b.dim, "compare")
    return a.value - b.value if a.value != b.value else 0.0


def coerce(a: Scalar | Vector, dim: Dimension, unit: float | None):
    """A value that must have dimension ``dim``; a dimensionless one is in ``unit``."""
    if a.dim == dim:
        return a
    if a.dim.is_dimensionless:
        if unit is None:
            raise DimensionFault(f"a bare number stands where {dim.describe()} is needed")
        if isinstance(a, Scalar):
            return Scalar(a.value * unit, dim)
        return Vector(a.xyz * unit, dim)
    raise DimensionFault(f"{a.dim.describe()} stands where {dim.describe()} is needed")


def coerce_joints(a: Joints, dims: tuple[Dimension, ...], units: dict[Dimension, float]) -> Joints:
    """``a`` where an arm's joints of dimensions ``dims`` are needed: a dimensionless entry
    whose joint's dimension has a unit in ``units`` is in that unit. Anything else is left as it
    is, for the arm's own check of its joint values."""
    if len(a.values) != len(dims):
        return a
    return Joints(tuple(Scalar(v.value * units[d], d) if v.dim.is_dimensionless and d in units else v
                        for v, d in zip(a.values, dims)))


# --- built-in functions ----------------------------------------------------------------------


def _angle(a: Scalar) -> float:
    _same(a.dim, ANGLE, "use as an angle")
    return finite(a.value, "angle")


def _ratio(a: Scalar, name: str) -> float:
    _same(a.dim, DIMENSIONLESS, f"take {name} of")
    if not -1.0 <= a.value <= 1.0:
        raise ValueFault(f"{name} is defined for numbers from -1 to 1, not {a.value:.9g}")
    return a.value


def make_rot(axis: Vector, angle: Scalar) -> Rot:
    return Rot(rotation_about(axis.xyz, finite(_angle(angle), "angle")))


def make_pose(kind: type[Pose], rot: Rot, position: Vector) -> Pose:
    _same(position.dim, LENGTH, "use as a position")
    return kind(rot.matrix, position.xyz)


def inverse(a):
    match a:
        case Rot(r):
            return Rot(r.T)
        case Pose(rot, pos):
            return type(a)(rot.T, -(rot.T @ pos))
    raise ValueFault(f"cannot invert {type(a).__name__}")


def builtin(name: str, args: list):
    """The built-in function ``name`` applied to ``args`` (already checked statically)."""
    match name:
        case "sin" | "cos" | "tan":
            x = _angle(args[0])
            return Scalar(finite(getattr(math, name)(x)), DIMENSIONLESS)
        case "asin" | "acos":
            return Scalar(getattr(math, name)(_ratio(args[0], name)), ANGLE)
        case "atan2":
            y, x = args
            _same(y.dim, x.dim, "take atan2 of")
            return Scalar(math.atan2(y.value, x.value), ANGLE)
        case "sqrt":
            (a,) = args
            if a.value < 0:
                raise ValueFault(f"the square root of a negative number ({a.value:.9g})")
            root = a.dim.root(2)
            if root is None:
                raise DimensionFault(f"the square root of {a.dim.describe()} has no dimension")
            return Scalar(math.sqrt(a.value), root)
        case "abs":
            return Scalar(abs(args[0].value), args[0].dim)
        case "min" | "max":
            best = args[0]
            for a in args[1:]:
                side = order(a, best)
                if (side < 0) if name == "min" else (side > 0):
                    best = a
            return best
        case "pos":
            return Vector(args[0].pos, LENGTH)
        case "orient":
            return Rot(args[0].rot)
        case "axis":
            return Vector(axis_angle(args[0].matrix)[0], DIMENSIONLESS)
        case "angle":
            return Scalar(axis_angle(args[0].matrix)[1], ANGLE)
        case "inv":
            return inverse(args[0])
        case "cross":
            v, w = args
            return Vector(_checked(np.cross(v.xyz, w.xyz)), v.dim * w.dim)
        case "unit":
            (v,) = args
            length = norm(v.xyz)
            if length == 0.0:
                raise ValueFault("unit(v) of a zero vector")
            return Vector(_checked((v.xyz / np.max(np.abs(v.xyz))) / (length / np.max(np.abs(v.xyz)))),
                          DIMENSIONLESS)
    raise ValueFault(f"unknown function {name}")
