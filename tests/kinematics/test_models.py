"""Forward kinematics of every built-in model against an independent DH computation, and the
four industrial arms against Robotics Toolbox for Python."""

from __future__ import annotations

import math
import zlib

import numpy as np
import pytest

from almove.kinematics.builtin import BUILTIN_MODELS, build_model
from almove.kinematics.catalog import JointType
from almove.kinematics.model import Kinematics, TaskSpace

PI = math.pi
DEG = PI / 180.0
N_CONFIGS = 100
FK_TOL = 1e-12


# --- an independent DH implementation: elementary 4x4 transforms composed ------------------


def rx(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])


def rz(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def tx(x: float) -> np.ndarray:
    t = np.eye(4)
    t[0, 3] = x
    return t


def tz(z: float) -> np.ndarray:
    t = np.eye(4)
    t[2, 3] = z
    return t


# Rows: (kind, d, a, alpha, theta); the joint variable adds to theta (R) or to d (P).
PUMA560 = [("R", 0.67183, 0.0, PI / 2, 0.0),
           ("R", 0.0, 0.4318, 0.0, 0.0),
           ("R", 0.15005, 0.0203, -PI / 2, 0.0),
           ("R", 0.4318, 0.0, PI / 2, 0.0),
           ("R", 0.0, 0.0, -PI / 2, 0.0),
           ("R", 0.0, 0.0, 0.0, 0.0)]
UR5 = [("R", 0.089459, 0.0, PI / 2, 0.0),
       ("R", 0.0, -0.425, 0.0, 0.0),
       ("R", 0.0, -0.39225, 0.0, 0.0),
       ("R", 0.10915, 0.0, PI / 2, 0.0),
       ("R", 0.09465, 0.0, -PI / 2, 0.0),
       ("R", 0.0823, 0.0, 0.0, 0.0)]
STANFORD = [("R", 0.412, 0.0, -PI / 2, 0.0),
            ("R", 0.154, 0.0, PI / 2, 0.0),
            ("P", 0.0, 0.0203, 0.0, -PI / 2),
            ("R", 0.0, 0.0, -PI / 2, 0.0),
            ("R", 0.0, 0.0, PI / 2, 0.0),
            ("R", 0.0, 0.0, 0.0, 0.0)]
# Modified DH: (kind, d, a_{i-1}, alpha_{i-1}, theta)
PANDA = [("R", 0.333, 0.0, 0.0, 0.0),
         ("R", 0.0, 0.0, -PI / 2, 0.0),
         ("R", 0.316, 0.0, PI / 2, 0.0),
         ("R", 0.0, 0.0825, PI / 2, 0.0),
         ("R", 0.384, -0.0825, -PI / 2, 0.0),
         ("R", 0.0, 0.0, PI / 2, 0.0),
         ("R", 0.107, 0.088, PI / 2, 0.0)]
PANDA_TOOL = rz(-PI / 4) @ tz(0.103)


def standard_dh(table, q) -> np.ndarray:
    t = np.eye(4)
    for (kind, d, a, alpha, theta), qi in zip(table, q, strict=True):
        if kind == "R":
            theta = theta + qi
        else:
            d = d + qi
        t = t @ rz(theta) @ tz(d) @ tx(a) @ rx(alpha)
    return t


def modified_dh(table, q) -> np.ndarray:
    t = np.eye(4)
    for (kind, d, a, alpha, theta), qi in zip(table, q, strict=True):
        if kind == "R":
            theta = theta + qi
        else:
            d = d + qi
        t = t @ rx(alpha) @ tx(a) @ rz(theta) @ tz(d)
    return t


def reference_fk(name: str, params: dict[str, float], q) -> np.ndarray:
    """The tool pose of model ``name`` at ``q`` by the test's own DH computation."""
    if name == "onelink":
        return standard_dh([("R", 0.0, params.get("l1", 1.0), 0.0, 0.0)], q)
    if name == "oneslide":
        return tx(q[0])
    if name == "planar2r":
        return standard_dh([("R", 0.0, params.get("l1", 1.0), 0.0, 0.0),
                            ("R", 0.0, params.get("l2", 1.0), 0.0, 0.0)], q)
    if name == "puma560":
        return standard_dh(PUMA560, q)
    if name == "ur5":
        return standard_dh(UR5, q)
    if name == "stanford_arm":
        return standard_dh(STANFORD, q)
    if name == "panda":
        return modified_dh(PANDA, q) @ PANDA_TOOL
    raise AssertionError(f"no reference for {name}")


CASES = [(name, {}) for name in BUILTIN_MODELS] + [
    ("onelink", {"l1": 0.35}),
    ("planar2r", {"l1": 0.7, "l2": 0.4}),
]
CASE_IDS = [name + "".join(f"-{k}={v}" for k, v in p.items()) for name, p in CASES]


def random_configs(model, n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return rng.uniform(model.qmin, model.qmax, size=(n, model.dof))


def test_every_builtin_is_covered():
    assert set(BUILTIN_MODELS) == {"onelink", "oneslide", "planar2r", "puma560", "ur5",
                                   "stanford_arm", "panda"}


def test_every_model_of_the_catalog_has_a_builder_and_the_catalog_joint_types():
    """The checker knows a model from the catalog alone: it must say what the built model is."""
    from almove.kinematics.builtin import BUILDERS

    assert BUILDERS.keys() == BUILTIN_MODELS.keys()
    for name, definition in BUILTIN_MODELS.items():
        assert build_model(name).joint_types == definition.joint_types


@pytest.mark.parametrize(("name", "params"), CASES, ids=CASE_IDS)
def test_forward_kinematics_matches_own_dh(name, params):
    model = build_model(name, params)
    kin = Kinematics(model)
    worst = 0.0
    qs = random_configs(model, N_CONFIGS, seed=zlib.crc32(name.encode()))
    # a few configurations outside the limits too: the kinematics do not depend on them
    qs = np.vstack([qs, 2.0 * qs[:5], np.zeros((1, model.dof))])
    for q in qs:
        rot, pos = kin.tool_pose(q)
        expected = reference_fk(name, params, q)
        worst = max(worst, np.abs(rot - expected[:3, :3]).max(), np.abs(pos - expected[:3, 3]).max())
        se3 = kin.tool_se3(q)
        np.testing.assert_allclose(se3.homogeneous, expected, rtol=0, atol=FK_TOL)
    assert worst < FK_TOL, f"{name}: largest FK deviation {worst:.3g}"


@pytest.mark.parametrize(("name", "params"), CASES, ids=CASE_IDS)
def test_model_definition_agrees_with_built_model(name, params):
    definition = BUILTIN_MODELS[name]
    model = build_model(name, params)
    assert model.name == name
    assert model.joint_types == definition.joint_types
    assert model.dof == definition.dof == model.pin_model.nq == model.pin_model.nv
    assert len(model.qmin) == len(model.qmax) == len(model.vmax) == len(model.amax) == model.dof
    assert np.all(model.qmin < model.qmax)
    assert np.all(model.vmax > 0) and np.all(model.amax > 0)
    assert model.tool_frame == model.pin_model.getFrameId("tool")
    expected_space = (TaskSpace.PLANAR if name in ("onelink", "planar2r") else
                      TaskSpace.POSE if model.dof >= 6 else TaskSpace.POSITION)
    assert model.task_space is expected_space


@pytest.mark.parametrize("name", list(BUILTIN_MODELS))
def test_home_pose_inside_limits(name):
    model = build_model(name)
    assert model.home.shape == (model.dof,)
    assert np.all(model.home >= model.qmin) and np.all(model.home <= model.qmax), name
    assert model.within_limits(model.home).all()


def test_documented_home_poses():
    np.testing.assert_allclose(build_model("puma560").home, np.array([0, 45, -180, 0, 45, 0]) * DEG)
    np.testing.assert_allclose(build_model("ur5").home, np.array([0, -90, 90, -90, -90, 0]) * DEG)
    np.testing.assert_allclose(build_model("stanford_arm").home, [0, 30 * DEG, 0.6, 0, 45 * DEG, 0])
    np.testing.assert_allclose(build_model("planar2r").home, [0, PI / 2])
    assert build_model("onelink").home.tolist() == [0.0]
    assert build_model("oneslide").home.tolist() == [0.0]


@pytest.mark.parametrize("name", list(BUILTIN_MODELS))
def test_batch_versions_agree_with_single(name):
    model = build_model(name)
    kin = Kinematics(model)
    qs = random_configs(model, 10, seed=7)
    rots, positions = kin.tool_poses(qs)
    np.testing.assert_array_equal(kin.tool_positions(qs), positions)
    assert rots.shape == (10, 3, 3) and positions.shape == (10, 3)
    for q, r, p in zip(qs, rots, positions):
        r1, p1 = kin.tool_pose(q)
        np.testing.assert_allclose(r, r1, atol=1e-15)
        np.testing.assert_allclose(p, p1, atol=1e-15)
        origins = kin.joint_origins(q)
        assert origins.shape == (model.dof + 1, 3)
        np.testing.assert_allclose(origins[-1], p1, atol=1e-15)


def test_within_limits_per_joint():
    model = build_model("stanford_arm")
    q = model.home.copy()
    assert model.within_limits(q).all()
    q[2] = 0.2  # below 12 inches
    q[4] = 91 * DEG
    assert model.within_limits(q).tolist() == [True, True, False, True, False, True]
    edge = model.qmax + 1e-12  # within the relative slack
    assert model.within_limits(edge).all()
    assert model.unit_of(2) == "m" and model.unit_of(0) == "rad"


# --- the textbook models ---------------------------------------------------------------------


@pytest.mark.parametrize("params", [{}, {"l1": 0.5, "l2": 0.3}, {"l1": 0.2, "l2": 1.7}])
def test_planar2r_link_lengths(params):
    model = build_model("planar2r", params)
    l1, l2 = params.get("l1", 1.0), params.get("l2", 1.0)
    kin = Kinematics(model)
    rot, pos = kin.tool_pose(np.zeros(2))
    np.testing.assert_allclose(pos, [l1 + l2, 0.0, 0.0], atol=1e-15)
    np.testing.assert_allclose(rot, np.eye(3), atol=1e-15)
    np.testing.assert_allclose(kin.tool_pose(model.home)[1], [l1, l2, 0.0], atol=1e-15)
    np.testing.assert_allclose(model.home, [0.0, PI / 2])
    # elbow straight: the tool on the circle of radius l1 + l2; folded: on radius |l1 - l2|
    for q1 in np.linspace(-PI, PI, 7):
        p = kin.tool_pose(np.array([q1, 0.0]))[1]
        assert math.isclose(np.linalg.norm(p), l1 + l2, abs_tol=1e-14)
        p = kin.tool_pose(np.array([q1, PI]))[1]
        assert math.isclose(np.linalg.norm(p), abs(l1 - l2), abs_tol=1e-14)
        assert p[2] == 0.0


def test_oneslide_moves_along_x():
    model = build_model("oneslide")
    kin = Kinematics(model)
    assert model.joint_types == (JointType.PRISMATIC,)
    np.testing.assert_array_equal([model.qmin[0], model.qmax[0]], [-1.0, 1.0])
    for x in np.linspace(-1.0, 1.0, 9):
        rot, pos = kin.tool_pose(np.array([x]))
        np.testing.assert_allclose(pos, [x, 0.0, 0.0], atol=1e-15)
        np.testing.assert_allclose(rot, np.eye(3), atol=1e-15)


@pytest.mark.parametrize("l1", [1.0, 0.35, 2.5])
def test_onelink_tool_on_circle(l1):
    model = build_model("onelink", {"l1": l1} if l1 != 1.0 else None)
    kin = Kinematics(model)
    assert model.joint_types == (JointType.REVOLUTE,)
    np.testing.assert_allclose([model.qmin[0], model.qmax[0]], [-PI, PI])
    for q in np.linspace(-PI, PI, 13):
        rot, pos = kin.tool_pose(np.array([q]))
        np.testing.assert_allclose(pos, [l1 * math.cos(q), l1 * math.sin(q), 0.0], atol=1e-14)
        assert math.isclose(np.linalg.norm(pos), l1, rel_tol=1e-14)
        np.testing.assert_allclose(rot, rz(q)[:3, :3], atol=1e-15)


# --- Robotics Toolbox for Python -----------------------------------------------------------

RTB_MODELS = [("puma560", "Puma560"), ("ur5", "UR5"), ("stanford_arm", "Stanford"), ("panda", "Panda")]


@pytest.fixture(scope="module")
def rtb():
    return pytest.importorskip("roboticstoolbox")


@pytest.mark.parametrize(("name", "cls"), RTB_MODELS)
def test_forward_kinematics_matches_robotics_toolbox(rtb, name, cls):
    robot = getattr(rtb.models.DH, cls)()
    model = build_model(name)
    kin = Kinematics(model)
    qs = random_configs(model, N_CONFIGS, seed=11)
    qs = np.vstack([qs, model.home[None]])
    worst = 0.0
    for q in qs:
        expected = robot.fkine(q).A  # includes the toolbox's base and tool (the Panda's)
        rot, pos = kin.tool_pose(q)
        worst = max(worst, np.abs(rot - expected[:3, :3]).max(), np.abs(pos - expected[:3, 3]).max())
    assert worst < FK_TOL, f"{name}: largest deviation from RTB {cls} {worst:.3g}"


@pytest.mark.parametrize(("name", "cls"), RTB_MODELS)
def test_joint_limits_match_robotics_toolbox(rtb, name, cls):
    robot = getattr(rtb.models.DH, cls)()
    model = build_model(name)
    qlim = np.asarray(robot.qlim, dtype=float)
    if name == "ur5":  # the real arm's joints turn +-360 degrees; the toolbox's default is +-180
        np.testing.assert_allclose(qlim, [[-PI] * 6, [PI] * 6])
        qlim = 2 * qlim
    assert qlim.shape == (2, model.dof)
    np.testing.assert_allclose(model.qmin, qlim[0], rtol=0, atol=1e-12)
    np.testing.assert_allclose(model.qmax, qlim[1], rtol=0, atol=1e-12)
    # the Pinocchio model carries the same limits
    np.testing.assert_allclose(model.pin_model.lowerPositionLimit, qlim[0], rtol=0, atol=1e-12)
    np.testing.assert_allclose(model.pin_model.upperPositionLimit, qlim[1], rtol=0, atol=1e-12)
    kinds = tuple(JointType.PRISMATIC if link.isprismatic else JointType.REVOLUTE for link in robot.links)
    assert model.joint_types == kinds


def test_home_poses_match_robotics_toolbox(rtb):
    # puma560's home is RTB's nominal pose qn, the Panda's is RTB's qr.
    puma = rtb.models.DH.Puma560()
    np.testing.assert_allclose(build_model("puma560").home, puma.qn, atol=1e-12)
    panda = rtb.models.DH.Panda()
    np.testing.assert_allclose(build_model("panda").home, panda.qr, atol=1e-12)


@pytest.mark.parametrize("name", ["puma560", "stanford_arm", "ur5", "panda", "planar2r", "oneslide"])
def test_drift_is_pinocchios_classical_acceleration_at_zero_joint_acceleration(name):
    """J'(q, qd) qd by the chain formula against Pinocchio's frame classical acceleration."""
    import pinocchio as pin
    from almove.kinematics.builtin import build_model

    kin = Kinematics(build_model(name))
    rng = np.random.default_rng(7)
    qs, qds = rng.uniform(-1.5, 1.5, (8, kin.model.dof)), rng.uniform(-2, 2, (8, kin.model.dof))
    pm, data = kin.model.pin_model, kin.model.pin_model.createData()
    for q, qd, drift in zip(qs, qds, kin.drifts(qs, qds)):
        pin.forwardKinematics(pm, data, q, qd, np.zeros(pm.nv))
        pin.updateFramePlacements(pm, data)
        expected = pin.getFrameClassicalAcceleration(pm, data, kin.model.tool_frame,
                                                     pin.ReferenceFrame.LOCAL_WORLD_ALIGNED).vector
        assert np.allclose(drift, expected, atol=1e-12)
