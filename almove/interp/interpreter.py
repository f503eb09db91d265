"""Executes checked programs, statement by statement, on one program timeline.

Statements run as generators: a statement yields only when it must wait for an event that
has not been signalled. ``cobegin`` runs its branches as coroutines, each with its own clock
that starts at the clock of the ``cobegin``; a branch that waits takes the time of the signal
it receives, and the ``cobegin`` ends at the latest branch's clock. When every line of control
waits, nothing can signal any more: that is a :class:`~almove.errors.DeadlockError`.
"""

from __future__ import annotations

from collections.abc import Callable, Generator
from dataclasses import dataclass, replace

import numpy as np

from ..errors import (AbortError, AffixmentError, ArithmeticFault, DeadlockError, ExecutionError,
                      JointLimitError, LimitError, PlanningError, Quantity, RuntimeDimensionError, Span,
                      StepLimitError, UninitializedError)
from ..execution.executor import ArmState, SampleBudget, execute
from ..execution.timeline import ArmTimeline, Grip, HandMove
from ..execution.trajectory import Recording
from ..lang import ast
from ..planning.cartesian import plan_cartesian_motion
from ..planning.joint import plan_joint_motion
from ..planning.plan import Motion
from ..planning.request import Relation, duration_problem
from ..values import operations as ops
from ..values.dimension import DIMENSIONLESS, LENGTH, TIME
from ..values.format import format_value
from ..values.quantities import (NILROT, NILTRANS, STATION, DimensionFault, Event, Frame, Joints,
                                 Scalar, Trans, ValueFault, Vector)
from ..values.units import UNIT_WORDS
from .affixment import Affixments, AffixmentFault, Cell, ToolNode
from .arms import Arm, HandRef
from . import DEFAULT_MAX_STEPS
from .models import ModelCatalog
from .motion import cartesian_request, request as motion_request

@dataclass
class Blocked:
    """Yielded by a line of control that waits on events nobody has signalled yet (a cobegin
    whose branches all wait yields the events of every branch)."""

    waits: tuple[tuple[Event, Span | None], ...]

    def ready(self) -> bool:
        return any(event.pending for event, _ in self.waits)

    def signal_time(self) -> float:
        return min(event.pending[0] for event, _ in self.waits if event.pending)


class Advanced:
    """Yielded by a line of control whose clock has moved on (``pause``; motions later), so
    that a cobegin can run its branches in the order of their clocks."""


ADVANCED = Advanced()


@dataclass
class Thread:
    """One line of control: the program, or a branch of a cobegin. ``clock`` [s]."""

    clock: float = 0.0


def _deadlock(blocked: Blocked) -> DeadlockError:
    names = sorted({event.name for event, _ in blocked.waits})
    event, span = blocked.waits[0]
    if len(names) == 1:
        message = f"wait {event.name}: nothing can signal '{event.name}' any more"
    else:
        message = ("every line of control waits (on " + ", ".join(f"'{n}'" for n in names) +
                   ") and nothing can signal any more")
    return DeadlockError(message, span, hint="signal the event before this wait, or from another "
                         "cobegin branch")


class _Stop(Exception):
    """``stop`` in a monitor: ends the motion being monitored."""


HAND_SPEED = 0.1  # [m/s]: how fast hands open and close


def _summary(motion: Motion, arm: Arm) -> str:
    segments = len(motion.segments)
    text = (f"move {arm.name} (line {motion.line}): {motion.space.value} space, {motion.profile.value}, "
            f"{segments} segment{'s' * (segments != 1)}, {motion.duration:.3f} s")
    return text + "".join(f"; {n}" for n in motion.notes)


def _tool_poses(arm: Arm, qs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The tool's rotations and points in the station for each row of ``qs``."""
    rots, points = arm.kin.tool_poses(qs)
    return np.matmul(arm.base.rot, rots), points @ arm.base.rot.T + arm.base.pos


_PARAMETER_HINT = ("the value comes from a procedure parameter without a dimension word; give it one, and "
                   "the checker finds this before the program runs")
_JOINTS_HINT = "an arm with revolute and prismatic joints has joint values of two dimensions: take one, as qd(a)[1]"


class _Return(Exception):
    def __init__(self, value: object):
        self.value = value


@dataclass
class Closure:
    decl: ast.ProcDecl
    env: Env


class _Now:
    """The value of ``now``: the clock of the line of control that reads it."""


_NOW = _Now()


@dataclass(frozen=True)
class _DefaultArm:
    """The default arm ``barm`` before a program first uses it."""

    model: str


class Env:
    """A block's variables; lookups walk out to the enclosing blocks."""

    __slots__ = ("parent", "cells")

    def __init__(self, parent: Env | None = None):
        self.parent = parent
        self.cells: dict[str, Cell | Closure] = {}

    def lookup(self, name: str) -> Cell | Closure | None:
        env: Env | None = self
        while env is not None:
            found = env.cells.get(name)
            if found is not None:
                return found
            env = env.parent
        return None


def prelude_env() -> Env:
    env = Env()
    for name, (factor, dim) in UNIT_WORDS.items():
        env.cells[name] = Cell(name, Scalar(factor, dim))
    for name, axis in (("xhat", 0), ("yhat", 1), ("zhat", 2), ("x", 0), ("y", 1), ("z", 2)):
        env.cells[name] = Cell(name, Vector(np.eye(3)[axis], DIMENSIONLESS))
    env.cells["nilvect"] = Cell("nilvect", Vector(np.zeros(3), LENGTH))
    env.cells["pi"] = Cell("pi", Scalar(float(np.pi)))
    env.cells["now"] = Cell("now", _NOW)
    env.cells["nilrot"] = Cell("nilrot", NILROT)
    env.cells["niltrans"] = Cell("niltrans", NILTRANS)
    env.cells["station"] = Cell("station", STATION)
    return env


class Interpreter:
    """Runs checked programs against one persistent global environment (a session's)."""

    def __init__(self, write: Callable[[str], None], max_steps: int = DEFAULT_MAX_STEPS, *,
                 models: ModelCatalog | None = None, default_robot: str = "puma560"):
        self.write = write
        self.max_steps = max_steps
        self.steps = 0
        self.cancelled = False
        self.models = models or ModelCatalog()
        prelude = prelude_env()
        # The default arm is built when a program first uses it.
        prelude.cells["barm"] = Cell("barm", _DefaultArm(default_robot))
        prelude.cells["bhand"] = Cell("bhand", HandRef("barm"))
        self.globals = Env(prelude)
        self.affixments = Affixments()
        self.thread = Thread()
        self.sampling = True  # False: plan only (almove plan)
        self.report: Callable[[str], None] | None = None  # receives one summary line per motion
        self.progress: Callable[[float, int], None] | None = None  # (clock [s], motions so far)
        self.arms: dict[str, Arm] = {}  # in the order they came to exist
        self.timelines: dict[str, ArmTimeline] = {}
        self.budget = SampleBudget(100.0)  # the samples of the run, at the path-update rate [Hz]
        self.motions: list[Motion] = []
        # What is being moved, innermost last: (arm, the part's pose on its tool or None).
        # `here` is the tool frame, or the part's frame for `move PART to F`.
        self._here: list[tuple[Arm, Trans | None]] = []
        self._clock = 0.0  # what `now` reads: the clock of the statement (or sample) being run
        self.current: Span | None = None  # the span of the statement being run

    @property
    def rate(self) -> float:
        """The path-update rate [Hz]."""
        return self.budget.rate

    @rate.setter
    def rate(self, hz: float) -> None:
        self.budget.rate = hz

    # -- entry point
    def run(self, program: ast.Program) -> None:
        self.steps = 0
        self.cancelled = False
        for item in self._stmts(program.body, self.globals, self.thread, new_scope=False):
            if isinstance(item, Blocked):
                raise _deadlock(item)

    # -- statements
    def _stmts(self, stmts, env: Env, thread: Thread, new_scope: bool = True) -> Generator[Blocked | Advanced]:
        scope = Env(env) if new_scope else env
        try:
            for s in stmts:
                yield from self._stmt(s, scope, thread)
        finally:
            if new_scope and scope.cells:
                self.affixments.forget([c for c in scope.cells.values() if isinstance(c, Cell)])

    def _stmt(self, s: ast.Stmt, env: Env, thread: Thread) -> Generator[Blocked | Advanced]:
        self._clock = thread.clock
        self.current = s.span  # where an unexpected failure is reported
        self.steps += 1
        if self.cancelled:
            self.cancelled = False
            raise KeyboardInterrupt
        if self.steps > self.max_steps:
            raise StepLimitError(f"the program executed more than {self.max_steps:,} statements",
                                 s.span, hint="an endless loop? raise the limit with --max-steps N")
        match s:
            case ast.Decl(type_name, names):
                for ident in names:
                    value = Event(ident.name) if type_name is ast.TypeName.EVENT else None
                    env.cells[ident.name] = Cell(ident.name, value)
            case ast.Assign(target, value):
                self._assign(env, target, self._eval(value, env))
            case ast.CallStmt(name, args):
                closure = env.lookup(name.name)
                try:
                    yield from self._call(closure, self._arguments(closure, args, env), thread)
                except _Return:
                    pass
            case ast.Print(args):
                self.write(" ".join(self._format(self._eval(a, env), env) for a in args) + "\n")
            case ast.Abort(args):
                message = " ".join(self._format(self._eval(a, env), env) for a in args)
                raise AbortError(f"abort: {message}" if message else "abort", s.span)
            case ast.Return(value):
                raise _Return(None if value is None else self._eval(value, env))
            case ast.Units():
                pass  # the checker has applied it
            case ast.Pause(duration):
                seconds = self._eval(duration, env).value
                problem = duration_problem(seconds, "a pause")
                if problem is not None:
                    raise ArithmeticFault(problem[0], duration.span, hint=problem[1])
                self.budget.reserve(seconds, "this pause", s.span)
                if self.sampling:
                    self.budget.record_span(thread.clock, seconds)
                thread.clock += seconds
                yield ADVANCED
            case ast.Move():
                yield from self._move(s, env, thread)
            case ast.Open(hand, opening) | ast.Close(hand, opening):
                ref = self._eval(hand, env)
                width = 0.0 if opening is None else self._eval(opening, env).value
                yield from self._hand(s, self._value(env, ref.arm, hand.span), width, thread)
            case ast.Center(arm):
                yield from self._hand(s, self._value(env, arm.name, arm.span), 0.0, thread)
            case ast.Stop():
                raise _Stop()
            case ast.Signal(event):
                self._event(env, event).pending.append(thread.clock)
            case ast.Wait(event):
                ev = self._event(env, event)
                while not ev.pending:
                    yield Blocked(((ev, s.span),))
                thread.clock = max(thread.clock, ev.pending.pop(0))
            case ast.Affix(part, base, at, rigid):
                at_value = None if at is None else self._eval(at, env)
                base_value = self._value(env, base.name, base.span)
                if isinstance(base_value, Arm):
                    self._affix_to_arm(self._cell(env, part), base_value, at_value, s.span)
                    return
                try:
                    self.affixments.affix(self._cell(env, part), self._cell(env, base), at_value, rigid)
                except AffixmentFault as e:
                    raise AffixmentError(str(e), s.span) from None
            case ast.Unfix(part, base):
                base_value = self._value(env, base.name, base.span)
                holder = base_value.node if isinstance(base_value, Arm) else self._cell(env, base)
                try:
                    self.affixments.unfix(self._cell(env, part), holder)
                except AffixmentFault as e:
                    raise AffixmentError(str(e), s.span) from None
                if isinstance(base_value, Arm):
                    self._timeline(base_value).grips.append(Grip(thread.clock, part.name, None))
            case ast.If(condition, then, otherwise):
                if self._eval(condition, env):
                    yield from self._stmts((then,), env, thread)
                elif otherwise is not None:
                    yield from self._stmts((otherwise,), env, thread)
            case ast.While(condition, body):
                while self._eval(condition, env):
                    yield from self._stmts((body,), env, thread)
                    self._tick(s)
            case ast.DoUntil(body, condition):
                while True:
                    inner = Env(env)
                    yield from self._stmts(body, inner, thread, new_scope=False)
                    if self._eval(condition, inner):
                        break
                    self._tick(s)
            case ast.For():
                yield from self._for(s, env, thread)
            case ast.Block(body):
                yield from self._stmts(body, env, thread)
            case ast.Cobegin(branches):
                yield from self._cobegin(branches, env, thread)
            case ast.ProcDecl(name):
                env.cells[name.name] = Closure(s, env)
            case ast.ArmDecl():
                arm = self._declare_arm(s, env)
                env.cells[s.name.name] = Cell(s.name.name, arm)
                self.arms[s.name.name] = arm
                self.timelines.pop(s.name.name, None)
                if s.name.name == "yarm":
                    env.cells["yhand"] = Cell("yhand", HandRef("yarm"))
            case _:
                raise ExecutionError(f"this version of almove cannot execute {type(s).__name__}", s.span)

    # -- motion
    def _timeline(self, arm: Arm) -> ArmTimeline:
        if arm.name not in self.timelines:
            self.timelines[arm.name] = ArmTimeline(arm.name, arm.q.copy(), arm.hand)
        return self.timelines[arm.name]

    def _affix_to_arm(self, cell: Cell, arm: Arm, at, span) -> None:
        """A part carried by an arm's tool: it follows every motion of the arm. A part that
        another arm holds changes hands."""
        held = self.affixments.holder(cell)
        if held is not None and isinstance(held[0], ToolNode):
            self.affixments.unfix(cell, held[0])
            self._timeline(held[0].arm).grips.append(Grip(self._clock, cell.name, None))
        arm.node.value = arm.tool_frame()
        try:
            self.affixments.affix(cell, arm.node, at, rigid=False)
        except AffixmentFault as e:
            raise AffixmentError(str(e), span) from None
        rel = self.affixments.holder(cell)[1]
        pose = np.eye(4)
        pose[:3, :3], pose[:3, 3] = rel.rot, rel.pos
        self._timeline(arm).grips.append(Grip(self._clock, cell.name, pose))

    def _carry(self, arm: Arm) -> None:
        """Move the parts an arm carries to where its tool now is."""
        if self.affixments.carried_by(arm.node):
            self.affixments.assign(arm.node, arm.tool_frame())

    def carried(self) -> list[tuple[Arm, str, Trans]]:
        """Every part an arm carries now: (the arm, the part's name, its pose on the tool)."""
        return [(arm, part.name, rel) for arm in self.arms.values()
                for part, rel in self.affixments.carried_by(arm.node)]

    def _mover(self, s: ast.Move, env: Env) -> tuple[Arm, Trans | None]:
        """The arm a move moves, and for `move PART to F` the part's pose on the tool."""
        value = self._value(env, s.mover.name, s.mover.span)
        if isinstance(value, Arm):
            return value, None
        held = self.affixments.holder(self._cell(env, s.mover))
        if held is None or not isinstance(held[0], ToolNode):
            raise AffixmentError(f"'{s.mover.name}' is not affixed to an arm, so nothing can move it", s.mover.span,
                                 hint=f"affix it first: `affix {s.mover.name} to barm;`")
        return held[0].arm, held[1]

    def _move(self, s: ast.Move, env: Env, thread: Thread) -> Generator[Blocked | Advanced]:
        arm, part = self._mover(s, env)
        cartesian = any(isinstance(c, ast.FlagClause) and c.flag in (ast.Flag.LINEARLY, ast.Flag.CIRCULARLY)
                        for c in s.clauses)
        timeline = self._timeline(arm)
        if timeline.busy_until > thread.clock + 1e-9:
            raise PlanningError(f"{arm.name} is still moving until t = {timeline.busy_until:.6g} s", s.span,
                                hint="an arm does one thing at a time")
        self._here.append((arm, part))
        try:
            if cartesian:
                req, opts = cartesian_request(s, lambda e: self._eval(e, env), arm, thread.clock, self.rate,
                                              self._per_joint, part)
            else:
                req, opts = motion_request(s, lambda e: self._eval(e, env), arm, thread.clock, self._per_joint,
                                           part)
        finally:
            self._here.pop()
        if cartesian:
            if opts.duration.relation in (Relation.EQ, Relation.GE):
                # The planner samples the path: refuse a duration too long for that before it starts.
                self.budget.reserve(opts.duration.value, "this motion", s.span, commit=False)
            # The planner samples the path: a duration too long for the run is refused before.
            req = replace(req, budget=lambda seconds: self.budget.reserve(seconds, "this motion", s.span,
                                                                          commit=False))
            motion, _ = plan_cartesian_motion(req, arm.ik, arm.kin, arm.base, arm.model.task_space.rows)
        else:
            motion = plan_joint_motion(req)
        self.budget.reserve(motion.duration, "this motion", s.span)
        if self.sampling:
            monitor = self._monitor(opts.monitors, arm, env) if opts.monitors else None
            motion, times = execute(motion, arm.name, arm.model, self.rate, s.span, monitor)
            self.budget.record(times)
        timeline.motions.append(motion)
        self.motions.append(motion)
        arm.q = motion.end.copy()
        self._carry(arm)
        if self.report is not None:
            self.report(_summary(motion, arm) + "\n")
        if self.progress is not None:
            self.progress(motion.t1, len(self.motions))
        thread.clock = motion.t1
        yield ADVANCED

    def _monitor(self, monitors, arm: Arm, env: Env) -> Callable[[ArmState], bool]:
        """The check :func:`~almove.execution.executor.execute` runs at every sample: the
        monitors' conditions evaluated with the arm (its carried parts, `here` and `now`) at
        that sample, and the action of each that holds; True when one of them stops the motion."""

        def at_sample(state: ArmState) -> bool:
            saved = arm.q, arm.qd, arm.qdd, self._clock
            arm.q, arm.qd, arm.qdd, self._clock = state.q, state.qd, state.qdd, state.t
            self._here.append((arm, None))
            self._carry(arm)  # parts on the tool are where the sample puts them
            try:
                for monitor in monitors:
                    if self._eval(monitor.condition, env):
                        try:
                            for item in self._stmts((monitor.action,), env, Thread(state.t)):
                                if isinstance(item, Blocked):
                                    raise _deadlock(item)
                        except _Stop:
                            return True
                return False
            finally:
                arm.q, arm.qd, arm.qdd, self._clock = saved
                self._here.pop()
                self._carry(arm)

        return at_sample

    def _hand(self, s: ast.Stmt, arm: Arm, width: float, thread: Thread) -> Generator[Blocked | Advanced]:
        if not (0.0 <= width <= arm.model.hand_max * (1 + 1e-9)):
            raise LimitError(f"the hand of {arm.name} opens from 0 to {arm.model.hand_max:.6g} m, not to "
                             f"{width:.6g} m", s.span, value=width, bound=arm.model.hand_max,
                             quantity=Quantity.OPENING, hint="give the arm a larger hand_max in its declaration")
        timeline = self._timeline(arm)
        duration = abs(width - arm.hand) / HAND_SPEED
        self.budget.reserve(duration, "this hand movement", s.span)
        move = HandMove(thread.clock, duration, arm.hand, width)
        timeline.hand_moves.append(move)
        if self.sampling:
            self.budget.record_span(thread.clock, duration)
        arm.hand = width
        thread.clock += duration
        yield ADVANCED

    def trajectories(self) -> Recording:
        """Every arm's trajectory on the run's one time axis (sampled when asked for)."""
        times = self.budget.times(self.thread.clock)
        arms = {}
        for name, arm in self.arms.items():
            timeline = self.timelines.get(name) or ArmTimeline(name, arm.q.copy(), arm.hand)
            arms[name] = (timeline, lambda qs, arm=arm: _tool_poses(arm, qs))
        return Recording(times, arms)

    def cancel(self) -> None:
        """Stop the run at its next statement (Ctrl-C from another thread)."""
        self.cancelled = True

    def _tick(self, s: ast.Stmt) -> None:
        """Loops count each iteration as a step, so that an empty endless loop stops too."""
        self.steps += 1
        if self.cancelled:
            self.cancelled = False
            raise KeyboardInterrupt
        if self.steps > self.max_steps:
            raise StepLimitError(f"the program executed more than {self.max_steps:,} statements",
                                 s.span, hint="an endless loop? raise the limit with --max-steps N")

    def _for(self, s: ast.For, env: Env, thread: Thread) -> Generator[Blocked | Advanced]:
        inner = Env(env)
        cell = env.lookup(s.var.name)
        if not isinstance(cell, Cell) or cell is self.globals.parent.cells.get(s.var.name):
            # Undeclared (or a predeclared constant's name): the loop declares its own variable.
            cell = Cell(s.var.name)
            inner.cells[s.var.name] = cell
        cell.value = self._eval(s.start, env)
        step = self._eval(s.step, env)
        until = self._eval(s.until, env)
        direction = 1.0 if step.value >= 0 else -1.0
        while ops.order(cell.value, until) * direction <= 0:
            yield from self._stmts((s.body,), inner, thread)
            self._tick(s)
            cell.value = self._arith(ops.add, cell.value, step, s.step.span)

    def _cobegin(self, branches, env: Env, thread: Thread) -> Generator[Blocked | Advanced]:
        """Runs the branches one step at a time, always the one whose clock is earliest (a
        waiting branch whose event has been signalled counts from the signal's time)."""
        threads = [Thread(thread.clock) for _ in branches]
        running = {i: self._stmts((b,), env, threads[i]) for i, b in enumerate(branches)}
        waiting: dict[int, Blocked] = {}

        def start_time(i: int) -> float:
            blocked = waiting.get(i)
            return threads[i].clock if blocked is None else max(threads[i].clock, blocked.signal_time())

        while running:
            ready = [i for i in running if i not in waiting or waiting[i].ready()]
            if not ready:
                # Every branch waits: perhaps a line of control outside this cobegin signals.
                yield Blocked(tuple(w for b in waiting.values() for w in b.waits))
                continue
            i = min(ready, key=lambda i: (start_time(i), i))
            try:
                item = next(running[i])
            except StopIteration:
                del running[i]
                waiting.pop(i, None)
                continue
            if isinstance(item, Blocked):
                waiting[i] = item
            else:
                waiting.pop(i, None)
            if running:
                thread.clock = min(threads[j].clock for j in running)
            yield ADVANCED
        thread.clock = max([thread.clock] + [t.clock for t in threads])

    def _call(self, closure, args: list, thread: Thread) -> Generator[Blocked | Advanced]:
        decl = closure.decl
        env = Env(closure.env)
        for param, value in zip(decl.params, args):
            env.cells[param.name.name] = Cell(param.name.name, value)
        yield from self._stmts((decl.body,), env, thread)

    def _arguments(self, closure: Closure, args: tuple[ast.Expr, ...], env: Env) -> list:
        """The values of a call's arguments; an arm parameter gets the arm itself (its name read
        as a value is its tool frame) [ext]."""
        return [self._value(env, a.name, a.span) if p.type is ast.TypeName.ARM else self._eval(a, env)
                for p, a in zip(closure.decl.params, args)]

    def _call_function(self, e: ast.Call, closure: Closure, env: Env):
        args = self._arguments(closure, e.args, env)
        try:
            for item in self._call(closure, args, Thread(self.thread.clock)):
                if isinstance(item, Blocked):
                    event, span = item.waits[0]
                    raise DeadlockError(f"function '{e.name.name}' waits on '{event.name}' inside an "
                                        "expression, where nothing else can run", span)
        except _Return as r:
            return r.value
        raise ExecutionError(f"function procedure '{e.name.name}' ended without return(...)",
                             closure.decl.span, hint="end every path through it with return(value)")

    # -- variables
    def _cell(self, env: Env, ident: ast.Ident) -> Cell:
        cell = env.lookup(ident.name)
        if not isinstance(cell, Cell):
            raise UninitializedError(f"'{ident.name}' was not declared when this ran", ident.span)
        return cell

    def _assign(self, env: Env, target: ast.Ident, value: object) -> None:
        cell = self._cell(env, target)
        old = cell.value
        if isinstance(old, (Scalar, Vector)) and type(value) is type(old) and value.dim != old.dim:
            # Only reachable through procedure parameters without a dimension word.
            raise RuntimeDimensionError(f"'{target.name}' holds {old.dim.describe()}, and cannot take "
                                        f"{value.dim.describe()}", target.span,
                                        hint="a variable keeps the dimension of its first value")
        if isinstance(value, Frame):
            self.affixments.assign(cell, value)
        else:
            cell.value = value

    def _event(self, env: Env, ident: ast.Ident) -> Event:
        return self._cell(env, ident).value

    # -- expressions
    def _arith(self, fn, a, b, span: Span | None, hint: str = _PARAMETER_HINT):
        try:
            return fn(a, b)
        except DimensionFault as e:
            raise RuntimeDimensionError(str(e), span, hint=hint) from None
        except ValueFault as e:
            raise ArithmeticFault(str(e), span) from None
        except FloatingPointError as e:  # numpy overflowed before the operation could check
            raise ArithmeticFault(f"the result is not a finite number ({e})", span) from None

    def _eval(self, e: ast.Expr, env: Env):
        match e:
            case ast.Number(value):
                return Scalar(value)
            case ast.String(value):
                return value
            case ast.Boolean(value):
                return value
            case ast.Name(name):
                value = self._value(env, name, e.span)
                if value is _NOW:
                    return Scalar(self._clock, TIME)
                return value.tool_frame() if isinstance(value, Arm) else value
            case ast.Coerce(operand, dim, unit):
                return self._arith(lambda a, _: ops.coerce(a, dim, unit), self._eval(operand, env),
                                   None, e.span)
            case ast.CoerceJoints(operand, dims, units):
                dims = dims if dims is not None else self._here[-1][0].joint_dims()  # the arm being moved
                return ops.coerce_joints(self._eval(operand, env), dims, dict(units))
            case ast.Negate(operand):
                return ops.neg(self._eval(operand, env))
            case ast.Binary(op, left, right):
                a, b = self._eval(left, env), self._eval(right, env)
                fn = {ast.BinaryOp.ADD: ops.add, ast.BinaryOp.SUB: ops.sub, ast.BinaryOp.MUL: ops.mul,
                      ast.BinaryOp.DIV: ops.div, ast.BinaryOp.DOT: ops.dot}[op]
                return self._arith(fn, a, b, e.span)
            case ast.Power(base, exponent):
                return self._arith(ops.power, self._eval(base, env), self._eval(exponent, env), e.span)
            case ast.Compare(op, left, right):
                a, b = self._eval(left, env), self._eval(right, env)
                if op is ast.CompareOp.EQ:
                    return self._arith(ops.equal, a, b, e.span)
                if op is ast.CompareOp.NE:
                    return not self._arith(ops.equal, a, b, e.span)
                side = self._arith(ops.order, a, b, e.span)
                return {ast.CompareOp.LT: side < 0, ast.CompareOp.LE: side <= 0,
                        ast.CompareOp.GT: side > 0, ast.CompareOp.GE: side >= 0}[op]
            case ast.Logic(op, left, right):
                if op is ast.LogicOp.AND:
                    return self._eval(left, env) and self._eval(right, env)
                return self._eval(left, env) or self._eval(right, env)
            case ast.Not(operand):
                return not self._eval(operand, env)
            case ast.Wrt(vec, frame):
                return self._arith(ops.wrt, self._eval(vec, env), self._eval(frame, env), e.span)
            case ast.Magnitude(operand):
                return self._arith(lambda a, _: ops.magnitude(a), self._eval(operand, env), None, e.span,
                                   _JOINTS_HINT)
            case ast.Index(operand, index):
                return self._arith(ops.joint, self._eval(operand, env), self._eval(index, env), e.span, _JOINTS_HINT)
            case ast.Construct(ast.TypeName.JOINTS, (ast.Name(name),)) if \
                    isinstance(arm := self._value(env, name, e.span), Arm):
                return arm.joints()
            case ast.Construct(type_name, args):
                return self._construct(e, type_name, [self._eval(a, env) for a in args])
            case ast.Call(ast.Ident("hand"), (ast.Name(name),)) if not isinstance(env.lookup("hand"), Closure):
                self._value(env, name, e.span)
                return HandRef(name)
            case ast.Call(ast.Ident("qd" | "qdd" as which), (ast.Name(name),)) if \
                    not isinstance(env.lookup(which), Closure):
                arm = self._value(env, name, e.span)
                rates = arm.qd if which == "qd" else arm.qdd
                dims = arm.joint_dims(per=1 if which == "qd" else 2)
                return Joints(tuple(Scalar(float(v), d) for v, d in zip(rates, dims)))
            case ast.Call(name, args):
                target = env.lookup(name.name)
                if isinstance(target, Closure):
                    return self._call_function(e, target, env)
                values = [self._eval(a, env) for a in args]
                return self._arith(lambda vs, _: ops.builtin(name.name, vs), values, None, e.span)
            case ast.Here():
                if not self._here:
                    raise ExecutionError("'here' outside a move", e.span)
                arm, part = self._here[-1]
                tool = arm.tool_frame()
                return tool if part is None else Frame(*ops.compose(tool, part))
        raise ExecutionError(f"this version of almove cannot evaluate {type(e).__name__}", e.span)

    def _value(self, env: Env, name: str, span: Span | None):
        """The value of a variable (building the default arm on first use)."""
        cell = env.lookup(name)
        if not isinstance(cell, Cell):
            raise UninitializedError(f"'{name}' was never declared: the input that declares it "
                                     "stopped before its declaration ran", span)
        if cell.value is None:
            raise UninitializedError(f"'{name}' is used before a value is assigned to it",
                                     span, hint=f"assign it first: `{name} <- ...;`")
        if isinstance(cell.value, _DefaultArm):
            cell.value = Arm("barm", self.models.build(cell.value.model, None, {}, {}))
            self.arms.setdefault("barm", cell.value)
        return cell.value

    def _format(self, value, env: Env) -> str:
        if isinstance(value, HandRef):
            arm = self._value(env, value.arm, None)
            return f"hand({value.arm}) {format_value(Scalar(arm.hand, LENGTH))}"
        return format_value(value)

    # -- arms
    def _declare_arm(self, s: ast.ArmDecl, env: Env) -> Arm:
        """The arm of a checked declaration: its spec's expressions evaluated, its model built."""
        spec = s.spec
        dims = spec.info.joint_dims
        params, limits = {}, {}
        for setting in spec.settings:
            value = self._eval(setting.value, env)
            if setting.limit is not None:
                wanted = tuple(d / TIME**setting.limit.per for d in dims)
                limits[setting.name] = self._per_joint(value, wanted, f"the parameter '{setting.name}'",
                                                       setting.value.span)
            else:
                params[setting.name] = value.value
        model = self.models.build(spec.model, spec.urdf, params, limits, s.name.name, spec.span)
        base = STATION if s.at is None else self._eval(s.at, env)
        arm = Arm(s.name.name, model, base)
        if s.start is not None:
            arm.q = self._per_joint(self._eval(s.start, env), dims, "the start configuration", s.start.span)
            what = "the start configuration"
        else:
            what = f"the home pose of {model.name} (give the start with `from joints(...)`)"
        arm.check_within_limits(arm.q, what, s.start.span if s.start is not None else s.span)
        return arm

    def _per_joint(self, value, dims: tuple, what: str, span: Span | None) -> np.ndarray:
        """A scalar for every joint, or joints(...), as an array in SI units."""
        if isinstance(value, Scalar):
            values = (value,) * len(dims)
        else:
            values = value.values
            if len(values) != len(dims):
                raise JointLimitError(f"{what} has {len(values)} joint value{'s' * (len(values) != 1)}, "
                                      f"but the arm has {len(dims)} joint{'s' * (len(dims) != 1)}", span)
        out = np.empty(len(dims))
        for i, (v, dim) in enumerate(zip(values, dims)):
            if v.dim != dim:
                raise RuntimeDimensionError(f"joint {i + 1} of {what} is {v.dim.describe()}, but the joint "
                                            f"needs {dim.describe()}", span,
                                            hint="write joint values with units, e.g. joints(30*deg, 5*cm)")
            out[i] = v.value
        return out

    def _construct(self, e: ast.Construct, type_name: ast.TypeName, values: list):
        def build(vs, _):
            match type_name:
                case ast.TypeName.VECTOR:
                    x, y, z = vs
                    if not (x.dim == y.dim == z.dim):
                        raise DimensionFault("the components of a vector must have one dimension")
                    return Vector(np.array([x.value, y.value, z.value]), x.dim)
                case ast.TypeName.ROT:
                    return ops.make_rot(*vs)
                case ast.TypeName.FRAME:
                    return ops.make_pose(Frame, *vs)
                case ast.TypeName.TRANS:
                    return ops.make_pose(Trans, *vs)
                case ast.TypeName.JOINTS:
                    return Joints(tuple(vs))
            raise ValueFault(f"no constructor {type_name.value}")
        return self._arith(build, values, None, e.span)

