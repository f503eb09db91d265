"""The output contracts of DESIGN.md ("Command line"), through the command as a user runs it:
``almove run PROG.al --csv FILE`` and ``almove plan PROG.al --json FILE`` in a subprocess."""

from __future__ import annotations

import csv
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import almove

DEG = math.pi / 180


def almove_cmd(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "almove", *args], cwd=cwd, capture_output=True,
                          text=True, timeout=120)


def write(tmp_path: Path, text: str, name: str = "prog.al") -> Path:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def read_csv(path: Path) -> tuple[list[str], list[list[str]]]:
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def columns(header: list[str], rows: list[list[str]]) -> dict[str, np.ndarray]:
    data = np.array([[float(x) for x in r] for r in rows])
    return {name: data[:, i] for i, name in enumerate(header)}


def run_csv(tmp_path: Path, source: str, *extra: str) -> tuple[subprocess.CompletedProcess, list[str], list[list[str]]]:
    prog = write(tmp_path, source)
    out = tmp_path / "out.csv"
    result = almove_cmd("run", str(prog), "--csv", str(out), *extra)
    assert result.returncode == 0, result.stderr
    header, rows = read_csv(out)
    return result, header, rows


def arm_columns(arm: str, dof: int) -> list[str]:
    return ([f"{arm}.q{j}" for j in range(1, dof + 1)] + [f"{arm}.qd{j}" for j in range(1, dof + 1)]
            + [f"{arm}.qdd{j}" for j in range(1, dof + 1)] + [f"{arm}.{c}" for c in ("x", "y", "z", "rx", "ry", "rz", "hand")])


# Two arms declared in a non-alphabetical order, one with a capitalised name; a 0.333 s motion,
# a trapezoid back, then both arms in a cobegin, and a hand opening.
TWO_ARMS = """\
arm Zeta = planar2r(l1 = 50*cm, l2 = 30*cm) at frame(rot(zhat, 90*deg), vector(1, 2, 0)*m)
           from joints(0*deg, 90*deg);
arm Alpha = onelink from joints(0*deg);
print("start");
move zeta to joints(2*deg, 88*deg) with duration = 0.333*seconds;
move zeta to joints(0*deg, 90*deg) with profile = trapezoid;
cobegin
  move zeta to joints(10*deg, 80*deg);
  move alpha to joints(20*deg);
coend;
open hand(alpha) to 2*cm;
print("end");
"""


# --- CSV ---------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def two_arms_csv(tmp_path_factory) -> tuple[list[str], list[list[str]]]:
    """(header, rows) of ``almove run PROG.al --csv FILE`` on TWO_ARMS, run once for the tests
    that read it (none changes it); under xdist they share a worker (xdist_group)."""
    _, header, rows = run_csv(tmp_path_factory.mktemp("two_arms"), TWO_ARMS)
    return header, rows


TWO_ARMS_CSV = pytest.mark.xdist_group("test_outputs: two_arms_csv")


@TWO_ARMS_CSV
def test_csv_header_per_arm_in_declaration_order_lower_case(two_arms_csv):
    header, _ = two_arms_csv
    assert header == ["t"] + arm_columns("zeta", 2) + arm_columns("alpha", 1)


def test_csv_header_an_arm_declared_left(tmp_path):
    _, header, _ = run_csv(tmp_path, "arm Left = planar2r;\nmove left to joints(10*deg, 80*deg);\n")
    assert header[:2] == ["t", "left.q1"]
    assert header == ["t"] + arm_columns("left", 2)


def test_csv_header_of_the_default_arm(tmp_path):
    _, header, rows = run_csv(tmp_path, "move barm to joints(10*deg, 45*deg, -180*deg, 0*deg, 45*deg, 0*deg);\n")
    assert header == ["t"] + arm_columns("barm", 6)
    assert len(rows) > 2


@TWO_ARMS_CSV
def test_csv_time_strictly_increases_and_samples_each_motion(two_arms_csv):
    header, rows = two_arms_csv
    col = columns(header, rows)
    t = col["t"]
    assert t[0] == 0.0
    assert np.all(np.diff(t) > 0)
    # the first motion: 0, 0.01, ..., 0.33 and its exact end 0.333
    first = t[t <= 0.333 + 1e-12]
    np.testing.assert_allclose(first, np.append(np.arange(34) / 100, 0.333), rtol=0, atol=1e-12)
    assert 0.333 in t.tolist()  # the exact end, as a number
    # the trapezoid that follows is sampled from its own start: 0.333 + k/100 and its end
    plan = almove.Session().plan(TWO_ARMS)
    second = plan.motions[1]
    end2 = second.t0 + second.duration
    inside = t[(t >= second.t0 - 1e-12) & (t <= end2 + 1e-12)]
    count = int(math.floor(second.duration * 100 + 1e-9))
    expected = second.t0 + np.arange(count + 1) / 100
    if end2 - expected[-1] > 1e-9:
        expected = np.append(expected, end2)
    np.testing.assert_allclose(inside, expected, rtol=0, atol=1e-12)


@TWO_ARMS_CSV
def test_csv_one_row_where_one_motion_ends_and_the_next_begins(two_arms_csv):
    header, rows = two_arms_csv
    col = columns(header, rows)
    t = col["t"]
    at = np.flatnonzero(np.abs(t - 0.333) < 1e-9)
    assert len(at) == 1
    i = int(at[0])
    # the row holds the state of the motion that starts: the trapezoid back starts at
    # -amax (5 rad/s^2) on joint 1, where the cubic that ends has -6 d / T^2 = -1.89 rad/s^2
    plan = almove.Session().plan(TWO_ARMS)
    _, _, qdd_next = plan.motions[1].at(0.333)
    _, _, qdd_prev = plan.motions[0].segments[-1].at(0.333)
    assert col["zeta.qdd1"][i] == qdd_next[0, 0]
    assert col["zeta.qdd1"][i] != pytest.approx(qdd_prev[0, 0])
    assert col["zeta.q1"][i] == pytest.approx(2 * DEG, abs=1e-12)


@TWO_ARMS_CSV
def test_csv_numbers_round_trip_and_match_the_api(two_arms_csv):
    header, rows = two_arms_csv
    for row in rows:
        for text in row:
            assert repr(float(text)) == text  # Python's repr of the float: shortest round trip
    result = almove.Session().run(TWO_ARMS, rate=100.0)
    col = columns(header, rows)
    zeta, alpha = result.trajectories["zeta"], result.trajectories["alpha"]
    assert np.array_equal(col["t"], zeta.t)
    for arm, tr in (("zeta", zeta), ("alpha", alpha)):
        dof = tr.q.shape[1]
        for j in range(dof):
            assert np.array_equal(col[f"{arm}.q{j + 1}"], tr.q[:, j])
            assert np.array_equal(col[f"{arm}.qd{j + 1}"], tr.qd[:, j])
            assert np.array_equal(col[f"{arm}.qdd{j + 1}"], tr.qdd[:, j])
        for k, c in enumerate("xyz"):
            assert np.array_equal(col[f"{arm}.{c}"], tr.tool[:, k])
        assert np.array_equal(col[f"{arm}.hand"], tr.hand)


@TWO_ARMS_CSV
def test_csv_tool_columns_are_the_forward_kinematics(two_arms_csv):
    header, rows = two_arms_csv
    col = columns(header, rows)
    # planar2r, l1 = 0.5, l2 = 0.3, base at (1, 2, 0) turned 90 degrees about z
    q1, q2 = col["zeta.q1"], col["zeta.q2"]
    lx = 0.5 * np.cos(q1) + 0.3 * np.cos(q1 + q2)
    ly = 0.5 * np.sin(q1) + 0.3 * np.sin(q1 + q2)
    np.testing.assert_allclose(col["zeta.x"], 1.0 - ly, rtol=0, atol=1e-12)
    np.testing.assert_allclose(col["zeta.y"], 2.0 + lx, rtol=0, atol=1e-12)
    np.testing.assert_allclose(col["zeta.z"], 0.0, rtol=0, atol=1e-12)
    # onelink, l1 = 1 m at the station
    np.testing.assert_allclose(col["alpha.x"], np.cos(col["alpha.q1"]), rtol=0, atol=1e-12)
    np.testing.assert_allclose(col["alpha.y"], np.sin(col["alpha.q1"]), rtol=0, atol=1e-12)
    np.testing.assert_allclose(col["alpha.z"], 0.0, rtol=0, atol=1e-12)


@TWO_ARMS_CSV
def test_csv_orientation_columns_are_the_tool_rotation(two_arms_csv):
    header, rows = two_arms_csv
    col = columns(header, rows)
    assert header.index("zeta.rx") == header.index("zeta.z") + 1 and header.index("zeta.hand") == header.index("zeta.rz") + 1
    # planar arms turn about z only: the base's 90 degrees plus q1 + q2 (zeta), q1 (alpha)
    for arm, turn in (("zeta", np.pi / 2 + col["zeta.q1"] + col["zeta.q2"]), ("alpha", col["alpha.q1"])):
        np.testing.assert_allclose(col[f"{arm}.rx"], 0.0, rtol=0, atol=1e-12)
        np.testing.assert_allclose(col[f"{arm}.ry"], 0.0, rtol=0, atol=1e-12)
        np.testing.assert_allclose(col[f"{arm}.rz"], np.angle(np.exp(1j * turn)), rtol=0, atol=1e-12)


def test_tool_rotation_is_the_forward_kinematics_of_a_puma_even_at_a_half_turn():
    import pinocchio as pin

    # At joints(0, 45, -180, 0, -45, 0) the PUMA's tool is turned half a turn from the station's axes.
    result = almove.Session().run("units deg; move barm to joints(0, 45, -180, 0, -45, 0) with duration = 1*seconds;")
    tr = result.trajectories["barm"]
    from almove.kinematics.builtin import build_model
    from almove.kinematics.model import Kinematics

    kin = Kinematics(build_model("puma560"))
    rots, _ = kin.tool_poses(tr.q)
    angles = np.linalg.norm(tr.tool_rotation, axis=1)
    assert np.all(angles <= np.pi + 1e-12) and np.any(angles > np.pi - 1e-3)
    for turn, rot in zip(tr.tool_rotation, rots):
        np.testing.assert_allclose(pin.exp3(turn), rot, rtol=0, atol=1e-9)


@TWO_ARMS_CSV
def test_csv_hand_column(two_arms_csv):
    header, rows = two_arms_csv
    col = columns(header, rows)
    assert col["alpha.hand"][0] == 0.0 and col["alpha.hand"][-1] == pytest.approx(0.02, abs=1e-15)
    assert np.all(np.diff(col["alpha.hand"]) >= 0) and np.all(col["zeta.hand"] == 0.0)


@pytest.mark.parametrize("duration,expected", [(0.5, 501), (0.3333, 335), (0.001, 2), (0.0005, 2)])
def test_csv_rate_1000_sample_count(tmp_path, duration, expected):
    source = f"arm a = onelink;\nmove a to joints(0.000001*deg) with duration = {duration!r}*seconds;\n"
    _, header, rows = run_csv(tmp_path, source, "--rate", "1000")
    t = columns(header, rows)["t"]
    assert len(rows) == expected
    assert t[-1] == duration
    assert np.all(np.diff(t) > 0)
    np.testing.assert_allclose(t[:-1], np.arange(len(t) - 1) / 1000, rtol=0, atol=1e-12)


@TWO_ARMS_CSV
def test_csv_cobegin_arms_move_at_the_same_time(two_arms_csv):
    header, rows = two_arms_csv
    col = columns(header, rows)
    zeta_moving = np.abs(col["zeta.qd1"]) > 0
    alpha_moving = np.abs(col["alpha.qd1"]) > 0
    both = zeta_moving & alpha_moving
    assert both.sum() > 10  # the two motions overlap in time
    plan = almove.Session().plan(TWO_ARMS)
    z, a = plan.motions[2], plan.motions[3]
    assert {z.arm, a.arm} == {"zeta", "alpha"} and z.t0 == a.t0  # both start at the cobegin


def test_csv_signal_and_wait_order_the_branches(tmp_path):
    source = """\
arm l = planar2r;
arm r = onelink;
event e;
cobegin
  begin wait e; move r to joints(20*deg); end;
  begin move l to joints(20*deg, 70*deg); signal e; end;
coend;
"""
    _, header, rows = run_csv(tmp_path, source)
    col = columns(header, rows)
    t = col["t"]
    l_moving = t[np.abs(col["l.qd1"]) > 0]
    r_moving = t[np.abs(col["r.qd1"]) > 0]
    assert len(l_moving) and len(r_moving)
    assert r_moving.min() > l_moving.max()  # r waits for l's signal
    plan = almove.Session().plan(source)
    lm, rm = sorted(plan.motions, key=lambda m: m.t0)
    assert (lm.arm, rm.arm) == ("l", "r")
    assert rm.t0 == pytest.approx(lm.t0 + lm.duration, abs=1e-12)


# --- plan JSON ---------------------------------------------------------------------------

PLAN_PROGRAM = """\
arm a = onelink from joints(0*deg);
arm p = planar2r;
print("not printed by plan");
move a to joints(30*deg) with duration = 1*seconds;
move p to joints(10*deg, 80*deg) via joints(5*deg, 85*deg) with profile = cubic;
move a to joints(0*deg) via joints(10*deg), joints(20*deg) where duration = 1*seconds with profile = quintic;
"""


@pytest.fixture(scope="module")
def plan_json(tmp_path_factory) -> tuple[subprocess.CompletedProcess, str]:
    """``almove plan PROG.al --json FILE`` on PLAN_PROGRAM, run once: (the process, the JSON)."""
    tmp_path = tmp_path_factory.mktemp("plan_json")
    prog = write(tmp_path, PLAN_PROGRAM)
    out = tmp_path / "plan.json"
    result = almove_cmd("plan", str(prog), "--json", str(out))
    return result, out.read_text() if out.exists() else ""


PLAN_JSON = pytest.mark.xdist_group("test_outputs: plan_json")


@PLAN_JSON
def test_plan_json_fixed_keys(plan_json):
    result, text = plan_json
    assert result.returncode == 0, result.stderr
    assert "not printed by plan" not in result.stdout
    doc = json.loads(text)
    assert {"arms", "motions"} <= set(doc)
    arms = {a["name"]: a for a in doc["arms"]}
    assert [a["name"] for a in doc["arms"]] == ["a", "p"]
    assert (arms["a"]["model"], arms["a"]["dof"]) == ("onelink", 1)
    assert (arms["p"]["model"], arms["p"]["dof"]) == ("planar2r", 2)
    motions = doc["motions"]
    assert [m["line"] for m in motions] == [4, 5, 6]
    assert [m["arm"] for m in motions] == ["a", "p", "a"]
    assert [m["space"] for m in motions] == ["joint"] * 3
    assert [m["profile"] for m in motions] == ["spline", "cubic", "quintic"]
    for m in motions:
        assert {"line", "arm", "space", "profile", "t0", "duration", "segments"} <= set(m)
        dof = arms[m["arm"]]["dof"]
        for s in m["segments"]:
            assert {"t0", "duration", "profile", "q0", "q1", "qd0", "qd1"} <= set(s)
            assert s["profile"] == m["profile"]
            for key in ("q0", "q1", "qd0", "qd1"):
                assert isinstance(s[key], list) and len(s[key]) == dof
                assert all(isinstance(v, float) for v in s[key])
            assert isinstance(s["t0"], float) and isinstance(s["duration"], float)
    assert [len(m["segments"]) for m in motions] == [1, 2, 3]


@PLAN_JSON
def test_plan_json_numbers_are_si_and_t0_is_program_time(plan_json):
    result, text = plan_json
    assert result.returncode == 0, result.stderr
    m1, m2, m3 = json.loads(text)["motions"]
    assert m1["t0"] == 0.0 and m1["duration"] == 1.0
    assert m1["segments"][0]["q0"] == [0.0] and m1["segments"][0]["q1"] == pytest.approx([30 * DEG], abs=1e-15)
    assert m1["segments"][0]["qd0"] == [0.0] and m1["segments"][0]["qd1"] == pytest.approx([0.0], abs=1e-12)
    # p starts at its home joints(0, 90) degrees, after a's motion (one line of control)
    assert m2["t0"] == pytest.approx(1.0, abs=1e-12)
    assert m2["segments"][0]["q0"] == pytest.approx([0.0, 90 * DEG], abs=1e-15)
    assert m2["segments"][0]["q1"] == pytest.approx([5 * DEG, 85 * DEG], abs=1e-12)
    assert m2["segments"][1]["t0"] == pytest.approx(m2["t0"] + m2["segments"][0]["duration"], abs=1e-12)
    assert m3["t0"] == pytest.approx(m2["t0"] + m2["duration"], abs=1e-12)
    assert m3["segments"][1]["duration"] == pytest.approx(1.0, abs=1e-12)  # where duration
    for m in (m1, m2, m3):
        assert sum(s["duration"] for s in m["segments"]) == pytest.approx(m["duration"], rel=1e-12)


def test_plan_prints_the_table_not_the_program_output(tmp_path):
    prog = write(tmp_path, PLAN_PROGRAM)
    result = almove_cmd("plan", str(prog))
    assert result.returncode == 0
    lines = result.stdout.splitlines()
    assert lines[0].startswith("line 4: move a, joint space, spline, t0 0.000 s, duration 1.000 s")
    assert sum(1 for ln in lines if ln.startswith("line ")) == 3


# --- stdout: the program's output and the summary lines ----------------------------------


def test_summary_lines_unless_quiet(tmp_path):
    prog = write(tmp_path, TWO_ARMS)
    loud = almove_cmd("run", str(prog))
    quiet = almove_cmd("run", str(prog), "--quiet")
    assert loud.returncode == quiet.returncode == 0
    assert quiet.stdout == "start\nend\n"  # exactly what the program prints
    assert quiet.stdout == almove.Session().run(TWO_ARMS).output
    lines = loud.stdout.splitlines()
    assert lines[0] == "start" and lines[-1] == "end"
    summaries = lines[1:-1]
    assert summaries == [
        "move zeta (line 5): joint space, spline, 1 segment, 0.333 s",
        summaries[1],
        summaries[2],
        summaries[3],
    ]
    plan = almove.Session().plan(TWO_ARMS)
    for line, m in zip(summaries, plan.motions):
        assert line.startswith(f"move {m.arm} (line {m.line}): {m.space.value} space, {m.profile.value}, ")
        assert line.endswith(f"{m.duration:.3f} s") or f"{m.duration:.3f} s;" in line
    assert loud.stderr == quiet.stderr == ""


# --- a failing run writes nothing --------------------------------------------------------

FAILS_AFTER_A_MOTION = """\
arm a = onelink(vmax = 1*rad/seconds) from joints(0*deg);
print("first motion");
move a to joints(10*deg);
move a to joints(90*deg) with duration = 0.5*seconds;
print("not reached");
"""


def test_failed_run_leaves_an_existing_csv_unchanged(tmp_path):
    prog = write(tmp_path, FAILS_AFTER_A_MOTION)
    out = tmp_path / "out.csv"
    out.write_text("old,contents\n1,2\n")
    result = almove_cmd("run", str(prog), "--csv", str(out))
    assert result.returncode == 70
    assert "joint 1 of a would reach a velocity" in result.stderr
    assert result.stdout.startswith("first motion\n")
    assert "not reached" not in result.stdout
    assert out.read_text() == "old,contents\n1,2\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.csv", "prog.al"]  # no temporary left


def test_failed_run_creates_no_csv(tmp_path):
    prog = write(tmp_path, FAILS_AFTER_A_MOTION)
    out = tmp_path / "new.csv"
    result = almove_cmd("run", str(prog), "--csv", str(out))
    assert result.returncode == 70
    assert not out.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["prog.al"]


def test_failed_plan_leaves_an_existing_json_unchanged(tmp_path):
    prog = write(tmp_path, FAILS_AFTER_A_MOTION)
    out = tmp_path / "plan.json"
    out.write_text("{}\n")
    result = almove_cmd("plan", str(prog), "--json", str(out))
    assert result.returncode == 70
    assert out.read_text() == "{}\n"
    assert not (tmp_path / "other.json").exists()
    assert almove_cmd("plan", str(prog), "--json", str(tmp_path / "other.json")).returncode == 70
    assert not (tmp_path / "other.json").exists()


def test_csv_file_mode_follows_the_umask(tmp_path):
    import os
    prog = write(tmp_path, "arm a = onelink;\nmove a to joints(1*deg);\n")
    out = tmp_path / "out.csv"
    old = os.umask(0o022)
    try:
        result = subprocess.run([sys.executable, "-m", "almove", "run", str(prog), "--csv", str(out)],
                                capture_output=True, text=True, timeout=120)
    finally:
        os.umask(old)
    assert result.returncode == 0
    assert out.stat().st_mode & 0o777 == 0o644


# --- diagnostics of a motion that cannot be planned ---------------------------------------


def test_ik_error_names_the_arm_and_the_station_target(tmp_path):
    prog = write(tmp_path, """\
arm left = puma560;
arm right = puma560 at frame(nilrot, vector(1, 0, 0)*m);
frame f;
f <- frame(rot(xhat, 180*deg), vector(-3, 0, 0)*m);
move right to f;
""")
    result = almove_cmd("run", str(prog))
    assert result.returncode == 70
    first = result.stderr.splitlines()[0]
    assert "right" in first
    assert "[-3, 0, 0] m" in first
