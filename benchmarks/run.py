"""almove beside its Python peers on the same work, in one run; prints a table of ratios.

    python benchmarks/run.py            # the peers come from the `peers` extra: pip install '.[peers]'

Each time is the best of a few repetitions in this process, after one untimed warm-up, each
repetition starting right after a garbage collection; where
almove is compared with a peer, the two are timed in turn, round after round, so that load that
comes and goes on the machine weighs on both alike. almove is always driven through its public
API, ``almove.Session().run(...)``, so parsing, checking and planning are included. What is
measured (benchmarks/README.md says why each is set up this way):

1. joint-space sampling: a program that moves a PUMA 560 through 10 via points and back, 20
   times (500 s of motion at 1 kHz, limits checked), against Robotics Toolbox's ``mstraj`` on
   the same segment times and sample count; one long quintic against ``jtraj``;
2. Cartesian lines with IK at every sample: the PUMA 560 (closed form) against ``ikine_a`` and
   ``ikine_LM``, and a six-joint arm read from a URDF (numeric IK) against a plain Pinocchio
   damped-least-squares loop;
3. minimum time through the 10 via points under 2 rad/s and 5 rad/s^2 against TOPP-RA, and
   of 10 rest-to-rest moves between them against Ruckig; the free and time-optimal durations of
   random Cartesian via paths on the PUMA 560, UR5 and Panda against TOPP-RA on the same joint
   path;
4. compile latency of a 200-statement program, and ``almove check`` of the tour (wall time of
   the command);
5. peak memory (tracemalloc) of a 10-minute program at 1 kHz, written as CSV, beside its time
   (timed in a run of its own: tracemalloc slows every allocation).

Last, the peers' figures against those the goals were set beside give this machine's speed now,
and the goals in absolute units at that speed.

Every almove result is checked sample by sample against the arm's limits
(almove.execution.validate), outside the timing.
"""

from __future__ import annotations

import gc
import math
import os
import statistics
import subprocess
import sys
import time
import tracemalloc
from pathlib import Path

import numpy as np

import almove
from almove.execution.validate import validate
from almove.output.csv import write_csv

HERE = Path(__file__).resolve().parent
RATE = 1000.0  # [Hz]
HOME = np.radians([0, 45, -180, 0, 45, 0])
VIAS = np.radians([[10, 50, -150, 10, 40, 10], [20, 60, -140, 20, 30, 20], [30, 40, -160, 0, 50, -10],
                   [15, 55, -130, -20, 35, 30], [-10, 45, -170, 10, 60, 0], [0, 70, -150, 30, 20, -20],
                   [25, 35, -120, -10, 45, 10], [-20, 50, -140, 0, 30, 40], [5, 65, -160, 20, 50, -30],
                   [10, 45, -180, 0, 45, 0]])


#: The peers' figures the performance goals were set beside (issue 7, on the project's 2-core
#: machine), per second. Against the peers measured here they tell how fast this machine is
#: now: the goals in absolute units (ms, s, samples/s) hold at that reference speed.
REFERENCE = {"mstraj": 2.0e6, "jtraj": 1.4e8, "ikine_a": 3.7e3, "ikine_LM": 640.0,
             "a Pinocchio DLS loop": math.sqrt(27_000 * 47_000)}
measured: dict[str, float] = {}  # the peers' figures in this run


def best(fn, repeats: int = 5):
    """(the shortest of ``repeats`` wall times [s], the last result), after one untimed call
    that warms caches and lazy imports up (for almove and the peers alike)."""
    times, value = [], fn()
    for _ in range(repeats):
        gc.collect()  # each repetition starts with no collection pending
        start = time.perf_counter()
        value = fn()
        times.append(time.perf_counter() - start)
    return min(times), value


def paired(ours, theirs, rounds: int = 5):
    """(almove's best time, the peer's best time, almove's last result, the peer's): the two
    timed in turn, round after round (each going first every other round), after one untimed
    call of each, so that load that comes and goes on the machine weighs on both alike."""
    fns = (ours, theirs)
    results = [fn() for fn in fns]
    times: tuple[list[float], list[float]] = ([], [])
    for round_ in range(rounds):
        for i in (0, 1) if round_ % 2 == 0 else (1, 0):
            gc.collect()  # each call starts with no collection pending
            start = time.perf_counter()
            results[i] = fns[i]()
            times[i].append(time.perf_counter() - start)
    return min(times[0]), min(times[1]), results[0], results[1]


def joints(q) -> str:
    return f"joints({', '.join(f'{v:.9f}*rad' for v in q)})"


def peer(name: str):
    """The peer's module, or None when the `peers` extra is not installed."""
    try:
        return __import__(name)
    except ImportError:
        return None


def checked(session: almove.Session, result) -> str:
    violations = validate(result.trajectories, session.models)
    return "limits held" if not violations else f"{len(violations)} limit violations"


# --- 1. joint-space sampling ------------------------------------------------------------------


def through_vias(repeats: int, duration: float) -> str:
    points = "\n".join(f"v{i} <- {joints(q)};" for i, q in enumerate(VIAS))
    names = ", ".join(f"v{i}" for i in range(len(VIAS) - 1))
    return (f"joints {', '.join(f'v{i}' for i in range(len(VIAS)))}, home;\n{points}\nhome <- {joints(HOME)};\n"
            f"move barm to home;\nscalar i;\nfor i <- 1 step 1 until {repeats} do begin\n"
            f"  move barm to v{len(VIAS) - 1} via {names} with duration = {duration}*seconds;\n"
            f"  move barm to home with duration = 5*seconds;\nend;\n")


def sampled(source: str, arm: str = "barm"):
    """Run ``source``: (the session, its result, the arm's trajectory), every sample taken."""
    session = almove.Session()
    result = session.run(source, rate=RATE)
    return session, result, result.trajectories[arm]  # q, qd and qdd of every sample


def bench_joint_sampling(rows: list) -> None:
    program = through_vias(20, 20.0)
    rtb = peer("roboticstoolbox")
    if rtb is None:
        seconds, (session, result, trajectory) = best(lambda: sampled(program))
        label = f"joint-space sampling, 1 kHz ({len(trajectory.t):,} samples, {checked(session, result)})"
        rows.append((label, f"{trajectory.q.size / seconds:.3g} joint-samples/s", "mstraj: not installed", ""))
        return
    plan = almove.Session().plan(program)  # mstraj gets the segment times almove plans
    segments = [s for m in plan.motions for s in m.segments if s.duration > 0]
    via = np.array([s.via for s in segments])
    tsegment = [s.duration for s in segments]
    seconds, peer_seconds, (session, result, trajectory), traj = paired(
        lambda: sampled(program), lambda: rtb.mstraj(via, dt=1 / RATE, tacc=0.2, tsegment=tsegment, q0=HOME), 3)
    ours = trajectory.q.size / seconds
    label = f"joint-space sampling, 1 kHz ({len(trajectory.t):,} samples, {checked(session, result)})"
    theirs = measured["mstraj"] = traj.q.size / peer_seconds
    vmax = session.arms["barm"].model.vmax
    rates = np.abs(np.diff(traj.q, axis=0)) * RATE
    over = float(np.max(rates / vmax)) - 1.0
    miss = max(float(np.min(np.max(np.abs(traj.q - p), axis=1))) for p in via)
    rows.append((label, f"{ours:.3g} joint-samples/s",
                 f"mstraj {theirs:.3g} ({len(traj.q):,} samples; velocity {over:+.0%} of the limit, "
                 f"via points missed by up to {miss:.3f} rad)", f"{ours / theirs:.1f}x"))

    quintic = f"move barm to {joints(VIAS[0])} with profile = quintic with duration = 500*seconds;\n"
    seconds, (session, result, trajectory) = best(lambda: sampled(quintic))
    ours = trajectory.q.size / seconds
    t = trajectory.t - trajectory.t[0]
    start = result.plan.motions[0].segments[0].q0
    peer_seconds, traj = best(lambda: rtb.jtraj(start, VIAS[0], t), 3)
    theirs = measured["jtraj"] = traj.q.size / peer_seconds
    rows.append((f"one quintic, 500 s at 1 kHz ({checked(session, result)})", f"{ours:.3g} joint-samples/s",
                 f"jtraj {theirs:.3g}", f"{ours / theirs:.2f}x"))


# --- 2. Cartesian lines, IK per sample ---------------------------------------------------------


def lines(arm: str, count: int) -> str:
    """``count`` lines of 1000 samples at 1 kHz, 20 cm there and back."""
    return (f"frame f; f <- {arm};\n" +
            f"move {arm} to f + 20*cm*yhat linearly with duration = 0.999*seconds;\n"
            f"move {arm} to f linearly with duration = 0.999*seconds;\n" * (count // 2))


def bench_cartesian(rows: list) -> None:
    program = lines("barm", 10)
    rtb, sm = peer("roboticstoolbox"), peer("spatialmath")
    if rtb is None or sm is None:
        seconds, (session, result, trajectory) = best(lambda: sampled(program))
        label = f"Cartesian lines, IK per sample, puma560 ({checked(session, result)})"
        rows.append((label, f"{len(trajectory.t) / seconds:.3g} samples/s", "ikine: not installed", ""))
    else:
        robot = rtb.models.DH.Puma560()
        start = robot.fkine(HOME)
        poses = [sm.SE3(0, 0.2 * s, 0) * start for s in np.linspace(0, 1, 1000)]
        seconds, a_seconds, (session, result, trajectory), _ = paired(
            lambda: sampled(program), lambda: [robot.ikine_a(p) for p in poses])
        ours = len(trajectory.t) / seconds
        label = f"Cartesian lines, IK per sample, puma560 ({checked(session, result)})"
        lm_seconds, _ = best(lambda: [robot.ikine_LM(p, q0=HOME) for p in poses[:200]], 1)
        ikine_a, ikine_lm = measured["ikine_a"], measured["ikine_LM"] = len(poses) / a_seconds, 200 / lm_seconds
        rows.append((label, f"{ours:.3g} samples/s", f"ikine_a {ikine_a:.3g}, ikine_LM {ikine_lm:.3g}",
                     f"{ours / ikine_a:.1f}x, {ours / ikine_lm:.0f}x"))

    urdf = HERE / "ur5_dh.urdf"
    start = np.radians([0, -90, 90, -90, -90, 0])
    source = f'arm u = urdf("{urdf}", tip = "tool0") from {joints(start)};\n' + lines("u", 10)
    loop, count = plain_dls_loop(urdf, start)
    seconds, peer_seconds, (session, result, trajectory), _ = paired(lambda: sampled(source, "u"), loop)
    ours = len(trajectory.t) / seconds
    theirs = measured["a Pinocchio DLS loop"] = count / peer_seconds
    rows.append((f"Cartesian lines, numeric IK, URDF arm ({checked(session, result)})", f"{ours:.3g} samples/s",
                 f"a Pinocchio DLS loop {theirs:.3g}", f"{ours / theirs:.1f}x"))


def plain_dls_loop(urdf: Path, q0: np.ndarray):
    """The loop a user would write with Pinocchio alone, and the samples it solves: each sample
    of a 20 cm line solved by damped least squares from the previous solution, to 1e-10."""
    import pinocchio as pin

    model = pin.buildModelFromUrdf(str(urdf))
    data = model.createData()
    tool = model.getFrameId("tool0")
    pin.framesForwardKinematics(model, data, q0)
    start = pin.SE3(data.oMf[tool])
    targets = [pin.SE3(start.rotation, start.translation + np.array([0, 0.2 * s, 0])) for s in np.linspace(0, 1, 1000)]

    def solve_all():
        q = q0.copy()
        for target in targets:
            for _ in range(50):
                pin.framesForwardKinematics(model, data, q)
                error = pin.log6(data.oMf[tool].actInv(target)).vector
                if np.linalg.norm(error) < 1e-10:
                    break
                jac = pin.computeFrameJacobian(model, data, q, tool, pin.ReferenceFrame.LOCAL)
                q = q + jac.T @ np.linalg.solve(jac @ jac.T + 1e-6 * np.eye(6), error)
        return q

    return solve_all, len(targets)


# --- 3. minimum time --------------------------------------------------------------------------


def bench_minimum_time(rows: list) -> None:
    arm = "arm m = puma560(vmax = 2*rad/seconds, amax = 5*rad/seconds^2) from " + joints(HOME) + ";\n"
    vias = ", ".join(joints(q) for q in VIAS[:-1])
    toppra = minimum_time_toppra()
    for profile in ("spline", "lspb"):
        source = arm + f"move m to {joints(VIAS[-1])} via {vias} with profile = {profile};\n"
        seconds, (session, result, _) = best(lambda: sampled(source, "m"))
        duration = result.plan.motions[-1].duration
        label = f"minimum time, 10 vias, 2 rad/s, 5 rad/s^2, {profile} ({checked(session, result)})"
        if toppra is None:
            rows.append((label, f"{duration:.3f} s (planned in {seconds * 1000:.0f} ms)", "TOPP-RA: not installed", ""))
        else:
            rows.append((label, f"{duration:.3f} s (planned in {seconds * 1000:.0f} ms)", f"TOPP-RA {toppra:.3f} s",
                         f"{duration / toppra:.3f}x the time"))


def bench_point_to_point(rows: list) -> None:
    """Rest to rest from each of the 10 points to the next, one move each, against Ruckig's
    time-optimal trajectories (infinite jerk: acceleration-limited, like almove's profiles)."""
    arm = "arm m = puma560(vmax = 2*rad/seconds, amax = 5*rad/seconds^2) from " + joints(HOME) + ";\n"
    ruckig = peer("ruckig")
    theirs = None
    if ruckig is not None:
        def optimum(a, b) -> float:
            inp = ruckig.InputParameter(6)
            inp.current_position, inp.target_position = list(a), list(b)
            inp.max_velocity, inp.max_acceleration, inp.max_jerk = [2.0] * 6, [5.0] * 6, [math.inf] * 6
            trajectory = ruckig.Trajectory(6)
            ruckig.Ruckig(6).calculate(inp, trajectory)
            return trajectory.duration

        theirs = sum(optimum(a, b) for a, b in zip(np.vstack([HOME, VIAS[:-1]]), VIAS))
    for profile in ("trapezoid", "cubic"):
        source = arm + "".join(f"move m to {joints(q)} with profile = {profile};\n" for q in VIAS)
        seconds, (session, result, _) = best(lambda: sampled(source, "m"))
        duration = sum(m.duration for m in result.plan.motions)
        label = f"minimum time, 10 moves rest to rest, {profile} ({checked(session, result)})"
        ours = f"{duration:.3f} s in all (run in {seconds * 1000:.0f} ms)"
        if theirs is None:
            rows.append((label, ours, "Ruckig: not installed", ""))
        else:
            rows.append((label, ours, f"Ruckig {theirs:.3f} s", f"{duration / theirs:.3f}x the time"))


def minimum_time_toppra() -> float | None:
    ta = peer("toppra")
    if ta is None:
        return None
    import toppra.algorithm
    import toppra.constraint

    ta.setup_logging("WARNING")
    waypoints = np.vstack([HOME, VIAS])
    path = ta.SplineInterpolator(np.linspace(0, 1, len(waypoints)), waypoints)
    limits = [toppra.constraint.JointVelocityConstraint(np.tile([[-2.0, 2.0]], (6, 1))),
              toppra.constraint.JointAccelerationConstraint(np.tile([[-5.0, 5.0]], (6, 1)))]
    solver = toppra.algorithm.TOPPRA(limits, path, gridpoints=np.linspace(0, 1, 2001),
                                     parametrizer="ParametrizeConstAccel")
    return float(solver.compute_trajectory().duration)


def bench_cartesian_timing(rows: list, count: int = 8) -> None:
    """Free and time-optimal durations of random Cartesian via paths (2 to 4 segments, points up
    to 15 cm from the tool in each axis) against TOPP-RA's minimum on the joint path almove runs
    (its samples at 1 kHz, parametrised by their length in joint space)."""
    ta = peer("toppra")
    if ta is None:
        rows.append(("Cartesian via paths, free time", "", "TOPP-RA: not installed", ""))
        return
    import toppra.algorithm
    import toppra.constraint

    ta.setup_logging("WARNING")
    rng = np.random.default_rng(2026)
    ratios: dict[str, list[float]] = {"lspb": [], "time_optimal": []}
    for robot in ("puma560", "ur5", "panda"):
        for _ in range(count):
            n = int(rng.integers(2, 5))
            offsets = rng.uniform(-0.15, 0.15, (n, 3))
            names = [f"p{i}" for i in range(n)]
            source = f"frame {', '.join(names)};\n" + "".join(
                f"{name} <- barm + vector({x:.4f}, {y:.4f}, {z:.4f})*m;\n" for name, (x, y, z) in zip(names, offsets))
            source += f"move barm to {names[-1]} via {', '.join(names[:-1])} linearly with profile = {{}};"
            for profile, out in ratios.items():
                session = almove.Session(robot=robot)
                result = session.run(source.format(profile), rate=RATE)
                motion, trajectory = result.plan.motions[-1], result.trajectories["barm"]
                inside = trajectory.t >= motion.t0
                q = trajectory.q[inside]
                steps = np.linalg.norm(np.diff(q, axis=0), axis=1)
                q = q[np.concatenate([[True], steps > 1e-12])]
                s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(q, axis=0), axis=1))])
                arm = session.models["barm"]
                limits = [toppra.constraint.JointVelocityConstraint(np.stack([-arm.vmax, arm.vmax], axis=1)),
                          toppra.constraint.JointAccelerationConstraint(np.stack([-arm.amax, arm.amax], axis=1))]
                solver = toppra.algorithm.TOPPRA(limits, ta.SplineInterpolator(s, q), gridpoints=np.linspace(0, s[-1], 2001))
                out.append(motion.duration / solver.compute_trajectory().duration)
    for profile, label in (("lspb", "free time (the default law)"), ("time_optimal", "with profile = time_optimal")):
        values = ratios[profile]
        rows.append((f"Cartesian via paths, {label}, {len(values)} paths on 3 arms", "",
                     "TOPP-RA on the same joint path",
                     f"median {statistics.median(values):.3f}x, {min(values):.3f}x-{max(values):.3f}x"))


# --- 4. compile latency -----------------------------------------------------------------------


def bench_compile(rows: list) -> None:
    moves = "\n".join(f"move barm to joints({10 + i % 20}*deg, 45*deg, -170*deg, 0*deg, {30 + i % 15}*deg, 0*deg);"
                      for i in range(200))
    seconds, _ = best(lambda: almove.Session().plan(moves))
    rows.append(("compile latency, 200 move statements", f"{seconds / 200 * 1000:.3f} ms per statement", "", ""))
    tour = HERE.parent / "programs" / "tour.al"
    seconds, _ = best(lambda: subprocess.run([sys.executable, "-m", "almove", "check", str(tour)], check=True,
                                             capture_output=True))
    rows.append(("`almove check programs/tour.al`, wall", f"{seconds:.2f} s", "", ""))


# --- 5. memory --------------------------------------------------------------------------------


def bench_memory(rows: list) -> None:
    source = through_vias(24, 20.0)  # 24 x 25 s = 10 minutes

    def run_to_csv():
        result = almove.Session().run(source, rate=RATE)
        with open(os.devnull, "w") as out:
            write_csv(out, result.trajectories)
        return result

    start = time.perf_counter()
    run_to_csv()
    seconds = time.perf_counter() - start  # without tracemalloc, which slows every allocation
    tracemalloc.start()
    result = run_to_csv()
    _, streamed = tracemalloc.get_traced_memory()
    tracemalloc.reset_peak()
    trajectory = result.trajectories["barm"]
    _, whole = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    minutes = (trajectory.t[-1] - trajectory.t[0]) / 60
    rows.append((f"memory, {minutes:.0f} min at 1 kHz ({len(trajectory.t):,} samples)",
                 f"peak {streamed / 2**20:.0f} MiB run + CSV in {seconds:.1f} s; "
                 f"{whole / 2**20:.0f} MiB to hold the trajectory whole", "", ""))


def main() -> None:
    rows: list = []
    for bench in (bench_joint_sampling, bench_cartesian, bench_cartesian_timing, bench_minimum_time,
                  bench_point_to_point, bench_compile, bench_memory):
        bench(rows)
    header = ("work", "almove", "peer", "almove / peer")
    widths = [max(len(r[i]) for r in rows + [header]) for i in range(4)]
    for row in [header, tuple("-" * w for w in widths), *rows]:
        print("  ".join(cell.ljust(w) for cell, w in zip(row, widths)).rstrip())
    print(machine_speed())


def machine_speed() -> str:
    """This machine's speed now against the one the goals were set on, from the peers: the
    geometric mean of their figures here over their reference figures."""
    ratios = {name: measured[name] / REFERENCE[name] for name in REFERENCE if name in measured}
    if not ratios:
        return "machine speed: no peer was measured (pip install '.[peers]')"
    speed = statistics.geometric_mean(ratios.values())
    each = ", ".join(f"{name} {r:.2f}x" for name, r in ratios.items())
    return (f"machine speed: the peers ran at {speed:.2f}x the speed of the reference figures ({each}); "
            f"at this speed the absolute goals read: compile at most {2 / speed:.1f} ms per statement, "
            f"`almove check` under {0.5 / speed:.2f} s, numeric IK at least {30_000 * speed:,.0f} samples/s")


if __name__ == "__main__":
    main()
