"""The one driver of almove: parse, check, interpret (and, for motions, plan and execute).

The command line, the REPL and the golden tests are thin layers over :class:`Session`. A
session keeps its declarations between calls of :meth:`Session.run`, so the REPL feeds it one
input after another.
"""

from __future__ import annotations

import functools
import math
import sys
import threading
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

from ..errors import AlmoveError, ArithmeticFault, ExecutionError, ParseError
from ..lang import ast
from ..lang.checker import Checker
from ..lang.parser import decode_source, parse
from . import DEFAULT_MAX_STEPS
from .models import ModelCatalog

if TYPE_CHECKING:
    from ..execution.trajectory import Trajectory
    from ..kinematics.model import ArmModel
    from ..planning.plan import Plan
    from .interpreter import Interpreter

DEFAULT_RATE = 100.0  # [Hz], the path-update rate
#: [Hz] the highest path-update rate: samples a microsecond apart are far finer than any
#: controller's, and the Cartesian planner solves inverse kinematics at every one.
MAX_RATE = 1_000_000.0
DEFAULT_ROBOT = "puma560"


def _no_motions() -> Plan:
    from ..planning.plan import Plan

    return Plan()


@dataclass
class Result:
    """What a run did: ``output`` (what the program printed), ``plan`` (the motions it planned)
    and ``trajectories`` (per arm name: t, q, qd, qdd, tool, hand as numpy arrays)."""

    output: str
    plan: Plan = field(default_factory=_no_motions)
    trajectories: dict[str, Trajectory] = field(default_factory=dict)


class Session:
    """One interpreter session: ``Session(robot="puma560").run(source, filename=..., rate=...)``.

    ``robot`` names the model of the default arm ``barm``. ``write``, if given, receives the
    program's output as it is printed (the result's ``output`` holds it as well).
    """

    def __init__(self, robot: str = DEFAULT_ROBOT, *, max_steps: int = DEFAULT_MAX_STEPS,
                 write: Callable[[str], None] | None = None,
                 report: Callable[[str], None] | None = None,
                 progress: Callable[[float, int], None] | None = None):
        """``write`` receives what the program prints as it prints it; ``report`` one summary
        line per motion (the command line sends both to stdout unless --quiet)."""
        models = ModelCatalog()
        robot = robot.lower()  # model names are case-insensitive, as in programs
        if robot not in models.names():
            raise ValueError(f"there is no model '{robot}'; the built-in models are "
                             + ", ".join(models.names()))
        self.robot = robot
        self._write = write
        self._output: list[str] = []
        self._models, self._max_steps, self._report, self._progress = models, max_steps, report, progress
        self._checker = Checker(models, robot)

    @functools.cached_property
    def _interpreter(self) -> Interpreter:
        """The interpreter, made (and numpy and Pinocchio imported) when something first runs:
        checking a program needs neither."""
        from .interpreter import Interpreter

        interp = Interpreter(self._emit, self._max_steps, models=self._models, default_robot=self.robot)
        interp.report, interp.progress = self._report, self._progress
        return interp

    @property
    def arms(self) -> dict:
        """The arms of the session, by name, in the order they came to exist."""
        return dict(self._interpreter.arms)

    @property
    def carried(self) -> dict[str, list]:
        """Per arm name, the (part name, 4x4 pose on the tool) of the frames it carries now."""
        import numpy as np

        out: dict[str, list] = {}
        for arm, part, rel in self._interpreter.carried():
            pose = np.eye(4)
            pose[:3, :3], pose[:3, 3] = rel.rot, rel.pos
            out.setdefault(arm.name, []).append((part, pose))
        return out

    @property
    def time(self) -> float:
        """The program clock [s]: where the session's timeline has got to."""
        return self._interpreter.thread.clock

    @property
    def planned(self) -> Plan:
        """Every motion the session has planned so far, in order, over all its runs (the
        REPL's ``:plan``); a run's own motions are its result's ``plan``."""
        from ..planning.plan import Plan

        return Plan(tuple(self._interpreter.motions))

    @property
    def models(self) -> dict[str, ArmModel]:
        """Per arm name, in the order the arms came to exist, the arm's kinematic model: its
        joints and their limits (what ``almove.execution.validate`` checks samples against)."""
        return {name: arm.model for name, arm in self._interpreter.arms.items()}

    def names(self) -> set[str]:
        """Every name a program can use now: the session's declarations and the predeclared
        names (unit words, constants, ``barm`` and ``bhand``), lower case (the REPL completes them)."""
        return self._checker.globals.visible_names()

    def _emit(self, text: str) -> None:
        self._output.append(text)
        if self._write is not None:
            self._write(text)

    def check(self, source: str | bytes, filename: str = "<string>"):
        """Parse and check ``source`` (text, or a program file's bytes: see :meth:`run`) without
        running it; raises a StaticError if it is wrong. The session's declarations are not
        changed."""
        source = _decoded(source, filename)
        self._checker.base_dir = _program_dir(filename)
        try:
            return self._static(lambda: self._checker.check(parse(source), commit=False))
        except AlmoveError as e:
            raise e.located(filename, source) from e

    def _static(self, work: Callable[[], ast.Program], faults: bool = False) -> ast.Program:
        """Parse and check on the deep stack (see :func:`_on_deep_stack`)."""
        checked: list[ast.Program] = []
        try:
            _on_deep_stack(lambda: checked.append(work()), faults=faults)
        except RecursionError:
            raise ParseError(f"the program nests statements or expressions more than about "
                             f"{RECURSION_LIMIT // 10:,} deep", self._checker.current,
                             hint="split it into procedures") from None
        return checked[0]

    def plan(self, source: str | bytes, filename: str = "<string>") -> Plan:
        """Run ``source`` planning its motions without sampling them (``almove plan``)."""
        return self._run(source, filename, DEFAULT_RATE, sampling=False).plan

    def run(self, source: str | bytes, filename: str = "<string>", rate: float = DEFAULT_RATE) -> Result:
        """Parse, check and run ``source``; raises a StaticError before anything runs, or an
        ExecutionError (with ``output``: what had been printed) when the run fails.

        ``source`` is the program's text, or the bytes of a program file: UTF-8 text (a byte
        order mark is dropped), anything else a SourceEncodingError. Every error raised is
        located here, once: it carries ``filename``, the source and the output before it."""
        return self._run(source, filename, rate, sampling=True)

    def _run(self, source: str | bytes, filename: str, rate: float, sampling: bool) -> Result:
        if not (isinstance(rate, (int, float)) and math.isfinite(rate) and 0 < rate <= MAX_RATE):
            raise ValueError(f"rate must be a positive number of samples per second, at most "
                             f"{MAX_RATE:,.0f}, not {rate!r}")
        source = _decoded(source, filename)
        import numpy as np  # loaded with the interpreter

        interp = self._interpreter
        interp.rate, interp.sampling = float(rate), sampling
        first_motion = len(interp.motions)
        self._output = []
        self._checker.base_dir = _program_dir(filename)
        try:
            program = self._static(lambda: self._checker.check(parse(source)), faults=True)
            _on_deep_stack(lambda: interp.run(program), interp.cancel, faults=True)
        except AlmoveError as e:
            raise e.located(filename, source, "".join(self._output)) from e
        except RecursionError:
            error = ExecutionError(f"statements, expressions or procedure calls nest more than "
                                   f"about {RECURSION_LIMIT // 10:,} deep", interp.current,
                                   hint="does a recursion never end?")
            raise error.located(filename, source, "".join(self._output)) from None
        except FloatingPointError as e:
            # numpy overflowed (or divided by zero) where no check foresaw it: an error, not a warning.
            error = ArithmeticFault(f"a number in this statement is out of range ({e})", interp.current,
                                    hint="are its values finite and within reason?")
            raise error.located(filename, source, "".join(self._output)) from None
        except (ArithmeticError, ValueError, np.linalg.LinAlgError) as e:
            # A numerical failure almove did not foresee: reported where it happened, not as a traceback.
            error = ExecutionError(f"this statement could not be computed ({type(e).__name__}: {e})",
                                   interp.current, hint="are its values finite and within reason? If they "
                                   "are, this is a bug in almove")
            raise error.located(filename, source, "".join(self._output)) from None
        from ..planning.plan import Plan

        plan = Plan(tuple(interp.motions[first_motion:]))
        trajectories = interp.trajectories() if sampling else {}
        return Result("".join(self._output), plan, trajectories)


#: Python frames allowed while parsing, checking and running (an AL procedure call takes about
#: ten), on a thread with a stack large enough for them.
RECURSION_LIMIT = 200_000
STACK_SIZE = 1 << 30  # [bytes] of address space; only the pages used are ever touched


def _on_deep_stack(work: Callable[[], None], cancel: Callable[[], None] | None = None,
                   faults: bool = False) -> None:
    """Run ``work`` on a thread with a deep stack, so that deep recursion in a program (or
    deeply nested source) is bounded by RECURSION_LIMIT rather than by the main thread's stack.
    With ``faults``, a float that overflows or a 0/0 in numpy raises FloatingPointError there:
    an error, never a warning (checking alone, with no numpy loaded, does without)."""
    outcome: list[BaseException] = []

    def target() -> None:
        try:
            if faults:
                import numpy as np

                with np.errstate(over="raise", divide="raise", invalid="raise"):
                    work()
            else:
                work()
        except BaseException as e:  # re-raised in the calling thread
            outcome.append(e)

    old_limit, old_size = sys.getrecursionlimit(), threading.stack_size()
    sys.setrecursionlimit(max(old_limit, RECURSION_LIMIT))
    threading.stack_size(STACK_SIZE)
    try:
        # A daemon, so that Ctrl-C ends the process even while a program still runs.
        worker = threading.Thread(target=target, name="almove-run", daemon=True)
        worker.start()
    finally:
        threading.stack_size(old_size)
    try:
        worker.join()
    except KeyboardInterrupt:
        if cancel is not None:
            cancel()  # the interpreter stops at its next statement
        worker.join(timeout=1.0)
        raise
    finally:
        sys.setrecursionlimit(old_limit)
    if outcome:
        raise outcome[0]


def _program_dir(filename: str) -> Path:
    """Relative paths in a program (URDF files) are relative to the program's directory."""
    path = Path(filename)
    return path.parent if path.is_file() else Path(".")


def _decoded(source: str | bytes, filename: str) -> str:
    """The program's text: ``source`` itself, or a file's bytes decoded (see decode_source).
    An encoding error is located in the text as well as it decodes."""
    if isinstance(source, str):
        return source
    try:
        return decode_source(source)
    except AlmoveError as e:
        raise e.located(filename, source.decode("utf-8", "replace")) from e
