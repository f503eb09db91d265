"""A kinematic model of one arm, over ``pinocchio.Model``.

:class:`ArmModel` holds what does not change while a program runs: the Pinocchio model, the
tool frame, the joint types, the joint position [rad or m], velocity [rad/s or m/s] and
acceleration [rad/s^2 or m/s^2] limits, the home configuration, the hand's largest opening [m],
the link geometry the viewer draws (:class:`Segment`: capsules, cylinders and boxes on the
arm's bodies; almove/kinematics/shapes.py has the built-in arms') and the hand's shape.
:class:`Kinematics` owns a ``pinocchio.Data`` and computes forward kinematics and Jacobians of
the tool frame, in the arm's base frame.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field, replace

import numpy as np
import pinocchio as pin

from .catalog import JointType


class ClosedForm(enum.Enum):
    """An analytic inverse kinematics that an arm's geometry admits (docs/robots.md, "Inverse kinematics")."""

    PUMA = "puma"  # the PUMA 560: eight solutions (shoulder, elbow, wrist)
    UR5 = "ur5"  # the UR5: eight solutions (shoulder, wrist, elbow)
    STANFORD = "stanford"  # the Stanford arm: four solutions (shoulder, wrist)


class TaskSpace(enum.Enum):
    """What a frame target constrains: the whole pose, the position, or x and y."""

    POSE = "pose"  # 6 or more joints
    POSITION = "position"  # fewer than six joints
    PLANAR = "planar"  # arms moving in their base's x-y plane

    @property
    def rows(self) -> slice:
        return {TaskSpace.POSE: slice(0, 6), TaskSpace.POSITION: slice(0, 3),
                TaskSpace.PLANAR: slice(0, 2)}[self]


class Shape(enum.Enum):
    """The solid a :class:`Segment` is: drawn so, and (docs/robots.md, "Link geometry") the
    shape collision checks will use."""

    CAPSULE = "capsule"  # a cylinder with hemispherical ends (a sphere when start == end)
    CYLINDER = "cylinder"  # flat ends
    BOX = "box"  # a square prism, its sides 2 * radius


class Paint(enum.Enum):
    """What a :class:`Segment` is part of, which decides its colour in the viewer."""

    LINK = "link"  # a link: the arm's own colour
    JOINT = "joint"  # a joint's housing: dark
    BASE = "base"  # what the arm stands on (pedestal, foot): grey


@dataclass(frozen=True)
class Segment:
    """A solid from ``start`` to ``end`` [m] of ``radius`` [m] (for a box, half its side), in
    the frame of joint ``joint`` (0: the base), moving with that joint's body."""

    joint: int
    start: tuple[float, float, float]
    end: tuple[float, float, float]
    radius: float
    shape: Shape = Shape.CYLINDER
    paint: Paint = Paint.LINK


@dataclass(frozen=True)
class HandShape:
    """How an arm's hand is drawn, in the tool frame [m]: two fingers ``finger_length`` long
    along the tool's z axis, their tips at z = ``tip``, ``finger_width`` wide along x and
    ``finger_thickness`` thick along y, their inner faces the hand's opening apart along y; a
    palm ``palm_depth`` deep behind them (none if 0), ``palm_width`` wide along y (0: as wide
    as the fingers at the hand's largest opening)."""

    tip: float = 0.02
    finger_length: float = 0.06
    finger_width: float = 0.02
    finger_thickness: float = 0.012
    palm_depth: float = 0.015
    palm_width: float = 0.0


_AXES = {"X": (1.0, 0.0, 0.0), "Y": (0.0, 1.0, 0.0), "Z": (0.0, 0.0, 1.0)}


def _joint_axis(joint) -> tuple[np.ndarray, bool] | None:
    """A joint's axis in its own frame and whether it turns (True) or slides (False); None for
    joints of other kinds."""
    kind = joint.shortname()
    if kind.startswith("JointModelR") and kind[-1] in _AXES and len(kind) == len("JointModelRX"):
        return np.array(_AXES[kind[-1]]), True
    if kind.startswith("JointModelP") and kind[-1] in _AXES and len(kind) == len("JointModelPX"):
        return np.array(_AXES[kind[-1]]), False
    if kind in ("JointModelRevoluteUnaligned", "JointModelPrismaticUnaligned"):
        return np.asarray(joint.extract().axis, dtype=float), kind.startswith("JointModelR")
    return None


def segments_of(model: pin.Model, radius: float) -> tuple[Segment, ...]:
    """Link geometry read off a model's joints: a foot under the base; a capsule of ``radius``
    [m] from each joint's parent to the joint, and from the tool's joint to the tool point, each
    in the parent joint's frame; a housing at each joint (a cylinder along a revolute joint's
    axis, a box along a prismatic one's, a ball otherwise)."""
    segments = [Segment(0, (0.0, 0.0, -0.01), (0.0, 0.0, 0.01), 3 * radius, Shape.CYLINDER, Paint.BASE)]
    for j in range(1, model.njoints):
        end = model.jointPlacements[j].translation
        if np.linalg.norm(end) > 1e-9:
            segments.append(Segment(int(model.parents[j]), (0.0, 0.0, 0.0), tuple(map(float, end)), radius,
                                    Shape.CAPSULE))
    tool = model.frames[model.getFrameId("tool")]
    if np.linalg.norm(tool.placement.translation) > 1e-9:
        segments.append(Segment(int(tool.parentJoint), (0.0, 0.0, 0.0),
                                tuple(map(float, tool.placement.translation)), radius, Shape.CAPSULE))
    for j in range(1, model.njoints):
        axis = _joint_axis(model.joints[j])
        if axis is None:
            segments.append(Segment(j, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), 1.25 * radius, Shape.CAPSULE, Paint.JOINT))
            continue
        half = 1.4 * radius * axis[0]
        shape = Shape.CYLINDER if axis[1] else Shape.BOX
        segments.append(Segment(j, tuple(map(float, -half)), tuple(map(float, half)), 1.25 * radius, shape,
                                Paint.JOINT))
    return tuple(segments)


@dataclass(frozen=True, eq=False)
class ArmModel:
    name: str
    description: str
    pin_model: pin.Model
    joint_types: tuple[JointType, ...]
    qmin: np.ndarray
    qmax: np.ndarray
    vmax: np.ndarray
    amax: np.ndarray
    home: np.ndarray
    task_space: TaskSpace
    hand_max: float = 0.08
    geometry: tuple[Segment, ...] = ()
    hand_shape: HandShape = HandShape()
    closed_form: ClosedForm | None = None  # the arm's analytic IK, if it has one
    joint_names: tuple[str, ...] = field(default=())

    @property
    def dof(self) -> int:
        return len(self.joint_types)

    @property
    def tool_frame(self) -> int:
        return self.pin_model.getFrameId("tool")

    def with_limits(self, **limits: np.ndarray) -> ArmModel:
        """A copy with some of ``qmin``, ``qmax``, ``vmax``, ``amax`` replaced."""
        return replace(self, **{k: np.asarray(v, dtype=float) for k, v in limits.items()})

    def within_limits(self, q: np.ndarray, rtol: float = 1e-9) -> np.ndarray:
        """Per joint: is ``q`` inside [qmin, qmax] (within a relative ``rtol`` of the span)?"""
        slack = rtol * np.maximum(1.0, np.abs(self.qmax - self.qmin))
        return (q >= self.qmin - slack) & (q <= self.qmax + slack)

    def unit_of(self, joint: int) -> str:
        return "rad" if self.joint_types[joint] is JointType.REVOLUTE else "m"


class Kinematics:
    """Forward kinematics and Jacobians of one arm's tool frame (owns a ``pinocchio.Data``)."""

    def __init__(self, model: ArmModel):
        self.model = model
        self._pin = model.pin_model
        self._data = self._pin.createData()
        self._tool = model.tool_frame

    def tool_pose(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(rotation 3x3, position [m]) of the tool frame in the arm's base frame."""
        pin.framesForwardKinematics(self._pin, self._data, np.asarray(q, dtype=float))
        placement = self._data.oMf[self._tool]
        return placement.rotation.copy(), placement.translation.copy()

    def tool_se3(self, q: np.ndarray) -> pin.SE3:
        pin.framesForwardKinematics(self._pin, self._data, np.asarray(q, dtype=float))
        return pin.SE3(self._data.oMf[self._tool])

    def jacobian(self, q: np.ndarray, local: bool = False) -> np.ndarray:
        """The 6xN Jacobian of the tool frame: rows (linear [m/s], angular [rad/s]); columns per
        joint rate. Expressed in axes parallel to the base frame, or the tool's own if
        ``local``."""
        ref = pin.ReferenceFrame.LOCAL if local else pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
        q = np.asarray(q, dtype=float)
        jac = pin.computeFrameJacobian(self._pin, self._data, q, self._tool, ref)
        return np.array(jac, dtype=float).reshape(6, self._pin.nv)  # (6,) for one joint

    def tool_positions(self, qs: np.ndarray) -> np.ndarray:
        """Tool positions [m] for each row of ``qs`` (N x dof) -> N x 3."""
        qs = np.asarray(qs, dtype=float)
        chain = self._chain()
        if chain is not None:
            return self._chain_poses(qs, chain)[1]
        out = np.empty((len(qs), 3))
        for i, q in enumerate(qs):
            pin.framesForwardKinematics(self._pin, self._data, q)
            out[i] = self._data.oMf[self._tool].translation
        return out

    _AXES = {"JointModelRX": (0, True), "JointModelRY": (1, True), "JointModelRZ": (2, True),
             "JointModelPX": (0, False), "JointModelPY": (1, False), "JointModelPZ": (2, False)}

    def _chain(self):
        """For a serial chain of joints about or along the frame axes (every DH arm): per joint
        its placement in its parent, axis and kind, and the tool's placement; else None. The
        same forward kinematics as Pinocchio's, as numpy products over many configurations."""
        if not hasattr(self, "_chain_cache"):
            model, steps = self._pin, []
            for j in range(1, model.njoints):
                kind = model.joints[j].shortname()
                if kind not in self._AXES or model.parents[j] != j - 1:
                    steps = None
                    break
                steps.append((model.jointPlacements[j].homogeneous, *self._AXES[kind]))
            tool = model.frames[self._tool]
            if steps is not None and tool.parentJoint != model.njoints - 1:
                steps = None
            self._chain_cache = None if steps is None else (steps, tool.placement.homogeneous)
        return self._chain_cache

    @staticmethod
    def _chain_poses(qs: np.ndarray, chain, joints: bool = False):
        """(rotations N x 3 x 3, positions N x 3) of the tool for each row of qs: each joint's
        fixed placement (one matrix product for all rows), then its motion about (or along) one
        axis, which only mixes two columns of the rotation (or moves the position along one).
        With ``joints``, also each joint's axis and origin (dof x N x 3 each, base axes)."""
        steps, tool = chain
        n = len(qs)
        rot = np.broadcast_to(np.eye(3), (n, 3, 3)).copy()
        pos = np.zeros((n, 3))
        axes, origins = [], []
        def times(m: np.ndarray) -> np.ndarray:  # rot @ m for every row, as one matrix product
            return (rot.reshape(-1, 3) @ m).reshape((n, 3) + m.shape[1:])

        for j, (placement, axis, revolute) in enumerate(steps):
            pos = pos + times(placement[:3, 3:4])[..., 0]
            rot = times(placement[:3, :3])
            if joints:
                axes.append(rot[:, :, axis].copy())
                origins.append(pos)
            if revolute:
                c, s = np.cos(qs[:, j])[:, None], np.sin(qs[:, j])[:, None]
                a, b = [(1, 2), (2, 0), (0, 1)][axis]
                col_a, col_b = rot[:, :, a].copy(), rot[:, :, b]
                rot[:, :, a] = c * col_a + s * col_b
                rot[:, :, b] = c * col_b - s * col_a
            else:
                pos = pos + qs[:, j][:, None] * rot[:, :, axis]
        pos = pos + times(tool[:3, 3:4])[..., 0]
        if joints:
            return times(tool[:3, :3]), pos, np.array(axes), np.array(origins)
        return times(tool[:3, :3]), pos

    def jacobians(self, qs: np.ndarray, frames=None) -> np.ndarray:
        """The tool's Jacobian (N x 6 x dof, as :meth:`jacobian`) for each row of ``qs``: for
        a revolute joint about axis z through o, the column (z x (p - o), z); for a prismatic
        joint along z, (z, 0)."""
        qs = np.asarray(qs, dtype=float)
        chain = self._chain()
        if chain is None:
            return np.array([self.jacobian(q) for q in qs]).reshape(len(qs), 6, -1)
        _, tool, axes, origins = self._chain_poses(qs, chain, joints=True) if frames is None else frames
        out = np.zeros((len(qs), 6, len(axes)))
        for j, (_, _, revolute) in enumerate(chain[0]):
            if revolute:
                z, r = axes[j], tool - origins[j]
                out[:, 0, j] = z[:, 1] * r[:, 2] - z[:, 2] * r[:, 1]  # z x r
                out[:, 1, j] = z[:, 2] * r[:, 0] - z[:, 0] * r[:, 2]
                out[:, 2, j] = z[:, 0] * r[:, 1] - z[:, 1] * r[:, 0]
                out[:, 3:, j] = axes[j]
            else:
                out[:, :3, j] = axes[j]
        return out

    def drifts(self, qs: np.ndarray, qds: np.ndarray, frames=None) -> np.ndarray:
        """The tool's acceleration at zero joint acceleration, J'(q, qd) qd (N x 6: linear
        [m/s^2], angular [rad/s^2], axes as :meth:`jacobian`), for each row of ``qs`` and
        ``qds``: so that the tool's acceleration is J qdd + drift. For a chain of joints about
        or along frame axes, from the columns of :meth:`jacobians` differentiated in time
        (a joint's axis turns with the links before it, d/dt z_j = w_(j-1) x z_j); otherwise
        Pinocchio's classical acceleration of the tool frame, one configuration at a time."""
        qs, qds = np.asarray(qs, dtype=float), np.asarray(qds, dtype=float)
        chain = self._chain()
        if chain is None:
            out = np.empty((len(qs), 6))
            zero = np.zeros(self._pin.nv)
            for i, (q, qd) in enumerate(zip(qs, qds)):
                pin.forwardKinematics(self._pin, self._data, q, qd, zero)
                pin.updateFramePlacements(self._pin, self._data)
                acc = pin.getFrameClassicalAcceleration(self._pin, self._data, self._tool,
                                                        pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
                out[i] = acc.vector
            return out
        _, tool, axes, origins = self._chain_poses(qs, chain, joints=True) if frames is None else frames
        # All joints at once (dof x 3 x N, each component a contiguous row): rz_j = qd_j z_j;
        # omega_j, the angular velocity of the link before joint j, is the sum of rz_k over the
        # revolute k < j; the velocity of joint j's origin is the sum over 0 < k <= j of
        # omega_k x (o_k - o_(k-1)), plus the rates of the prismatic joints before it.
        revolute = np.array([step[2] for step in chain[0]])[:, None, None]
        axes, origins, tool = axes.transpose(0, 2, 1), origins.transpose(0, 2, 1), tool.T
        rates = qds.T[:, None, :]
        rz = rates * axes
        omega = np.zeros_like(rz)
        np.cumsum(np.where(revolute, rz, 0.0)[:-1], axis=0, out=omega[1:])
        lever = tool[None] - origins
        tool_velocity = np.where(revolute, _cross3(rz, lever), rz).sum(axis=0)
        origin_velocity = np.zeros_like(rz)
        steps = _cross3(omega[1:], origins[1:] - origins[:-1]) + np.where(revolute[:-1], 0.0, rz[:-1])
        np.cumsum(steps, axis=0, out=origin_velocity[1:])
        z_dot = _cross3(omega, axes)
        turning = rates * (_cross3(z_dot, lever) + _cross3(axes, tool_velocity[None] - origin_velocity))
        linear = np.where(revolute, turning, rates * z_dot).sum(axis=0)
        angular = (np.where(revolute, rates, 0.0) * z_dot).sum(axis=0)
        return np.vstack([linear, angular]).T

    def joint_frames(self, qs: np.ndarray):
        """For a chain of joints about or along frame axes: (the tool's position, each joint's
        axis and origin) for each row of ``qs``, to share between :meth:`jacobians` and
        :meth:`drifts`; None for other models."""
        chain = self._chain()
        if chain is None:
            return None
        _, tool, axes, origins = self._chain_poses(np.asarray(qs, dtype=float), chain, joints=True)
        return None, tool, axes, origins

    def tool_poses(self, qs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Tool rotations (N x 3 x 3) and positions (N x 3) for each row of ``qs``."""
        qs = np.asarray(qs, dtype=float)
        chain = self._chain()
        if chain is not None:
            return self._chain_poses(qs, chain)
        rots, pos = np.empty((len(qs), 3, 3)), np.empty((len(qs), 3))
        for i, q in enumerate(qs):
            pin.framesForwardKinematics(self._pin, self._data, q)
            placement = self._data.oMf[self._tool]
            rots[i], pos[i] = placement.rotation, placement.translation
        return rots, pos

    def joint_placements(self, q: np.ndarray) -> list[np.ndarray]:
        """The 4x4 pose of every joint's frame (1..dof) in the arm's base frame, for drawing."""
        pin.forwardKinematics(self._pin, self._data, np.asarray(q, dtype=float))
        return [self._data.oMi[j].homogeneous.copy() for j in range(1, self._pin.njoints)]

    def joint_origins(self, q: np.ndarray) -> np.ndarray:
        """The origin of every joint and of the tool [m]: (dof + 1) x 3, for drawing."""
        pin.framesForwardKinematics(self._pin, self._data, np.asarray(q, dtype=float))
        points = [self._data.oMi[j].translation for j in range(1, self._pin.njoints)]
        points.append(self._data.oMf[self._tool].translation)
        return np.array(points)


def _cross3(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Cross products of ... x 3 x N arrays along their axis of size 3 (np.cross without its
    axis handling)."""
    out = np.empty(np.broadcast_shapes(a.shape, b.shape))
    out[..., 0, :] = a[..., 1, :] * b[..., 2, :] - a[..., 2, :] * b[..., 1, :]
    out[..., 1, :] = a[..., 2, :] * b[..., 0, :] - a[..., 0, :] * b[..., 2, :]
    out[..., 2, :] = a[..., 0, :] * b[..., 1, :] - a[..., 1, :] * b[..., 0, :]
    return out
