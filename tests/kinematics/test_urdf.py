"""Arms from URDF files: a small RRP arm written to tmp_path, loaded with load_urdf."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from almove.errors import ModelError
from almove.kinematics.catalog import JointType
from almove.kinematics.ik import InverseKinematics
from almove.kinematics.model import Kinematics, TaskSpace
from almove.kinematics.urdf import DEFAULT_ACCELERATION, load_urdf

# j1: revolute about z, 0.5 m above the base; j2: revolute about y, 0.1 m above j1;
# j3: prismatic along x, 0.3 m out from j2; the tip 0.05 m past j3 and 0.02 m below it.
J1_Z, J2_Z, J3_X = 0.5, 0.1, 0.3
TIP = np.array([0.05, 0.0, -0.02])
QMIN = np.array([-2.0, -1.5, 0.1])
QMAX = np.array([2.5, 1.0, 0.4])
VMAX = np.array([1.5, 2.0, 0.5])


def arm_urdf(j1="revolute", j2="revolute", j3="prismatic", j2_axis="0 1 0", j3_axis="1 0 0",
             limits=True) -> str:
    def limit(i):
        if not limits:
            return ""
        return (f'<limit lower="{QMIN[i]}" upper="{QMAX[i]}" velocity="{VMAX[i]}" effort="10"/>')

    return f"""<?xml version="1.0"?>
<robot name="arm3">
  <link name="base"/>
  <link name="upper"/>
  <link name="fore"/>
  <link name="slider"/>
  <link name="tip"/>
  <joint name="j1" type="{j1}">
    <parent link="base"/><child link="upper"/>
    <origin xyz="0 0 {J1_Z}" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    {limit(0)}
  </joint>
  <joint name="j2" type="{j2}">
    <parent link="upper"/><child link="fore"/>
    <origin xyz="0 0 {J2_Z}" rpy="0 0 0"/>
    <axis xyz="{j2_axis}"/>
    {limit(1)}
  </joint>
  <joint name="j3" type="{j3}">
    <parent link="fore"/><child link="slider"/>
    <origin xyz="{J3_X} 0 0" rpy="0 0 0"/>
    <axis xyz="{j3_axis}"/>
    {limit(2)}
  </joint>
  <joint name="tip_joint" type="fixed">
    <parent link="slider"/><child link="tip"/>
    <origin xyz="{TIP[0]} {TIP[1]} {TIP[2]}" rpy="0 0 0"/>
  </joint>
</robot>
"""


@pytest.fixture
def urdf_path(tmp_path):
    path = tmp_path / "arm3.urdf"
    path.write_text(arm_urdf())
    return path


def _rot(axis, angle) -> np.ndarray:
    """Rodrigues' formula, 4x4."""
    axis = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    t = np.eye(4)
    t[:3, :3] = np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k
    return t


def _trans(v) -> np.ndarray:
    t = np.eye(4)
    t[:3, 3] = v
    return t


def hand_fk(q, j2_axis=(0, 1, 0), j3_axis=(1, 0, 0), upto="tip") -> np.ndarray:
    j3_axis = np.asarray(j3_axis, dtype=float) / np.linalg.norm(j3_axis)
    t = _trans([0, 0, J1_Z]) @ _rot([0, 0, 1], q[0]) @ _trans([0, 0, J2_Z]) @ _rot(j2_axis, q[1])
    if upto == "fore":
        return t
    t = t @ _trans([J3_X, 0, 0]) @ _trans(q[2] * j3_axis)
    if upto == "slider":
        return t
    return t @ _trans(TIP)


def random_configs(model, n, seed):
    return np.random.default_rng(seed).uniform(model.qmin, model.qmax, size=(n, model.dof))


def test_joint_types_limits_and_defaults(urdf_path):
    model = load_urdf(urdf_path, tip="tip")
    assert model.name == "arm3"
    assert model.dof == 3
    assert model.joint_types == (JointType.REVOLUTE, JointType.REVOLUTE, JointType.PRISMATIC)
    assert model.joint_names == ("j1", "j2", "j3")
    np.testing.assert_allclose(model.qmin, QMIN)
    np.testing.assert_allclose(model.qmax, QMAX)
    np.testing.assert_allclose(model.vmax, VMAX)
    np.testing.assert_allclose(model.amax, [DEFAULT_ACCELERATION] * 3)
    assert DEFAULT_ACCELERATION == 10.0
    # home: all zeros moved inside the limits (j3's lower limit is 0.1 m)
    np.testing.assert_allclose(model.home, [0.0, 0.0, 0.1])
    assert model.within_limits(model.home).all()
    assert model.task_space is TaskSpace.POSITION
    assert "tip" in model.description
    assert model.unit_of(2) == "m"


def test_forward_kinematics_against_hand_computation(urdf_path):
    model = load_urdf(urdf_path, tip="tip")
    kin = Kinematics(model)
    for q in np.vstack([random_configs(model, 50, seed=1), model.home[None]]):
        rot, pos = kin.tool_pose(q)
        expected = hand_fk(q)
        np.testing.assert_allclose(rot, expected[:3, :3], atol=1e-12)
        np.testing.assert_allclose(pos, expected[:3, 3], atol=1e-12)


def test_forward_kinematics_at_zero(urdf_path):
    kin = Kinematics(load_urdf(urdf_path, tip="tip"))
    _, pos = kin.tool_pose(np.zeros(3))
    np.testing.assert_allclose(pos, [J3_X + TIP[0], 0.0, J1_Z + J2_Z + TIP[2]], atol=1e-15)
    # j2 about y by +90 deg turns the forearm (x) down to -z
    _, pos = kin.tool_pose(np.array([0.0, math.pi / 2, 0.2]))
    np.testing.assert_allclose(pos, [TIP[2], 0.0, J1_Z + J2_Z - (J3_X + 0.2 + TIP[0])], atol=1e-15)


@pytest.mark.parametrize(("tip", "upto"), [("slider", "slider"), ("fore", "fore"), ("j3", "slider"), ("j2", "fore")])
def test_tip_may_name_any_frame(urdf_path, tip, upto):
    model = load_urdf(urdf_path, tip=tip)
    kin = Kinematics(model)
    for q in random_configs(model, 10, seed=2):
        np.testing.assert_allclose(kin.tool_se3(q).homogeneous, hand_fk(q, upto=upto), atol=1e-12)


def test_default_tip_is_the_last_frame(urdf_path):
    default = Kinematics(load_urdf(urdf_path))
    explicit = Kinematics(load_urdf(urdf_path, tip="tip"))
    for q in random_configs(explicit.model, 5, seed=3):
        np.testing.assert_allclose(default.tool_se3(q).homogeneous, explicit.tool_se3(q).homogeneous,
                                   atol=1e-15)


def test_unaligned_axes(tmp_path):
    j2_axis, j3_axis = (0.0, 0.6, 0.8), (0.6, 0.0, -0.8)
    path = tmp_path / "skew.urdf"
    path.write_text(arm_urdf(j2_axis="0 0.6 0.8", j3_axis="0.6 0 -0.8"))
    model = load_urdf(path, tip="tip")
    assert model.joint_types == (JointType.REVOLUTE, JointType.REVOLUTE, JointType.PRISMATIC)
    kin = Kinematics(model)
    for q in random_configs(model, 20, seed=4):
        expected = hand_fk(q, j2_axis=j2_axis, j3_axis=j3_axis)
        np.testing.assert_allclose(kin.tool_se3(q).homogeneous, expected, atol=1e-12)


def test_jacobian_against_finite_differences(urdf_path):
    model = load_urdf(urdf_path, tip="tip")
    kin = Kinematics(model)
    h = 1e-6
    for q in random_configs(model, 10, seed=5):
        # keep the central difference inside j3's range
        q[2] = np.clip(q[2], QMIN[2] + 2 * h, QMAX[2] - 2 * h)
        jac = kin.jacobian(q)
        assert jac.shape == (6, 3)
        for j in range(3):
            dq = np.zeros(3)
            dq[j] = h
            r_plus, p_plus = kin.tool_pose(q + dq)
            r_minus, p_minus = kin.tool_pose(q - dq)
            np.testing.assert_allclose(jac[:3, j], (p_plus - p_minus) / (2 * h), atol=1e-6)
            np.testing.assert_allclose(jac[3:, j], pin.log3(r_plus @ r_minus.T) / (2 * h), atol=1e-6)
        # the prismatic joint moves the tool along the rotated x axis, without turning it
        axis = hand_fk(q, upto="slider")[:3, 0]
        np.testing.assert_allclose(jac[:, 2], np.r_[axis, 0, 0, 0], atol=1e-12)


def test_ik_round_trip(urdf_path):
    model = load_urdf(urdf_path, tip="tip")
    kin = Kinematics(model)
    ik = InverseKinematics(kin)
    rng = np.random.default_rng(6)
    for q in random_configs(model, 15, seed=6):
        rot, pos = kin.tool_pose(q)
        near = np.clip(q + rng.normal(0, 0.05, 3), model.qmin, model.qmax)
        solution = ik.solve(rot, pos, near)
        assert model.within_limits(solution).all()
        assert np.linalg.norm(kin.tool_pose(solution)[1] - pos) < 1e-9


# --- errors -----------------------------------------------------------------------------------


def test_missing_file(tmp_path):
    missing = tmp_path / "nowhere" / "robot.urdf"
    with pytest.raises(ModelError) as info:
        load_urdf(missing, tip="tip")
    assert str(missing) in str(info.value)
    assert info.value.hint
    assert info.value.exit_code == 65


def test_directory_is_not_a_file(tmp_path):
    with pytest.raises(ModelError, match="no URDF file"):
        load_urdf(tmp_path)


def test_unknown_tip_frame_lists_the_frames(urdf_path):
    with pytest.raises(ModelError) as info:
        load_urdf(urdf_path, tip="tool0")
    error = info.value
    assert "tool0" in str(error)
    assert error.hint is not None and error.hint.startswith("frames: ")
    listed = error.hint.removeprefix("frames: ").split(", ")
    for frame in ("base", "upper", "fore", "slider", "tip", "j1", "j2", "j3", "tip_joint"):
        assert frame in listed
    assert "universe" not in listed


@pytest.mark.parametrize("which", ["j1", "j3"])
def test_continuous_joint_is_rejected(tmp_path, which):
    path = tmp_path / "cont.urdf"
    path.write_text(arm_urdf(**{which: "continuous"}, j3_axis="0 0 1" if which == "j3" else "1 0 0"))
    with pytest.raises(ModelError) as info:
        load_urdf(path, tip="tip")
    assert f"'{which}'" in str(info.value)
    assert "continuous" in str(info.value)
    assert info.value.hint


def test_continuous_joint_about_an_unaligned_axis_is_rejected(tmp_path):
    path = tmp_path / "cont.urdf"
    path.write_text(arm_urdf(j2="continuous", j2_axis="0 0.6 0.8"))
    with pytest.raises(ModelError, match="continuous"):
        load_urdf(path, tip="tip")


@pytest.mark.parametrize("text", ["hello, this is not URDF\n",
                                  "<?xml version='1.0'?><html><body/></html>\n",
                                  ""])
def test_not_a_urdf_file(tmp_path, text):
    path = tmp_path / "junk.urdf"
    path.write_text(text)
    with pytest.raises(ModelError) as info:
        load_urdf(path, tip="tip")
    assert "not a URDF file" in str(info.value)
    assert str(path) in str(info.value)


def test_no_movable_joints(tmp_path):
    path = tmp_path / "rigid.urdf"
    path.write_text("""<?xml version="1.0"?>
<robot name="rigid">
  <link name="base"/><link name="tip"/>
  <joint name="j" type="fixed"><parent link="base"/><child link="tip"/></joint>
</robot>
""")
    with pytest.raises(ModelError, match="no movable joints"):
        load_urdf(path, tip="tip")


def test_floating_joint_is_rejected(tmp_path):
    path = tmp_path / "float.urdf"
    path.write_text(arm_urdf(j1="floating"))
    with pytest.raises(ModelError):
        load_urdf(path, tip="tip")
