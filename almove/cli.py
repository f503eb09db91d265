"""The ``almove`` command: argument handling and rendering over :class:`almove.Session`.

Exit status (docs/commands.md): 0 success, 2 usage, 65 static error, 66 missing input file,
70 runtime error, 73 an output file that cannot be written, 130 an interrupt, 141 output into
a closed pipe. stdout carries exactly what the program prints; diagnostics go to stderr as
``FILE:LINE:COL: error: ...`` with the source line and a caret. Running one program file is
:mod:`almove.runner`, shared with the golden tests.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
from typing import TextIO

from . import __version__
from .errors import EXIT_NOINPUT, EXIT_OK, EXIT_USAGE, AlmoveError, render_diagnostic
from .interp import DEFAULT_MAX_STEPS
from .kinematics.catalog import BUILTIN_MODELS
from .runner import read_program, run_program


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
