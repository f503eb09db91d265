"""What a motion statement asks of the planner, in SI units and joint space."""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass, field

import numpy as np

from ..errors import Span
from .plan import SAMPLE_TOLERANCE, Profile, Space

#: A duration (``with duration``, ``where duration``, ``pause``) is 0 s or within this range [s]:
#: shorter ones are below the resolution of the time axis (samples closer than SAMPLE_TOLERANCE
#: are one time), longer ones (about 32 years) overflow the profiles' polynomials.
MIN_DURATION = SAMPLE_TOLERANCE
MAX_DURATION = 1e9


def duration_problem(seconds: float, what: str = "a duration") -> tuple[str, str] | None:
    """(message, hint) saying why ``seconds`` cannot be a duration, or None if it can."""
    if not (math.isfinite(seconds) and seconds >= 0):
        return (f"{what} must be zero or more, and finite, not {seconds:.9g} s",
                "a motion or pause cannot take negative or endless time")
    if 0 < seconds < MIN_DURATION:
        return (f"{what} must be 0 s or at least {MIN_DURATION:g} s (the resolution of the time axis), "
                f"not {seconds:.9g} s", "give 0 s for no time at all, or a duration of at least 1 ns")
    if seconds > MAX_DURATION:
        return (f"{what} must be at most {MAX_DURATION:g} s (about 32 years), not {seconds:.9g} s",
                "is the unit right? durations are in seconds unless a unit word says otherwise")
    return None


class Relation(enum.Enum):
    EQ = "="
    LE = "<="
    GE = ">="


@dataclass(frozen=True, eq=False)
class Limits:
    """Joint limits in force for one motion: position [rad|m], velocity [/s], acceleration [/s^2]."""

    qmin: np.ndarray
    qmax: np.ndarray
    vmax: np.ndarray
    amax: np.ndarray
    units: tuple[str, ...]  # "rad" or "m" per joint, for messages

    def scaled(self, speed_factor: float) -> Limits:
        """``speed_factor`` k: velocity limits times k, acceleration limits times k^2."""
        return Limits(self.qmin, self.qmax, self.vmax * speed_factor,
                      self.amax * speed_factor ** 2, self.units)

    def bounded(self, velocity: np.ndarray | None, acceleration: np.ndarray | None) -> Limits:
        """The tighter of these limits and a motion's own bounds."""
        v = self.vmax if velocity is None else np.minimum(self.vmax, velocity)
        a = self.amax if acceleration is None else np.minimum(self.amax, acceleration)
        return Limits(self.qmin, self.qmax, v, a, self.units)


@dataclass(frozen=True, eq=False)
class DurationSpec:
    relation: Relation | None = None  # None: the default speed
    value: float = 0.0  # [s]
    span: Span | None = None


@dataclass(frozen=True, eq=False)
class JointMotionRequest:
    """A joint-space motion through ``points`` (path points: row 0 is the start)."""

    arm: str
    line: int
    points: np.ndarray  # (m + 1, dof)
    t0: float
    limits: Limits
    profile: Profile = Profile.SPLINE
    duration: DurationSpec = field(default_factory=DurationSpec)
    pinned: tuple[float | None, ...] = ()  # per segment: `where duration` of the point it ends at
    via_velocities: dict[int, np.ndarray] = field(default_factory=dict)  # point index -> velocity
    cruise: np.ndarray | None = None  # `with velocity = V`, lspb and trapezoid
    blend: np.ndarray | None = None  # `with acceleration = A`, lspb and trapezoid
    synchronized: bool = True
    span: Span | None = None
    point_spans: tuple[Span | None, ...] = ()
    space: Space = Space.JOINT

    @property
    def segments(self) -> int:
        return len(self.points) - 1
