"""Joint-space motion: path points and a profile -> a :class:`~almove.planning.plan.Motion`.

The planning policy of docs/motion.md ("Profiles", "Durations"):

1. Each segment's *minimum time* is the slowest joint's minimum-time trapezoid under the limits
   (seeds/000). Segments pinned by ``where duration`` keep their time; the rest of the motion's
   duration is split over the others in proportion to their minimum times. Without a duration
   clause the motion takes the sum of the minimum times (the default speed).
2. The profile is built with those segment times, and its exact extreme velocities and
   accelerations (polynomial roots, not samples) are compared with the limits. A free duration
   (none, ``>=``) is stretched, free segments by the same factor, until the motion fits: the
   stretch is reported. A fixed duration (``=``, a binding ``<=``) that would break a limit is a
   :class:`~almove.errors.LimitError` naming the joint, the time, the value and the bound, and
   suggesting the duration that fits.
3. Position limits cannot be met by stretching time (the path keeps its shape), so an overshoot
   of a position limit between path points is an error either way.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, replace

import numpy as np

from ..errors import LimitError, PlanningError, Quantity
from .plan import JointPieces, Motion, Profile, Segment, derivative, polynomial_ranges
from .profiles import lspb, piecewise, trapezoid
from .profiles.polynomial import CUBIC_PEAKS, QUINTIC_PEAKS, cubic, quintic, rest_to_rest_time
from .profiles.via_velocities import continuous_acceleration, heuristic
from ..execution.limits import LIMIT_RTOL, Violation as _Violation, position_slack, worst
from .request import JointMotionRequest, Limits, Relation

#: The profiles whose single segment is one rest-to-rest polynomial, and its peaks.
_REST_TO_REST = {Profile.SPLINE: CUBIC_PEAKS, Profile.CUBIC: CUBIC_PEAKS, Profile.QUINTIC: QUINTIC_PEAKS}
MAX_STRETCHES = 60


@dataclass
class _Built:
    segments: list[Segment]
    durations: np.ndarray
    infeasible: lspb.Infeasible | None = None  # blends that do not fit these segment times

    @functools.cached_property
    def flat(self) -> _Flat:
        return _Flat.of(self)


def minimum_times(points: np.ndarray, limits: Limits) -> np.ndarray:
    """Per segment: the slowest joint's minimum-time rest-to-rest trapezoid [s]."""
    deltas = np.diff(points, axis=0)
    return np.max(trapezoid.minimum_time(deltas, limits.vmax, limits.amax), axis=1)


def plan_joint_motion(req: JointMotionRequest) -> Motion:
    """Plan a joint-space motion; raises LimitError or PlanningError when it cannot be done."""
    if req.profile in (Profile.POLY434, Profile.POLY353):
        deltas = np.abs(np.diff(req.points, axis=0)).max(axis=1)
        if np.any(deltas == 0):
            which = ("lift-off point is the start", "set-down point is the lift-off point",
                     "target is the set-down point")[int(np.argmax(deltas == 0))]
            raise PlanningError(f"a {req.profile.value} motion needs three stretches of motion, but its {which}",
                                req.span, hint="give a departure and an approach that move the tool")
    else:
        req = _without_repeats(req)
    if req.profile is Profile.TIME_OPTIMAL:
        if not np.any(np.diff(req.points, axis=0)):
            req = replace(req, profile=Profile.TRAPEZOID)  # nowhere to go: as any profile does
        else:
            from .optimal import plan_time_optimal

            return plan_time_optimal(req)
    if req.profile in (Profile.TRAPEZOID, Profile.LSPB, Profile.LSPB_EXACT):
        # A cruise rate or a blend acceleration of their own sets these profiles' minimum times.
        minimum = minimum_times(req.points, req.limits.bounded(req.cruise, req.blend))
    else:
        minimum = minimum_times(req.points, req.limits)
    durations, fixed, fastest = _initial_durations(req, minimum)
    reference = float(durations.sum())  # the stretch is reported against the minimum times
    peaks = _REST_TO_REST.get(req.profile)
    if req.duration.relation is None and req.segments == 1 and peaks and not req.via_velocities \
            and all(p is None for p in req.pinned):
        # One rest-to-rest polynomial: the time _fit's stretch would find, in closed form (and
        # checked there like any other).
        durations = np.maximum(durations, rest_to_rest_time(peaks, req.points[1] - req.points[0],
                                                            req.limits.vmax, req.limits.amax))
    if fastest and req.segments > 1:
        balanced = _balance(req, durations)
        if req.duration.relation is Relation.GE and balanced.sum() < req.duration.value:
            balanced = _scaled_to(req, balanced, req.duration.value)  # at least what was asked
        try:
            return _planned(req, balanced, fixed)
        except LimitError as e:
            if e.quantity is not Quantity.POSITION:
                raise
            # Times balanced for speed bent the path past a position limit: the proportional
            # split may not.
    try:
        return _planned(req, durations, fixed, reference)
    except LimitError as e:
        if not (fixed and req.segments > 1) or e.suggestion is None:
            raise
        # The split in proportion to the minimum times breaks a limit: the segment times of the
        # minimum-time motion, scaled to the duration asked, may not (they fit for any duration
        # at least as long as that motion).
        pinned = np.array([np.nan if p is None else p for p in (req.pinned or [None] * req.segments)])
        start = np.where(np.isnan(pinned), minimum, pinned)
        try:
            fastest = _fit(req, _balance(req, start), fixed=False).durations
        except (LimitError, PlanningError):
            raise e from None
        asked = req.duration.value
        if fastest.sum() > asked * (1 + 1e-12):
            v = _Violation(e.joint, e.time, e.value, e.bound, e.quantity)
            raise _limit_error(req, v, min(e.suggestion, _round_up_ms(float(fastest.sum())))) from None
        return _planned(req, _scaled_to(req, fastest, asked), fixed)


def _planned(req: JointMotionRequest, durations: np.ndarray, fixed: bool,
             reference: float | None = None) -> Motion:
    """The motion with these segment times, stretched to fit the limits as policy allows; its
    stretch is measured from ``reference`` [s] (default: the times given)."""
    asked = float(durations.sum()) if reference is None else reference
    built = _fit(req, durations, fixed)
    if req.duration.relation is Relation.LE and built.durations.sum() > req.duration.value * (1 + 1e-12):
        # The default speed fitted the bound, but the profile had to be slowed past it.
        _fit(req, _scaled_to(req, built.durations, req.duration.value), fixed=True)
    _check_positions(req, built)
    total = float(built.durations.sum())
    if fixed and req.duration.relation is not None:
        total = req.duration.value  # exactly what was asked, not the float sum of its parts
    stretch = total / asked if asked > 0 else 1.0
    notes = ()
    if stretch > 1.0 + 1e-6 and req.duration.relation is not None:
        # Without a duration clause the motion simply takes its minimum time: nothing to report.
        notes = (f"stretched {stretch:.3f}x to stay within the joint limits",)
    return Motion(req.arm, req.line, req.space, req.profile, req.t0, total, tuple(built.segments),
                  stretch=stretch, notes=notes, span=req.span, target=req.points[-1].copy())


def _without_repeats(req: JointMotionRequest) -> JointMotionRequest:
    """Drop path points equal to the one before them (a via point where the arm already is),
    unless `where duration` or `where velocity` is given there."""
    points = req.points
    pinned = list(req.pinned or [None] * req.segments)
    keep = [0] + [i for i in range(1, len(points))
                  if not np.array_equal(points[i], points[i - 1]) or pinned[i - 1] is not None
                  or i in req.via_velocities]
    if len(keep) == len(points):
        return req
    if len(keep) == 1:
        keep.append(len(points) - 1)  # a move to where the arm is: one segment of no motion
    renumber = {old: new for new, old in enumerate(keep)}
    return replace(req, points=points[keep], pinned=tuple(pinned[i - 1] for i in keep[1:]),
                   via_velocities={renumber[i]: v for i, v in req.via_velocities.items() if i in renumber},
                   point_spans=tuple(req.point_spans[i] for i in keep if i < len(req.point_spans)))


def _fit(req: JointMotionRequest, durations: np.ndarray, fixed: bool) -> _Built:
    """Build the profile with these segment times and stretch the free ones until every joint is
    within its limits; a fixed duration that does not fit, or a pinned segment that is too short
    for its own motion, is an error."""
    built = _build(req, durations)
    history: list[float] = []
    worst = None
    for _ in range(MAX_STRETCHES):
        factor, worst = _excess(req, built)
        if factor <= 1.0 + LIMIT_RTOL:
            return built
        segment = _segment_at(built, worst.time)
        pinned = bool(req.pinned) and segment < len(req.pinned) and req.pinned[segment] is not None
        stalled = len(history) >= 3 and factor > history[-3] * 0.999
        if pinned and (fixed or stalled):
            # Stretching the free segments does not help a segment whose own time is too short.
            raise _pinned_error(req, segment, worst)
        if fixed:
            raise _limit_error(req, worst, _suggest_duration(req, durations))
        history.append(factor)
        durations = _stretch(req, durations, factor)
        built = _build(req, durations)
    segment = _segment_at(built, worst.time)
    if req.pinned and segment < len(req.pinned) and req.pinned[segment] is not None:
        raise _pinned_error(req, segment, worst)
    raise PlanningError("the motion could not be fitted to the joint limits by stretching it", req.span)


def _segment_at(built: _Built, t: float) -> int:
    starts = np.array([s.t0 for s in built.segments]) if built.segments else np.zeros(1)
    return max(int(np.searchsorted(starts, t + 1e-12, side="right")) - 1, 0)


def _scaled_to(req: JointMotionRequest, durations: np.ndarray, total: float) -> np.ndarray:
    """The free segments scaled so that the whole takes ``total``."""
    pinned = np.array([p is not None for p in (req.pinned or [None] * req.segments)])
    free_total = durations[~pinned].sum()
    budget = total - durations[pinned].sum()
    if free_total <= 0 or budget <= 0:
        return durations * (total / durations.sum())
    return np.where(pinned, durations, durations * budget / free_total)


def _pinned_error(req: JointMotionRequest, segment: int, v) -> LimitError:
    unit = req.limits.units[v.joint]
    per = v.quantity.per
    pinned = req.pinned[segment]
    what = f"via point {segment + 1}" if segment + 1 < req.segments else "the target"
    quantity = v.quantity
    value = f" {quantity.with_article} of {v.value:.6g} {unit}{per}" if v.bound else f" {quantity.with_article} above its limit"
    bound = f", above its limit of {v.bound:.6g} {unit}{per}" if v.bound else ""
    return LimitError(f"`where duration = {pinned:.6g} s` on {what} is too short: joint {v.joint + 1} of "
                      f"{req.arm} would reach{value} at t = {v.time:.6g} s{bound}",
                      req.point_spans[segment + 1] if segment + 1 < len(req.point_spans) else req.span,
                      hint="give that segment more time", joint=v.joint, time=v.time, value=v.value,
                      bound=v.bound, quantity=quantity)


# --- durations -----------------------------------------------------------------------------


def _initial_durations(req: JointMotionRequest, minimum: np.ndarray) -> tuple[np.ndarray, bool, bool]:
    """Segment durations before any stretch, whether the total is fixed, and whether the motion
    is to take its minimum time (no clause, or one the minimum time already meets)."""
    pinned = np.array([np.nan if p is None else p for p in (req.pinned or [None] * req.segments)],
                      dtype=float)
    free = np.isnan(pinned)
    durations = np.where(free, minimum, pinned)
    natural = float(durations.sum())
    relation, asked = req.duration.relation, req.duration.value
    if relation is None:
        return durations, False, True
    if relation is Relation.LE and natural <= asked:
        return durations, False, True  # the default speed is fast enough; it may still be stretched up to `asked`
    if relation is Relation.GE and natural >= asked:
        return durations, False, True
    pinned_total = float(np.nansum(pinned))
    budget = asked - pinned_total
    moving = free & (minimum > 0)
    if free.any() and budget <= 0 and moving.any() and not np.any(pinned > 0):
        raise PlanningError(f"with duration {relation.value} {asked:.6g} s the arm has no time to move, but "
                            f"this motion moves its joints", req.duration.span,
                            hint="give the motion time to move (only a move to where the arm already is "
                                 "takes 0 s)")
    if free.any() and budget <= 0 and moving.any():
        raise PlanningError(f"the via points' `where duration` add up to {pinned_total:.6g} s, which "
                            f"leaves nothing of the motion's {asked:.6g} s for the other segments",
                            req.duration.span)
    if not free.any() and relation is Relation.EQ and abs(pinned_total - asked) > 1e-9 * max(1.0, asked):
        raise PlanningError(f"every segment is pinned by `where duration` ({pinned_total:.6g} s in all), "
                            f"so the motion cannot take {asked:.6g} s", req.duration.span)
    weights = np.where(free, minimum, 0.0)
    if weights.sum() > 0:
        durations = np.where(free, budget * weights / weights.sum(), pinned)
    else:  # nothing moves in the free segments: share the time equally
        count = max(int(free.sum()), 1)
        durations = np.where(free, budget / count, pinned)
    return durations, relation in (Relation.EQ, Relation.LE), False


BALANCE_ROUNDS = 40


def _balance(req: JointMotionRequest, durations: np.ndarray) -> np.ndarray:
    """Segment times toward the motion's minimum time: each free segment is scaled by what its
    own peaks need, need_i = max over its joints of |qd| / vmax and sqrt(|qdd| / amax) (a
    segment k times longer has rates 1/k and accelerations 1/k^2 as large), until every segment
    has a limit it just meets. The via velocities change with the times, so this is repeated;
    of the rounds, the one that is shortest once scaled uniformly to fit is kept, and scaled
    (free segments only when some are pinned: then the stretch is left to _fit)."""
    pinned = np.array([p is not None for p in (req.pinned or [None] * req.segments)])
    if pinned.all():
        return durations
    best, best_total, best_worst = durations, math.inf, 1.0
    floor = 0.01 * durations  # no segment is squeezed to nothing
    for _ in range(BALANCE_ROUNDS):
        try:
            built = _build(req, durations)
        except np.linalg.LinAlgError:
            break
        if built.infeasible is not None:
            break
        need = _segment_needs(req, built)
        worst = float(need.max())
        if worst <= 0:
            break
        total = float(np.where(pinned, durations, durations * worst).sum())
        if total < best_total:
            best, best_total, best_worst = durations, total, worst
        moving = ~pinned & (need > 0)
        if np.all(np.abs(need[moving] - 1.0) < 1e-3):
            break
        durations = np.where(moving, np.maximum(durations * np.clip(need, 0.25, 4.0), floor), durations)
    if pinned.any():
        return best
    return best * best_worst  # every segment as fast as the one that binds allows


def _segment_needs(req: JointMotionRequest, built: _Built) -> np.ndarray:
    """Per segment, the factor its time must be scaled by so that its largest rate or
    acceleration (relative to the limits) just meets its limit."""
    flat = built.flat
    need = np.zeros(len(built.segments))
    for _, piece_need, _, _, _ in _piece_needs(req, flat):
        np.maximum.at(need, flat.segment, piece_need)
    return need


def _stretch(req: JointMotionRequest, durations: np.ndarray, factor: float) -> np.ndarray:
    """Free segments longer by ``factor`` (pinned ones keep their time). A `<=` bound that the
    stretch would cross is reported by the caller on the next round."""
    pinned = np.array([p is not None for p in (req.pinned or [None] * req.segments)])
    out = np.where(pinned, durations, durations * factor)
    if pinned.all():
        out = durations * factor
    return out


def _suggest_duration(req: JointMotionRequest, durations: np.ndarray) -> float:
    """The shortest total duration that fits, rounded up to the millisecond: stretch until it
    fits, then bisect between the duration asked and that one (free segments scaled alike)."""
    def fits(total: float) -> bool:
        built = _build(req, _scaled_to(req, durations, total))
        return _excess(req, built)[0] <= 1.0 + LIMIT_RTOL

    low = float(durations.sum())
    high = low
    for _ in range(MAX_STRETCHES):
        built = _build(req, _scaled_to(req, durations, high))
        factor, _ = _excess(req, built)
        if factor <= 1.0 + LIMIT_RTOL:
            break
        high *= max(factor, 1.01)
    for _ in range(40):
        middle = 0.5 * (low + high)
        if fits(middle):
            high = middle
        else:
            low = middle
        if high - low < 1e-6 * high:
            break
    suggestion = _round_up_ms(high)
    while not fits(suggestion):  # the millisecond below the bisection's end may be just short
        suggestion += 1e-3
    return suggestion


# --- limits --------------------------------------------------------------------------------


def _blend_for_cruise(req: JointMotionRequest, duration: float, start=None, end=None) -> np.ndarray:
    """Per joint, the blend acceleration with which the leading joint (the largest |d|/V)
    cruises at V and every joint shares its blend time: t_b = T - |d|/V, a_j = v_j / t_b with
    v_j = d_j / (T - t_b) (Niku's LSPB, seeds/002 example 5.4)."""
    start = req.points[0] if start is None else start
    end = req.points[-1] if end is None else end
    d = np.abs(end - start)
    cruise = np.broadcast_to(req.cruise, d.shape)
    lead = int(np.argmax(d / cruise))
    if d[lead] == 0:
        return req.limits.amax
    blend_time = duration - d[lead] / cruise[lead]
    if blend_time <= 0:
        raise PlanningError(f"joint {lead + 1} of {req.arm} cannot cover {d[lead]:.6g} {req.limits.units[lead]} "
                            f"in {duration:.6g} s at a cruise of {cruise[lead]:.6g} {req.limits.units[lead]}/s",
                            req.span, hint="raise the velocity or allow more time")
    if blend_time > duration / 2:
        raise PlanningError(f"a cruise of {cruise[lead]:.6g} {req.limits.units[lead]}/s is more than joint "
                            f"{lead + 1} of {req.arm} can reach in {duration:.6g} s (at most "
                            f"{2 * d[lead] / duration:.6g} {req.limits.units[lead]}/s)", req.span,
                            hint="lower the velocity or shorten the motion")
    speeds = d / (duration - blend_time)
    return np.where(d > 0, speeds / blend_time, req.limits.amax)


@dataclass(frozen=True)
class _Flat:
    """Every piece of every joint of a built motion, in one table: piece k is joint ``joint[k]``
    of segment ``segment[k]``, from program time ``t0[k]`` for ``length[k]`` seconds."""

    coeffs: np.ndarray  # (K, NCOEF)
    length: np.ndarray
    joint: np.ndarray
    segment: np.ndarray
    t0: np.ndarray

    @staticmethod
    def of(built: _Built) -> _Flat:
        pieces = [(i, j, p) for i, seg in enumerate(built.segments) for j, p in enumerate(seg.joints)]
        counts = np.array([len(p.starts) for _, _, p in pieces])
        starts = np.concatenate([p.starts for _, _, p in pieces])
        segment = np.repeat([i for i, _, _ in pieces], counts)
        durations = np.array([seg.duration for seg in built.segments])[segment]
        ends = np.append(starts[1:], 0.0)
        last = np.cumsum(counts) - 1  # each joint's last piece ends with its segment
        ends[last] = durations[last]
        t0 = np.array([seg.t0 for seg in built.segments])[segment] + starts
        return _Flat(np.concatenate([p.coeffs for _, _, p in pieces]), ends - starts,
                     np.repeat([j for _, j, _ in pieces], counts), segment, t0)

    @functools.cached_property
    def ranges(self) -> tuple[np.ndarray, ...]:
        """Per piece, (lowest, highest, where lowest, where highest) of q, qd and qdd (each
        3 x K, times since the piece's start), from one call for all three."""
        velocity = derivative(self.coeffs)
        rows = np.concatenate([self.coeffs, velocity, derivative(velocity)])
        return tuple(r.reshape(3, -1) for r in polynomial_ranges(rows, np.tile(self.length, 3)))

    def peaks(self) -> tuple[np.ndarray, np.ndarray]:
        """Per piece, the largest |qd| and |qdd| (2 x K) and the program times of them."""
        low, high, t_low, t_high = (r[1:] for r in self.ranges)
        upper = np.abs(high) >= np.abs(low)
        return np.where(upper, np.abs(high), np.abs(low)), self.t0 + np.where(upper, t_high, t_low)


def _excess(req: JointMotionRequest, built: _Built) -> tuple[float, _Violation | None]:
    """The factor by which time must stretch to bring every joint within its velocity and
    acceleration limits (1 if it already fits), and the worst violation."""
    if built.infeasible is not None:
        e = built.infeasible
        accel = float((req.limits.amax if req.blend is None else req.blend)[e.joint])
        factor = max(e.factor, 1.0 + 1e-6)  # blends that do not fit never pass as fitting
        return factor, _Violation(e.joint, req.t0, accel * factor ** 2, accel, Quantity.ACCELERATION)
    flat = built.flat
    return worst((name, peak, when, flat.joint, bound) for name, _, peak, when, bound in _piece_needs(req, flat))


def _piece_needs(req: JointMotionRequest, flat: _Flat):
    """Per limit kind: (kind, the factor each piece's time must be scaled by to just meet it,
    the peak, its time, the bound). Velocity scales as 1/stretch, acceleration as 1/stretch^2."""
    (v_peak, a_peak), (v_when, a_when) = flat.peaks()
    vmax, amax = req.limits.vmax[flat.joint], req.limits.amax[flat.joint]
    yield Quantity.VELOCITY, v_peak / vmax, v_peak, v_when, vmax
    yield Quantity.ACCELERATION, np.sqrt(a_peak / amax), a_peak, a_when, amax


def _limit_error(req: JointMotionRequest, v: _Violation, suggestion: float) -> LimitError:
    unit = req.limits.units[v.joint]
    per = v.quantity.per
    relation = "=" if req.duration.relation is Relation.EQ else "<="
    return LimitError(
        f"with duration {relation} {req.duration.value:.6g} s, joint {v.joint + 1} of {req.arm} would reach "
        f"{v.quantity.with_article} of {v.value:.6g} {unit}{per} at t = {v.time:.6g} s, above its limit of "
        f"{v.bound:.6g} {unit}{per}", req.duration.span or req.span,
        hint=f"allow more time: `with duration >= {suggestion:.3f}*seconds` "
             "fits the limits", joint=v.joint, time=v.time, value=v.value, bound=v.bound,
        quantity=v.quantity, suggestion=suggestion)


def _round_up_ms(seconds: float) -> float:
    """Up to the next millisecond (a suggestion that fits), ignoring bisection noise below 1 us."""
    return math.ceil((seconds - 1e-6) * 1000) / 1000


def _check_positions(req: JointMotionRequest, built: _Built) -> None:
    lim = req.limits
    slack = position_slack(lim.qmin, lim.qmax)
    flat = built.flat
    low, high, t_low, t_high = (r[0] for r in flat.ranges)
    j = flat.joint
    above = high > lim.qmax[j] + slack[j]
    below = low < lim.qmin[j] - slack[j]
    bad = np.flatnonzero(above | below)
    if not len(bad):
        return
    k = int(bad[0])
    joint, over = int(j[k]), bool(above[k])
    value, when = (high[k], t_high[k]) if over else (low[k], t_low[k])
    when = float(flat.t0[k] + when)
    bound = lim.qmax[joint] if over else lim.qmin[joint]
    unit = lim.units[joint]
    raise LimitError(
        f"joint {joint + 1} of {req.arm} would reach {value:.6g} {unit} at t = {when:.6g} s, "
        f"{'above its upper' if over else 'below its lower'} position limit {bound:.6g} {unit}",
        built.segments[int(flat.segment[k])].span or req.span,
        hint="the path overshoots between its points; add a via point, or choose another "
             "profile (trapezoid moves stop at every point)",
        joint=joint, time=when, value=float(value), bound=float(bound), quantity=Quantity.POSITION)


# --- building the profile ------------------------------------------------------------------


def _build(req: JointMotionRequest, durations: np.ndarray) -> _Built:
    points, profile = req.points, req.profile
    starts = req.t0 + np.concatenate([[0.0], np.cumsum(durations)[:-1]])
    dof = points.shape[1]
    if profile in (Profile.LSPB, Profile.LSPB_EXACT):
        blend = req.blend
        if req.cruise is not None and len(durations) == 1:
            blend = _blend_for_cruise(req, float(durations[0]))
        try:
            per_joint = lspb.plan(points, durations, req.limits, blend, exact=profile is Profile.LSPB_EXACT,
                                  span=req.span)
        except lspb.Infeasible as e:
            return _Built([], durations, infeasible=e)
        return _Built(_split(req, per_joint, durations, starts), durations)
    if profile in (Profile.POLY434, Profile.POLY353):
        per_joint = piecewise.plan(points, durations, profile)
        return _Built(_split(req, per_joint, durations, starts), durations)
    segments = []
    if profile is Profile.TRAPEZOID:
        limits = req.limits.bounded(req.cruise, req.blend)
        for i, (t, T) in enumerate(zip(starts, durations)):
            if req.cruise is not None and req.synchronized and T > 0:
                # The cruise rate is given: the leading joint cruises at it, the others in step.
                accel = _blend_for_cruise(req, T, points[i], points[i + 1])
                limits = Limits(limits.qmin, limits.qmax, limits.vmax, accel, limits.units)
            joints = tuple(_trapezoid_joint(points[i, j], points[i + 1, j], T, limits, j, req.synchronized)
                           for j in range(dof))
            segments.append(_segment(req, i, t, T, joints))
        return _Built(segments, durations)
    velocities = _via_velocities(req, durations)
    for i, (t, T) in enumerate(zip(starts, durations)):
        if T <= 0:
            joints = tuple(JointPieces.single([points[i + 1, j]]) for j in range(dof))
        elif profile is Profile.QUINTIC:
            c = quintic(points[i], points[i + 1], velocities[i], velocities[i + 1], 0.0, 0.0, T)
            joints = tuple(JointPieces.single(c[j]) for j in range(dof))
        else:
            c = cubic(points[i], points[i + 1], velocities[i], velocities[i + 1], T)
            joints = tuple(JointPieces.single(c[j]) for j in range(dof))
        segments.append(_segment(req, i, t, T, joints))
    return _Built(segments, durations)


def _segment(req: JointMotionRequest, i: int, t0: float, duration: float, joints) -> Segment:
    span = req.point_spans[i + 1] if i + 1 < len(req.point_spans) else req.span
    return Segment(req.arm, req.space, req.profile, float(t0), float(duration), tuple(joints),
                   span=span, via=req.points[i + 1].copy())


def _via_velocities(req: JointMotionRequest, durations: np.ndarray) -> np.ndarray:
    """Velocities at the path points: given ones where `where velocity` says, zero at the ends,
    and the profile's rule elsewhere (the spline's continuous acceleration, or the heuristic)."""
    points = req.points
    moving = durations > 0
    if req.profile is Profile.SPLINE:
        v = np.zeros_like(points)
        # Split the path at the points whose velocity is given; a clamped spline on each part.
        fixed = sorted({0, len(points) - 1} | set(req.via_velocities))
        for a, b in zip(fixed[:-1], fixed[1:]):
            part = continuous_acceleration(points[a:b + 1], np.where(moving[a:b], durations[a:b], 1.0),
                                           req.via_velocities.get(a), req.via_velocities.get(b))
            v[a:b + 1] = part
    else:
        v = heuristic(points, np.where(moving, durations, 1.0))
    for index, velocity in req.via_velocities.items():
        v[index] = velocity
    return v


def _trapezoid_joint(q0: float, q1: float, duration: float, limits: Limits, j: int,
                     synchronized: bool) -> JointPieces:
    if duration <= 0 or q0 == q1:
        return JointPieces.single([q1 if duration <= 0 else q0])
    a = float(limits.amax[j])
    if synchronized:
        speed = float(trapezoid.cruise_speed(q1 - q0, duration, a))
        return JointPieces.of(trapezoid.pieces(q0, q1, duration, speed))
    # Each joint at its own limits: it arrives in its own minimum time and then holds.
    own = float(trapezoid.minimum_time(q1 - q0, limits.vmax[j], a))
    speed = float(trapezoid.cruise_speed(q1 - q0, own, a))
    pieces = trapezoid.pieces(q0, q1, own, speed)
    if own < duration:
        pieces.append((own, [q1]))
    return JointPieces.of(pieces)


def _split(req: JointMotionRequest, per_joint: list[JointPieces], durations: np.ndarray,
           starts: np.ndarray) -> list[Segment]:
    """Cut each joint's pieces over the whole motion at the segment boundaries."""
    bounds = np.concatenate([[0.0], np.cumsum(durations)])
    segments = []
    for i in range(len(durations)):
        a, b = bounds[i], bounds[i + 1]
        joints = tuple(_window(p, a, b) for p in per_joint)
        segments.append(_segment(req, i, starts[i], b - a, joints))
    return segments


def _window(pieces: JointPieces, a: float, b: float) -> JointPieces:
    """The part of ``pieces`` on [a, b], re-based so that it starts at 0."""
    starts, coeffs = pieces.starts, pieces.coeffs
    first = max(int(np.searchsorted(starts, a, side="right")) - 1, 0)
    out = []
    for k in range(first, len(starts)):
        if starts[k] >= b and k > first:
            break
        shift = a - starts[k] if k == first else 0.0
        c = _shifted(coeffs[k], shift) if shift else coeffs[k]
        out.append((max(starts[k] - a, 0.0), list(c)))
    return JointPieces.of(out)


def _shifted(c: np.ndarray, shift: float) -> np.ndarray:
    """Coefficients of p(s + shift) from those of p(s)."""
    poly = np.polynomial.Polynomial(c)
    moved = poly(np.polynomial.Polynomial([shift, 1.0]))
    out = np.zeros(len(c))
    out[:len(moved.coef)] = moved.coef[:len(c)]
    return out
