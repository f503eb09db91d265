"""Cubic and quintic polynomials between two path points.

Craig, Introduction to Robotics, ch. 7 (seeds/003, slides 7.8-7.19; Niku ex. 5.1-5.2 in
seeds/002): a cubic meets position and velocity at both ends (eq. 7.11),

    a0 = q0,  a1 = v0,  a2 = 3(q1 - q0)/T^2 - 2 v0/T - v1/T,  a3 = -2(q1 - q0)/T^3 + (v0 + v1)/T^2;

a quintic also meets the accelerations (eq. 7.19). Vectorised over joints: ``q0`` etc. may be
arrays, and the result is (..., 6).
"""

from __future__ import annotations

import math

import numpy as np

#: A rest-to-rest polynomial over a distance D in time T peaks at |qd| = V D / T (half-way) and
#: |qdd| = A D / T^2, (V, A): the cubic (v0 = v1 = 0) at 3/2 and 6 (at both ends), the quintic
#: (zero end accelerations too) at 15/8 and 10/sqrt(3) (at T (1/2 -+ sqrt(3)/6)).
CUBIC_PEAKS = (1.5, 6.0)
QUINTIC_PEAKS = (15.0 / 8.0, 10.0 / math.sqrt(3.0))


def rest_to_rest_time(peaks: tuple[float, float], delta: np.ndarray, vmax: np.ndarray,
                      amax: np.ndarray) -> float:
    """The shortest T in which the rest-to-rest polynomial with these ``peaks`` (CUBIC_PEAKS,
    QUINTIC_PEAKS) over ``delta`` (per joint) keeps every joint within vmax and amax."""
    v, a = peaks
    d = np.abs(delta)
    return float(np.max(np.maximum(v * d / vmax, np.sqrt(a * d / amax))))


def cubic(q0, q1, v0, v1, duration: float) -> np.ndarray:
    q0, q1, v0, v1 = np.broadcast_arrays(*(np.asarray(x, dtype=float) for x in (q0, q1, v0, v1)))
    T = float(duration)
    c = np.zeros(q0.shape + (6,))
    c[..., 0] = q0
    c[..., 1] = v0
    c[..., 2] = 3.0 * (q1 - q0) / T**2 - (2.0 * v0 + v1) / T
    c[..., 3] = -2.0 * (q1 - q0) / T**3 + (v0 + v1) / T**2
    return c


def quintic(q0, q1, v0, v1, a0, a1, duration: float) -> np.ndarray:
    q0, q1, v0, v1, a0, a1 = np.broadcast_arrays(
        *(np.asarray(x, dtype=float) for x in (q0, q1, v0, v1, a0, a1)))
    T = float(duration)
    d = q1 - q0
    c = np.zeros(q0.shape + (6,))
    c[..., 0] = q0
    c[..., 1] = v0
    c[..., 2] = a0 / 2.0
    c[..., 3] = (20 * d - (8 * v1 + 12 * v0) * T - (3 * a0 - a1) * T**2) / (2 * T**3)
    c[..., 4] = (-30 * d + (14 * v1 + 16 * v0) * T + (3 * a0 - 2 * a1) * T**2) / (2 * T**4)
    c[..., 5] = (12 * d - 6 * (v1 + v0) * T - (a1 - a0) * T**2) / (2 * T**5)
    return c
