"""The Cartesian planner: geometry first, then one time law along the whole path, then the
joints at every sample (docs/motion.md, "Cartesian motion").

1. The tool path through the path points is fixed (geometry.py): lines or an arc, corners
   rounded by blends of a size taken from the path, departure and approach legs straight.
2. The arm is solved on a grid of the path and the joint path's derivatives along it taken
   from the Jacobian (joints.py).
3. The time-optimal law under every joint's velocity and acceleration limit is found on that
   grid (timelaw.py); the default law is it, smoothed, and stretched uniformly as far as the
   smoothing needs ("scale down the overall velocity of the path", Craig 7.41). A duration
   clause scales a law; `where duration` warps the law's clock segment by segment.
4. The law is checked on the grid (the same verdict at any path-update rate), then the arm is
   solved at the samples, its rates and accelerations computed from the law exactly.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from functools import cached_property

import numpy as np

from ...errors import AlmoveError, BranchSwitch, LimitError, PlanningError, Quantity, Span
from .. import timelaw
from ...execution.limits import LIMIT_RTOL, Violation, ceil_ms, sampled_needs, worst
from ..plan import Motion, Profile, SampledSegment, Space, clip, sample_times
from ..request import Limits, Relation
from .geometry import STILL, Pose, ToolPath, build_path, has_half_turn, pose_step
from .joints import JointPath, rmrc
from .notes import limit_error, motion_notes

#: The law is planned against these fractions of the velocity and acceleration limits, so that
#: between grid points (where it is not checked) it stays within the limits themselves.
PLANNING_MARGIN = (0.995, 0.99)
SMOOTHING = 0.06  # the box filter's width, as a fraction of the time-optimal duration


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
    blend: float | None = None  # [m of path] `with blend`; None: from the path
    legs: tuple[bool, bool] = (False, False)  # departure and approach legs
    budget: object = None  # called with the motion's duration [s] before it is sampled (may raise)

    def between(self, segment: int) -> str:
        names = self.point_names or tuple(f"path point {i}" for i in range(len(self.poses)))
        return f"from {names[segment]} to {names[segment + 1]}"


def plan_cartesian_motion(req: CartesianRequest, ik, kin, base, task_rows: slice):
    """Plan and sample a Cartesian motion: (Motion, sample times). A straight-line half turn
    of the tool can go either way round; the way the rotation's logarithm gives is tried first,
    and if the arm cannot follow it (a limit, a branch switch, out of reach), the other."""
    req = _without_repeats(req)
    try:
        return _plan(req, ik, kin, base, task_rows)
    except AlmoveError as first:
        if req.circular or not has_half_turn(req.poses):
            raise
        try:
            return _plan(replace(req, other_way=True), ik, kin, base, task_rows)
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
    names = req.point_names

    def kept(items):
        return tuple(items[i] for i in keep if i < len(items)) if items else items
    legs = (req.legs[0] and 1 in keep and names[1:2] == ("the departure point",),
            req.legs[1] and len(poses) - 2 in keep)
    return replace(req, poses=kept(poses), pinned=tuple(pinned[i - 1] for i in keep[1:]) if req.pinned else (),
                   point_spans=kept(req.point_spans), point_names=kept(req.point_names), legs=legs)


@dataclass(frozen=True, eq=False)
class _Grid:
    """The path on its grid: s, q, q', q'' and the tool speed per unit s (|dp/ds| of the
    path's frame)."""

    s: np.ndarray
    q: np.ndarray
    dq: np.ndarray
    ddq: np.ndarray
    path: ToolPath
    info: tuple | None = None  # (s, q', the Jacobians) on the first grid

    @cached_property
    def tool_rate(self) -> np.ndarray:
        return np.linalg.norm(self.path.state(self.s).dpos, axis=1)

    def with_points(self, s, q, dq, ddq) -> _Grid:
        """The grid with more points."""
        order = np.argsort(np.concatenate([self.s, s]), kind="stable")
        merged = [np.concatenate([a, b])[order] for a, b in ((self.s, s), (self.q, q), (self.dq, dq), (self.ddq, ddq))]
        return _Grid(*merged, self.path, self.info)

    def section(self, a: float, b: float) -> slice:
        lo = int(np.searchsorted(self.s, a - 1e-12, side="left"))
        hi = int(np.searchsorted(self.s, b + 1e-12, side="right"))
        return slice(lo, hi)


def _plan(req: CartesianRequest, ik, kin, base, rows: slice):
    profile = req.profile
    path = build_path(list(req.poses), req.circular, req.blend, profile is Profile.LSPB_EXACT,
                      profile in (Profile.CUBIC, Profile.QUINTIC), req.legs, req.span, req.other_way,
                      req.point_names)
    spec = req.duration
    joints = JointPath(path, ik, kin, base, rows, req.tool_offset, req.span, req.between)
    if path.length <= STILL:  # (a rounding error's length is no length)
        return _in_place(req, spec)
    g = _Grid(*joints.on_grid(req.start_q), path)
    g = _Grid(g.s, g.q, g.dq, g.ddq, path, joints.grid_derivatives)
    _singular_points(req, path, g)
    for last in range(CHECK_ROUNDS, 0, -1):
        free, fastest, shortest = _laws(req, path, g)
        try:
            if req.pinned and any(p is not None for p in req.pinned):
                law, asked = _pinned(req, path, g, free, fastest)
            else:
                law, asked = _timed(req, free, fastest, shortest, g)
            checked, failed = law, None
        except LimitError as e:
            checked, failed = fastest, e  # the shortest time is the fastest law's: check it first
        # The law keeps the limits at the grid's points; between them it may cross one, where
        # it runs near a limit: the midpoints where it does join the grid, and all is planned
        # again on it.
        near = _point_needs(checked, g.s, g.dq, g.ddq, req.limits.vmax, req.limits.amax).max() > NEAR_LIMIT
        between = _overshoots(req, joints, g, (checked,)) if near and last > 1 else None
        if between is None:
            if failed is not None:
                raise failed
            break
        g = g.with_points(*between)
    fixed = _fixed(spec, free.duration)
    if not (law is free or (isinstance(law, timelaw.Scaled) and law.law is free and law.factor >= 1)):
        law = _fitted(req, law, g, fixed=fixed)  # (the free law, run as it is or slower, fits already)
    if req.rmrc:
        law = _rmrc_fitted(req, joints, law, rows, kin, fixed)
    for _ in range(12):
        motion, times = _sampled(req, path, joints, law, asked, rows, kin)
        factor = max(max(float(np.max(np.abs(seg.qd) / req.limits.vmax, initial=0.0)),
                         math.sqrt(float(np.max(np.abs(seg.qdd) / req.limits.amax, initial=0.0))))
                     for seg in motion.segments)
        if factor <= 1.0 + LIMIT_RTOL or req.rmrc:
            break
        # Between the grid's points the law may exceed a limit by a little (well under a
        # percent): the samples show it. A free duration is stretched for them; a fixed one
        # (or pinned times) are left to the execution's check, which names the sample.
        if fixed or (req.pinned and any(p is not None for p in req.pinned)):
            break
        law = timelaw.Scaled(law, factor * (1 + 1e-3))
    return motion, times


CHECK_ROUNDS = 4
SINGULAR = 1e-7  # the Jacobian's smallest singular value, relative to its median along the path


def _singular_points(req: CartesianRequest, path: ToolPath, g: _Grid) -> None:
    """A path point at (not near) a singularity of the arm: there the Jacobian loses rank and a
    straight path asks some joint to turn without bound (Craig 7.41). A LimitError, as an
    industrial controller refuses a linear motion through a wrist singularity."""
    if req.rmrc:
        return
    s, _, jac = g.info
    smallest = np.linalg.svd(jac, compute_uv=False)[:, -1]
    median = float(np.median(smallest))
    at = np.flatnonzero(smallest < SINGULAR * median)
    if median > 0 and len(at):
        segment, fraction = path.where(float(s[at[0]]))
        raise LimitError(f"the path meets a singularity of the arm {fraction:.0%} of the way {req.between(segment)}, "
                         "where a straight path would need a joint to turn without bound", req.span,
                         hint="move in joint space (leave out 'linearly'), or start away from the singular "
                              "configuration (for a wrist, joint 5 away from 0)", quantity=Quantity.VELOCITY)
NEAR_LIMIT = 0.97  # a law that needs no more than this of any limit at the grid's points is checked no further


def _overshoots(req: CartesianRequest, joints: JointPath, g: _Grid, laws):
    """The points between the grid's at which one of the laws breaks a limit (the law is planned
    on the grid's points, and between them it may cross a bound), with their q, q', q'': to be
    added to the grid; None where all keep the limits. The points tried are the midpoints of the
    grid's intervals and where the law is at DENSE_TIMES times evenly over its duration (where
    the law is slow, one interval lasts long, and a smooth law's acceleration changes in it)."""
    mids = 0.5 * (g.s[:-1] + g.s[1:])
    for law in laws:
        mids = np.concatenate([mids, law.positions(np.linspace(0.0, law.duration, DENSE_TIMES + 1))])
    mids = np.unique(mids)
    nearest = np.minimum(np.abs(mids - g.s[np.clip(np.searchsorted(g.s, mids) - 1, 0, len(g.s) - 1)]),
                         np.abs(mids - g.s[np.clip(np.searchsorted(g.s, mids), 0, len(g.s) - 1)]))
    mids = mids[nearest > 1e-9 * max(g.path.length, 1e-300)]  # not the grid's own points
    if not len(mids):
        return None
    q, dq, ddq = joints.at(mids, req.start_q)
    vmax, amax = req.limits.vmax, req.limits.amax
    bad = np.zeros(len(mids), bool)
    for law in laws:
        t = law.times_at(mids)
        _, sd, sdd = law.evaluate(t)
        qd = dq * sd[:, None]
        qdd = dq * sdd[:, None] + ddq * (sd * sd)[:, None]
        bad |= np.any(np.abs(qd) > vmax * (1 + LIMIT_RTOL), axis=1) | np.any(np.abs(qdd) > amax * (1 + LIMIT_RTOL), axis=1)
    if not bad.any():
        return None
    return mids[bad], q[bad], dq[bad], ddq[bad]


def _in_place(req: CartesianRequest, spec):
    """A move to where the tool already is: no time, or the duration asked as a pause."""
    duration = spec.value if spec is not None and spec.relation in (Relation.EQ, Relation.GE) else 0.0
    times = sample_times(req.t0, duration, req.rate) if duration > 0 else np.array([req.t0])
    q = np.tile(np.asarray(req.start_q, dtype=float), (len(times), 1))
    zeros = np.zeros_like(q)
    segment = SampledSegment(req.arm, Space.CARTESIAN, req.profile, req.t0, duration, times, q, zeros, zeros.copy(),
                             span=req.span)
    return Motion(req.arm, req.line, Space.CARTESIAN, req.profile, req.t0, duration, (segment,), span=req.span), times


def _margined(limits: Limits) -> tuple[np.ndarray, np.ndarray]:
    return limits.vmax * PLANNING_MARGIN[0], limits.amax * PLANNING_MARGIN[1]


def _laws(req: CartesianRequest, path: ToolPath, g: _Grid, scale: np.ndarray | None = None):
    """(the free law, the time-optimal law, the shortest duration any law of this profile may
    take), each a Sequence over the path's sections (stretches between stops). ``scale`` (per
    grid point, at most 1) slows the law where it is below 1: the limits there are taken times
    scale (velocity) and scale^2 (acceleration)."""
    vmax, amax = _margined(req.limits)
    if scale is not None:
        vmax, amax = vmax * scale[:, None], amax * (scale * scale)[:, None]
    x_bound = None
    if req.speed is not None:
        with np.errstate(divide="ignore"):
            x_bound = np.where(g.tool_rate > 0, req.speed**2 / np.maximum(g.tool_rate, 1e-300) ** 2, np.inf)
    stops = path.points[list(path.stops)]
    free, fastest = [], []
    for a, b in zip(stops[:-1], stops[1:]):
        part = g.section(a, b)
        s = g.s[part] - g.s[part][0]
        if len(s) < 2 or s[-1] <= 0:
            continue
        bound = None if x_bound is None else x_bound[part]
        v_part, a_part = (vmax[part], amax[part]) if scale is not None else (vmax, amax)
        law, _ = timelaw.fastest(s, g.dq[part], g.ddq[part], v_part, a_part, bound)
        fastest.append(law)
        if req.profile in (Profile.CUBIC, Profile.QUINTIC):
            shape = timelaw.rest_to_rest(req.profile.value, float(s[-1]), 1.0)
            need = _peak_need(shape, s, g.dq[part], g.ddq[part], v_part, a_part, bound)
            free.append(timelaw.Scaled(shape, need * (1 + 1e-12)))
        elif req.profile is Profile.TIME_OPTIMAL:
            free.append(law)
        else:
            free.append(_smooth(law, s, g.dq[part], g.ddq[part], v_part, a_part, bound))
    free_law, fastest_law = timelaw.Sequence(free), timelaw.Sequence(fastest)
    shortest = free_law.duration if req.profile in (Profile.CUBIC, Profile.QUINTIC) else fastest_law.duration
    return free_law, fastest_law, shortest


SMOOTH_ROUNDS = 6
SMOOTH_SLACK = 1.01  # a smoothed law that needs no more than this is stretched, not planned again


def _smooth(law: timelaw.Pieces, s, dq, ddq, vmax, amax, bound):
    """The time-optimal law, box-filtered: where the average runs faster than the limits allow
    (braking into a corner, the filter's average lies above the dip), the time-optimal law is
    planned again with the limits there lowered by what the smoothed law exceeds them by, a few
    rounds; what is left is taken off by stretching the whole law."""
    scale = np.ones(len(s))
    width = SMOOTHING * law.duration
    vmax, amax = np.broadcast_to(vmax, dq.shape), np.broadcast_to(amax, dq.shape)
    smooth = timelaw.Smoothed(law, width)
    need = _point_needs(smooth, s, dq, ddq, vmax, amax, bound)
    for _ in range(SMOOTH_ROUNDS):
        if need.max() <= SMOOTH_SLACK:
            break
        scale = scale / np.maximum(need, 1.0) ** 1.5
        fast, _ = timelaw.fastest(s, dq, ddq, vmax * scale[:, None], amax * (scale * scale)[:, None], bound)
        smooth = timelaw.Smoothed(fast, width)
        need = _point_needs(smooth, s, dq, ddq, vmax, amax, bound)
    peak = max(float(need.max()), _peak_need(smooth, s, dq, ddq, vmax, amax, bound, grid=False))
    return timelaw.Scaled(smooth, max(peak, 1.0) * (1 + 1e-12))


DENSE_TIMES = 1024  # times per stretch of path at which a smooth law is checked too


def _peak_need(law, s, dq, ddq, vmax, amax, bound=None, grid: bool = True) -> float:
    """The stretch ``law`` needs (may be below 1), at the grid's points and at DENSE_TIMES
    times evenly over its duration: where the law is slow, one interval of the grid lasts long
    and a smooth law's acceleration changes within it. Between grid points q' and q'' are
    interpolated linearly (their error is what the planning margin is for)."""
    peak = float(_point_needs(law, s, dq, ddq, vmax, amax, bound).max()) if grid else 0.0
    t = np.linspace(0.0, law.duration, DENSE_TIMES + 1)
    at, sd, sdd = law.evaluate(t)
    k = clip(np.searchsorted(s, at, side="right") - 1, 0, len(s) - 2)
    h = s[k + 1] - s[k]
    weight = clip((at - s[k]) / np.where(h > 0, h, 1.0), 0.0, 1.0)[:, None]

    def between(values):  # linear interpolation of the rows at the grid points, all columns at once
        return values[k] + weight * (values[k + 1] - values[k])

    dqi, ddqi = between(dq), between(ddq)
    vmax, amax = np.asarray(vmax), np.asarray(amax)
    if vmax.ndim == 2:  # limits per grid point
        vmax, amax = between(vmax), between(amax)
    qd, qdd = dqi * sd[:, None], dqi * sdd[:, None] + ddqi * (sd * sd)[:, None]
    need = np.maximum(np.max(np.abs(qd) / vmax, axis=1), np.sqrt(np.max(np.abs(qdd) / amax, axis=1)))
    if bound is not None:
        need = np.maximum(need, np.sqrt(sd * sd / np.interp(at, s, bound)))
    return max(peak, float(need.max()))


def _point_needs(law, s, dq, ddq, vmax, amax, x_bound=None) -> np.ndarray:
    """Per grid point, the stretch ``law`` needs there (1 or less where it fits)."""
    _, sd, sdd = law.evaluate(law.times_at(s))
    qd = dq * sd[:, None]
    qdd = dq * sdd[:, None] + ddq * (sd * sd)[:, None]
    need = np.maximum(np.max(np.abs(qd) / vmax, axis=1), np.sqrt(np.max(np.abs(qdd) / amax, axis=1)))
    if x_bound is not None:
        need = np.maximum(need, np.sqrt(sd * sd / x_bound))
    return need


def _need(law: timelaw.Law, s, dq, ddq, vmax, amax, t0: float, x_bound=None) -> tuple[float, Violation | None]:
    """The uniform stretch ``law`` needs to keep the joints within vmax, amax at the grid
    points s (and the tool within its speed), and the worst violation (program time)."""
    t = law.times_at(s)
    _, sd, sdd = law.evaluate(t)
    qd = dq * sd[:, None]
    qdd = dq * sdd[:, None] + ddq * (sd * sd)[:, None]
    factor, violation = worst(sampled_needs(qd, qdd, t + t0, vmax, amax))
    if x_bound is not None:
        speed_need = float(np.max(np.sqrt(np.maximum(sd * sd, 0.0) / x_bound)))
        factor = max(factor, speed_need)
    return factor, violation


def _fixed(spec, free_duration: float) -> bool:
    """Whether the duration is fixed by a clause (`=`, or a `<=` the free law does not meet)."""
    if spec is None or spec.relation is None:
        return False
    return spec.relation is Relation.EQ or (spec.relation is Relation.LE and free_duration > spec.value)


def _timed(req: CartesianRequest, free, fastest, shortest: float, g: _Grid):
    """The law the duration clause asks for, and the duration asked (for the stretch)."""
    spec = req.duration
    if spec is None or spec.relation is None:
        return free, free.duration
    total = spec.value
    if total <= 0 and spec.relation is not Relation.GE:
        raise LimitError(f"with duration {spec.relation.value} 0 s the tool has no time to move "
                         f"{req.between(0) if len(req.poses) == 2 else 'along its path'}", spec.span or req.span,
                         hint=f"allow it time: `with duration >= {ceil_ms(shortest):.3f}*seconds`, or leave "
                              "the duration to the planner")
    if spec.relation is Relation.GE:
        return (free if free.duration >= total else timelaw.Scaled(free, total / free.duration, total)), total
    if spec.relation is Relation.LE and free.duration <= total:
        return free, total
    if total >= free.duration * (1 - 1e-12):
        return timelaw.Scaled(free, total / free.duration, total), total
    if total >= shortest * (1 - 1e-12) and req.profile not in (Profile.CUBIC, Profile.QUINTIC):
        return timelaw.Scaled(fastest, total / fastest.duration, total), total
    # The error names what breaks when the motion's own law is squeezed into the time asked.
    law = timelaw.Scaled(free, total / free.duration)
    vmax, amax = req.limits.vmax, req.limits.amax
    _, violation = _need(law, g.s, g.dq, g.ddq, vmax, amax, req.t0)
    if violation is None:  # within the limits at the grid's points, but not within the margin
        _, violation = _need(law, g.s, g.dq, g.ddq, *_margined(req.limits), req.t0)
        raise limit_error(req, violation, shortest, g.info, margin=PLANNING_MARGIN)
    raise limit_error(req, violation, shortest, g.info)


PIN_ROUNDS = 40
PIN_TOLERANCE = 1e-7  # relative: then the law's clock is warped to the times exactly


def _pinned(req: CartesianRequest, path: ToolPath, g: _Grid, free, fastest):
    """`where duration = T`: the segment that ends at that via point takes T (the tool passes
    the via point, or the middle of its blend, at T); the other segments keep their free times,
    or share what a duration clause leaves in proportion to them. Each segment's law is slowed
    by lowering the limits on it (velocity times lambda, acceleration times lambda^2, lambda <= 1)
    until its time is what is wanted, so the one law stays within the limits and continuous;
    a segment that would need lambda > 1 cannot be that fast: a LimitError with the time that
    fits. The law is the time-optimal one of those limits (the smooth law's times do not change
    continuously with them)."""
    pins = np.array([np.nan if p is None else p for p in req.pinned], float)
    pinned = ~np.isnan(pins)
    lengths = np.diff(path.points)
    for k in np.flatnonzero(pinned & (pins <= 0) & (lengths > 0)):
        what = req.point_names[k + 1] if k + 1 < len(req.point_names) else f"path point {k + 1}"
        raise LimitError(f"`where duration = 0 s` gives the tool no time to move {req.between(int(k))}",
                         req.point_spans[k + 1] if k + 1 < len(req.point_spans) else req.span,
                         hint=f"give the segment that ends at {what} some time, or leave its duration to the planner")
    base = np.diff(free.times_at(path.points))
    spec = req.duration
    wanted = base.copy()
    asked = float(free.duration)
    if spec is not None and spec.relation is not None:
        asked = spec.value
        rest = spec.value - float(np.nansum(pins))
        fits = spec.relation is Relation.EQ or (spec.relation is Relation.LE and free.duration > spec.value) \
            or (spec.relation is Relation.GE and free.duration < spec.value)
        if fits and (~pinned).any():
            if rest <= 0:
                raise PlanningError(f"the pinned durations take {np.nansum(pins):.6g} s, which leaves no time of "
                                    f"the {spec.value:.6g} s for the other segments", spec.span or req.span,
                                    hint="shorten the `where duration`s or lengthen the motion")
            wanted[~pinned] = base[~pinned] / base[~pinned].sum() * rest
    else:
        fits = False
    if not fits:
        wanted[~pinned] = np.nan  # free: as fast as the limits and the pinned segments allow
    wanted[pinned] = pins[pinned]
    segment = clip(np.searchsorted(path.points, g.s, side="right") - 1, 0, len(base) - 1)
    given = ~np.isnan(wanted)
    lam = np.ones(len(base))
    lam[given] = np.minimum(base[given] / np.maximum(wanted[given], 1e-300), 1.0)
    law = free
    for _ in range(PIN_ROUNDS):
        # The time-optimal law of the lowered limits: its times change continuously with them.
        law = _laws(req, path, g, lam[segment])[1]
        times = np.diff(law.times_at(path.points))
        error = np.where(given, times / np.where(given, wanted, 1.0) - 1.0, 0.0)
        if np.all(np.abs(error) <= PIN_TOLERANCE) or np.all((np.abs(error) <= PIN_TOLERANCE) | (lam >= 1.0)):
            break
        lam = np.where(given, np.minimum(lam * (1.0 + error), 1.0), 1.0)
    times = np.diff(law.times_at(path.points))
    wanted = np.where(given, wanted, times)
    slow = times > wanted * (1 + 1e-6)
    if slow.any():
        k = int(np.flatnonzero(slow)[0])
        fits = ceil_ms(times[k])
        what = req.between(k)
        # the joint that binds there: the fastest law, made that fast, shows it
        fastest_times = np.diff(fastest.times_at(path.points))
        trial = timelaw.Scaled(fastest, wanted[k] / fastest_times[k]) if fastest_times[k] > 0 else fastest
        _, violation = _need(trial, g.s, g.dq, g.ddq, req.limits.vmax, req.limits.amax, req.t0)
        joint = f"joint {violation.joint + 1} of {req.arm} would exceed its {violation.quantity.value} limit" \
            if violation is not None else "the arm cannot move that fast"
        span = req.point_spans[k + 1] if k + 1 < len(req.point_spans) else req.span
        raise LimitError(f"the segment {what} cannot take {wanted[k]:.6g} s: {joint}; it needs at least "
                         f"{times[k]:.6g} s", span, hint=f"give it `where duration = {fits:.3f}*seconds` or more",
                         joint=None if violation is None else violation.joint,
                         quantity=None if violation is None else violation.quantity)
    try:
        return timelaw.Warped(law, law.times_at(path.points), wanted), asked
    except ValueError:
        raise PlanningError("the `where duration`s cannot be met with a continuous velocity", req.span) from None


def _fitted(req: CartesianRequest, law, g: _Grid, fixed: bool):
    """The law checked on the grid against the limits themselves: a fixed duration that breaks
    one is a LimitError; a free one is stretched uniformly until it fits."""
    vmax, amax = req.limits.vmax, req.limits.amax
    factor, violation = _need(law, g.s, g.dq, g.ddq, vmax, amax, req.t0)
    if factor <= 1.0 + LIMIT_RTOL:
        return law
    if fixed or (req.pinned and any(p is not None for p in req.pinned)):
        raise limit_error(req, violation, law.duration * factor, g.info, pinned=not fixed)
    return timelaw.Scaled(law, factor * (1 + 1e-9))


def _rmrc_samples(req: CartesianRequest, joints: JointPath, law, rows: slice, kin):
    times = sample_times(req.t0, law.duration, req.rate)
    s = law.evaluate(times - req.t0)[0]
    state = joints.local(s)
    q = rmrc(kin, times, state.rot, state.pos, req.start_q, req.home, rows)
    qd = np.gradient(q, times, axis=0, edge_order=2) if len(times) > 2 else np.zeros_like(q)
    qdd = np.gradient(qd, times, axis=0, edge_order=2) if len(times) > 2 else np.zeros_like(q)
    return times, q, qd, qdd


def _rmrc_fitted(req: CartesianRequest, joints: JointPath, law, rows: slice, kin, fixed: bool):
    """RMRC integrates at the samples, and a redundant arm's null-space motion adds to its
    rates: its samples are checked, and a free duration stretched (at most 10 times) until they
    fit; so RMRC's verdict, unlike IK's, depends on the path-update rate."""
    for _ in range(10):
        times, _, qd, qdd = _rmrc_samples(req, joints, law, rows, kin)
        factor, violation = worst(sampled_needs(qd, qdd, times, req.limits.vmax, req.limits.amax))
        if factor <= 1.0 + LIMIT_RTOL:
            return law
        if fixed:
            raise limit_error(req, violation, law.duration * factor, joints.grid_derivatives)
        law = timelaw.Scaled(law, factor * 1.002)
    return law


def _sampled(req: CartesianRequest, path: ToolPath, joints: JointPath, law, asked: float, rows: slice, kin):
    duration = law.duration
    if req.budget is not None:
        req.budget(duration)
    times = sample_times(req.t0, duration, req.rate)
    s, sd, sdd = law.evaluate(times - req.t0)
    if req.rmrc:
        times, q, qd, qdd = _rmrc_samples(req, joints, law, rows, kin)
    else:
        q, dq, ddq = joints.at(s, req.start_q)
        qd = dq * sd[:, None]
        qdd = dq * sdd[:, None] + ddq * (sd * sd)[:, None]
        at_rest = np.abs(sd) <= 1e-12 * max(path.length, 1e-300) / max(duration, 1e-300)
        qd[at_rest] = 0.0  # the ends and the stops: at rest exactly, not by rounding
        qd[0] = qd[-1] = 0.0
        _joints_target(req, q[-1])
    bounds = req.t0 + law.times_at(path.points)
    bounds[0], bounds[-1] = req.t0, req.t0 + duration
    segments = []
    for i, (a, b) in enumerate(zip(bounds[:-1], bounds[1:])):
        mask = (times >= a - 1e-9) & (times <= b + 1e-9)
        span = req.point_spans[i + 1] if i + 1 < len(req.point_spans) else req.span
        segments.append(SampledSegment(req.arm, Space.CARTESIAN, req.profile, float(a), float(b - a), times[mask],
                                       q[mask], qd[mask], qdd[mask], span=span))
    stretch = duration / asked if asked > 0 else 1.0
    notes = motion_notes(req, path, duration, asked, law, joints.grid_derivatives)
    motion = Motion(req.arm, req.line, Space.CARTESIAN, req.profile, req.t0, duration, tuple(segments),
                    stretch=stretch, notes=tuple(notes), span=req.span)
    return motion, times


def _joints_target(req: CartesianRequest, reached: np.ndarray) -> None:
    """A joints(...) target must be reached in that configuration, not just at its tool pose."""
    if req.target_joints is None:
        return
    if np.max(np.abs(reached - req.target_joints)) > 1e-6:
        raise BranchSwitch("the straight path reaches the target's tool pose in another configuration than "
                           "the joints(...) asked for", req.span,
                           hint="move in joint space (leave out 'linearly') to reach that configuration")
