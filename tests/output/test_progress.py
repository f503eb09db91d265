"""The progress line appears only on a terminal, only for runs that take a while, and is cleared."""

from __future__ import annotations

import io
import sys

import pytest

from almove.output import progress
from almove.output.plot import PlotUnavailable, require_matplotlib


class Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_nothing_is_written_when_stderr_is_not_a_terminal():
    stream = io.StringIO()
    bar = progress.Progress(stream)
    bar.started -= 10
    bar.update("almove: 3 motions")
    bar.done()
    assert stream.getvalue() == ""


def test_on_a_terminal_the_line_is_written_after_a_while_and_then_cleared(monkeypatch):
    stream = Terminal()
    bar = progress.Progress(stream)
    bar.update("too early")
    assert stream.getvalue() == ""
    bar.started -= 10
    bar.update("almove: 3 motions, program time 12.0 s")
    assert stream.getvalue() == "\r\x1b[Kalmove: 3 motions, program time 12.0 s"
    bar.done()
    assert stream.getvalue().endswith("\r\x1b[K")


def test_plot_without_matplotlib_is_a_clear_usage_error(tmp_path):
    import subprocess
    import sys

    program = tmp_path / "p.al"
    program.write_text('print("never");\n')
    code = ("import sys; sys.modules['matplotlib'] = None; from almove.cli import main; "
            f"sys.exit(main(['run', {str(program)!r}, '--plot', {str(tmp_path / 'p.png')!r}]))")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert result.returncode == 2
    assert result.stdout == ""  # it stops before running
    assert "--plot needs matplotlib" in result.stderr and "almove[plot]" in result.stderr
    assert not (tmp_path / "p.png").exists()


def test_require_matplotlib_raises_plot_unavailable_without_it(monkeypatch):
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    with pytest.raises(PlotUnavailable, match=r"pip install 'almove\[plot\]'"):
        require_matplotlib()
