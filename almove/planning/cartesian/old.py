"""Cartesian motion: the tool on straight lines and arcs, joint values by IK at every sample.

Craig ch. 7.5-7.6 (seeds/003 slides 7.32-7.47), Niku's "computer loop" (seeds/002), resolved
motion rate control (seeds/004).

- A *line* from pose A to pose B: p(t) = pA + s(t) (pB - pA), exactly on the line; the
  orientation turns about one axis by the smallest angle, R(t) = RA Rot(k, s(t) theta) with
  k theta = log(RA^T RB). s(t) runs from 0 to 1 with the profile's time law (cubic by default).
- An *arc* (``circularly``) from A through the via point to B: the circle through the three
  positions, swept by s(t) times the angle from A to B; orientation as for a line.
- Via points with ``lspb`` (the default with via points): linear segments with parabolic blends
  per Cartesian degree of freedom (Craig 7.46): x, y, z and the orientation as an angle-axis
  vector in the station, each via point's vector chosen nearest the previous one (Craig 7.38),
  blended with the joint-space LSPB formulas. Via points are passed near, not through; the
  plan reports how near. ``lspb_exact`` passes through them; ``cubic`` stops at each.
- Joint values come from inverse kinematics at every sample, warm-started from the previous
  sample, on the branch of the start configuration; joint rates from the Jacobian (qd = J^+ x_dot),
  accelerations by differencing the rates. ``solver = rmrc`` integrates
  dq = J^+ dx + (I - J^+ J) k (q_home - q) instead.

Craig's three geometric problems are detected: a path point or sample out of reach
(:class:`CartesianUnreachable`), joint rates too high near a singularity (the motion is slowed
uniformly, "scale down the overall velocity of the path", or a LimitError for a fixed
duration), and start and goal reachable only in different solution branches
(:class:`BranchSwitch`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np
import pinocchio as pin

from ...errors import ExecutionError, IKError, Span
from ..plan import SAMPLE_TOLERANCE, JointPieces, Profile, sample_times
from ..profiles import lspb
from ..profiles.polynomial import cubic, quintic
from ..request import Limits

DEFAULT_LINEAR_SPEED = 0.25  # [m/s] used to share time between segments before stretching
DEFAULT_ANGULAR_SPEED = 1.0  # [rad/s]
BLEND_ACCELERATION = (2.0, 4.0)  # [m/s^2], [rad/s^2]: lspb blends per Cartesian degree of freedom


class CartesianUnreachable(ExecutionError):
    """Craig's problem 1: a point of a Cartesian path that the arm cannot reach."""


class BranchSwitch(ExecutionError):
    """Craig's problem 3: start and goal reachable only in different solution branches."""


def rotation_vector(rot: np.ndarray) -> np.ndarray:
    return np.array(pin.log3(rot))


def exp3(v: np.ndarray) -> np.ndarray:
    return np.array(pin.exp3(np.asarray(v, dtype=float)))


def _skew(v: np.ndarray) -> np.ndarray:
    """N x 3 -> N x 3 x 3 cross-product matrices."""
    kx = np.zeros((len(v), 3, 3))
    kx[:, 0, 1], kx[:, 0, 2] = -v[:, 2], v[:, 1]
    kx[:, 1, 0], kx[:, 1, 2] = v[:, 2], -v[:, 0]
    kx[:, 2, 0], kx[:, 2, 1] = -v[:, 1], v[:, 0]
    return kx


def exp3_batch(vectors: np.ndarray) -> np.ndarray:
    """Rodrigues' formula for N rotation vectors at once (N x 3 x 3)."""
    theta = np.linalg.norm(vectors, axis=1)
    small = theta < 1e-9
    safe = np.where(small, 1.0, theta)
    kx = _skew(vectors / safe[:, None])
    s = np.where(small, 0.0, np.sin(theta))[:, None, None]
    c = np.where(small, 0.0, 1.0 - np.cos(theta))[:, None, None]
    out = np.eye(3) + s * kx + c * (kx @ kx)
    if small.any():  # first order: I + [v]x
        out[small] = np.eye(3) + _skew(vectors[small])
    return out


def nearest_rotation_vector(rot: np.ndarray, previous: np.ndarray) -> np.ndarray:
    """Among the angle-axis vectors k (theta + 2 pi n) of ``rot``, the one nearest ``previous``
    (Craig 7.38: the total rotation between via points is minimised)."""
    v = rotation_vector(rot)
    theta = float(np.linalg.norm(v))
    if theta < 1e-12:
        return v
    k = v / theta
    candidates = [k * (theta + 2 * math.pi * n) for n in (-2, -1, 0, 1, 2)]
    return min(candidates, key=lambda c: float(np.linalg.norm(c - previous)))


@dataclass(frozen=True, eq=False)
class Pose:
    rot: np.ndarray
    pos: np.ndarray


@dataclass(frozen=True, eq=False)
class CartesianPiece:
    """One stretch of a Cartesian path over [t0, t0 + duration] (program time)."""

    t0: float
    duration: float
    kind: str  # "line", "arc" or "blend"
    law: JointPieces | None = None  # s(t) in [0, 1] for lines and arcs
    start: Pose | None = None
    end: Pose | None = None
    axis_angle: np.ndarray | None = None  # log(RA^T RB): the one rotation of a line or arc
    center: np.ndarray | None = None  # arcs: centre, the start radius vector, the normal, sweep
    radius_vector: np.ndarray | None = None
    normal: np.ndarray | None = None
    sweep: float = 0.0
    dofs: tuple[JointPieces, ...] = ()  # blends: x, y, z, rx, ry, rz over the whole piece

    def evaluate(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(rotations N x 3 x 3, positions N x 3, linear velocities N x 3, angular velocities
        N x 3) at program times t."""
        tau = np.clip(t - self.t0, 0.0, self.duration)
        if self.kind == "blend":
            x = np.stack([d.evaluate(tau) for d in self.dofs], axis=1)
            xd = np.stack([d.evaluate(tau, 1) for d in self.dofs], axis=1)
            rots = exp3_batch(x[:, 3:])
            omega = _angular_velocity(x[:, 3:], xd[:, 3:])
            return rots, x[:, :3], xd[:, :3], omega
        s = self.law.evaluate(tau)
        sd = self.law.evaluate(tau, 1)
        rots = np.matmul(self.start.rot, exp3_batch(np.outer(s, self.axis_angle)))
        omega = np.outer(sd, self.start.rot @ self.axis_angle)
        if self.kind == "line":
            delta = self.end.pos - self.start.pos
            return rots, self.start.pos + np.outer(s, delta), np.outer(sd, delta), omega
        # arc: rotate the start radius vector about the normal by s * sweep
        angles = s * self.sweep
        n, r0 = self.normal, self.radius_vector
        cos, sin = np.cos(angles)[:, None], np.sin(angles)[:, None]
        radial = r0 * cos + np.cross(n, r0) * sin
        tangent = (-r0 * sin + np.cross(n, r0) * cos) * (sd * self.sweep)[:, None]
        return rots, self.center + radial, tangent, omega


def _angular_velocity(v: np.ndarray, vd: np.ndarray) -> np.ndarray:
    """omega = d/dt of the rotation exp(v), expressed in the station: J_left(v) vd."""
    out = np.empty_like(v)
    for i in range(len(v)):
        out[i] = np.array(pin.Jexp3(v[i])).T @ vd[i] if np.linalg.norm(v[i]) > 1e-12 else vd[i]
    return out


# --- building paths --------------------------------------------------------------------------


def segment_lengths(poses: list[Pose]) -> np.ndarray:
    """Each segment's nominal time at the reference speeds: the larger of its distance and its
    rotation, each divided by its reference speed."""
    out = []
    for a, b in zip(poses[:-1], poses[1:]):
        distance, angle = pose_step(a, b)
        out.append(max(distance / DEFAULT_LINEAR_SPEED, angle / DEFAULT_ANGULAR_SPEED))
    return np.array(out)


STILL = 1e-12  # [m] and [rad]: two poses closer than this are one (a tool that stays where it is)


def pose_step(a: Pose, b: Pose) -> tuple[float, float]:
    """(distance [m], angle [rad]) from pose a to pose b, each 0 below STILL (rounding only)."""
    distance = float(np.linalg.norm(b.pos - a.pos))
    angle = float(np.linalg.norm(rotation_vector(a.rot.T @ b.rot)))
    return (distance if distance >= STILL else 0.0), (angle if angle >= STILL else 0.0)


def time_law(profile: Profile, duration: float) -> JointPieces:
    """s(t) from 0 to 1 at rest at both ends."""
    if duration <= 0:
        return JointPieces.single([1.0])
    if profile is Profile.QUINTIC:
        return JointPieces.single(quintic(0.0, 1.0, 0.0, 0.0, 0.0, 0.0, duration))
    if profile in (Profile.LSPB, Profile.LSPB_EXACT, Profile.TRAPEZOID):
        # A blend of a quarter of the time at each end: the law of a symmetric LSPB.
        accel = 1.0 / (duration * duration * 0.25 * 0.75)
        limits = Limits(np.zeros(1), np.ones(1), np.full(1, np.inf), np.full(1, accel), ("",))
        return lspb.plan(np.array([[0.0], [1.0]]), np.array([duration]), limits, None)[0]
    return JointPieces.single(cubic(0.0, 1.0, 0.0, 0.0, duration))


HALF_TURN_TOLERANCE = 1e-6  # [rad]: a turn this close to pi has two shortest ways


def line_piece(t0: float, duration: float, a: Pose, b: Pose, profile: Profile,
               other_way: bool = False) -> CartesianPiece:
    """``other_way``: a half turn of the tool goes the other way round (about -axis)."""
    turn = rotation_vector(a.rot.T @ b.rot)
    if other_way and abs(np.linalg.norm(turn) - math.pi) < HALF_TURN_TOLERANCE:
        turn = -turn
    return CartesianPiece(t0, duration, "line", time_law(profile, duration), a, b, turn)


def has_half_turn(poses) -> bool:
    return any(abs(np.linalg.norm(rotation_vector(a.rot.T @ b.rot)) - math.pi) < HALF_TURN_TOLERANCE
               for a, b in zip(poses[:-1], poses[1:]))


def arc_piece(t0: float, duration: float, a: Pose, via: Pose, b: Pose, profile: Profile,
              span: Span | None) -> CartesianPiece:
    p0, p1, p2 = a.pos, via.pos, b.pos
    u, v = p1 - p0, p2 - p0
    normal = np.cross(u, v)
    area = float(np.linalg.norm(normal))
    if area < 1e-12 * max(1.0, float(np.dot(u, u) + np.dot(v, v))):
        raise CartesianUnreachable("the start, the via point and the target of a circular move lie on "
                                   "one line, so they fix no circle", span,
                                   hint="move the via point off the line, or move linearly")
    n = normal / area
    # Circumcentre of the triangle p0, p1, p2.
    center = p0 + (np.dot(u, u) * np.cross(v, normal) + np.dot(v, v) * np.cross(normal, u)) / (2 * area * area)
    r0 = p0 - center

    def angle_to(p):
        r = p - center
        return math.atan2(float(np.dot(np.cross(r0, r), n)), float(np.dot(r0, r))) % (2 * math.pi)

    sweep = angle_to(p2)  # counterclockwise about n, which passes through p1 by construction
    return CartesianPiece(t0, duration, "arc", time_law(profile, duration), a, b,
                          rotation_vector(a.rot.T @ b.rot), center=center, radius_vector=r0,
                          normal=n, sweep=sweep)


def blended_piece(t0: float, poses: list[Pose], durations: np.ndarray, exact: bool,
                  scale: float = 1.0) -> tuple[CartesianPiece, list[float]]:
    """LSPB per Cartesian degree of freedom through the poses (Craig 7.46), and how far the
    path passes from each via point [m]."""
    coords = [np.concatenate([poses[0].pos, rotation_vector(poses[0].rot)])]
    for pose in poses[1:]:
        coords.append(np.concatenate([pose.pos, nearest_rotation_vector(pose.rot, coords[-1][3:])]))
    x = np.array(coords)
    accel = np.array([BLEND_ACCELERATION[0]] * 3 + [BLEND_ACCELERATION[1]] * 3) * scale
    for _ in range(40):
        limits = Limits(np.full(6, -np.inf), np.full(6, np.inf), np.full(6, np.inf), accel, ("",) * 6)
        try:
            dofs = lspb.plan(x, durations, limits, None, exact=exact)
            break
        except lspb.Infeasible as e:
            accel = accel * max(e.factor, 1.05) ** 2
    else:
        raise ExecutionError("the blends of this Cartesian path do not fit its segment times")
    piece = CartesianPiece(t0, float(durations.sum()), "blend", dofs=tuple(dofs))
    times = t0 + np.cumsum(durations)[:-1]
    misses = []
    if len(times):
        _, positions, _, _ = piece.evaluate(times)
        misses = [float(np.linalg.norm(positions[i] - poses[i + 1].pos)) for i in range(len(times))]
    return piece, misses


@dataclass(frozen=True, eq=False)
class CartesianPath:
    pieces: tuple[CartesianPiece, ...]
    t0: float
    duration: float
    via_misses: tuple[float, ...] = ()
    path_points: tuple[Pose, ...] = field(default=())
    boundaries: tuple[float, ...] = ()  # program times of the path points after the start
    def evaluate(self, t: np.ndarray):
        t = np.atleast_1d(np.asarray(t, dtype=float))
        ends = np.array([p.t0 + p.duration for p in self.pieces])
        index = np.clip(np.searchsorted(ends, t, side="left"), 0, len(self.pieces) - 1)
        rots, pos, vel, omega = np.empty((len(t), 3, 3)), np.empty((len(t), 3)), np.empty((len(t), 3)), np.empty((len(t), 3))
        for i in np.unique(index):
            mask = index == i
            rots[mask], pos[mask], vel[mask], omega[mask] = self.pieces[i].evaluate(t[mask])
        return rots, pos, vel, omega

    def where(self, t: float) -> tuple[int, float]:
        """(path segment index, fraction of the way along it) at program time t."""
        bounds = [self.t0, *self.boundaries]
        for i, (a, b) in enumerate(zip(bounds[:-1], bounds[1:])):
            if t <= b + 1e-12:
                fraction = 0.0 if b <= a else (t - a) / (b - a)
                piece = self.pieces[min(i, len(self.pieces) - 1)]
                if piece.kind != "blend" and len(self.pieces) == len(bounds) - 1:
                    # Along a line or an arc the time law s(t) is the fraction of the way.
                    fraction = float(piece.law.evaluate(np.array([t - piece.t0]))[0])
                return i, fraction
        return len(bounds) - 2, 1.0


def build_path(poses: list[Pose], durations: np.ndarray, t0: float, profile: Profile, circular: bool,
               span: Span | None, blend_scale: float = 1.0, other_way: bool = False) -> CartesianPath:
    """The Cartesian path through ``poses`` with the given segment times; ``blend_scale``
    scales the blend accelerations (so that slowing a path down in time slows its blends too)."""
    bounds = tuple(float(b) for b in t0 + np.cumsum(durations))
    if circular:
        piece = arc_piece(t0, float(durations.sum()), poses[0], poses[1], poses[2], profile, span)
        return CartesianPath((piece,), t0, piece.duration, (), tuple(poses), (bounds[-1],))
    if len(poses) > 2 and profile in (Profile.LSPB, Profile.LSPB_EXACT, Profile.SPLINE):
        piece, misses = blended_piece(t0, poses, durations, exact=profile is Profile.LSPB_EXACT,
                                      scale=blend_scale)
        return CartesianPath((piece,), t0, piece.duration, tuple(misses), tuple(poses), bounds)
    pieces, t = [], t0
    for a, b, d in zip(poses[:-1], poses[1:], durations):
        pieces.append(line_piece(t, float(d), a, b, profile, other_way))  # stops at each via point
        t += float(d)
    return CartesianPath(tuple(pieces), t0, float(durations.sum()), (), tuple(poses), bounds)


# --- joint values --------------------------------------------------------------------------


def joint_samples(path: CartesianPath, times: np.ndarray, ik, kin, base, start_q: np.ndarray,
                  task_rows: slice, rmrc: bool = False, home: np.ndarray | None = None,
                  span: Span | None = None, between=None, offset: Pose | None = None
                  ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """q, qd, qdd at every sample of the path."""
    rots, pos, vel, omega = path.evaluate(times)
    if offset is not None:
        # The path is a part's: the tool is at part * offset, moving with the part.
        lever = rots @ offset.pos
        pos, vel = pos + lever, vel + np.cross(omega, lever)
        rots = rots @ offset.rot
    local_rots = np.matmul(base.rot.T, rots)
    local_pos = (pos - base.pos) @ base.rot
    local_twist = np.hstack([vel @ base.rot, omega @ base.rot])
    if rmrc:
        q = _rmrc(kin, times, local_rots, local_pos, start_q, home, task_rows)
        # The rates of what RMRC did, null-space motion included.
        qd = np.gradient(q, times, axis=0, edge_order=2) if len(times) > 2 else np.zeros_like(q)
    else:
        q = _ik_path(path, times, ik, local_rots, local_pos, start_q, span, between)
        qd = joint_rates(kin.jacobians(q)[:, task_rows], local_twist[:, task_rows])
    if len(times) > 2:
        qdd = np.gradient(qd, times, axis=0, edge_order=2)
    else:
        qdd = np.zeros_like(qd)
    return q, qd, qdd


def joint_rates(jacobians: np.ndarray, twists: np.ndarray) -> np.ndarray:
    """qd with J qd = twist at every sample (N x rows x dof, N x rows): solved all at once
    where J is square and regular, least squares (the smallest qd) where it is not."""
    n, rows, dof = jacobians.shape
    if rows == dof:
        try:
            return np.linalg.solve(jacobians, twists[:, :, None])[:, :, 0]
        except np.linalg.LinAlgError:
            pass  # a sample exactly at a singularity: least squares for all
    return np.array([np.linalg.lstsq(j, v, rcond=None)[0] for j, v in zip(jacobians, twists)]).reshape(n, dof)


def _ik_path(path: CartesianPath, times, ik, rots, positions, start_q, span, between=None) -> np.ndarray:
    """IK at every sample, each from the previous solution (the closed form, where the arm has
    one, solves every sample's branches at once)."""
    try:
        return ik.solve_path(rots, positions, np.asarray(start_q, dtype=float))
    except IKError as e:
        i = getattr(e, "index", 0)
        segment, fraction = path.where(float(times[i]))
        where = between(segment) if between else f"from path point {segment} to path point {segment + 1}"
        raise CartesianUnreachable(
            f"the path leaves the arm's reach {fraction:.0%} of the way {where} "
            f"(t = {times[i]:.6g} s), at [{positions[i][0]:.6g}, {positions[i][1]:.6g}, "
            f"{positions[i][2]:.6g}] m in the arm's base frame", span,
            hint="both ends are reachable but not every point between them: move in joint space "
                 "(leave out 'linearly'), or add a via point that goes around") from None


def _rmrc(kin, times, rots, positions, start_q, home, rows, gain: float = 5.0, damping: float = 1e-4) -> np.ndarray:
    """Resolved motion rate control (seeds/004): dq = J^+ dx + (I - J^+ J) k dt (q_home - q), dx
    the pose error to the next sample's target (so errors do not accumulate), k [1/s] the rate at
    which the null-space term pulls a redundant arm back to its home posture."""
    q = np.empty((len(positions), len(start_q)))
    current = np.asarray(start_q, dtype=float).copy()
    q[0] = current
    n = len(current)
    for i in range(1, len(positions)):
        r, p = kin.tool_pose(current)
        dx = np.concatenate([positions[i] - p, np.array(pin.log3(rots[i] @ r.T))])[rows]
        jac = kin.jacobian(current)[rows]
        pinv = jac.T @ np.linalg.inv(jac @ jac.T + damping * np.eye(len(dx)))
        step = pinv @ dx
        if home is not None:
            step += (np.eye(n) - pinv @ jac) @ (gain * (times[i] - times[i - 1]) * (home - current))
        current = current + step
        q[i] = current
    return q


def find_branch_switch(path: CartesianPath, times: np.ndarray, q: np.ndarray, ik, base,
                       threshold: float = 0.5) -> int | None:
    """The index of the first sample where the IK solution jumps to another branch: a joint
    step of more than ``threshold`` rad that does not shrink when the step between the two
    samples is bisected (a fast but continuous change shrinks)."""
    steps = np.max(np.abs(np.diff(q, axis=0)), axis=1)
    for i in np.flatnonzero(steps > threshold):
        t_a, t_b, q_a = float(times[i]), float(times[i + 1]), q[i]
        q_b = q[i + 1]
        for _ in range(30):
            t_mid = 0.5 * (t_a + t_b)
            rot, pos, _, _ = path.evaluate(np.array([t_mid]))
            local_rot, local_pos = base.rot.T @ rot[0], base.rot.T @ (pos[0] - base.pos)
            try:
                q_mid = ik.solve(local_rot, local_pos, q_a)
            except IKError:
                return i
            if np.max(np.abs(q_mid - q_a)) > np.max(np.abs(q_b - q_mid)):
                t_b, q_b = t_mid, q_mid
            else:
                t_a, q_a = t_mid, q_mid
        if np.max(np.abs(q_b - q_a)) > 0.1:
            return i
    return None


# --- the Cartesian planner -------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class CartesianRequest:
    """A Cartesian motion through ``poses`` (station frames; row 0 the start)."""

    arm: str
    line: int
    poses: tuple[Pose, ...]
    start_q: np.ndarray
    t0: float
    limits: Limits
    rate: float
    profile: Profile
    circular: bool = False
    duration: object = None  # a DurationSpec
    pinned: tuple[float | None, ...] = ()
    speed: float | None = None  # [m/s], the tool's top speed
    rmrc: bool = False
    home: np.ndarray | None = None
    span: Span | None = None
    point_spans: tuple[Span | None, ...] = ()
    point_names: tuple[str, ...] = ()  # "the start", "via point 1", ..., "the target"
    target_joints: np.ndarray | None = None  # a joints(...) target, to be reached as given
    tool_offset: Pose | None = None  # the path is a part's: the tool is at part * tool_offset
    other_way: bool = False  # half turns of the tool the other way round

    def between(self, segment: int) -> str:
        names = self.point_names or tuple(f"path point {i}" for i in range(len(self.poses)))
        return f"from {names[segment]} to {names[segment + 1]}"


# The top normalised speed of each time law (the peak of ds/dt times T).
_PEAK_SPEED = {Profile.CUBIC: 1.5, Profile.QUINTIC: 1.875, Profile.LSPB: 4.0 / 3.0,
               Profile.LSPB_EXACT: 4.0 / 3.0}


CHECK_SAMPLES = 256  # at least this many samples per motion are checked against the limits


def plan_cartesian_motion(req: CartesianRequest, ik, kin, base, task_rows: slice):
    """Plan and sample a Cartesian motion: (Motion, sample times). A straight-line half turn
    of the tool can go either way round; the way the rotation's logarithm gives is tried first,
    and if the arm cannot follow it (a limit, a branch switch, out of reach), the other."""
    from ...errors import AlmoveError

    req = _without_repeats(req)
    try:
        return _plan_cartesian_motion(req, ik, kin, base, task_rows)
    except AlmoveError as first:
        if req.circular or not has_half_turn(req.poses):
            raise
        try:
            return _plan_cartesian_motion(replace(req, other_way=True), ik, kin, base, task_rows)
        except AlmoveError:
            raise first from None


def _without_repeats(req: CartesianRequest) -> CartesianRequest:
    """Drop path points where the tool already is (the point before them), unless a `where
    duration` is given there: a line of no length has nothing to blend or time."""
    if req.circular:
        return req
    poses, pinned = req.poses, list(req.pinned or [None] * (len(req.poses) - 1))
    keep = [0]
    for i in range(1, len(poses)):
        if pose_step(poses[keep[-1]], poses[i]) != (0.0, 0.0) or pinned[i - 1] is not None:
            keep.append(i)
    if len(keep) == len(poses):
        return req
    if len(keep) == 1:
        keep.append(len(poses) - 1)  # a move to where the tool is: one segment of no motion
    def kept(items):
        return tuple(items[i] for i in keep if i < len(items)) if items else items
    return replace(req, poses=kept(poses), pinned=tuple(pinned[i - 1] for i in keep[1:]) if req.pinned else (),
                   point_spans=kept(req.point_spans), point_names=kept(req.point_names))


def _plan_cartesian_motion(req: CartesianRequest, ik, kin, base, task_rows: slice):
    """Plan and sample a Cartesian motion: (Motion, sample times). Raises LimitError for a
    fixed duration that breaks a joint limit, CartesianUnreachable, BranchSwitch."""
    from ...errors import LimitError, PlanningError
    from ..plan import Motion, Space
    from ..request import Relation

    poses = list(req.poses)
    circular = req.circular
    nominal = segment_lengths(poses) if not circular else \
        np.array([max(_arc_length(poses, req.span) / DEFAULT_LINEAR_SPEED,
                      segment_lengths([poses[0], poses[-1]])[0])])
    if circular:
        pinned = np.array([np.nan])
    else:
        pinned = np.array([np.nan if p is None else p for p in (req.pinned or [None] * len(nominal))], float)
    if req.speed is not None:
        # The tool's top linear speed is v; rotation keeps its reference angular speed.
        distances = np.array([pose_step(a, b)[0] for a, b in zip(poses[:-1], poses[1:])])
        if circular:
            distances = np.array([_arc_length(poses, req.span)])
        peak = _PEAK_SPEED.get(req.profile, 1.5) if len(distances) == 1 or req.profile in (
            Profile.CUBIC, Profile.QUINTIC) else 1.0
        turning = np.array([pose_step(a, b)[1] / DEFAULT_ANGULAR_SPEED for a, b in zip(poses[:-1], poses[1:])])
        if circular:
            turning = np.array([turning.sum()])
        nominal = np.maximum(distances * peak / req.speed, turning)
    free = np.isnan(pinned)
    for i in np.flatnonzero(~free & (pinned <= 0) & (nominal > 0)):
        what = req.point_names[i + 1] if i + 1 < len(req.point_names) else f"path point {i + 1}"
        raise LimitError(f"`where duration = 0 s` gives the tool no time to move {req.between(int(i))}",
                         req.point_spans[i + 1] if i + 1 < len(req.point_spans) else req.span,
                         hint=f"give the segment that ends at {what} some time, or leave its duration to the planner")
    durations = np.where(free, nominal, pinned)
    spec = req.duration
    fixed = False
    by_clause = req.speed is not None  # whether the time asked came from a clause
    if spec is not None and spec.relation is not None:
        budget = spec.value - float(np.nansum(pinned))
        natural = float(durations.sum())
        applies = spec.relation is Relation.EQ or (spec.relation is Relation.LE and natural > spec.value) \
            or (spec.relation is Relation.GE and natural < spec.value)
        if applies and free.any() and nominal[free].sum() > 0:
            if budget <= 0:
                raise LimitError(f"with duration {spec.relation.value} {spec.value:.6g} s the tool has no time "
                                 "to move", spec.span or req.span, hint="give the motion time to move")
            durations = np.where(free, durations * budget / durations[free].sum(), pinned)
            fixed = spec.relation is not Relation.GE
            by_clause = True
        elif applies and nominal.sum() == 0:
            durations = np.where(free, budget / max(int(free.sum()), 1), pinned)  # a pause in place
    total_nominal = float(durations.sum())
    if total_nominal <= 0:
        # Nowhere to go: a motion of no duration at the start.
        times = np.array([req.t0])
        q = np.asarray(req.start_q, dtype=float)[None]
        segments = [_sampled(req, req.t0, 0.0, times, q, np.zeros_like(q), np.zeros_like(q), req.span)]
        return Motion(req.arm, req.line, Space.CARTESIAN, req.profile, req.t0, 0.0, tuple(segments),
                      span=req.span), times
    # Blend accelerations scale with the square of any change of timing from here on, so that
    # re-timing the path scales it uniformly.
    blend_reference = total_nominal
    if req.speed is not None and not fixed:
        # Blends and pseudo via points make the top speed differ from the segment speeds:
        # scale time (uniformly, so that speeds scale exactly) until the top speed is v.
        path = build_path(poses, durations, req.t0, req.profile, circular, req.span, other_way=req.other_way)
        _, _, velocity, _ = path.evaluate(np.linspace(req.t0, req.t0 + path.duration, 1025))
        top = float(np.max(np.linalg.norm(velocity, axis=1)))
        if top > 0:
            durations = durations * (top / req.speed)
            total_nominal = float(durations.sum())
    may_shrink = (spec is None or spec.relation is None) and req.speed is None
    asked = total_nominal
    slowed = False
    for _ in range(10):
        path = build_path(poses, durations, req.t0, req.profile, circular, req.span,
                          blend_scale=(blend_reference / float(durations.sum())) ** 2, other_way=req.other_way)
        times = sample_times(req.t0, path.duration, req.rate)
        # The limits are checked on the samples and, for short motions, on a finer grid too
        # (not for RMRC, whose integration steps are the samples).
        check = times if req.rmrc or len(times) >= CHECK_SAMPLES else _with_check_grid(times, req.t0, path.duration)
        q, qd, qdd = joint_samples(path, check, ik, kin, base, req.start_q, task_rows, req.rmrc, req.home,
                                   req.span, req.between, req.tool_offset)
        _branches(req, path, check, q, ik, base)
        factor, worst = _joint_excess(q, qd, qdd, check, req.limits)
        if fixed and factor > 1.0 + 1e-9:
            raise _cartesian_limit_error(req, spec, worst, asked * factor * 1.01,
                                         _rate_peaks(qd[:, worst[0]]))
        if factor <= 1.0 + 1e-9 and not (may_shrink and 0 < factor < 0.98):
            break  # (a factor of 0: no checked time shows the joints moving, nothing to scale by)
        slowed |= factor > 1.0
        grow = factor * (1.002 if factor > 1 else 1.0)
        durations = np.where(free, durations * grow, durations) if free.any() else durations * grow
    else:
        if factor > 1.0 + 1e-9:
            raise PlanningError("the Cartesian motion could not be slowed enough to keep the joints "
                                "within their limits", req.span)
    at_samples = np.searchsorted(check, times)  # the samples among the checked times
    q, qd, qdd = q[at_samples], qd[at_samples], qdd[at_samples]
    _joints_target(req, q[-1])
    total = float(durations.sum())
    notes = []
    stretch = total / asked if asked > 0 else 1.0
    if slowed and stretch > 1.0 + 1e-6:
        j, t, _, _, quantity = worst  # the constraint that binds in the motion as planned
        than = "the time asked" if by_clause else "the time at the reference tool speed"
        notes.append(f"slowed to {path.duration:.3f} s, {stretch:.3f}x {than}, to keep joint {j + 1} within its "
                     f"{quantity} limit (near t = {t:.3f} s)")
    if path.via_misses:
        notes.append("passes " + ", ".join(f"via point {i + 1} within {m * 1000:.3g} mm"
                                           for i, m in enumerate(path.via_misses)))
    segments = _split_samples(req, path, times, q, qd, qdd)
    motion = Motion(req.arm, req.line, Space.CARTESIAN, req.profile, req.t0, path.duration, tuple(segments),
                    stretch=stretch, notes=tuple(notes), span=req.span)
    return motion, times


def _with_check_grid(times: np.ndarray, t0: float, duration: float) -> np.ndarray:
    """The samples and CHECK_SAMPLES times evenly over the motion from t0, in order. A grid time
    within SAMPLE_TOLERANCE of a sample is that sample: rates are differenced between
    neighbours, and two times a rounding error apart would make any acceleration between them
    look enormous. A motion too short for CHECK_SAMPLES times at least twice SAMPLE_TOLERANCE
    apart gets as many as fit."""
    count = int(min(CHECK_SAMPLES, duration // (2 * SAMPLE_TOLERANCE) + 1))
    if count < 3:
        return times  # no time between its ends can be told apart from them
    grid = np.linspace(t0, t0 + duration, count)
    nearest = np.min(np.abs(grid[:, None] - times[None, :]), axis=1)
    return np.union1d(times, grid[nearest > SAMPLE_TOLERANCE])


def _branches(req: CartesianRequest, path: CartesianPath, times, q, ik, base) -> None:
    """Craig's problem 3: a jump to another solution branch along the path."""
    if req.rmrc:
        return
    switch = find_branch_switch(path, times, q, ik, base)
    if switch is not None:
        segment, fraction = path.where(float(times[switch]))
        raise BranchSwitch(
            f"the start and the goal are reachable only in different solution branches: the arm would "
            f"have to jump from one to another {fraction:.0%} of the way {req.between(segment)} "
            f"(t = {times[switch]:.6g} s)", req.span,
            hint="move in joint space (leave out 'linearly'), or start in a configuration that can reach "
                 "the goal")


def _joints_target(req: CartesianRequest, reached: np.ndarray) -> None:
    """A joints(...) target must be reached in that configuration, not just at its tool pose."""
    if req.target_joints is None:
        return
    if np.max(np.abs(reached - req.target_joints)) > 1e-6:
        raise BranchSwitch("the straight path reaches the target's tool pose in another configuration than "
                           "the joints(...) asked for", req.span,
                           hint="move in joint space (leave out 'linearly') to reach that configuration")


def _rate_peaks(rates: np.ndarray, ratio: float = 4.0) -> bool:
    """Does a joint's rate peak sharply along the path (its largest more than ``ratio`` times its
    mean)? The mark of a path that passes near a singularity (Craig 7.41), not of one that is
    merely too fast (a cubic time law peaks at 1.5 times the mean)."""
    mean = float(np.mean(np.abs(rates)))
    return mean > 0 and float(np.max(np.abs(rates))) > ratio * mean


def _cartesian_limit_error(req: CartesianRequest, spec, worst, suggestion: float, singular: bool):
    from ...errors import LimitError

    j, t, value, bound, quantity = worst
    unit = req.limits.units[j] + ("/s" if quantity == "velocity" else "/s^2")
    article = "an" if quantity[0] in "aeiou" else "a"
    near = " (the path passes near a singularity of the arm)" if singular else ""
    return LimitError(
        f"with duration {spec.relation.value} {spec.value:.6g} s, joint {j + 1} of {req.arm} would reach "
        f"{article} {quantity} of {abs(value):.6g} {unit} at t = {t:.6g} s, above its limit of {bound:.6g} {unit}"
        f"{near}",
        spec.span or req.span,
        hint=f"allow more time: `with duration >= {math.ceil(suggestion * 1000) / 1000:.3f}*seconds`",
        joint=j, time=t, value=float(value), bound=bound, quantity=quantity)


def _arc_length(poses: list[Pose], span: Span | None) -> float:
    piece = arc_piece(0.0, 1.0, poses[0], poses[1], poses[2], Profile.CUBIC, span)
    return float(np.linalg.norm(piece.radius_vector)) * piece.sweep


def _joint_excess(q, qd, qdd, times, limits: Limits):
    """The uniform slow-down factor the samples need (velocity ratio, or the square root of the
    acceleration ratio), and the worst (joint, time, value, bound, quantity)."""
    v_ratio = np.abs(qd) / limits.vmax
    a_ratio = np.abs(qdd) / limits.amax
    iv = np.unravel_index(np.argmax(v_ratio), v_ratio.shape)
    ia = np.unravel_index(np.argmax(a_ratio), a_ratio.shape)
    fv, fa = float(v_ratio[iv]), math.sqrt(float(a_ratio[ia]))
    if fv >= fa:
        return fv, (int(iv[1]), float(times[iv[0]]), float(qd[iv]), float(limits.vmax[iv[1]]), "velocity")
    return fa, (int(ia[1]), float(times[ia[0]]), float(qdd[ia]), float(limits.amax[ia[1]]), "acceleration")


def _split_samples(req: CartesianRequest, path: CartesianPath, times, q, qd, qdd):
    """One sampled segment per path segment (the samples at a path point belong to both)."""
    bounds = [req.t0, *path.boundaries]
    segments = []
    for i, (a, b) in enumerate(zip(bounds[:-1], bounds[1:])):
        mask = (times >= a - 1e-9) & (times <= b + 1e-9)
        span = req.point_spans[i + 1] if i + 1 < len(req.point_spans) else req.span
        segments.append(_sampled(req, a, b - a, times[mask], q[mask], qd[mask], qdd[mask], span))
    return segments


def _sampled(req: CartesianRequest, t0, duration, times, q, qd, qdd, span):
    from ..plan import SampledSegment, Space

    return SampledSegment(req.arm, Space.CARTESIAN, req.profile, float(t0), float(duration), times, q, qd,
                          qdd, span=span)
