"""``almove run`` and ``almove plan`` on one program file: read it, drive a
:class:`~almove.Session`, write the output files, render a diagnostic, return the exit status.

Shared by the command line (:mod:`almove.cli`) and the golden tests (:mod:`almove.golden`),
which import it and not each other.
"""

from __future__ import annotations

from pathlib import Path
from typing import TextIO

from .errors import EXIT_CANTCREAT, EXIT_NOINPUT, EXIT_OK, EXIT_USAGE, AlmoveError, render_diagnostic
from .interp import DEFAULT_MAX_STEPS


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
            from .output.plot import require_matplotlib

            require_matplotlib()  # fail before running, not after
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
            raise  # standard output is a closed pipe: no file to name (see almove.cli.console)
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
