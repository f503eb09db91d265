"""The PUMA 560's closed form: eight solutions (shoulder, elbow, wrist).

With Robotics Toolbox's standard DH parameters the wrist centre is the tool point:
- q1 from ``px sin q1 - py cos q1 = d3`` (two shoulder branches),
- q3 from the distance of the wrist centre to the shoulder (two elbow branches),
- q2 from the direction to the wrist centre in the arm's plane,
- q4, q5, q6 from R36 = R03^T R = Rz(q4) Ry(-q5) Rz(q6) (two wrist branches).
(Craig, Introduction to Robotics, ch. 4, the PUMA 560 example.)
"""

from __future__ import annotations

import math

import numpy as np

from .base import ClosedFormIK, Family
from .wrist import zyz_minus

D1, A2, D3, A3, D4 = 0.67183, 0.4318, 0.15005, 0.0203, 0.4318  # [m], Robotics Toolbox's Puma560


class Puma560(ClosedFormIK):
    """Solutions in the order (shoulder, elbow, wrist) = (+,+,+), (+,+,-), (+,-,+), ...: shoulder
    + is q1 = phi + asin(d3 / r) (phi the direction of the wrist centre), elbow + is
    q3 = gamma - beta (the nominal pose qn is on elbow -), wrist + is q5 <= 0."""

    branches = 8
    choices = ("shoulder", "elbow", "wrist")

    def family(self, rots: np.ndarray, positions: np.ndarray, branch) -> Family:
        """Both wrists of one shoulder and elbow branch; the other shoulder told by q1, the other
        elbow by q3."""
        shoulder, elbow = branch // 4, (branch // 2) % 2
        n = len(positions)
        px, py, pz = positions[:, 0], positions[:, 1], positions[:, 2] - D1
        r = np.hypot(px, py)
        phi = np.arctan2(py, px)
        with np.errstate(invalid="ignore", divide="ignore"):
            s = np.arcsin(np.clip(D3 / r, -1.0, 1.0))
            shoulder_ok = r >= D3 * (1 - 1e-12)
            rho = math.hypot(A3, D4)
            beta = math.atan2(D4, A3)
            right, left = phi + s, phi + math.pi - s
            q1, other_q1 = np.where(shoulder == 0, right, left), np.where(shoulder == 0, left, right)
            c1, s1 = np.cos(q1), np.sin(q1)
            u = c1 * px + s1 * py
            v = pz
            k = (u * u + v * v - A2 * A2 - A3 * A3 - D4 * D4) / (2 * A2)
            elbow_ok = shoulder_ok & (np.abs(k) <= rho * (1 + 1e-12))
            gamma = np.arccos(np.clip(k / rho, -1.0, 1.0))
            up, down = gamma - beta, -gamma - beta
            q3, other_q3 = np.where(elbow == 0, up, down), np.where(elbow == 0, down, up)
            c3, s3 = np.cos(q3), np.sin(q3)
            q2 = np.arctan2(v, u) - np.arctan2(A3 * s3 + D4 * c3, A2 + A3 * c3 - D4 * s3)
            r36 = np.matmul(_r03(q1, q2, q3).transpose(0, 2, 1), rots)  # R03^T R
            out = np.empty((n, 2, 6))
            for i_wr, wrist in enumerate(zyz_minus(r36)):
                for j, value in enumerate((q1, q2, q3, *wrist)):
                    out[:, i_wr, j] = value
            out[~elbow_ok] = np.nan
        return Family(out, ((2, np.where(elbow_ok, other_q3, np.nan)), (0, np.where(shoulder_ok, other_q1, np.nan))))


def _r03(q1, q2, q3) -> np.ndarray:
    """R01 R12 R23 = Rz(q1) Rx(pi/2) Rz(q2 + q3) Rx(-pi/2) = Rz(q1) Ry(-(q2 + q3))."""
    c1, s1 = np.cos(q1), np.sin(q1)
    c23, s23 = np.cos(q2 + q3), np.sin(q2 + q3)
    r = np.empty((len(q1), 3, 3))
    r[:, 0, 0] = c1 * c23
    r[:, 0, 1] = -s1
    r[:, 0, 2] = -c1 * s23
    r[:, 1, 0] = s1 * c23
    r[:, 1, 1] = c1
    r[:, 1, 2] = -s1 * s23
    r[:, 2, 0] = s23
    r[:, 2, 1] = 0.0
    r[:, 2, 2] = c23
    return r
