"""``Recording``: the run's trajectories sampled lazily, or block by block for streamed output.

Blocks of any size, concatenated, are the whole trajectory bit for bit; a recording is a
snapshot (a session that runs on, as the REPL does, leaves it as it was); and ``--csv`` writes
exactly the samples of ``result.trajectories`` (Python's float repr round-trips)."""

from __future__ import annotations

import csv
import io
import subprocess
import sys

import numpy as np
import pytest

import almove
from almove.execution.trajectory import Recording
from almove.output import csv as csv_output

# Two arms in a cobegin (the PUMA's barm and a planar arm), pauses, hand moves on both, a
# Cartesian line, and multi-piece profiles afterwards.
PROGRAM = """\
arm left = planar2r(l1 = 50*cm, l2 = 40*cm) at frame(nilrot, vector(-60, 0, 0)*cm) from joints(0*deg, 90*deg);
frame pick, place;
pick <- frame(rot(xhat, 180*deg), vector(50, -20, 30)*cm);
place <- frame(rot(xhat, 180*deg), vector(50, 20, 30)*cm);
cobegin
  begin
    move barm to pick;
    open bhand to 4*cm;
    pause 0.25*seconds;
    move barm to place linearly with duration = 1.5*seconds;
    close bhand to 1*cm;
  end;
  begin
    move left to joints(60*deg, -30*deg) with duration = 2*seconds;
    pause 0.3*seconds;
    open hand(left) to 3*cm;
    move left to joints(0*deg, 90*deg) with profile = lspb;
  end
coend;
pause 0.1*seconds;
move left to joints(10*deg, 80*deg) with profile = trapezoid;
"""
MORE = """\
move barm to joints(10*deg, 45*deg, -170*deg, 0*deg, 45*deg, 0*deg);
open bhand to 2*cm;
move left to joints(30*deg, 30*deg);
close hand(left) to 0*cm;
"""
FIELDS = ("t", "q", "qd", "qdd", "hand", "tool")


@pytest.fixture(scope="module")
def reference() -> Recording:
    recording = almove.Session().run(PROGRAM).trajectories
    assert isinstance(recording, Recording)
    assert list(recording) == ["left", "barm"]  # in the order the arms came to exist
    return recording


def snapshot(recording: Recording) -> dict[str, dict[str, np.ndarray]]:
    return {name: {f: getattr(recording[name], f).copy() for f in FIELDS} for name in recording}


def assert_same(recording: Recording, expected: dict[str, dict[str, np.ndarray]]) -> None:
    assert list(recording) == list(expected)
    for name in expected:
        for f in FIELDS:
            np.testing.assert_array_equal(getattr(recording[name], f), expected[name][f], err_msg=f"{name}.{f}")


def test_the_program_exercises_what_blocks_must_stitch(reference):
    spaces = {m.space.value for m in almove.Session().plan(PROGRAM).motions}
    assert spaces == {"joint", "cartesian"}
    for name in reference:
        assert reference[name].hand.max() > 0  # both hands moved
        assert np.all(np.diff(reference[name].t) > 0)


@pytest.mark.parametrize("fresh", [True, False], ids=["blocks-first", "whole-first"])
@pytest.mark.parametrize("size", [1, 7, 64, 255, 10_000])
def test_blocks_concatenated_are_the_whole_trajectory(reference, size, fresh):
    expected = snapshot(reference)
    n = len(reference.t)
    recording = almove.Session().run(PROGRAM).trajectories if fresh else reference
    blocks = list(recording.blocks(size))
    assert len(blocks) == -(-n // size)
    assert all(list(b) == list(expected) for b in blocks)
    for name in expected:
        for f in FIELDS:
            joined = np.concatenate([getattr(b[name], f) for b in blocks])
            np.testing.assert_array_equal(joined, expected[name][f], err_msg=f"{name}.{f}, blocks of {size}")


def test_blocks_of_the_size_less_one_split_at_the_last_sample(reference):
    n = len(reference.t)
    blocks = list(reference.blocks(n - 1))
    assert [len(b["barm"]) for b in blocks] == [n - 1, 1]
    np.testing.assert_array_equal(blocks[1]["left"].q[0], reference["left"].q[-1])


@pytest.mark.parametrize("touched", [False, True], ids=["unsampled", "sampled"])
def test_a_recording_does_not_change_when_the_session_runs_on(reference, touched):
    """REPL-like: the first run's result is sampled before or after the session runs more."""
    session = almove.Session()
    first = session.run(PROGRAM).trajectories
    if touched:
        _ = [first[name].q for name in first]
    second = session.run(MORE).trajectories
    session.run(MORE)
    assert len(second.t) > len(first.t)  # the session's timeline did go on
    expected = snapshot(reference)
    assert_same(first, expected)
    for name in expected:
        for f in FIELDS:
            joined = np.concatenate([getattr(b[name], f) for b in first.blocks(50)])
            np.testing.assert_array_equal(joined, expected[name][f])


def parse(text: str) -> tuple[list[str], np.ndarray]:
    rows = list(csv.reader(io.StringIO(text)))
    return rows[0], np.array([[float(x) for x in row] for row in rows[1:]])


def whole(recording: Recording) -> np.ndarray:
    """The CSV's columns, from the whole trajectories at once."""
    parts = [recording.t[:, None]]
    for name in recording:
        tr = recording[name]
        parts += [tr.q, tr.qd, tr.qdd, tr.tool, tr.tool_rotation, tr.hand[:, None]]
    return np.hstack(parts)


@pytest.mark.parametrize("block", [1, 100, csv_output.BLOCK])
def test_csv_equals_the_whole_trajectory_written_at_once(reference, monkeypatch, block):
    monkeypatch.setattr(csv_output, "BLOCK", block)
    out = io.StringIO()
    csv_output.write_csv(out, almove.Session().run(PROGRAM).trajectories)
    header, data = parse(out.getvalue())
    assert header == csv_output.header(reference)
    np.testing.assert_array_equal(data, whole(reference))  # float(repr(x)) == x


def test_csv_command_equals_the_sessions_trajectories(tmp_path):
    """``almove run --csv`` at 1 kHz: more rows than one block of BLOCK, parsed back exactly."""
    program = tmp_path / "prog.al"
    program.write_text(PROGRAM, encoding="utf-8")
    out = tmp_path / "out.csv"
    done = subprocess.run([sys.executable, "-m", "almove", "run", str(program), "--rate", "1000",
                           "--csv", str(out), "--quiet"], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    header, data = parse(out.read_text())
    recording = almove.Session().run(PROGRAM, rate=1000.0).trajectories
    assert len(recording.t) > csv_output.BLOCK
    assert header == csv_output.header(recording)
    # Another process computes the same trajectory; its last bits may differ where numpy's
    # vectorised kernels round differently (memory alignment), so the two runs agree to 1e-12.
    np.testing.assert_allclose(data, whole(recording), rtol=1e-12, atol=1e-15)
    # and the file holds its own run exactly: every number round-trips
    buffer = io.StringIO()
    csv_output.write_csv(buffer, recording)
    np.testing.assert_array_equal(parse(buffer.getvalue())[1], whole(recording))
