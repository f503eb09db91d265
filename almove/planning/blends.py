"""Corner blends between two straight lines in any number of dimensions (a Cartesian path's six,
a joint path's N): curves that leave and join the lines in their direction and with zero
curvature, so that a path of lines and blends is smooth to its second derivative."""

from __future__ import annotations

import math

import numpy as np

_SMOOTHSTEP = np.array([0, 0, 0, 10, -15, 6], dtype=float)  # w(u): 0 -> 1, w' = w'' = 0 at both ends


def _bezier_coefficients(points: np.ndarray) -> np.ndarray:
    """Power-basis coefficients in u of the Bezier curve with these control points (rows)."""
    n = len(points) - 1
    out = np.zeros_like(points)
    for k in range(n + 1):
        for i in range(k + 1):
            out[k] += math.comb(n, k) * math.comb(k, i) * (-1) ** (k - i) * points[i]
    return out


def _in_x(coeffs_u: np.ndarray, scale: float) -> np.ndarray:
    """Coefficients in x = scale * u from those in u."""
    return coeffs_u / scale ** np.arange(len(coeffs_u))[:, None]


def corner_blend(e_in: np.ndarray, e_out: np.ndarray, before: float, after: float, exact: bool) -> tuple[np.ndarray, float]:
    """The blend of a corner at the origin, from -before * e_in on the incoming line to
    after * e_out on the outgoing one (unit directions): (coefficients in x, rows by power,
    and the blend's length in x, x advancing at unit rate where it leaves and joins the lines). ``exact``: the two lines mixed by a quintic weight, which passes through the
    corner; else a quintic Bezier curve with its control points on the lines, which cuts it."""
    if exact:
        total = before + after
        # y = l1 + w(x / total) (l2 - l1), l1 = (x - before) e_in, l2 = (x - before) e_out
        line = np.array([-before, 1.0])
        w = _in_x(_SMOOTHSTEP[:, None], total)[:, 0]
        mixed = np.polynomial.polynomial.polymul(w, line)
        coeffs = np.zeros((len(mixed), len(e_in)))
        coeffs[:2] += np.outer(line, e_in)
        coeffs += np.outer(mixed, e_out - e_in)
        return coeffs, total
    c = (before + after) / 8.0
    start, end = -before * e_in, after * e_out
    points = np.array([start, start + c * e_in, start + 2 * c * e_in, end - 2 * c * e_out, end - c * e_out, end])
    return _in_x(_bezier_coefficients(points), 5 * c), 5 * c
