"""``almove repl``: one persistent :class:`~almove.Session`, fed one input at a time.

An input runs once its last statement has ended with its ``;`` (a block at its ``end``, when
no ``else`` or ``until`` could follow): until then each line asks for another
(:func:`almove.lang.parser.needs_more`). Errors are reported and the session goes on; Ctrl-C at
a prompt drops the half-typed input. When standard input is not a terminal no prompt or banner
is printed, so piped output is exactly what the statements print, and the exit status is that
of the last error (:attr:`Repl.status`).

Commands (a line starting with ``:``, at any prompt, also in the middle of an input):
``:help``, ``:where``, ``:plan``, ``:reset``, ``:save FILE``, ``:load FILE``, ``:quit``.
"""

from __future__ import annotations

from pathlib import Path
from typing import TextIO

from .errors import EXIT_CANTCREAT, EXIT_NOINPUT, EXIT_OK, EXIT_USAGE, AlmoveError, render_diagnostic

BANNER = ("almove interactive session. Statements end with ';'; a block runs at its 'end'.\n"
          "Type :help for the commands, :quit (or end of input) to leave.\n"
          "Ctrl-C drops a half-typed input.\n")
HELP = """:help        this text
:where       every arm's joint values and tool frame
:plan        the motions planned so far
:reset       forget everything: a new session
:save FILE   write the inputs that ran, in order, as a program
:load FILE   run a program in this session
:quit        leave the session
Anything else is AL: declarations stay for the rest of the session.
"""

KEYWORDS = ("abort", "affix", "and", "approach", "arm", "at", "begin", "center", "circularly", "close",
            "cobegin", "coend", "departure", "directly", "do", "duration", "else", "end", "event", "for",
            "frame", "from", "here", "if", "joints", "linearly", "move", "nonrigidly", "not", "on", "open",
            "or", "pause", "print", "procedure", "profile", "return", "rigidly", "rot", "scalar", "signal",
            "speed", "step", "stop", "then", "to", "trans", "unfix", "units", "until", "vector", "via", "wait",
            "where", "while", "with", "wrt")
COMMANDS = (":help", ":where", ":plan", ":reset", ":save", ":load", ":quit")


class Repl:
    """One session fed line by line (:meth:`feed`). ``status`` is the exit status of the last
    error: 65 static, 70 runtime, 66 a ``:load`` file that cannot be read, 73 a ``:save`` file
    that cannot be written, 2 a command used wrongly; 0 while there has been none."""

    def __init__(self, stdout: TextIO, stderr: TextIO, *, max_steps: int, robot: str, view: bool = False):
        self.stdout, self.stderr = stdout, stderr
        self.max_steps, self.robot = max_steps, robot
        self.status = EXIT_OK
        self.viewer = None
        if view:
            from .output.viewer import open_viewer

            self.viewer = open_viewer()
            self.stdout.write(f"viewer: {self.viewer.url()}\n")
            self.stdout.flush()
        self.reset()

    def reset(self) -> None:
        from .interp.session import Session

        self.session = Session(self.robot, max_steps=self.max_steps, write=self.stdout.write,
                               report=self.stdout.write)
        self.history: list[str] = []  # the inputs that ran, for :save
        self.pending: list[str] = []  # the lines of an input not yet complete

    def feed(self, line: str) -> bool:
        """One line of input (with its newline): a command, or AL that runs once its input is
        complete. False after ``:quit``."""
        from .lang.parser import needs_more

        if is_command(line):
            return self.command(line)
        self.pending.append(line)
        source = "".join(self.pending)
        if not source.strip():
            self.pending.clear()
        elif not needs_more(source):
            self.pending.clear()
            self.run(source)
        return True

    def interrupt(self) -> None:
        """Ctrl-C at a prompt: the half-typed input is dropped."""
        self.pending.clear()

    def finish(self) -> None:
        """End of input: what is pending runs (an unfinished statement is reported as an error)."""
        source = "".join(self.pending)
        self.pending.clear()
        if source.strip():
            self.run(source)

    def run(self, source: str | bytes, filename: str = "<repl>") -> None:
        """Run one input (text, or a file's bytes) in the session; an error is reported."""
        from .lang.parser import decode_source

        result = None
        try:
            result = self.session.run(source, filename=filename)
        except AlmoveError as e:
            self.stdout.flush()
            self.stderr.write(render_diagnostic(e))
            self.status = e.exit_code
            if e.exit_code == 65:
                return  # nothing of it ran
        text = source if isinstance(source, str) else decode_source(source)  # it decoded: it ran
        self.history.append(text if text.endswith("\n") else text + "\n")
        if self.viewer is not None:
            from .output.viewer import redraw

            redraw(self.viewer, self.session.arms, result.trajectories if result else {}, self.session.carried)

    def close(self) -> None:
        if self.viewer is not None:
            from .output.viewer import close_viewer

            close_viewer(self.viewer)

    def command(self, line: str) -> bool:
        """Run a :command; False for :quit (which drops a half-typed input)."""
        word, _, argument = line.strip().partition(" ")
        argument = argument.strip()
        match word:
            case ":quit" | ":q" | ":exit":
                self.pending.clear()
                return False
            case ":help":
                self.stdout.write(HELP)
            case ":reset":
                self.reset()
                self.stdout.write("a new session\n")
            case ":where":
                self.where()
            case ":plan":
                from .output.plan import plan_table

                self.stdout.write(plan_table(self.session.planned))
            case ":save":
                self.save(argument)
            case ":load":
                self.load(argument)
            case _:
                self.stderr.write(f"unknown command {word}; :help lists them\n")
                self.status = EXIT_USAGE
        return True

    def where(self) -> None:
        from .values.format import format_value

        arms = self.session.arms
        if not arms:
            self.stdout.write("no arm has been used yet\n")
        for name, arm in arms.items():
            self.stdout.write(f"{name}: {format_value(arm.joints())}\n  tool {format_value(arm.tool_frame())}\n")
        self.stdout.write(f"time {self.session.time:.9g} s\n")

    def save(self, path: str) -> None:
        if not path:
            self.stderr.write("usage: :save FILE\n")
            self.status = EXIT_USAGE
            return
        if "\0" in path:
            self.stderr.write(f"cannot write '{_shown(path)}': a file name cannot contain a NUL byte\n")
            self.status = EXIT_CANTCREAT
            return
        from .output.files import atomic_text

        try:
            with atomic_text(path) as out:
                out.write("".join(self.history))
        except OSError as e:
            self.stderr.write(f"cannot write '{path}': {e.strerror}\n")
            self.status = EXIT_CANTCREAT
            return
        self.stdout.write(f"saved {len(self.history)} input{'s' * (len(self.history) != 1)} to {path}\n")

    def load(self, path: str) -> None:
        if not path:
            self.stderr.write("usage: :load FILE\n")
            self.status = EXIT_USAGE
            return
        if "\0" in path:
            self.stderr.write(f"cannot read '{_shown(path)}': a file name cannot contain a NUL byte\n")
            self.status = EXIT_NOINPUT
            return
        try:
            data = Path(path).read_bytes()
        except OSError as e:
            self.stderr.write(f"cannot read '{path}': {e.strerror}\n")
            self.status = EXIT_NOINPUT
            return
        self.run(data, filename=path)  # the session decodes it (and locates an encoding error)

    def completions(self, text: str) -> list[str]:
        if text.startswith(":"):
            return [c for c in COMMANDS if c.startswith(text)]
        from .kinematics.catalog import BUILTIN_MODELS

        names = set(KEYWORDS) | self.session.names() | set(BUILTIN_MODELS)
        return sorted(n for n in names if n.startswith(text.lower()))


def is_command(line: str) -> bool:
    """A line that starts with ':' is a command, at any prompt; ':=' is AL's assignment."""
    text = line.lstrip()
    return text.startswith(":") and not text.startswith(":=")


def _shown(path: str) -> str:
    """A file name as a message shows it: a NUL byte as \\0, not as itself."""
    return path.replace("\0", "\\0")


def run_repl(stdin: TextIO, stdout: TextIO, stderr: TextIO, *, max_steps: int,
             robot: str = "puma560", view: bool = False) -> int:
    repl = Repl(stdout, stderr, max_steps=max_steps, robot=robot, view=view)
    try:
        return _loop(repl, stdin, stdout)
    finally:
        repl.close()


def _loop(repl: Repl, stdin: TextIO, stdout: TextIO) -> int:
    interactive = stdin.isatty()
    if interactive:
        _readline(repl)
        stdout.write(BANNER)
    while True:
        prompt = ("... " if repl.pending else "al> ") if interactive else ""
        try:
            line = _read_line(stdin, prompt, interactive)
        except KeyboardInterrupt:
            if not interactive:
                raise
            stdout.write("\n")  # as Python's REPL: the input is dropped, a fresh prompt
            repl.interrupt()
            continue
        if line is None:
            repl.finish()
            break
        if not repl.feed(line):
            break
    if interactive:
        stdout.write("\n")
    return repl.status if not interactive else EXIT_OK


def _readline(repl: Repl) -> None:
    """Line editing, history and completion of keywords and names, where readline exists."""
    try:
        import readline
    except ImportError:
        return
    matches: list[str] = []

    def complete(text: str, state: int):
        nonlocal matches
        if state == 0:
            matches = repl.completions(text)
        return matches[state] if state < len(matches) else None

    readline.set_completer(complete)
    readline.set_completer_delims(" \t\n;,()+-*/|<>=")
    readline.parse_and_bind("tab: complete")


def _read_line(stdin: TextIO, prompt: str, interactive: bool) -> str | None:
    """The next line, with its newline; None at the end of input. Ctrl-C raises KeyboardInterrupt."""
    if interactive:
        try:
            return input(prompt) + "\n"
        except EOFError:
            return None
    line = stdin.readline()
    return line if line else None
