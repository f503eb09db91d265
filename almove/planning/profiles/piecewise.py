"""4-3-4 and 3-5-3 trajectories (seeds/001): lift-off, travel and set-down polynomials.

The path is start, lift-off point, set-down point, target, with segment times t1, t2, t3. The
three polynomials (degrees 4, 3, 4 or 3, 5, 3; 14 coefficients either way) meet 14 conditions:
position, velocity (0) and acceleration (0) at the start and at the target; the lift-off and
set-down positions; and continuity of position, velocity and acceleration at the two inner
points. They are found per joint by solving that 14 x 14 linear system, by Gaussian elimination
written out here rather than LAPACK's: LAPACK's round-off depends on the CPU it picks kernels
for, and values that are zero in exact arithmetic (the acceleration at the middle of a symmetric
travel) would print differently on different machines.
"""

from __future__ import annotations

import math

import numpy as np

from ..plan import JointPieces, Profile

DEGREES = {Profile.POLY434: (4, 3, 4), Profile.POLY353: (3, 5, 3)}


def _row(degree: int, s: float, order: int) -> np.ndarray:
    """The coefficients' weights in the ``order``-th derivative at s."""
    row = np.zeros(degree + 1)
    for k in range(order, degree + 1):
        factor = 1.0
        for m in range(order):
            factor *= k - m
        row[k] = factor * s ** (k - order)
    return row


def coefficients(points: np.ndarray, durations: np.ndarray, profile: Profile) -> list[np.ndarray]:
    """For one joint: points (4,), durations (3,) -> three coefficient arrays."""
    degrees = DEGREES[profile]
    offsets = np.cumsum([0] + [d + 1 for d in degrees])
    n = int(offsets[-1])
    a, b = np.zeros((n, n)), np.zeros(n)
    rows = []

    def put(piece: int, s: float, order: int, value: float, other: tuple[int, float, int] | None = None):
        r = np.zeros(n)
        lo = offsets[piece]
        r[lo:lo + degrees[piece] + 1] = _row(degrees[piece], s, order)
        if other is not None:
            p2, s2, o2 = other
            lo2 = offsets[p2]
            r[lo2:lo2 + degrees[p2] + 1] -= _row(degrees[p2], s2, o2)
        rows.append((r, value))

    t1, t2, t3 = durations
    q0, q_lift, q_set, q_f = points
    put(0, 0.0, 0, q0)
    put(0, 0.0, 1, 0.0)
    put(0, 0.0, 2, 0.0)
    put(0, t1, 0, q_lift)
    for order in range(3):
        put(0, t1, order, 0.0, (1, 0.0, order))
    put(1, t2, 0, q_set)
    for order in range(3):
        put(1, t2, order, 0.0, (2, 0.0, order))
    put(2, t3, 0, q_f)
    put(2, t3, 1, 0.0)
    put(2, t3, 2, 0.0)
    for i, (r, v) in enumerate(rows):
        a[i], b[i] = r, v
    x = _solve(a, b)
    return [x[offsets[i]:offsets[i + 1]] for i in range(3)]


def _solve(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """x with a x = b: Gaussian elimination with partial pivoting, then back substitution.
    Every step is an elementwise operation or an exactly rounded sum, so the result is the same
    on every machine."""
    a, b = a.astype(float), b.astype(float)
    n = len(b)
    for k in range(n):
        pivot = k + int(np.argmax(np.abs(a[k:, k])))
        if a[pivot, k] == 0.0:
            raise np.linalg.LinAlgError("the 4-3-4/3-5-3 conditions are singular")
        a[[k, pivot]], b[[k, pivot]] = a[[pivot, k]], b[[pivot, k]]
        factors = a[k + 1:, k] / a[k, k]
        a[k + 1:, k:] -= factors[:, None] * a[k, k:]
        b[k + 1:] -= factors * b[k]
    x = np.zeros(n)
    for k in range(n - 1, -1, -1):
        x[k] = (b[k] - math.fsum(a[k, k + 1:] * x[k + 1:])) / a[k, k]
    return x


def plan(points: np.ndarray, durations: np.ndarray, profile: Profile) -> list[JointPieces]:
    """Per joint, the three polynomials as pieces over the whole motion."""
    if len(points) != 4:
        raise ValueError("4-3-4 and 3-5-3 motions have exactly a lift-off and a set-down point")
    starts = np.concatenate([[0.0], np.cumsum(durations)[:-1]])
    out = []
    for j in range(points.shape[1]):
        cs = coefficients(points[:, j], durations, profile)
        out.append(JointPieces.of([(float(s), list(c)) for s, c in zip(starts, cs)]))
    return out
