"""The spherical wrist of the PUMA 560 and of the Stanford arm: R = Rz(q4) Ry(-+q5) Rz(q6)."""

from __future__ import annotations

import math

import numpy as np


def zyz_minus(r: np.ndarray):
    """Both (q4, q5, q6) with R = Rz(q4) Ry(-q5) Rz(q6). q5 comes from atan2 (precise), q4 from
    the third column, and q6 from what is left, M = (Rz(q4) Ry(-q5))^T R, so that the three
    reproduce R even where q4 alone is ill-determined (q5 near 0). At the wrist singularity
    (q5 = 0) q4 = 0 and q6 takes the whole turn."""
    sb = np.hypot(r[:, 0, 2], r[:, 1, 2])
    b = np.arctan2(sb, r[:, 2, 2])
    a = np.where(sb < 1e-12, 0.0, np.arctan2(r[:, 1, 2], r[:, 0, 2]))
    c4, s4 = np.cos(a), np.sin(a)
    cb, sbeta = np.cos(b), np.sin(b)
    # rows 0 and 1 of M = Ry(-q5)^T Rz(q4)^T R give cos and sin of q6
    rz_t_r0 = c4 * r[:, 0, 0] + s4 * r[:, 1, 0]  # (Rz^T R)[0, 0]
    rz_t_r1 = -s4 * r[:, 0, 0] + c4 * r[:, 1, 0]  # (Rz^T R)[1, 0]
    m00 = cb * rz_t_r0 - sbeta * r[:, 2, 0]
    m10 = rz_t_r1
    yield a, -b, np.arctan2(m10, m00)
    # The other wrist, q4 + pi and -q5: cos and sin of q4 change sign, and so do both of M's entries.
    yield a + math.pi, b, np.arctan2(-m10, -m00)
