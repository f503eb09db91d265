"""The Cartesian tool path and its time law: the path's derivatives in closed form against
finite differences, blends that keep departure and approach legs straight, the time-optimal
law against TOPP-RA, and, through programs, every duration at or above the free one honoured
exactly, the same verdict at any path-update rate, and free times near TOPP-RA's minimum on
almove's own joint path."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import almove
from almove.errors import LimitError
from almove.planning import timelaw
from almove.planning.cartesian.geometry import Pose, build_path



def topp_ra():
    """TOPP-RA (the `peers` extra), imported by the tests that compare with it: its import takes
    seconds, which no other test should pay; without it those tests are skipped."""
    toppra = pytest.importorskip("toppra")
    toppra.setup_logging("WARNING")
    return toppra


def random_poses(rng, count, spread=0.1):
    return [Pose(np.array(pin.exp3(rng.normal(scale=0.5, size=3))), rng.normal(scale=spread, size=3))
            for _ in range(count)]


@pytest.mark.parametrize("exact", [False, True])
@pytest.mark.parametrize("legs", [(False, False), (True, True)])
def test_path_derivatives_are_those_of_its_poses(exact, legs):
    """p', p'', w and w' of every piece against central differences of the poses themselves."""
    rng = np.random.default_rng(5)
    path = build_path(random_poses(rng, 5), False, None, exact, False, legs, None)
    s = np.linspace(1e-5, path.length - 1e-5, 1501)
    h = 1e-6
    st, plus, minus = path.state(s), path.state(s + h), path.state(s - h)
    assert np.allclose((plus.pos - minus.pos) / (2 * h), st.dpos, atol=1e-7)
    assert np.allclose((plus.dpos - minus.dpos) / (2 * h), st.ddpos, atol=1e-5)
    w = np.array([pin.log3(a @ b.T) for a, b in zip(plus.rot, minus.rot)]) / (2 * h)
    assert np.allclose(w, st.domega, atol=1e-7)
    assert np.allclose((plus.domega - minus.domega) / (2 * h), st.ddomega, atol=1e-5)
    # smooth to the second derivative: where one piece meets the next
    joins = path.starts[1:]
    before, after = path.state(joins - 1e-9), path.state(joins + 1e-9)
    assert np.allclose(before.twist, after.twist, atol=1e-6)
    assert np.allclose(before.twist_rate, after.twist_rate, atol=1e-3)


def test_blends_cut_corners_exact_ones_pass_through_and_legs_stay_straight():
    rng = np.random.default_rng(9)
    poses = random_poses(rng, 5)
    cut = build_path(poses, False, None, False, False, (True, True), None)
    exact = build_path(poses, False, None, True, False, (False, False), None)
    for k in (1, 2, 3):
        assert np.linalg.norm(exact.state(exact.points[k]).pos[0] - poses[k].pos) < 1e-12
    assert cut.misses[1] > 1e-4  # an interior corner is cut
    # departure leg: every point before the departure point's s is on the line start -> departure
    for a, b, lo, hi in ((poses[0], poses[1], 0.0, cut.points[1]), (poses[3], poses[4], cut.points[3], cut.length)):
        s = np.linspace(lo, hi, 200)
        p = cut.state(s).pos
        d = (b.pos - a.pos) / np.linalg.norm(b.pos - a.pos)
        off = (p - a.pos) - np.outer((p - a.pos) @ d, d)
        assert np.abs(off).max() < 1e-12


@pytest.mark.xdist_group("toppra")
def test_fastest_law_is_topp_ras_on_the_same_grid():
    """TOPP-RA's reachability with its interpolation scheme on random splines: the same time."""
    toppra = topp_ra()
    rng = np.random.default_rng(3)
    for _ in range(4):
        path = toppra.SplineInterpolator(np.linspace(0, 1, 6), rng.uniform(-1, 1, (6, 6)))
        grid = np.linspace(0, 1, 301)
        limits = [toppra.constraint.JointVelocityConstraint(np.array([[-2.0, 2.0]] * 6)),
                  toppra.constraint.JointAccelerationConstraint(np.array([[-5.0, 5.0]] * 6))]
        theirs = toppra.algorithm.TOPPRA(limits, path, gridpoints=grid,
                                         parametrizer="ParametrizeConstAccel").compute_trajectory()
        law, _ = timelaw.fastest(grid, path(grid, 1), path(grid, 2), np.full(6, 2.0), np.full(6, 5.0))
        assert law.duration == pytest.approx(theirs.duration, rel=1e-6)
        t = np.linspace(0, law.duration, 3001)
        s, sd, sdd = law.evaluate(t)
        qdd = path(s, 1) * sdd[:, None] + path(s, 2) * (sd * sd)[:, None]
        assert np.abs(path(s, 1) * sd[:, None]).max() <= 2.0 * (1 + 3e-3)
        assert np.abs(qdd).max() <= 5.0 * (1 + 3e-3)


def test_smoothed_law_is_the_moving_average():
    s = np.linspace(0, 1, 101)
    law, _ = timelaw.fastest(s, np.ones((101, 1)), np.zeros((101, 1)), np.array([1.0]), np.array([2.0]))
    assert law.duration == pytest.approx(1.5, rel=1e-9)  # accelerate 0.5 s, cruise 0.5 s, brake
    smooth = timelaw.Smoothed(law, 0.2)
    t = np.linspace(0, smooth.duration, 4001)
    v, rate, accel = smooth.evaluate(t)
    assert v[-1] == pytest.approx(1.0, abs=1e-12)
    assert np.allclose(np.gradient(v, t), rate, atol=1e-4)
    assert np.allclose(np.gradient(rate, t), accel, atol=2e-2)
    assert np.abs(np.diff(accel)).max() < 0.01  # continuous acceleration (jerk 2 / 0.2 s)


START = "move barm to joints(0*deg, 45*deg, -160*deg, 0*deg, 25*deg, 0*deg);\n"
THREE = ("frame a, b, c;\n" + START + "a <- barm * frame(nilrot, vector(5, 3, -4)*cm);\n"
         "b <- barm * frame(nilrot, vector(10, -2, 3)*cm);\nc <- barm * frame(nilrot, vector(2, 8, 9)*cm);\n")


def motion(src: str, rate: float = 100.0):
    result = almove.Session().run(src, filename="t.al", rate=rate)
    return result, result.plan.motions[-1]


def test_the_statement_of_the_language_runs_and_takes_its_duration():
    _, m = motion(THREE + "move barm to c via b, a with duration = 6*seconds linearly;")
    assert m.duration == pytest.approx(6.0, abs=1e-12)


def test_every_duration_at_or_above_the_minimum_runs_exactly():
    src = THREE + "move barm to c via b, a linearly with duration = {}*seconds;"
    with pytest.raises(LimitError) as e:
        motion(src.format(0.5))
    fits = float(e.value.hint.split(">= ")[1].split("*")[0])
    for d in (fits, fits + 0.01, 1.7, 3.0, 20.0):
        _, m = motion(src.format(d))
        assert m.duration == pytest.approx(d, abs=1e-9)


def test_the_verdict_and_the_duration_do_not_depend_on_the_rate():
    src = THREE + "move barm to c via b, a linearly;\nmove barm to a linearly;\n"
    durations = {rate: [m.duration for m in almove.Session().run(src, rate=rate).plan.motions[1:]]
                 for rate in (10.0, 100.0, 1000.0)}
    assert durations[10.0] == durations[100.0] == durations[1000.0]


def _topp_ra_time(tr, limits_v, limits_a) -> float:
    """TOPP-RA's minimum time on the joint path almove's samples trace, parametrised by its
    length in joint space (a spline through the samples)."""
    toppra = topp_ra()
    steps = np.linalg.norm(np.diff(tr.q, axis=0), axis=1)
    keep = np.concatenate([[True], steps > 1e-12])
    q = tr.q[keep]
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(q, axis=0), axis=1))])
    path = toppra.SplineInterpolator(s, q)
    constraints = [toppra.constraint.JointVelocityConstraint(np.stack([-limits_v, limits_v], axis=1)),
                   toppra.constraint.JointAccelerationConstraint(np.stack([-limits_a, limits_a], axis=1))]
    grid = np.linspace(0, s[-1], 4001)
    return toppra.algorithm.TOPPRA(constraints, path, gridpoints=grid).compute_trajectory().duration


@pytest.mark.xdist_group("toppra")
@pytest.mark.parametrize("robot", ["puma560", "ur5", "panda"])
def test_free_time_near_topp_ra_and_time_optimal_within_three_percent(robot):
    rng = np.random.default_rng({"puma560": 1, "ur5": 2, "panda": 3}[robot])
    ratios, optimal = [], []
    for _ in range(3):
        offsets = rng.uniform(-0.12, 0.12, (3, 3))
        points = "".join(f"p{i} <- barm + vector({x:.4f}, {y:.4f}, {z:.4f})*m;\n" for i, (x, y, z) in enumerate(offsets))
        src = "frame p0, p1, p2;\n" + points + "move barm to p2 via p0, p1 linearly{};"
        for extra, out in (("", ratios), (" with profile = time_optimal", optimal)):
            session = almove.Session(robot=robot)
            result = session.run(src.format(extra), rate=1000.0)
            tr = result.trajectories["barm"]
            m = result.plan.motions[-1]
            inside = (tr.t >= m.t0) & (tr.t <= m.t1)
            model = session.models["barm"]
            sub = type("T", (), {"t": tr.t[inside], "q": tr.q[inside]})
            out.append(m.duration / _topp_ra_time(sub, model.vmax, model.amax))
    assert max(ratios) <= 1.6 and float(np.median(ratios)) <= 1.3
    assert min(optimal) >= 0.99 and max(optimal) <= 1.03


# --- properties over random via paths ------------------------------------------------------------

from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

PROPERTY = settings(max_examples=6, deadline=None, derandomize=True, database=None,
                    suppress_health_check=[HealthCheck.too_slow])


@st.composite
def via_path(draw):
    """A Cartesian move of the PUMA 560 through 1 to 3 via points, 2 to 15 cm from the tool."""
    count = draw(st.integers(2, 4))
    points = []
    for _ in range(count):
        direction = np.array(draw(st.tuples(*[st.floats(-1, 1)] * 3)))
        if np.linalg.norm(direction) < 0.1:
            direction = np.array([0.0, 1.0, 0.0])
        points.append(direction / np.linalg.norm(direction) * draw(st.floats(0.02, 0.15)))
    names = [f"p{i}" for i in range(count)]
    src = START + f"frame {', '.join(names)};\n" + "".join(
        f"{n} <- barm + vector({x:.5f}, {y:.5f}, {z:.5f})*m;\n" for n, (x, y, z) in zip(names, points))
    return src + f"move barm to {names[-1]} via {', '.join(names[:-1])} linearly{{}};"


def _last(src: str, rate: float = 100.0):
    return almove.Session().run(src, rate=rate).plan.motions[-1]


@PROPERTY
@given(via_path(), st.floats(0.0, 3.0))
def test_every_duration_at_or_above_the_free_time_takes_exactly_that(src, extra):
    free = _last(src.format("")).duration
    asked = round(free * (1 + extra), 6) + 1e-6
    assert _last(src.format(f" with duration = {asked}*seconds")).duration == pytest.approx(asked, abs=1e-9)


@PROPERTY
@given(via_path())
def test_one_program_one_verdict_at_every_rate(src):
    durations = {rate: _last(src.format(""), rate).duration for rate in (10.0, 100.0, 1000.0)}
    assert durations[10.0] == durations[100.0] == durations[1000.0]


@PROPERTY
@given(st.floats(0.02, 0.1), st.floats(0.05, 0.2), st.floats(-90, 90))
def test_departure_and_approach_legs_are_straight(lift, travel, turn):
    src = (START + "frame f, g;\nf <- barm;\n"
           f"g <- frame(rot(zhat, {turn:.4f}*deg) * orient(f), pos(f) + vector(0, {travel:.5f}, 0)*m);\n"
           f"move barm to g linearly with departure = {lift:.5f}*m*zhat with approach = {lift:.5f}*m*zhat;")
    session = almove.Session()
    result = session.run(src, rate=500.0)
    motion = result.plan.motions[-1]
    tr = result.trajectories["barm"]
    for segment, (a, b) in ((motion.segments[0], (0, 1)), (motion.segments[-1], (-2, -1))):
        inside = (tr.t >= segment.t0 - 1e-9) & (tr.t <= segment.t1 + 1e-9)
        points = tr.tool[inside]
        start = points[0]
        direction = np.array([0.0, 0.0, 1.0])
        off = (points - start) - np.outer((points - start) @ direction, direction)
        assert np.abs(off).max() < 1e-9  # on the vertical line through the leg's end
