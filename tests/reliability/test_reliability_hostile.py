"""Hostile values through the command line, one explicit case each: every one ends with the
documented exit status and a `FILE:LINE:COL: error:` diagnostic, never a Python traceback.
Cases that already have a golden program in programs/errors/ are checked from their golden file."""

from __future__ import annotations

import io
import re
import subprocess
import sys
from pathlib import Path

import pytest

from almove.cli import main

ERRORS = Path(__file__).resolve().parents[2] / "programs" / "errors"
HOME = "0*deg, 45*deg, -180*deg, 0*deg, 45*deg, 0*deg"
SIDE = "10*deg, 45*deg, -180*deg, 0*deg, 45*deg, 0*deg"
LOCATED = re.compile(r"^prog\.al:\d+:\d+: error: ", re.M)


def cli(tmp_path: Path, source: str | bytes, *args: str, command: str = "run") -> tuple[int, str, str]:
    path = tmp_path / "prog.al"
    if isinstance(source, str):
        source = source.encode("utf-8")
    path.write_bytes(source)
    out, err = io.StringIO(), io.StringIO()
    code = main([command, "prog.al", *args], stdout=out, stderr=err)
    return code, out.getvalue(), err.getvalue()


@pytest.fixture
def here(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    return tmp_path


def assert_diagnostic(err: str, *fragments: str) -> None:
    assert LOCATED.match(err), err
    assert "Traceback" not in err
    for fragment in fragments:
        assert fragment in err, err


# -- runtime errors (exit 70): the static check passes, the run reports where ---------------

RUNTIME = {
    "division_by_zero_in_a_duration": (f"scalar z; z <- 0; move barm to joints({SIDE}) with duration = (1/z)*seconds;", "division by zero"),
    "nan_0_over_0_in_a_duration": (f"scalar z; z <- 0; move barm to joints({SIDE}) with duration = (z/z)*seconds;", "division by zero"),
    "inf_product_in_a_duration": (f"move barm to joints({SIDE}) with duration = 1e308*1e308*seconds;", "not a finite number"),
    "inf_in_a_duration_at_least": (f"move barm to joints({SIDE}) with duration >= 1e308*1e308*seconds;", "not a finite number"),
    "inf_in_a_via_duration": (f"move barm to joints({SIDE}) via joints({HOME}) where duration = 1e308*1e308*seconds;", "not a finite number"),
    "inf_in_a_joint_target": ("move barm to joints(1e308*1e308*deg, 45*deg, -180*deg, 0*deg, 45*deg, 0*deg);", "not a finite number"),
    "inf_bare_joint_with_units": ("units deg; move barm to joints(1e308*1e308, 45, -180, 0, 45, 0);", "not a finite number"),
    "nan_in_a_joint_target": ("scalar z; z <- 0; move barm to joints(z/z*deg, 45*deg, -180*deg, 0*deg, 45*deg, 0*deg);", "division by zero"),
    "inf_in_a_via_joint": ("units deg; move barm to joints(10, 45, -180, 0, 45, 0) via joints(1e308*1e308, 45, -180, 0, 45, 0);", "not a finite number"),
    "inf_in_a_vector_target": ("move barm to pos(barm) + vector(1e308*1e308, 0, 0)*cm;", "not a finite number"),
    "nan_in_a_vector_target": ("scalar z; z <- 0; move barm to pos(barm) + vector(z/z, 0, 0)*cm linearly;", "division by zero"),
    "inf_in_a_frame_position": ("frame f; f <- frame(nilrot, vector(1e308*1e308, 0, 0)*m); move barm to f;", "not a finite number"),
    "inf_in_a_rotation_angle": ("units deg; frame f; f <- frame(rot(zhat, 1e308*1e308), pos(barm)); move barm to f;", "not a finite number"),
    "nan_in_a_rotation_angle": ("scalar z; z <- 0; frame f; f <- frame(rot(zhat, z/z*deg), pos(barm)); move barm to f;", "division by zero"),
    "inf_in_a_departure": ("move barm to pos(barm) + vector(5, 0, 0)*cm with departure = vector(0, 0, 1e308*1e308)*cm;", "not a finite"),
    "overflowing_departure_point": ("move barm to pos(barm) + vector(5, 0, 0)*cm with departure = vector(1.7e308, 0, 0)*m + vector(1e308, 0, 0)*m;", "not a finite"),
    "approach_point_at_infinity": ("frame f; f <- frame(nilrot, vector(1.7e308, 0, 0)*m);\nmove barm to f with approach = vector(1.7e308, 0, 0)*m;", "the approach point is not a finite position"),
    "inf_in_a_velocity_rate": (f"move barm to joints({SIDE}) with velocity = 1e308*1e308*rad/seconds;", "not a finite number"),
    "nan_in_a_velocity_rate": (f"scalar z; z <- 0; move barm to joints({SIDE}) with velocity = z/z*rad/seconds with profile = trapezoid;", "division by zero"),
    "nan_in_an_acceleration": (f"scalar z; z <- 0; move barm to joints({SIDE}) with acceleration = z/z*rad/seconds^2 with profile = lspb;", "division by zero"),
    "inf_in_a_speed": ("move barm to pos(barm) + vector(5, 0, 0)*cm linearly with speed = 1e308*1e308*m/seconds;", "not a finite number"),
    "zero_speed": ("move barm to pos(barm) + vector(5, 0, 0)*cm linearly with speed = 0*m/seconds;", "positive, finite"),
    "inf_speed_factor": ("units deg; move barm to joints(10, 45, -180, 0, 45, 0) with speed_factor = 1e308*1e308;", "not a finite number"),
    "inf_hand_opening": ("open bhand to 1e308*1e308*cm;", "not a finite number"),
    "inf_link_length": ("arm a = planar2r(l1 = 1e308*1e308*m); move a to joints(10*deg, 10*deg);", "not a finite number"),
    "inf_arm_base": ("arm a = planar2r at frame(nilrot, vector(1e308*1e308, 0, 0)*m);", "not a finite number"),
    "inf_from_a_product": ("print(1e308*10 - 1e308);", "not a finite number (inf)"),
    "power_overflow": ("print(10^400);", "too large"),
    "inf_pause": ("pause 1e308*1e308*seconds;", "not a finite number"),
    "negative_pause": ("pause -1*seconds;", "zero or more"),
    "negative_duration": (f"move barm to joints({SIDE}) with duration = -1*seconds;", "zero or more"),
    "zero_duration_of_a_joint_move_that_moves": (f"move barm to joints({SIDE}) with duration = 0*seconds;", "0 s"),
    "zero_duration_of_a_line_that_moves": ("move barm to here + 5*cm*zhat linearly with duration = 0*seconds;", "no time to move"),
    "huge_joint_target": ("move barm to joints(1e300*rad, 45*deg, -180*deg, 0*deg, 45*deg, 0*deg);", "above its upper limit"),
    "huge_joint_target_in_a_start": ("arm p = puma560 from joints(1e300*rad, 45*deg, -180*deg, 0*deg, 45*deg, 0*deg);", "above its upper limit"),
    "cartesian_line_out_of_reach": ("move barm to pos(barm) + vector(5, 0, 0)*m linearly;", "cannot reach"),
    "cartesian_frame_out_of_reach": ("move barm to frame(orient(barm), vector(0, 0, 3)*m) linearly;", "cannot reach"),
    "deadlock_of_two_branches": ("event e, f;\ncobegin begin wait e; signal f end; begin wait f; signal e end coend;", "nothing can signal any more"),
    "deadlock_in_a_procedure": ("event e; procedure p; wait e;\ncobegin p; p coend;", "nothing can signal 'e' any more"),
}


@pytest.mark.parametrize("name", sorted(RUNTIME))
def test_runtime_hostile_value(here, name):
    source, fragment = RUNTIME[name]
    code, _, err = cli(here, source, "--max-steps", "10000")
    assert code == 70, err
    assert_diagnostic(err, fragment)
    check, _, check_err = cli(here, source, command="check")
    assert (check, check_err) == (0, "")


# -- static errors (exit 65) -----------------------------------------------------------------

STATIC = {
    "too_few_joint_values": ("move barm to joints(10*deg, 45*deg);", "needs 6 joint values"),
    "too_many_joint_values": (f"move barm to joints({HOME}, 1*deg);", "needs 6 joint values"),
    "too_few_via_joint_values": (f"move barm to joints({SIDE}) via joints(1*deg);", "joint values"),
    "too_many_for_planar2r": ("arm a = planar2r; move a to joints(1*deg, 2*deg, 3*deg);", "needs 2 joint values"),
    "bare_nan_word": ("print(nan);", "unknown name 'nan'"),
    "unterminated_brace_comment": ("print(1);\n{ never closed\nprint(2);", "never closed"),
    "unterminated_string": ('print("never closed);\nprint(2);', "never closed"),
    "unterminated_comment_statement": ("print(1); comment never ended", "unexpected"),
    "unterminated_block": ("begin print(1);", "ends in the middle"),
    "binary_file": (bytes(range(256)) * 4, "binary file"),
    "nul_bytes_after_text": (b'print("a");\x00\x00', "binary file"),
    "utf16_file": ("print(1);".encode("utf-16"), "binary file"),
    "non_utf8_latin1": (b'print("caf\xe9");\n', "not valid UTF-8"),
    "non_utf8_lone_continuation_bytes": (b"print(1);\n\x80\x81\n", "not valid UTF-8"),
    "inf_literal": ("print(1e999);", "the number 1e999 is too large"),
    "inf_literal_in_a_duration": (f"move barm to joints({SIDE}) with duration = 1e999*seconds;", "too large"),
    "inf_literal_in_a_vector": ("move barm to pos(barm) + vector(1e999, 0, 0)*cm;", "too large"),
    "inf_literal_under_units": ("units cm; move barm to pos(barm) + vector(5, 0, 0)*cm with departure = vector(0, 0, 1e999);", "too large"),
    "nan_from_inf_minus_inf": ("print(1e999 - 1e999);", "too large"),
    "inf_integer_literal": ("print(" + "9" * 400 + ");", "too large"),
}


@pytest.mark.parametrize("command", ["check", "run"])
@pytest.mark.parametrize("name", sorted(STATIC))
def test_static_hostile_input(here, name, command):
    source, fragment = STATIC[name]
    code, out, err = cli(here, source, command=command)
    assert code == 65, err
    assert out == ""
    assert_diagnostic(err, fragment)


# -- 3,000-deep nesting ----------------------------------------------------------------------

DEPTH = 3000
NESTED = {
    "parentheses": "print(" + "(" * DEPTH + "1" + ")" * DEPTH + ");",
    "unary_minus": "print(" + "- " * DEPTH + "1);",
    "blocks": "begin " * DEPTH + "print(1);" + " end" * DEPTH,
    "if_then": "if true then " * DEPTH + "print(1);",
    "if_else": "if false then print(0) else " * DEPTH + "print(1);",
    "while": "while false do " * DEPTH + "print(1); print(1);",
    "not": "if " + "not " * (DEPTH - 1) + "false then print(1);",
    "power": "print(" + "1^" * DEPTH + "1);",
    "cobegin": "cobegin " * 300 + "print(1)" + " coend" * 300 + ";",
}
@pytest.mark.parametrize("name", sorted(NESTED))
def test_deep_nesting_runs(here, name):
    code, out, err = cli(here, NESTED[name])
    assert (code, out, err) == (0, "1\n", "")


@pytest.mark.parametrize("name", sorted(NESTED))
def test_deep_nesting_checks(here, name):
    code, out, err = cli(here, NESTED[name], command="check")
    assert (code, out, err) == (0, "prog.al: ok\n", "")


def test_deep_nesting_with_a_static_error_inside_is_located(here):
    code, _, err = cli(here, "begin " * DEPTH + "print(nosuch);" + " end" * DEPTH)
    assert code == 65
    assert_diagnostic(err, "unknown name 'nosuch'")


# -- files, the empty program, options -------------------------------------------------------

@pytest.mark.parametrize("command", ["run", "check", "plan"])
def test_missing_input_file_exits_66(here, command):
    out, err = io.StringIO(), io.StringIO()
    assert main([command, "nothere.al"], stdout=out, stderr=err) == 66
    assert err.getvalue() == "almove: error: cannot open 'nothere.al': no such file\n"


def test_directory_as_input_exits_66(here):
    (here / "dir.al").mkdir()
    out, err = io.StringIO(), io.StringIO()
    assert main(["run", "dir.al"], stdout=out, stderr=err) == 66
    assert "it is a directory" in err.getvalue()


@pytest.mark.parametrize("text", [b"", b"\n\n\n", b"   \t\n", b"-- only a comment\n", b"{ a comment }", b";;;"])
def test_empty_program_does_nothing(here, text):
    for command in ("run", "check", "plan"):
        code, out, err = cli(here, text, command=command)
        assert code == 0 and err == ""
        assert out in ("", "prog.al: ok\n", "no motions\n")


@pytest.mark.parametrize("rate", ["0", "-5", "nan", "inf", "-inf", "NaN", "abc", ""])
def test_bad_rate_is_a_usage_error(here, capsys, rate):
    (here / "prog.al").write_text('print("x");')
    assert main(["run", "prog.al", "--rate", rate], stdout=io.StringIO(), stderr=io.StringIO()) == 2
    err = capsys.readouterr().err
    assert "usage:" in err and "--rate" in err and "Traceback" not in err


def test_endless_loop_is_stopped_by_max_steps(here):
    code, out, err = cli(here, 'print("looping");\nwhile true do begin end;', "--max-steps", "300")
    assert code == 70
    assert out == "looping\n"
    assert_diagnostic(err, "more than 300 statements")
    assert err.startswith("prog.al:2:")


def test_endless_motion_loop_is_stopped_by_max_steps(here):
    code, _, err = cli(here, f"while true do move barm to joints({HOME});", "--max-steps", "200", "--quiet")
    assert code == 70
    assert_diagnostic(err, "more than 200 statements")


def test_deadlock_after_output(here):
    code, out, err = cli(here, 'event e;\nprint("before");\nwait e;\nprint("after");')
    assert (code, out) == (70, "before\n")
    assert_diagnostic(err, "wait e: nothing can signal 'e' any more")
    assert err.startswith("prog.al:3:1: ")


@pytest.mark.parametrize("name, code, fragment", [
    ("division_by_zero", 70, "division by zero"), ("deadlock", 70, "nothing can signal"),
    ("step_limit", 70, "more than 1,000,000 statements"), ("not_utf8", 65, "not valid UTF-8"),
    ("joint_count", 65, "needs 6 joint values"), ("unreachable_frame", 70, "cannot reach"),
    ("runaway_recursion", 70, "nest more than")])
def test_hostile_cases_covered_by_golden_programs(name, code, fragment):
    golden = (ERRORS / f"{name}.golden").read_text(encoding="utf-8")
    assert golden.startswith(f"== exit {code}\n")
    stderr = golden.split("== stderr", 1)[1].split("\n", 1)[1]
    assert re.match(rf"^{name}\.al:\d+:\d+: error: ", stderr) and fragment in stderr
    assert "Traceback" not in golden


def test_runaway_recursion_is_located_at_the_call_that_recursed_once_too_often():
    """From its golden program (tests/test_programs.py runs it): the diagnostic points at the
    recursive call inside the procedure, not at the first call."""
    source = (ERRORS / "runaway_recursion.al").read_text(encoding="utf-8").splitlines()
    stderr = (ERRORS / "runaway_recursion.golden").read_text(encoding="utf-8").split("== stderr", 1)[1]
    line, col = map(int, re.search(r"^runaway_recursion\.al:(\d+):(\d+): error: ", stderr, re.M).groups())
    assert source[line - 1][col - 1:].startswith("countdown(n - 1)")


# -- values at the ends of the float range ---------------------------------------------------

def test_an_infinite_bare_vector_under_units_is_not_finite(here):
    code, _, err = cli(here, "units cm; move barm to pos(barm) + vector(5, 0, 0)*cm with departure = vector(0, 0, 1e308*1e308);")
    assert code == 70
    assert_diagnostic(err, "not a finite")


def test_a_path_point_that_overflows_is_named(here):
    code, _, err = cli(here, "frame f; f <- frame(nilrot, vector(1.7e308, 0, 0)*m);\n"
                             "move barm to f with approach = vector(1.7e308, 0, 0)*m;")
    assert code == 70
    assert_diagnostic(err, "the approach point is not a finite position: [inf, 0, 0] m")
    assert "residual" not in err and err.startswith("prog.al:2:1: ")


@pytest.mark.parametrize("source", ["print(1e999);", "scalar s; s <- 1e999; print(s);",
                                    "print(sqrt(1e999));", "print(max(1e999, 1));"])
def test_an_infinite_literal_is_an_error(here, source):
    code, out, err = cli(here, source)
    assert code == 65 and out == ""
    assert_diagnostic(err, "is too large")


LONG = {  # the longest duration is 1e9 s; the samples of a run at most 10,000,000
    "a_motion_of_1e12_seconds": (f"move barm to joints({SIDE}) with duration = 1e12*seconds;", "at most 1e+09 s"),
    "a_pause_of_1e12_seconds": ("pause 1e12*seconds;", "at most 1e+09 s"),
    "a_motion_of_1e9_samples": (f"move barm to joints({SIDE}) with duration = 1e7*seconds;", "1,000,000,001 samples"),
    "a_cartesian_motion_of_1e9_samples": ("move barm to here + 5*cm*zhat linearly with duration = 1e7*seconds;",
                                          "1,000,000,001 samples"),
    "a_hand_movement_of_1e9_samples": ("arm a = planar2r(hand_max = 1e6*m); open hand(a) to 1e6*m;", "samples"),
    "pauses_of_1e7_samples_in_all": ("pause 6e4*seconds; pause 6e4*seconds;", "the run would record 12,000,003 samples"),
}


RUN_SAMPLES = 10_000_000  # the most samples a run records (docs/commands.md)


@pytest.fixture
def samples_made(monkeypatch) -> list[int]:
    """The number of sample times of every call of ``sample_times`` made while the test runs,
    wherever the interpreter, planning and execution import it from."""
    import importlib
    import pkgutil

    import almove
    from almove.planning import plan

    for info in pkgutil.walk_packages(almove.__path__, "almove."):
        if info.name.split(".")[1] in ("interp", "planning", "execution"):
            importlib.import_module(info.name)
    made: list[int] = []
    original = plan.sample_times

    def counted(*args, **kwargs):
        times = original(*args, **kwargs)
        made.append(len(times))
        return times

    for module in [m for name, m in sys.modules.items() if name.startswith("almove.")]:
        if getattr(module, "sample_times", None) is original:
            monkeypatch.setattr(module, "sample_times", counted)
    return made


@pytest.mark.parametrize("name", sorted(LONG))
def test_a_motion_too_long_to_sample_is_an_error(here, samples_made, name):
    source, fragment = LONG[name]
    code, _, err = cli(here, source, "--quiet")
    assert code == 70
    assert_diagnostic(err, fragment)
    assert sum(samples_made) <= RUN_SAMPLES  # refused before it is sampled


def test_a_rate_too_high_to_sample_is_an_error(here):
    code, _, err = cli(here, f"move barm to joints({SIDE});", "--rate", "1e12", "--quiet")
    assert code in (2, 70)
    assert "Traceback" not in err


def test_a_rate_that_makes_too_many_samples_is_located(here):
    code, _, err = cli(here, f"move barm to joints({SIDE}) with duration = 20*seconds;", "--rate", "1e6", "--quiet")
    assert code == 70
    assert_diagnostic(err, "at 1e+06 samples per second", "--rate")


def test_lspb_through_a_via_point_at_the_start_plans_a_short_motion(here):
    """At commit cc7b0b1 this segment was planned 3,068,397 s long, and `run` exhausted memory
    sampling it; planned only (never sampled) here, so that a regression cannot do that again."""
    source = f"move barm to joints({SIDE});\nmove barm to joints({HOME}) via joints({SIDE}) with profile = lspb;"
    code, out, err = cli(here, source, command="plan")
    assert code == 0, err
    durations = [float(d) for d in re.findall(r"^line 2: .*duration ([0-9.]+) s", out, re.M)]
    assert durations and durations[0] < 10


@pytest.mark.parametrize("duration, fragment", [("1e300*seconds", "at most 1e+09 s"),
                                                ("1e-300*seconds", "at least 1e-09 s")])
def test_extreme_finite_durations_get_a_real_diagnostic(here, duration, fragment):
    code, _, err = cli(here, f"move barm to joints({SIDE}) with duration = {duration};")
    assert code == 70
    assert_diagnostic(err, fragment)
    assert "could not be computed" not in err


def test_zero_duration_message_does_not_invent_via_points(here):
    code, _, err = cli(here, f"move barm to joints({SIDE}) with duration = 0*seconds;")
    assert code == 70
    assert_diagnostic(err, "no time to move")
    assert "via point" not in err


@pytest.mark.parametrize("source", [
    "units cm; move barm to pos(barm) + vector(5, 0, 0)*cm with departure = 1e999*zhat;",
    "units cm; move barm to pos(barm) + vector(5, 0, 0)*cm with departure = 1e308*1e308*zhat;",
    f"move barm to joints({SIDE}) with duration = 1e-300*seconds;",
    "arm a = planar2r(l1 = 1e300*m, l2 = 1e300*m); move a to joints(10*deg, 10*deg);",
])
def test_no_numpy_warnings_on_stderr(tmp_path, source):
    (tmp_path / "prog.al").write_text(source)
    result = subprocess.run([sys.executable, "-m", "almove", "run", "prog.al", "--quiet"], cwd=tmp_path,
                            capture_output=True, text=True, timeout=60)
    assert "Warning" not in result.stderr, result.stderr
    assert result.returncode in (65, 70) and LOCATED.match(result.stderr), result.stderr
