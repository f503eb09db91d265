"""Inverse kinematics: the PUMA 560's closed form (all eight branches), damped least squares
for every other built-in, failures as IKError, and wrap_into_limits."""

from __future__ import annotations

import dataclasses
import itertools
import math

import numpy as np
import pinocchio as pin
import pytest

from almove.errors import IKError
from almove.kinematics.builtin import BUILTIN_MODELS, build_model
from almove.kinematics.catalog import JointType
from almove.kinematics.closed_form import solver
from almove.kinematics.ik import InverseKinematics, wrap_into_limits
from almove.kinematics.model import Kinematics, TaskSpace

TWO_PI = 2 * math.pi
DEG = math.pi / 180
POSE_TOL = 1e-9


def pose_error(kin: Kinematics, q, rot, pos) -> tuple[float, float]:
    """(position [m], orientation [rad]) distance of the tool at ``q`` from a target (own code)."""
    r, p = kin.tool_pose(q)
    return float(np.linalg.norm(p - pos)), float(np.linalg.norm(pin.log3(r.T @ rot)))


def angle_diff(a, b):
    """Elementwise a - b wrapped into [-pi, pi)."""
    return (np.asarray(a) - np.asarray(b) + math.pi) % TWO_PI - math.pi


@pytest.fixture(scope="module")
def puma():
    model = build_model("puma560")
    kin = Kinematics(model)
    return model, kin, InverseKinematics(kin)


def puma_targets(model, kin, n: int, seed: int):
    """Random configurations inside the limits, the wrist kept off its singularity, and the
    tool poses they reach."""
    rng = np.random.default_rng(seed)
    out = []
    while len(out) < n:
        q = rng.uniform(model.qmin, model.qmax)
        if abs(q[4]) < 0.05:
            continue
        rot, pos = kin.tool_pose(q)
        out.append((q, rot, pos))
    return out


# --- the PUMA 560's closed form ------------------------------------------------------------


def test_puma_every_branch_reproduces_the_pose(puma):
    model, kin, ik = puma
    for q, rot, pos in puma_targets(model, kin, 150, seed=1):
        branches = ik.solve_all(rot, pos)
        assert branches.shape == (8, 6)
        finite = [b for b in branches if np.all(np.isfinite(b))]
        # any reachable pose of the PUMA has all eight branches (both shoulders reach alike)
        assert len(finite) == 8
        for b in finite:
            e_pos, e_rot = pose_error(kin, b, rot, pos)
            assert e_pos < POSE_TOL and e_rot < POSE_TOL, (q, b, e_pos, e_rot)


def test_puma_generating_configuration_is_a_branch(puma):
    model, kin, ik = puma
    for q, rot, pos in puma_targets(model, kin, 150, seed=2):
        branches = ik.solve_all(rot, pos)
        distances = [np.abs(angle_diff(b, q)).max() for b in branches]
        assert min(distances) < 1e-8, (q, branches)


def test_puma_branches_are_distinct_and_ordered(puma):
    model, kin, ik = puma
    q, rot, pos = puma_targets(model, kin, 1, seed=3)[0]
    branches = ik.solve_all(rot, pos)
    for i, j in itertools.combinations(range(8), 2):
        assert np.abs(angle_diff(branches[i], branches[j])).max() > 1e-6
    # (shoulder, elbow, wrist): the wrist pair shares q1..q3, the elbow pair q1
    for k in range(0, 8, 2):
        np.testing.assert_allclose(branches[k, :3], branches[k + 1, :3], atol=1e-12)
        # flipped wrist: q4 + pi, -q5, q6 + pi
        np.testing.assert_allclose(angle_diff(branches[k + 1, 3], branches[k, 3] + math.pi), 0, atol=1e-9)
        np.testing.assert_allclose(branches[k + 1, 4], -branches[k, 4], atol=1e-9)
        np.testing.assert_allclose(angle_diff(branches[k + 1, 5], branches[k, 5] + math.pi), 0, atol=1e-9)
    for k in (0, 4):
        np.testing.assert_allclose(branches[k:k + 4, 0], branches[k, 0], atol=1e-12)


def test_puma_closed_form_is_vectorised(puma):
    model, kin, ik = puma
    targets = puma_targets(model, kin, 5, seed=4)
    rots = np.array([t[1] for t in targets])
    positions = np.array([t[2] for t in targets])
    every = solver(model.closed_form).solutions(rots, positions)
    assert every.shape == (5, 8, 6)
    for i, (_, rot, pos) in enumerate(targets):
        np.testing.assert_allclose(every[i], ik.solve_all(rot, pos), atol=1e-12)


def _nearest_branch_reference(model, branches, near):
    """Brute force: every whole-turn shift of every joint of every branch, inside the limits."""
    best, best_distance = None, math.inf
    for b in branches:
        if not np.all(np.isfinite(b)):
            continue
        choice = []
        for j in range(6):
            shifted = [b[j] + TWO_PI * k for k in range(-4, 5)]
            inside = [c for c in shifted if model.qmin[j] - 1e-9 <= c <= model.qmax[j] + 1e-9]
            if not inside:
                break
            choice.append(min(inside, key=lambda c: abs(c - near[j])))
        else:
            d = float(np.sum((np.array(choice) - near) ** 2))
            if d < best_distance:
                best, best_distance = np.array(choice), d
    return best


def test_puma_solve_returns_nearest_valid_branch(puma):
    model, kin, ik = puma
    rng = np.random.default_rng(5)
    for q, rot, pos in puma_targets(model, kin, 150, seed=5):
        near = rng.uniform(model.qmin, model.qmax)
        solution = ik.solve(rot, pos, near)
        assert model.within_limits(solution).all()
        e_pos, e_rot = pose_error(kin, solution, rot, pos)
        assert e_pos < POSE_TOL and e_rot < POSE_TOL
        expected = _nearest_branch_reference(model, ik.solve_all(rot, pos), near)
        np.testing.assert_allclose(solution, expected, atol=1e-9)
        # no valid branch is nearer
        assert np.sum((solution - near) ** 2) <= np.sum((expected - near) ** 2) + 1e-12


def test_puma_solve_near_the_generating_configuration_returns_it(puma):
    model, kin, ik = puma
    rng = np.random.default_rng(6)
    for q, rot, pos in puma_targets(model, kin, 50, seed=6):
        near = np.clip(q + rng.normal(0, 0.02, 6), model.qmin, model.qmax)
        np.testing.assert_allclose(ik.solve(rot, pos, near), q, atol=1e-8)


def test_puma_solve_uses_the_wide_wrist_range(puma):
    # joint 6 spans +-266 deg: a reference near +250 deg gets the solution there, not at -110
    model, kin, ik = puma
    q = np.array([0.2, 0.6, -2.5, 0.3, 0.8, 250 * DEG])
    rot, pos = kin.tool_pose(q)
    near = q.copy()
    near[5] = 240 * DEG
    np.testing.assert_allclose(ik.solve(rot, pos, near), q, atol=1e-8)
    near[5] = -100 * DEG
    np.testing.assert_allclose(ik.solve(rot, pos, near), q - [0, 0, 0, 0, 0, TWO_PI], atol=1e-8)


def test_puma_solve_path_stays_on_one_branch(puma):
    model, kin, ik = puma
    rng = np.random.default_rng(7)
    for _ in range(5):
        start = rng.uniform(model.qmin * 0.7, model.qmax * 0.7)
        start[4] = rng.uniform(0.3, 1.5) * rng.choice([-1, 1])
        goal = np.clip(start + rng.uniform(-0.5, 0.5, 6), model.qmin, model.qmax)
        goal[4] = math.copysign(max(abs(goal[4]), 0.2), start[4])  # stay off the wrist singularity
        path = start + np.linspace(0, 1, 60)[:, None] * (goal - start)
        rots, positions = kin.tool_poses(path)
        solved = ik.solve_path(rots, positions, start)
        assert solved.shape == path.shape
        joint_step = np.abs(np.diff(path, axis=0)).max()
        jumps = np.abs(np.diff(solved, axis=0)).max()
        assert jumps <= joint_step * 1.0001 + 1e-9
        np.testing.assert_allclose(solved, path, atol=1e-8)
        assert all(model.within_limits(q).all() for q in solved)


def _branch_index(branches, q):
    matches = [k for k, b in enumerate(branches) if np.all(np.isfinite(b))
               and np.abs(angle_diff(q, b)).max() < 1e-9]
    assert len(matches) == 1, (q, branches)
    return matches[0]


def test_puma_solve_path_from_any_branch_follows_that_branch(puma):
    model, kin, ik = puma
    start = np.array([0.3, 0.7, -2.6, 0.4, 0.9, 0.1])
    goal = start + np.array([0.2, -0.1, 0.15, 0.3, 0.2, -0.4])
    path = start + np.linspace(0, 1, 40)[:, None] * (goal - start)
    rots, positions = kin.tool_poses(path)
    every = solver(model.closed_form).solutions(rots, positions)
    followed = 0
    for k in range(8):
        # only branches that stay inside the limits, continuously, along the whole path
        previous = wrap_into_limits(every[0, k], every[0, k], model)
        stays_inside = previous is not None
        for i in range(1, len(path)):
            if not stays_inside:
                break
            current = wrap_into_limits(every[i, k], previous, model)
            # inside the limits and continuous (no whole-turn jump to get back inside)
            stays_inside = current is not None and np.abs(current - previous).max() < 0.2
            previous = current
        if not stays_inside:
            continue
        followed += 1
        first = wrap_into_limits(every[0, k], every[0, k], model)
        solved = ik.solve_path(rots, positions, first)
        assert [_branch_index(every[i], q) for i, q in enumerate(solved)] == [k] * len(path)
        assert np.abs(np.diff(solved, axis=0)).max() < 0.2
        for q, rot, pos in zip(solved, rots, positions):
            assert max(pose_error(kin, q, rot, pos)) < POSE_TOL
            assert model.within_limits(q).all()
    assert followed >= 2


def test_puma_wrist_singularity_sets_q4_to_zero(puma):
    model, kin, ik = puma
    q = np.array([0.3, 0.5, -1.0, 0.7, 0.0, -0.4])
    rot, pos = kin.tool_pose(q)
    branches = ik.solve_all(rot, pos)
    for b in branches:
        assert max(pose_error(kin, b, rot, pos)) < POSE_TOL
    assert branches[0, 3] == 0.0
    np.testing.assert_allclose(branches[0, 5], 0.7 - 0.4, atol=1e-12)  # q6 takes q4 + q6


@pytest.mark.parametrize("q5", [1e-10, 1e-9])
def test_puma_near_wrist_singularity_still_reaches_the_target(puma, q5):
    model, kin, ik = puma
    q = np.array([0.3, 0.5, -1.0, 0.7, q5, -0.4])
    rot, pos = kin.tool_pose(q)
    solution = ik.solve(rot, pos, q)
    e_pos, e_rot = pose_error(kin, solution, rot, pos)
    assert e_pos < 1e-8 and e_rot < 1e-8  # the documented tolerance


def test_puma_solve_fails_when_no_branch_is_inside_the_limits():
    model = build_model("puma560")
    q = np.array([0.3, 0.7, -2.6, 0.4, 0.9, 0.1])
    kin = Kinematics(model)
    rot, pos = kin.tool_pose(q)
    # forbid every branch: joint 2 may only move within a degree of -40 deg
    tight = model.with_limits(qmin=np.r_[model.qmin[0], -41 * DEG, model.qmin[2:]],
                              qmax=np.r_[model.qmax[0], -39 * DEG, model.qmax[2:]])
    ik = InverseKinematics(Kinematics(tight))
    assert np.all(np.isfinite(ik.solve_all(rot, pos)))
    with pytest.raises(IKError) as info:
        ik.solve(rot, pos, tight.home.clip(tight.qmin, tight.qmax))
    assert "inside the joint limits" in str(info.value)
    assert "puma560" in str(info.value)
    np.testing.assert_array_equal(info.value.target, pos)


def test_solve_all_is_only_for_the_closed_form():
    ik = InverseKinematics(Kinematics(build_model("panda")))
    with pytest.raises(ValueError, match="panda"):
        ik.solve_all(np.eye(3), np.array([0.3, 0.1, 0.4]))


# --- damped least squares -------------------------------------------------------------------

DLS_ARMS = ["ur5 (numeric)", "stanford_arm (numeric)", "panda", "planar2r", "onelink", "oneslide"]


def dls_model(name: str):
    """The built-in model; ``NAME (numeric)`` is the arm without its closed form."""
    if name.endswith(" (numeric)"):
        return dataclasses.replace(build_model(name.split()[0]), closed_form=None)
    return build_model(name)


def task_error(model, kin, q, rot, pos) -> tuple[float, float]:
    """The error in what the arm's task space constrains."""
    e_pos, e_rot = pose_error(kin, q, rot, pos)
    if model.task_space is TaskSpace.PLANAR:
        return float(np.linalg.norm((kin.tool_pose(q)[1] - pos)[:2])), 0.0
    if model.task_space is TaskSpace.POSITION:
        return e_pos, 0.0
    return e_pos, e_rot


@pytest.mark.parametrize("name", DLS_ARMS)
def test_dls_round_trip(name):
    model = dls_model(name)
    kin = Kinematics(model)
    ik = InverseKinematics(kin)
    rng = np.random.default_rng(8)
    for _ in range(15):
        q = rng.uniform(model.qmin, model.qmax)
        rot, pos = kin.tool_pose(q)
        near = np.clip(q + rng.normal(0, 0.05, model.dof), model.qmin, model.qmax)
        solution = ik.solve(rot, pos, near)
        assert solution.shape == (model.dof,)
        assert model.within_limits(solution).all(), (name, solution)
        e_pos, e_rot = task_error(model, kin, solution, rot, pos)
        assert e_pos < POSE_TOL and e_rot < POSE_TOL, (name, q, solution, e_pos, e_rot)
        if name != "panda":
            # not redundant: from a reference this close, the generating solution comes back
            revolute = np.array([t is JointType.REVOLUTE for t in model.joint_types])
            diff = np.where(revolute, angle_diff(solution, q), solution - q)
            np.testing.assert_allclose(diff, 0, atol=1e-6)


@pytest.mark.parametrize("name", DLS_ARMS)
def test_dls_solve_path(name):
    model = dls_model(name)
    kin = Kinematics(model)
    ik = InverseKinematics(kin)
    rng = np.random.default_rng(9)
    start = rng.uniform(0.8 * model.qmin + 0.2 * model.qmax, 0.2 * model.qmin + 0.8 * model.qmax)
    goal = start + rng.uniform(-0.1, 0.1, model.dof)
    path = start + np.linspace(0, 1, 10)[:, None] * (goal - start)
    rots, positions = kin.tool_poses(path)
    solved = ik.solve_path(rots, positions, start)
    for q, rot, pos in zip(solved, rots, positions):
        assert max(task_error(model, kin, q, rot, pos)) < POSE_TOL
        assert model.within_limits(q).all()
    assert np.abs(np.diff(solved, axis=0)).max() < 0.1


def test_planar_targets_constrain_only_x_and_y():
    model = build_model("planar2r", {"l1": 0.5, "l2": 0.3})
    kin = Kinematics(model)
    ik = InverseKinematics(kin)
    pos = np.array([0.4, 0.35, 2.0])  # z is ignored for a planar arm
    solution = ik.solve(np.eye(3), pos, model.home)
    assert np.linalg.norm((kin.tool_pose(solution)[1] - pos)[:2]) < POSE_TOL


# --- failures ---------------------------------------------------------------------------------


@pytest.mark.parametrize("name", list(BUILTIN_MODELS))
def test_unreachable_target_raises_ik_error(name):
    model = build_model(name)
    ik = InverseKinematics(Kinematics(model))
    target = np.array([10.0, 0.0, 0.0])
    with pytest.raises(IKError) as info:
        ik.solve(np.eye(3), target, model.home)
    error = info.value
    np.testing.assert_array_equal(np.asarray(error.target, dtype=float), target)
    assert isinstance(error.residual, tuple) and len(error.residual) == 2
    position, orientation = error.residual
    assert position > 1.0
    assert orientation >= 0.0
    assert name in str(error)
    assert "[10, 0, 0]" in str(error)
    assert error.hint


def test_unreachable_target_in_a_path_raises_ik_error():
    for name in ("puma560", "ur5"):
        model = build_model(name)
        kin = Kinematics(model)
        ik = InverseKinematics(kin)
        rot, pos = kin.tool_pose(model.home)
        rots = np.array([rot, rot])
        positions = np.array([pos, [0.0, 10.0, 0.0]])
        with pytest.raises(IKError) as info:
            ik.solve_path(rots, positions, model.home)
        np.testing.assert_array_equal(info.value.target, [0.0, 10.0, 0.0])
        assert info.value.residual[0] > 1.0


# --- wrap_into_limits -------------------------------------------------------------------------


def test_wrap_shifts_by_whole_turns_towards_near():
    model = build_model("puma560")
    q = np.array([0.1, 0.2, -0.3, 0.4, 0.5, -2.0])
    near = np.array([0.1, 0.2, -0.3, 0.4, 0.5, 4.0])
    wrapped = wrap_into_limits(q, near, model)
    np.testing.assert_allclose(wrapped, q + [0, 0, 0, 0, 0, TWO_PI], atol=1e-15)
    # q far away by whole turns comes back
    far = q + TWO_PI * np.array([3, -2, 1, -4, 2, 0])
    np.testing.assert_allclose(wrap_into_limits(far, q, model), q, atol=1e-12)
    # the input is not modified
    np.testing.assert_array_equal(q, [0.1, 0.2, -0.3, 0.4, 0.5, -2.0])


def test_wrap_picks_the_candidate_nearest_near_inside_the_limits():
    model = build_model("puma560")
    # joint 3 spans [-225, 45] deg: -200 deg has a twin at 160 deg, nearer 20 deg but outside
    q = np.zeros(6)
    q[2] = -200 * DEG
    near = np.zeros(6)
    near[2] = 20 * DEG
    out = wrap_into_limits(q, near, model)
    assert out is not None
    assert math.isclose(out[2], -200 * DEG, abs_tol=1e-12)  # 160 deg is outside the limits
    # joint 6 (+-266 deg): both 200 deg and -160 deg are inside; pick the one nearest near
    q = np.zeros(6)
    q[5] = 200 * DEG
    for near6, expected in ((100 * DEG, 200 * DEG), (-20 * DEG, -160 * DEG)):
        near = np.zeros(6)
        near[5] = near6
        out = wrap_into_limits(q, near, model)
        assert math.isclose(out[5], expected, abs_tol=1e-12), (near6, out[5])


def test_wrap_returns_none_when_a_joint_cannot_be_brought_inside():
    model = build_model("puma560")
    q = np.zeros(6)
    q[2] = 90 * DEG  # joint 3: [-225, 45] deg; 90 and -270 are both outside
    assert wrap_into_limits(q, np.zeros(6), model) is None
    q = np.zeros(6)
    q[4] = 150 * DEG  # joint 5: +-100 deg
    assert wrap_into_limits(q, np.zeros(6), model) is None


def test_wrap_leaves_prismatic_joints_alone():
    model = build_model("stanford_arm")
    assert model.joint_types[2] is JointType.PRISMATIC
    q = model.home.copy()
    q[2] = 0.9
    near = model.home.copy()
    near[2] = 0.9 + TWO_PI  # never shifted by turns
    np.testing.assert_allclose(wrap_into_limits(q, near, model), q)
    q[2] = 1.27 + 1e-3  # outside, and no whole turn fixes a length
    assert wrap_into_limits(q, model.home, model) is None
    q[2] = 1.27 + 1e-12  # within the 1e-9 relative slack
    assert wrap_into_limits(q, model.home, model) is not None


def test_wrap_accepts_values_within_the_slack():
    model = build_model("onelink")
    out = wrap_into_limits(np.array([math.pi + 1e-12]), np.array([3.0]), model)
    assert out is not None and math.isclose(out[0], math.pi + 1e-12, abs_tol=1e-15)


def test_wrap_with_a_far_reference_still_finds_the_value_inside():
    model = build_model("onelink")
    out = wrap_into_limits(np.array([0.5]), np.array([20.0]), model)
    assert out is not None and math.isclose(out[0], 0.5)
