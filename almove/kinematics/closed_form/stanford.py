"""The Stanford arm's closed form: four solutions (shoulder, wrist).

Standard DH as Robotics Toolbox's ``models.DH.Stanford``: RRP (the boom d3 along z2, with an
offset a3 = 0.0203 m across it) and a spherical wrist whose centre is the tool point. After
Paul (Robot Manipulators, 1981) and Spong, Hutchinson and Vidyasagar (Robot Modeling and
Control: the spherical arm with a spherical wrist), written for these frames: the wrist centre is

    p = (c1 u - s1 e, s1 u + c1 e, d1 + d3 c2),  u = d3 s2,  e = d2 - a3,

so that
- ``-px sin q1 + py cos q1 = e``: two shoulder branches q1 = phi - asin(e / r) and
  phi - pi + asin(e / r) (phi the direction of the wrist centre, r its distance from the z axis);
- u = px cos q1 + py sin q1, and the boom d3 = |(u, pz - d1)| with q2 = atan2(u, pz - d1) (the
  mirror solution, q2 + pi with the boom at -d3, is left out: a boom does not extend backwards);
- R36 = R03^T R = Rz(q4) Ry(q5) Rz(q6): two wrist branches, q5 >= 0 or <= 0; where q5 = 0 (the
  wrist singularity) only q4 + q6 = theta is fixed: q4 and q6 each take half of it (theta in
  (-180, 180] degrees: so both stay within the arm's +-170 degrees), and on the other wrist
  branch q4 = theta / 2 + 180 and q6 = theta / 2 - 180 degrees.
"""

from __future__ import annotations

import math

import numpy as np

from .base import ClosedFormIK, Family
from .wrist import zyz_minus

D1, D2, A3 = 0.412, 0.154, 0.0203  # [m], Robotics Toolbox's Stanford
E = D2 - A3  # [m]: how far the boom's axis passes the base's z axis
TWO_PI = 2 * math.pi


class StanfordArm(ClosedFormIK):
    """Solutions in the order (shoulder, wrist) = (+,+), (+,-), (-,+), (-,-): shoulder + is
    q1 = phi - asin(e / r), wrist + is q5 >= 0."""

    branches = 4
    choices = ("shoulder", "wrist")

    def family(self, rots: np.ndarray, positions: np.ndarray, branch) -> Family:
        """Both wrists of one shoulder branch; the other shoulder told by q1."""
        shoulder = branch // 2
        px, py, pz = positions[:, 0], positions[:, 1], positions[:, 2] - D1
        r = np.hypot(px, py)
        phi = np.arctan2(py, px)
        with np.errstate(invalid="ignore", divide="ignore"):
            s = np.arcsin(np.clip(E / r, -1.0, 1.0))
            shoulder_ok = r >= E * (1 - 1e-12)
            front, back = phi - s, phi - math.pi + s
            q1, other_q1 = np.where(shoulder == 0, front, back), np.where(shoulder == 0, back, front)
            c1, s1 = np.cos(q1), np.sin(q1)
            u = c1 * px + s1 * py
            q2 = np.arctan2(u, pz)
            d3 = np.hypot(u, pz)
            c2, s2 = np.cos(q2), np.sin(q2)
            # R03 = Rz(q1) Ry(q2) Rz(-pi/2)
            r03 = np.empty((len(positions), 3, 3))
            r03[:, 0, 0], r03[:, 0, 1], r03[:, 0, 2] = s1, c1 * c2, c1 * s2
            r03[:, 1, 0], r03[:, 1, 1], r03[:, 1, 2] = -c1, s1 * c2, s1 * s2
            r03[:, 2, 0], r03[:, 2, 1], r03[:, 2, 2] = 0.0, -s2, c2
            r36 = np.matmul(r03.transpose(0, 2, 1), rots)
            singular = np.hypot(r36[:, 0, 2], r36[:, 1, 2]) < 1e-12  # as zyz_minus decides
            out = np.empty((len(positions), 2, 6))
            for i_wr, (q4, minus_q5, q6) in enumerate(zyz_minus(r36)):
                if singular.any():
                    theta = q4 + q6
                    half = 0.5 * (theta - TWO_PI * np.round(theta / TWO_PI))  # theta in [-pi, pi]
                    turn = i_wr * math.pi
                    q4, q6 = np.where(singular, half + turn, q4), np.where(singular, half - turn, q6)
                for j, value in enumerate((q1, q2, d3, q4, -minus_q5, q6)):
                    out[:, i_wr, j] = value
            out[~shoulder_ok] = np.nan
        return Family(out, ((0, np.where(shoulder_ok, other_q1, np.nan)),))
