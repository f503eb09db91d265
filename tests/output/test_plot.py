"""``--plot FILE.png`` (almove/output/plot.py): the figure a user would print, inspected through
``plot_figure`` (its axes, labels and artists' gids), never through fonts or pixels."""

from __future__ import annotations

import io
import math
import struct

import numpy as np
import pytest

pytest.importorskip("matplotlib")

import almove  # noqa: E402
from almove.output import plot  # noqa: E402

DEG = math.pi / 180

MIXED = """units cm, deg;
arm s = stanford_arm from joints(10, 20, 50, 30, 40, 50);
move s to joints(40, -10, 90, 0, 20, 10);
move s to joints(0, 30, 60, 10, 10, 0) via joints(20, 10, 80, 5, 15, 5);
"""

SLIDE = """arm c = oneslide;
move c to joints(0.5*m) with duration = 1*seconds;
"""


def run(source: str):
    session = almove.Session()
    result = session.run(source, filename="plot.al")
    return session, result


@pytest.fixture(scope="module")
def mixed():
    """The Stanford arm (five revolute joints and a prismatic one) in a `units cm, deg` program."""
    session, result = run(MIXED)
    return session, result, plot.plot_figure(result.trajectories, result.plan, session.models, result.units)


def data_axes(figure) -> list:
    return [ax for ax in figure.axes if ax.axison]


def lines(figure, prefix: str) -> list:
    return [line for ax in figure.axes for line in ax.get_lines() if (line.get_gid() or "").startswith(prefix)]


def png_size(data: bytes) -> tuple[int, int]:
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and data[12:16] == b"IHDR"
    return struct.unpack(">II", data[16:24])


def test_the_png_is_at_least_1000_pixels_wide_and_grows_with_the_arms():
    sizes = []
    for source in (SLIDE, SLIDE + "arm d = onelink; move d to joints(1*rad);"):
        session, result = run(source)
        out = io.BytesIO()
        plot.write_plot(out, result.trajectories, result.plan, session.models, result.units)
        sizes.append(png_size(out.getvalue()))
    assert sizes[0][0] == sizes[1][0] == round(plot.WIDTH * plot.DPI) >= 1000
    assert abs(sizes[1][1] - 2 * sizes[0][1]) <= 1  # one section per arm


def test_joints_are_grouped_by_unit_in_the_programs_units(mixed):
    _, _, figure = mixed
    labels = [(ax.get_xlabel(), ax.get_ylabel()) for ax in data_axes(figure)]
    assert labels == [("", "position [deg]"), ("", "velocity [deg/s]"), ("t [s]", "acceleration [deg/s²]"),
                      ("", "position [cm]"), ("", "velocity [cm/s]"), ("t [s]", "acceleration [cm/s²]"),
                      ("x [cm]", "y [cm]"), ("x [cm]", "z [cm]")]
    revolute, prismatic = data_axes(figure)[0], data_axes(figure)[3]
    curves = {line.get_gid() for line in revolute.get_lines() if line.get_gid().startswith("q")}
    assert curves == {"q1", "q2", "q4", "q5", "q6"}
    q3 = next(line for line in prismatic.get_lines() if line.get_gid() == "q3")
    assert q3.get_ydata()[0] == pytest.approx(50.0)  # joints(..., 50, ...) in cm
    q1 = next(line for line in revolute.get_lines() if line.get_gid() == "q1")
    assert q1.get_ydata()[0] == pytest.approx(10.0)  # and 10 deg


def test_a_prismatic_arm_in_si_units_has_metres_and_no_angle_axis():
    session, result = run(SLIDE)
    figure = plot.plot_figure(result.trajectories, result.plan, session.models, result.units)
    assert [ax.get_ylabel() for ax in data_axes(figure)] == [
        "position [m]", "velocity [m/s]", "acceleration [m/s²]", "y [m]", "z [m]"]


@pytest.mark.parametrize(("words", "angle", "length"), [("inches, degrees", "deg", "in"), ("mm, rad", "rad", "mm")])
def test_unit_words_are_shown_by_their_symbols(words, angle, length):
    session, result = run(f"units {words};\narm s = stanford_arm;\nmove s to joints(0, 0, 40*cm, 0, 0, 0);\n")
    figure = plot.plot_figure(result.trajectories, result.plan, session.models, result.units)
    ylabels = [ax.get_ylabel() for ax in data_axes(figure)]
    assert f"position [{angle}]" in ylabels and f"position [{length}]" in ylabels


def test_every_joint_has_dashed_limit_lines_in_its_colour_and_unit(mixed):
    session, _, figure = mixed
    model = session.arms["s"].model
    expected = {("position", "lower"): model.qmin, ("position", "upper"): model.qmax,
                ("velocity", "lower"): -model.vmax, ("velocity", "upper"): model.vmax,
                ("acceleration", "lower"): -model.amax, ("acceleration", "upper"): model.amax}
    for (quantity, side), values in expected.items():
        for j in range(6):
            (limit,) = lines(figure, f"limit:{quantity}:q{j + 1}:{side}")
            size = 0.01 if j == 2 else DEG
            assert limit.get_ydata()[0] == pytest.approx(values[j] / size)
            assert limit.get_linestyle() == "--"
            (curve,) = [c for c in limit.axes.get_lines() if c.get_gid() == f"q{j + 1}"]
            assert limit.get_color() == curve.get_color()


def test_limits_within_reach_are_in_view(mixed):
    _, _, figure = mixed
    acceleration = data_axes(figure)[2]
    low, high = acceleration.get_ylim()
    limits = [line.get_ydata()[0] for line in acceleration.get_lines() if line.get_gid().startswith("limit:")]
    assert len(limits) == 10 and low < min(limits) and max(limits) < high
    assert acceleration.get_title(loc="right") == ""


def test_limits_far_beyond_a_slow_motion_are_off_the_scale_and_listed_above_it():
    session, result = run("units deg;\narm p = planar2r from joints(0, 90);\n"
                          "move p to joints(1, 89) with duration = 10*seconds;\n")
    figure = plot.plot_figure(result.trajectories, result.plan, session.models, result.units)
    velocity = data_axes(figure)[1]
    vmax = session.arms["p"].model.vmax[0] / DEG
    assert lines(figure, "limit:velocity:q1:upper")  # drawn, though off the scale
    assert velocity.get_ylim()[1] < 0.1 * vmax
    assert velocity.get_title(loc="right") == f"limits off scale: ±{vmax:.4g} deg/s"


def test_motions_and_segments_are_marked_and_labelled_with_their_source_lines(mixed):
    _, result, figure = mixed
    first, second = result.plan.motions
    position = data_axes(figure)[0]
    starts = {line.get_gid(): line.get_xdata()[0] for line in position.get_lines()
              if line.get_gid().startswith("motion:")}
    assert starts == {"motion:3": first.t0, "motion:4": second.t0, "motion:end": second.t1}
    segments = [line.get_xdata()[0] for line in position.get_lines() if line.get_gid() == "segment"]
    assert segments == [second.segments[1].t0]
    (top,) = position.child_axes
    assert [t.get_text() for t in top.get_xticklabels()] == ["line 3", "line 4"]
    assert list(top.get_xticks()) == [first.t0, second.t0]


def test_the_tool_path_is_seen_from_above_and_from_the_side_with_markers(mixed):
    _, result, figure = mixed
    tool = result.trajectories["s"].tool / 0.01  # [cm]
    above, side = data_axes(figure)[-2:]
    for ax, axis in ((above, 1), (side, 2)):
        assert ax.get_aspect() == 1.0
        marks = {line.get_gid(): line for line in ax.get_lines()}
        np.testing.assert_allclose(marks["path"].get_ydata(), tool[:, axis])
        assert marks["start"].get_xydata().tolist() == [[tool[0, 0], tool[0, axis]]]
        assert len(marks["via"].get_xdata()) == 1
        ends = marks["end"].get_xydata()
        assert len(ends) == 2
        np.testing.assert_allclose(ends[-1], [tool[-1, 0], tool[-1, axis]], atol=1e-6)
        assert sorted(t.get_text() for t in ax.texts) == ["line 3", "line 4"]
    via = result.plan.motions[1].segments[0].via  # the path point, as the tool reaches it
    point = result.trajectories["s"].tool_poses(via[None, :])[1][0] / 0.01
    (via_mark,) = [line for line in above.get_lines() if line.get_gid() == "via"]
    np.testing.assert_allclose(via_mark.get_xydata()[0], point[:2])


def test_the_legends_sit_beside_the_curves(mixed):
    _, _, figure = mixed
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    FigureCanvasAgg(figure).draw()
    panels = data_axes(figure)
    assert all(ax.get_legend() is None for ax in panels)
    legends = [ax.get_legend() for ax in figure.axes if not ax.axison]
    assert len(legends) == 2 and all(legend is not None for legend in legends)
    renderer = figure.canvas.get_renderer()
    for legend in legends:
        box = legend.get_window_extent(renderer)
        assert not any(box.overlaps(ax.get_window_extent(renderer)) for ax in panels)
    texts = [t.get_text() for t in legends[0].get_texts()]
    assert texts[:6] == ["q1", "q2", "q3", "q4", "q5", "q6"] and "limit" in texts
    assert [t.get_text() for t in legends[1].get_texts()] == ["tool path", "start", "via point", "motion end"]


def test_a_run_without_arms_is_a_figure_that_says_so():
    figure = plot.plot_figure({}, almove.Session().run("print(1);").plan, {})
    assert figure.get_size_inches()[0] * plot.DPI >= 1000
    assert [t.get_text() for ax in figure.axes for t in ax.texts] == ["no arm moved"]


def test_the_command_draws_in_the_programs_units(tmp_path, monkeypatch):
    """``almove run --plot`` hands the plot the program's units and the arms' models."""
    from almove.cli import main

    program = tmp_path / "prog.al"
    program.write_text(MIXED, encoding="utf-8")
    drawn = []
    figure_of = plot.plot_figure
    monkeypatch.setattr(plot, "plot_figure", lambda *a, **k: drawn.append(figure_of(*a, **k)) or drawn[-1])
    out = tmp_path / "p.png"
    assert main(["run", str(program), "--quiet", "--plot", str(out)]) == 0
    assert png_size(out.read_bytes())[0] >= 1000
    (figure,) = drawn
    assert "position [cm]" in [ax.get_ylabel() for ax in figure.axes]
    assert lines(figure, "limit:velocity:q3:upper")
