"""Batch planning: ``polynomial_ranges`` (exact extremes of polynomial pieces) against dense
sampling, ``PieceTable``/``Segment.at`` against ``JointPieces.evaluate``, and the minimum-time
policy (docs/motion.md, "Durations" 3) against TOPP-RA."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import almove
from almove.errors import LimitError
from almove.execution.validate import validate
from almove.planning.plan import NCOEF, Segment, polynomial_ranges

SETTINGS = dict(derandomize=True, database=None, deadline=None)
DENSE = 4001  # samples per piece for the sampled reference


def coefficient():
    """0, or a magnitude in [1e-3, 10]: polynomials whose terms are all of a size that means
    something (tiny terms that are rounding: the fixed cases below)."""
    return st.one_of(st.just(0.0), st.floats(1e-3, 10.0), st.floats(-10.0, -1e-3))


def polyval(coeffs: np.ndarray, t: np.ndarray) -> np.ndarray:
    return np.polynomial.polynomial.polyval(t, coeffs)


@st.composite
def polynomials(draw):
    """K rows of coefficients of degree <= 5 (some with roots placed inside the interval,
    some with trailing zeros) and lengths [s]."""
    k = draw(st.integers(1, 8))
    rows, lengths = [], []
    for _ in range(k):
        length = draw(st.floats(1e-3, 10.0))
        degree = draw(st.integers(0, 5))
        if draw(st.booleans()):  # p' with roots inside (0, length): interior extremes for sure
            roots = [draw(st.floats(0.0, 1.0)) * length for _ in range(max(degree - 1, 0))]
            slope = np.polynomial.polynomial.polyfromroots(roots) * draw(st.floats(-10, 10).filter(lambda x: abs(x) > 1e-3))
            c = np.concatenate([[draw(coefficient())], slope / np.arange(1, len(slope) + 1)])
        else:
            c = np.array([draw(coefficient()) for _ in range(degree + 1)])
        row = np.zeros(NCOEF)
        row[:len(c)] = c[:NCOEF]
        rows.append(row)
        lengths.append(length)
    return np.array(rows), np.array(lengths)


@settings(max_examples=300, **SETTINGS)
@given(case=polynomials())
def test_polynomial_ranges_bound_dense_samples_and_are_attained(case):
    coeffs, lengths = case
    low, high, t_low, t_high = polynomial_ranges(coeffs, lengths)
    for k in range(len(coeffs)):
        t = np.linspace(0.0, lengths[k], DENSE)
        values = polyval(coeffs[k], t)
        scale = max(1.0, float(np.abs(values).max()))
        assert low[k] <= values.min() + 1e-9 * scale
        assert high[k] >= values.max() - 1e-9 * scale
        assert 0.0 <= t_low[k] <= lengths[k] and 0.0 <= t_high[k] <= lengths[k]
        assert abs(polyval(coeffs[k], t_low[k]) - low[k]) <= 1e-9 * scale  # attained
        assert abs(polyval(coeffs[k], t_high[k]) - high[k]) <= 1e-9 * scale


def test_polynomial_ranges_textbook_values():
    """t - t^2 on [0, 1]: max 1/4 at t = 1/2; (t - 1/2)^4 on [0, 1]: min 0 at 1/2 (p' has a
    triple root); t^3 - 3t on [0, 2]: min -2 at t = 1, max 2 at t = 2."""
    coeffs = np.zeros((3, NCOEF))
    coeffs[0, :3] = [0, 1, -1]
    coeffs[1, :5] = np.polynomial.polynomial.polyfromroots([0.5] * 4)
    coeffs[2, :4] = [0, -3, 0, 1]
    low, high, t_low, t_high = polynomial_ranges(coeffs, np.array([1.0, 1.0, 2.0]))
    np.testing.assert_allclose(high[0], 0.25, atol=1e-15)
    np.testing.assert_allclose(t_high[0], 0.5, atol=1e-12)
    np.testing.assert_allclose(low[1], 0.0, atol=1e-15)
    np.testing.assert_allclose(high[1], 0.0625, atol=1e-15)
    np.testing.assert_allclose([low[2], high[2], t_low[2], t_high[2]], [-2, 2, 1, 2], atol=1e-12)


def test_polynomial_ranges_with_a_tiny_cubic_coefficient():
    """p = t - t^2 + 1e-18 t^3 on [0, 1] (a parabola whose cubic term is rounding) peaks at
    t ~ 1/2 at 1/4; p' = 1 - 2t + 3e-18 t^2 has roots ~1/2 and ~6.7e17."""
    coeffs = np.zeros((1, NCOEF))
    coeffs[0, :4] = [0.0, 1.0, -1.0, 1e-18]
    _, high, _, t_high = polynomial_ranges(coeffs, np.array([1.0]))
    np.testing.assert_allclose(high[0], 0.25, atol=1e-12)  # actual: 0.0 at t = 0
    np.testing.assert_allclose(t_high[0], 0.5, atol=1e-6)


def test_polynomial_ranges_with_a_subnormal_leading_coefficient():
    """p = 6 t^3 + 2.2e-308 t^4 on [0, 1] is 6 t^3 to every digit: low 0 at 0, high 6 at 1."""
    coeffs = np.zeros((1, NCOEF))
    coeffs[0, 3:5] = [6.0, 2.2250738585072014e-308]
    with np.errstate(over="ignore"):
        low, high, _, _ = polynomial_ranges(coeffs, np.array([1.0]))
    np.testing.assert_allclose([low[0], high[0]], [0.0, 6.0], atol=1e-12)


# --- PieceTable / Segment.at against JointPieces.evaluate -------------------------------------

MULTI_PIECE = {
    "lspb": "with profile = lspb",
    "trapezoid, not synchronized": "with profile = trapezoid with synchronized = false",
    "lspb, 3 vias": "via joints(20*deg, 30*deg, -150*deg, 10*deg, 30*deg, 10*deg), "
                    "joints(-10*deg, 60*deg, -120*deg, -20*deg, 60*deg, -30*deg) with profile = lspb",
}


@pytest.fixture(scope="module", params=list(MULTI_PIECE), ids=list(MULTI_PIECE))
def multi_piece_segments(request) -> list[Segment]:
    source = ("move barm to joints(40*deg, 20*deg, -100*deg, 30*deg, 80*deg, 50*deg) "
              + MULTI_PIECE[request.param] + ";\n")
    plan = almove.Session().plan(source)
    segments = [s for m in plan.motions for s in m.segments]
    assert any(len(p.starts) > 1 for s in segments for p in s.joints)  # pieces to stitch together
    return segments


@settings(max_examples=30, **SETTINGS)
@given(u=st.lists(st.floats(0.0, 1.0), min_size=1, max_size=60), ordered=st.booleans())
def test_segment_at_equals_each_joints_own_pieces(multi_piece_segments, u, ordered):
    for segment in multi_piece_segments:
        tau = np.array(u) * segment.duration
        if ordered:
            tau = np.sort(tau)
        breakpoints = np.unique(np.concatenate([p.starts for p in segment.joints]))
        tau = np.concatenate([tau, breakpoints])  # exactly at every joint's breakpoints too
        q, qd, qdd = segment.at(segment.t0 + tau)
        for j, pieces in enumerate(segment.joints):
            for order, got in enumerate((q, qd, qdd)):
                expected = pieces.evaluate(np.clip(segment.t0 + tau - segment.t0, 0, segment.duration), order)
                scale = max(1.0, float(np.abs(expected).max()))
                np.testing.assert_allclose(got[:, j], expected, rtol=0, atol=1e-9 * scale)


# --- minimum time against TOPP-RA ------------------------------------------------------------

HOME = np.radians([0, 45, -180, 0, 45, 0])
VIAS = np.radians([[10, 50, -150, 10, 40, 10], [20, 60, -140, 20, 30, 20], [30, 40, -160, 0, 50, -10],
                   [15, 55, -130, -20, 35, 30], [-10, 45, -170, 10, 60, 0], [0, 70, -150, 30, 20, -20],
                   [25, 35, -120, -10, 45, 10], [-20, 50, -140, 0, 30, 40], [5, 65, -160, 20, 50, -30],
                   [10, 45, -180, 0, 45, 0]])  # benchmarks/run.py's via points
VIA_SETS = {
    "benchmark 10 vias": VIAS,
    "one via": np.radians([[40, 10, -120, 30, 70, -40], [-20, 60, -200, -30, 20, 60]]),
    "three vias": np.radians([[30, 30, -160, 0, 45, 0], [30, 30, -160, 60, 45, 0], [0, 80, -100, 60, 0, 90],
                              [-30, 20, -150, 0, 90, 0]]),
}
VMAX, AMAX = 2.0, 5.0  # [rad/s], [rad/s^2] on every joint


def joints(q) -> str:
    return f"joints({', '.join(f'{float(v)!r}*rad' for v in q)})"


def program(vias: np.ndarray, clause: str = "") -> str:
    arm = (f"arm m = puma560(vmax = {VMAX}*rad/seconds, amax = {AMAX}*rad/seconds^2, qmin = -10*rad, "
           f"qmax = 10*rad) from {joints(HOME)};\n")
    via = f" via {', '.join(joints(q) for q in vias[:-1])}" if len(vias) > 1 else ""
    return arm + f"move m to {joints(vias[-1])}{via}{clause};\n"


def toppra_duration(waypoints: np.ndarray) -> float:
    ta = pytest.importorskip("toppra")
    import toppra.algorithm
    import toppra.constraint

    ta.setup_logging("WARNING")
    path = ta.SplineInterpolator(np.linspace(0, 1, len(waypoints)), waypoints)
    dof = waypoints.shape[1]
    limits = [toppra.constraint.JointVelocityConstraint(np.tile([[-VMAX, VMAX]], (dof, 1))),
              toppra.constraint.JointAccelerationConstraint(np.tile([[-AMAX, AMAX]], (dof, 1)))]
    solver = toppra.algorithm.TOPPRA(limits, path, gridpoints=np.linspace(0, 1, 2001),
                                     parametrizer="ParametrizeConstAccel")
    return float(solver.compute_trajectory().duration)


@pytest.fixture(scope="module", params=list(VIA_SETS), ids=list(VIA_SETS))
def default_motion(request):
    vias = VIA_SETS[request.param]
    session = almove.Session()
    result = session.run(program(vias), rate=200.0)
    return vias, session, result


@pytest.mark.xdist_group("toppra")  # one worker imports TOPP-RA (seconds)
def test_default_duration_is_within_1_2x_of_toppra_and_keeps_the_limits(default_motion):
    vias, session, result = default_motion
    theirs = toppra_duration(np.vstack([HOME, vias]))  # the time-optimal timing of a spline path
    ours = result.plan.motions[-1].duration
    assert ours <= 1.2 * theirs, (ours, theirs)
    assert validate(result.trajectories, session.models) == []


@settings(max_examples=12, **SETTINGS)
@given(factor=st.one_of(st.just(1.0), st.floats(1.0, 3.0)))
def test_a_fixed_duration_at_least_the_default_never_breaks_a_limit(default_motion, factor):
    """Policy 1-2: T at least the minimum time fits (the fastest motion's segment split,
    scaled to T, does), so planning never raises a LimitError."""
    vias, _, result = default_motion
    asked = float(result.plan.motions[-1].duration * factor)
    session = almove.Session()
    try:
        planned = session.run(program(vias, f" with duration = {asked!r}*seconds"), rate=50.0)
    except LimitError as e:  # pragma: no cover - the failure message is the report
        pytest.fail(f"with duration = {asked!r} s (default {result.plan.motions[-1].duration!r} s): {e}")
    assert math.isclose(planned.plan.motions[-1].duration, asked, rel_tol=1e-12)
    assert validate(planned.trajectories, session.models) == []
