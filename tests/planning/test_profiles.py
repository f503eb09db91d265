"""Property tests of the joint-space planner, straight on ``plan_joint_motion``.

Every profile of docs/motion.md, "Profiles" (spline, cubic, quintic, lspb, lspb_exact, trapezoid
synchronized and not, poly434 and poly353 on four path points) is planned for random path
points and random (generous or tight) velocity and acceleration limits, and the plan is
checked against the contract: boundary conditions, via points, continuity, limits on a fine
grid, the duration policy, the LimitError of a fixed duration that is too short (and that its
suggestion fits), speed_factor, and the vectorised Segment.at.

Known defects of almove are pinned down by deterministic tests marked xfail(strict=True) at the
end of the file; the property tests steer clear of them only where that is said in so many words
(lspb and lspb_exact are planned with a generous ``with duration >= ...``, still a free duration,
because at the default speed they can fail: see test_lspb_default_speed_single_segment; the
synchronized trapezoid is drawn from well-conditioned motions: see balanced_motions and
test_trapezoid_slow_*; joints move 0 or at least 1e-6: see test_trapezoid_joint_moving_a_*).
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from almove.errors import LimitError, PlanningError, Quantity
from almove.planning.joint import plan_joint_motion
from almove.planning.plan import Profile
from almove.planning.request import DurationSpec, JointMotionRequest, Limits, Relation

T0 = 1.25  # [s] program time at which every motion starts: plans are in program time
ATOL = 1e-9
RTOL = 1e-9
HINT = re.compile(r"with duration >= ([0-9]+(?:\.[0-9]+)?)\*seconds")

# derandomize: the same examples every run (no flaky strict xfails, no example database)
FAST = settings(max_examples=20, deadline=None, derandomize=True, database=None,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
FEWER = settings(FAST, max_examples=12)
#: The poly434 and poly353 cases of a property are a test of their own (``test_*_poly``, the
#: same body) with a quarter of the examples: planning one of them takes some twenty times as
#: long as the other profiles (its segment times are balanced for up to BALANCE_ROUNDS rounds,
#: each solving the 4-3-4 or 3-5-3 conditions anew).
POLY_FAST = settings(FAST, max_examples=5)
POLY_FEWER = settings(FAST, max_examples=4)

# (test id, profile, synchronized)
ALL = [
    ("spline", Profile.SPLINE, True),
    ("cubic", Profile.CUBIC, True),
    ("quintic", Profile.QUINTIC, True),
    ("lspb", Profile.LSPB, True),
    ("lspb_exact", Profile.LSPB_EXACT, True),
    ("trapezoid", Profile.TRAPEZOID, True),
    ("trapezoid_unsync", Profile.TRAPEZOID, False),
    ("poly434", Profile.POLY434, True),
    ("poly353", Profile.POLY353, True),
]
IDS = [c[0] for c in ALL]
LSPBS = (Profile.LSPB, Profile.LSPB_EXACT)
POLY = (Profile.POLY434, Profile.POLY353)
ACCEL_CONTINUOUS = (Profile.SPLINE, Profile.QUINTIC, Profile.POLY434, Profile.POLY353)
ZERO_END_ACCEL = (Profile.QUINTIC, Profile.POLY434, Profile.POLY353)
VIA_EXACT = [c for c in ALL if c[1] in (Profile.SPLINE, Profile.CUBIC, Profile.QUINTIC, Profile.TRAPEZOID)]
POLYS = [c for c in ALL if c[1] in POLY]


# --- helpers -------------------------------------------------------------------------------


def limits(n: int, vmax, amax, q: float = 100.0) -> Limits:
    return Limits(np.full(n, -q), np.full(n, q), np.broadcast_to(np.asarray(vmax, float), (n,)).copy(),
                  np.broadcast_to(np.asarray(amax, float), (n,)).copy(), ("rad",) * n)


def minimum_times(points: np.ndarray, lim: Limits) -> np.ndarray:
    """Independently of almove: per segment the slowest joint's rest-to-rest minimum time,
    D/V + V/A when it cruises (D >= V^2/A), else the triangle 2 sqrt(D/A)."""
    out = []
    for a, b in zip(points[:-1], points[1:]):
        times = []
        for d, v, acc in zip(np.abs(b - a), lim.vmax, lim.amax):
            times.append(d / v + v / acc if d >= v * v / acc else 2.0 * math.sqrt(d / acc))
        out.append(max(times))
    return np.array(out)


def plan(points, lim: Limits, profile: Profile, *, sync: bool = True, duration: DurationSpec | None = None,
         pinned=(), blend=None):
    points = np.asarray(points, dtype=float)
    return plan_joint_motion(JointMotionRequest(
        arm="a", line=1, points=points, t0=T0, limits=lim, profile=profile,
        duration=duration or DurationSpec(), pinned=tuple(pinned), synchronized=sync, blend=blend))


def free_spec(profile: Profile, points: np.ndarray, lim: Limits) -> DurationSpec:
    """A free duration: none for every profile but lspb and lspb_exact, which are given a
    generous ``>=`` of 1.5 times the sum of the minimum times (see the module docstring)."""
    if profile in LSPBS:
        return DurationSpec(Relation.GE, 1.5 * float(minimum_times(points, lim).sum()))
    return DurationSpec()


def grid(motion, per_segment: int = 400) -> np.ndarray:
    parts = [np.linspace(s.t0, s.t1, per_segment) for s in motion.segments]
    return np.concatenate(parts + [[motion.t0, (motion.t0 + motion.duration)]])


def close(a, b, scale=1.0) -> bool:
    return bool(np.all(np.abs(np.asarray(a) - np.asarray(b)) <= ATOL * max(1.0, scale)))


# --- strategies ----------------------------------------------------------------------------


@st.composite
def motions(draw, segments: int | None = None):
    """(points (m+1, n), limits): 1-3 joints, 1-4 segments (exactly 3 for 434/353); joint 1
    moves at least 0.05 in every segment, the others up to 2 or not at all; velocity
    limits 0.2-5 /s and acceleration limits 0.5-20 /s^2 (tight to generous)."""
    n = draw(st.integers(1, 3))
    m = segments if segments is not None else draw(st.integers(1, 4))
    start = np.array([draw(st.floats(-2.0, 2.0)) for _ in range(n)])
    deltas = np.zeros((m, n))
    for i in range(m):
        deltas[i, 0] = draw(st.sampled_from([-1.0, 1.0])) * draw(st.floats(0.05, 2.0))
        for j in range(1, n):
            # still, or at least 1e-6 (moves of 1e-16 rad break the trapezoid: see
            # test_trapezoid_joint_moving_a_rounding_error_is_not_nan)
            deltas[i, j] = draw(st.one_of(st.just(0.0), st.sampled_from([-1.0, 1.0]).flatmap(
                lambda sign: st.floats(1e-6, 2.0).map(lambda x: sign * x))))
    points = np.vstack([start, start + np.cumsum(deltas, axis=0)])
    vmax = [draw(st.floats(0.2, 5.0)) for _ in range(n)]
    amax = [draw(st.floats(0.5, 20.0)) for _ in range(n)]
    return points, limits(n, vmax, amax)


def conditioning(points: np.ndarray, lim: Limits, factor: float = 3.0) -> float:
    """max over moving joints of a T^2 / |d| with T up to ``factor`` times the segment's
    minimum time: the synchronized trapezoid loses about eps (a T^2/d)^2 of relative accuracy
    in its blend time (see test_trapezoid_slow_joint_*)."""
    worst = 0.0
    for T, a, b in zip(minimum_times(points, lim), points[:-1], points[1:]):
        d = np.abs(b - a)
        moving = d > 0
        if moving.any():
            worst = max(worst, float(np.max(lim.amax[moving] * (factor * T) ** 2 / d[moving])))
    return worst


@st.composite
def balanced_motions(draw, segments: int | None = None):
    """For the synchronized trapezoid: motions in which every moving joint's move is not tiny
    against what its acceleration could do in the segment's time (a T^2 / d <= 300), so that
    the known loss of accuracy (test_trapezoid_slow_joint_*) stays below the 1e-9 tolerance."""
    n = draw(st.integers(1, 3))
    m = segments if segments is not None else draw(st.integers(1, 4))
    start = np.array([draw(st.floats(-2.0, 2.0)) for _ in range(n)])
    deltas = np.zeros((m, n))
    for i in range(m):
        for j in range(n):
            still = j > 0 and draw(st.booleans())
            deltas[i, j] = 0.0 if still else draw(st.sampled_from([-1.0, 1.0])) * draw(st.floats(0.5, 2.0))
    points = np.vstack([start, start + np.cumsum(deltas, axis=0)])
    lim = limits(n, [draw(st.floats(1.0, 5.0)) for _ in range(n)], [draw(st.floats(0.5, 5.0)) for _ in range(n)])
    assume(conditioning(points, lim) <= 300.0)
    return points, lim


def case_strategy(profile: Profile, sync: bool = True):
    segments = 3 if profile in POLY else None
    if profile is Profile.TRAPEZOID and sync:
        return balanced_motions(segments=segments)
    return motions(segments=segments)


def cases(*, only=None):
    """Parametrize by (name, profile, sync): ``only`` these cases, or all but poly434 and
    poly353, whose properties are tests of their own (POLY_FAST)."""
    chosen = only or [c for c in ALL if c[1] not in POLY]
    return pytest.mark.parametrize("name,profile,sync", chosen, ids=[c[0] for c in chosen])


# --- boundary conditions -------------------------------------------------------------------


@cases()
@FAST
@given(data=st.data())
def test_boundary_conditions(name, profile, sync, data):
    points, lim = data.draw(case_strategy(profile, sync))
    m = plan(points, lim, profile, sync=sync, duration=free_spec(profile, points, lim))
    assert m.t0 == T0 and m.segments[0].t0 == T0
    q, qd, qdd = m.at([m.t0, (m.t0 + m.duration)])
    scale = float(np.abs(points).max())
    assert close(q[0], points[0], scale), (q[0], points[0])
    assert close(q[1], points[-1], scale), (q[1], points[-1])
    assert close(qd, 0.0, float(lim.vmax.max())), qd
    if profile in ZERO_END_ACCEL:
        assert close(qdd, 0.0, float(lim.amax.max())), qdd
    # the plan's own record of its ends agrees
    assert close(m.segments[0].q0, points[0], scale) and close(m.segments[-1].q1, points[-1], scale)


@cases(only=POLYS)
@POLY_FAST
@given(data=st.data())
def test_boundary_conditions_poly(name, profile, sync, data):
    """The test above, for poly434 and poly353 (POLY_FAST)."""
    test_boundary_conditions.hypothesis.inner_test(name, profile, sync, data)


# --- via points ----------------------------------------------------------------------------


@cases(only=VIA_EXACT)
@FAST
@given(data=st.data())
def test_via_points_are_reached_exactly(name, profile, sync, data):
    points, lim = data.draw(case_strategy(profile, sync))
    m = plan(points, lim, profile, sync=sync)
    assert len(m.segments) == len(points) - 1
    scale = float(np.abs(points).max())
    for k, seg in enumerate(m.segments[:-1], start=1):
        assert close(seg.q1, points[k], scale), (k, seg.q1, points[k])
        assert close(m.at(seg.t1)[0][0], points[k], scale)
        assert close(m.segments[k].q0, points[k], scale)


@cases(only=POLYS)
@POLY_FAST
@given(data=st.data())
def test_434_353_pass_through_lift_off_and_set_down(name, profile, sync, data):
    points, lim = data.draw(case_strategy(profile, sync))
    m = plan(points, lim, profile)
    scale = float(np.abs(points).max())
    for k in (1, 2):
        assert close(m.segments[k - 1].q1, points[k], scale)


def craig_lspb_deviation(theta: np.ndarray, td: np.ndarray, accel: float) -> np.ndarray:
    """Per interior via point k: q(T_k) - theta_k = a_k t_k^2 / 8 for Craig's lspb (7.24-7.29):
    the blend of length t_k centred on the via time cuts the corner of the two lines."""
    m = len(td)
    v = np.diff(theta) / td
    d0, dm = theta[1] - theta[0], theta[m] - theta[m - 1]
    a0 = np.sign(d0) * accel
    if a0 != 0:
        t0 = td[0] - math.sqrt(td[0] ** 2 - 2.0 * d0 / a0)
        v[0] = d0 / (td[0] - t0 / 2.0)
    am = np.sign(theta[m - 1] - theta[m]) * accel
    if am != 0:
        tm = td[m - 1] - math.sqrt(td[m - 1] ** 2 + 2.0 * dm / am)
        v[m - 1] = dm / (td[m - 1] - tm / 2.0)
    out = []
    for k in range(1, m):
        dv = v[k] - v[k - 1]
        tk = abs(dv) / accel
        out.append(np.sign(dv) * accel * tk * tk / 8.0)
    return np.array(out)


@FAST
@given(case=motions())
def test_lspb_approaches_via_points_by_craigs_deviation(case):
    points, lim = case
    m = plan(points, lim, Profile.LSPB, duration=free_spec(Profile.LSPB, points, lim))
    td = np.array([s.duration for s in m.segments])
    for j in range(points.shape[1]):
        expected = craig_lspb_deviation(points[:, j], td, float(lim.amax[j]))
        for k, seg in enumerate(m.segments[:-1], start=1):
            got = float(m.at(seg.t1)[0][0, j]) - points[k, j]
            assert abs(got - expected[k - 1]) <= 1e-9 * max(1.0, abs(points[k, j])), (j, k, got, expected[k - 1])
            assert np.array_equal(seg.via, points[k])


def test_lspb_deviation_worked_example():
    """One joint 0 -> 1 -> 0 rad in 1 s + 1 s with A = 8 rad/s^2 (blend acceleration given):
    first line v01 = 1/(1 - t0/2), t0 = 1 - sqrt(1 - 2/8); symmetric last; the via blend
    t1 = 2 v01 / 8 centred on t = 1 s, sitting a1 t1^2 / 8 = -8 t1^2/8 below the via."""
    lim = limits(1, 10.0, 8.0)
    m = plan([[0.0], [1.0], [0.0]], lim, Profile.LSPB, duration=DurationSpec(Relation.EQ, 2.0))
    t0 = 1 - math.sqrt(1 - 2 / 8)
    v01 = 1 / (1 - t0 / 2)
    t1 = 2 * v01 / 8
    q = m.at(T0 + 1.0)[0][0, 0]
    assert q == pytest.approx(1.0 - t1 ** 2, abs=1e-12)


# --- continuity ----------------------------------------------------------------------------


def _piece_limits(pieces, duration):
    """(left, right) value/derivative arrays at every inner piece boundary of one joint."""
    out = []
    for i in range(1, len(pieces.starts)):
        length = pieces.starts[i] - pieces.starts[i - 1]
        left = np.polynomial.Polynomial(pieces.coeffs[i - 1])
        right = np.polynomial.Polynomial(pieces.coeffs[i])
        out.append(([left.deriv(k)(length) if k else left(length) for k in range(3)],
                    [right.deriv(k)(0.0) if k else right(0.0) for k in range(3)]))
    return out


@cases()
@FAST
@given(data=st.data())
def test_continuity(name, profile, sync, data):
    points, lim = data.draw(case_strategy(profile, sync))
    m = plan(points, lim, profile, sync=sync, duration=free_spec(profile, points, lim))
    scale = float(np.abs(points).max()) + float(lim.vmax.max()) + float(lim.amax.max())
    orders = 3 if profile in ACCEL_CONTINUOUS else 2
    # at segment boundaries
    for a, b in zip(m.segments[:-1], m.segments[1:]):
        assert abs(a.t1 - b.t0) <= 1e-12 * max(1.0, b.t0)
        left, right = a.at(a.t1), b.at(b.t0)
        for k in range(orders):
            assert close(left[k], right[k], scale), (k, left[k], right[k])
    # inside segments, between the pieces of each joint: position and velocity everywhere
    # (and acceleration for the acceleration-continuous profiles)
    for seg in m.segments:
        for pieces in seg.joints:
            for left, right in _piece_limits(pieces, seg.duration):
                for k in range(orders):
                    assert abs(left[k] - right[k]) <= ATOL * scale, (k, left, right)


@cases(only=POLYS)
@POLY_FAST
@given(data=st.data())
def test_continuity_poly(name, profile, sync, data):
    """The test above, for poly434 and poly353 (POLY_FAST)."""
    test_continuity.hypothesis.inner_test(name, profile, sync, data)


# --- limits --------------------------------------------------------------------------------


@cases()
@FAST
@given(data=st.data(), with_ge=st.booleans(), ge=st.floats(0.5, 2.0))
def test_every_sample_is_within_the_limits_when_the_duration_is_free(name, profile, sync, data, with_ge, ge):
    points, lim = data.draw(case_strategy(profile, sync))
    spec = free_spec(profile, points, lim)
    if with_ge and spec.relation is None:
        spec = DurationSpec(Relation.GE, ge * float(minimum_times(points, lim).sum()))
    m = plan(points, lim, profile, sync=sync, duration=spec)
    t = grid(m)
    q, qd, qdd = m.at(t)
    assert np.all(np.abs(qd) <= lim.vmax * (1 + RTOL)), (np.abs(qd).max(axis=0), lim.vmax)
    assert np.all(np.abs(qdd) <= lim.amax * (1 + RTOL)), (np.abs(qdd).max(axis=0), lim.amax)
    assert np.all(q <= lim.qmax) and np.all(q >= lim.qmin)
    if spec.relation is Relation.GE:
        assert m.duration >= spec.value * (1 - 1e-12)


@cases(only=POLYS)
@POLY_FAST
@given(data=st.data(), with_ge=st.booleans(), ge=st.floats(0.5, 2.0))
def test_every_sample_is_within_the_limits_when_the_duration_is_free_poly(name, profile, sync, data,
                                                                          with_ge, ge):
    """The test above, for poly434 and poly353 (POLY_FAST)."""
    test_every_sample_is_within_the_limits_when_the_duration_is_free.hypothesis.inner_test(
        name, profile, sync, data, with_ge, ge)


def test_trapezoid_free_motion_reaches_its_limits():
    """Minimum time: the slowest joint cruises at vmax and blends at amax."""
    lim = limits(2, [1.0, 3.0], [2.0, 4.0])
    m = plan([[0.0, 0.0], [3.0, 0.5]], lim, Profile.TRAPEZOID)
    assert m.duration == pytest.approx(3.0 / 1.0 + 1.0 / 2.0, rel=1e-12)
    _, qd, qdd = m.at(grid(m, 4001))
    assert np.abs(qd[:, 0]).max() == pytest.approx(1.0, rel=1e-12)
    assert np.abs(qdd[:, 0]).max() == pytest.approx(2.0, rel=1e-12)


# --- durations -----------------------------------------------------------------------------


@cases()
@FAST
@given(data=st.data(), factor=st.floats(1.05, 3.0))
def test_with_duration_equals_gives_exactly_T_split_by_minimum_times(name, profile, sync, data, factor):
    points, lim = data.draw(case_strategy(profile, sync))
    free = plan(points, lim, profile, sync=sync, duration=free_spec(profile, points, lim))
    T = factor * free.duration
    m = plan(points, lim, profile, sync=sync, duration=DurationSpec(Relation.EQ, T))
    assert m.duration == pytest.approx(T, rel=1e-12, abs=0)
    durations = np.array([s.duration for s in m.segments])
    assert durations.sum() == pytest.approx(T, rel=1e-12)
    assert m.segments[0].t0 == T0 and (m.t0 + m.duration) == pytest.approx(T0 + T, rel=1e-12)
    for a, b in zip(m.segments[:-1], m.segments[1:]):
        assert b.t0 == pytest.approx(a.t1, rel=1e-12)
    # split in proportion to the minimum times, or where that split breaks a limit, in
    # proportion to the segment times of the fastest motion (docs/motion.md, "Durations" 4)
    minimum = minimum_times(points, lim)
    proportional = np.allclose(durations / T, minimum / minimum.sum(), rtol=1e-9, atol=1e-12)
    if not proportional:
        fastest = np.array([s.duration for s in plan(points, lim, profile, sync=sync).segments])
        np.testing.assert_allclose(durations / T, fastest / fastest.sum(), rtol=1e-9, atol=1e-12)


@cases(only=POLYS)
@POLY_FAST
@given(data=st.data(), factor=st.floats(1.05, 3.0))
def test_with_duration_equals_gives_exactly_T_split_by_minimum_times_poly(name, profile, sync, data, factor):
    """The test above, for poly434 and poly353 (POLY_FAST)."""
    test_with_duration_equals_gives_exactly_T_split_by_minimum_times.hypothesis.inner_test(
        name, profile, sync, data, factor)


@cases()
@FAST
@given(data=st.data())
def test_default_duration_is_the_minimum_times_stretched_alike(name, profile, sync, data):
    points, lim = data.draw(case_strategy(profile, sync))
    if profile in LSPBS:  # no clause can crash (test_lspb_default_speed_*): a generous >= instead
        spec = free_spec(profile, points, lim)
        m = plan(points, lim, profile, duration=spec)
        minimum = minimum_times(points, lim)
        durations = np.array([s.duration for s in m.segments])
        np.testing.assert_allclose(durations / durations.sum(), minimum / minimum.sum(), rtol=1e-9, atol=1e-12)
        assert m.duration >= spec.value * (1 - 1e-12)
        return
    m = plan(points, lim, profile, sync=sync)
    minimum = minimum_times(points, lim)
    durations = np.array([s.duration for s in m.segments])
    if profile is Profile.TRAPEZOID:  # rest-to-rest segments: each one's minimum time
        assert m.stretch == 1.0
        np.testing.assert_allclose(durations, minimum, rtol=1e-12)
    else:
        # Never slower than the minimum times stretched alike until they fit (the profile's
        # shape does not change under a uniform stretch: rates scale as 1/k, accelerations 1/k^2).
        loose = limits(points.shape[1], 1e12, 1e12)
        shape = plan(points, loose, profile, sync=sync, pinned=tuple(minimum))
        _, qd, qdd = shape.at(grid(shape, 2000))
        k = max(np.max(np.abs(qd) / lim.vmax), np.sqrt(np.max(np.abs(qdd) / lim.amax)))
        assert m.duration <= max(k, 1.0) * minimum.sum() * (1 + 1e-3)
    assert m.duration == pytest.approx(durations.sum(), rel=1e-12)
    assert m.notes == ()  # no duration clause: the motion simply takes its minimum time


@cases(only=POLYS)
@POLY_FAST
@given(data=st.data())
def test_default_duration_is_the_minimum_times_stretched_alike_poly(name, profile, sync, data):
    """The test above, for poly434 and poly353 (POLY_FAST)."""
    test_default_duration_is_the_minimum_times_stretched_alike.hypothesis.inner_test(
        name, profile, sync, data)


# 4-3-4 and 3-5-3 motions take no via points, so `where duration` never pins their segments.
@cases(only=[c for c in ALL if c[1] not in (Profile.POLY434, Profile.POLY353)])
@FEWER
@given(data=st.data(), c_pin=st.floats(1.2, 3.0), c_rest=st.floats(1.2, 3.0), clause=st.sampled_from(["none", ">="]))
def test_pinned_where_duration_is_kept(name, profile, sync, data, c_pin, c_rest, clause):
    points, lim = data.draw(case_strategy(profile, sync).filter(lambda c: len(c[0]) >= 3))
    free = plan(points, lim, profile, sync=sync, duration=free_spec(profile, points, lim))
    k = len(points) // 2 - 1  # the segment that ends at an interior point
    pin = c_pin * free.segments[k].duration
    pinned = [None] * (len(points) - 1)
    pinned[k] = pin
    minimum = minimum_times(points, lim)
    if clause == "none" and profile not in LSPBS:
        spec = DurationSpec()
    else:
        spec = DurationSpec(Relation.GE, pin + c_rest * (free.duration - free.segments[k].duration))
    m = plan(points, lim, profile, sync=sync, duration=spec, pinned=pinned)
    durations = np.array([s.duration for s in m.segments])
    assert durations[k] == pytest.approx(pin, rel=1e-12)  # (lspb, 434, 353 cut segments by cumsum)
    others = np.delete(durations, k)
    natural = pin + np.delete(minimum, k).sum()
    if spec.relation is Relation.GE and natural < spec.value:
        # a duration to split: the other segments share it in proportion to their minimum times
        # (the fastest motion, otherwise, balances them: test_minimum_time_*)
        np.testing.assert_allclose(others / others.sum(), np.delete(minimum, k) / np.delete(minimum, k).sum(),
                                   rtol=1e-9, atol=1e-12)
    if spec.relation is Relation.GE:
        assert m.duration >= spec.value * (1 - 1e-12)


@pytest.mark.parametrize("sync", [True, False])
def test_pinned_and_fixed_trapezoid(sync):
    """`with duration = T` and a pinned via: the pinned segment keeps its time, the rest of T
    is split over the other segments by their minimum times."""
    lim = limits(2, [1.0, 2.0], [2.0, 3.0])
    points = np.array([[0.0, 0.0], [1.0, 0.5], [3.0, -1.0], [2.0, 0.0]])
    minimum = minimum_times(points, lim)
    m = plan(points, lim, Profile.TRAPEZOID, sync=sync, duration=DurationSpec(Relation.EQ, 12.0),
             pinned=(None, 4.0, None))
    durations = np.array([s.duration for s in m.segments])
    assert durations[1] == 4.0
    np.testing.assert_allclose(durations[[0, 2]], 8.0 * minimum[[0, 2]] / minimum[[0, 2]].sum(), rtol=1e-12)
    assert m.duration == pytest.approx(12.0, rel=1e-12)


def test_pinned_durations_longer_than_the_whole_is_a_planning_error():
    lim = limits(1, 2.0, 5.0)
    with pytest.raises(PlanningError, match="where duration"):
        plan([[0.0], [0.5], [1.0], [1.5]], lim, Profile.SPLINE, duration=DurationSpec(Relation.EQ, 4.0),
             pinned=(3.0, 2.0, None))


# --- a fixed duration that is too short ----------------------------------------------------

SHORT_OK = [c for c in ALL if c[1] not in LSPBS and c[1] is not Profile.TRAPEZOID and c[1] not in POLY]


def _check_limit_error(e: LimitError, lim: Limits, T: float, n: int):
    assert e.quantity in (Quantity.VELOCITY, Quantity.ACCELERATION)
    assert e.joint in range(n)
    assert T0 - 1e-12 <= e.time <= T0 + T + 1e-9
    bound = (lim.vmax if e.quantity is Quantity.VELOCITY else lim.amax)[e.joint]
    assert e.bound == bound
    assert e.value > e.bound * (1 + RTOL)
    text = e.message
    assert f"joint {e.joint + 1}" in text and e.quantity.value in text
    assert f"{e.value:.6g}" in text and f"{e.bound:.6g}" in text and f"t = {e.time:.6g} s" in text
    match = HINT.search(e.hint or "")
    assert match, e.hint
    return float(match.group(1))


@cases(only=SHORT_OK)
@FAST
@given(data=st.data(), fraction=st.floats(0.2, 0.9), relation=st.sampled_from([Relation.EQ, Relation.LE]))
def test_too_short_fixed_duration_is_a_limit_error_whose_suggestion_fits(name, profile, sync, data, fraction,
                                                                        relation):
    points, lim = data.draw(case_strategy(profile, sync))
    free = plan(points, lim, profile, sync=sync)
    minimum = minimum_times(points, lim)
    # `<=` below the sum of the minimum times (above it see test_with_duration_at_most_is_never_exceeded)
    T = fraction * (free.duration if relation is Relation.EQ else min(free.duration, float(minimum.sum())))
    with pytest.raises(LimitError) as info:
        plan(points, lim, profile, sync=sync, duration=DurationSpec(relation, T))
    e = info.value
    suggested = _check_limit_error(e, lim, T, points.shape[1])
    # the value is what the profile planned for T really reaches on that joint at that time
    # (these profiles' shapes do not depend on the limits: plan the same segment times again,
    # pinned, without limits)
    loose = limits(points.shape[1], 1e12, 1e12)
    split = T * minimum / minimum.sum()
    shape = plan(points, loose, profile, sync=sync, pinned=tuple(split))
    order = 1 if e.quantity is Quantity.VELOCITY else 2
    # (at a via point the acceleration of cubic/quintic jumps: either side may hold the value)
    at_time = [abs(float(seg.at(e.time)[order][0, e.joint])) for seg in shape.segments
               if seg.t0 - 1e-9 <= e.time <= seg.t1 + 1e-9]
    assert any(v == pytest.approx(e.value, rel=1e-6) for v in at_time), (at_time, e.value)
    peak = np.abs(shape.at(grid(shape, 2000))[order][:, e.joint]).max()
    assert e.value >= peak * (1 - 1e-6)
    # the suggestion fits ...
    m = plan(points, lim, profile, sync=sync, duration=DurationSpec(Relation.EQ, suggested))
    assert m.duration == pytest.approx(suggested, rel=1e-12)
    # ... and is the free motion's duration rounded up to the millisecond, not more
    assert suggested <= math.ceil(free.duration * 1000) / 1000 + 1e-3 + 1e-9


@cases(only=POLYS)
@POLY_FAST
@given(data=st.data(), fraction=st.floats(0.2, 0.9), relation=st.sampled_from([Relation.EQ, Relation.LE]))
def test_too_short_fixed_duration_is_a_limit_error_whose_suggestion_fits_poly(name, profile, sync, data,
                                                                              fraction, relation):
    """The test above, for poly434 and poly353 (POLY_FAST)."""
    test_too_short_fixed_duration_is_a_limit_error_whose_suggestion_fits.hypothesis.inner_test(
        name, profile, sync, data, fraction, relation)


def test_too_short_worked_examples():
    """A rest-to-rest cubic (spline, one segment) of d in T: peak velocity 1.5 d/T at T/2,
    peak acceleration 6 d/T^2 at the start."""
    lim = limits(1, 1.0, 100.0)
    with pytest.raises(LimitError) as info:
        plan([[0.0], [math.pi / 2]], lim, Profile.SPLINE, duration=DurationSpec(Relation.EQ, 1.0))
    e = info.value
    assert (e.quantity, e.joint) == (Quantity.VELOCITY, 0)
    assert e.value == pytest.approx(1.5 * math.pi / 2, rel=1e-12)
    assert e.time == pytest.approx(T0 + 0.5, abs=1e-9)
    assert "with duration >= 2.357*seconds" in e.hint  # 1.5 (pi/2) / 1 = 2.3562
    lim = limits(1, 100.0, 2.0)
    with pytest.raises(LimitError) as info:
        plan([[0.0], [math.pi / 2]], lim, Profile.SPLINE, duration=DurationSpec(Relation.EQ, 1.0))
    e = info.value
    assert (e.quantity, e.value) == (Quantity.ACCELERATION, pytest.approx(3 * math.pi, rel=1e-12))
    assert min(abs(e.time - T0), abs(e.time - T0 - 1.0)) <= 1e-9  # at either end
    assert "with duration >= 2.171*seconds" in e.hint  # sqrt(6 (pi/2) / 2) = 2.1708


def test_too_short_trapezoid_suggestion_fits():
    lim = limits(2, 2.0, 5.0)
    points = np.array([[0.0, 0.0], [1.0, 0.5], [2.0, -0.3], [1.5, 0.2]])
    with pytest.raises(LimitError) as info:
        plan(points, lim, Profile.TRAPEZOID, duration=DurationSpec(Relation.EQ, 2.0))
    suggested = float(HINT.search(info.value.hint).group(1))
    m = plan(points, lim, Profile.TRAPEZOID, duration=DurationSpec(Relation.EQ, suggested))
    assert m.duration == pytest.approx(suggested, rel=1e-12)


# --- speed_factor --------------------------------------------------------------------------


@cases()
@FEWER
@given(data=st.data(), k=st.floats(0.1, 4.0))
def test_speed_factor_divides_the_default_duration(name, profile, sync, data, k):
    points, lim = data.draw(case_strategy(profile, sync))
    if profile in LSPBS:
        spec1 = free_spec(profile, points, lim)
        speck = DurationSpec(Relation.GE, spec1.value / k)
    else:
        spec1 = speck = DurationSpec()
    base = plan(points, lim, profile, sync=sync, duration=spec1)
    scaled = plan(points, lim.scaled(k), profile, sync=sync, duration=speck)
    if profile is Profile.TRAPEZOID:
        assert scaled.duration == pytest.approx(base.duration / k, rel=1e-12)
        assert scaled.stretch == base.stretch == 1.0
    else:
        assert scaled.duration == pytest.approx(base.duration / k, rel=1e-9)
        assert scaled.stretch == pytest.approx(base.stretch, rel=1e-9)
    for a, b in zip(base.segments, scaled.segments):
        assert b.duration == pytest.approx(a.duration / k, rel=1e-9)


@cases(only=POLYS)
@POLY_FEWER
@given(data=st.data(), k=st.floats(0.1, 4.0))
def test_speed_factor_divides_the_default_duration_poly(name, profile, sync, data, k):
    """The test above, for poly434 and poly353 (POLY_FEWER)."""
    test_speed_factor_divides_the_default_duration.hypothesis.inner_test(name, profile, sync, data, k)


def test_limits_scaled():
    lim = limits(2, [1.0, 2.0], [3.0, 4.0]).scaled(0.5)
    assert lim.vmax.tolist() == [0.5, 1.0] and lim.amax.tolist() == [0.75, 1.0]


# --- Segment.at ----------------------------------------------------------------------------


@cases()
@FEWER
@given(data=st.data())
def test_segment_at_is_vectorised(name, profile, sync, data):
    points, lim = data.draw(case_strategy(profile, sync))
    m = plan(points, lim, profile, sync=sync, duration=free_spec(profile, points, lim))
    n = points.shape[1]
    for seg in m.segments:
        t = np.linspace(seg.t0, seg.t1, 37)
        q, qd, qdd = seg.at(t)
        assert q.shape == qd.shape == qdd.shape == (len(t), n)
        for i, ti in enumerate(t):
            qi, qdi, qddi = seg.at(float(ti))
            assert qi.shape == (1, n)
            np.testing.assert_allclose(qi[0], q[i], rtol=0, atol=1e-12)
            np.testing.assert_allclose(qdi[0], qd[i], rtol=0, atol=1e-12)
            np.testing.assert_allclose(qddi[0], qdd[i], rtol=0, atol=1e-12)
        # lists are arrays too, and times outside the segment are clipped to it
        ql, _, _ = seg.at(list(t[:3]))
        np.testing.assert_array_equal(ql, q[:3])
        outside = seg.at([seg.t0 - 1.0, seg.t1 + 1.0])[0]
        np.testing.assert_allclose(outside, np.vstack([seg.at(seg.t0)[0], seg.at(seg.t1)[0]]), rtol=0, atol=1e-12)
    # Motion.at agrees with the segment that holds each time
    t = grid(m, 50)
    q = m.at(t)[0]
    for seg in m.segments:
        inside = (t >= seg.t0) & (t <= seg.t1)
        np.testing.assert_allclose(q[inside], seg.at(t[inside])[0], atol=1e-9)


@cases(only=POLYS)
@POLY_FEWER
@given(data=st.data())
def test_segment_at_is_vectorised_poly(name, profile, sync, data):
    """The test above, for poly434 and poly353 (POLY_FEWER)."""
    test_segment_at_is_vectorised.hypothesis.inner_test(name, profile, sync, data)


# --- known defects (xfail strict: each test states the expected behaviour) ----------------


def _assert_rest_to_rest_within_limits(m, points, lim: Limits):
    assert len(m.segments) == len(points) - 1
    q, qd, qdd = m.at(grid(m))
    assert close(q[0], points[0]) and close(q[-1], points[-1])
    assert np.all(np.abs(qd) <= lim.vmax * (1 + RTOL)) and np.all(np.abs(qdd) <= lim.amax * (1 + RTOL))


def test_lspb_default_speed_single_segment():
    lim = limits(1, 2.0, 5.0)
    points = np.array([[0.0], [math.radians(20)]])
    m = plan(points, lim, Profile.LSPB)
    _assert_rest_to_rest_within_limits(m, points, lim)
    assert m.duration == pytest.approx(2 * math.sqrt(math.radians(20) / 5.0), rel=1e-6)


def test_lspb_exact_default_speed_with_a_via():
    """(Once crashed with the internal lspb.Infeasible: blends overlapping on a pseudo via
    segment at the default speed.)"""
    lim = limits(1, 2.3602999, 8.31735329)
    points = np.array([[-1.2850482], [1.98351307], [1.35552317]])
    m = plan(points, lim, Profile.LSPB_EXACT)
    _assert_rest_to_rest_within_limits(m, points, lim)
    assert close(m.segments[0].q1, points[1])


@pytest.mark.parametrize("profile", LSPBS, ids=["lspb", "lspb_exact"])
def test_lspb_too_short_fixed_duration_is_a_limit_error(profile):
    lim = limits(1, 2.0, 5.0)
    points = np.array([[0.0], [math.radians(100)]])
    free = plan(points, lim, profile)
    with pytest.raises(LimitError) as info:
        plan(points, lim, profile, duration=DurationSpec(Relation.EQ, 0.5))
    suggested = _check_limit_error(info.value, lim, 0.5, 1)
    plan(points, lim, profile, duration=DurationSpec(Relation.EQ, suggested))
    assert suggested <= math.ceil(free.duration * 1000) / 1000 + 1e-3 + 1e-9


def test_trapezoid_too_short_fixed_duration_is_not_accepted():
    lim = limits(1, 2.0, 5.0)
    try:
        m = plan([[0.0], [1.0]], lim, Profile.TRAPEZOID, duration=DurationSpec(Relation.EQ, 0.5))
    except LimitError as e:
        assert HINT.search(e.hint) and float(HINT.search(e.hint).group(1)) == pytest.approx(0.9, abs=1e-3)
        return
    q = m.at([m.t0, (m.t0 + m.duration)])[0][:, 0]
    assert q.tolist() == pytest.approx([0.0, 1.0], abs=1e-9)  # got [0.1875, 0.8125]


def test_trapezoid_too_short_suggestion_is_the_minimum():
    lim = limits(2, 2.0, 5.0)
    points = np.array([[0.0, 0.0], [1.0, 0.5], [2.0, -0.3], [1.5, 0.2]])
    free = plan(points, lim, Profile.TRAPEZOID)
    with pytest.raises(LimitError) as info:
        plan(points, lim, Profile.TRAPEZOID, duration=DurationSpec(Relation.EQ, 1.0))
    suggested = float(HINT.search(info.value.hint).group(1))
    assert suggested <= math.ceil(free.duration * 1000) / 1000 + 1e-9  # 3.450 > 2.433


def test_with_duration_at_most_is_never_exceeded():
    lim = limits(2, 2.0, 5.0)
    points = np.array([[0.0, 0.0], [1.0, 0.5], [2.0, -0.3], [1.5, 0.2]])
    try:
        m = plan(points, lim, Profile.SPLINE, duration=DurationSpec(Relation.LE, 2.6))
    except LimitError:
        return
    assert m.duration <= 2.6 * (1 + 1e-12), m.duration


def test_lspb_exact_reaches_its_via_points():
    points = np.array([[1.9177603147156619, 1.0997214360195429], [1.7225816493288058, -1.8503024458791886],
                       [1.81418496680718, -1.8520564436567983], [-2.5106842958189235, 2.131361845722421],
                       [2.1677009770660103, 2.2592225784994833]])
    lim = limits(2, [1.7737397, 1.77722221], [7.77727187, 2.33129832])
    m = plan(points, lim, Profile.LSPB_EXACT, duration=DurationSpec(Relation.GE, 20.0))
    for k, seg in enumerate(m.segments[:-1], start=1):
        assert close(seg.q1, points[k]), (k, seg.q1 - points[k])


def test_pinned_duration_too_short_names_the_limit():
    lim = limits(1, 2.0, 5.0)
    with pytest.raises(LimitError) as info:
        plan([[0.0], [1.0], [2.0]], lim, Profile.SPLINE, pinned=(0.2, None))
    assert info.value.joint == 0 and info.value.value > info.value.bound


def test_pinned_duration_too_short_points_at_the_pinned_segment():
    # No total duration can help a segment pinned to 0.2 s for 1 rad (a cubic needs 1.5 rad / 0.2 s).
    lim = limits(1, 2.0, 5.0)
    with pytest.raises(LimitError) as info:
        plan([[0.0], [1.0], [2.0]], lim, Profile.SPLINE, duration=DurationSpec(Relation.EQ, 5.0), pinned=(0.2, None))
    assert "`where duration = 0.2 s` on via point 1 is too short" in info.value.message
    assert info.value.hint == "give that segment more time"


@pytest.mark.parametrize("profile", [Profile.LSPB, Profile.SPLINE, Profile.TRAPEZOID])
def test_repeated_path_point_is_planned(profile):
    lim = limits(2, 2.0, 5.0)
    points = [[0.0, 0.0], [0.0, 0.0], [1.0, 1.0], [1.0, 1.0], [2.0, 0.0]]
    m = plan(points, lim, profile)
    assert close(m.at((m.t0 + m.duration))[0][0], [2.0, 0.0])


def test_poly434_with_a_lift_off_at_the_start_is_a_planning_error():
    lim = limits(2, 2.0, 5.0)
    with pytest.raises(PlanningError, match="lift-off point is the start"):
        plan([[0.0, 0.0], [0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], lim, Profile.POLY434)


def test_trapezoid_joint_moving_a_rounding_error_is_not_nan():
    lim = limits(2, 2.0, 5.0)
    points = np.array([[0.0, 0.3], [math.radians(60), 0.1 + 0.2]])
    m = plan(points, lim, Profile.TRAPEZOID)
    q, qd, qdd = m.at(grid(m))
    assert np.isfinite(q).all() and np.isfinite(qd).all() and np.isfinite(qdd).all()
    assert np.abs(q[:, 1] - 0.3).max() <= 1e-15


def test_trapezoid_slow_single_joint_fixed_duration_fits():
    lim = limits(1, 2.0, 5.0)
    m = plan([[0.0], [1.0]], lim, Profile.TRAPEZOID, duration=DurationSpec(Relation.EQ, 60.0))
    assert m.duration == 60.0


def test_trapezoid_slow_joint_beside_a_fast_one_fits():
    lim = limits(2, 1.0, 1.0)
    m = plan([[0.0, 0.0], [-1.0, -0.001]], lim, Profile.TRAPEZOID, duration=DurationSpec(Relation.EQ, 4.0))
    assert m.duration == 4.0
    free = plan([[0.0, 0.0], [-1.0, -1e-6]], lim, Profile.TRAPEZOID)
    assert free.stretch == 1.0 and free.duration == pytest.approx(2.0, rel=1e-12)


def test_with_duration_equals_is_exact_to_the_bit():
    lim = limits(2, 2.0, 5.0)
    points = np.array([[0.0, 0.0], [1.0, 0.5], [2.0, -0.3], [1.5, 0.2]])
    m = plan(points, lim, Profile.SPLINE, duration=DurationSpec(Relation.EQ, 3.45))
    assert m.duration == 3.45
    assert sum(s.duration for s in m.segments) == pytest.approx(3.45, rel=1e-15)



@pytest.mark.xfail(strict=True, reason="the segment times of a cubic through via points are balanced by "
                   "an iteration that does not converge here (all 40 rounds run, the best is kept): its "
                   "rounding grows round by round, so k = 3 changes the duration by 6e-7 of itself")
def test_speed_factor_3_divides_the_default_duration_of_a_cubic_through_via_points():
    """Found by test_speed_factor_divides_the_default_duration with other examples (whatever
    the rounding, a speed factor k should divide the default duration by k)."""
    points = np.array([[0.0], [1.0], [1.25], [2.25], [1.25]])
    lim = limits(1, 2.0, 1.0)
    base = plan(points, lim, Profile.CUBIC)
    scaled = plan(points, lim.scaled(3.0), Profile.CUBIC)
    assert scaled.duration == pytest.approx(base.duration / 3.0, rel=1e-9)  # got 2.3165054 for 2.3165041

# --- the linear solves written out (their round-off must not depend on the CPU) -------------


@settings(max_examples=60, deadline=None)
@given(st.integers(1, 30), st.integers(1, 7), st.integers(0, 2**32 - 1))
def test_tridiagonal_solve_agrees_with_lapack(size, columns, seed):
    """The spline's Thomas algorithm against numpy's LU solve, on systems shaped like the
    spline's (diagonal 4/h + 4/h', neighbours 2/h and 2/h', h from 1 ms to 100 s)."""
    from almove.planning.profiles.via_velocities import _tridiagonal

    rng = np.random.default_rng(seed)
    h = 10.0 ** rng.uniform(-3, 2, size + 1)
    lower, diag, upper = 2.0 / h[:-1], 4.0 / h[:-1] + 4.0 / h[1:], 2.0 / h[1:]
    rhs = rng.normal(size=(size, columns)) * diag[:, None]
    a = np.diag(diag) + np.diag(lower[1:], -1) + np.diag(upper[:-1], 1)
    x = _tridiagonal(lower, diag, upper, rhs)
    np.testing.assert_allclose(a @ x, rhs, rtol=1e-12, atol=1e-12 * np.abs(rhs).max())
    np.testing.assert_allclose(x, np.linalg.solve(a, rhs), rtol=1e-9, atol=1e-12 * np.abs(x).max())


@settings(max_examples=40, deadline=None)
@given(st.sampled_from([Profile.POLY434, Profile.POLY353]), st.integers(0, 2**32 - 1))
def test_434_353_conditions_are_met_exactly(profile, seed):
    """The 14 conditions (seeds/001) hold to rounding with the elimination written out, for
    segment times from 10 ms to 10 s."""
    from almove.planning.profiles.piecewise import DEGREES, coefficients

    rng = np.random.default_rng(seed)
    points = np.cumsum(rng.uniform(0.01, 1.0, 4) * rng.choice([-1, 1]))
    durations = 10.0 ** rng.uniform(-2, 1, 3)
    pieces = coefficients(points, durations, profile)

    def derivative(c, s, order):
        return sum(math.perm(k, order) * c[k] * s ** (k - order) for k in range(order, len(c)))

    scale = np.abs(points).max()
    for order in range(3):
        rate = scale / durations.min() ** order
        tol = 1e-9 * rate
        assert abs(derivative(pieces[0], 0.0, order) - (points[0] if order == 0 else 0.0)) <= tol
        assert abs(derivative(pieces[2], durations[2], order) - (points[3] if order == 0 else 0.0)) <= tol
        for i in range(2):  # continuity at lift-off and set-down
            assert abs(derivative(pieces[i], durations[i], order) - derivative(pieces[i + 1], 0.0, order)) <= tol
    assert abs(derivative(pieces[0], durations[0], 0) - points[1]) <= 1e-9 * scale
    assert abs(derivative(pieces[1], durations[1], 0) - points[2]) <= 1e-9 * scale
    assert [len(p) - 1 for p in pieces] == list(DEGREES[profile])


@settings(max_examples=80, deadline=None)
@given(st.sampled_from(["cubic", "quintic"]), st.integers(0, 2**32 - 1))
def test_rest_to_rest_time_is_where_a_limit_is_just_met(kind, seed):
    """The closed-form minimum time of one rest-to-rest cubic or quintic: at it, the binding
    joint's exact peak rate or acceleration (polynomial_ranges) equals its limit, and none is
    above."""
    from almove.planning.plan import derivative, polynomial_ranges
    from almove.planning.profiles.polynomial import CUBIC_PEAKS, QUINTIC_PEAKS, cubic, quintic, rest_to_rest_time

    rng = np.random.default_rng(seed)
    q0, q1 = rng.uniform(-3, 3, (2, 6))
    vmax, amax = 10.0 ** rng.uniform(-1, 1, 6), 10.0 ** rng.uniform(-1, 2, 6)
    T = rest_to_rest_time(CUBIC_PEAKS if kind == "cubic" else QUINTIC_PEAKS, q1 - q0, vmax, amax)
    c = cubic(q0, q1, 0.0, 0.0, T) if kind == "cubic" else quintic(q0, q1, 0.0, 0.0, 0.0, 0.0, T)
    qd = derivative(c)
    need = []
    for rows, bound, power in ((qd, vmax, 1.0), (derivative(qd), amax, 0.5)):
        low, high, _, _ = polynomial_ranges(rows, np.full(6, T))
        need.append((np.maximum(np.abs(low), np.abs(high)) / bound) ** power)
    assert np.max(need) == pytest.approx(1.0, rel=1e-12)


@settings(max_examples=60, deadline=None)
@given(st.integers(1, 7), st.integers(0, 2**32 - 1))
def test_trapezoid_minimum_time_is_ruckigs_time_optimum(dof, seed):
    """Differential: a `trapezoid` move with no duration clause takes the time-optimal
    rest-to-rest duration under the velocity and acceleration limits, which Ruckig computes with
    its jerk limit set to infinity (an acceleration-limited optimum, like almove's)."""
    ruckig = pytest.importorskip("ruckig")
    rng = np.random.default_rng(seed)
    start, target = rng.uniform(-3, 3, (2, dof))
    vmax, amax = 10.0 ** rng.uniform(-1, 1, dof), 10.0 ** rng.uniform(-1, 2, dof)
    ours = plan([start, target], limits(dof, vmax, amax), Profile.TRAPEZOID).duration
    inp = ruckig.InputParameter(dof)
    inp.current_position, inp.target_position = list(start), list(target)
    inp.max_velocity, inp.max_acceleration, inp.max_jerk = list(vmax), list(amax), [math.inf] * dof
    trajectory = ruckig.Trajectory(dof)
    ruckig.Ruckig(dof).calculate(inp, trajectory)
    assert ours == pytest.approx(trajectory.duration, rel=1e-9)


@pytest.mark.parametrize("c", [1.0, 1.1, 1.25])
def test_a_spline_pinned_at_its_own_free_time_or_longer_is_planned(c):
    """A spline's pinned segment gets its end velocities from its free neighbours: stretching
    them alike once stalled a hair above the limit (0.500009 rad/s) and refused the pin as too
    short, although the free motion itself has that segment time."""
    lim = Limits(qmin=np.array([-100.0]), qmax=np.array([100.0]), vmax=np.array([0.5]), amax=np.array([1.0]),
                 units=("rad",))
    points = np.array([[0.0], [-1.0], [-2.0], [-1.5]])
    free = plan(points, lim, Profile.SPLINE, sync=True, duration=free_spec(Profile.SPLINE, points, lim))
    pin = c * free.segments[1].duration
    m = plan(points, lim, Profile.SPLINE, sync=True, duration=DurationSpec(), pinned=[None, pin, None])
    assert m.segments[1].duration == pytest.approx(pin, rel=1e-12)
    _, qd, qdd = m.at(grid(m, 4000))
    assert np.abs(qd).max() <= 0.5 * (1 + 1e-9) and np.abs(qdd).max() <= 1.0 * (1 + 1e-9)
