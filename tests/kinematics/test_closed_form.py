"""The closed forms of the UR5 and the Stanford arm (and, against Robotics Toolbox, the PUMA
560's): every solution reaches the pose (checked with the toolbox's own forward kinematics),
the configuration a pose came from is among them, the branches are ordered as documented,
``solve`` returns the nearest valid one and ``solve_path`` follows the branch nearest the sample
before, as choosing sample by sample would.
"""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from almove.errors import IKError
from almove.kinematics.builtin import build_model
from almove.kinematics.catalog import JointType
from almove.kinematics.closed_form import solver
from almove.kinematics.closed_form.ur5 import UR5
from almove.kinematics.ik import InverseKinematics, _nearest_valid
from almove.kinematics.model import ClosedForm, Kinematics

TWO_PI = 2 * math.pi
DEG = math.pi / 180
POSE_TOL = 1e-9
SETTINGS = dict(derandomize=True, database=None, deadline=None)

ARMS = {name: build_model(name) for name in ("ur5", "stanford_arm", "puma560")}
KINS = {name: Kinematics(model) for name, model in ARMS.items()}
IKS = {name: InverseKinematics(kin) for name, kin in KINS.items()}
RTB_CLASS = {"ur5": "UR5", "stanford_arm": "Stanford", "puma560": "Puma560"}
BRANCHES = {"ur5": 8, "stanford_arm": 4, "puma560": 8}
WRIST = {"ur5": 4, "stanford_arm": 4, "puma560": 4}  # the joint whose zero is the wrist singularity
# Where two branches meet: the UR5's elbow is straight at q3 = 0; the Stanford arm's boom is
# vertical at q2 = 0, where its two shoulders meet.
MEETING = {"ur5": (2, 0.0), "stanford_arm": (1, 0.0)}


def revolute(model) -> np.ndarray:
    return np.array([kind is JointType.REVOLUTE for kind in model.joint_types])


def joint_diff(model, a, b):
    """a - b, revolute joints wrapped into [-pi, pi)."""
    d = np.asarray(a, dtype=float) - np.asarray(b, dtype=float)
    return np.where(revolute(model), (d + math.pi) % TWO_PI - math.pi, d)


def wrapped(angle):
    """An angle (or angles) wrapped into [-pi, pi)."""
    return (np.asarray(angle) + math.pi) % TWO_PI - math.pi


def pose_error(kin, q, rot, pos) -> float:
    r, p = kin.tool_pose(q)
    return max(float(np.linalg.norm(p - pos)), float(np.linalg.norm(pin.log3(r.T @ rot))))


def targets(name: str, n: int, seed: int, wrist_margin: float = 0.05):
    """Random configurations inside the limits with the wrist joint off its singularity, and the
    tool poses they reach (N x 6, N x 3 x 3, N x 3)."""
    model, kin = ARMS[name], KINS[name]
    rng = np.random.default_rng(seed)
    qs = rng.uniform(model.qmin, model.qmax, (3 * n, model.dof))
    w = WRIST[name]
    qs = qs[np.abs(np.sin(qs[:, w])) > wrist_margin][:n]
    rots, positions = kin.tool_poses(qs)
    return qs, rots, positions


def test_the_models_name_their_closed_forms():
    assert ARMS["ur5"].closed_form is ClosedForm.UR5
    assert ARMS["stanford_arm"].closed_form is ClosedForm.STANFORD
    assert ARMS["puma560"].closed_form is ClosedForm.PUMA
    for name, model in ARMS.items():
        form = solver(model.closed_form)
        assert form.branches == BRANCHES[name] == 2 ** len(form.choices)


# --- every solution reaches the pose: Robotics Toolbox's forward kinematics -----------------------


@pytest.mark.parametrize("name", list(ARMS))
def test_every_solution_reaches_the_pose_by_robotics_toolboxs_forward_kinematics(name):
    rtb = pytest.importorskip("roboticstoolbox")
    robot = getattr(rtb.models.DH, RTB_CLASS[name])()
    qs, rots, positions = targets(name, 200, seed=1)
    every = solver(ARMS[name].closed_form).solutions(rots, positions)
    assert every.shape == (len(qs), BRANCHES[name], 6)
    finite = np.all(np.isfinite(every), axis=2)
    solutions = every[finite]
    expected_rot = np.repeat(rots[:, None], BRANCHES[name], axis=1)[finite]
    expected_pos = np.repeat(positions[:, None], BRANCHES[name], axis=1)[finite]
    reached = robot.fkine(solutions)  # one SE3 per solution, the toolbox's own product of DH links
    worst = max(max(np.abs(t.A[:3, :3] - r).max(), np.abs(t.A[:3, 3] - p).max())
                for t, r, p in zip(reached, expected_rot, expected_pos))
    assert worst < POSE_TOL, f"{name}: worst deviation {worst:.3g}"
    # the Stanford arm and the PUMA reach every pose in all their solutions; the UR5 in at least two
    counts = finite.sum(axis=1)
    assert counts.min() >= (2 if name == "ur5" else BRANCHES[name])


def test_every_ikine_a_solution_of_the_puma_is_among_the_closed_forms():
    """Robotics Toolbox has an analytic IK (ikine_a) for the PUMA only: each of its eight
    configurations (left/right, up/down, no flip/flip) is one of almove's eight solutions."""
    rtb = pytest.importorskip("roboticstoolbox")
    robot = rtb.models.DH.Puma560()
    model = ARMS["puma560"]
    qs, rots, positions = targets("puma560", 40, seed=2, wrist_margin=0.1)
    form = solver(model.closed_form)
    for rot, pos in zip(rots, positions):
        ours = form.solutions(rot[None], pos[None])[0]
        target = np.eye(4)
        target[:3, :3], target[:3, 3] = rot, pos
        found = 0
        for config in ("lun", "luf", "ldn", "ldf", "run", "ruf", "rdn", "rdf"):
            theirs = robot.ikine_a(target, config=config)
            if not theirs.success:
                continue
            found += 1
            assert np.abs(joint_diff(model, ours, theirs.q)).max(axis=1).min() < 1e-8, (config, theirs.q, ours)
        assert found == 8


# --- FK round trips -------------------------------------------------------------------------------


@pytest.mark.parametrize("name", list(ARMS))
def test_the_configuration_a_pose_came_from_is_one_of_its_solutions(name):
    model = ARMS[name]
    qs, rots, positions = targets(name, 500, seed=3)
    every = solver(model.closed_form).solutions(rots, positions)
    for q, solutions in zip(qs, every):
        gaps = np.abs(joint_diff(model, solutions, q)).max(axis=1)
        assert np.nanmin(gaps) < 1e-8, (q, solutions)


@pytest.mark.parametrize("name", list(ARMS))
def test_every_branch_recovers_configurations_on_that_branch(name):
    """For each branch k: the poses of the configurations solution k gives are solved on branch k
    back to those configurations (the branch is a function of the pose, not a guess)."""
    model = ARMS[name]
    form = solver(model.closed_form)
    _, rots, positions = targets(name, 100, seed=4)
    every = form.solutions(rots, positions)
    for k in range(form.branches):
        ok = np.all(np.isfinite(every[:, k]), axis=1)
        again_rots, again_positions = KINS[name].tool_poses(every[ok, k])
        again = form.solutions(again_rots, again_positions)[:, k]
        np.testing.assert_allclose(joint_diff(model, again, every[ok, k]), 0, atol=1e-8)


def test_the_solutions_of_many_poses_are_those_of_each_pose():
    for name, model in ARMS.items():
        form = solver(model.closed_form)
        _, rots, positions = targets(name, 6, seed=5)
        every = form.solutions(rots, positions)
        for i in range(6):
            np.testing.assert_array_equal(every[i], form.solutions(rots[i:i + 1], positions[i:i + 1])[0])


# --- the branches -----------------------------------------------------------------------------------


def test_ur5_branches_are_shoulder_wrist_elbow():
    model = ARMS["ur5"]
    _, rots, positions = targets("ur5", 50, seed=6, wrist_margin=0.2)
    every = solver(model.closed_form).solutions(rots, positions)
    every = every[np.all(np.isfinite(every), axis=(1, 2))]
    assert len(every) > 20
    for b in every:
        np.testing.assert_array_equal(b[:4, 0], b[0, 0])  # one q1 per shoulder
        np.testing.assert_array_equal(b[4:, 0], b[4, 0])
        assert abs(wrapped(b[0, 0] - b[4, 0])) > 1e-6
        for k in range(0, 8, 2):
            # an elbow pair shares q1, q5, q6 and q2 + q3 + q4; its q3 are opposite
            np.testing.assert_array_equal(b[k, [0, 4, 5]], b[k + 1, [0, 4, 5]])
            assert b[k, 2] >= 0 >= b[k + 1, 2] and b[k, 2] == -b[k + 1, 2]
            np.testing.assert_allclose(wrapped(b[k, 1:4].sum() - b[k + 1, 1:4].sum()), 0, atol=1e-12)
        for k in (0, 1, 4, 5):
            # the other wrist: -q5 and q6 + pi
            assert math.sin(b[k, 4]) >= 0 >= math.sin(b[k + 2, 4])
            np.testing.assert_allclose(b[k + 2, 4], -b[k, 4], atol=1e-12)
            np.testing.assert_allclose(wrapped(b[k + 2, 5] - b[k, 5] - math.pi), 0, atol=1e-9)


def test_stanford_branches_are_shoulder_wrist():
    model = ARMS["stanford_arm"]
    _, rots, positions = targets("stanford_arm", 50, seed=7, wrist_margin=0.2)
    for b in solver(model.closed_form).solutions(rots, positions):
        for k in (0, 2):
            # a wrist pair shares q1, q2 and the boom; the other wrist is q4 + pi, -q5, q6 + pi
            np.testing.assert_array_equal(b[k, :3], b[k + 1, :3])
            assert b[k, 4] >= 0 >= b[k + 1, 4]
            np.testing.assert_allclose(b[k + 1, 4], -b[k, 4], atol=1e-12)
            for j in (3, 5):
                np.testing.assert_allclose(wrapped(b[k + 1, j] - b[k, j] - math.pi), 0, atol=1e-9)
        # the two shoulders: the boom's length is the same, q2 opposite
        np.testing.assert_allclose(b[2, 2], b[0, 2], rtol=1e-12)
        np.testing.assert_allclose(b[2, 1], -b[0, 1], atol=1e-12)
        assert b[0, 2] > 0


# --- singularities and reach ----------------------------------------------------------------------


@pytest.mark.parametrize(("q", "stretched"), [([0.4, -1.2, 1.1, -0.5, 0.0, 0.7], False),
                                             ([0.0, 0.0, 0.0, 0.0, 0.0, 0.0], False),  # elbow straight
                                             ([0.0, 0.0, 0.0, 3 * math.pi / 2, 0.0, -math.pi], True),
                                             ([1.0, -2.0, 2.5, 0.3, math.pi, 0.4], False)])
def test_ur5_at_its_wrist_singularity_still_reaches_the_pose(q, stretched):
    """Where joint 6's axis is parallel to joints 2 to 4 every q6 has its own q2 to q4; the one
    chosen keeps the pose within the arm's reach, on each wrist branch a different one (but where
    the arm reaches the pose stretched out with one q6 alone)."""
    kin, ik = KINS["ur5"], IKS["ur5"]
    rot, pos = kin.tool_pose(np.array(q))
    every = ik.solve_all(rot, pos)
    singular = 0
    for k in range(0, 8, 4):  # each shoulder
        shoulder = every[k:k + 4]
        if abs(math.sin(shoulder[0, 4])) >= 1e-12 or not np.isfinite(shoulder[0, 4]):
            continue  # joint 6's axis parallel to joint 2's on this shoulder only
        singular += 1
        wrists = shoulder[[0, 2]]
        assert np.all(np.isfinite(wrists))  # the pose came from a configuration: it is reached
        assert (abs(wrapped(wrists[0, 5] - wrists[1, 5])) > 1e-6) != stretched
    assert singular >= 1
    for b in every[np.all(np.isfinite(every), axis=1)]:
        assert pose_error(kin, b, rot, pos) < POSE_TOL


@pytest.mark.parametrize("name", list(ARMS))
@pytest.mark.parametrize("angle", [1e-10, 1e-7, 1e-4])
def test_near_the_wrist_singularity_the_solutions_still_reach_the_pose(name, angle):
    kin, ik = KINS[name], IKS[name]
    q = np.array({"ur5": [0.4, -1.2, 1.1, -0.5, 0.0, 0.7], "stanford_arm": [0.3, 0.6, 0.7, 0.4, 0.0, -0.5],
                  "puma560": [0.3, 0.5, -1.0, 0.7, 0.0, -0.4]}[name])
    q[WRIST[name]] = angle
    rot, pos = kin.tool_pose(q)
    for b in ik.solve_all(rot, pos):
        if np.all(np.isfinite(b)):
            assert pose_error(kin, b, rot, pos) < 1e-8  # the documented tolerance
    solution = ik.solve(rot, pos, q)
    assert pose_error(kin, solution, rot, pos) < 1e-8


@pytest.mark.parametrize("q4, q6", [(0.4, -0.5), (-1.50671002, -1.69215125), (2.9, 2.8)])
def test_stanford_at_its_wrist_singularity_splits_the_wrist_rotation(q4, q6):
    """With q5 = 0 only q4 + q6 is fixed: each takes half (of it within +-180 degrees), so that
    both stay within the wrist's +-170 degrees whatever the sum (q4 = 0 would leave q6 outside
    for a sum beyond 170 degrees)."""
    model, kin, ik = ARMS["stanford_arm"], KINS["stanford_arm"], IKS["stanford_arm"]
    q = np.array([0.3, 0.6, 0.7, q4, 0.0, q6])
    rot, pos = kin.tool_pose(q)
    every = ik.solve_all(rot, pos)
    for b in every:
        assert pose_error(kin, b, rot, pos) < POSE_TOL
    half = wrapped(q4 + q6) / 2
    np.testing.assert_allclose(every[0, [3, 5]], [half, half], atol=1e-12)
    np.testing.assert_allclose(every[1, [3, 5]], [half + math.pi, half - math.pi], atol=1e-12)
    solution = ik.solve(rot, pos, q)
    assert model.within_limits(solution).all()


def test_ur5_pose_out_of_reach_has_no_solution():
    ik = IKS["ur5"]
    every = ik.solve_all(np.eye(3), np.array([3.0, 0.5, 0.4]))
    assert np.all(np.isnan(every))
    with pytest.raises(IKError, match="out of reach"):
        ik.solve(np.eye(3), np.array([3.0, 0.5, 0.4]), ARMS["ur5"].home)


def test_stanford_pose_beyond_the_booms_travel_is_not_inside_the_limits():
    ik = IKS["stanford_arm"]
    every = ik.solve_all(np.eye(3), np.array([3.0, 0.5, 0.4]))
    assert np.all(every[:, 2] > 2.5)  # the boom would have to be 3 m long
    with pytest.raises(IKError, match="inside the joint limits"):
        ik.solve(np.eye(3), np.array([3.0, 0.5, 0.4]), ARMS["stanford_arm"].home)


def test_stanford_pose_on_the_shoulder_axis_is_out_of_reach():
    # the wrist centre passes the base's z axis at e = d2 - a3 = 0.1337 m at least
    every = IKS["stanford_arm"].solve_all(np.eye(3), np.array([0.05, 0.05, 0.9]))
    assert np.all(np.isnan(every))


def test_ur5_wrist_point_inside_its_shoulder_offset_is_out_of_reach():
    # the wrist point p - d6 z6 must be d4 = 0.10915 m at least from the base's z axis
    every = UR5().solutions(np.eye(3)[None], np.array([[0.03, 0.02, 0.5]]))
    assert np.all(np.isnan(every))


# --- solve: the nearest valid solution --------------------------------------------------------------


def nearest_reference(model, branches, near):
    """Brute force: every whole-turn shift of every revolute joint of every branch, inside the
    limits; the nearest to ``near``."""
    best, best_distance = None, math.inf
    for b in branches:
        if not np.all(np.isfinite(b)):
            continue
        choice = []
        for j in range(model.dof):
            shifts = range(-4, 5) if model.joint_types[j] is JointType.REVOLUTE else (0,)
            inside = [b[j] + TWO_PI * k for k in shifts
                      if model.qmin[j] - 1e-9 <= b[j] + TWO_PI * k <= model.qmax[j] + 1e-9]
            if not inside:
                break
            choice.append(min(inside, key=lambda c: abs(c - near[j])))
        else:
            d = float(np.sum((np.array(choice) - near) ** 2))
            if d < best_distance:
                best, best_distance = np.array(choice), d
    return best


@pytest.mark.parametrize("name", ["ur5", "stanford_arm"])
def test_solve_returns_the_nearest_valid_solution(name):
    model, kin, ik = ARMS[name], KINS[name], IKS[name]
    rng = np.random.default_rng(8)
    qs, rots, positions = targets(name, 150, seed=8)
    for q, rot, pos in zip(qs, rots, positions):
        near = rng.uniform(model.qmin, model.qmax)
        solution = ik.solve(rot, pos, near)
        assert model.within_limits(solution).all()
        assert pose_error(kin, solution, rot, pos) < POSE_TOL
        np.testing.assert_allclose(solution, nearest_reference(model, ik.solve_all(rot, pos), near), atol=1e-9)


@pytest.mark.parametrize("name", ["ur5", "stanford_arm"])
def test_solve_near_the_generating_configuration_returns_it(name):
    model, ik = ARMS[name], IKS[name]
    rng = np.random.default_rng(9)
    qs, rots, positions = targets(name, 100, seed=9, wrist_margin=0.1)
    for q, rot, pos in zip(qs, rots, positions):
        gaps = np.sort(np.abs(joint_diff(model, ik.solve_all(rot, pos), q)).max(axis=1))
        if gaps[1] < 0.2:
            continue  # near where two branches meet (elbow straight, wrist point on the shoulder's axis)
        near = np.clip(q + rng.normal(0, 0.02, 6), model.qmin, model.qmax)
        np.testing.assert_allclose(ik.solve(rot, pos, near), q, atol=1e-8)


def test_stanford_solve_from_home_does_not_swing_the_shoulder():
    """issue 15: damped least squares from the home pose turned joint 1 to 151.6 degrees for a
    pose of joint 1 at -0.72 degrees (the other shoulder: joint 2 and the wrist turned over)."""
    model, kin, ik = ARMS["stanford_arm"], KINS["stanford_arm"], IKS["stanford_arm"]
    q = np.array([-0.0125, -0.8284, 0.7359, 1.3776, 1.2278, -0.1211])
    rot, pos = kin.tool_pose(q)
    solution = ik.solve(rot, pos, model.home)
    np.testing.assert_allclose(solution, q, atol=1e-9)
    assert abs(solution[0]) < 1 * DEG


def test_stanford_solve_takes_a_shoulder_step_of_0_6_degrees():
    model, kin, ik = ARMS["stanford_arm"], KINS["stanford_arm"], IKS["stanford_arm"]
    rng = np.random.default_rng(10)
    for _ in range(50):
        start = rng.uniform(0.9 * model.qmin + 0.1 * model.qmax, 0.1 * model.qmin + 0.9 * model.qmax)
        goal = start.copy()
        goal[0] += 0.6 * DEG
        rot, pos = kin.tool_pose(goal)
        np.testing.assert_allclose(ik.solve(rot, pos, start), goal, atol=1e-8)


def test_ur5_solve_uses_the_full_turns_of_its_joints():
    # joints turn +-360 degrees: a reference near +300 degrees gets the solution there
    kin, ik = KINS["ur5"], IKS["ur5"]
    q = np.array([300 * DEG, -1.2, 1.1, -2.0, -1.3, -250 * DEG])
    rot, pos = kin.tool_pose(q)
    np.testing.assert_allclose(ik.solve(rot, pos, q + 0.05), q, atol=1e-8)
    np.testing.assert_allclose(ik.solve(rot, pos, q - [TWO_PI, 0, 0, 0, 0, -TWO_PI]),
                               q - [TWO_PI, 0, 0, 0, 0, -TWO_PI], atol=1e-8)


# --- solve_path: branch following -------------------------------------------------------------------


def sequential(name, rots, positions, start):
    """The rule solve_path implements, applied one sample after another: (solutions, index of
    the first sample with no valid solution or None)."""
    model = ARMS[name]
    every = solver(model.closed_form).solutions(rots, positions)
    previous, out = np.asarray(start, dtype=float), []
    for i in range(len(positions)):
        best = _nearest_valid(model, every[i], previous)
        if best is None:
            return np.array(out), i
        out.append(best)
        previous = best
    return np.array(out), None


@st.composite
def joint_lines(draw, name):
    """A straight line in joint space between two configurations inside the limits (``kind``:
    anywhere; through the wrist singularity, hit exactly at the middle sample; or through the
    configurations where two branches meet), as configurations."""
    model = ARMS[name]
    kind = draw(st.sampled_from(["free", "wrist", "meet"]))
    fraction = st.floats(0.05, 0.95)
    a, b = (model.qmin + np.array([draw(fraction) for _ in range(6)]) * (model.qmax - model.qmin) for _ in range(2))
    b = a + (b - a) * draw(st.floats(0.05, 1.0))
    n = draw(st.integers(2, 600))
    if kind == "wrist":
        c = draw(st.floats(0.05, 1.2))
        w = WRIST[name]
        a[w], b[w] = -c, c
        n = 2 * (n // 2) + 1
    elif kind == "meet":
        j, at = MEETING[name]
        a[j], b[j] = at + draw(st.floats(0.02, 0.8)), at - draw(st.floats(0.02, 0.8))
    qs = a + (b - a) * np.linspace(0.0, 1.0, n)[:, None]
    if kind == "wrist":
        qs[n // 2, WRIST[name]] = 0.0
    return qs


@pytest.mark.parametrize("name", ["ur5", "stanford_arm"])
def test_solve_path_equals_the_nearest_valid_solution_sample_by_sample(name):
    # through singular wrists where a fixed choice once lost the pose: the UR5 stretched out
    # (q6 = 0), the Stanford arm with q4 + q6 beyond 170 degrees (q4 = 0)
    singular = {"ur5": [[0.0, 0.0, 0.0, 3 * math.pi / 2, 0.0, -math.pi], [0.0] * 6],
                "stanford_arm": [[0.0, 0.0, 0.7874, -1.85441233, -1.0, -2.59617726],
                                 [0.0, 0.0, 0.7874, -1.50671002, 0.0, -1.69215125],
                                 [0.0, 0.0, 0.7874, -1.15900771, 1.0, -0.78812524]]}[name]

    @settings(max_examples=40, **SETTINGS)
    @given(qs=joint_lines(name))
    @example(qs=np.array(singular))
    def check(qs):
        rots, positions = KINS[name].tool_poses(qs)
        expected, failed = sequential(name, rots, positions, qs[0])
        assert failed is None  # every pose came from a configuration inside the limits
        np.testing.assert_allclose(IKS[name].solve_path(rots, positions, qs[0]), expected, rtol=0, atol=1e-10)

    check()


@pytest.mark.parametrize("name", ["ur5", "stanford_arm"])
def test_solve_path_away_from_singularities_gives_back_the_joint_path(name):
    model = ARMS[name]
    rng = np.random.default_rng(11)
    for _ in range(5):
        start = rng.uniform(0.7 * model.qmin + 0.3 * model.qmax, 0.3 * model.qmin + 0.7 * model.qmax)
        start[WRIST[name]] = rng.uniform(0.3, 1.2) * rng.choice([-1, 1])
        goal = start + rng.uniform(-0.4, 0.4, 6) * np.where(revolute(model), 1.0, 0.3)
        goal[WRIST[name]] = math.copysign(max(abs(goal[WRIST[name]]), 0.2), start[WRIST[name]])
        if name == "ur5":
            goal[2] = math.copysign(max(abs(goal[2]), 0.2), start[2])  # the elbow not through straight
        else:
            goal[1] = math.copysign(max(abs(goal[1]), 0.2), start[1])  # the boom not through vertical
        path = start + np.linspace(0, 1, 300)[:, None] * (goal - start)
        rots, positions = KINS[name].tool_poses(path)
        np.testing.assert_allclose(IKS[name].solve_path(rots, positions, start), path, atol=1e-8)


@pytest.mark.parametrize("name", ["ur5", "stanford_arm"])
def test_solve_path_along_tool_lines_is_continuous(name):
    """Straight tool lines (orientation held) of 20 cm from random configurations: every sample
    reaches its pose inside the limits, and no joint steps more than a smooth path's would."""
    model, kin, ik = ARMS[name], KINS[name], IKS[name]
    rng = np.random.default_rng(12)
    lines = 0
    while lines < 20:
        start = rng.uniform(0.8 * model.qmin + 0.2 * model.qmax, 0.2 * model.qmin + 0.8 * model.qmax)
        rot, pos = kin.tool_pose(start)
        direction = rng.normal(size=3)
        goal = pos + 0.2 * direction / np.linalg.norm(direction)
        positions = pos + (goal - pos) * np.linspace(0, 1, 401)[:, None]
        rots = np.broadcast_to(rot, (401, 3, 3)).copy()
        expected, failed = sequential(name, rots, positions, start)
        if failed is not None:
            continue  # the line leaves the arm's reach
        steps = np.abs(np.diff(expected, axis=0)).max(axis=1)
        if steps.max() > 0.1:
            continue  # the line passes near a singularity
        lines += 1
        solved = ik.solve_path(rots, positions, start)
        np.testing.assert_allclose(solved, expected, rtol=0, atol=1e-10)
        for q, p in zip(solved[::40], positions[::40]):
            assert pose_error(kin, q, rot, p) < POSE_TOL
        assert np.all(model.within_limits(solved))


@pytest.mark.parametrize("name", ["ur5", "stanford_arm"])
def test_solve_path_names_the_first_sample_out_of_reach(name):
    model, kin, ik = ARMS[name], KINS[name], IKS[name]
    rot, pos = kin.tool_pose(model.home)
    far = pos + 2.0 * np.array([pos[0], pos[1], 0.0]) / np.hypot(pos[0], pos[1])
    positions = pos + (far - pos) * np.linspace(0, 1, 300)[:, None]
    rots = np.broadcast_to(rot, (300, 3, 3)).copy()
    _, first = sequential(name, rots, positions, model.home)
    assert first is not None
    with pytest.raises(IKError) as caught:
        ik.solve_path(rots, positions, model.home)
    assert caught.value.index == first
