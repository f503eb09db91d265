"""The limit validator (almove/execution/validate.py): it finds each kind of wrong sample in a
hand-made trajectory, passes a clean one, honours its documented tolerance, and checks a real
run against the arms of its session."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

import almove
from almove.execution.trajectory import Trajectory
from almove.execution.validate import (
    POSITION_RTOL, RATE_ATOL, RATE_RTOL, Kind, Quantity, Violation, validate,
    validate_trajectory,
)
from almove.kinematics.builtin import build_model


@pytest.fixture(scope="module")
def planar2r():
    """Two revolute joints: q in [-pi, pi] rad, vmax 2 rad/s, amax 5 rad/s^2."""
    return build_model("planar2r")


def rest_to_rest(model, duration: float = 2.0, rate: float = 100.0) -> Trajectory:
    """Both joints from 0 to 1 rad on a cubic in ``duration`` [s]: well inside every limit."""
    t = np.linspace(0.0, duration, int(duration * rate) + 1)
    s = t / duration
    q = np.outer(3 * s ** 2 - 2 * s ** 3, np.ones(model.dof))
    qd = np.outer((6 * s - 6 * s ** 2) / duration, np.ones(model.dof))
    qdd = np.outer((6 - 12 * s) / duration ** 2, np.ones(model.dof))
    return Trajectory(t, q, qd, qdd, hand=np.zeros(len(t)))


def with_sample(trajectory: Trajectory, name: str, index, value: float) -> Trajectory:
    """A copy of ``trajectory`` with one entry of array ``name`` set to ``value``."""
    array = getattr(trajectory, name).copy()
    array[index] = value
    return replace(trajectory, **{name: array})


def test_a_clean_trajectory_passes(planar2r):
    assert validate_trajectory("a", rest_to_rest(planar2r), planar2r) == []


def test_a_position_beyond_qmax_is_found(planar2r):
    bad = with_sample(rest_to_rest(planar2r), "q", (50, 1), 3.2)
    assert validate_trajectory("a", bad, planar2r) == [
        Violation(1, 0.5, 3.2, np.pi, Quantity.POSITION, Kind.BEYOND_LIMIT, 50, "a")]


def test_a_position_below_qmin_names_the_lower_bound(planar2r):
    bad = with_sample(rest_to_rest(planar2r), "q", (10, 0), -4.0)
    (v,) = validate_trajectory("a", bad, planar2r)
    assert (v.quantity, v.joint, v.value, v.bound) == (Quantity.POSITION, 0, -4.0, -np.pi)


def test_a_velocity_beyond_vmax_is_found_with_its_sign(planar2r):
    bad = with_sample(rest_to_rest(planar2r), "qd", (120, 0), -2.5)
    assert validate_trajectory("a", bad, planar2r) == [
        Violation(0, 1.2, -2.5, -2.0, Quantity.VELOCITY, Kind.BEYOND_LIMIT, 120, "a")]


def test_an_acceleration_beyond_amax_is_found(planar2r):
    bad = with_sample(rest_to_rest(planar2r), "qdd", (199, 1), 5.5)
    assert validate_trajectory("a", bad, planar2r) == [
        Violation(1, 1.99, 5.5, 5.0, Quantity.ACCELERATION, Kind.BEYOND_LIMIT, 199, "a")]


@pytest.mark.parametrize("name, quantity", [("q", Quantity.POSITION), ("qd", Quantity.VELOCITY),
                                            ("qdd", Quantity.ACCELERATION)])
@pytest.mark.parametrize("value", [np.nan, np.inf, -np.inf])
def test_a_value_that_is_not_finite_is_found_once(planar2r, name, quantity, value):
    bad = with_sample(rest_to_rest(planar2r), name, (30, 0), value)
    (v,) = validate_trajectory("a", bad, planar2r)  # an inf is not also "beyond its limit"
    assert (v.quantity, v.kind, v.joint, v.index, v.bound) == (quantity, Kind.NOT_FINITE, 0, 30, None)


def test_a_time_that_is_not_finite_is_found(planar2r):
    bad = with_sample(rest_to_rest(planar2r), "t", 7, np.nan)
    (v,) = validate_trajectory("a", bad, planar2r)
    assert (v.quantity, v.kind, v.joint, v.index) == (Quantity.TIME, Kind.NOT_FINITE, None, 7)


def test_a_time_that_goes_back_is_found(planar2r):
    bad = with_sample(rest_to_rest(planar2r), "t", 40, 0.35)  # after 0.39 s
    assert validate_trajectory("a", bad, planar2r) == [
        Violation(None, 0.35, 0.35, 0.39, Quantity.TIME, Kind.NOT_INCREASING, 40, "a")]


def test_a_repeated_time_is_found(planar2r):
    bad = with_sample(rest_to_rest(planar2r), "t", 40, 0.39)
    (v,) = validate_trajectory("a", bad, planar2r)
    assert (v.kind, v.index, v.bound) == (Kind.NOT_INCREASING, 40, 0.39)


def test_every_wrong_sample_is_found_in_sample_order(planar2r):
    bad = with_sample(rest_to_rest(planar2r), "qdd", (90, 0), 9.0)
    bad = with_sample(bad, "q", (20, 1), 4.0)
    bad = with_sample(bad, "qd", (20, 0), 3.0)
    found = validate_trajectory("a", bad, planar2r)
    assert [(v.index, v.quantity, v.joint) for v in found] == [
        (20, Quantity.POSITION, 1), (20, Quantity.VELOCITY, 0), (90, Quantity.ACCELERATION, 0)]
    assert str(found[0]) == ("joint 2 of a: position 4 at t = 0.2 s (sample 20) is beyond its limit "
                             "3.14159265")


def test_the_tolerance_is_the_documented_one(planar2r):
    """Within POSITION_RTOL of max(1, span) and RATE_RTOL of the limit (plus RATE_ATOL) passes;
    twice that does not."""
    pos_slack = POSITION_RTOL * (planar2r.qmax[0] - planar2r.qmin[0])
    v_slack = RATE_RTOL * planar2r.vmax[0] + RATE_ATOL
    a_slack = RATE_RTOL * planar2r.amax[0] + RATE_ATOL
    clean = rest_to_rest(planar2r)
    for factor, expected in ((0.5, 0), (2.0, 3)):
        edge = with_sample(clean, "q", (5, 0), planar2r.qmax[0] + factor * pos_slack)
        edge = with_sample(edge, "qd", (5, 0), -planar2r.vmax[0] - factor * v_slack)
        edge = with_sample(edge, "qdd", (5, 0), planar2r.amax[0] + factor * a_slack)
        assert len(validate_trajectory("a", edge, planar2r)) == expected


def test_a_bound_at_zero_still_has_a_nanometre_of_slack():
    slide = build_model("oneslide").with_limits(qmin=np.array([0.0]), qmax=np.array([0.5]))
    t = np.array([0.0, 1.0])
    still = Trajectory(t, np.array([[-0.5e-9], [-2e-9]]), np.zeros((2, 1)), np.zeros((2, 1)),
                       hand=np.zeros(2))
    assert [v.index for v in validate_trajectory("s", still, slide)] == [1]


def test_arrays_that_do_not_fit_the_model_are_a_value_error(planar2r):
    one_joint = build_model("onelink")
    with pytest.raises(ValueError, match=r"positions of a are \(201, 2\), not \(201, 1\)"):
        validate_trajectory("a", rest_to_rest(planar2r), one_joint)


RUN = """
arm a = planar2r(l1 = 50*cm, l2 = 40*cm);
move a to joints(60*deg, -30*deg) with duration = 2*seconds;
pause 0.5*seconds;
move a to joints(0*deg, 90*deg);
"""


def test_a_real_run_passes_against_its_own_arms():
    session = almove.Session()
    result = session.run(RUN)
    assert set(result.trajectories) == {"a"}
    assert validate(result.trajectories, session.models) == []


def test_a_real_run_fails_against_tighter_limits():
    """The run reaches vmax (the second move is at full speed): at 90% of vmax it is too fast."""
    session = almove.Session()
    result = session.run(RUN)
    model = session.models["a"]
    tighter = {"a": model.with_limits(vmax=0.9 * model.vmax)}
    found = validate(result.trajectories, tighter)
    assert found and {(v.arm, v.quantity) for v in found} == {("a", Quantity.VELOCITY)}
    assert all(abs(v.value) > abs(v.bound) for v in found)


def test_an_arm_without_a_model_is_a_key_error():
    result = almove.Session().run(RUN)
    with pytest.raises(KeyError, match="'a'"):
        validate(result.trajectories, {})
