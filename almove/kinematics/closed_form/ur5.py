"""The UR5's closed form: eight solutions (shoulder, wrist, elbow).

Standard DH as Robotics Toolbox's ``models.DH.UR5``: alpha = (pi/2, 0, 0, pi/2, -pi/2, 0), the
joint axes 2, 3 and 4 parallel. After Hawkins, "Analytic inverse kinematics for the Universal
Robots UR-5/UR-10 arms" (2013), written with the frames' axes (z1 = (sin q1, -cos q1, 0) is the
axis of joints 2, 3 and 4):
- the wrist point p5 = p - d6 z6 lies d4 from the plane of the arm: p5 . z1 = d4, two shoulder
  branches q1 = psi + asin(d4 / r) and psi + pi - asin(d4 / r);
- z6 . z1 = cos q5, and |z6 - (z6 . z1) z1| = |sin q5|: two wrist branches, sin q5 >= 0 or <= 0;
- x6 . z1 = sin q5 cos q6 and y6 . z1 = -sin q5 sin q6 give q6; where sin q5 = 0 (joint 6's axis
  parallel to joints 2 to 4: the wrist singularity) every q6 reaches the pose with its own q2 to
  q4, joint 4's origin p4 on a circle of radius d5 about p5 in the arm's plane: q6 is chosen so
  that p4 is as far from the shoulder as p5 is, or as near that as the arm reaches (so that a
  pose the arm reaches is never lost), one way round the circle on one wrist branch, the other
  way on the other;
- joint 4's origin p4 = p5 + d5 y5 and axis x4 = cos q5 x5 - sin q5 z6 leave the planar 3R
  problem of joints 2, 3 and 4: q2 + q3 + q4 from x4, q3 = +-acos(...) from the distance of p4
  to the shoulder (two elbow branches), q2 from its direction.
"""

from __future__ import annotations

import math

import numpy as np

from .base import ClosedFormIK, Family

D1, A2, A3, D4, D5, D6 = 0.089459, -0.425, -0.39225, 0.10915, 0.09465, 0.0823  # [m]
SINGULAR = 1e-12  # |sin q5| below which the wrist is singular and q6 is chosen
REACH = (abs(abs(A2) - abs(A3)), abs(A2) + abs(A3))  # [m]: how near and far joint 4 is from joint 2


class UR5(ClosedFormIK):
    """Solutions in the order (shoulder, wrist, elbow) = (+,+,+), (+,+,-), (+,-,+), ...: shoulder
    + is q1 = psi + asin(d4 / r) (psi the direction of the wrist point), wrist + is sin q5 >= 0,
    elbow + is q3 >= 0."""

    branches = 8
    choices = ("shoulder", "wrist", "elbow")

    def family(self, rots: np.ndarray, positions: np.ndarray, branch) -> Family:
        """Both elbows of one shoulder and wrist branch; the other shoulder told by q1, the other
        wrist by q5 (which is -q5)."""
        shoulder, wrist = branch // 4, (branch // 2) % 2
        x6, y6, z6 = rots[:, :, 0], rots[:, :, 1], rots[:, :, 2]
        p5 = positions - D6 * z6
        r = np.hypot(p5[:, 0], p5[:, 1])
        psi = np.arctan2(p5[:, 1], p5[:, 0])
        with np.errstate(invalid="ignore", divide="ignore"):
            s = np.arcsin(np.clip(D4 / r, -1.0, 1.0))
            shoulder_ok = r >= D4 * (1 - 1e-12)
            right, left = psi + s, psi + math.pi - s
            q1, other_q1 = np.where(shoulder == 0, right, left), np.where(shoulder == 0, left, right)
            c1, s1 = np.cos(q1), np.sin(q1)
            z1 = np.stack([s1, -c1, np.zeros_like(s1)], axis=1)

            def along_z1(v):
                return s1 * v[:, 0] - c1 * v[:, 1]

            c5 = along_z1(z6)
            sign = np.where(wrist == 0, 1.0, -1.0)
            s5 = sign * np.linalg.norm(z6 - c5[:, None] * z1, axis=1)
            q5 = np.arctan2(s5, c5)
            singular = np.abs(s5) < SINGULAR
            q6 = np.arctan2(-sign * along_z1(y6), sign * along_z1(x6))
            if singular.any():
                q6 = np.where(singular, _singular_q6(p5, x6, y6, c1, s1, sign), q6)
            c6, s6 = np.cos(q6), np.sin(q6)
            x5 = c6[:, None] * x6 - s6[:, None] * y6
            y5 = s6[:, None] * x6 + c6[:, None] * y6
            x4 = c5[:, None] * x5 - s5[:, None] * z6
            p4 = p5 + D5 * y5
            q234 = np.arctan2(x4[:, 2], c1 * x4[:, 0] + s1 * x4[:, 1])
            # the planar 3R problem in frame 1 (x1 = (c1, s1, 0), y1 = (0, 0, 1))
            u = c1 * p4[:, 0] + s1 * p4[:, 1]
            v = p4[:, 2] - D1
            c3 = (u * u + v * v - A2 * A2 - A3 * A3) / (2 * A2 * A3)
            elbow_ok = shoulder_ok & (np.abs(c3) <= 1 + 1e-12)
            q3 = np.arccos(np.clip(c3, -1.0, 1.0))
            out = np.empty((len(positions), 2, 6))
            for i_el, q3 in enumerate((q3, -q3)):
                q2 = np.arctan2(v, u) - np.arctan2(A3 * np.sin(q3), A2 + A3 * np.cos(q3))
                for j, value in enumerate((q1, q2, q3, q234 - q2 - q3, q5, q6)):
                    out[:, i_el, j] = value
            out[~elbow_ok] = np.nan
        return Family(out, ((4, np.where(shoulder_ok, -q5, np.nan)), (0, np.where(shoulder_ok, other_q1, np.nan))))


def _singular_q6(p5, x6, y6, c1, s1, sign) -> np.ndarray:
    """q6 at the wrist singularity (z6 = +-z1): there y5 = sin q6 x6 + cos q6 y6 lies in the arm's
    plane (axes x1 = (c1, s1, 0), y1 = (0, 0, 1) from joint 2), and p4 = p5 + d5 y5. The target
    distance of p4 from joint 2 is rho: p5's own distance D, brought into the arm's reach and
    into the circle's, |D - d5| to D + d5; y5 is p5's direction turned by the angle that puts p4
    at rho, positive on wrist + and negative on wrist -."""
    def plane(v):
        return np.stack([c1 * v[:, 0] + s1 * v[:, 1], v[:, 2]], axis=1)

    p = plane(p5 - np.array([0.0, 0.0, D1]))
    x, y = plane(x6), plane(y6)
    d = np.linalg.norm(p, axis=1)
    rho = np.clip(np.clip(d, *REACH), np.abs(d - D5), d + D5)
    cos = np.clip((rho * rho - d * d - D5 * D5) / (2 * D5 * np.maximum(d, 1e-300)), -1.0, 1.0)
    angle = sign * np.arccos(cos)
    ca, sa = np.cos(angle), np.sin(angle)
    u = p / np.maximum(d, 1e-300)[:, None]
    w = np.stack([ca * u[:, 0] - sa * u[:, 1], sa * u[:, 0] + ca * u[:, 1]], axis=1)  # y5 in the plane
    return np.arctan2(np.sum(w * x, axis=1), np.sum(w * y, axis=1))
