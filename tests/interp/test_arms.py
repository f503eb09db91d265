"""Arm declarations through the public API: almove.Session(...).run(source).

`arm NAME = MODEL[(PARAM = value, ...)] [at FRAME] [from JOINTS];` (docs/robots.md, "Declaring arms"): the
tool frames of the built-in models (checked against Robotics Toolbox's DH models and against
hand trigonometry for the planar ones), URDF arms, the default arm barm and --robot, and the
errors a declaration can raise.
"""

from __future__ import annotations

import math
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import almove
from almove.errors import (AlmoveError, ClauseError, DimensionError, ExecutionError,
                           JointLimitError, ModelError, NameResolutionError, StaticError,
                           TypeMismatchError)

DEG = math.pi / 180
MODELS = ("onelink", "oneslide", "planar2r", "puma560", "ur5", "stanford_arm", "panda")

TWO_LINK_URDF = """<?xml version="1.0"?>
<robot name="two_link">
  <link name="base_link"/><link name="link1"/><link name="link2"/><link name="tool0"/>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/><child link="link1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.0" upper="2.0" velocity="1.5" effort="10"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="link1"/><child link="link2"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" velocity="2.0" effort="10"/>
  </joint>
  <joint name="tool_joint" type="fixed">
    <parent link="link2"/><child link="tool0"/><origin xyz="0.3 0 0" rpy="0 0 0"/>
  </joint>
</robot>
"""

SLIDE_URDF = """<robot name="slide"><link name="base"/><link name="carriage"/>
  <joint name="rail" type="prismatic"><parent link="base"/><child link="carriage"/>
    <origin xyz="0 0 0.2"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.5" velocity="0.3" effort="1"/></joint></robot>
"""


def lines(text: str) -> list[str]:
    return text.splitlines()


def numbers(text: str) -> list[float]:
    return [float(v) for v in re.findall(r"-?\d+(?:\.\d+)?(?:e[-+]?\d+)?", text)]


def matrix_of(printed: str) -> np.ndarray:
    """The 4x4 transform of a printed frame: `frame(rot([ax], ANGLE rad), [x, y, z] m)`."""
    m = re.fullmatch(r"frame\((?:rot\(\[([^\]]*)\], (\S+) rad\)|nilrot), \[([^\]]*)\] m\)", printed.strip())
    assert m, printed
    T = np.eye(4)
    if m.group(1) is not None:
        axis = np.array([float(v) for v in m.group(1).split(",")])
        angle = float(m.group(2))
        K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
        T[:3, :3] = np.eye(3) + math.sin(angle) * K + (1 - math.cos(angle)) * K @ K  # Rodrigues
    T[:3, 3] = [float(v) for v in m.group(3).split(",")]
    return T


def planar_tool(l1: float, l2: float, q1: float, q2: float) -> tuple[float, float, float]:
    """x, y and heading of a two-link planar arm's tool in its base."""
    return (l1 * math.cos(q1) + l2 * math.cos(q1 + q2), l1 * math.sin(q1) + l2 * math.sin(q1 + q2),
            q1 + q2)


def run_error(source: str, **kwargs) -> AlmoveError:
    with pytest.raises(AlmoveError) as info:
        almove.Session(**kwargs).run(source, filename="test.al")
    return info.value


# --- the default arm barm ------------------------------------------------------------------


def test_default_arm_is_puma560_at_its_home_pose(run):
    out = run("print(pos(barm)); print(barm); print(joints(barm));")
    assert lines(out) == [
        "[0.596303149, -0.15005, 0.657475732] m",
        "frame(rot([0, 1, 0], 1.57079633 rad), [0.596303149, -0.15005, 0.657475732] m)",
        "joints(0 rad, 0.785398163 rad, -3.14159265 rad, 0 rad, 0.785398163 rad, 0 rad)",
    ]


def test_arm_is_another_name_for_barm_and_bhand_its_hand(run):
    out = run("print(arm = barm, joints(arm) = joints(barm)); print(bhand, hand(barm), hand(arm));")
    assert lines(out) == ["true true", "hand(barm) 0 m hand(barm) 0 m hand(barm) 0 m"]


def test_reading_an_arm_gives_a_frame_value(run):
    out = run("frame f; f <- barm; print(f = barm, orient(f), zhat wrt barm);")
    assert out == "true rot([0, 1, 0], 1.57079633 rad) [1, 0, 0]\n"


def test_declaring_barm_replaces_the_default_arm(run):
    out = run("arm barm = ur5 from joints(10*deg, -80*deg, 70*deg, -100*deg, -90*deg, 20*deg);"
              "print(pos(barm)); print(joints(arm)); print(bhand);")
    assert lines(out) == [
        "[-0.549459099, -0.207718279, 0.531151297] m",
        "joints(0.174532925 rad, -1.3962634 rad, 1.22173048 rad, -1.74532925 rad, "
        "-1.57079633 rad, 0.34906585 rad)",
        "hand(barm) 0 m",
    ]


def test_barm_declared_in_a_block_ends_with_the_block(run):
    out = run("begin arm barm = onelink from joints(90*deg); print(barm, bhand); end; print(pos(barm));")
    assert lines(out) == ["frame(rot([0, 0, 1], 1.57079633 rad), [0, 1, 0] m) hand(barm) 0 m",
                          "[0.596303149, -0.15005, 0.657475732] m"]


def test_session_robot_sets_the_model_of_barm(run):
    assert run("print(barm);", robot="ur5") == \
        "frame(rot([0.707106781, 0.707106781, 0], 3.14159265 rad), [-0.4869, -0.10915, 0.432159] m)\n"
    assert run("print(barm, joints(barm));", robot="planar2r") == \
        "frame(rot([0, 0, 1], 1.57079633 rad), [1, 1, 0] m) joints(0 rad, 1.57079633 rad)\n"
    assert run("print(joints(barm));", robot="oneslide") == "joints(0 m)\n"


@pytest.mark.parametrize("robot, count", [("onelink", 1), ("oneslide", 1), ("planar2r", 2),
                                          ("puma560", 6), ("ur5", 6), ("stanford_arm", 6),
                                          ("panda", 7)])
def test_every_model_can_be_barm(run, robot, count):
    out = run("print(joints(barm));", robot=robot)
    assert out.count(" rad") + out.count(" m") == count


def test_session_with_an_unknown_robot_raises_value_error():
    with pytest.raises(ValueError, match=r"there is no model 'nosuch'; the built-in models are "
                                         r"onelink, oneslide, planar2r, puma560, ur5, stanford_arm, panda"):
        almove.Session(robot="nosuch")


# --- the built-in models against Robotics Toolbox --------------------------------------------


RTB_CASES = [
    ("puma560", "Puma560", None),
    ("puma560", "Puma560", [20, 30, -60, 40, 50, 60]),
    ("ur5", "UR5", None),
    ("ur5", "UR5", [10, -80, 70, -100, -90, 20]),
    ("stanford_arm", "Stanford", None),
    ("stanford_arm", "Stanford", [10, 20, "0.5", 30, 40, 50]),
    ("stanford_arm", "Stanford", [-30, 60, "1.2", -45, -80, 120]),
    ("panda", "Panda", None),
    ("panda", "Panda", [20, -30, 15, -120, 10, 100, 30]),
]
HOMES = {"puma560": np.array([0, 45, -180, 0, 45, 0]) * DEG,
         "ur5": np.array([0, -90, 90, -90, -90, 0]) * DEG,
         "stanford_arm": np.array([0, 30 * DEG, 0.6, 0, 45 * DEG, 0]),
         "panda": np.array([0, -0.3, 0, -2.2, 0, 2.0, math.pi / 4])}


@pytest.fixture(scope="module")
def rtb_models():
    rtb = pytest.importorskip("roboticstoolbox")
    return rtb.models.DH


@pytest.mark.parametrize("model, rtb_name, q", RTB_CASES,
                         ids=[f"{m}-{'home' if q is None else i}" for i, (m, _, q) in enumerate(RTB_CASES)])
def test_tool_frame_matches_robotics_toolbox(run, rtb_models, model, rtb_name, q):
    if q is None:
        source, qv = f"arm a = {model}; print(a);", HOMES[model]
    else:
        words = [f"{v}*m" if isinstance(v, str) else f"{v}*deg" for v in q]
        source = f"arm a = {model} from joints({', '.join(words)}); print(a);"
        qv = np.array([float(v) if isinstance(v, str) else v * DEG for v in q])
    expected = getattr(rtb_models, rtb_name)().fkine(qv).A
    # 9 significant digits are printed.
    np.testing.assert_allclose(matrix_of(run(source)), expected, atol=1e-8)


# --- declarations of the built-in models -------------------------------------------------------


def test_stanford_arm_prismatic_joint_takes_a_length(run):
    out = run("arm s = stanford_arm from joints(10*deg, 20*deg, 50*cm, 30*deg, 40*deg, 50*deg);"
              "print(joints(s)); print(s);")
    assert lines(out) == [
        "joints(0.174532925 rad, 0.34906585 rad, 0.5 m, 0.523598776 rad, 0.698131701 rad, "
        "0.872664626 rad)",
        "frame(rot([0.516595715, 0.848378733, -0.115682293], 0.921492323 rad), "
        "[0.145195283, 0.161364384, 0.88184631] m)",
    ]


def test_stanford_arm_home_pose(run):
    assert run("arm s = stanford_arm; print(joints(s));") == \
        "joints(0 rad, 0.523598776 rad, 0.6 m, 0 rad, 0.785398163 rad, 0 rad)\n"


def test_planar2r_link_lengths_and_base_frame(run):
    out = run("arm p = planar2r(l1 = 50*cm, l2 = 30*cm) at frame(rot(zhat, 90*deg), vector(1, 2, 0)*m)"
              "    from joints(30*deg, 60*deg);"
              "print(p);")
    x, y, heading = planar_tool(0.5, 0.3, 30 * DEG, 60 * DEG)
    # The base turns the arm's (x, y) by 90 degrees: (-y, x), then moves it to (1, 2).
    expected = np.array([1 - y, 2 + x, 0.0])
    assert np.allclose(numbers(out)[-3:], expected, atol=1e-9)
    assert np.isclose(numbers(out)[3], heading + 90 * DEG)  # about zhat
    assert out == "frame(rot([0, 0, 1], 3.14159265 rad), [0.45, 2.4330127, 0] m)\n"


def test_planar2r_defaults(run):
    assert run("arm p = planar2r; print(p, joints(p));") == \
        "frame(rot([0, 0, 1], 1.57079633 rad), [1, 1, 0] m) joints(0 rad, 1.57079633 rad)\n"


@pytest.mark.parametrize("q1, q2", [(0, 0), (90, 0), (0, 180), (-45, 120), (170, -170)])
def test_planar2r_against_trigonometry(run, q1, q2):
    out = run(f"arm p = planar2r(l1 = 0.7*m, l2 = 0.2*m) from joints({q1}*deg, {q2}*deg); print(pos(p));")
    x, y, _ = planar_tool(0.7, 0.2, q1 * DEG, q2 * DEG)
    assert np.allclose(numbers(out), [x, y, 0.0], atol=1e-9)


def test_onelink_limits_in_degrees_and_seconds(run):
    out = run("arm a = onelink(l1 = 25*cm, vmax = 10*deg/seconds, amax = 20*deg/seconds^2)"
              "    from joints(30*deg);"
              "print(joints(a), a);")
    assert out == ("joints(0.523598776 rad) frame(rot([0, 0, 1], 0.523598776 rad), "
                   "[0.216506351, 0.125, 0] m)\n")


def test_onelink_vmax_is_stored_in_si(run):
    # The value in the message is the declared -10 deg/s in rad/s.
    error = run_error("arm a = onelink(vmax = -10*deg/seconds);")
    assert isinstance(error, JointLimitError)
    assert error.message == "joint 1 of a: vmax must be positive and finite, not -0.174532925 rad/s"
    assert error.value == pytest.approx(-10 * DEG)


def test_amax_must_be_positive(run):
    error = run_error("arm a = onelink(amax = joints(0*deg/seconds^2));")
    assert isinstance(error, JointLimitError)
    assert error.message == "joint 1 of a: amax must be positive and finite, not 0 rad/s^2"


def test_a_start_exactly_at_an_overridden_limit_is_inside(run):
    assert run("arm c = onelink(qmin = -45*deg, qmax = 45*deg) from joints(45*deg); print(pos(c));") == \
        "[0.707106781, 0.707106781, 0] m\n"


def test_oneslide_coffee_robot(run):
    out = run("arm coffee = oneslide at frame(rot(zhat, 90*deg), vector(2, 0.5, 0.9)*m)"
              "    from joints(40*cm);"
              "print(joints(coffee), coffee);")
    assert out == "joints(0.4 m) frame(rot([0, 0, 1], 1.57079633 rad), [2, 0.9, 0.9] m)\n"


def test_hand_of_a_declared_arm(run):
    assert run("arm a = oneslide(hand_max = 5*cm); print(hand(a), bhand);") == \
        "hand(a) 0 m hand(barm) 0 m\n"


def test_joints_of_another_arm_as_a_start(run):
    assert run("arm a = puma560 from joints(barm); print(a = barm);") == "true\n"


def test_units_give_bare_joint_values_their_unit(run):
    out = run("units cm, deg;"
              "arm s = stanford_arm from joints(10, 20, 50, 30, 40, 50);"
              "arm p = planar2r(l1 = 50, l2 = 30) at frame(rot(zhat, 90), vector(100, 0, 0))"
              "    from joints(30, 60);"
              "arm c = oneslide from joints(-12.5);"
              "print(joints(s)); print(p); print(joints(c));")
    assert lines(out) == [
        "joints(0.174532925 rad, 0.34906585 rad, 0.5 m, 0.523598776 rad, 0.698131701 rad, "
        "0.872664626 rad)",
        "frame(rot([0, 0, 1], 3.14159265 rad), [0.45, 0.433012702, 0] m)",
        "joints(-0.125 m)",
    ]


def test_tool_frames_in_frame_algebra(run):
    out = run("arm left = planar2r(l1 = 40*cm, l2 = 30*cm) from joints(0*deg, 90*deg);"
              "arm right = planar2r(l1 = 40*cm, l2 = 30*cm) at frame(rot(zhat, 180*deg), vector(1, 0, 0)*m)"
              "    from joints(0*deg, -90*deg);"
              "print(|pos(left) - pos(right)|);"
              "print(inv(left) * right);"
              "print(left * (vector(5, 0, 0)*cm));"
              "print(pos(left * trans(nilrot, vector(0, 0, 10)*cm)) - pos(left));")
    assert lines(out) == ["0.2 m", "frame(nilrot, [0, -0.2, 0] m)", "[0.4, 0.35, 0] m",
                          "[0, 0, 0.1] m"]


def test_arm_parameters_of_its_own_kind_are_checked(run):
    error = run_error("arm a = onelink(l1 = 2*seconds);")
    assert isinstance(error, DimensionError)
    assert error.message == "the parameter 'l1' is a length (m), but this is a time (s)"
    error = run_error("arm a = onelink(vmax = 2*deg);")
    assert isinstance(error, DimensionError)
    assert error.message == "the parameter 'vmax' is an angular velocity (rad/s), but this is an angle (rad)"


def test_a_parameter_given_twice(run):
    error = run_error("arm a = onelink(vmax = 1*deg/seconds, vmax = 2*deg/seconds);")
    assert isinstance(error, ClauseError)
    assert error.message == "the parameter 'vmax' is given twice"


def test_mixed_joints_need_one_value_per_joint(run):
    error = run_error("arm a = stanford_arm(qmin = 0*deg);")
    assert isinstance(error, TypeMismatchError)
    assert error.message == ("the parameter 'qmin': this arm has revolute and prismatic joints, so "
                             "give one value per joint")


def test_base_must_be_a_frame(run):
    error = run_error("arm a = onelink at trans(nilrot, nilvect);")
    assert isinstance(error, TypeMismatchError)
    assert error.message == "the base ('at') of an arm must be a frame, not a trans"


# --- URDF arms ---------------------------------------------------------------------------------


@pytest.fixture
def urdf_dir(tmp_path: Path) -> Path:
    (tmp_path / "two_link.urdf").write_text(TWO_LINK_URDF)
    (tmp_path / "slide.urdf").write_text(SLIDE_URDF)
    return tmp_path


def run_in(directory: Path, source: str) -> str:
    program = directory / "prog.al"
    program.write_text(source)
    return almove.Session().run(source, filename=str(program)).output


def test_urdf_arm_relative_to_the_program(urdf_dir):
    out = run_in(urdf_dir, 'arm t = urdf("two_link.urdf", tip = "tool0") from joints(30*deg, 60*deg);'
                           'print(joints(t)); print(t);')
    x, y, heading = planar_tool(0.5, 0.3, 30 * DEG, 60 * DEG)
    assert lines(out) == ["joints(0.523598776 rad, 1.04719755 rad)",
                          "frame(rot([0, 0, 1], 1.57079633 rad), [0.433012702, 0.55, 0.1] m)"]
    assert np.allclose(numbers(lines(out)[1])[-3:], [x, y, 0.1], atol=1e-9)


def test_urdf_tip_and_default_tip(urdf_dir):
    out = run_in(urdf_dir, 'arm e = urdf("two_link.urdf", tip = "link2") from joints(30*deg, 60*deg);'
                           'arm h = urdf("two_link.urdf");'
                           'print(pos(e)); print(joints(h), h);')
    assert lines(out) == ["[0.433012702, 0.25, 0.1] m", "joints(0 rad, 0 rad) frame(nilrot, [0.8, 0, 0.1] m)"]


def test_urdf_limits_come_from_the_file(urdf_dir):
    with pytest.raises(JointLimitError) as info:
        run_in(urdf_dir, 'arm t = urdf("two_link.urdf") from joints(30*deg, 150*deg);')
    assert info.value.message == ("the start configuration: joint 2 of t is 2.61799388 rad, above its "
                                  "upper limit 2.5 rad")
    assert (info.value.joint, info.value.bound) == (1, 2.5)


def test_urdf_prismatic_joint(urdf_dir):
    assert run_in(urdf_dir, 'arm s = urdf("slide.urdf") from joints(20*cm); print(s);') == \
        "frame(nilrot, [0, 0.2, 0.2] m)\n"
    with pytest.raises(DimensionError, match=r"takes a length \(m\), not an angle \(rad\)"):
        run_in(urdf_dir, 'arm s = urdf("slide.urdf") from joints(20*deg);')


def test_urdf_unknown_tip_lists_the_frames(urdf_dir):
    with pytest.raises(ModelError) as info:
        run_in(urdf_dir, 'arm t = urdf("two_link.urdf", tip = "hand");')
    assert info.value.message.endswith("has no frame named 'hand'")
    assert "tool0" in info.value.hint and "link1" in info.value.hint


def test_missing_urdf_is_a_static_model_error(run):
    error = run_error('print("not printed"); arm t = urdf("no_such_robot.urdf", tip = "tool0");')
    assert isinstance(error, ModelError)
    assert error.message == "no URDF file at 'no_such_robot.urdf'"
    assert error.hint == "the path is relative to the program's directory"
    assert error.output == ""


def test_urdf_tip_given_twice(urdf_dir):
    with pytest.raises(ClauseError):
        run_in(urdf_dir, 'arm t = urdf("two_link.urdf", tip = "tool0", tip = "link1");')


def test_invalid_urdf_writes_only_the_diagnostic(tmp_path):
    (tmp_path / "bad.urdf").write_text("this is not xml\n")
    (tmp_path / "prog.al").write_text('arm t = urdf("bad.urdf");\n')
    result = subprocess.run([sys.executable, "-m", "almove", "run", "prog.al"], cwd=tmp_path,
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 65
    assert result.stderr.startswith("prog.al:1:14: error: 'bad.urdf' is not a URDF file: it is not XML")
    assert len(result.stderr.splitlines()) == 3  # the diagnostic alone: no complaint of the parser


# --- errors ------------------------------------------------------------------------------------


def test_unknown_model(run):
    error = run_error("arm gripper = pumma560;")
    assert isinstance(error, ModelError) and isinstance(error, StaticError)
    assert error.message == "there is no model 'pumma560'"
    assert (error.span.line, error.span.column) == (1, 15)
    assert error.hint == ("did you mean 'puma560'? the built-in models are onelink, oneslide, planar2r, puma560, ur5, "
                          'stanford_arm, panda, or urdf("file.urdf", tip = "frame")')


def test_unknown_model_suggests_the_nearest(run):
    assert "did you mean 'puma560'?" in run_error("arm gripper = pumma560;").hint


def test_unknown_parameter_suggests_the_nearest(run):
    error = run_error("arm scara = planar2r(l1 = 40*cm, l2 = 30*cm, vmx = 90*deg/seconds);")
    assert isinstance(error, NameResolutionError)
    assert error.message == "planar2r has no parameter 'vmx'"
    assert error.hint == "did you mean 'vmax'?"


def test_unknown_parameter_lists_the_parameters(run):
    error = run_error("arm a = onelink(l2 = 1*m);")
    assert isinstance(error, NameResolutionError)
    assert error.message == "onelink has no parameter 'l2'"
    assert error.hint == "its parameters are qmin, qmax, vmax, amax, hand_max, l1"


def test_prismatic_joint_given_an_angle_is_a_static_dimension_error(run):
    error = run_error('print("not printed");'
                      "arm s = stanford_arm from joints(0*deg, 30*deg, 45*deg, 0*deg, 45*deg, 0*deg);")
    assert isinstance(error, DimensionError)
    assert error.message == "joint 3 (prismatic) in the start of arm 's' takes a length (m), not an angle (rad)"
    assert error.output == ""


def test_revolute_joint_given_a_bare_number_without_units(run):
    error = run_error("arm a = onelink from joints(30);")
    assert isinstance(error, DimensionError)
    assert error.hint == "give it a unit, as `30*deg`, or say which unit bare numbers are in: `units deg;`"


def test_wrong_number_of_joint_values_is_static(run):
    error = run_error('print("not printed"); arm p = puma560 from joints(0*deg, 45*deg, -180*deg);')
    assert isinstance(error, TypeMismatchError)
    assert error.message == "the start of arm 'p' needs 6 joint values (one per joint), not 3"
    assert error.output == ""


def test_wrong_number_of_per_joint_limits(run):
    error = run_error("arm a = onelink(vmax = joints(1*deg/seconds, 2*deg/seconds));")
    assert isinstance(error, TypeMismatchError)
    assert error.message == "the parameter 'vmax' needs 1 joint value (one per joint), not 2"


def test_start_from_another_arm_with_other_joints_is_static(run):
    assert isinstance(run_error("arm a = onelink from joints(barm);"), TypeMismatchError)


def test_start_outside_the_limits_is_a_runtime_error(run):
    error = run_error('print("declaring the arm");'
                      "arm p = puma560 from joints(0*deg, 45*deg, -180*deg, 0*deg, 120*deg, 0*deg);")
    assert isinstance(error, JointLimitError) and isinstance(error, ExecutionError)
    assert error.exit_code == 70
    assert error.message == ("the start configuration: joint 5 of p is 2.0943951 rad, above its upper "
                             "limit 1.74532925 rad")
    assert error.joint == 4  # 0-based; the message counts from 1
    assert error.value == pytest.approx(120 * DEG)
    assert error.bound == pytest.approx(100 * DEG)
    assert error.output == "declaring the arm\n"


def test_start_below_an_overridden_lower_limit(run):
    error = run_error("arm a = onelink(qmin = 31*deg) from joints(30*deg);")
    assert isinstance(error, JointLimitError)
    assert error.message == ("the start configuration: joint 1 of a is 0.523598776 rad, below its lower "
                             "limit 0.541052068 rad")


def test_home_pose_outside_overridden_limits(run):
    error = run_error("arm a = ur5(qmax = 0*deg);")
    assert isinstance(error, JointLimitError)
    assert error.message.startswith("the home pose of ur5 (give the start with `from joints(...)`): "
                                    "joint 3 of a is 1.57079633 rad")


def test_qmin_above_qmax_is_a_runtime_error(run):
    error = run_error('print("declaring the arm"); arm a = onelink(qmin = 60*deg, qmax = 30*deg);')
    assert isinstance(error, JointLimitError)
    assert error.message == "joint 1 of a: qmin (1.04719755 rad) is above qmax (0.523598776 rad)"
    assert (error.joint, error.value, error.bound) == (0, pytest.approx(60 * DEG), pytest.approx(30 * DEG))
    assert error.output == "declaring the arm\n"


def test_assigning_to_an_arm_is_static(run):
    for source in ("arm a = planar2r; a <- station;", "barm <- station;"):
        error = run_error(source)
        assert isinstance(error, TypeMismatchError)
        assert error.message.startswith("cannot assign to the arm ")
        assert error.hint == "arms and hands move by move, open and close statements"


def test_hand_needs_an_arm(run):
    error = run_error("print(hand(station));")
    assert isinstance(error, TypeMismatchError)
    assert error.message == "'station' is not an arm"


def test_an_arm_is_declared_once_per_block(run):
    error = run_error("arm a = onelink; arm a = ur5;")
    assert isinstance(error, NameResolutionError)
    assert error.message == "'a' is already declared in this block (line 1)"


def test_negative_hand_max_is_an_error(run):
    run_error("arm a = onelink(hand_max = -1*cm);")


def test_yhand_belongs_to_yarm(run):
    assert run("arm yarm = ur5; print(yhand);") == "hand(yarm) 0 m\n"


def test_a_part_affixed_to_an_arm_rides_on_its_tool(run):
    out = run("frame f; f <- barm * trans(nilrot, vector(0, 0, 10)*cm); affix f to barm;"
              "print(pos(inv(barm) * f));")
    assert out == "[0, 0, 0.1] m\n"


# --- the command line --------------------------------------------------------------------------


def test_run_with_robot_option_changes_barm(tmp_path):
    program = tmp_path / "file.al"
    program.write_text("print(barm);\nprint(joints(barm));\n")
    result = subprocess.run([sys.executable, "-m", "almove", "run", "--robot", "ur5", str(program)],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    assert lines(result.stdout) == [
        "frame(rot([0.707106781, 0.707106781, 0], 3.14159265 rad), [-0.4869, -0.10915, 0.432159] m)",
        "joints(0 rad, -1.57079633 rad, 1.57079633 rad, -1.57079633 rad, -1.57079633 rad, 0 rad)",
    ]
    default = subprocess.run([sys.executable, "-m", "almove", "run", str(program)],
                             capture_output=True, text=True, timeout=120)
    assert lines(default.stdout)[0] == \
        "frame(rot([0, 1, 0], 1.57079633 rad), [0.596303149, -0.15005, 0.657475732] m)"


def test_run_with_an_unknown_robot_is_a_usage_error(tmp_path):
    program = tmp_path / "file.al"
    program.write_text("print(barm);\n")
    result = subprocess.run([sys.executable, "-m", "almove", "run", "--robot", "nosuch", str(program)],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 2
    assert "invalid choice: 'nosuch'" in result.stderr


@pytest.fixture(scope="module")
def robots_listing() -> str:
    result = subprocess.run([sys.executable, "-m", "almove", "robots"], capture_output=True, text=True,
                            timeout=120)
    assert result.returncode == 0, result.stderr
    return result.stdout


def test_robots_lists_all_seven_models(robots_listing):
    headers = [line.split(":")[0] for line in lines(robots_listing) if line and not line.startswith(" ")]
    assert headers == list(MODELS)


@pytest.mark.parametrize("model, rows", [
    ("onelink", ["q1     revolute  -180 deg  180 deg  114.592 deg/s  286.479 deg/s^2  0 deg"]),
    ("oneslide", ["q1     prismatic  -1 m  1 m   1 m/s  10 m/s^2  0 m"]),
    ("puma560", ["q2     revolute  -45 deg   225 deg  114.592 deg/s  286.479 deg/s^2  45 deg",
                 "q6     revolute  -266 deg  266 deg  171.887 deg/s  572.958 deg/s^2  0 deg"]),
    ("stanford_arm", ["q3     prismatic  0.3048 m  1.27 m   0.5 m/s        2 m/s^2          0.6 m"]),
    ("panda", ["q4     revolute  -176.001 deg  -3.99925 deg  124.618 deg/s  716.197 deg/s^2  -126.051 deg"]),
])
def test_robots_gives_joint_types_and_limits(robots_listing, model, rows):
    block = robots_listing.split(f"{model}:", 1)[1].split("\n\n", 1)[0]
    for row in rows:
        assert f"  {row}" in block.splitlines()


@pytest.mark.parametrize("model, types", [
    ("onelink", ["revolute"]), ("oneslide", ["prismatic"]), ("planar2r", ["revolute"] * 2),
    ("puma560", ["revolute"] * 6), ("ur5", ["revolute"] * 6),
    ("stanford_arm", ["revolute", "revolute", "prismatic", "revolute", "revolute", "revolute"]),
    ("panda", ["revolute"] * 7),
])
def test_robots_joint_types_per_model(robots_listing, model, types):
    block = robots_listing.split(f"{model}:", 1)[1].split("\n\n", 1)[0]
    rows = [line.split() for line in block.splitlines() if re.match(r"\s+q\d", line)]
    assert [row[1] for row in rows] == types
