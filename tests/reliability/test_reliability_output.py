"""Atomic output files (docs/commands.md): --csv, --html, --plot and `plan --json` are written
through a temporary file renamed over FILE only when the run succeeds. A run that fails
(statically or at run time) leaves an existing FILE byte for byte as it was and no temporary
file behind; a run that succeeds replaces it completely."""

from __future__ import annotations

import io
import os
import stat
import threading
from pathlib import Path

import pytest

from almove.cli import main

MOVE = "move barm to joints(10*deg, 45*deg, -180*deg, 0*deg, 45*deg, 0*deg) with duration = 1*seconds;\n"
OK = MOVE + 'print("done");\n'
STATIC = MOVE + "print(nosuch);\n"
RUNTIME = MOVE + 'print("before");\nprint(1/0);\n'
SENTINEL = b"SENTINEL: an older file that a failing run must leave alone\n" * 3

OPTIONS = {  # option: (command, file name, how a good file starts)
    "--csv": ("run", "out.csv", b"t,"),
    "--html": ("run", "out.html", None),
    "--plot": ("run", "out.png", b"\x89PNG"),
    "--json": ("plan", "out.json", b"{"),
}


def _run(directory: Path, option: str, source: str) -> tuple[int, Path, str]:
    command, name, _ = OPTIONS[option]
    (directory / "prog.al").write_text(source)
    target = directory / name
    out, err = io.StringIO(), io.StringIO()
    code = main([command, str(directory / "prog.al"), option, str(target)], stdout=out, stderr=err)
    return code, target, err.getvalue()


@pytest.mark.parametrize("option", sorted(OPTIONS))
@pytest.mark.parametrize("failure, code", [("static", 65), ("runtime", 70)])
def test_a_failing_run_leaves_the_file_as_it_was(tmp_path, option, failure, code):
    target = tmp_path / OPTIONS[option][1]
    target.write_bytes(SENTINEL)
    before = sorted(os.listdir(tmp_path))
    result, _, err = _run(tmp_path, option, STATIC if failure == "static" else RUNTIME)
    assert result == code, err
    assert "Traceback" not in err and ": error: " in err
    assert target.read_bytes() == SENTINEL
    assert sorted(os.listdir(tmp_path)) == sorted(set(before) | {"prog.al"})  # no temporary file


@pytest.mark.parametrize("option", sorted(OPTIONS))
def test_a_failing_run_creates_no_file(tmp_path, option):
    result, target, _ = _run(tmp_path, option, RUNTIME)
    assert result == 70
    assert not target.exists()
    assert sorted(os.listdir(tmp_path)) == ["prog.al"]


@pytest.mark.parametrize("option", sorted(OPTIONS))
def test_a_successful_run_replaces_the_file_completely(tmp_path, option):
    target = tmp_path / OPTIONS[option][1]
    target.write_bytes(SENTINEL * 100)  # longer than some outputs: nothing of it may remain
    os.chmod(target, 0o640)
    result, _, err = _run(tmp_path, option, OK)
    assert (result, err) == (0, "")
    data = target.read_bytes()
    assert b"SENTINEL" not in data
    start = OPTIONS[option][2]
    if start:
        assert data.startswith(start)
    else:
        assert b"<html" in data[:2000].lower()
    assert stat.S_IMODE(target.stat().st_mode) == 0o640  # the old file's permissions are kept
    assert sorted(os.listdir(tmp_path)) == sorted(["prog.al", target.name])


def test_a_failing_run_with_every_option_leaves_every_file(tmp_path):
    names = {"--csv": "a.csv", "--html": "a.html", "--plot": "a.png"}
    for name in names.values():
        (tmp_path / name).write_bytes(SENTINEL)
    (tmp_path / "prog.al").write_text(RUNTIME)
    args = [part for option, name in names.items() for part in (option, str(tmp_path / name))]
    out, err = io.StringIO(), io.StringIO()
    assert main(["run", str(tmp_path / "prog.al"), *args], stdout=out, stderr=err) == 70
    assert out.getvalue().endswith("before\n")
    for name in names.values():
        assert (tmp_path / name).read_bytes() == SENTINEL
    assert sorted(os.listdir(tmp_path)) == sorted(["prog.al", *names.values()])


def test_an_unwritable_output_is_exit_73_and_leaves_no_temporary_file(tmp_path):
    (tmp_path / "prog.al").write_text(OK)
    (tmp_path / "out.csv").mkdir()  # a directory where the file should go
    out, err = io.StringIO(), io.StringIO()
    assert main(["run", str(tmp_path / "prog.al"), "--csv", str(tmp_path / "out.csv")], stdout=out, stderr=err) == 73
    assert "Traceback" not in err.getvalue()
    assert sorted(os.listdir(tmp_path)) == ["out.csv", "prog.al"]


@pytest.mark.parametrize("where", ["missing_directory", "directory"])
def test_an_unwritable_output_names_the_file_asked_for(tmp_path, where):
    (tmp_path / "prog.al").write_text(OK)
    if where == "directory":
        target = tmp_path / "out.csv"
        target.mkdir()
    else:
        target = tmp_path / "no" / "such" / "out.csv"
    out, err = io.StringIO(), io.StringIO()
    assert main(["run", str(tmp_path / "prog.al"), "--csv", str(target)], stdout=out, stderr=err) == 73
    assert f"cannot write '{target}'" in err.getvalue()
    assert ".tmp" not in err.getvalue()


def read_fifo(fifo: Path) -> tuple[threading.Thread, list[bytes]]:
    """A reader at the other end of a named pipe (writing into one blocks until it is opened)."""
    received: list[bytes] = []

    def read() -> None:
        with open(fifo, "rb") as pipe:
            received.append(pipe.read())

    reader = threading.Thread(target=read, daemon=True)
    reader.start()
    return reader, received


@pytest.mark.parametrize("option", ["--csv", "--html"])
def test_output_into_a_named_pipe_keeps_the_pipe(tmp_path, option):
    """Not a regular file: written into directly, not replaced by the temporary file."""
    fifo = tmp_path / "pipe.out"
    os.mkfifo(fifo)
    (tmp_path / "prog.al").write_text(OK)
    reader, received = read_fifo(fifo)
    out, err = io.StringIO(), io.StringIO()
    assert main(["run", str(tmp_path / "prog.al"), option, str(fifo)], stdout=out, stderr=err) == 0, err.getvalue()
    reader.join(timeout=30)
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)
    assert received and received[0].lstrip().startswith(b"t," if option == "--csv" else b"<!DOCTYPE html>")
    assert sorted(os.listdir(tmp_path)) == ["pipe.out", "prog.al"]  # no temporary file


def test_a_failing_run_writes_nothing_into_a_named_pipe(tmp_path):
    fifo = tmp_path / "pipe.csv"
    os.mkfifo(fifo)
    (tmp_path / "prog.al").write_text(RUNTIME)
    out, err = io.StringIO(), io.StringIO()
    assert main(["run", str(tmp_path / "prog.al"), "--csv", str(fifo)], stdout=out, stderr=err) == 70
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)
