"""The ``almove`` command: argument handling and rendering over :class:`almove.Session`.

Exit status (LANGUAGE.md section 7): 0 success, 2 usage, 65 static error, 66 missing input
file, 70 runtime error. stdout carries exactly what the program prints; diagnostics go to
stderr as ``FILE:LINE:COL: error: ...`` with the source line and a caret.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
from pathlib import Path
from typing import TextIO

from . import __version__
from .errors import EXIT_NOINPUT, EXIT_OK, EXIT_USAGE, AlmoveError, render_diagnostic
from .interp import DEFAULT_MAX_STEPS
from .kinematics.catalog import BUILTIN_MODELS

EXIT_CANTCREAT = 73  # sysexits EX_CANTCREAT: an output file cannot be written


def _positive_rate(text: str) -> float:
    try:
        rate = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not math.isfinite(rate) or rate <= 0:
        raise argparse.ArgumentTypeError(f"the rate must be a positive number of samples per "
                                         f"second, not {text}")
    from .interp.session import MAX_RATE

    if rate > MAX_RATE:
        raise argparse.ArgumentTypeError(f"the rate must be at most {MAX_RATE:,.0f} samples per second, "
                                         f"not {text}")
    return rate


def _positive_int(text: str) -> int:
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a whole number: {text!r}") from None
    if n <= 0:
        raise argparse.ArgumentTypeError(f"must be at least 1, not {n}")
    return n


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="almove", description="Run, check and test AL robot motion programs.")
    parser.add_argument("--version", action="version", version=f"almove {__version__}")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)

    run = commands.add_parser("run", help="run a program")
    run.add_argument("program", metavar="PROGRAM.al")
    _robot_option(run)
    run.add_argument("--rate", type=_positive_rate, default=100.0, metavar="HZ",
                     help="path-update rate in samples per second (default 100)")
    run.add_argument("--quiet", action="store_true", help="no per-motion summary lines")
    run.add_argument("--max-steps", type=_positive_int, default=DEFAULT_MAX_STEPS, metavar="N",
                     help="stop with an error after N statements (default 1,000,000)")
    run.add_argument("--csv", metavar="FILE", help="write every sample of every arm as CSV")
    run.add_argument("--plot", metavar="FILE.png", help="plot q, qd, qdd of every joint and the tool path")
    run.add_argument("--html", metavar="FILE.html",
                     help="write the run as one self-contained HTML page: the arms animated in meshcat")
    run.add_argument("--view", action="store_true",
                     help="serve meshcat's live viewer on 127.0.0.1 and play the run (until interrupted)")

    plan = commands.add_parser("plan", help="compile a program's motions and print the plan (no sampling)")
    plan.add_argument("program", metavar="PROGRAM.al")
    _robot_option(plan)
    plan.add_argument("--json", metavar="FILE", help="also write the plan as JSON")
    plan.add_argument("--max-steps", type=_positive_int, default=DEFAULT_MAX_STEPS, metavar="N")

    check = commands.add_parser("check", help="parse and check programs without running them")
    check.add_argument("programs", nargs="+", metavar="PROGRAM.al")
    _robot_option(check)

    test = commands.add_parser("test", help="compare programs' output with their .golden files")
    test.add_argument("paths", nargs="*", default=["."], metavar="PATH",
                      help=".al files or directories to search (default: the current directory)")
    test.add_argument("--update", action="store_true", help="rewrite the golden files")

    repl = commands.add_parser("repl", help="an interactive session")
    repl.add_argument("--max-steps", type=_positive_int, default=DEFAULT_MAX_STEPS, metavar="N")
    repl.add_argument("--view", action="store_true", help="keep meshcat's live viewer in step with each input")
    _robot_option(repl)

    commands.add_parser("robots", help="the built-in models: joints, types, limits, home pose")
    return parser


#: The built-in model names, from the catalog: argument parsing builds no model.
ROBOTS = tuple(BUILTIN_MODELS)


def _robot_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--robot", choices=ROBOTS, type=str.lower, default="puma560", metavar="MODEL",
                        help="the model of the default arm barm (default puma560; one of "
                             + ", ".join(ROBOTS) + ")")


def read_program(path: str, stderr: TextIO) -> bytes | None:
    try:
        return Path(path).read_bytes()
    except FileNotFoundError:
        stderr.write(f"almove: error: cannot open '{path}': no such file\n")
    except IsADirectoryError:
        stderr.write(f"almove: error: cannot open '{path}': it is a directory\n")
    except OSError as e:
        stderr.write(f"almove: error: cannot read '{path}': {e.strerror}\n")
    return None


def run_program(path: str, stdout: TextIO, stderr: TextIO, *, display_name: str | None = None,
                rate: float = 100.0, max_steps: int = DEFAULT_MAX_STEPS, robot: str = "puma560",
                quiet: bool = False, csv: str | None = None, plan_only: bool = False,
                json_file: str | None = None, plot: str | None = None, html: str | None = None,
                view: bool = False) -> int:
    """``almove run PATH`` (or ``almove plan PATH``): the program's output and the summary
    lines on ``stdout``, diagnostics on ``stderr``, output files written atomically."""
    from .interp.session import Session
    from .output.plot import PlotUnavailable

    name = display_name or path
    data = read_program(path, stderr)
    if data is None:
        return EXIT_NOINPUT
    from .output.progress import Progress

    bar = Progress(stderr)
    session = Session(robot, max_steps=max_steps, write=None if plan_only else stdout.write,
                      report=None if quiet or plan_only else stdout.write,
                      progress=lambda clock, motions: bar.update(
                          f"almove: {motions} motion{'s' * (motions != 1)}, program time {clock:.1f} s"))
    try:
        if plan_only:
            from .output.plan import plan_json, plan_table

            plan = session.plan(data, filename=name)
            stdout.write(plan_table(plan))
            if json_file:
                from .output.files import atomic_text

                with atomic_text(json_file) as out:
                    out.write(plan_json(plan, session.arms))
            return EXIT_OK
        if plot:
            from .output.plot import _pyplot

            _pyplot()  # fail before running if matplotlib is missing
        viewer = None
        if view:
            from .output.viewer import open_viewer, watch_interrupts

            viewer = open_viewer()
            watch_interrupts()
            stdout.write(f"viewer: {viewer.url()}\n")
            stdout.flush()
        try:
            result = session.run(data, filename=name, rate=rate)
        except BaseException:
            if viewer is not None:
                from .output.viewer import close_viewer

                close_viewer(viewer)
            raise
        if plot:
            from .output.files import atomic_binary
            from .output.plot import write_plot

            with atomic_binary(plot) as out:
                write_plot(out, result.trajectories, result.plan)
        if html:
            from .output.files import atomic_text
            from .output.viewer import static_html

            page = static_html(session.arms, result.trajectories, session.carried)
            with atomic_text(html) as out:
                out.write(page)
        if viewer is not None:
            from .output.viewer import serve

            serve(viewer, session.arms, result.trajectories, session.carried)
        if csv:
            from .output.csv import write_csv
            from .output.files import atomic_text

            with atomic_text(csv) as out:
                write_csv(out, result.trajectories, progress=lambda done, total: bar.update(
                    f"almove: writing {csv}: {done:,} of {total:,} rows"))
    except PlotUnavailable as e:
        stderr.write(f"almove: error: {e}\n")
        return EXIT_USAGE
    except OSError as e:
        if isinstance(e, BrokenPipeError) and e.filename is None:
            raise  # standard output is a closed pipe: no file to name (see console)
        stdout.flush()
        stderr.write(f"almove: error: cannot write '{e.filename}': {e.strerror}\n")
        return EXIT_CANTCREAT
    except AlmoveError as e:  # located by the session
        stdout.flush()
        bar.done()
        stderr.write(render_diagnostic(e))
        return e.exit_code
    finally:
        bar.done()
    return EXIT_OK


def check_programs(paths: list[str], stdout: TextIO, stderr: TextIO, robot: str = "puma560") -> int:
    from .interp.session import Session

    worst = EXIT_OK
    for path in paths:
        data = read_program(path, stderr)
        if data is None:
            worst = max(worst, EXIT_NOINPUT)
            continue
        try:
            Session(robot).check(data, filename=path)
        except AlmoveError as e:  # located by the session
            stderr.write(render_diagnostic(e))
            worst = max(worst, e.exit_code)
        else:
            stdout.write(f"{path}: ok\n")
    return worst


def main(argv: list[str] | None = None, stdout: TextIO | None = None,
         stderr: TextIO | None = None) -> int:
    stdout = stdout or sys.stdout
    stderr = stderr or sys.stderr
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as e:  # argparse has printed the usage message
        return EXIT_USAGE if e.code else EXIT_OK
    match args.command:
        case "run":
            return run_program(args.program, stdout, stderr, rate=args.rate, max_steps=args.max_steps,
                               robot=args.robot, quiet=args.quiet, csv=args.csv, plot=args.plot,
                               html=args.html, view=args.view)
        case "plan":
            return run_program(args.program, stdout, stderr, max_steps=args.max_steps, robot=args.robot,
                               plan_only=True, json_file=args.json)
        case "check":
            return check_programs(args.programs, stdout, stderr, args.robot)
        case "test":
            from .golden import run_golden_tests

            return run_golden_tests(args.paths, update=args.update, stdout=stdout, stderr=stderr)
        case "repl":
            from .repl import run_repl

            return run_repl(sys.stdin, stdout, stderr, max_steps=args.max_steps, robot=args.robot,
                            view=args.view)
        case "robots":
            from .output.robots import describe_robots

            stdout.write(describe_robots())
            return EXIT_OK
    return EXIT_USAGE


EXIT_BROKEN_PIPE = 141  # what a shell reports for a program ended by SIGPIPE


def console() -> None:
    """The console script's entry point. Output into a closed pipe (``almove run p.al | head``)
    ends any command quietly with status 141: nothing more is printed, no traceback."""
    try:
        status = main()
        sys.stdout.flush()  # here, not at shutdown: a closed pipe is then caught below
    except KeyboardInterrupt:  # Ctrl-C: stop quietly, as a shell reports it
        status = 130
    except BrokenPipeError:
        # What is still buffered for stdout goes nowhere, so that Python's own flush at
        # shutdown does not fail again ("Exception ignored ... BrokenPipeError").
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
        status = EXIT_BROKEN_PIPE
    sys.exit(status)
