"""Cartesian motion through whole programs (almove.Session): Craig's three geometric problems
(7.40-7.42) with their exception classes, spans and messages, departure and approach on a
Cartesian pick-and-place, `move PART to F` with a part affixed to the arm, monitors during a
Cartesian move, and the clauses a Cartesian move refuses.

Defects of almove are pinned down by tests marked xfail(strict=True) with what they get and
what they should get.
"""

from __future__ import annotations

import functools
import io
import math
import re

import numpy as np
import pinocchio as pin
import pytest

import almove
from almove.errors import (EXIT_RUNTIME, EXIT_STATIC, ExecutionError, IKError, LimitError,
                           PlanningError, StaticError)
from almove.errors import BranchSwitch, CartesianUnreachable, Quantity

TOL = 1e-9


def run(src: str, **kwargs):
    """(session, result, summary lines)."""
    summaries: list[str] = []
    session = almove.Session(report=summaries.append, **kwargs)
    result = session.run(src, filename="test.al")
    return session, result, [s.rstrip("\n") for s in summaries]


def failure(src: str, kind):
    with pytest.raises(kind) as info:
        almove.Session().run(src, filename="test.al")
    return info.value


def tool_positions(session, result, arm):
    a = session.arms[arm]
    rots, pos = a.kin.tool_poses(result.trajectories[arm].q)
    return (np.einsum("ij,njk->nik", np.asarray(a.base.rot), rots),
            pos @ np.asarray(a.base.rot).T + np.asarray(a.base.pos))


def line_distance(points, a, b):
    u = (b - a) / np.linalg.norm(b - a)
    rel = points - a
    return np.linalg.norm(rel - np.outer(rel @ u, u), axis=1)


def rot_error(ra, rb) -> float:
    return float(np.linalg.norm(pin.log3(np.asarray(ra).T @ np.asarray(rb))))


def spanned(src: str, span) -> str:
    """The source text a span covers."""
    return src[span.start:span.end]


def exit_status(tmp_path, src: str) -> tuple[int, str, str]:
    """`almove run` on the source, as the command line runs it."""
    from almove.cli import run_program

    path = tmp_path / "prog.al"
    path.write_text(src)
    out, err = io.StringIO(), io.StringIO()
    code = run_program(str(path), out, err, display_name="prog.al")
    return code, out.getvalue(), err.getvalue()


def test_the_cartesian_errors_are_runtime_errors():
    for kind in (CartesianUnreachable, BranchSwitch):
        assert issubclass(kind, ExecutionError)
        assert kind.exit_code == EXIT_RUNTIME == 70


# --- Craig's problem 1: intermediate points unreachable --------------------------------------

PROBLEM1 = """arm p = planar2r(l1 = 1*m, l2 = 0.5*m);
move p to vector(0.8, 0.3, 0)*m;
print("start", pos(p));
move p to vector(-0.8, 0.3, 0)*m linearly;
print("not reached");
"""
NUMBER = r"(-?[0-9.]+(?:e[-+]?\d+)?)"


@functools.cache
def problem1_failure() -> CartesianUnreachable:
    """PROBLEM1's error, run once for the tests that read it."""
    return failure(PROBLEM1, CartesianUnreachable)


def test_problem1_a_line_through_the_hole_is_cartesian_unreachable():
    e = problem1_failure()
    assert e.exit_code == 70
    assert spanned(PROBLEM1, e.span) == "move p to vector(-0.8, 0.3, 0)*m linearly"
    assert e.output == "start [0.8, 0.3, 0] m\n"  # what ran before
    assert "leaves the arm's reach" in e.message
    assert "from the start to the target" in e.message
    # the first sample out of reach: just inside the hole of radius l1 - l2 = 0.5 m, on the line
    m = re.search(rf"at \[{NUMBER}, {NUMBER}, {NUMBER}\] m in the arm's base frame", e.message)
    x, y, z = (float(g) for g in m.groups())
    assert y == pytest.approx(0.3) and z == 0.0
    assert 0.49 < math.hypot(x, y) < 0.5 and x > 0  # entering the hole from the right
    assert "leave out 'linearly'" in e.hint and "via point" in e.hint


def test_problem1_the_same_move_in_joint_space_and_round_the_hole_works():
    _, result, summaries = run(PROBLEM1.replace(" linearly", "").replace('print("not reached");', ""))
    assert result.output == "start [0.8, 0.3, 0] m\n"
    _, result, summaries = run(PROBLEM1.replace("linearly", "via vector(0, 0.7, 0)*m linearly")
                               .replace('"not reached"', "pos(p)"))
    assert result.output.splitlines()[-1] == "[-0.8, 0.3, 0] m"
    assert re.search(r"cartesian space, lspb, 2 segments, .* passes via point 1 within [0-9.]+ mm",
                     summaries[-1])
    radius = np.linalg.norm(result.trajectories["p"].tool[:, :2], axis=1)
    assert radius.min() >= 0.5 - 1e-9  # never in the hole


def test_problem1_names_the_segment_of_a_via_point_path():
    src = PROBLEM1.replace("move p to vector(-0.8, 0.3, 0)*m linearly;",
                           "move p to vector(-0.8, -0.3, 0)*m via vector(0.8, -0.3, 0)*m linearly "
                           "with profile = cubic;")
    e = failure(src, CartesianUnreachable)
    assert "of the way from via point 1 to the target" in e.message
    # with lspb blends (the default) too: one blended piece, the segment found from the times
    e = failure(src.replace(" with profile = cubic", ""), CartesianUnreachable)
    assert "from via point 1 to the target" in e.message


def test_problem1_exit_status_and_diagnostic(tmp_path):
    code, out, err = exit_status(tmp_path, PROBLEM1)
    assert code == 70
    assert "start [0.8, 0.3, 0] m" in out and "not reached" not in out
    assert re.match(r"prog\.al:4:1: error: the path leaves the arm's reach", err)
    assert "hint: both ends are reachable" in err


def test_problem1_fraction_of_the_way_is_the_fraction_of_the_distance():
    e = problem1_failure()
    x = float(re.search(rf"at \[{NUMBER},", e.message).group(1))
    along = (0.8 - x) / 1.6
    percent = int(re.search(r"(\d+)% of the way", e.message).group(1))
    assert percent == round(100 * along)


def test_unreachable_path_points_are_ik_errors_naming_the_point():
    src = "arm p = planar2r;\nmove p to vector(3, 0, 0)*m linearly;\n"
    e = failure(src, IKError)
    assert e.exit_code == 70
    assert e.message.startswith("the target:") and spanned(src, e.span) == "vector(3, 0, 0)*m"
    src = "arm p = planar2r;\nmove p to vector(1, 0, 0)*m via vector(0, 3, 0)*m linearly;\n"
    e = failure(src, IKError)
    assert e.message.startswith("via point 1:") and spanned(src, e.span) == "vector(0, 3, 0)*m"


# --- Craig's problem 2: high joint rates near a singularity ----------------------------------

PROBLEM2 = """arm p = planar2r;
move p to vector(1, 0.1, 0)*m;
move p to vector(-1, 0.1, 0)*m linearly{clause};
"""
SINGULAR = re.compile(r"slows near t = ([0-9.]+) s, where the path passes near a singularity of the arm "
                      r"\(joint 1 turns fastest there\)")


def test_problem2_free_duration_slows_near_the_singularity_with_a_note():
    """Craig 7.41: joint 1 turns fastest where the line passes the base. The time law along the
    path slows there, and only there: joint 1 reaches its velocity limit, the rest of the line
    runs faster than one uniform slow-down would allow."""
    session, result, summaries = run(PROBLEM2.format(clause=""))
    motion = result.plan.motions[-1]
    m = SINGULAR.search(summaries[-1])
    assert m, summaries[-1]
    tr = result.trajectories["p"]
    vmax = session.arms["p"].model.vmax
    assert np.all(np.abs(tr.qd) <= vmax * (1 + 1e-9))
    assert np.abs(tr.qd[:, 0]).max() > 0.98 * vmax[0]  # slowed just enough, not more
    at_limit = tr.t[np.abs(tr.qd[:, 0]) > 0.98 * vmax[0]]  # where joint 1 turns at its limit
    assert at_limit.min() - 0.01 <= float(m.group(1)) <= at_limit.max() + 0.01
    # one uniform slow-down of a cubic for 15 rad/s at 2 s takes 15.04 s; the law along the path
    assert motion.duration < 4.0
    # still exactly on the line, and to the end
    line = tr.t >= motion.t0 - 1e-9
    assert line_distance(tr.tool[line], np.array([1, 0.1, 0]), np.array([-1, 0.1, 0])).max() <= TOL
    assert np.linalg.norm(tr.tool[-1] - [-1, 0.1, 0]) <= TOL


def test_problem2_the_duration_does_not_depend_on_the_rate():
    durations = [almove.Session().run(PROBLEM2.format(clause=""), rate=rate).plan.motions[-1].duration
                 for rate in (3.0, 100.0, 1000.0)]
    assert durations[0] == durations[1] == durations[2]


def test_problem2_a_generous_duration_is_not_slowed():
    _, result, summaries = run(PROBLEM2.format(clause=" with duration >= 20*seconds"))
    assert result.plan.motions[-1].duration == pytest.approx(20.0)
    assert "slowed" not in summaries[-1]


@pytest.mark.parametrize("relation", ["=", "<="])
def test_problem2_fixed_duration_is_a_limit_error(relation):
    src = PROBLEM2.format(clause=f" with duration {relation} 2*seconds")
    e = failure(src, LimitError)
    assert e.exit_code == 70
    assert spanned(src, e.span) == f"with duration {relation} 2*seconds"
    assert e.joint == 0 and e.quantity is Quantity.VELOCITY
    assert e.value > 2.0 and e.bound == 2.0
    assert f"with duration {relation} 2 s, joint 1 of p would reach a velocity of" in e.message
    assert "above its limit of 2 rad/s" in e.message and "singularity" in e.message
    suggested = float(re.search(r"with duration >= ([0-9.]+)\*seconds", e.hint).group(1))
    # the suggestion fits: the motion runs with it as a fixed duration, and not a millisecond less
    _, result, _ = run(PROBLEM2.format(clause=f" with duration = {suggested}*seconds"))
    assert result.plan.motions[-1].duration == pytest.approx(suggested)
    failure(PROBLEM2.format(clause=f" with duration = {suggested - 0.002}*seconds"), LimitError)


# --- Craig's problem 3: start and goal in different branches ----------------------------------

PROBLEM3 = """arm p = planar2r(qmin = joints(0*deg, -180*deg), qmax = joints(180*deg, 180*deg));
move p to vector(0.6, 0.1, 0)*m;
print(joints(p));
move p to vector(-0.6, 0.1, 0)*m linearly;
print("not reached");
"""


def test_problem3_different_branches_is_a_branch_switch():
    e = failure(PROBLEM3, BranchSwitch)
    assert e.exit_code == 70
    assert spanned(PROBLEM3, e.span) == "move p to vector(-0.6, 0.1, 0)*m linearly"
    assert "reachable only in different solution branches" in e.message
    # by symmetry the switch is half way, where the tool crosses x = 0
    assert "50% of the way from the start to the target" in e.message
    assert "leave out 'linearly'" in e.hint
    # the start is on the elbow-negative branch (the only one with q1 in [0, 180] deg)
    assert e.output.startswith("joints(1.42691144 rad, -2.52352552 rad)")


def test_problem3_joint_space_gets_there(tmp_path):
    code, out, err = exit_status(tmp_path, PROBLEM3.replace(" linearly", ""))
    assert code == 0 and err == ""
    code, out, err = exit_status(tmp_path, PROBLEM3)
    assert code == 70 and "error: the start and the goal are reachable only" in err


def test_a_branch_jump_on_the_puma_is_reported_as_a_branch_switch():
    src = ("frame f; f <- frame(rot(vector(0.5659, 1.1834, 0.1305), 36.070*deg) * orient(barm), "
           "pos(barm) + vector(12.784, -13.658, 9.625)*cm);\nmove barm to f linearly;\n")
    try:
        almove.Session().run(src)
    except PlanningError as e:
        pytest.fail(f"PlanningError: {e.message}")
    except BranchSwitch as e:
        assert "of the way from the start to the target" in e.message
    else:
        pytest.fail("no error although the joints jump between branches")


def test_a_joints_target_in_another_branch_is_reached_or_refused():
    try:
        _, result, _ = run("arm q = planar2r from joints(0*deg, 90*deg);\n"
                           "move q to joints(80*deg, -80*deg) linearly;\n")
    except BranchSwitch:
        return
    assert np.degrees(result.trajectories["q"].q[-1]) == pytest.approx([80.0, -80.0], abs=1e-6)


# --- departure and approach: a Cartesian pick-and-place ----------------------------------------

PICK = """frame pick, place;
pick <- frame(rot(xhat, 180*deg), vector(50, -20, 30)*cm);
place <- frame(rot(zhat, 90*deg) * rot(xhat, 180*deg), vector(50, 20, 30)*cm);
move barm to pick;
move barm to place linearly with departure = 5*cm*zhat with approach = 5*cm*zhat{extra};
"""


def test_departure_and_approach_lift_off_carry_and_set_down_on_straight_lines():
    """The lift and the set-down are straight to their points and keep the orientation; the
    corners at the lift-off and set-down points are rounded on the travel side, so the tool
    does not stop there."""
    session, result, summaries = run(PICK.format(extra=" with duration = 5*seconds"))
    motion = result.plan.motions[-1]
    assert len(motion.segments) == 3
    assert re.search(r"cartesian space, lspb, 3 segments, 5\.000 s$", summaries[-1])
    rots, pos = tool_positions(session, result, "barm")
    t = result.trajectories["barm"].t
    pick, lift = np.array([0.5, -0.2, 0.3]), np.array([0.5, -0.2, 0.35])
    place, above = np.array([0.5, 0.2, 0.3]), np.array([0.5, 0.2, 0.35])
    for seg, (a, b) in ((motion.segments[0], (pick, lift)), (motion.segments[2], (above, place))):
        inside = (t >= seg.t0 - 1e-9) & (t <= seg.t1 + 1e-9)
        assert line_distance(pos[inside], a, b).max() <= TOL
    first = (t >= motion.segments[0].t0 - 1e-9) & (t <= motion.segments[0].t1 + 1e-9)
    r_pick = rots[np.flatnonzero(t >= motion.t0 - 1e-9)[0]]
    assert max(rot_error(r, r_pick) for r in rots[first]) <= TOL
    last = t >= motion.segments[2].t0 - 1e-9
    r_place = np.array(pin.exp3(np.array([0, 0, math.pi / 2]))) @ np.array(pin.exp3(np.array([math.pi, 0, 0])))
    assert max(rot_error(r, r_place) for r in rots[last]) <= TOL
    assert np.linalg.norm(pos[-1] - place) <= TOL
    # the tool reaches the lift-off point and does not stop there
    end_of_lift = int(np.flatnonzero(t <= motion.segments[0].t1 + 1e-9)[-1])
    assert np.linalg.norm(pos[end_of_lift] - lift) < 2e-3
    assert np.linalg.norm(pos[end_of_lift + 1] - pos[end_of_lift - 1]) > 1e-4


def test_departure_and_approach_as_trans_in_the_points_own_frames():
    # the tool's z points down at pick and place, so -5 cm along the tool's z is 5 cm up
    session, result, _ = run(PICK.format(extra="").replace(
        "with departure = 5*cm*zhat with approach = 5*cm*zhat",
        "with departure = trans(nilrot, -5*cm*zhat) with approach = trans(nilrot, -5*cm*zhat)"))
    _, pos = tool_positions(session, result, "barm")
    t = result.trajectories["barm"].t
    motion = result.plan.motions[-1]
    first = (t >= motion.t0 - 1e-9) & (t <= motion.segments[0].t1 + 1e-9)
    assert line_distance(pos[first], np.array([0.5, -0.2, 0.3]), np.array([0.5, -0.2, 0.35])).max() <= TOL
    assert pos[first][:, 2].max() == pytest.approx(0.35, abs=2e-3)


# --- move PART to F --------------------------------------------------------------------------

PART = """frame bolt, hole;
bolt <- barm * trans(nilrot, vector(0, 0, 10)*cm);
affix bolt to barm;
hole <- frame({turn}orient(bolt), pos(bolt) + vector(0, 15, -10)*cm);
move bolt to hole linearly with duration = 1*seconds;
print(|pos(bolt) - pos(hole)| < 1e-9*m, angle(orient(inv(hole) * bolt)) < 1e-9*rad);
print(pos(inv(barm) * bolt));
"""


@pytest.mark.parametrize("turn", ["", "rot(zhat, 30*deg) * "])
def test_move_part_brings_the_part_to_the_frame(turn):
    session, result, _ = run(PART.format(turn=turn))
    assert result.output == "true true\n[0, 0, 0.1] m\n"  # arrived; still held 10 cm out
    rots, pos = tool_positions(session, result, "barm")
    if not turn:  # without a turn the tool, offset by a constant, runs on a straight line too
        assert line_distance(pos, pos[0], pos[-1]).max() <= TOL


def test_move_part_linearly_moves_the_part_on_the_line():
    session, result, _ = run(PART.format(turn="rot(zhat, 30*deg) * "))
    rots, pos = tool_positions(session, result, "barm")
    part = pos + np.einsum("nij,j->ni", rots, [0.0, 0.0, 0.1])
    assert line_distance(part, part[0], part[-1]).max() <= 1e-6


def test_affixed_part_follows_the_tool_inside_a_monitor():
    _, result, _ = run("""frame part;
part <- barm * trans(nilrot, vector(0, 0, 10)*cm);
affix part to barm;
move barm to barm + 10*cm*yhat linearly with duration = 1*seconds
  on now = 0.5*seconds do print(pos(inv(barm) * part));
""")
    assert result.output == "[0, 0, 0.1] m\n"


# --- monitors during a Cartesian move -----------------------------------------------------------


def test_monitor_reads_the_arm_as_its_tool_at_the_sample():
    src = """time scalar next;
next <- 0*seconds;
move barm to barm + vector(-10, 20, -15)*cm linearly with duration = 2*seconds with profile = cubic
  on now >= next do begin print(now, pos(barm)); next <- next + 0.5*seconds end;
"""
    _, result, _ = run(src)
    tr = result.trajectories["barm"]
    lines = result.output.splitlines()
    assert len(lines) == 5
    fractions = [0.0, 5 / 32, 0.5, 27 / 32, 1.0]  # the cubic at 0, 1/4, 1/2, 3/4, 1 of 2 s
    for line, s in zip(lines, fractions):
        t = float(line.split(" s ")[0])
        expected = tr.tool[0] + s * np.array([-0.1, 0.2, -0.15])
        printed = np.array([float(v) for v in re.search(r"\[(.*)\] m", line).group(1).split(",")])
        assert np.abs(printed - expected).max() <= 1e-8  # 9 significant digits
        assert np.abs(tr.tool[np.isclose(tr.t, t)][0] - expected).max() <= TOL


def test_stop_in_a_monitor_ends_a_cartesian_move_on_the_line():
    _, result, summaries = run("""move barm to barm + 20*cm*yhat linearly with duration = 2*seconds
  with profile = cubic on now >= 1*seconds do stop;
print(now, pos(barm));
move barm to barm + 5*cm*zhat linearly;
""")
    assert "stopped by a monitor at t = 1.000 s" in summaries[0]
    first = result.output.splitlines()[0]
    assert first.startswith("1 s [0.596303149, -0.05005, 0.657475732] m")  # half way: s = 0.5
    tool = result.trajectories["barm"].tool
    assert np.linalg.norm(tool[-1] - np.array([0.596303149, -0.05005, 0.707475732])) < 1e-8


# --- clauses a Cartesian move refuses, and other errors ---------------------------------------


@pytest.mark.parametrize("clause, says", [
    ("linearly with profile = trapezoid", "a Cartesian motion times its path with cubic, quintic, lspb, lspb_exact or time_optimal"),
    ("linearly with profile = spline", "not spline"),
    ("linearly with synchronized = false", "'with synchronized' applies to trapezoid motions"),
])
def test_static_errors_of_cartesian_clauses(clause, says):
    e = failure(f"move barm to barm + 20*cm*yhat {clause};", StaticError)
    assert e.exit_code == EXIT_STATIC and says in e.message


def test_where_velocity_is_refused_on_a_cartesian_path():
    e = failure("move barm to barm + 20*cm*yhat via barm + 10*cm*zhat "
                "where velocity = vector(0, 0.1, 0)*m/seconds linearly;", StaticError)
    assert "'where velocity' applies to joint-space motion" in e.message


def test_circular_needs_exactly_one_via_point_off_the_line():
    e = failure("move barm to barm + 20*cm*yhat via barm + 10*cm*zhat, barm + 5*cm*zhat circularly;",
                StaticError)
    assert "give exactly one via point (this move has 2)" in e.message
    src = "move barm to barm + 20*cm*yhat via barm + 10*cm*yhat circularly;"
    e = failure(src, CartesianUnreachable)
    assert "lie on one line" in e.message and "move the via point off the line" in e.hint
    assert spanned(src, e.span) == src.rstrip(";")


def test_a_cartesian_move_of_zero_length_holds_still():
    _, result, _ = run("move barm to barm linearly; print(pos(barm));")
    assert result.output == "[0.596303149, -0.15005, 0.657475732] m\n"


def test_a_fixed_zero_duration_cartesian_move_is_a_limit_error():
    with pytest.raises(LimitError):
        almove.Session().run("move barm to barm + 1*cm*zhat linearly with duration = 0*seconds;")


def test_a_pure_rotation_with_speed_keeps_the_joint_limits():
    session, result, _ = run("move barm to frame(rot(zhat, 30*deg) * orient(barm), pos(barm)) "
                             "linearly with speed = 0.1*m/seconds;")
    tr = result.trajectories["barm"]
    quotient = np.abs(np.diff(tr.q, axis=0) / np.diff(tr.t)[:, None])
    assert np.all(quotient <= session.arms["barm"].model.vmax * (1 + 1e-9))


def test_a_short_fixed_duration_is_a_limit_error_with_a_hint_that_fits():
    src = "move barm to barm + 20*cm*yhat linearly with duration <= 0.2*seconds;"
    e = failure(src, LimitError)
    assert e.quantity in (Quantity.VELOCITY, Quantity.ACCELERATION) and e.bound > 0 and abs(e.value) > e.bound
    suggested = float(re.search(r"with duration >= ([0-9.]+)\*seconds", e.hint).group(1))
    _, result, _ = run(src.replace("<= 0.2", f"= {suggested}"))
    assert result.plan.motions[0].duration == pytest.approx(suggested)


def test_the_limit_error_of_a_plain_too_short_move_reads_right():
    e = failure("move barm to barm + 20*cm*yhat linearly with duration <= 0.2*seconds;", LimitError)
    assert " a acceleration" not in e.message
    assert "singularity" not in e.message
