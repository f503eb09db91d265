"""The one comparison of motion against joint limits, for planning and execution alike.

- :data:`LIMIT_RTOL`: the one tolerance. A position is within its limits up to LIMIT_RTOL x
  max(1, the joint's range) (:func:`position_slack`); a rate or an acceleration up to
  LIMIT_RTOL x its limit + RATE_ATOL (:func:`rate_slack`) (docs/motion.md, "Limit validation").
- :class:`Violation`: a value beyond its limit, for planning, execution and the validator.
- :func:`worst`: for each peak of a planned motion, the factor by which the motion's time must
  stretch to bring it within its bound (a velocity scales as 1/stretch, an acceleration as
  1/stretch^2), and the worst of them, as a :class:`Violation`.
- :func:`first_violation`: the first sample of a trajectory that is beyond a limit.

Planning plans within these limits and execution checks samples against them; this module
depends on nothing but numpy and the errors, so that both can use it.
"""

from __future__ import annotations

import math
import enum
from dataclasses import dataclass

import numpy as np

from ..errors import Quantity

LIMIT_RTOL = 1e-9  # a value within this relative distance of its bound is within it
RATE_ATOL = 1e-12  # [/s or /s^2]: keeps a rate limit at (or near) zero meaningful


class Kind(enum.Enum):
    """How a value is wrong."""

    BEYOND_LIMIT = "beyond its limit"
    NOT_FINITE = "not finite"
    NOT_INCREASING = "not after the previous sample"


@dataclass(frozen=True)
class Violation:
    """A value beyond its limit: the joint (from 0; None for a sample's time stamp), the program
    time [s], the value and the bound it passes (None for a value that is not finite; the
    previous sample's time for a time stamp not later than it); where it was found among a
    trajectory's samples, also the sample's ``index`` and the ``arm``."""

    joint: int | None
    time: float
    value: float
    bound: float | None
    quantity: Quantity
    kind: Kind = Kind.BEYOND_LIMIT
    index: int | None = None
    arm: str | None = None

    def __str__(self) -> str:
        where = f"{self.arm}" if self.joint is None else f"joint {self.joint + 1} of {self.arm}"
        sample = "" if self.index is None else f" (sample {self.index})"
        text = f"{where}: {self.quantity.value} {self.value:.9g} at t = {self.time:.9g} s{sample} is {self.kind.value}"
        return text if self.bound is None else f"{text} {self.bound:.9g}"


def stretch_needs(quantity: Quantity, peak: np.ndarray, bound: np.ndarray) -> np.ndarray:
    """The stretch each peak needs: |peak| / bound for a velocity, its square root for an
    acceleration."""
    ratio = np.abs(peak) / bound
    return ratio if quantity is Quantity.VELOCITY else np.sqrt(ratio)


def worst(needs) -> tuple[float, Violation | None]:
    """From (quantity, peaks, times, joints, bounds) arrays, the largest stretch needed (1 if
    everything fits) and its violation; of needs equal but for rounding (a symmetric profile's
    peaks), the earliest."""
    factor, found = 1.0, None
    for quantity, peak, when, joint, bound in needs:
        need = stretch_needs(quantity, peak, bound)
        if not len(need):
            continue
        top = float(need.max())
        if top > factor:
            factor = top
            tied = np.flatnonzero(need >= top * (1.0 - 1e-12))
            k = int(tied[np.argmin(when[tied])])
            found = Violation(int(joint[k]), float(when[k]), float(peak[k]), float(bound[k]), quantity)
    return factor, found


def sampled_needs(qd: np.ndarray, qdd: np.ndarray, times: np.ndarray, vmax: np.ndarray, amax: np.ndarray):
    """The needs of joint rates and accelerations at samples (N x dof), for :func:`worst`; the
    bounds per joint (dof,) or per sample and joint (N x dof)."""
    n, dof = qd.shape
    joint = np.tile(np.arange(dof), n)
    when = np.repeat(times, dof)
    return ((Quantity.VELOCITY, qd.ravel(), when, joint, np.broadcast_to(vmax, (n, dof)).ravel()),
            (Quantity.ACCELERATION, qdd.ravel(), when, joint, np.broadcast_to(amax, (n, dof)).ravel()))


def position_slack(qmin: np.ndarray, qmax: np.ndarray) -> np.ndarray:
    """How far past a position limit still counts as within it, per joint."""
    return LIMIT_RTOL * np.maximum(1.0, np.abs(qmax - qmin))


def rate_slack(bound: np.ndarray) -> np.ndarray:
    """How far past a rate or acceleration limit still counts as within it, per joint."""
    return LIMIT_RTOL * np.asarray(bound) + RATE_ATOL


def first_violation(times: np.ndarray, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray, qmin, qmax, vmax,
                    amax) -> Violation | None:
    """The first limit broken by the samples (N x dof each), positions checked first, then
    rates, then accelerations; None if every sample is within every limit."""
    slack = position_slack(qmin, qmax)
    checks = (
        (Quantity.POSITION, q > qmax + slack, q, qmax),
        (Quantity.POSITION, q < qmin - slack, q, qmin),
        (Quantity.VELOCITY, np.abs(qd) > vmax + rate_slack(vmax), qd, vmax),
        (Quantity.ACCELERATION, np.abs(qdd) > amax + rate_slack(amax), qdd, amax),
    )
    for quantity, bad, values, bounds in checks:
        if bad.any():
            i, j = np.argwhere(bad)[0]
            return Violation(int(j), float(times[i]), float(values[i, j]), float(bounds[j]), quantity)
    return None


def ceil_ms(seconds: float) -> float:
    """A duration rounded up to the millisecond, for a hint that fits when pasted."""
    return math.ceil(seconds * 1000 * (1 + 1e-12)) / 1000
