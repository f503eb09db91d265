"""Time-optimal joint-space motion (`with profile = time_optimal` [ext], docs/motion.md).

The joint path is fixed first: straight lines in joint space between the path points, each via
point's corner rounded by a blend (planning/blends.py) of a fifth of the shorter neighbouring
segment's length in joint space, so that the path is smooth to its second derivative and the
arm need not stop. Then the time-optimal law along it under every joint's velocity and
acceleration limit (timelaw.fastest, TOPP-RA's reachability analysis) is run, or run slower for a
duration clause. One segment is a straight line: its time-optimal law is the synchronised
trapezoid (every joint starting and stopping together).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import LimitError, PlanningError, Span
from . import timelaw
from .blends import corner_blend
from ..execution.limits import LIMIT_RTOL, ceil_ms, sampled_needs, worst
from .plan import EndStates, Motion, Profile, Space, sorted_evaluation
from .request import JointMotionRequest, Relation

BLEND_FRACTION = 0.2
POINTS = 128  # grid intervals per piece
MARGIN = (0.9995, 0.999)  # of the limits: the path is exact polynomials, and the midpoints are checked
CHECK_ROUNDS = 4


@dataclass(frozen=True, eq=False)
class JointLines:
    """Lines and blends end to end over s in [0, length] [rad or m of joint space]."""

    starts: np.ndarray  # s of each piece
    anchors: tuple[np.ndarray, ...]  # each piece's origin
    coeffs: tuple[np.ndarray, ...]  # each piece's q - anchor as a polynomial in s - start
    length: float
    points: np.ndarray  # s of every path point (via points: the middle of their blend)

    def state(self, s: np.ndarray):
        """(q, q', q'') at s."""
        s = np.clip(np.atleast_1d(np.asarray(s, dtype=float)), 0.0, self.length)
        i = np.clip(np.searchsorted(self.starts, s, side="right") - 1, 0, len(self.starts) - 1)
        dof = len(self.anchors[0])
        out = [np.empty((len(s), dof)) for _ in range(3)]
        for k in np.unique(i):
            m = i == k
            x = s[m] - self.starts[k]
            c = self.coeffs[k]
            d1 = np.polynomial.polynomial.polyder(c, 1, axis=0) if len(c) > 1 else np.zeros((1, dof))
            d2 = np.polynomial.polynomial.polyder(c, 2, axis=0) if len(c) > 2 else np.zeros((1, dof))
            out[0][m] = self.anchors[k] + np.polynomial.polynomial.polyval(x, c).T
            out[1][m] = np.polynomial.polynomial.polyval(x, d1).T
            out[2][m] = np.polynomial.polynomial.polyval(x, d2).T
        return out[0], out[1], out[2]


def joint_lines(points: np.ndarray) -> JointLines:
    m = len(points) - 1
    deltas = np.diff(points, axis=0)
    lengths = np.linalg.norm(deltas, axis=1)
    directions = deltas / lengths[:, None]
    size = np.zeros(m + 1)
    for k in range(1, m):
        if float(np.dot(directions[k - 1], directions[k])) < 1 - 1e-12:
            size[k] = BLEND_FRACTION * min(lengths[k - 1], lengths[k])
    starts, anchors, coeffs, marks = [], [], [], [0.0]
    s = 0.0
    for k in range(m):
        if k > 0 and size[k] > 0:
            c, length = corner_blend(directions[k - 1], directions[k], size[k], size[k], False)
            starts.append(s); anchors.append(points[k]); coeffs.append(c)
            marks.append(s + length / 2)
            s += length
        elif k > 0:
            marks.append(s)
        line = lengths[k] - size[k] - size[k + 1]
        if line > 0:
            starts.append(s); anchors.append(points[k]); coeffs.append(np.array([size[k] * directions[k], directions[k]]))
            s += line
    marks.append(s)
    return JointLines(np.array(starts), tuple(anchors), tuple(coeffs), s, np.array(marks))


@dataclass(frozen=True, eq=False)
class LawSegment(EndStates):
    """A stretch of a time-optimal joint motion: q(s(t)) on the joint path, exact at any t."""

    arm: str
    space: Space
    profile: Profile
    t0: float
    duration: float
    path: JointLines
    law: timelaw.Law
    law_t0: float  # the law's own time at this segment's start
    span: Span | None = None
    via: np.ndarray | None = None

    def fill(self, t: np.ndarray, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray) -> None:
        tau = np.clip(t - self.t0, 0.0, self.duration) + self.law_t0
        s, sd, sdd = self.law.evaluate(tau)
        p, dp, ddp = self.path.state(s)
        q[:] = p
        qd[:] = dp * sd[:, None]
        qdd[:] = dp * sdd[:, None] + ddp * (sd * sd)[:, None]

    def at(self, t):
        return sorted_evaluation(self.fill, np.atleast_1d(np.asarray(t, dtype=float)), len(self.path.anchors[0]))


def _grid(path: JointLines) -> np.ndarray:
    bounds = np.append(path.starts, path.length)
    return np.unique(np.concatenate([np.linspace(a, b, POINTS + 1) for a, b in zip(bounds[:-1], bounds[1:])]))


def _needs(law, s, dq, ddq, vmax, amax):
    t = law.times_at(s)
    _, sd, sdd = law.evaluate(t)
    qd, qdd = dq * sd[:, None], dq * sdd[:, None] + ddq * (sd * sd)[:, None]
    return worst(sampled_needs(qd, qdd, t, vmax, amax))


def plan_time_optimal(req: JointMotionRequest) -> Motion:
    """The time-optimal motion along the blended joint path; a duration clause runs it slower
    (exactly T for T at or above its duration, a LimitError with the duration that fits below)."""
    if any(p is not None for p in req.pinned):
        raise PlanningError("a time_optimal motion takes no `where duration`: its law is one along the whole "
                            "path", req.span, hint="give the whole motion `with duration`, or use another profile")
    if req.via_velocities:
        raise PlanningError("a time_optimal motion chooses its own velocity at every via point, so "
                            "`where velocity` cannot apply", req.span, hint="use cubic, quintic or spline")
    points = np.asarray(req.points, dtype=float)
    path = joint_lines(points)
    lim = req.limits
    vmax, amax = lim.vmax * MARGIN[0], lim.amax * MARGIN[1]
    s = _grid(path)
    for round_ in range(CHECK_ROUNDS):
        _, dq, ddq = path.state(s)
        law, _ = timelaw.fastest(s, dq, ddq, vmax, amax)
        mids = 0.5 * (s[:-1] + s[1:])
        _, mq, mqq = path.state(mids)
        t = law.times_at(mids)
        _, sd, sdd = law.evaluate(t)
        over = np.any(np.abs(mq * sd[:, None]) > lim.vmax * (1 + LIMIT_RTOL), axis=1) | np.any(
            np.abs(mq * sdd[:, None] + mqq * (sd * sd)[:, None]) > lim.amax * (1 + LIMIT_RTOL), axis=1)
        if not over.any() or round_ == CHECK_ROUNDS - 1:
            break
        s = np.sort(np.concatenate([s, mids[over]]))
    shortest = law.duration
    spec = req.duration
    asked = shortest
    if spec.relation is not None:
        asked = spec.value
        if spec.relation is Relation.GE or spec.value >= shortest:
            law = timelaw.Scaled(law, spec.value / shortest, spec.value) if spec.value > shortest else law
        elif spec.relation is Relation.EQ or spec.relation is Relation.LE:
            squeezed = timelaw.Scaled(law, spec.value / shortest) if spec.value > 0 else None
            violation = _needs(squeezed, s, dq, ddq, lim.vmax, lim.amax)[1] if squeezed is not None else None
            fits = ceil_ms(shortest)
            if violation is None:
                raise LimitError(f"with duration {spec.relation.value} {spec.value:.6g} s the arm has no time to move",
                                 spec.span or req.span, hint=f"allow more time: `with duration >= {fits:.3f}*seconds`")
            unit = lim.units[violation.joint] + violation.quantity.per
            raise LimitError(
                f"with duration {spec.relation.value} {spec.value:.6g} s, joint {violation.joint + 1} of {req.arm} "
                f"would reach {violation.quantity.with_article} of "
                f"{abs(violation.value):.6g} {unit} at t = {req.t0 + violation.time:.6g} s, above its limit of "
                f"{violation.bound:.6g} {unit}", spec.span or req.span,
                hint=f"allow more time: `with duration >= {fits:.3f}*seconds`", joint=violation.joint,
                time=req.t0 + violation.time, value=float(violation.value), bound=violation.bound,
                quantity=violation.quantity, suggestion=fits)
    marks = law.times_at(path.points)
    marks[0], marks[-1] = 0.0, law.duration
    segments = []
    for k in range(len(marks) - 1):
        span = req.point_spans[k + 1] if k + 1 < len(req.point_spans) else req.span
        segments.append(LawSegment(req.arm, req.space, Profile.TIME_OPTIMAL, req.t0 + float(marks[k]),
                                   float(marks[k + 1] - marks[k]), path, law, float(marks[k]), span=span,
                                   via=points[k + 1]))
    return Motion(req.arm, req.line, req.space, Profile.TIME_OPTIMAL, req.t0, law.duration, tuple(segments),
                  stretch=law.duration / asked if asked > 0 else 1.0, span=req.span, target=points[-1].copy())
