"""The one comparison of planned motion against joint limits, for joint-space and Cartesian
planning alike: for each peak, the factor by which the motion's time must stretch to bring it
within its bound (a velocity scales as 1/stretch, an acceleration as 1/stretch^2), and the
worst of them."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

LIMIT_RTOL = 1e-9  # a value within this relative distance of its bound is within it


@dataclass(frozen=True)
class Violation:
    joint: int
    time: float  # [s] program time
    value: float
    bound: float
    quantity: str  # "velocity" or "acceleration"


def stretch_needs(quantity: str, peak: np.ndarray, bound: np.ndarray) -> np.ndarray:
    """The stretch each peak needs: |peak| / bound for a velocity, its square root for an
    acceleration."""
    ratio = np.abs(peak) / bound
    return ratio if quantity == "velocity" else np.sqrt(ratio)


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
    return (("velocity", qd.ravel(), when, joint, np.broadcast_to(vmax, (n, dof)).ravel()),
            ("acceleration", qdd.ravel(), when, joint, np.broadcast_to(amax, (n, dof)).ravel()))


def ceil_ms(seconds: float) -> float:
    """A duration rounded up to the millisecond, for a hint that fits when pasted."""
    return math.ceil(seconds * 1000 * (1 + 1e-12)) / 1000
