"""Denavit-Hartenberg tables -> ``pinocchio.Model``.

Standard DH (Craig's "distal" form as used by Robotics Toolbox's ``DHRobot``): link i is
``Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)``. Modified DH (Craig's own convention, RTB's
``RevoluteMDH``): link i is ``Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i)``. For a revolute
joint theta is the joint variable (plus ``offset``), for a prismatic one d is.

In both forms the joint variable enters as a rotation about, or a translation along, the z
axis of the joint's frame, so every joint becomes a Pinocchio ``RZ`` or ``PZ`` joint whose
placement in its parent holds the constant part of the transforms around it.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from .catalog import JointType


@dataclass(frozen=True)
class DHLink:
    """One row of a DH table: lengths [m], angles [rad]. For a prismatic joint ``theta`` is
    the constant joint angle; for a revolute one ``d`` is the constant offset along z."""

    joint: JointType
    d: float = 0.0
    a: float = 0.0
    alpha: float = 0.0
    theta: float = 0.0
    offset: float = 0.0


def rot_x(angle: float) -> pin.SE3:
    return pin.SE3(pin.utils.rotate("x", angle), np.zeros(3))


def rot_z(angle: float) -> pin.SE3:
    return pin.SE3(pin.utils.rotate("z", angle), np.zeros(3))


def trans(x: float = 0.0, y: float = 0.0, z: float = 0.0) -> pin.SE3:
    return pin.SE3(np.eye(3), np.array([x, y, z]))


def _after_joint(link: DHLink, modified: bool) -> pin.SE3:
    """The constant transform between the joint's motion and the next link."""
    if link.joint is JointType.REVOLUTE:
        fixed = rot_z(link.offset) * trans(z=link.d)
    else:
        fixed = rot_z(link.theta) * trans(z=link.d + link.offset)
    if not modified:
        fixed = fixed * trans(x=link.a) * rot_x(link.alpha)
    return fixed


def _before_joint(link: DHLink, modified: bool) -> pin.SE3:
    return rot_x(link.alpha) * trans(x=link.a) if modified else pin.SE3.Identity()


def build_dh_model(name: str, links: Sequence[DHLink], *, modified: bool = False,
                   base: pin.SE3 | None = None, tool: pin.SE3 | None = None,
                   joint_names: Sequence[str] | None = None) -> pin.Model:
    """A serial arm with one ``RZ``/``PZ`` joint per link and an operational frame ``tool``
    on the last joint. ``base`` places the first joint in the arm's base frame."""
    model = pin.Model()
    model.name = name
    parent = 0
    placement = base if base is not None else pin.SE3.Identity()
    names = joint_names or [f"q{i + 1}" for i in range(len(links))]
    for link, joint_name in zip(links, names):
        joint_model = pin.JointModelRZ() if link.joint is JointType.REVOLUTE else pin.JointModelPZ()
        parent = model.addJoint(parent, joint_model, placement * _before_joint(link, modified), joint_name)
        model.appendBodyToJoint(parent, pin.Inertia.Zero(), pin.SE3.Identity())
        placement = _after_joint(link, modified)
    tool_placement = placement * (tool if tool is not None else pin.SE3.Identity())
    model.addFrame(pin.Frame("tool", parent, tool_placement, pin.FrameType.OP_FRAME))
    return model
