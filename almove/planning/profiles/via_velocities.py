"""Velocities at via points (Craig ch. 7, seeds/003 slides 7.12-7.16).

- :func:`heuristic`: Craig's option 2: zero where the slope changes sign (or is zero on either
  side), else the average of the slopes of the segments before and after the via point.
- :func:`continuous_acceleration`: option 3, the cubic spline: the via velocities for which the
  acceleration of consecutive cubics agrees at every via point, with the given velocities at the
  two ends (zero for rest-to-rest).
"""

from __future__ import annotations

import numpy as np


def heuristic(points: np.ndarray, durations: np.ndarray) -> np.ndarray:
    """points (m+1, n), durations (m,) -> velocities (m+1, n), zero at both ends."""
    slopes = np.diff(points, axis=0) / durations[:, None]
    v = np.zeros_like(points)
    before, after = slopes[:-1], slopes[1:]
    same_sign = np.sign(before) * np.sign(after) > 0
    v[1:-1] = np.where(same_sign, (before + after) / 2.0, 0.0)
    return v


def continuous_acceleration(points: np.ndarray, durations: np.ndarray, v_start=None, v_end=None
                            ) -> np.ndarray:
    """Clamped cubic spline: for each interior point i (segments h_{i-1} before, h_i after)

        (2/h_{i-1}) v_{i-1} + 4 (1/h_{i-1} + 1/h_i) v_i + (2/h_i) v_{i+1}
            = 6 (q_{i+1} - q_i)/h_i^2 + 6 (q_i - q_{i-1})/h_{i-1}^2,

    equating the end acceleration of one cubic with the start acceleration of the next."""
    m = len(durations)
    v = np.zeros_like(points)
    if v_start is not None:
        v[0] = v_start
    if v_end is not None:
        v[-1] = v_end
    if m < 2:
        return v
    h = durations
    delta = np.diff(points, axis=0)
    # Row k is interior point i = k + 1: a tridiagonal system, strictly diagonally dominant.
    lower = 2.0 / h[:-1]  # the weight of v_{i-1} (unused in the first row)
    diag = 4.0 / h[:-1] + 4.0 / h[1:]
    upper = 2.0 / h[1:]  # the weight of v_{i+1} (unused in the last row)
    rhs = 6.0 * delta[1:] / h[1:, None] ** 2 + 6.0 * delta[:-1] / h[:-1, None] ** 2
    rhs[0] -= 2.0 / h[0] * v[0]
    rhs[-1] -= 2.0 / h[-1] * v[-1]
    v[1:-1] = _tridiagonal(lower, diag, upper, rhs)
    return v


def _tridiagonal(lower: np.ndarray, diag: np.ndarray, upper: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    """x with lower[k] x[k-1] + diag[k] x[k] + upper[k] x[k+1] = rhs[k] (every column of rhs at
    once): forward elimination and back substitution (the Thomas algorithm), stable without
    pivoting for a diagonally dominant system. Each step is elementwise, so unlike LAPACK's
    solve the round-off is the same on every CPU (golden files print it)."""
    size = len(diag)
    d, r = diag.astype(float), rhs.astype(float)
    for k in range(1, size):
        w = lower[k] / d[k - 1]
        d[k] = d[k] - w * upper[k - 1]
        r[k] = r[k] - w * r[k - 1]
    x = np.empty_like(r)
    x[-1] = r[-1] / d[-1]
    for k in range(size - 2, -1, -1):
        x[k] = (r[k] - upper[k] * x[k + 1]) / d[k]
    return x
