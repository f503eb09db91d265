"""Time-optimal joint-space motion (`with profile = time_optimal`): one segment is the
synchronised trapezoid; through via points the law is TOPP-RA's on the same blended joint path;
durations at or above the minimum run exactly, shorter ones are a LimitError whose hint runs."""

from __future__ import annotations

import numpy as np
import pytest

import almove
from almove.errors import LimitError
from almove.planning.optimal import joint_lines


def topp_ra():
    """TOPP-RA (the `peers` extra), imported by the test that compares with it: its import takes
    seconds, which no other test should pay; without it that test is skipped."""
    toppra = pytest.importorskip("toppra")
    toppra.setup_logging("WARNING")
    return toppra


START = "move barm to joints(0*deg, 0*deg, 0*deg, 0*deg, 0*deg, 0*deg);\n"
A = "joints(10*deg, 30*deg, 20*deg, 40*deg, 10*deg, 0*deg)"
B = "joints(40*deg, 10*deg, 0*deg, 0*deg, 60*deg, 30*deg)"
C = "joints(30*deg, 60*deg, -50*deg, 0*deg, 30*deg, 10*deg)"


def last(src: str, rate: float = 100.0):
    result = almove.Session().run(START + src, rate=rate)
    return result, result.plan.motions[-1]


def test_one_segment_is_the_synchronised_trapezoid():
    _, optimal = last(f"move barm to {C} with profile = time_optimal;")
    _, trapezoid = last(f"move barm to {C} with profile = trapezoid;")
    assert optimal.duration == pytest.approx(trapezoid.duration, rel=1e-3)  # its grid and margin


@pytest.mark.xdist_group("toppra")  # one worker imports TOPP-RA (seconds)
def test_via_points_take_topp_ras_time_on_the_same_path():
    toppra = topp_ra()
    result, motion = last(f"move barm to {C} via {A}, {B} with profile = time_optimal;", rate=1000.0)
    points = np.radians([[0, 0, 0, 0, 0, 0], [10, 30, 20, 40, 10, 0], [40, 10, 0, 0, 60, 30], [30, 60, -50, 0, 30, 10]])
    path = joint_lines(points)
    s = np.linspace(0, path.length, 4001)
    q = path.state(s)[0]
    spline = toppra.SplineInterpolator(s, q)
    session = almove.Session()
    session.run("move barm to barm;")
    arm = session.models["barm"]
    limits = [toppra.constraint.JointVelocityConstraint(np.stack([-arm.vmax, arm.vmax], axis=1)),
              toppra.constraint.JointAccelerationConstraint(np.stack([-arm.amax, arm.amax], axis=1))]
    theirs = toppra.algorithm.TOPPRA(limits, spline, gridpoints=np.linspace(0, path.length, 2001)).compute_trajectory()
    assert 0.99 <= motion.duration / theirs.duration <= 1.03
    tr = result.trajectories["barm"]
    inside = tr.t >= motion.t0
    assert np.all(np.abs(tr.qd[inside]) <= arm.vmax * (1 + 1e-9))
    assert np.all(np.abs(tr.qdd[inside]) <= arm.amax * (1 + 1e-9))
    assert np.allclose(tr.q[-1], points[-1], atol=1e-12)


def test_durations_at_or_above_the_minimum_run_exactly_and_shorter_ones_are_limit_errors():
    src = f"move barm to {C} via {A} with profile = time_optimal with duration = {{}}*seconds;"
    with pytest.raises(LimitError) as e:
        last(src.format(0.1))
    fits = e.value.suggestion
    for d in (fits, 2.0, 7.5):
        assert last(src.format(d))[1].duration == pytest.approx(d, abs=1e-9)


def test_where_duration_is_refused():
    with pytest.raises(almove.errors.PlanningError, match="no `where duration`"):
        last(f"move barm to {C} via {A} where duration = 1*seconds with profile = time_optimal;")
