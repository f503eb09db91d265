"""The one comparison of motion against joint limits, for planning and execution alike.

- :data:`LIMIT_RTOL`: the one tolerance. A position is within its limits up to LIMIT_RTOL x
  max(1, the joint's range); a rate or an acceleration up to LIMIT_RTOL x its limit
  (docs/motion.md, "Limit validation").
- :func:`worst`: for each peak of a planned motion, the factor by which the motion's time must
  stretch to bring it within its bound (a velocity scales as 1/stretch, an acceleration as
  1/stretch^2), and the worst of them, as a :class:`Violation`.
- :func:`first_violation`: the first sample of a trajectory that is beyond a limit.

Planning plans within these limits and execution checks samples against them; this module
depends on nothing but numpy and the errors, so that both can use it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import Quantity

LIMIT_RTOL = 1e-9  # a value within this relative distance of its bound is within it


@dataclass(frozen=True)
class Violation:
    """A joint beyond one of its limits: its index (from 0), the program time [s], the value
    and the bound it passes."""

    joint: int
    time: float
    value: float
    bound: float
    quantity: Quantity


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


def first_violation(times: np.ndarray, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray, qmin, qmax, vmax,
                    amax) -> Violation | None:
    """The first limit broken by the samples (N x dof each), positions checked first, then
    rates, then accelerations; None if every sample is within every limit."""
    slack = position_slack(qmin, qmax)
    checks = (
        (Quantity.POSITION, q > qmax + slack, q, qmax),
        (Quantity.POSITION, q < qmin - slack, q, qmin),
        (Quantity.VELOCITY, np.abs(qd) > vmax * (1 + LIMIT_RTOL), qd, vmax),
        (Quantity.ACCELERATION, np.abs(qdd) > amax * (1 + LIMIT_RTOL), qdd, amax),
    )
    for quantity, bad, values, bounds in checks:
        if bad.any():
            i, j = np.argwhere(bad)[0]
            return Violation(int(j), float(times[i]), float(values[i, j]), float(bounds[j]), quantity)
    return None


def ceil_ms(seconds: float) -> float:
    """A duration rounded up to the millisecond, for a hint that fits when pasted."""
    return math.ceil(seconds * 1000 * (1 + 1e-12)) / 1000
