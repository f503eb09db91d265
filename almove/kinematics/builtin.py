"""The built-in arm models (docs/robots.md), each a ``pinocchio.Model`` built from DH tables.

``puma560``, ``ur5``, ``stanford_arm`` and ``panda`` have the kinematics of Robotics Toolbox for
Python's ``models.DH.Puma560``, ``UR5``, ``Stanford`` and ``Panda``: the same DH parameters,
joint position limits, base and tool, except that the UR5's joints turn +-360 degrees as on the
real arm (the toolbox's default is +-180). ``onelink``, ``oneslide`` and ``planar2r`` are the
textbook examples. Velocity and acceleration limits are almove's documented defaults (the
Panda's are Franka Emika's data sheet values).
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import pinocchio as pin

from .catalog import BUILTIN_MODELS, P, R
from .dh import DHLink, build_dh_model, trans
from .model import ArmModel, ClosedForm, Paint, Segment, Shape, TaskSpace
from .shapes import builtin_hand, builtin_shapes

DEG = math.pi / 180.0
HAND_MAX = 0.08  # [m], the default largest opening of a hand


def _dh_arm(name: str, description: str, links: list[DHLink], *, qmin, qmax, vmax, amax, home,
            modified: bool = False, tool: pin.SE3 | None = None, task: TaskSpace | None = None,
            radius: float = 0.04, closed_form: ClosedForm | None = None) -> ArmModel:
    model = build_dh_model(name, links, modified=modified, tool=tool)
    model.lowerPositionLimit = np.asarray(qmin, dtype=float)
    model.upperPositionLimit = np.asarray(qmax, dtype=float)
    model.velocityLimit = np.asarray(vmax, dtype=float)
    types = tuple(link.joint for link in links)
    if task is None:
        task = TaskSpace.POSE if len(links) >= 6 else TaskSpace.POSITION
    return ArmModel(name=name, description=description, pin_model=model, joint_types=types,
                    qmin=np.asarray(qmin, float), qmax=np.asarray(qmax, float),
                    vmax=np.asarray(vmax, float), amax=np.asarray(amax, float),
                    home=np.asarray(home, float), task_space=task, hand_max=HAND_MAX,
                    geometry=builtin_shapes(name, model, radius), hand_shape=builtin_hand(name),
                    closed_form=closed_form,
                    joint_names=tuple(f"q{i + 1}" for i in range(len(links))))


def _onelink(p: dict[str, float]) -> ArmModel:
    return _dh_arm("onelink", "one revolute joint about z, link length l1", [DHLink(R, a=p["l1"])],
                   qmin=[-math.pi], qmax=[math.pi], vmax=[2.0], amax=[5.0], home=[0.0],
                   task=TaskSpace.PLANAR, radius=0.03)


def _oneslide(p: dict[str, float]) -> ArmModel:
    model = pin.Model()
    model.name = "oneslide"
    joint = model.addJoint(0, pin.JointModelPX(), pin.SE3.Identity(), "q1")
    model.appendBodyToJoint(joint, pin.Inertia.Zero(), pin.SE3.Identity())
    model.addFrame(pin.Frame("tool", joint, pin.SE3.Identity(), pin.FrameType.OP_FRAME))
    model.lowerPositionLimit, model.upperPositionLimit = np.array([-1.0]), np.array([1.0])
    model.velocityLimit = np.array([1.0])
    return ArmModel(name="oneslide", description="one prismatic joint along x (the coffee robot)",
                    pin_model=model, joint_types=(P,), qmin=np.array([-1.0]), qmax=np.array([1.0]),
                    vmax=np.array([1.0]), amax=np.array([10.0]), home=np.array([0.0]),
                    task_space=TaskSpace.POSITION, hand_max=HAND_MAX,
                    geometry=(Segment(0, (-1.0, 0.0, 0.0), (1.0, 0.0, 0.0), 0.01, Shape.BOX, Paint.BASE),
                              Segment(1, (0.0, 0.0, 0.0), (0.0, 0.0, 0.1), 0.03, Shape.CAPSULE)),
                    joint_names=("q1",))


def _planar2r(p: dict[str, float]) -> ArmModel:
    return _dh_arm("planar2r", "two revolute joints about z in the x-y plane, links l1 and l2",
                   [DHLink(R, a=p["l1"]), DHLink(R, a=p["l2"])],
                   qmin=[-math.pi] * 2, qmax=[math.pi] * 2, vmax=[2.0, 2.0], amax=[5.0, 5.0],
                   home=[0.0, math.pi / 2], task=TaskSpace.PLANAR, radius=0.04)


def _puma560(p: dict[str, float]) -> ArmModel:
    # Robotics Toolbox's models.DH.Puma560 (standard DH; d1 includes the pedestal).
    links = [DHLink(R, d=0.67183, alpha=math.pi / 2),
             DHLink(R, a=0.4318),
             DHLink(R, d=0.15005, a=0.0203, alpha=-math.pi / 2),
             DHLink(R, d=0.4318, alpha=math.pi / 2),
             DHLink(R, alpha=-math.pi / 2),
             DHLink(R)]
    qlim = np.array([[-160, 160], [-45, 225], [-225, 45], [-110, 170], [-100, 100], [-266, 266]]) * DEG
    return _dh_arm("puma560", "Unimation PUMA 560, 6R with a spherical wrist", links,
                   qmin=qlim[:, 0], qmax=qlim[:, 1], vmax=[2.0, 2.0, 2.0, 3.0, 3.0, 3.0],
                   amax=[5.0, 5.0, 5.0, 10.0, 10.0, 10.0],
                   home=np.array([0, 45, -180, 0, 45, 0]) * DEG, closed_form=ClosedForm.PUMA)


def _ur5(p: dict[str, float]) -> ArmModel:
    # Robotics Toolbox's models.DH.UR5 (standard DH); every joint turns +-360 degrees, as on the
    # real arm (Universal Robots' UR5 data sheet), not the toolbox's default of +-180.
    links = [DHLink(R, d=0.089459, alpha=math.pi / 2),
             DHLink(R, a=-0.425),
             DHLink(R, a=-0.39225),
             DHLink(R, d=0.10915, alpha=math.pi / 2),
             DHLink(R, d=0.09465, alpha=-math.pi / 2),
             DHLink(R, d=0.0823)]
    return _dh_arm("ur5", "Universal Robots UR5, 6R", links, qmin=[-2 * math.pi] * 6, qmax=[2 * math.pi] * 6,
                   vmax=[math.pi] * 6, amax=[10.0] * 6,
                   home=np.array([0, -90, 90, -90, -90, 0]) * DEG, radius=0.045, closed_form=ClosedForm.UR5)


def _stanford_arm(p: dict[str, float]) -> ArmModel:
    # Robotics Toolbox's models.DH.Stanford (standard DH, RRPRRR).
    links = [DHLink(R, d=0.412, alpha=-math.pi / 2),
             DHLink(R, d=0.154, alpha=math.pi / 2),
             DHLink(P, theta=-math.pi / 2, a=0.0203),
             DHLink(R, alpha=-math.pi / 2),
             DHLink(R, alpha=math.pi / 2),
             DHLink(R)]
    qmin = [-170 * DEG, -170 * DEG, 0.3048, -170 * DEG, -90 * DEG, -170 * DEG]
    qmax = [170 * DEG, 170 * DEG, 1.27, 170 * DEG, 90 * DEG, 170 * DEG]
    return _dh_arm("stanford_arm", "the Stanford arm (Scheinman), RRPRRR: the arm AL drove", links,
                   qmin=qmin, qmax=qmax, vmax=[1.5, 1.5, 0.5, 2.0, 2.0, 2.0],
                   amax=[5.0, 5.0, 2.0, 8.0, 8.0, 8.0],
                   home=[0.0, 30 * DEG, 0.6, 0.0, 45 * DEG, 0.0], radius=0.04, closed_form=ClosedForm.STANFORD)


def _panda(p: dict[str, float]) -> ArmModel:
    # Robotics Toolbox's models.DH.Panda (modified DH); tool 0.103 m along the flange z, turned
    # -45 degrees about it.
    links = [DHLink(R, d=0.333),
             DHLink(R, alpha=-math.pi / 2),
             DHLink(R, d=0.316, alpha=math.pi / 2),
             DHLink(R, a=0.0825, alpha=math.pi / 2),
             DHLink(R, d=0.384, a=-0.0825, alpha=-math.pi / 2),
             DHLink(R, alpha=math.pi / 2),
             DHLink(R, d=0.107, a=0.088, alpha=math.pi / 2)]
    tool = pin.SE3(pin.utils.rotate("z", -math.pi / 4), np.zeros(3)) * trans(z=0.103)
    qmin = [-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973]
    qmax = [2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973]
    return _dh_arm("panda", "Franka Emika Panda, 7R (redundant)", links, modified=True, tool=tool,
                   qmin=qmin, qmax=qmax, vmax=[2.175] * 4 + [2.61] * 3,
                   amax=[15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0],
                   home=[0.0, -0.3, 0.0, -2.2, 0.0, 2.0, math.pi / 4], radius=0.05)


#: How each built-in model of the catalog is built, from its parameters.
BUILDERS: dict[str, Callable[[dict[str, float]], ArmModel]] = {
    "onelink": _onelink, "oneslide": _oneslide, "planar2r": _planar2r, "puma560": _puma560,
    "ur5": _ur5, "stanford_arm": _stanford_arm, "panda": _panda,
}


def build_model(name: str, params: dict[str, float] | None = None) -> ArmModel:
    """The built-in model ``name`` with its own parameters (defaults where not given)."""
    definition = BUILTIN_MODELS[name]
    values = {p.name: p.default for p in definition.parameters}
    values.update(params or {})
    return BUILDERS[name](values)
