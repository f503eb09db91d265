"""Damped least squares for arms without a closed form, and its restarts: no reachable target
in the middle of the workspace is missed from the arm's home pose; the restarts are
deterministic and are tried only when the first solve fails."""

from __future__ import annotations

import dataclasses
import itertools
import math
from pathlib import Path

import numpy as np
import pytest

from almove.errors import IKError
from almove.kinematics.builtin import build_model
from almove.kinematics.catalog import JointType
from almove.kinematics.ik import InverseKinematics, halton, residual
from almove.kinematics.model import Kinematics
from almove.kinematics.urdf import load_urdf

ROOT = Path(__file__).resolve().parents[2]
TOLERANCE = 1e-8  # [m], [rad]: what a numeric solution must meet (docs/robots.md)


def numeric(name: str):
    """The arms solved by damped least squares: the built-ins without a closed form, the three
    with one solved without it (6R arms with limits of every kind), and URDF arms."""
    match name:
        case "ur5_dh.urdf":
            return load_urdf(ROOT / "benchmarks" / "ur5_dh.urdf", tip="tool0")
        case "two_link.urdf":
            return load_urdf(ROOT / "programs" / "arms" / "two_link.urdf", tip="tool0")
        case _ if name.endswith(" (numeric)"):
            return dataclasses.replace(build_model(name.split()[0]), closed_form=None)
        case _:
            return build_model(name)


ARMS = ["panda", "planar2r", "onelink", "oneslide", "ur5 (numeric)", "stanford_arm (numeric)",
        "puma560 (numeric)", "ur5_dh.urdf", "two_link.urdf"]


def middle_targets(model, kin, n: int, seed: int):
    """n configurations drawn inside the limits, a tenth of each joint's range away from them,
    and the tool poses they reach."""
    rng = np.random.default_rng(seed)
    margin = 0.1 * (model.qmax - model.qmin)
    qs = rng.uniform(model.qmin + margin, model.qmax - margin, (n, model.dof))
    return qs, *kin.tool_poses(qs)


@pytest.mark.parametrize("name", ARMS)
def test_no_reachable_target_in_the_middle_of_the_workspace_is_missed_from_home(name):
    model = numeric(name)
    assert model.closed_form is None
    kin = Kinematics(model)
    ik = InverseKinematics(kin)
    qs, rots, positions = middle_targets(model, kin, 200, seed=2026)
    missed = []
    for q, rot, pos in zip(qs, rots, positions):
        try:
            solution = ik.solve(rot, pos, model.home)
        except IKError:
            missed.append(q)
            continue
        assert model.within_limits(solution).all()
        assert max(residual(kin, solution, rot, pos)) <= TOLERANCE
    assert not missed, f"{name}: {len(missed)} of 200 missed, the first from {missed[0]}"


@pytest.mark.parametrize("limits", [math.pi, 2 * math.pi])
def test_ur5_by_damped_least_squares_reaches_every_tool_down_target_its_closed_form_reaches(limits):
    """issue 15: damped least squares from the UR5's home pose missed tool-down targets that a
    start nearby reached."""
    closed = build_model("ur5").with_limits(qmin=[-limits] * 6, qmax=[limits] * 6)
    model = dataclasses.replace(closed, closed_form=None)
    exact, ik = InverseKinematics(Kinematics(closed)), InverseKinematics(Kinematics(model))
    down = np.diag([1.0, -1.0, -1.0])
    reached = 0
    for x, y, z in itertools.product(np.linspace(-0.7, 0.7, 8), np.linspace(-0.7, 0.7, 8), (0.05, 0.3, 0.55)):
        target = np.array([x, y, z])
        try:
            exact.solve(down, target, closed.home)
        except IKError:
            continue
        reached += 1
        solution = ik.solve(down, target, model.home)
        assert max(residual(ik.kin, solution, down, target)) <= TOLERANCE
    assert reached > 60


def test_restarts_are_tried_only_when_the_first_solve_fails():
    model = build_model("panda")
    kin = Kinematics(model)
    ik = InverseKinematics(kin)
    starts = []
    solve_from = ik._dls
    ik._dls = lambda rot, pos, q: starts.append(q.copy()) or solve_from(rot, pos, q)
    qs, rots, positions = middle_targets(model, kin, 60, seed=3)
    restarted = 0
    for q, rot, pos in zip(qs, rots, positions):
        starts.clear()
        ik.solve(rot, pos, q + 0.01)
        np.testing.assert_array_equal(starts[0], q + 0.01)  # first from the reference
        if len(starts) > 1:
            restarted += 1
            # then the home pose and the spread configurations, in that order
            np.testing.assert_array_equal(starts[1], model.home)
            np.testing.assert_array_equal(starts[2:], np.clip(ik.spread()[:len(starts) - 2], model.qmin, model.qmax))
    assert restarted == 0  # from a reference this near, the first solve succeeds
    starts.clear()
    with pytest.raises(IKError):
        ik.solve(np.eye(3), np.array([3.0, 0.0, 0.5]), model.home)
    assert len(starts) == 2 + ik.restarts  # out of reach: every restart was tried


def test_restarts_are_deterministic():
    """A target whose first solve fails is solved alike by every solver and on every call,
    whatever was solved before."""
    model = numeric("stanford_arm (numeric)")
    kin = Kinematics(model)
    qs, rots, positions = middle_targets(model, kin, 40, seed=4)
    first = [InverseKinematics(kin).solve(rot, pos, model.home) for rot, pos in zip(rots, positions)]
    again = InverseKinematics(kin)
    for i in reversed(range(40)):
        np.testing.assert_array_equal(again.solve(rots[i], positions[i], model.home), first[i])


@pytest.mark.parametrize("name", ["panda", "ur5 (numeric)", "stanford_arm (numeric)", "ur5_dh.urdf"])
def test_spread_configurations_cover_the_limits(name):
    model = numeric(name)
    spread = InverseKinematics(Kinematics(model)).spread()
    assert spread.shape == (32, model.dof)
    assert np.all(model.within_limits(spread))
    revolute = np.array([kind is JointType.REVOLUTE for kind in model.joint_types])
    middle = 0.5 * (model.qmin + model.qmax)
    span = np.where(revolute, np.minimum(model.qmax - model.qmin, 2 * math.pi), model.qmax - model.qmin)
    for j in range(model.dof):
        # every joint's range (one turn at most) is covered: each eighth of it holds a point
        eighths = np.floor((spread[:, j] - (middle[j] - span[j] / 2)) / span[j] * 8)
        assert set(eighths.astype(int)) == set(range(8))


def test_halton_points():
    points = halton(4, 3)
    np.testing.assert_allclose(points[:, 0], [1 / 2, 1 / 4, 3 / 4, 1 / 8])
    np.testing.assert_allclose(points[:, 1], [1 / 3, 2 / 3, 1 / 9, 4 / 9])
    np.testing.assert_allclose(points[:, 2], [1 / 5, 2 / 5, 3 / 5, 4 / 5])
    assert halton(10, 9)[0, 8] == pytest.approx(1 / 23)


def test_a_joint_that_turns_a_full_turn_is_not_stopped_at_its_limit():
    """The UR5's joints by damped least squares with limits of +-180 degrees: from just inside
    +180 degrees to a target just past it, joint 1 goes on across the limit (the solution is
    then the same angle a turn back, inside the limits), instead of stopping at the limit."""
    model = numeric("ur5 (numeric)").with_limits(qmin=[-math.pi] * 6, qmax=[math.pi] * 6)
    kin = Kinematics(model)
    ik = InverseKinematics(kin)
    start = np.array([math.pi - 0.01, -1.2, 1.1, -1.4, -1.3, 0.4])
    goal = start + np.array([0.05, 0.02, -0.03, 0.01, 0.02, 0.0])
    rot, pos = kin.tool_pose(goal)
    q, err = ik._dls(rot, pos, start)
    assert max(err) < 1e-12
    assert q[0] > math.pi  # past the limit, not held at it
    np.testing.assert_allclose(ik.solve(rot, pos, start), goal - [2 * math.pi, 0, 0, 0, 0, 0], atol=1e-9)
