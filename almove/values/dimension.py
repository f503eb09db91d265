"""Physical dimensions: exponents of length, time, angle and mass.

AL made dimensions first-class: ``2*cm + 1*seconds`` is an error found before the program
runs. A :class:`Dimension` is the exponent vector of a quantity; ``*`` and ``/`` add and
subtract exponents, ``**`` scales them. Values are stored in SI units (m, s, rad, kg), so the
dimension alone says how to print a value.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True, slots=True)
class Dimension:
    """Exponents of length [m], time [s], angle [rad] and mass [kg]."""

    length: int = 0
    time: int = 0
    angle: int = 0
    mass: int = 0

    def __mul__(self, other: Dimension) -> Dimension:
        return Dimension(self.length + other.length, self.time + other.time,
                         self.angle + other.angle, self.mass + other.mass)

    def __truediv__(self, other: Dimension) -> Dimension:
        return Dimension(self.length - other.length, self.time - other.time,
                         self.angle - other.angle, self.mass - other.mass)

    def __pow__(self, exponent: int) -> Dimension:
        return Dimension(self.length * exponent, self.time * exponent,
                         self.angle * exponent, self.mass * exponent)

    def root(self, degree: int) -> Dimension | None:
        """The dimension whose ``degree``-th power is this one, or None if there is none."""
        exps = (self.length, self.time, self.angle, self.mass)
        if any(e % degree for e in exps):
            return None
        return Dimension(*(e // degree for e in exps))

    @property
    def is_dimensionless(self) -> bool:
        return self == DIMENSIONLESS

    def si_unit(self) -> str:
        """The SI unit this dimension is printed with: ``m``, ``rad/s``, ``N``, ``kg*m^2``."""
        if self in _NAMED_UNITS:
            return _NAMED_UNITS[self]
        parts = (("kg", self.mass), ("m", self.length), ("rad", self.angle), ("s", self.time))
        num = [_power(sym, e) for sym, e in parts if e > 0]
        den = [_power(sym, -e) for sym, e in parts if e < 0]
        text = "*".join(num) if num else ("1" if den else "")
        if den:
            text += "/" + (den[0] if len(den) == 1 else "(" + "*".join(den) + ")")
        return text

    def describe(self) -> str:
        """A name for messages: 'a length (m)', 'a dimensionless number'."""
        if self.is_dimensionless:
            return "a dimensionless number"
        name = DIMENSION_NAMES.get(self)
        if name:
            article = "an" if name[0] in "aeiou" else "a"
            return f"{article} {name.replace('_', ' ')} ({self.si_unit()})"
        return f"a quantity in {self.si_unit()}"


def _power(symbol: str, exponent: int) -> str:
    return symbol if exponent == 1 else f"{symbol}^{exponent}"


DIMENSIONLESS = Dimension()
LENGTH = Dimension(length=1)
TIME = Dimension(time=1)
ANGLE = Dimension(angle=1)
MASS = Dimension(mass=1)
FORCE = MASS * LENGTH / TIME**2
TORQUE = FORCE * LENGTH

_NAMED_UNITS = {FORCE: "N", TORQUE: "N*m"}

#: Dimension words usable in declarations (``distance scalar d;``), docs/language.md section 3.
DIMENSION_WORDS: dict[str, Dimension] = {
    "distance": LENGTH,
    "time": TIME,
    "angle": ANGLE,
    "velocity": LENGTH / TIME,
    "angular_velocity": ANGLE / TIME,
    "acceleration": LENGTH / TIME**2,
    "angular_acceleration": ANGLE / TIME**2,
    "mass": MASS,
    "force": FORCE,
    "torque": TORQUE,
    "dimensionless": DIMENSIONLESS,
}

DIMENSION_NAMES = {dim: word for word, dim in DIMENSION_WORDS.items() if word != "dimensionless"}
DIMENSION_NAMES[LENGTH] = "length"
