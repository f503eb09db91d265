"""Degenerate motions: moves to where the arm already is, repeated and coincident via points,
half a turn of the tool about its own axis, paths through the PUMA 560's wrist singularity and
hundreds of tiny moves. Every sample (t, q, qd, qdd, tool, hand of every arm) is finite, the
time axis never runs backwards, and `almove run` exits 0 (programs/reliability/)."""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
import pytest

import almove
import almove.errors
from almove.cli import main

PROGRAMS = Path(__file__).resolve().parents[2] / "programs" / "reliability"
HOME = "0*deg, 45*deg, -180*deg, 0*deg, 45*deg, 0*deg"
SIDE = "10*deg, 45*deg, -180*deg, 0*deg, 45*deg, 0*deg"
RATES = [100.0, 7.3, 1000.0]


def assert_finite(result: almove.interp.session.Result) -> None:
    assert result.trajectories, "no trajectory was sampled"
    for arm, trajectory in result.trajectories.items():
        for name in ("t", "q", "qd", "qdd", "tool", "hand"):
            values = getattr(trajectory, name)
            assert np.all(np.isfinite(values)), f"{arm}.{name} has non-finite samples"
        assert np.all(np.diff(trajectory.t) >= 0), f"{arm}: time runs backwards"


def run_cli(path: Path) -> tuple[int, str]:
    out, err = io.StringIO(), io.StringIO()
    return main(["run", str(path), "--quiet"], stdout=out, stderr=err), err.getvalue()


GOLDEN = sorted(PROGRAMS.glob("*.al"))


def test_the_programs_exist():
    assert {p.stem for p in GOLDEN} >= {"move_in_place", "coincident_via_points", "tool_turn_180",
                                       "wrist_singularity", "tiny_moves"}
    assert all(p.with_suffix(".golden").exists() for p in GOLDEN)


@pytest.mark.parametrize("program", GOLDEN, ids=lambda p: p.stem)
def test_program_samples_are_finite(program, program_run):
    """From the program's one run (conftest's program_run: `almove run NAME.al` at 100 Hz)."""
    run = program_run(program)
    assert run.error is None, run.outcome.stderr
    assert_finite(run.result)


@pytest.mark.parametrize("program", GOLDEN, ids=lambda p: p.stem)
def test_program_runs_from_the_command_line(program, program_run):
    outcome = program_run(program).outcome
    assert (outcome.exit, outcome.stderr) == (0, "")


CASES = {
    "joint_move_to_the_current_joints": f"move barm to joints({HOME});",
    "joint_move_in_place_with_a_duration": f"move barm to joints({HOME}) with duration = 1*seconds;",
    "joint_move_in_place_in_zero_time": f"move barm to joints({HOME}) with duration = 0*seconds;",
    "joint_move_to_here": "move barm to here;",
    "joint_move_to_the_tool_point": "move barm to pos(barm);",
    "line_to_here": "move barm to here linearly;",
    "line_to_here_with_a_duration": "move barm to here linearly with duration = 1*seconds;",
    "line_to_here_with_a_speed": "move barm to pos(barm) linearly with speed = 0.1*m/seconds;",
    "repeated_joint_via_points": f"move barm to joints({SIDE}) via joints({HOME}), joints({HOME}), joints({SIDE}), joints({SIDE});",
    "all_joint_path_points_coincide": f"move barm to joints({HOME}) via joints({HOME}), joints({HOME});",
    "repeated_cartesian_via_points": "frame g; g <- barm + 5*cm*zhat; move barm to g via barm, g, g linearly;",
    "repeated_cartesian_via_points_exact": "frame g; g <- barm + 5*cm*zhat; move barm to g via g, g linearly with profile = lspb_exact;",
    "repeated_cartesian_via_points_cubic": "frame g; g <- barm + 5*cm*zhat; move barm to g via g, g linearly with profile = cubic;",
    "turn_180_about_the_tool_axis_in_joint_space": "move barm to barm * trans(rot(zhat, 180*deg), nilvect);",
    "turn_180_about_the_tool_axis_linearly": "move barm to barm * trans(rot(zhat, 180*deg), nilvect) linearly;",
    "turn_180_with_a_duration": "move barm to frame(rot(zhat wrt barm, 180*deg) * orient(barm), pos(barm)) linearly with duration = 2*seconds;",
    "wrist_joint_5_through_0": "move barm to joints(0*deg, 45*deg, -180*deg, 0*deg, -45*deg, 0*deg);",
    "wrist_joint_5_through_0_via": "move barm to joints(0*deg, 45*deg, -180*deg, 30*deg, -45*deg, 0*deg) via joints(0*deg, 45*deg, -180*deg, 15*deg, 0*deg, 0*deg);",
    "tiny_joint_move": "move barm to joints(1e-12*deg, 45*deg, -180*deg, 0*deg, 45*deg, 0*deg);",
    "tiny_joint_move_trapezoid": "move barm to joints(1e-12*deg, 45*deg, -180*deg, 0*deg, 45*deg, 0*deg) with profile = trapezoid;",
    "tiny_line": "move barm to here + 1e-9*m*zhat linearly;",
    "stopped_at_the_first_sample": f"move barm to joints({SIDE}) on true do stop;",
    "hand_to_where_it_is": "open bhand to 0*cm;",
}


@pytest.mark.parametrize("name, rate", [(name, rate) for name in sorted(CASES) for rate in RATES
                                        if rate < 1000 or "linearly" not in CASES[name]])
def test_degenerate_motion_samples_are_finite(name, rate):
    """Cartesian cases at 100 and 7.3 samples per second only: at 1000 they take a minute."""
    assert_finite(almove.Session().run(CASES[name], rate=rate))


@pytest.mark.parametrize("name", sorted(CASES))
def test_degenerate_motion_runs_from_the_command_line(tmp_path, name):
    path = tmp_path / "prog.al"
    path.write_text(CASES[name])
    assert run_cli(path) == (0, "")


def test_a_line_from_a_wrist_singularity_is_a_limit_error():
    """Joint 5 at 0: the Jacobian has lost rank there, and a straight line out of it asks joints 4
    and 6 to turn without bound (as a controller refuses a linear move through a wrist
    singularity): a LimitError at the move, not an endless slow-down."""
    from almove.errors import LimitError

    src = ("move barm to joints(0*deg, 45*deg, -180*deg, 30*deg, 0*deg, 0*deg);\n"
           "move barm to barm + 2*cm*xhat linearly;")
    with pytest.raises(LimitError, match="singularity of the arm 0% of the way"):
        almove.Session().run(src)
    assert "joint 5 away from 0" in _hint(src)


def _hint(src: str) -> str:
    try:
        almove.Session().run(src)
    except almove.errors.AlmoveError as e:
        return e.hint or ""
    return ""


def test_three_hundred_tiny_moves():
    lines = [f"move barm to joints({k * 0.0005}*deg, 45*deg, -180*deg, 0*deg, 45*deg, {-k * 0.0005}*deg);"
             for k in range(1, 301)]
    result = almove.Session().run("\n".join(lines), rate=100.0)
    assert len(result.plan.motions) == 300
    assert_finite(result)
    assert result.trajectories["barm"].q[-1, 0] == pytest.approx(np.radians(0.15))


@pytest.mark.parametrize("profile", ["spline", "cubic", "quintic", "lspb", "lspb_exact", "trapezoid"])
def test_coincident_via_points_with_each_profile(profile):
    source = (f"move barm to joints({SIDE}) via joints({HOME}), joints({SIDE}), joints({SIDE}) "
              f"with profile = {profile};\nmove barm to joints({HOME}) with profile = {profile};")
    assert_finite(almove.Session().run(source, rate=100.0))


# -- in-place and zero-time Cartesian motions ---------------------------------------------------------------------------------

@pytest.mark.parametrize("source", [
    "pause 1*seconds; move barm to here linearly;",
    "move barm to here; move barm to here linearly;",
    f"move barm to joints({SIDE}); move barm to here linearly;",
    "move barm to here via here linearly;",
    "move barm to here via here, here linearly with profile = lspb_exact;",
])
def test_line_to_where_the_tool_is_after_standing_still(source):
    assert_finite(almove.Session().run(source, rate=100.0))


def test_line_in_place_in_zero_time():
    almove.Session().run("move barm to here linearly with duration = 0*seconds;")


def test_line_in_place_summary_has_no_slowdown_note():
    lines: list[str] = []
    almove.Session(report=lines.append).run("move barm to here linearly;")
    assert lines and "slowed" not in "".join(lines)


def test_cartesian_via_point_in_zero_time_is_a_limit_error_at_the_via_point():
    """A segment that moves 5 cm cannot take no time: an error at its via point, not NaN samples."""
    source = "frame g; g <- barm + 5*cm*zhat; move barm to g + 5*cm*zhat via g where duration = 0*seconds linearly;"
    with pytest.raises(almove.errors.LimitError) as info:
        almove.Session().run(source)
    assert "no time to move from the start to via point 1" in info.value.message
    assert source[info.value.span.start:info.value.span.end] == "g"
