"""Unit words: predeclared scalars, each its size in SI units (docs/language.md, section 3
"Values, types and dimensions")."""

from __future__ import annotations

import math

from .dimension import ANGLE, FORCE, LENGTH, MASS, TIME, Dimension

#: name -> (size in SI units, dimension)
UNIT_WORDS: dict[str, tuple[float, Dimension]] = {
    "m": (1.0, LENGTH),
    "cm": (0.01, LENGTH),
    "mm": (0.001, LENGTH),
    "inches": (0.0254, LENGTH),
    "inch": (0.0254, LENGTH),
    "ft": (0.3048, LENGTH),
    "seconds": (1.0, TIME),
    "sec": (1.0, TIME),
    "msec": (0.001, TIME),
    "jiffies": (1.0 / 60.0, TIME),
    "deg": (math.pi / 180.0, ANGLE),
    "degrees": (math.pi / 180.0, ANGLE),
    "rad": (1.0, ANGLE),
    "radians": (1.0, ANGLE),
    "kg": (1.0, MASS),
    "gm": (0.001, MASS),
    "newtons": (1.0, FORCE),
    "ounces": (0.27801385095378125, FORCE),  # ounce-force
    "oz": (0.27801385095378125, FORCE),
    "lbs": (4.4482216152605, FORCE),  # pound-force
}

#: The dimensions a ``units`` statement can set the unit of.
UNITS_STATEMENT_DIMENSIONS = (LENGTH, ANGLE)
