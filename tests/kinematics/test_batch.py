"""Batch kinematics: ``Kinematics.jacobians`` / ``tool_poses`` over many configurations, and
``InverseKinematics.solve_path`` along whole paths.

The references are independent of the code under test: Pinocchio's per-configuration
``computeFrameJacobian`` (through ``Kinematics.jacobian``) and forward kinematics, central finite
differences, the built-in UR5 for its URDF twin, and, for paths, the rule solve_path promises
(each sample on the solution nearest the one before, chosen sample by sample).
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
from hypothesis import HealthCheck, assume, example, given, settings
from hypothesis import strategies as st

from almove.errors import IKError
from almove.kinematics.builtin import BUILTIN_MODELS, build_model
from almove.kinematics.closed_form import solver
from almove.kinematics.ik import InverseKinematics, _nearest_valid
from almove.kinematics.model import Kinematics, TaskSpace
from almove.kinematics.urdf import load_urdf

ROOT = Path(__file__).resolve().parents[2]
TWO_LINK = ROOT / "programs" / "arms" / "two_link.urdf"
UR5_DH = ROOT / "benchmarks" / "ur5_dh.urdf"

EXACT = 1e-12  # the vectorised products against Pinocchio's: rounding only
FD_STEP = 1e-6
FD_TOL = 1e-6  # central differences with h = 1e-6: truncation ~h^2, rounding ~eps/h
POSE_TOL = 1e-9  # [m], [rad]: almove.kinematics.ik's POSITION_ / ORIENTATION_TOLERANCE

SETTINGS = dict(derandomize=True, database=None, deadline=None)


def _models() -> dict:
    out = {name: build_model(name) for name in BUILTIN_MODELS}
    out["stanford_arm (numeric)"] = dataclasses.replace(out["stanford_arm"], closed_form=None)
    out["two_link.urdf"] = load_urdf(TWO_LINK, tip="tool0")
    out["ur5_dh.urdf"] = load_urdf(UR5_DH, tip="tool0")
    return out


MODELS = _models()
KINS = {name: Kinematics(m) for name, m in MODELS.items()}

fraction = st.floats(0.0, 1.0, allow_nan=False)


def configurations(model, rows: int):
    """``rows`` configurations inside the limits, as fractions of each joint's range."""
    return st.lists(st.lists(fraction, min_size=model.dof, max_size=model.dof), min_size=rows,
                    max_size=rows).map(lambda u: model.qmin + np.array(u) * (model.qmax - model.qmin))


def finite_difference_jacobians(kin: Kinematics, qs: np.ndarray) -> np.ndarray:
    """N x 6 x dof by central differences of tool_poses: linear rows from the positions,
    angular rows from log3(R(q + h) R(q - h)^T) / 2h (base axes)."""
    n, dof = qs.shape
    out = np.empty((n, 6, dof))
    for j in range(dof):
        dq = np.zeros(dof)
        dq[j] = FD_STEP
        r_plus, p_plus = kin.tool_poses(qs + dq)
        r_minus, p_minus = kin.tool_poses(qs - dq)
        out[:, :3, j] = (p_plus - p_minus) / (2 * FD_STEP)
        out[:, 3:, j] = [pin.log3(a @ b.T) / (2 * FD_STEP) for a, b in zip(r_plus, r_minus)]
    return out


# --- Kinematics.jacobians and tool_poses ------------------------------------------------------


@pytest.mark.parametrize("name", list(MODELS))
def test_jacobians_equal_pinocchio_and_finite_differences(name):
    model, kin = MODELS[name], KINS[name]

    @settings(max_examples=15, **SETTINGS)
    @given(qs=st.integers(1, 6).flatmap(lambda n: configurations(model, n)))
    def check(qs):
        batch = kin.jacobians(qs)
        assert batch.shape == (len(qs), 6, model.dof)
        one_by_one = np.array([kin.jacobian(q) for q in qs])
        np.testing.assert_allclose(batch, one_by_one, rtol=0, atol=EXACT)
        np.testing.assert_allclose(batch, finite_difference_jacobians(kin, qs), rtol=0, atol=FD_TOL)

    check()


@pytest.mark.parametrize("name", list(MODELS))
def test_tool_poses_equal_pinocchio_forward_kinematics(name):
    model, kin = MODELS[name], KINS[name]

    @settings(max_examples=15, **SETTINGS)
    @given(qs=st.integers(1, 6).flatmap(lambda n: configurations(model, n)))
    def check(qs):
        rots, positions = kin.tool_poses(qs)
        for q, r, p in zip(qs, rots, positions):
            expected_r, expected_p = kin.tool_pose(q)  # pinocchio.framesForwardKinematics
            np.testing.assert_allclose(r, expected_r, rtol=0, atol=EXACT)
            np.testing.assert_allclose(p, expected_p, rtol=0, atol=EXACT)
        np.testing.assert_allclose(kin.tool_positions(qs), positions, rtol=0, atol=EXACT)

    check()


def test_no_configurations_give_empty_batches():
    kin = KINS["puma560"]
    assert kin.jacobians(np.zeros((0, 6))).shape == (0, 6, 6)
    rots, positions = kin.tool_poses(np.zeros((0, 6)))
    assert rots.shape == (0, 3, 3) and positions.shape == (0, 3)


@settings(max_examples=40, **SETTINGS)
@given(qs=configurations(MODELS["ur5"], 4))
def test_ur5_dh_urdf_has_the_builtin_ur5s_forward_kinematics(qs):
    """benchmarks/ur5_dh.urdf is the UR5's standard DH table written as a URDF."""
    r_builtin, p_builtin = KINS["ur5"].tool_poses(qs)
    r_urdf, p_urdf = KINS["ur5_dh.urdf"].tool_poses(qs)
    np.testing.assert_allclose(r_urdf, r_builtin, rtol=0, atol=EXACT)
    np.testing.assert_allclose(p_urdf, p_builtin, rtol=0, atol=EXACT)
    np.testing.assert_allclose(KINS["ur5_dh.urdf"].jacobians(qs), KINS["ur5"].jacobians(qs), rtol=0, atol=EXACT)


UNALIGNED = """<?xml version="1.0"?>
<robot name="skew">
  <link name="base"/><link name="l1"/><link name="l2"/><link name="tip"/>
  <joint name="a" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/><axis xyz="0 0.6 0.8"/>
    <limit lower="-2" upper="2" velocity="1" effort="1"/></joint>
  <joint name="b" type="prismatic"><parent link="l1"/><child link="l2"/>
    <origin xyz="0.2 0 0" rpy="0.3 0 0"/><axis xyz="1 1 0"/>
    <limit lower="0" upper="0.4" velocity="1" effort="1"/></joint>
  <joint name="tipj" type="fixed"><parent link="l2"/><child link="tip"/>
    <origin xyz="0.1 0.05 0" rpy="0 0 0"/></joint>
</robot>
"""


@pytest.fixture(scope="module")
def skew_kin(tmp_path_factory):
    path = tmp_path_factory.mktemp("urdf") / "skew.urdf"
    path.write_text(UNALIGNED)
    kin = Kinematics(load_urdf(path, tip="tip"))
    assert kin._chain() is None  # joints about skew axes: Pinocchio's own path, one by one
    return kin


def test_jacobians_of_joints_about_skew_axes_equal_finite_differences(skew_kin):
    model = skew_kin.model
    rng = np.random.default_rng(5)
    qs = rng.uniform(model.qmin + 1e-3, model.qmax - 1e-3, size=(12, model.dof))
    batch = skew_kin.jacobians(qs)
    assert batch.shape == (12, 6, 2)
    np.testing.assert_allclose(batch, [skew_kin.jacobian(q) for q in qs], rtol=0, atol=EXACT)
    np.testing.assert_allclose(batch, finite_difference_jacobians(skew_kin, qs), rtol=0, atol=FD_TOL)


# --- solve_path: the PUMA 560's closed form ----------------------------------------------------

PUMA = MODELS["puma560"]
PUMA_IK = InverseKinematics(KINS["puma560"])
# The elbow is straight where the wrist centre is farthest from the shoulder: q3 = -atan2(d4, a3).
ELBOW_STRAIGHT = -math.atan2(0.4318, 0.0203)


def sequential_puma(rots, positions, start):
    """The rule solve_path implements, applied one sample after another: (solutions, index of
    the first sample with no valid solution or None)."""
    every = solver(PUMA.closed_form).solutions(rots, positions)
    previous, out = np.asarray(start, float), []
    for i in range(len(positions)):
        best = _nearest_valid(PUMA, every[i], previous)
        if best is None:
            return np.array(out), i
        out.append(best)
        previous = best
    return np.array(out), None


@st.composite
def puma_paths(draw):
    """A straight line in joint space between two configurations inside the limits (``kind``:
    anywhere; through the wrist singularity q5 = 0, hit exactly at the middle sample; or with
    the elbow passing through straight), as configurations."""
    kind = draw(st.sampled_from(["free", "wrist", "elbow"]))
    a, b = (draw(configurations(PUMA, 1))[0] for _ in range(2))
    n = draw(st.integers(2, 700))  # beyond solve_path's tracking window of 512 samples
    if kind == "wrist":
        c = draw(st.floats(0.05, 1.5))
        a[4], b[4] = -c, c
        n = 2 * (n // 2) + 1
    elif kind == "elbow":
        a[2] = ELBOW_STRAIGHT + draw(st.floats(0.02, 0.8))
        b[2] = ELBOW_STRAIGHT - draw(st.floats(0.02, 0.8))
    qs = a + (b - a) * np.linspace(0.0, 1.0, n)[:, None]
    if kind == "wrist":
        qs[n // 2, 4] = 0.0
    return qs


@settings(max_examples=40, **SETTINGS)
@given(qs=puma_paths())
def test_puma_solve_path_equals_nearest_valid_sample_by_sample(qs):
    rots, positions = KINS["puma560"].tool_poses(qs)
    expected, failed = sequential_puma(rots, positions, qs[0])
    assert failed is None  # every pose came from a configuration inside the limits
    got = PUMA_IK.solve_path(rots, positions, qs[0])
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-10)


def test_puma_path_with_the_elbow_through_straight_changes_branch_and_stays_on_the_path():
    """The elbow-up and elbow-down branches meet where the elbow is straight; past it the
    nearest solution is on the other branch, and that is the configuration the path came from."""
    a = np.array([0.3, 0.8, ELBOW_STRAIGHT + 0.4, 0.2, 0.7, -0.4])
    b = np.array([0.5, 1.0, ELBOW_STRAIGHT - 0.4, 0.4, 0.9, -0.2])
    qs = a + (b - a) * np.linspace(0, 1, 201)[:, None]
    rots, positions = KINS["puma560"].tool_poses(qs)
    got = PUMA_IK.solve_path(rots, positions, qs[0])
    np.testing.assert_allclose(got, qs, rtol=0, atol=1e-7)  # the straight elbow costs ~sqrt(eps)
    every = solver(PUMA.closed_form).solutions(rots, positions)
    elbow = [int(np.argmin(np.abs(every[i] - got[i]).max(axis=1))) // 2 % 2 for i in (0, 200)]
    assert elbow == [0, 1]


@st.composite
def puma_unreachable_paths(draw):
    """From the tool pose of a configuration inside the limits, straight out (away from the
    shoulder) to 1.5 m past it: the PUMA reaches about 0.86 m from its shoulder."""
    q = draw(configurations(PUMA, 1))[0]
    n = draw(st.integers(2, 700))
    rot, pos = KINS["puma560"].tool_pose(q)
    out = pos - np.array([0.0, 0.0, 0.67183])
    far = pos + 1.5 * out / np.linalg.norm(out)
    positions = pos + (far - pos) * np.linspace(0, 1, n)[:, None]
    return q, np.broadcast_to(rot, (n, 3, 3)).copy(), positions


@settings(max_examples=30, **SETTINGS)
@given(case=puma_unreachable_paths())
def test_puma_unreachable_path_names_the_first_unreachable_sample(case):
    start, rots, positions = case
    _, first = sequential_puma(rots, positions, start)
    assert first is not None
    with pytest.raises(IKError) as caught:
        PUMA_IK.solve_path(rots, positions, start)
    assert caught.value.index == first


def test_puma_path_whose_first_sample_is_out_of_reach_fails_at_index_0():
    rots = np.broadcast_to(np.eye(3), (5, 3, 3)).copy()
    positions = np.array([[2.0 + 0.1 * i, 0.0, 0.7] for i in range(5)])
    with pytest.raises(IKError) as caught:
        PUMA_IK.solve_path(rots, positions, PUMA.home)
    assert caught.value.index == 0


# --- solve_path: numeric IK (no closed form) ---------------------------------------------------


def pose_errors(kin: Kinematics, qs, rots, positions) -> tuple[np.ndarray, np.ndarray]:
    """Per sample: (position [m], orientation [rad]) error in what the arm's task space constrains."""
    r, p = kin.tool_poses(qs)
    space = kin.model.task_space
    if space is TaskSpace.PLANAR:
        return np.linalg.norm((p - positions)[:, :2], axis=1), np.zeros(len(qs))
    angle = np.array([np.linalg.norm(pin.log3(a.T @ b)) for a, b in zip(r, rots)])
    return np.linalg.norm(p - positions, axis=1), angle if space is TaskSpace.POSE else 0 * angle


def smallest_singular_value(kin: Kinematics, qs) -> float:
    jac = kin.jacobians(qs)[:, kin.model.task_space.rows]
    return float(np.linalg.svd(jac, compute_uv=False).min())


@st.composite
def numeric_paths(draw, name: str):
    """A straight line in joint space from a configuration inside the limits, each joint moving
    by up to a tenth of its range in steps of at most 0.02 rad (or m), kept where the arm is well
    conditioned (smallest singular value of the task Jacobian at least 0.02 along the line)."""
    model = MODELS[name]
    a = draw(configurations(model, 1))[0]
    delta = np.array(draw(st.lists(st.floats(-0.1, 0.1), min_size=model.dof, max_size=model.dof)))
    b = np.clip(a + delta * (model.qmax - model.qmin), model.qmin, model.qmax)
    n = max(draw(st.integers(2, 120)), math.ceil(np.abs(b - a).max() / 0.02) + 1)
    qs = a + (b - a) * np.linspace(0, 1, n)[:, None]
    assume(smallest_singular_value(KINS[name], qs) >= 0.02)
    return qs


def check_numeric_path(name: str, qs: np.ndarray) -> None:
    """solve_path along the poses of ``qs``: every pose reached to POSE_TOL, inside the limits,
    no joint step more than 3 times the path's own largest step."""
    model, kin = MODELS[name], KINS[name]
    rots, positions = kin.tool_poses(qs)
    got = InverseKinematics(kin).solve_path(rots, positions, qs[0])
    position_error, angle_error = pose_errors(kin, got, rots, positions)
    assert position_error.max() <= POSE_TOL and angle_error.max() <= POSE_TOL
    assert np.all(model.within_limits(got))
    if len(qs) > 1:
        path_step = np.abs(np.diff(qs, axis=0)).max()
        assert np.abs(np.diff(got, axis=0)).max() <= 3 * path_step + 1e-9


@pytest.mark.parametrize("name", ["stanford_arm (numeric)", "planar2r"])
def test_numeric_solve_path_reaches_every_pose_continuously_inside_the_limits(name):
    @settings(max_examples=25, suppress_health_check=[HealthCheck.filter_too_much], **SETTINGS)
    @given(qs=numeric_paths(name))
    def check(qs):
        check_numeric_path(name, qs)

    check()


def ur5_dh_path(seed: int, trial: int) -> np.ndarray:
    """Straight joint-space lines on ur5_dh.urdf, drawn as in the defect reports."""
    model = MODELS["ur5_dh.urdf"]
    rng = np.random.default_rng(seed)
    for _ in range(trial + 1):
        a = rng.uniform(model.qmin, model.qmax)
        b = np.clip(a + rng.uniform(-0.5, 0.5, model.dof) * (model.qmax - model.qmin) * 0.3, model.qmin, model.qmax)
        n = int(rng.integers(2, 200))
    return a + (b - a) * np.linspace(0, 1, n)[:, None]


def test_ur5_dh_solve_path_reaches_every_pose_continuously_inside_the_limits():
    @settings(max_examples=25, suppress_health_check=[HealthCheck.filter_too_much], **SETTINGS)
    @given(qs=numeric_paths("ur5_dh.urdf"))
    @example(qs=ur5_dh_path(0, 0))  # fails whatever hypothesis draws: see the test below
    def check(qs):
        check_numeric_path("ur5_dh.urdf", qs)

    check()


def test_ur5_dh_solve_path_does_not_jump_branch_where_sample_by_sample_does_not():
    kin = KINS["ur5_dh.urdf"]
    qs = ur5_dh_path(0, 0)  # 80 samples, 0.0237 rad per sample, sin(q5) >= 0.71 throughout
    rots, positions = kin.tool_poses(qs)
    sequential, previous = [], qs[0]
    ik = InverseKinematics(kin)
    for rot, pos in zip(rots, positions):
        previous = ik._numeric(rot, pos, previous)
        sequential.append(previous)
    assert np.abs(np.diff(sequential, axis=0)).max() < 0.03  # the rule itself follows the path
    got = InverseKinematics(kin).solve_path(rots, positions, qs[0])
    assert np.abs(np.diff(got, axis=0)).max() < 0.03  # actual: 3.17 rad between samples 37 and 38


def test_ur5_dh_solve_path_meets_the_numeric_tolerance():
    """docs/robots.md: numeric IK reaches its target to 1e-8 m and 1e-8 rad (a sample solved on
    its own by damped least squares may stop there; batch samples reach 1e-9)."""
    kin = KINS["ur5_dh.urdf"]
    qs = ur5_dh_path(0, 9)  # 144 samples, continuous solution, one sample ~9.9e-9 m off
    rots, positions = kin.tool_poses(qs)
    got = InverseKinematics(kin).solve_path(rots, positions, qs[0])
    position_error, angle_error = pose_errors(kin, got, rots, positions)
    assert position_error.max() <= 10 * POSE_TOL and angle_error.max() <= 10 * POSE_TOL


@st.composite
def numeric_unreachable_paths(draw, name: str):
    """From the tool pose of a well-conditioned configuration inside the limits (a start where
    damped least squares stalls makes the answer hinge on its restarts: see
    test_planar2r_reachable_target_is_solved_on_every_call), straight away from the base's
    z axis in steps of 2 cm to 4 m from it (every arm here reaches less than 2 m), orientation
    held."""
    model = MODELS[name]
    u = np.array(draw(st.lists(st.floats(0.05, 0.95), min_size=model.dof, max_size=model.dof)))
    q = model.qmin + u * (model.qmax - model.qmin)  # off the limits, where DLS clips
    assume(smallest_singular_value(KINS[name], q[None]) >= 0.05)  # and off singularities
    rot, pos = KINS[name].tool_pose(q)
    radial = np.array([pos[0], pos[1], 0.0])
    assume(np.linalg.norm(radial) > 0.05)
    far = 4.0 * radial / np.linalg.norm(radial) + np.array([0.0, 0.0, pos[2]])
    n = math.ceil(np.linalg.norm(far - pos) / 0.02) + 1
    positions = pos + (far - pos) * np.linspace(0, 1, n)[:, None]
    return q, np.broadcast_to(rot, (n, 3, 3)).copy(), positions


@pytest.mark.parametrize("name", ["stanford_arm (numeric)", "planar2r"])  # ur5_dh.urdf: the fixed case below
def test_numeric_unreachable_path_names_the_first_unreachable_sample(name):
    kin = KINS[name]

    @settings(max_examples=6, **SETTINGS)
    @given(case=numeric_unreachable_paths(name))
    def check(case):
        start, rots, positions = case
        ik, first, previous = InverseKinematics(kin), None, start
        for i, (rot, pos) in enumerate(zip(rots, positions)):
            try:
                previous = ik._numeric(rot, pos, previous)
            except IKError:
                first = i
                break
        assert first is not None
        with pytest.raises(IKError) as caught:
            InverseKinematics(kin).solve_path(rots, positions, start)
        assert caught.value.index == first

    check()


def test_planar2r_reachable_target_is_solved_on_every_call():
    model = MODELS["planar2r"]
    ik = InverseKinematics(KINS["planar2r"])
    target = np.array([-0.5, 0.0, 0.0])  # 0.5 m from the base: inside the 0..2 m annulus it reaches
    for _ in range(40):
        q = ik.solve(np.eye(3), target, model.home)  # IKError on the 3rd call
        assert np.linalg.norm(KINS["planar2r"].tool_pose(q)[1][:2] - target[:2]) <= POSE_TOL


def test_ur5_dh_unreachable_path_first_unreachable_sample_agrees_with_sample_by_sample():
    kin = KINS["ur5_dh.urdf"]
    start = np.array([-1.4755095654203814, -5.612633493830527, 3.7327518838049496, -3.9079531053602627,
                      -2.628389942897654, 4.301455323132551])  # sigma_min of its Jacobian >= 0.05
    rot, pos = kin.tool_pose(start)
    radial = np.array([pos[0], pos[1], 0.0])
    far = 4.0 * radial / np.linalg.norm(radial) + np.array([0.0, 0.0, pos[2]])
    n = math.ceil(np.linalg.norm(far - pos) / 0.02) + 1
    positions = pos + (far - pos) * np.linspace(0, 1, n)[:, None]
    rots = np.broadcast_to(rot, (n, 3, 3)).copy()
    with pytest.raises(IKError) as caught:
        InverseKinematics(kin).solve_path(rots, positions, start)
    assert caught.value.index == 34
    reached = InverseKinematics(kin).solve_path(rots[:34], positions[:34], start)
    assert pose_errors(kin, reached[33:], rots[33:34], positions[33:34])[0][0] <= POSE_TOL  # 33 is reachable
    ik, previous = InverseKinematics(kin), start
    for i in range(34):
        previous = ik._numeric(rots[i], positions[i], previous)  # IKError at i = 33
