"""A move statement -> a joint-space motion request (docs/motion.md, "Path points").

Path points are the start, the departure point, the via points, the approach point and the
target. Frames are tool poses in the station, solved by inverse kinematics one after another,
each on the branch nearest the previous point; vectors are positions (the orientation at the
start is kept); joints(...) are taken as they are. ``where velocity`` of a Cartesian velocity is
mapped to joint rates through the pseudo-inverse of the Jacobian at that point.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..errors import ArithmeticFault, IKError, PlanningError, Span
from ..lang import ast
from ..planning.choices import Profile, Solver
from ..planning.request import DurationSpec, JointMotionRequest, Limits, Relation, duration_problem
from ..values.operations import compose, inverse
from ..values.quantities import Frame, Joints, Trans, Vector
from .arms import Arm

Evaluate = Callable[[ast.Expr], object]


@dataclass
class MoveOptions:
    """The clauses of one move statement, evaluated."""

    profile: Profile = Profile.SPLINE
    duration: DurationSpec = DurationSpec()
    speed_factor: float = 1.0
    velocity_bound: np.ndarray | None = None
    acceleration_bound: np.ndarray | None = None
    cruise: np.ndarray | None = None
    blend: np.ndarray | None = None
    synchronized: bool = True
    departure: object = None
    approach: object = None
    monitors: tuple[ast.Monitor, ...] = ()
    cartesian: bool = False
    circular: bool = False
    speed: float | None = None
    corner: float | None = None  # `with blend = D` [m]
    rmrc: bool = False
    profile_given: bool = False


def _positive(value: float, what: str, span: Span | None) -> float:
    if not (math.isfinite(value) and value > 0):
        raise PlanningError(f"{what} must be a positive, finite number, not {value:.9g}", span)
    return value


def _length(metres: float, what: str, span: Span | None) -> float:
    if not (math.isfinite(metres) and metres >= 0):
        raise PlanningError(f"{what} must be zero or more, and finite, not {metres:.9g} m", span,
                            hint="0 passes through the via points; a length rounds the corners")
    return metres


def _duration(seconds: float, what: str, span: Span | None) -> float:
    """A duration given by a clause [s]: 0, or within MIN_DURATION to MAX_DURATION."""
    problem = duration_problem(seconds, what)
    if problem is not None:
        raise PlanningError(problem[0], span, hint=problem[1])
    return seconds


def read_options(s: ast.Move, evaluate: Evaluate, arm: Arm, per_joint) -> MoveOptions:
    opts = MoveOptions()
    monitors = []
    for clause in s.clauses:
        match clause:
            case ast.FlagClause(flag):
                opts.cartesian |= flag in (ast.Flag.LINEARLY, ast.Flag.CIRCULARLY)
                opts.circular |= flag is ast.Flag.CIRCULARLY
            case ast.WithClause(ast.Ident(name), relation, value):
                if name == "profile":
                    opts.profile = Profile(value.name)
                    opts.profile_given = True
                elif name == "solver":
                    opts.rmrc = Solver(value.name) is Solver.RMRC
                elif name == "speed":
                    opts.speed = _positive(evaluate(value).value, "with speed", value.span)
                elif name == "blend":
                    opts.corner = _length(evaluate(value).value, "with blend", value.span)
                elif name == "synchronized":
                    opts.synchronized = bool(evaluate(value))
                elif name == "duration":
                    seconds = _duration(evaluate(value).value, "a duration", value.span)
                    opts.duration = DurationSpec(Relation(relation.value), seconds, clause.span)
                elif name == "speed_factor":
                    opts.speed_factor = _positive(evaluate(value).value, "with speed_factor", value.span)
                elif name in ("velocity", "acceleration"):
                    dims = arm.joint_dims(per=1 if name == "velocity" else 2)
                    bound = per_joint(evaluate(value), dims, f"with {name}", value.span)
                    for b in bound:
                        _positive(float(b), f"with {name}", value.span)
                    # `= V` is the cruise rate and `= A` the blend acceleration; `<=` a bound.
                    exact = relation is ast.Relation.EQ
                    if name == "velocity" and exact:
                        opts.cruise = bound
                    elif name == "velocity":
                        opts.velocity_bound = bound
                    elif exact:
                        opts.blend = bound
                    else:
                        opts.acceleration_bound = bound
                elif name == "departure":
                    opts.departure = evaluate(value)
                elif name == "approach":
                    opts.approach = evaluate(value)
            case ast.Monitor():
                monitors.append(clause)
    opts.monitors = tuple(monitors)
    if opts.cartesian and not opts.profile_given:
        # Cartesian default: lines with blends, the smooth near-optimal time law.
        opts.profile = Profile.LSPB
    return opts


def limits_for(arm: Arm, opts: MoveOptions) -> Limits:
    model = arm.model
    units = tuple(model.unit_of(j) for j in range(model.dof))
    base = Limits(model.qmin, model.qmax, model.vmax, model.amax, units)
    return base.scaled(opts.speed_factor).bounded(opts.velocity_bound, opts.acceleration_bound)


def _displaced(frame: Frame, displacement, what: str, span: Span | None) -> Frame:
    """``frame + D`` for a vector (station axes), ``frame * D`` for a trans (the frame's axes)."""
    with np.errstate(over="ignore", invalid="ignore"):  # checked below, with the point's name
        if isinstance(displacement, Vector):
            moved = Frame(frame.rot, frame.pos + displacement.xyz)
        else:
            moved = Frame(*compose(frame, displacement))
    return finite_point(moved, what, span)


def finite_point(frame: Frame, what: str, span: Span | None) -> Frame:
    """``frame``, if its position is finite: a motion cannot go to infinity."""
    if not np.all(np.isfinite(frame.pos)):
        x, y, z = frame.pos
        raise ArithmeticFault(f"{what} is not a finite position: [{x:.6g}, {y:.6g}, {z:.6g}] m", span,
                              hint="a value of the path overflowed; are its components within reason?")
    return frame


class PathBuilder:
    """Turns the points of a move into joint configurations, in path order. For `move PART to F`
    (``part``: the part's pose on the tool) the points are where the part goes, and the tool
    goes to each point times inv(part)."""

    def __init__(self, arm: Arm, per_joint, part: Trans | None = None):
        self.arm = arm
        self.per_joint = per_joint
        self.part = part
        self.tool_on_part = None if part is None else inverse(part)
        self.start_frame = self._moved(arm.tool_frame())
        self.previous = arm.q.copy()

    def _moved(self, tool: Frame) -> Frame:
        """Where the thing being moved (the tool, or the part on it) is when the tool is at ``tool``."""
        return tool if self.part is None else Frame(*compose(tool, self.part))

    def frame_of(self, value, span: Span | None) -> Frame | None:
        """The station frame a point stands for (None for joints(...))."""
        if isinstance(value, Frame) and not isinstance(value, Trans):
            return value
        if isinstance(value, Vector):
            return Frame(self.start_frame.rot, value.xyz)
        return None

    def joints_of(self, value, span: Span | None, what: str) -> np.ndarray:
        if isinstance(value, Joints):
            q = self.per_joint(value, self.arm.joint_dims(), what, span)
            self.arm.check_within_limits(q, what, span)
        else:
            frame = self.frame_of(value, span)
            q = self.solve(frame, span, what)
        self.previous = q
        return q

    def solve(self, frame: Frame, span: Span | None, what: str) -> np.ndarray:
        finite_point(frame, what, span)
        if self.tool_on_part is not None:
            with np.errstate(over="ignore", invalid="ignore"):  # checked, with the point's name
                frame = Frame(*compose(frame, self.tool_on_part))
            finite_point(frame, f"the tool at {what}", span)
        base = self.arm.base
        local = Frame(base.rot.T @ frame.rot, base.rot.T @ (frame.pos - base.pos))
        try:
            return self.arm.ik.solve(local.rot, local.pos, self.previous)
        except IKError as e:
            x, y, z = frame.pos
            position, orientation = e.residual or (float("nan"), float("nan"))
            raise IKError(f"{what}: {self.arm.name} cannot reach [{x:.6g}, {y:.6g}, {z:.6g}] m (in the "
                          f"station): {e.reason} (residual {position:.3g} m, {orientation:.3g} rad)", span,
                          e.hint, target=frame.pos.copy(), residual=e.residual, reason=e.reason) from None

    def frame_at(self, q: np.ndarray) -> Frame:
        rot, pos = self.arm.kin.tool_pose(q)
        return self._moved(Frame(*compose(self.arm.base, Frame(rot, pos))))


def path_points(s: ast.Move, evaluate: Evaluate, arm: Arm, opts: MoveOptions, per_joint, part=None
                ) -> tuple[np.ndarray, list[Span | None], list[float | None], dict[int, np.ndarray]]:
    """(points, their spans, the pinned duration of the segment ending at each point, the
    velocities given at points)."""
    builder = PathBuilder(arm, per_joint, part)
    points = [arm.q.copy()]
    spans: list[Span | None] = [s.span]
    pinned: list[float | None] = [None]
    velocities: dict[int, object] = {}
    target_value = evaluate(s.target)
    if opts.departure is not None:
        lift = _displaced(builder.start_frame, opts.departure, "the departure point", s.span)
        points.append(builder.joints_of(lift, s.span, "the departure point"))
        spans.append(s.span)
        pinned.append(None)
    for i, via in enumerate(s.via):
        value = evaluate(via.point)
        points.append(builder.joints_of(value, via.point.span, f"via point {i + 1}"))
        spans.append(via.point.span)
        pin = None
        for item in via.where:
            if item.name.name == "duration":
                pin = _duration(evaluate(item.value).value, "where duration", item.value.span)
            else:
                velocities[len(points) - 1] = (evaluate(item.value), item.value.span)
        pinned.append(pin)
    if opts.approach is not None:
        target_frame = builder.frame_of(target_value, s.target.span)
        if target_frame is None:  # joints(...): where the tool will be
            target_frame = builder.frame_at(per_joint(target_value, arm.joint_dims(), "the target",
                                                      s.target.span))
        down = _displaced(target_frame, opts.approach, "the approach point", s.span)
        points.append(builder.joints_of(down, s.span, "the approach point"))
        spans.append(s.span)
        pinned.append(None)
    points.append(builder.joints_of(target_value, s.target.span, "the target"))
    spans.append(s.target.span)
    pinned.append(None)
    q = np.array(points)
    rates = {index: joint_rates(arm, q[index], value, span, per_joint)
             for index, (value, span) in velocities.items()}
    return q, spans, pinned[1:], rates


def joint_rates(arm: Arm, q: np.ndarray, value, span: Span | None, per_joint) -> np.ndarray:
    """``where velocity``: joints(...) of rates as they are; a Cartesian linear velocity
    [m/s] in the station mapped through the pseudo-inverse of the tool Jacobian at q."""
    if isinstance(value, Joints):
        return per_joint(value, arm.joint_dims(per=1), "where velocity", span)
    jac = arm.kin.jacobian(q)
    velocity = np.concatenate([arm.base.rot.T @ value.xyz, np.zeros(3)])
    rows = arm.model.task_space.rows
    return np.linalg.pinv(jac[rows]) @ velocity[rows]


def request(s: ast.Move, evaluate: Evaluate, arm: Arm, t0: float, per_joint,
            part: Trans | None = None) -> tuple[JointMotionRequest, MoveOptions]:
    opts = read_options(s, evaluate, arm, per_joint)
    points, spans, pinned, rates = path_points(s, evaluate, arm, opts, per_joint, part)
    req = JointMotionRequest(
        arm=arm.name, line=s.span.line if s.span else 0, points=points, t0=t0,
        limits=limits_for(arm, opts), profile=opts.profile, duration=opts.duration,
        pinned=tuple(pinned), via_velocities=rates, cruise=opts.cruise, blend=opts.blend,
        synchronized=opts.synchronized, span=s.span, point_spans=tuple(spans))
    return req, opts


def cartesian_request(s: ast.Move, evaluate: Evaluate, arm: Arm, t0: float, rate: float, per_joint,
                      part: Trans | None = None):
    """A Cartesian move: its path points as station poses (docs/motion.md, "Cartesian motion").
    For `move PART to F` (``part``: the part's pose on the tool) the path is the part's, and
    the tool follows it at the part's offset."""
    from ..planning.cartesian import CartesianRequest, Pose

    opts = read_options(s, evaluate, arm, per_joint)
    builder = PathBuilder(arm, per_joint, part)
    tool_on_part = builder.tool_on_part

    def pose_of(value, span, what) -> Pose:
        frame = builder.frame_of(value, span)
        if frame is None:
            frame = builder.frame_at(per_joint(value, arm.joint_dims(), what, span))
        return Pose(frame.rot, frame.pos)

    start = builder.start_frame
    poses = [Pose(start.rot, start.pos)]
    spans: list[Span | None] = [s.span]
    names = ["the start"]
    pinned: list[float | None] = []
    if opts.departure is not None:
        lift = _displaced(start, opts.departure, "the departure point", s.span)
        poses.append(Pose(lift.rot, lift.pos))
        spans.append(s.span)
        names.append("the departure point")
        pinned.append(None)
    for i, via in enumerate(s.via):
        poses.append(pose_of(evaluate(via.point), via.point.span, f"via point {i + 1}"))
        spans.append(via.point.span)
        names.append(f"via point {i + 1}")
        pin = None
        for item in via.where:
            if item.name.name == "duration":
                pin = _duration(evaluate(item.value).value, "where duration", item.value.span)
        pinned.append(pin)
    target_value = evaluate(s.target)
    target_joints = per_joint(target_value, arm.joint_dims(), "the target", s.target.span) \
        if isinstance(target_value, Joints) else None
    target = pose_of(target_value, s.target.span, "the target")
    if opts.approach is not None:
        down = _displaced(Frame(target.rot, target.pos), opts.approach, "the approach point", s.span)
        poses.append(Pose(down.rot, down.pos))
        spans.append(s.span)
        names.append("the approach point")
        pinned.append(None)
    poses.append(target)
    spans.append(s.target.span)
    names.append("the target")
    pinned.append(None)
    # Every path point must be reachable before the path between them is tried.
    for pose, span, name in zip(poses[1:], spans[1:], names[1:]):
        builder.solve(Frame(pose.rot, pose.pos), span, name)
    req = CartesianRequest(
        arm=arm.name, line=s.span.line if s.span else 0, poses=tuple(poses), start_q=arm.q.copy(), t0=t0,
        limits=limits_for(arm, opts), rate=rate, profile=opts.profile, circular=opts.circular,
        duration=opts.duration, pinned=tuple(pinned), speed=opts.speed, rmrc=opts.rmrc,
        home=arm.model.home.copy(), span=s.span, point_spans=tuple(spans), point_names=tuple(names),
        target_joints=target_joints, blend=opts.corner,
        legs=(opts.departure is not None, opts.approach is not None),
        tool_offset=None if tool_on_part is None else Pose(tool_on_part.rot, tool_on_part.pos))
    return req, opts
