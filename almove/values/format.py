"""How ``print`` writes values (docs/language.md, section 3 "print").

Numbers have 9 significant digits followed by their SI unit (``0.0962 m``, ``1.57079633 rad``,
``0.25 m/s``); dimensionless numbers are bare. A vector prints as its three components and
one unit, a rot as its axis and angle, a frame or trans as its rot and position. Inside
vectors, rots and frames a component smaller than 1e-12 times the largest one (or than 1e-12
when every component is below 1) prints as 0, so that rounding noise from rotations (6.1e-17)
does not bury the value.
"""

from __future__ import annotations

import numpy as np

from .dimension import Dimension
from .quantities import Event, Frame, Joints, Rot, Scalar, Trans, Vector, axis_angle

SIGNIFICANT_DIGITS = 9
NOISE = 1e-12


def format_number(x: float) -> str:
    text = f"{x:.{SIGNIFICANT_DIGITS}g}"
    return "0" if text == "-0" else text


def with_unit(text: str, dim: Dimension) -> str:
    unit = dim.si_unit()
    return f"{text} {unit}" if unit else text


def _components(xyz: np.ndarray) -> str:
    scale = float(np.max(np.abs(xyz))) if xyz.size else 0.0
    clean = np.where(np.abs(xyz) <= NOISE * max(scale, 1.0), 0.0, xyz)
    return "[" + ", ".join(format_number(float(c)) for c in clean) + "]"


def _rot(matrix: np.ndarray) -> str:
    axis, angle = axis_angle(matrix)
    if angle <= NOISE:
        return "nilrot"
    return f"rot({_components(axis)}, {format_number(angle)} rad)"


def format_value(value: object) -> str:
    match value:
        case bool():
            return "true" if value else "false"
        case str():
            return value
        case Scalar(v, dim):
            return with_unit(format_number(v), dim)
        case Vector(xyz, dim):
            return with_unit(_components(xyz), dim)
        case Rot(matrix):
            return _rot(matrix)
        case Trans(rot, pos):
            return f"trans({_rot(rot)}, {with_unit(_components(pos), Dimension(length=1))})"
        case Frame(rot, pos):
            return f"frame({_rot(rot)}, {with_unit(_components(pos), Dimension(length=1))})"
        case Joints(values):
            return "joints(" + ", ".join(format_value(q) for q in values) + ")"
        case Event(name, pending):
            return f"event {name} ({len(pending)} pending)"
    raise TypeError(f"cannot format {value!r}")
