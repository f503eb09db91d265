"""The almove command through a subprocess, as a user meets it."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest


def almove(*args: str, cwd: Path | None = None, stdin: str | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "almove", *args], cwd=cwd, input=stdin,
                          capture_output=True, text=True, timeout=120)


@pytest.fixture
def program(tmp_path):
    def write(text: str | bytes, name: str = "prog.al") -> Path:
        path = tmp_path / name
        if isinstance(text, bytes):
            path.write_bytes(text)
        else:
            path.write_text(text, encoding="utf-8")
        return path
    return write


def test_run_prints_exactly_what_the_program_prints(program):
    path = program('distance scalar d; d <- 12*cm;\nprint("d =", d);\n')
    result = almove("run", str(path))
    assert (result.returncode, result.stdout, result.stderr) == (0, "d = 0.12 m\n", "")


def test_run_quiet_and_rate_are_accepted(program):
    path = program('print("x");')
    result = almove("run", str(path), "--quiet", "--rate", "500")
    assert (result.returncode, result.stdout) == (0, "x\n")


def test_static_error_diagnostic_format_and_exit_65(program):
    path = program('print("never");\nscalar s;\ns <- 2*cm + 3*seconds;\n')
    result = almove("run", "prog.al", cwd=path.parent)
    assert result.returncode == 65
    assert result.stdout == ""
    assert result.stderr.splitlines() == [
        "prog.al:3:6: error: cannot add a length (m) and a time (s)",
        "    3 | s <- 2*cm + 3*seconds;",
        "      |      ^^^^^^^^^^^^^^^^",
        "hint: both sides must have the same dimension",
    ]


def test_bare_number_hint_suggests_units(program):
    path = program("frame f; f <- frame(nilrot, vector(1, 2, 3));")
    result = almove("check", str(path))
    assert result.returncode == 65
    assert "bare number" in result.stderr
    assert "*cm" in result.stderr and "units cm;" in result.stderr


def test_runtime_error_exit_70_after_output(program):
    path = program('print("first");\nprint(1/0);\n')
    result = almove("run", "prog.al", cwd=path.parent)
    assert result.returncode == 70
    assert result.stdout == "first\n"
    assert result.stderr.startswith("prog.al:2:7: error: division by zero\n")


def test_max_steps_is_a_runtime_error(program):
    path = program("while true do begin end;")
    result = almove("run", str(path), "--max-steps", "500")
    assert result.returncode == 70
    assert "more than 500 statements" in result.stderr


def test_missing_file_exits_66(tmp_path):
    result = almove("run", str(tmp_path / "nothere.al"))
    assert result.returncode == 66
    assert "no such file" in result.stderr


@pytest.mark.parametrize("args", [[], ["run"], ["frobnicate"], ["run", "x.al", "--rate", "0"],
                                  ["run", "x.al", "--rate", "-5"], ["run", "x.al", "--rate", "nan"],
                                  ["run", "x.al", "--max-steps", "0"]])
def test_usage_errors_exit_2(args):
    result = almove(*args)
    assert result.returncode == 2, result.stderr
    assert "usage:" in result.stderr


def test_non_utf8_file_is_a_static_error(program):
    path = program(b'print("caf\xe9");\n')
    result = almove("run", str(path))
    assert result.returncode == 65
    assert "not valid UTF-8" in result.stderr


def test_check_does_not_run_and_reports_each_file(program):
    good = program('print("side effect");', "good.al")
    bad = program("print(nosuch);", "bad.al")
    result = almove("check", str(good), str(bad))
    assert result.returncode == 65
    assert result.stdout == f"{good}: ok\n"
    assert "unknown name 'nosuch'" in result.stderr


def test_check_loads_neither_numpy_nor_pinocchio():
    """`almove check` imports only what checking needs (its start-up time is measured by the
    benchmark): built-in models are known from their catalog, not built."""
    tour = Path(__file__).resolve().parent.parent / "programs" / "tour.al"
    script = ("import sys; from almove.cli import main; code = main(['check', sys.argv[1]]); "
              "print(code, sorted(m for m in ('numpy', 'pinocchio', 'lark') if m in sys.modules))")
    result = subprocess.run([sys.executable, "-c", script, str(tour)], capture_output=True, text=True, timeout=120)
    assert result.stdout.splitlines()[-1] == "0 ['lark']", result.stdout + result.stderr


def test_a_clause_that_cannot_apply_is_a_clear_static_error(program):
    path = program("move barm to station with speed = 1*m/seconds;")
    result = almove("run", str(path))
    assert result.returncode == 65
    assert "'with speed' applies to Cartesian motion" in result.stderr
    assert "Traceback" not in result.stderr
    assert "Traceback" not in result.stderr


def test_repl_keeps_the_session_and_survives_errors():
    script = 'scalar s; s <- 3*cm;\nprint(s +\n 1*cm);\nprint(s + 1*seconds);\nbegin\n  print("block");\nend\nprint(s);\n'
    result = almove("repl", stdin=script)
    assert result.stdout == "0.04 m\nblock\n0.03 m\n"  # no prompt, no banner: stdin is not a terminal
    assert "cannot add a length (m) and a time (s)" in result.stderr
    assert result.returncode == 65  # the status of the last error


def test_test_command_passes_updates_and_diffs(program, tmp_path):
    path = program('print("hello");', "hello.al")
    first = almove("test", str(tmp_path))
    assert first.returncode == 0 and "1 skipped" in first.stdout
    assert almove("test", str(tmp_path), "--update").returncode == 0
    golden = path.with_suffix(".golden")
    assert golden.read_text() == "== exit 0\n== stdout (1 line)\nhello\n== stderr (0 lines)\n"
    assert almove("test", str(tmp_path)).stdout.strip().endswith("1 passed, 0 failed")
    path.write_text('print("goodbye");')
    failed = almove("test", str(path))
    assert failed.returncode == 1
    assert "-hello\n+goodbye\n" in failed.stdout
    assert failed.stdout.strip().endswith("0 passed, 1 failed")


def test_repl_commands_where_plan_save_load_reset(tmp_path):
    saved = tmp_path / "session.al"
    script = (f"arm a = onelink;\nmove a to joints(30*deg) with duration = 1*seconds;\n:where\n:plan\n"
              f"scalar s; s <- 1*cm + 1*seconds;\n:save {saved}\n:reset\n:where\n:load {saved}\n:where\n")
    result = almove("repl", stdin=script)
    out = result.stdout.splitlines()
    assert out[0] == "move a (line 1): joint space, spline, 1 segment, 1.000 s"  # lines count per input
    assert out[1] == "a: joints(0.523598776 rad)"
    assert out[3] == "time 1 s"
    assert out[4].startswith("line 1: move a, joint space, spline, t0 0.000 s, duration 1.000 s")
    assert f"saved 2 inputs to {saved}" in out
    assert "no arm has been used yet" in out
    assert out.count("a: joints(0.523598776 rad)") == 2  # after :load, the same state again
    # The input that failed its check is not saved.
    assert saved.read_text() == "arm a = onelink;\nmove a to joints(30*deg) with duration = 1*seconds;\n"
    assert "cannot add a length (m) and a time (s)" in result.stderr


def test_ctrl_c_during_a_long_run_ends_it_at_once_with_130(tmp_path):
    """Ctrl-C while a program still runs (here an endless loop far from its step limit) stops
    the process with 130 and no traceback, instead of waiting for the program to end. The
    signal is sent once the program has printed its first line (unbuffered), so the run is
    under way however slowly the process started. The child starts with Ctrl-C at its default
    action, as a shell starts a command, even where the tests run with SIGINT ignored (in a
    background job of a shell without job control, which Python would pass on)."""
    import os
    import signal
    import threading

    program = tmp_path / "endless.al"
    program.write_text('print("looping");\nscalar i;\ni <- 0;\nwhile true do i <- i + 1;\n')
    process = subprocess.Popen([sys.executable, "-m", "almove", "run", str(program), "--max-steps", "1000000000"],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                               env={**os.environ, "PYTHONUNBUFFERED": "1"},
                               preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    watchdog = threading.Timer(120.0, process.kill)  # a child that never prints ends the wait
    watchdog.start()
    try:
        assert process.stdout.readline() == "looping\n"
        assert process.poll() is None
        process.send_signal(signal.SIGINT)
        _, err = process.communicate(timeout=60)
    finally:
        watchdog.cancel()
        if process.poll() is None:
            process.kill()
            process.communicate()
    assert process.returncode == 130, err
    assert "Traceback" not in err


@pytest.mark.parametrize("args", [["run", "{many}"], ["run", "{many}", "--quiet"], ["plan", "{move}"],
                                  ["check", "{many}", "{move}"], ["test", "{dir}"], ["robots"],
                                  ["repl"]])
def test_output_into_a_closed_pipe_ends_any_command_quietly_with_141(args, tmp_path):
    """``almove ... | head -1``: the reader has gone before (or while) the command writes; it
    stops with the shell's status for SIGPIPE, prints nothing on stderr, no traceback and no
    "Exception ignored" from Python's shutdown."""
    many = tmp_path / "many.al"
    many.write_text("scalar i;\nfor i <- 1 step 1 until 20000 do print(i);\n")
    move = tmp_path / "move.al"
    move.write_text("units deg; move barm to joints(10, 45, -170, 0, 45, 0);\n")
    (tmp_path / "hello.al").write_text('print("hello");\n')
    (tmp_path / "hello.golden").write_text("== exit 0\n== stdout (1 line)\nhello\n== stderr (0 lines)\n")
    argv = [a.format(many=many, move=move, dir=tmp_path) for a in args]
    process = subprocess.Popen([sys.executable, "-m", "almove", *argv], stdin=subprocess.PIPE,
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    process.stdout.close()  # as head does once it has its line
    _, err = process.communicate(b'print("a"); print("b");\n', timeout=120)
    assert (process.returncode, err.decode()) == (141, "")
