"""The REPL under fuzzing: mutated statements from programs/ and :commands with odd arguments,
fed one input at a time. Whatever comes in, no Python exception leaves the REPL, no traceback
is printed, and the next input still runs (docs/language.md section 9)."""

from __future__ import annotations

import contextlib
import io
import os
import re
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from almove.repl import Repl, run_repl

ROOT = Path(__file__).resolve().parents[2]
STATEMENTS = sorted({s.strip() + ";" for p in sorted((ROOT / "programs").rglob("*.al"))
                     if "step_limit" not in p.name and "tiny_moves" not in p.name
                     for s in p.read_text(encoding="utf-8", errors="replace").split(";")
                     if s.strip() and len(s) < 300})
TOKENS = ["begin", "end", ";", "(", ")", ",", "<-", "*", "/", "1/0", "0/0", "1e999", "1e308*1e308",
          "-", "cm", "deg", "seconds", "joints(", "move", "barm", "to", "via", "here", "linearly", "{",
          "}", '"', "--", "comment", "if", "then", "else", "while", "do", "until", "wait", "signal",
          "cobegin", "coend", "abort", "stop", "return", "procedure", "units", "\t", "\u00e9", "\u2297"]
#: Arguments of :save and :load. The tests run in a temporary directory, so relative names land
#: there; absolute ones stay under it ({DIR}), except /nonexistent (a write there fails). No device
#: such as /dev/null, so that a regression cannot replace a device node of the machine running
#: the tests: test_repl_save_into_a_named_pipe_keeps_the_pipe checks that rule on a named pipe.
ODD_ARGUMENTS = ["", " ", "   x y z  ", ".", "..", "/nonexistent/dir/file.al", "~", "-", "--help",
                 ":quit", "\u00e9t\u00e9.al", "a" * 300, "file with spaces.al", "*", "{DIR}",
                 "{DIR}/", "{DIR}/saved.al", "{DIR}/binary.al", "{DIR}/latin1.al", "{DIR}/missing.al",
                 "{DIR}/no/such/dir/x.al", "{DIR}/saved.al extra words"]
COMMANDS = [":help", ":where", ":plan", ":reset", ":save", ":load", ":frobnicate", ":", "::",
            ":h", ":WHERE"]

FUZZ = settings(max_examples=150, deadline=None, derandomize=True, database=None,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])


@st.composite
def mutated_statement(draw) -> str:
    text = draw(st.sampled_from(STATEMENTS))
    for _ in range(draw(st.integers(0, 3))):
        i = draw(st.integers(0, len(text)))
        kind = draw(st.sampled_from(["delete", "insert", "duplicate"]))
        j = min(len(text), i + draw(st.integers(1, 12)))
        if kind == "delete":
            text = text[:i] + text[j:]
        elif kind == "insert":
            text = text[:i] + " " + draw(st.sampled_from(TOKENS)) + " " + text[i:]
        else:
            text = text[:j] + text[i:j] + text[j:]
    return text


@st.composite
def command_line(draw) -> str:
    return draw(st.sampled_from(COMMANDS)) + " " + draw(st.sampled_from(ODD_ARGUMENTS))


def _directory(tmp_path: Path) -> Path:
    (tmp_path / "binary.al").write_bytes(bytes(range(256)))
    (tmp_path / "latin1.al").write_bytes(b'print("caf\xe9");\n')
    return tmp_path


@contextlib.contextmanager
def _inside(directory: Path):
    """Run with ``directory`` as the working directory (relative :save names land there)."""
    old = os.getcwd()
    os.chdir(directory)
    try:
        yield directory
    finally:
        os.chdir(old)


def _repl(out: io.StringIO, err: io.StringIO) -> Repl:
    return Repl(out, err, max_steps=5000, robot="puma560")


def _alive(repl: Repl, out: io.StringIO) -> bool:
    before = len(out.getvalue())
    repl.run('print("still alive");')
    return out.getvalue()[before:].endswith("still alive\n")


def _run_line(repl: Repl, line: str, directory: Path) -> None:
    line = line.replace("{DIR}", str(directory))
    if line.lstrip().startswith(":"):
        repl.command(line)
    else:
        repl.run(line)


@FUZZ
@given(lines=st.lists(st.one_of(mutated_statement(), command_line()), min_size=1, max_size=6))
def test_repl_inputs_never_raise_and_the_session_goes_on(tmp_path_factory, lines):
    directory = _directory(tmp_path_factory.mktemp("repl"))
    out, err = io.StringIO(), io.StringIO()
    with _inside(directory):
        repl = _repl(out, err)
        for line in lines:
            _run_line(repl, line, directory)  # no exception may leave the REPL
            assert "Traceback" not in err.getvalue()
            assert _alive(repl, out), (line, err.getvalue()[-500:])
    assert "Traceback" not in out.getvalue()


@FUZZ
@given(lines=st.lists(st.one_of(mutated_statement(), command_line()), min_size=1, max_size=8))
def test_repl_loop_over_piped_input_never_raises(tmp_path_factory, lines):
    """The whole loop (multi-line inputs, unclosed comments and strings included) over piped
    input: it reads to the end and returns an exit status."""
    directory = _directory(tmp_path_factory.mktemp("loop"))
    script = "".join(line.replace("{DIR}", str(directory)) + "\n" for line in lines if ":quit" not in line)
    out, err = io.StringIO(), io.StringIO()
    with _inside(directory):
        status = run_repl(io.StringIO(script), out, err, max_steps=5000)
    assert status in (0, 2, 65, 66, 70, 73)  # docs/commands.md, the REPL's exit status
    assert "Traceback" not in err.getvalue() and "Traceback" not in out.getvalue()
    for line in err.getvalue().splitlines():
        if ": error: " in line and not line.startswith(("cannot ", "unknown command", "usage: ")):
            assert re.match(r"^.+:\d+:\d+: error: |^.+: error: ", line)


def test_repl_after_every_kind_of_error_still_runs(tmp_path):
    directory = _directory(tmp_path)
    out, err = io.StringIO(), io.StringIO()
    repl = _repl(out, err)
    inputs = ["print(1/0);", "print(nosuch);", "while true do begin end;", "event e; wait e;",
              "move barm to joints(1e300*rad, 0, 0, 0, 0, 0);", "abort(\"stop\");",
              "print(\"never closed);", "{ never closed", "begin", ":load " + str(directory / "binary.al"),
              ":load " + str(directory / "latin1.al"), ":load " + str(directory), ":save " + str(directory),
              ":save /nonexistent/dir/x.al", ":load /nonexistent/x.al", ":frobnicate", ":where", ":plan"]
    for text in inputs:
        _run_line(repl, text, directory)
        assert _alive(repl, out), text
    assert "Traceback" not in err.getvalue()


def test_repl_save_then_load_round_trips(tmp_path):
    out, err = io.StringIO(), io.StringIO()
    repl = _repl(out, err)
    repl.run("scalar s; s <- 2;")
    repl.run("print(s/0);")  # a runtime error: it ran, so it is saved
    repl.run("print(nosuch);")  # a static error: left out
    saved = tmp_path / "session.al"
    repl.command(f":save {saved}")
    assert saved.read_text() == "scalar s; s <- 2;\nprint(s/0);\n"
    repl.command(":reset")
    repl.command(f":load {saved}")
    assert _alive(repl, out)
    assert "Traceback" not in err.getvalue()


@pytest.mark.parametrize("command", [":save", ":load"])
def test_repl_nul_byte_in_a_file_name_is_reported(command, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    out, err = io.StringIO(), io.StringIO()
    repl = _repl(out, err)
    repl.command(f"{command} bad\x00name.al")
    assert "cannot" in err.getvalue()
    assert _alive(repl, out)


def test_repl_nul_byte_message_shows_no_nul(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    out, err = io.StringIO(), io.StringIO()
    _repl(out, err).command(":save bad\x00name.al")
    assert err.getvalue() == "cannot write 'bad\\0name.al': a file name cannot contain a NUL byte\n"


def test_repl_save_into_a_named_pipe_keeps_the_pipe(tmp_path):
    import stat
    import threading

    fifo = tmp_path / "pipe.al"
    os.mkfifo(fifo)
    received: list[bytes] = []

    def read() -> None:
        with open(fifo, "rb") as pipe:
            received.append(pipe.read())

    reader = threading.Thread(target=read, daemon=True)
    reader.start()
    out, err = io.StringIO(), io.StringIO()
    repl = _repl(out, err)
    repl.run("scalar s; s <- 2;")
    repl.command(f":save {fifo}")
    reader.join(timeout=30)
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)
    assert received == [b"scalar s; s <- 2;\n"]
    assert sorted(os.listdir(tmp_path)) == ["pipe.al"]
