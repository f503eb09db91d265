"""The worked trajectory examples of the seed notes, through the Python API.

Each test runs the golden program of the same example (programs/seeds/NAME.al) with
``almove.Session().run(source)`` and checks the numbers of the notes, in the notes' units
(degrees, inches, seconds), to 1e-4:

- the sampled trajectory (``result.trajectories[arm]``: ``t``, ``q``, ``qd``, ``qdd``) at the
  times the notes tabulate, which lie on the 100 Hz sample grid;
- the planned segments (``result.plan.motions[i].segments``: ``t0``, ``duration``, ``at(t)``)
  for segment times, for values between samples and for continuity at the path points.

The reference values are those of the notes or their recomputation; where a value rounded to 6
significant digits is not within 1e-4 of the exact one, the exact expression is written with
the rounded value beside it.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

import almove
from almove.errors import ExecutionError, LimitError, Quantity

SEEDS = Path(__file__).resolve().parents[2] / "programs" / "seeds"
DEG = math.pi / 180  # rad per degree
INCH = 0.0254  # m per inch
TOL = 1e-4  # in the notes' units


def run_program(name: str):
    return almove.Session().run((SEEDS / name).read_text(), filename=name)


def run_source(source: str):
    return almove.Session().run(source, filename="seed.al")


def sampled(result, arm: str, t: float, unit: float, joint: int = 0) -> np.ndarray:
    """(q, qd, qdd) of the trajectory sample at time t, in ``unit`` (and per s, per s^2)."""
    tr = result.trajectories[arm]
    index = np.flatnonzero(np.abs(tr.t - t) < 1e-9)
    assert len(index) == 1, f"no sample of {arm} at t = {t}"
    k = index[0]
    return np.array([tr.q[k, joint], tr.qd[k, joint], tr.qdd[k, joint]]) / unit


def check_table(result, arm: str, unit: float, rows, joint: int = 0) -> None:
    """rows: (t, q, qd, qdd); None where the notes' value is not checked (an acceleration step)."""
    for t, *ref in rows:
        got = sampled(result, arm, t, unit, joint)
        for name, g, r in zip(("q", "qd", "qdd"), got, ref):
            if r is not None:
                assert g == pytest.approx(r, abs=TOL), f"{arm}: {name}({t}) = {g}, expected {r}"


def state(segment, t: float, unit: float, joint: int = 0) -> np.ndarray:
    """(q, qd, qdd) of one planned segment at program time t, in ``unit``."""
    q, qd, qdd = segment.at(t)
    return np.array([q[0, joint], qd[0, joint], qdd[0, joint]]) / unit


def coefficients(segment, degree: int, unit: float, joint: int = 0) -> np.ndarray:
    """The segment's polynomial in its own time, ascending powers, in ``unit``: fitted exactly
    (least squares on 4 (degree + 1) points of an exact polynomial) from ``at()``."""
    u = np.linspace(0.0, 1.0, 4 * (degree + 1))
    q, _, _ = segment.at(segment.t0 + u * segment.duration)
    b = np.polynomial.polynomial.polyfit(u, q[:, joint] / unit, degree)
    return b / segment.duration ** np.arange(degree + 1)


def check_continuous(segments, unit: float, joint: int = 0) -> None:
    """Position, velocity and acceleration agree where consecutive segments meet."""
    for before, after in zip(segments[:-1], segments[1:]):
        assert before.t0 + before.duration == pytest.approx(after.t0, abs=1e-12)
        end = state(before, before.t0 + before.duration, unit, joint)
        start = state(after, after.t0, unit, joint)
        np.testing.assert_allclose(end, start, atol=TOL, rtol=0)


# --- Craig, Example 7.1 (seed 003): cubic 15 -> 75 deg in 3 s ------------------------------


def test_craig_7_1_cubic():
    result = run_program("craig_7_1_cubic.al")
    check_table(result, "a", DEG, [
        (0.0, 15, 0, 40),
        (0.5, 19.4444, 16.6667, 26.6667),
        (1.0, 30.5556, 26.6667, 13.3333),
        (1.5, 45, 30, 0),
        (2.0, 59.4444, 26.6667, -13.3333),
        (2.5, 70.5556, 16.6667, -26.6667),
        (3.0, 75, 0, -40),
    ])
    (motion,) = result.plan.motions
    (segment,) = motion.segments
    assert (segment.t0, segment.duration) == pytest.approx((0.0, 3.0), abs=1e-12)
    np.testing.assert_allclose(coefficients(segment, 3, DEG), [15, 0, 20, -4.44444], atol=TOL, rtol=0)


# --- Craig, Example 7.2 (seed 003): C^2 two-cubic spline through one via point ---------------


def test_craig_7_2_spline_case_b():
    """0 -> 60 -> 30 deg, tf1 = tf2 = 2 s: the coefficients of the notes' solution."""
    result = run_program("craig_7_2_spline.al")
    motion = next(m for m in result.plan.motions if m.arm == "a")
    first, second = motion.segments
    assert (first.t0, first.duration, second.t0, second.duration) == pytest.approx((0, 2, 2, 2), abs=1e-12)
    np.testing.assert_allclose(coefficients(first, 3, DEG), [0, 0, 39.375, -12.1875], atol=TOL, rtol=0)
    np.testing.assert_allclose(coefficients(second, 3, DEG), [60, 11.25, -33.75, 10.3125], atol=TOL, rtol=0)
    # Via velocity 11.25 deg/s and acceleration -67.5 deg/s^2, the same on both sides.
    np.testing.assert_allclose(state(first, 2.0, DEG), [60, 11.25, -67.5], atol=TOL, rtol=0)
    np.testing.assert_allclose(state(second, 2.0, DEG), [60, 11.25, -67.5], atol=TOL, rtol=0)
    check_continuous(motion.segments, DEG)
    # Start and goal at rest; start acceleration 78.75, goal acceleration 56.25 deg/s^2.
    check_table(result, "a", DEG, [(0.0, 0, 0, 78.75), (2.0, 60, 11.25, -67.5), (4.0, 30, 0, 56.25)])


def test_craig_7_2_spline_case_a_is_example_7_1():
    """15 -> 45 -> 75 deg, tf = 1.5 s: the spline is the single cubic of Example 7.1."""
    result = run_program("craig_7_2_spline.al")
    motion = next(m for m in result.plan.motions if m.arm == "b")
    first, second = motion.segments
    np.testing.assert_allclose(coefficients(first, 3, DEG), [15, 0, 20, -4.44444], atol=TOL, rtol=0)
    np.testing.assert_allclose(coefficients(second, 3, DEG), [45, 30, 0, -4.44444], atol=TOL, rtol=0)
    np.testing.assert_allclose(state(first, 1.5, DEG), [45, 30, 0], atol=TOL, rtol=0)
    check_continuous(motion.segments, DEG)
    check_table(result, "b", DEG, [
        (0.0, 15, 0, 40), (0.5, 19.4444, 16.6667, 26.6667), (1.0, 30.5556, 26.6667, 13.3333),
        (1.5, 45, 30, 0), (2.0, 59.4444, 26.6667, -13.3333), (2.5, 70.5556, 16.6667, -26.6667),
        (3.0, 75, 0, -40),
    ])


# --- Niku, Examples 5.1 and 5.2 (seed 002) ------------------------------------------------


NIKU_5_1 = [
    (0.0, 30, 0, 10.8),
    (1.0, 34.68, 8.64, 6.48),
    (2.0, 45.84, 12.96, 2.16),
    (3.0, 59.16, 12.96, -2.16),
    (4.0, 70.32, 8.64, -6.48),
]


def test_niku_5_1_cubic():
    result = run_program("niku_5_1_cubic.al")
    check_table(result, "a", DEG, NIKU_5_1 + [(5.0, 75, 0, -10.8)])
    (segment,) = result.plan.motions[0].segments
    np.testing.assert_allclose(coefficients(segment, 3, DEG), [30, 0, 5.4, -0.72], atol=TOL, rtol=0)
    assert state(segment, 2.5, DEG) == pytest.approx([52.5, 13.5, 0], abs=TOL)


def test_niku_5_2_a_stop_at_the_via_point():
    """Two rest-to-rest cubics: Example 5.1, then 75 -> 105 deg in 3 s."""
    result = run_program("niku_5_2a_stop.al")
    first, second = result.plan.motions
    (s1,), (s2,) = first.segments, second.segments
    assert (s1.t0, s1.duration, s2.t0, s2.duration) == pytest.approx((0, 5, 5, 3), abs=1e-12)
    np.testing.assert_allclose(coefficients(s1, 3, DEG), [30, 0, 5.4, -0.72], atol=TOL, rtol=0)
    np.testing.assert_allclose(coefficients(s2, 3, DEG), [75, 0, 10, -2.22222], atol=TOL, rtol=0)
    # At rest at the via point; the acceleration jumps from -10.8 to +20 deg/s^2.
    np.testing.assert_allclose(state(s1, 5.0, DEG), [75, 0, -10.8], atol=TOL, rtol=0)
    np.testing.assert_allclose(state(s2, 5.0, DEG), [75, 0, 20], atol=TOL, rtol=0)
    check_table(result, "a", DEG, NIKU_5_1 + [
        (6.0, 82.7778, 13.3333, 6.66667),
        (6.5, 90, 15, 0),
        (7.0, 97.2222, 13.3333, -6.66667),
        (8.0, 105, 0, -20),
    ])


def test_niku_5_2_b_heuristic_via_velocity():
    """`cubic`: via velocity (9 + 10)/2 = 9.5 deg/s by Craig's heuristic."""
    result = run_program("niku_5_2b_heuristic.al")
    (motion,) = result.plan.motions
    s1, s2 = motion.segments
    assert (s1.t0, s1.duration, s2.t0, s2.duration) == pytest.approx((0, 5, 5, 3), abs=1e-12)
    np.testing.assert_allclose(coefficients(s1, 3, DEG), [30, 0, 3.5, -0.34], atol=TOL, rtol=0)
    np.testing.assert_allclose(coefficients(s2, 3, DEG), [75, 9.5, 3.66667, -1.16667], atol=TOL, rtol=0)
    # Velocity continuous at the via point, the acceleration jumps from -3.2 to 7.33333.
    np.testing.assert_allclose(state(s1, 5.0, DEG), [75, 9.5, -3.2], atol=TOL, rtol=0)
    np.testing.assert_allclose(state(s2, 5.0, DEG), [75, 9.5, 7.33333], atol=TOL, rtol=0)
    check_table(result, "a", DEG, [
        (0.0, 30, 0, None), (1.0, 33.16, None, None), (2.0, 41.28, None, None),
        (3.0, 52.32, None, None), (4.0, 64.24, None, None), (5.0, 75, 9.5, None),
        (6.0, 87, None, None), (7.0, 99.3333, None, None), (8.0, 105, 0, None),
    ])


def test_niku_5_2_b_with_the_via_velocity_given():
    """`where velocity = joints(9.5 deg/s)` on the via point gives the same cubics as the heuristic."""
    result = run_source("arm a = onelink from joints(30*deg);\n"
                        "move a to joints(105*deg) via joints(75*deg) where duration = 5*seconds\n"
                        "  where velocity = joints(9.5*deg/seconds) with duration = 8*seconds with profile = cubic;\n")
    s1, s2 = result.plan.motions[0].segments
    np.testing.assert_allclose(coefficients(s1, 3, DEG), [30, 0, 3.5, -0.34], atol=TOL, rtol=0)
    np.testing.assert_allclose(coefficients(s2, 3, DEG), [75, 9.5, 3.66667, -1.16667], atol=TOL, rtol=0)


def test_niku_5_2_c_acceleration_continuous_via():
    """`spline` with tf1 = 5, tf2 = 3 s: via velocity 14.4375 deg/s, via acceleration 0.75."""
    result = run_program("niku_5_2c_spline.al")
    (motion,) = result.plan.motions
    s1, s2 = motion.segments
    np.testing.assert_allclose(coefficients(s1, 3, DEG), [30, 0, 2.5125, -0.1425], atol=TOL, rtol=0)
    np.testing.assert_allclose(coefficients(s2, 3, DEG), [75, 14.4375, 0.375, -0.618056], atol=TOL, rtol=0)
    np.testing.assert_allclose(state(s1, 5.0, DEG), [75, 14.4375, 0.75], atol=TOL, rtol=0)
    np.testing.assert_allclose(state(s2, 5.0, DEG), [75, 14.4375, 0.75], atol=TOL, rtol=0)
    check_continuous(motion.segments, DEG)
    check_table(result, "a", DEG, [
        (0.0, 30, 0, 5.025), (1.0, 32.37, None, None), (2.0, 38.91, None, None),
        (3.0, 48.765, None, None), (4.0, 61.08, None, None), (5.0, 75, 14.4375, 0.75),
        (6.0, 89.1944, None, None),
        (7.0, 100 + 31 / 72, None, None),  # 100.431
        (8.0, 105, 0, -10.375),
    ])


@pytest.mark.skip(reason="Niku 5.3 needs end accelerations of +5 and -5 deg/s^2; the `quintic` "
                         "profile always has zero end accelerations and no clause sets them, so the "
                         "example cannot be written in almove")
def test_niku_5_3_quintic():
    """c = [30, 0, 2.5, 1.6, -0.58, 0.0464]; theta(1..4) = 33.5664, 45.0048, 59.9952, 71.4336."""


# --- Niku, Example 5.4 (seed 002): LSPB 30 -> 70 deg in 5 s, cruise 10 deg/s -------------------


NIKU_5_4 = [
    (0.0, 30, 0, 10), (0.5, 31.25, 5, 10), (1.0, 35, 10, None), (2.0, 45, 10, 0),
    (2.5, 50, 10, 0), (3.0, 55, 10, 0), (4.0, 65, 10, None), (4.5, 68.75, 5, -10), (5.0, 70, 0, -10),
]


def check_niku_5_4_blends(segment) -> None:
    """t_b = 1 s: acceleration 10 deg/s^2 on [0, 1), 0 on (1, 4), -10 on (4, 5]."""
    for t, acc in ((1 - 1e-6, 10), (1 + 1e-6, 0), (4 - 1e-6, 0), (4 + 1e-6, -10)):
        assert state(segment, t, DEG)[2] == pytest.approx(acc, abs=TOL), t
    np.testing.assert_allclose(state(segment, 1.0, DEG)[:2], [35, 10], atol=TOL, rtol=0)  # theta_A
    np.testing.assert_allclose(state(segment, 4.0, DEG)[:2], [65, 10], atol=TOL, rtol=0)  # theta_B


def test_niku_5_4_lspb_blend_acceleration():
    result = run_program("niku_5_4_lspb.al")
    (segment,) = result.plan.motions[0].segments
    assert segment.duration == pytest.approx(5.0, abs=1e-12)
    check_table(result, "a", DEG, NIKU_5_4)
    check_niku_5_4_blends(segment)


def test_niku_5_4_as_a_trapezoid_with_the_blend_acceleration():
    """The same motion written as a `trapezoid` with a fixed duration and a 10 deg/s^2 blend."""
    result = run_source("arm a = onelink from joints(30*deg);\n"
                        "move a to joints(70*deg) with duration = 5*seconds with profile = trapezoid\n"
                        "  with acceleration = 10*deg/seconds^2;\n")
    (segment,) = result.plan.motions[0].segments
    check_table(result, "a", DEG, NIKU_5_4)
    check_niku_5_4_blends(segment)


@pytest.mark.parametrize("profile", ["lspb", "trapezoid"])
def test_niku_5_4_cruise_velocity(profile):
    """Niku's own parameterisation: the cruise velocity omega = 10 deg/s gives t_b = 1 s."""
    result = run_source("arm a = onelink from joints(30*deg);\n"
                        f"move a to joints(70*deg) with duration = 5*seconds with profile = {profile}\n"
                        "  with velocity = 10*deg/seconds;\n")
    (segment,) = result.plan.motions[0].segments
    check_table(result, "a", DEG, NIKU_5_4)
    check_niku_5_4_blends(segment)


def test_lspb_blend_acceleration_with_free_duration():
    """A free duration is stretched until the motion fits (docs/motion.md, "Durations" 5): with a
    10 deg/s^2 blend, 40 deg need at least 2 sqrt(40/10) = 4 s."""
    result = run_source("arm a = onelink from joints(30*deg);\n"
                        "move a to joints(70*deg) with profile = lspb with acceleration = 10*deg/seconds^2;\n")
    (segment,) = result.plan.motions[0].segments
    assert segment.duration >= 4.0 - 1e-9
    assert abs(state(segment, 0.0, DEG)[2]) == pytest.approx(10, abs=TOL)
    assert state(segment, segment.duration, DEG)[0] == pytest.approx(70, abs=TOL)


def test_lspb_blend_acceleration_too_small_for_fixed_duration():
    with pytest.raises(ExecutionError, match="would reach an acceleration of"):
        run_source("arm a = onelink from joints(30*deg);\n"
                   "move a to joints(70*deg) with duration = 5*seconds with profile = lspb\n"
                   "  with acceleration = 5*deg/seconds^2;\n")


# --- Craig, Example 7.3: LSPB through via points 10, 35, 25, 10 deg --------------------------


def test_craig_7_3_lspb_via_points():
    result = run_program("craig_7_3_lspb_via.al")
    (motion,) = result.plan.motions
    times = [value for s in motion.segments for value in (s.t0, s.duration)]
    assert times == pytest.approx([0, 2, 2, 1, 3, 3], abs=1e-12)
    check_table(result, "a", DEG, [
        (0.0, 10, 0, 50), (0.5, 14.9038, 13.3975, 0), (1.0, 21.6025, 13.3975, 0),
        (1.5, 28.3013, 13.3975, 0), (2.0, 33.6314, 1.69873, -50), (2.5, 30, -10, 0),
        (3.0, 25.0604, -7.54312, 50), (3.5, 22.4569, -5.08623, 0), (4.0, 19.9138, -5.08623, 0),
        (5.0, 14.8275, -5.08623, 0), (5.5, 12.2844, -5.08623, 0), (6.0, 10, 0, 50),
    ])

    def at(t):
        segment = next(s for s in motion.segments if s.t0 <= t <= s.t0 + s.duration)
        return state(segment, t, DEG)

    # Blend windows: t1 = 0.267949, t2 = 0.467949, t3 = 0.0982753, t4 = 0.101725 s.
    windows = [(0.0, 0.267949, 50), (1.76603, 2.23397, -50), (2.95086, 3.04914, 50), (5.89828, 6.0, 50)]
    eps = 2e-5  # the window ends are given to 6 digits
    for lo, hi, acc in windows:
        assert at(lo + eps)[2] == pytest.approx(acc, abs=TOL) and at(hi - eps)[2] == pytest.approx(acc, abs=TOL)
        if lo > 0:
            assert at(lo - eps)[2] == pytest.approx(0, abs=TOL)
        if hi < 6:
            assert at(hi + eps)[2] == pytest.approx(0, abs=TOL)
    # Linear velocities on the linear portions (t12 = 1.49808, t23 = 0.716888, t34 = 2.84914 s).
    assert at(1.0)[1] == pytest.approx(13.3975, abs=TOL)
    assert at(2.5)[1] == pytest.approx(-10, abs=TOL)
    assert at(4.5)[1] == pytest.approx(-5.08623, abs=TOL)
    # Velocity continuous everywhere (position too), the via points missed by theta_k t_k^2 / 8.
    check_continuous(motion.segments, DEG)
    for lo, hi, _ in windows:
        for edge in (lo, hi):
            if 0 < edge < 6:
                np.testing.assert_allclose(at(edge - 1e-9)[:2], at(edge + 1e-9)[:2], atol=TOL, rtol=0)
    assert at(2.0)[0] - 35 == pytest.approx(-1.3686, abs=TOL)
    assert at(3.0)[0] - 25 == pytest.approx(0.0603628, abs=TOL)


# --- The coffee 'bot (seed 001) ------------------------------------------------------------


def test_coffee_bot_cubic():
    result = run_program("coffee_cubic.al")
    (segment,) = result.plan.motions[0].segments
    np.testing.assert_allclose(coefficients(segment, 3, INCH), [0, 0, 114, -152], atol=TOL, rtol=0)
    check_table(result, "a", INCH, [(0.0, 0, 0, 228), (0.25, 4.75, 28.5, 0), (0.5, 9.5, 0, -228)])
    for t, ref in ((0.125, [1.48438, 21.375, 114]), (0.375, [8.01562, 21.375, -114])):
        np.testing.assert_allclose(state(segment, t, INCH), ref, atol=TOL, rtol=0)


POLY = {  # the 0.1 / 0.3 / 0.1 s instance: ascending coefficients per segment, inch units
    "poly434": ([0, 0, 0, 1875, -8750], [1, 21.25, 37.5, -250 / 3], [8.5, 21.25, -37.5, -1625, 8750]),
    "poly353": ([0, 0, 0, 1000],
                [1, 30, 300, -41000 / 9, 175000 / 9, -700000 / 27],  # -4555.56, 19444.4, -25925.9
                [8.5, 30, -300, 1000]),
}
KNOTS = {"poly434": (21.25, 75), "poly353": (30, 600)}  # velocity, |acceleration| at both knots


@pytest.mark.parametrize("arm, profile", [("p", "poly434"), ("q", "poly353")])
def test_coffee_bot_434_353_seed_instance(arm, profile):
    """0 -> lift-off 1 in -> set-down 8.5 in -> 9.5 in in 0.1, 0.3 and 0.1 s. The segment times
    cannot be asked for (`where duration` belongs to via points, and the lift-off and set-down
    points come from `with departure` and `with approach`); limits with minimum times 1 : 3 : 1
    make the planner split 0.5 s that way."""
    result = run_program("coffee_434_353.al")
    motion = next(m for m in result.plan.motions if m.arm == arm)
    segments = motion.segments
    assert [s.duration for s in segments] == pytest.approx([0.1, 0.3, 0.1], abs=1e-9)
    for segment, ref in zip(segments, POLY[profile]):
        np.testing.assert_allclose(coefficients(segment, len(ref) - 1, INCH), ref, atol=TOL, rtol=0)
    check_continuous(segments, INCH)
    v, a = KNOTS[profile]
    np.testing.assert_allclose(state(segments[0], segments[1].t0, INCH), [1, v, a], atol=TOL, rtol=0)
    np.testing.assert_allclose(state(segments[2], segments[2].t0, INCH), [8.5, v, -a], atol=TOL, rtol=0)
    np.testing.assert_allclose(state(segments[0], segments[0].t0, INCH), [0, 0, 0], atol=TOL, rtol=0)
    np.testing.assert_allclose(state(segments[2], segments[2].t0 + segments[2].duration, INCH), [9.5, 0, 0],
                               atol=TOL, rtol=0)


def coffee_minimum_times() -> np.ndarray:
    """Seed 000's minimum times under the slide's 1 m/s and 10 m/s^2, for 1, 7.5 and 1 inch."""
    v, a = 1.0, 10.0
    out = []
    for d in (1 * INCH, 7.5 * INCH, 1 * INCH):
        out.append(d / v + v / a if d >= v * v / a else 2 * math.sqrt(d / a))
    return np.array(out)


def test_coffee_bot_434_segment_times_chosen_by_the_planner():
    """Under the slide's own limits the 0.5 s are split in proportion to the minimum times."""
    result = run_program("coffee_434_353_policy.al")
    motion = next(m for m in result.plan.motions if m.arm == "p")
    minimum = coffee_minimum_times()
    expected = 0.5 * minimum / minimum.sum()  # 0.102416, 0.295167, 0.102416 s
    assert [s.duration for s in motion.segments] == pytest.approx(list(expected), abs=1e-9)
    assert list(expected) == pytest.approx([0.102416, 0.295167, 0.102416], abs=1e-6)
    check_continuous(motion.segments, INCH)
    first, _, last = motion.segments
    np.testing.assert_allclose(state(first, 0.0, INCH), [0, 0, 0], atol=TOL, rtol=0)
    np.testing.assert_allclose(state(first, first.t0 + first.duration, INCH)[0], 1, atol=TOL, rtol=0)
    np.testing.assert_allclose(state(last, last.t0, INCH)[0], 8.5, atol=TOL, rtol=0)
    np.testing.assert_allclose(state(last, last.t0 + last.duration, INCH), [9.5, 0, 0], atol=TOL, rtol=0)


def test_coffee_bot_353_at_the_default_speed_is_stretched():
    """3-5-3 in the minimum times would accelerate at 15 m/s^2 at the knots: every segment is
    stretched sqrt(1.5) times, to meet the 10 m/s^2 limit exactly."""
    result = run_program("coffee_434_353_policy.al")
    motion = next(m for m in result.plan.motions if m.arm == "q")
    expected = coffee_minimum_times() * math.sqrt(1.5)  # 0.123450, 0.355788, 0.123450 s
    assert [s.duration for s in motion.segments] == pytest.approx(list(expected), abs=1e-9)
    check_continuous(motion.segments, INCH)
    first, _, last = motion.segments
    assert abs(state(first, first.t0 + first.duration, INCH)[2]) * INCH == pytest.approx(10.0, abs=1e-9)
    np.testing.assert_allclose(state(first, 0.0, INCH), [0, 0, 0], atol=TOL, rtol=0)
    np.testing.assert_allclose(state(last, last.t0 + last.duration, INCH), [9.5, 0, 0], atol=TOL, rtol=0)


def test_coffee_bot_353_in_half_a_second_breaks_the_acceleration_limit():
    with pytest.raises(LimitError) as caught:
        run_source("arm c = oneslide from joints(0*inches);\n"
                   "move c to joints(9.5*inches) with departure = 1*inches*xhat with approach = -1*inches*xhat\n"
                   "  with profile = poly353 with duration = 0.5*seconds;\n")
    error = caught.value
    assert error.quantity is Quantity.ACCELERATION
    # 572.022 in/s^2 at the lift-off point; the profile is symmetric, and of the two equal
    # peaks the earlier is reported (the set-down point's is at 0.397584 s)
    assert error.value == pytest.approx(14.5294, abs=TOL)
    assert error.time == pytest.approx(0.102416, abs=1e-6)
    assert "with duration >= 0.603" in error.hint


# --- Minimum-time trapezoid (seed 000) ------------------------------------------------------


@pytest.mark.parametrize("arm, theta_f, vm, am, t1, t2, tf, peak", [
    ("a", 90, 30, 60, 0.5, 3, 3.5, 30),  # PTP-1
    ("b", 15, 30, 60, 0.5, 0.5, 1, 30),  # PTP-2: theta_f = Vm^2/am, no cruise
    ("c", 10, 30, 60, 0.408248, 0.408248, 0.816497, 24.4949),  # PTP-3: triangular
    ("d", 60, 30, 40, 0.75, 2, 2.75, 30),  # PTP-4
])
def test_minimum_time_trapezoid(arm, theta_f, vm, am, t1, t2, tf, peak):
    result = run_program("min_time_trapezoid.al")
    motion = next(m for m in result.plan.motions if m.arm == arm)
    (segment,) = motion.segments
    assert segment.duration == pytest.approx(tf, abs=TOL)
    theta_1 = 0.5 * am * t1 ** 2
    np.testing.assert_allclose(state(segment, t1, DEG)[:2], [theta_1, peak], atol=TOL, rtol=0)
    np.testing.assert_allclose(state(segment, t2, DEG)[:2], [theta_f - theta_1, peak], atol=TOL, rtol=0)
    np.testing.assert_allclose(state(segment, tf, DEG)[:2], [theta_f, 0], atol=TOL, rtol=0)
    assert state(segment, t1 / 2, DEG)[2] == pytest.approx(am, abs=TOL)
    assert state(segment, (tf + t2) / 2, DEG)[2] == pytest.approx(-am, abs=TOL)
    if t2 > t1:
        assert state(segment, (t1 + t2) / 2, DEG)[1:] == pytest.approx([vm, 0], abs=TOL)


def test_minimum_time_trapezoid_table():
    result = run_program("min_time_trapezoid.al")
    rows_a = [(0.5 * k, q, None, None) for k, q in enumerate([0, 7.5, 22.5, 37.5, 52.5, 67.5, 82.5, 90])]
    check_table(result, "a", DEG, rows_a)
    rows_d = [(0.25 * k, q, None, None) for k, q in
              enumerate([0, 1.25, 5, 11.25, 18.75, 26.25, 33.75, 41.25, 48.75, 55, 58.75, 60])]
    check_table(result, "d", DEG, rows_d)
    check_table(result, "c", DEG, [(0.4, 4.8, 24, 60), (0.5, 6.9949, 18.9898, -60), (0.8, 9.99184, 0.989795, -60)])


def test_synchronized_trapezoid_keeps_am_and_lowers_the_cruise():
    """Joint 1 90 deg (3.5 s), joint 2 30 deg (1.5 s alone): both take 3.5 s; joint 2 keeps
    am = 60 and cruises at 8.95314 deg/s after a 0.149219 s blend."""
    result = run_program("min_time_trapezoid.al")
    motion = next(m for m in result.plan.motions if m.arm == "p")
    (segment,) = motion.segments
    assert segment.duration == pytest.approx(3.5, abs=1e-9)
    tb, v = 0.149219, 8.95314
    assert state(segment, tb / 2, DEG, joint=1)[2] == pytest.approx(60, abs=TOL)
    assert state(segment, tb + 1e-5, DEG, joint=1)[1:] == pytest.approx([v, 0], abs=TOL)
    assert state(segment, tb - 1e-5, DEG, joint=1)[2] == pytest.approx(60, abs=TOL)
    assert state(segment, 3.5, DEG, joint=1)[:2] == pytest.approx([30, 0], abs=TOL)
    assert state(segment, 1.75, DEG, joint=0)[1] == pytest.approx(30, abs=TOL)


# --- Niku's non-normalized and normalized 2-DOF motion (seeds 002, 001) ---------------------


NIKU_TABLE = {  # t = 0..5 s
    ("n", 0): [20, 30, 40, 40, 40, 40], ("n", 1): [30, 40, 50, 60, 70, 80],
    ("s", 0): [20, 24, 28, 32, 36, 40], ("s", 1): [30, 40, 50, 60, 70, 80],
}
VM, AM = 10.0, 1000.0  # deg/s, deg/s^2


def trapezoid_position(delta: float, duration: float, t: float) -> float:
    """Seed 000's profile covering delta in `duration` at AM, cruising at the smaller root."""
    v = (AM * duration - math.sqrt(AM ** 2 * duration ** 2 - 4 * AM * delta)) / 2
    tb = v / AM
    if t <= tb:
        return 0.5 * AM * t * t
    if t <= duration - tb:
        return 0.5 * AM * tb * tb + v * (t - tb)
    if t <= duration:
        return delta - 0.5 * AM * (duration - t) ** 2
    return delta


@pytest.mark.parametrize("arm", ["n", "s"])
def test_niku_two_joint_motion(arm):
    """Exact values of the planned trapezoids, and the notes' constant-velocity tables to the
    blends' tolerance V^2/(2 am) = 0.05 deg (the lag of a trapezoid behind the constant-velocity
    line; with am = 1000 deg/s^2 the arrival is Vm/am = 0.01 s later than the table's)."""
    result = run_program("niku_2dof.al")
    (motion,) = [m for m in result.plan.motions if m.arm == arm]
    assert motion.duration == pytest.approx(5.0 + VM / AM, abs=1e-9)  # beta: 50/10 + 10/1000
    own = {0: 20 / VM + VM / AM, 1: 50 / VM + VM / AM}  # alpha 2.01 s, beta 5.01 s
    starts, deltas = (20, 30), (20, 50)
    blend_tolerance = VM ** 2 / (2 * AM) + 1e-9
    for joint in (0, 1):
        duration = own[joint] if arm == "n" else motion.duration
        for t in range(6):
            got = sampled(result, arm, float(t), DEG, joint)[0]
            exact = starts[joint] + trapezoid_position(deltas[joint], duration, t)
            assert got == pytest.approx(exact, abs=TOL), (arm, joint, t)
            assert abs(got - NIKU_TABLE[arm, joint][t]) <= blend_tolerance, (arm, joint, t, got)
        # At the end of its own motion the joint is at rest at its goal.
        (segment,) = motion.segments
        np.testing.assert_allclose(state(segment, duration, DEG, joint)[:2], [starts[joint] + deltas[joint], 0],
                                   atol=TOL, rtol=0)
    (segment,) = motion.segments
    alpha_cruise = state(segment, 1.0, DEG, 0)[1]
    if arm == "n":
        assert alpha_cruise == pytest.approx(10, abs=TOL)  # alpha at its own limit, done at 2.01 s
        assert state(segment, 3.0, DEG, 0)[:2] == pytest.approx([40, 0], abs=TOL)
    else:
        assert alpha_cruise == pytest.approx(3.99520, abs=TOL)  # the table's 20/5 = 4 deg/s, within
        assert abs(alpha_cruise - 4) * 5 <= blend_tolerance  # the blends' 0.05 deg over 5 s
    assert state(segment, 1.0, DEG, 1)[1] == pytest.approx(10, abs=TOL)
