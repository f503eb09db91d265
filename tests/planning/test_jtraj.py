"""Differential tests against Robotics Toolbox for Python, through the public API.

- ``quintic`` on one segment is the rest-to-rest quintic that ``roboticstoolbox.jtraj`` computes
  (zero velocity and acceleration at both ends): q, qd and qdd agree to 1e-9 on the same samples.
- ``lspb`` on one segment is Craig's linear segment with parabolic blends (eq. 7.22) with the
  blend acceleration as its parameter; ``roboticstoolbox.trapezoidal(q0, qf, t)`` is the same law
  parameterised by the cruise velocity V (default 1.5 (qf - q0)/T, which makes the blends T/3
  long). They match when almove's blend acceleration is a = V / t_b = 4.5 (qf - q0) / T^2 per
  joint, given with ``with acceleration = joints(...)``.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import almove

#: One worker of pytest-xdist imports Robotics Toolbox (seconds) for all of this module.
pytestmark = pytest.mark.xdist_group("roboticstoolbox")


def rtb():
    """Robotics Toolbox (the `peers` extra), imported by the tests that compare with it: its
    import takes seconds, which no other test should pay; without it they are skipped."""
    return pytest.importorskip("roboticstoolbox")

DEG = math.pi / 180
#: puma560 start and goal [deg], inside the joint limits and slow enough for 2 s
Q0 = np.array([0.0, 45.0, -180.0, 0.0, 45.0, 0.0])
Q1 = np.array([30.0, 60.0, -150.0, 20.0, 20.0, 40.0])
T = 2.0


def _joints(q_deg) -> str:
    return "joints(" + ", ".join(f"{float(v)!r}*deg" for v in q_deg) + ")"


def _program(clauses: str, q0=Q0, q1=Q1) -> str:
    return (f"arm barm = puma560 from {_joints(q0)};\n"
            f"move barm to {_joints(q1)} with duration = {T!r}*seconds {clauses};\n")


@pytest.mark.parametrize("rate", [100.0, 250.0, 1000.0 / 7.0])
def test_quintic_equals_jtraj(rate):
    result = almove.Session().run(_program("with profile = quintic"), rate=rate)
    tr = result.trajectories["barm"]
    assert tr.q.shape[1] == 6
    # samples: 0, 1/rate, ... and the exact end
    expected_t = np.append(np.arange(int(math.floor(T * rate + 1e-9)) + 1) / rate, T)
    expected_t = expected_t[np.append(np.diff(expected_t) > 1e-9, True)]
    np.testing.assert_allclose(tr.t, expected_t, rtol=0, atol=1e-12)
    ref = rtb().jtraj(Q0 * DEG, Q1 * DEG, tr.t)
    np.testing.assert_allclose(tr.q, ref.q, rtol=0, atol=1e-9)
    np.testing.assert_allclose(tr.qd, ref.qd, rtol=0, atol=1e-9)
    np.testing.assert_allclose(tr.qdd, ref.qdd, rtol=0, atol=1e-9)
    (motion,) = result.plan.motions
    assert motion.profile.value == "quintic" and motion.duration == T


def test_quintic_equals_jtraj_from_the_toolbox_puma_poses():
    """Corke's own puma560 poses: qz (all zero) to qr (arm up: q2 = 90, q3 = -90 deg)."""
    puma = rtb().models.DH.Puma560()
    q0, q1 = np.asarray(puma.qz) / DEG, np.asarray(puma.qr) / DEG
    result = almove.Session().run(_program("with profile = quintic", q0, q1), rate=100.0)
    tr = result.trajectories["barm"]
    ref = rtb().jtraj(puma.qz, puma.qr, tr.t)
    np.testing.assert_allclose(tr.q, ref.q, rtol=0, atol=1e-9)
    np.testing.assert_allclose(tr.qd, ref.qd, rtol=0, atol=1e-9)
    np.testing.assert_allclose(tr.qdd, ref.qdd, rtol=0, atol=1e-9)


def test_lspb_equals_trapezoidal_with_matching_blend_acceleration():
    d = (Q1 - Q0) * DEG
    assert np.all(d != 0)  # (rtb's default V is 0 for a joint that does not move)
    accel = 4.5 * np.abs(d) / T ** 2  # = V / t_b with V = 1.5 d / T, t_b = T / 3
    clause = ("with profile = lspb with acceleration = joints("
              + ", ".join(f"{float(a)!r}*rad/seconds^2" for a in accel) + ")")
    result = almove.Session().run(_program(clause), rate=100.0)
    tr = result.trajectories["barm"]
    for j in range(6):
        ref = rtb().trapezoidal(Q0[j] * DEG, Q1[j] * DEG, tr.t)
        assert ref.tblend == pytest.approx(T / 3, rel=1e-12)
        # Blend boundaries (t = T/3, 2T/3) are not sample times at 100 Hz, so the piecewise
        # accelerations agree everywhere they are compared.
        np.testing.assert_allclose(tr.q[:, j], ref.q, rtol=0, atol=1e-9)
        np.testing.assert_allclose(tr.qd[:, j], ref.qd, rtol=0, atol=1e-9)
        np.testing.assert_allclose(tr.qdd[:, j], ref.qdd, rtol=0, atol=1e-9)


def test_lspb_with_the_default_blend_is_not_rtbs_default():
    """Without `with acceleration` almove blends at the joint's amax (short blends), rtb at
    V = 1.5 d/T (blends of T/3): the same family, different parameters. Both go rest to rest."""
    result = almove.Session().run(_program("with profile = lspb"), rate=100.0)
    tr = result.trajectories["barm"]
    ref = rtb().trapezoidal(Q0[0] * DEG, Q1[0] * DEG, tr.t)
    assert not np.allclose(tr.qd[:, 0], ref.qd, atol=1e-6)
    assert tr.q[0, 0] == pytest.approx(ref.q[0]) and tr.q[-1, 0] == pytest.approx(ref.q[-1])
