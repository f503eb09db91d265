"""Source spans and the exception family every layer of almove raises.

One root, :class:`AlmoveError`; a :class:`StaticError` branch for what is found before anything
runs (exit status 65) and a :class:`ExecutionError` branch for what happens while a program runs
(exit status 70). Each exception carries the span of the source it is about and a hint saying
how to fix it. Library code raises; only the command line and the REPL render (see
:func:`render_diagnostic`).
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

EXIT_OK = 0
EXIT_USAGE = 2
EXIT_STATIC = 65  # sysexits EX_DATAERR
EXIT_NOINPUT = 66  # sysexits EX_NOINPUT
EXIT_RUNTIME = 70  # sysexits EX_SOFTWARE
EXIT_CANTCREAT = 73  # sysexits EX_CANTCREAT: an output file cannot be written


@dataclass(frozen=True)
class Span:
    """A region of source text: 1-based line and column of its first and last character,
    and 0-based character offsets [start, end)."""

    line: int
    column: int
    end_line: int
    end_column: int
    start: int
    end: int

    def to(self, other: Span | None) -> Span:
        """The span from the start of this one to the end of ``other``."""
        if other is None:
            return self
        return Span(self.line, self.column, other.end_line, other.end_column, self.start, other.end)


class AlmoveError(Exception):
    """Root of every error almove reports about a program."""

    exit_code = EXIT_RUNTIME
    kind = "error"

    def __init__(self, message: str, span: Span | None = None, hint: str | None = None):
        super().__init__(message)
        self.message = message
        self.span = span
        self.hint = hint
        # Where it happened, known to the session that ran the source: it raises a located
        # copy (:meth:`located`), so that the error can be rendered.
        self.filename: str = "<string>"
        self.source: str | None = None
        # What the program had printed before a runtime error stopped it.
        self.output: str = ""

    def located(self, filename: str, source: str | None, output: str = "") -> AlmoveError:
        """A copy of this error (same type, same fields) that knows where it happened: the
        ``filename`` shown, the ``source`` text its span points into and the ``output`` printed
        before it. The session raises the copy; an error is never changed once raised."""
        copy = type(self).__new__(type(self), *self.args)
        copy.__dict__.update(self.__dict__)
        copy.filename, copy.source, copy.output = filename, source, output
        return copy

    def __str__(self) -> str:
        where = f"{self.filename}:{self.span.line}:{self.span.column}: " if self.span else ""
        return f"{where}{self.message}"


# --- static errors: found before anything runs --------------------------------------------


class StaticError(AlmoveError):
    """An error found by parsing or checking, before anything runs (exit 65)."""

    exit_code = EXIT_STATIC


class SourceEncodingError(StaticError):
    """The program file is not UTF-8 text."""


class ParseError(StaticError):
    """The text does not follow the grammar."""


class NameResolutionError(StaticError):
    """A name is unknown, declared twice, or used as something it is not."""


class DimensionError(StaticError):
    """Quantities of different dimensions are combined, or a bare number stands where a
    length or an angle is needed and no ``units`` statement says which unit it is in."""


class TypeMismatchError(StaticError):
    """A value of the wrong type (frame for scalar, string for boolean, ...)."""


class ClauseError(StaticError):
    """A statement or clause that cannot apply where it is written (an unknown clause, a
    clause given twice, ``return`` outside a procedure, ...)."""


class UnsupportedError(StaticError):
    """A construct the grammar accepts but this version of almove cannot execute yet."""


# --- runtime errors: found while the program runs ------------------------------------------


class ExecutionError(AlmoveError):
    """An error while the program runs (exit 70); what ran before it was printed."""

    exit_code = EXIT_RUNTIME


class AbortError(ExecutionError):
    """The program called ``abort``."""


class ArithmeticFault(ExecutionError):
    """Division by zero, a result that is not finite, a function outside its domain."""


class UninitializedError(ExecutionError):
    """A variable is read before any value was assigned to it."""


class RuntimeDimensionError(ExecutionError):
    """Dimensions that only disagree at run time (inside a procedure whose parameters carry
    no dimension word)."""


class StepLimitError(ExecutionError):
    """The program executed more statements than ``max_steps`` allows."""


class SampleLimitError(ExecutionError):
    """A motion, pause or hand movement would take the run past the number of samples it can
    record at the path-update rate."""

    def __init__(self, message: str, span: Span | None = None, hint: str | None = None, *,
                 samples: float = 0.0, limit: int = 0):
        super().__init__(message, span, hint)
        self.samples, self.limit = samples, limit


class DeadlockError(ExecutionError):
    """A ``wait`` on an event that nothing can signal any more."""


class IKError(ExecutionError):
    """No joint configuration inside the limits puts the tool at the target."""

    def __init__(self, message: str, span: Span | None = None, hint: str | None = None, *,
                 target=None, residual: tuple[float, float] | None = None, reason: str = ""):
        super().__init__(message, span, hint)
        self.target = target
        self.residual = residual
        self.reason = reason  # why, without the target: "the target is out of reach", ...

    @classmethod
    def for_target(cls, arm: str, position, residual: tuple[float, float], reason: str) -> IKError:
        x, y, z = (float(c) for c in position)
        message = (f"{arm} cannot reach the target at [{x:.6g}, {y:.6g}, {z:.6g}] m: {reason} "
                   f"(residual {residual[0]:.3g} m, {residual[1]:.3g} rad)")
        return cls(message, target=position, residual=residual, reason=reason,
                   hint="check that the target is within the arm's reach and joint limits")


class JointLimitError(ExecutionError):
    """A configuration outside the arm's joint position limits."""

    def __init__(self, message: str, span: Span | None = None, hint: str | None = None, *,
                 joint: int | None = None, value: float | None = None, bound: float | None = None):
        super().__init__(message, span, hint)
        self.joint, self.value, self.bound = joint, value, bound


class PlanningError(ExecutionError):
    """A motion that cannot be planned as asked (pinned durations longer than the whole, a
    blend acceleration too small for the segment times, ...)."""


class Quantity(Enum):
    """What a limit bounds (and, for the validator, a sample's time stamp)."""

    TIME = "time"
    POSITION = "position"
    VELOCITY = "velocity"
    ACCELERATION = "acceleration"
    OPENING = "opening"  # of a hand

    @property
    def per(self) -> str:
        """What the joint's unit is divided by for this quantity: '', '/s' or '/s^2'."""
        return {Quantity.VELOCITY: "/s", Quantity.ACCELERATION: "/s^2"}.get(self, "")

    @property
    def with_article(self) -> str:
        """'a velocity', 'an acceleration', ..."""
        return ("an " if self.value[0] in "aeiou" else "a ") + self.value


class LimitError(ExecutionError):
    """A motion would break a joint's position, velocity or acceleration limit."""

    def __init__(self, message: str, span: Span | None = None, hint: str | None = None, *,
                 joint: int | None = None, time: float | None = None, value: float | None = None,
                 bound: float | None = None, quantity: Quantity | None = None,
                 suggestion: float | None = None):
        super().__init__(message, span, hint)
        self.joint, self.time, self.value, self.bound, self.quantity = joint, time, value, bound, quantity
        self.suggestion = suggestion  # [s] a duration that fits, when one is suggested


class CartesianUnreachable(ExecutionError):
    """Craig's problem 1: a point of a Cartesian path that the arm cannot reach."""


class BranchSwitch(ExecutionError):
    """Craig's problem 3: start and goal reachable only in different solution branches."""


class ModelError(StaticError):
    """An arm's model cannot be found or loaded: an unknown model name, a URDF file that is
    missing or does not load, a tip frame it does not have, a joint type almove cannot drive."""


class ArmParameterError(ExecutionError):
    """A model parameter outside its range (a link length or hand opening that is not positive)."""


class AffixmentError(ExecutionError):
    """An affixment that would form a cycle, or an ``unfix`` of parts that are not affixed."""


def render_diagnostic(error: AlmoveError) -> str:
    """``FILE:LINE:COL: error: MESSAGE``, the source line, a caret under the span, a hint."""
    lines = []
    span = error.span
    if span is None:
        lines.append(f"{error.filename}: error: {error.message}")
    else:
        lines.append(f"{error.filename}:{span.line}:{span.column}: error: {error.message}")
        source_lines = (error.source or "").splitlines()
        if 1 <= span.line <= len(source_lines):
            text = source_lines[span.line - 1].replace("\t", " ")
            gutter = f"{span.line:>5} | "
            if span.end_line == span.line:
                width = max(1, span.end_column - span.column)
            else:
                width = max(1, len(text) - span.column + 1)
            lines.append(gutter + text)
            lines.append(" " * (len(gutter) - 2) + "| " + " " * (span.column - 1) + "^" * width)
    if error.hint:
        lines.append(f"hint: {error.hint}")
    return "\n".join(lines) + "\n"
