"""``almove repl``: one persistent :class:`~almove.Session`, fed one input at a time.

An input is run as soon as it is complete: a line that ends in the middle of a statement, a
``begin ... end`` block, a comment or a string asks for another line. Errors are reported and
the session goes on. When standard input is not a terminal no prompt or banner is printed, so
piped output is exactly what the statements print.

Commands (a line starting with ``:``): ``:help``, ``:where``, ``:plan``, ``:reset``,
``:save FILE``, ``:load FILE``, ``:quit``.
"""

from __future__ import annotations

from pathlib import Path
from typing import TextIO

from .errors import EXIT_OK, AlmoveError, render_diagnostic

BANNER = ("almove interactive session. Statements end with ';'; a block runs at its 'end'.\n"
          "Type :help for the commands, :quit (or end of input) to leave.\n")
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
        """Run a :command; False for :quit."""
        word, _, argument = line.strip().partition(" ")
        argument = argument.strip()
        match word:
            case ":quit" | ":q" | ":exit":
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
            return
        if "\0" in path:
            self.stderr.write(f"cannot write '{_shown(path)}': a file name cannot contain a NUL byte\n")
            return
        from .output.files import atomic_text

        try:
            with atomic_text(path) as out:
                out.write("".join(self.history))
        except OSError as e:
            self.stderr.write(f"cannot write '{path}': {e.strerror}\n")
            return
        self.stdout.write(f"saved {len(self.history)} input{'s' * (len(self.history) != 1)} to {path}\n")

    def load(self, path: str) -> None:
        if "\0" in path:
            self.stderr.write(f"cannot read '{_shown(path)}': a file name cannot contain a NUL byte\n")
            return
        try:
            data = Path(path).read_bytes()
        except OSError as e:
            self.stderr.write(f"cannot read '{path}': {e.strerror}\n")
            return
        self.run(data, filename=path)  # the session decodes it (and locates an encoding error)

    def completions(self, text: str) -> list[str]:
        if text.startswith(":"):
            return [c for c in COMMANDS if c.startswith(text)]
        from .kinematics.catalog import BUILTIN_MODELS

        names = set(KEYWORDS) | self.session.names() | set(BUILTIN_MODELS)
        return sorted(n for n in names if n.startswith(text.lower()))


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
    from .lang.parser import is_incomplete

    interactive = stdin.isatty()
    if interactive:
        _readline(repl)
        stdout.write(BANNER)
    buffer: list[str] = []
    while True:
        prompt = ("... " if buffer else "al> ") if interactive else ""
        line = _read_line(stdin, stdout, prompt, interactive)
        if line is None:
            break
        if not buffer and line.lstrip().startswith(":"):
            if not repl.command(line):
                break
            continue
        buffer.append(line)
        source = "".join(buffer)
        if not source.strip():
            buffer.clear()
            continue
        if is_incomplete(source):
            continue
        buffer.clear()
        repl.run(source)
    if buffer and "".join(buffer).strip():
        repl.run("".join(buffer))  # end of input in the middle of a statement: reported like any error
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


def _read_line(stdin: TextIO, stdout: TextIO, prompt: str, interactive: bool) -> str | None:
    if interactive:
        try:
            return input(prompt) + "\n"
        except EOFError:
            return None
        except KeyboardInterrupt:
            stdout.write("\n")
            return ""
    line = stdin.readline()
    return line if line else None
