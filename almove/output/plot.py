"""``--plot FILE.png``: position, velocity and acceleration of every joint against time, in the
style of Craig's Fig. 7.3, and the tool path of every arm, drawn to be printed.

Per arm: the joints grouped by unit (revolute joints in the program's angle unit, prismatic ones
in its length unit, from its ``units`` statement), each quantity with the joints' limits as
dashed lines in the joints' colours, the motions' starts labelled with their source lines and
the segments' boundaries marked; then the tool path seen from above (x-y) and from the side
(x-z) at equal scale, with the start, the via points and each motion's end marked. The legends
sit beside the panels, never on the curves.

Matplotlib is an optional dependency (the ``plot`` extra): without it, a clear error.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from ..kinematics.catalog import JointType
from ..kinematics.model import ArmModel
from ..lang.units import SI_UNITS
from ..planning.plan import Motion, Plan
from ..values.units import UNIT_WORDS

PLOT_HINT = "install the plot extra: pip install 'almove[plot]'"


class PlotUnavailable(Exception):
    """Matplotlib is not installed."""


def require_matplotlib() -> None:
    """Raise :class:`PlotUnavailable` now if matplotlib is missing, so that ``--plot`` fails
    before a long run rather than after it."""
    _pyplot()


def _pyplot():
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise PlotUnavailable(f"--plot needs matplotlib, which is not installed; {PLOT_HINT}") from None
    return plt


def write_plot(path_or_file, trajectories: dict, plan: Plan, models: Mapping[str, ArmModel],
               units: Mapping[str, str] | None = None) -> None:
    """The figure of :func:`plot_figure` as a PNG, WIDTH * DPI pixels wide."""
    _pyplot()
    import matplotlib

    with matplotlib.rc_context(_FONTS):
        figure = plot_figure(trajectories, plan, models, units)
        figure.savefig(path_or_file, format="png", dpi=DPI)


#: The figure's width [in] and resolution [dots per inch]: 1200 pixels, and text that stays
#: legible (8 points and more) on an A4 or letter page.
WIDTH, DPI = 12.0, 100
_JOINT_ROW, _PATH_ROW, _TITLE_ROW = 2.3, 4.2, 0.5  # [in] the height of a row of panels
_LEGEND_COLUMN = 0.24  # the legends' column, as a fraction of a panel column's width
_FONTS = {"font.size": 12, "axes.titlesize": 13, "axes.labelsize": 12, "xtick.labelsize": 11,
          "ytick.labelsize": 11, "legend.fontsize": 11, "figure.titlesize": 14}
_SYMBOLS = {"degrees": "deg", "radians": "rad", "inch": "in", "inches": "in"}
_QUANTITIES = (("position", "", 0), ("velocity", "/s", 1), ("acceleration", "/s²", 2))
_LINE_LABEL = 0.8  # [in] the room a source-line label takes on the time axis
_REACH = 1.0  # a limit farther from the curves than this times their span is off the scale
_DASH = 4.0  # [line widths] the dashes of limit lines
_TARGET_LABELS = 10  # the motions' ends are labelled with their lines up to this many motions


@dataclass(frozen=True)
class _Group:
    """Joints of one unit: ``joints`` (indices), their ``kind``, and how the plot shows them:
    values [SI] divided by ``size`` are in ``symbol``."""

    kind: JointType
    joints: tuple[int, ...]
    size: float
    symbol: str


def _unit(word: str) -> tuple[float, str]:
    """(size in SI units, symbol) of a length or angle unit word."""
    return UNIT_WORDS[word][0], _SYMBOLS.get(word, word)


def _groups(model: ArmModel, units: Mapping[str, str]) -> list[_Group]:
    groups = []
    for kind, key in ((JointType.REVOLUTE, "angle"), (JointType.PRISMATIC, "length")):
        joints = tuple(j for j, k in enumerate(model.joint_types) if k is kind)
        if joints:
            groups.append(_Group(kind, joints, *_unit(units[key])))
    return groups


def plot_figure(trajectories: Mapping, plan: Plan, models: Mapping[str, ArmModel],
                units: Mapping[str, str] | None = None):
    """The plot as a matplotlib ``Figure`` (no pyplot state): one section per arm of
    ``trajectories``, its limits from ``models`` (per arm name: ``Session.models``), lengths and
    angles in ``units`` (``Result.units``; SI where None). Every curve, limit line, boundary and
    marker has a ``gid`` saying what it is (``q2``, ``limit:velocity:q2:upper``, ``motion:12``,
    ``segment``, ``start``, ``via``, ``end``, ...), and each panel's label names its unit."""
    from matplotlib.figure import Figure

    units = {**SI_UNITS, **(units or {})}
    arms = list(trajectories)
    if not arms:
        figure = Figure(figsize=(WIDTH, 2.0))
        ax = figure.add_subplot()
        ax.text(0.5, 0.5, "no arm moved", ha="center", va="center")
        ax.set_axis_off()
        return figure
    heights = [_TITLE_ROW + 3 * _JOINT_ROW + _PATH_ROW for _ in arms]
    figure = Figure(figsize=(WIDTH, sum(heights)), layout="constrained")
    sections = figure.subfigures(len(arms), 1, height_ratios=heights, squeeze=False)[:, 0]
    for section, name in zip(sections, arms):
        motions = [m for m in plan.motions if m.arm == name]
        _draw_arm(section, name, trajectories[name], motions, models[name], units)
    return figure


def _colours(dof: int) -> list:
    from matplotlib import colormaps

    cmap = colormaps["tab10" if dof <= 10 else "tab20"]
    return [cmap(j % cmap.N) for j in range(dof)]


def _draw_arm(section, name: str, tr, motions: list[Motion], model: ArmModel, units: Mapping[str, str]) -> None:
    from matplotlib.lines import Line2D

    groups = _groups(model, units)
    colours = _colours(model.dof)
    names = [f"q{j + 1}" for j in range(model.dof)]
    labels = [n if not model.joint_names or model.joint_names[j] == n else f"{n} ({model.joint_names[j]})"
              for j, n in enumerate(names)]
    kinds = ", ".join(f"{len(g.joints)} {g.kind.value}" for g in groups)
    section.suptitle(f"{name}: {model.name}, {kinds} joint{'s' * (model.dof != 1)}", fontweight="bold")
    grid = section.add_gridspec(4, 3, width_ratios=[1, 1, _LEGEND_COLUMN],
                                height_ratios=[_JOINT_ROW] * 3 + [_PATH_ROW])
    columns = [slice(0, 2)] if len(groups) == 1 else [0, 1]
    width = WIDTH * (3 - len(groups)) / (2 + _LEGEND_COLUMN)  # [in] about, of a time axis
    gap = (tr.t[-1] - tr.t[0]) * _LINE_LABEL / width  # [s] source-line labels at least this far apart
    first = None
    for group, column in zip(groups, columns):
        for row, (quantity, per, order) in enumerate(_QUANTITIES):
            ax = section.add_subplot(grid[row, column], sharex=first)
            first = first or ax
            values = (tr.q, tr.qd, tr.qdd)[order][:, list(group.joints)] / group.size
            for j, column_values in zip(group.joints, values.T):
                ax.plot(tr.t, column_values, color=colours[j], linewidth=1.5, gid=names[j],
                        marker="o" if len(tr.t) == 1 else None)  # an arm that never moved: one sample
            limits = _limit_lines(ax, model, group, quantity, colours, names)
            _fit(ax, values, limits, f"{group.symbol}{per}")
            _boundaries(ax, motions, labelled=row == 0, gap=gap)
            ax.set_ylabel(f"{quantity} [{group.symbol}{per}]")
            ax.grid(True, linewidth=0.4, alpha=0.6)
            ax.tick_params(labelsize=_FONTS["xtick.labelsize"])
            if row == 0 and len(groups) > 1:
                ax.set_title(f"{group.kind.value} joints", loc="left", fontsize=_FONTS["axes.titlesize"])
            if row == 2:
                ax.set_xlabel("t [s]")
            else:
                ax.tick_params(labelbottom=False)
    key = section.add_subplot(grid[0:3, 2])
    key.set_axis_off()
    handles = [Line2D([], [], color=colours[j], linewidth=2, label=labels[j]) for j in range(model.dof)]
    handles += [Line2D([], [], color="0.3", linestyle=(0, (4, 2)), linewidth=1.2, label="limit"),
                Line2D([], [], color="0.45", linewidth=1.0, label="motion starts\n(its line)"),
                Line2D([], [], color="0.6", linestyle=":", linewidth=1.0, label="segment\nboundary")]
    key.legend(handles=handles, loc="upper left", borderaxespad=0, frameon=False,
               fontsize=_FONTS["legend.fontsize"])
    _tool_path(section, grid, tr, motions, units)


def _limit_lines(ax, model: ArmModel, group: _Group, quantity: str, colours: list,
                 names: list[str]) -> list[float]:
    """The joints' limits as dashed lines in their colours; returns their values. Joints that
    share a limit share its line: their dashes alternate along it, so that each colour shows."""
    drawn: list[float] = []
    bounds = {"position": (("lower", model.qmin, 1.0), ("upper", model.qmax, 1.0)),
              "velocity": (("lower", model.vmax, -1.0), ("upper", model.vmax, 1.0)),
              "acceleration": (("lower", model.amax, -1.0), ("upper", model.amax, 1.0))}[quantity]
    for side, limits, sign in bounds:
        at: dict[float, list[int]] = {}
        for j in group.joints:
            value = sign * float(limits[j]) / group.size
            if np.isfinite(value):
                at.setdefault(round(value, 9), []).append(j)
        for value, joints in at.items():
            n = len(joints)  # each joint's dash, then a gap as long, then the others' dashes
            for i, j in enumerate(joints):
                style = (2 * _DASH * (n - i), (_DASH, _DASH * (2 * n - 1)))
                ax.axhline(value, color=colours[j], linewidth=1.3, linestyle=style,
                           gid=f"limit:{quantity}:{names[j]}:{side}", zorder=1.5)
            drawn.append(value)
    return drawn


def _fit(ax, values: np.ndarray, limits: list[float], unit: str) -> None:
    """The panel's vertical range: the curves' and every limit within _REACH times their
    span of them; limits farther out stay off the scale, listed above the panel, so that
    slow motions are not drawn as flat lines between far limits."""
    finite = values[np.isfinite(values)]
    if not finite.size:
        return
    lo, hi = float(finite.min()), float(finite.max())
    span = hi - lo
    if span <= 1e-12 * max(1.0, abs(lo), abs(hi)):  # nothing moves: the limits give the scale
        return
    near = [v for v in limits if lo - _REACH * span <= v <= hi + _REACH * span]
    far = sorted(set(limits) - set(near))
    lo, hi = min([lo, *near]), max([hi, *near])
    pad = 0.05 * (hi - lo)
    ax.set_ylim(lo - pad, hi + pad)
    if far:
        symmetric = all(-v in far for v in far)
        shown = [f"±{v:.4g}" for v in far if v > 0] if symmetric else [f"{v:.4g}" for v in far]
        text = ", ".join(shown if len(shown) <= 3 else [shown[0], "...", shown[-1]])
        ax.set_title(f"limits off scale: {text} {unit}", loc="right", fontsize=_FONTS["xtick.labelsize"] - 1,
                     color="0.3")


def _boundaries(ax, motions: list[Motion], labelled: bool, gap: float) -> None:
    """Vertical lines where each motion starts (and the last ends) and, dotted, where its
    segments meet; if ``labelled``, the motions' source lines above them, at least ``gap`` [s]
    apart (a label closer to the one before is left out)."""
    starts = []  # a run of motions from one line (a loop's) is labelled at its first
    for i, m in enumerate(motions):
        ax.axvline(m.t0, color="0.45", linewidth=1.0, zorder=0.5, gid=f"motion:{m.line}")
        if i == 0 or motions[i - 1].line != m.line:
            starts.append((m.t0, f"line {m.line}"))
        for s in m.segments[1:]:
            ax.axvline(s.t0, color="0.6", linewidth=1.0, linestyle=":", zorder=0.5, gid="segment")
    if motions:
        ax.axvline(motions[-1].t1, color="0.45", linewidth=1.0, zorder=0.5, gid="motion:end")
    if labelled and starts:
        top = ax.secondary_xaxis("top")
        shown: list[tuple[float, str]] = []
        for t, text in starts:
            if not shown or t - shown[-1][0] >= gap:
                shown.append((t, text))
        top.set_xticks([t for t, _ in shown], [text for _, text in shown])
        top.tick_params(labelsize=_FONTS["xtick.labelsize"] - 1, length=3)


def _tool_path(section, grid, tr, motions: list[Motion], units: Mapping[str, str]) -> None:
    """The tool path from above (x-y) and from the side (x-z), equal scale, with markers."""
    size, symbol = _unit(units["length"])
    path = tr.tool / size
    vias, ends = _path_points(tr, motions)
    marker = 8 if len(ends) + len(vias) <= 2 * _TARGET_LABELS else 5  # [points], smaller when many
    key = section.add_subplot(grid[3, 2])
    key.set_axis_off()
    for column, (axis, title) in enumerate(((1, "from above (x-y)"), (2, "from the side (x-z)"))):
        ax = section.add_subplot(grid[3, column])
        ax.plot(path[:, 0], path[:, axis], color="tab:blue", linewidth=1.6, gid="path", label="tool path")
        ax.plot(path[:1, 0], path[:1, axis], "o", color="tab:green", markersize=13, markeredgecolor="black",
                markeredgewidth=0.6, linestyle="none", gid="start", label="start")  # under an end there
        if len(vias):
            ax.plot(vias[:, 0] / size, vias[:, axis] / size, "D", color="tab:orange", markersize=marker - 1,
                    markeredgecolor="black", markeredgewidth=0.6, linestyle="none", gid="via", label="via point",
                    zorder=2.2)  # over an end at the same point (an approach seen from above)
        if len(ends):
            ax.plot(ends[:, 0] / size, ends[:, axis] / size, "s", color="tab:red", markersize=marker,
                    markeredgecolor="black", markeredgewidth=0.6, linestyle="none", gid="end", label="motion end")
            if len(motions) <= _TARGET_LABELS:
                _label_ends(ax, ends / size, motions, axis)
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel(f"x [{symbol}]")
        ax.set_ylabel(f"{'yz'[axis - 1]} [{symbol}]")
        ax.set_title(f"tool path {title}")
        ax.grid(True, linewidth=0.4, alpha=0.6)
        ax.tick_params(labelsize=_FONTS["xtick.labelsize"])
    key.legend(*ax.get_legend_handles_labels(), loc="upper left", borderaxespad=0, frameon=False,
               fontsize=_FONTS["legend.fontsize"])


def _path_points(tr, motions: list[Motion]) -> tuple[np.ndarray, np.ndarray]:
    """The tool's points [m] in the station at the motions' via points (the path points a
    segment aims at; a Cartesian motion passes through them) and at each motion's end."""
    if tr.tool_poses is None:
        return np.zeros((0, 3)), np.zeros((0, 3))
    vias = [s.via if getattr(s, "via", None) is not None else s.q1 for m in motions for s in m.segments[:-1]]
    ends = [m.end for m in motions]

    def points(qs: list) -> np.ndarray:
        return tr.tool_poses(np.array(qs, dtype=float))[1] if qs else np.zeros((0, 3))

    return points(vias), points(ends)


def _label_ends(ax, ends: np.ndarray, motions: list[Motion], axis: int) -> None:
    """Each motion's end labelled "line N" (the lines of ends at one point joined)."""
    scale = max(float(np.ptp(ends[:, [0, axis]])), 1e-12)
    at: dict[tuple[float, float], tuple[np.ndarray, list[str]]] = {}
    for point, m in zip(ends, motions):
        spot = (round(point[0] / scale, 3), round(point[axis] / scale, 3))
        lines = at.setdefault(spot, (point, []))[1]
        if str(m.line) not in lines:
            lines.append(str(m.line))
    for point, lines in at.values():
        ax.annotate(f"line{'s' * (len(lines) > 1)} {', '.join(lines)}", (point[0], point[axis]), xytext=(6, 6),
                    textcoords="offset points", fontsize=_FONTS["legend.fontsize"] - 1, gid="end-label")
