"""``--plot FILE.png``: position, velocity and acceleration of every joint against time, in the
style of Craig's Fig. 7.3 (segment boundaries marked), and the tool path of every arm.

Matplotlib is an optional dependency (the ``plot`` extra): without it, a clear error.
"""

from __future__ import annotations

from ..planning.plan import Plan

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


def write_plot(path_or_file, trajectories: dict, plan: Plan) -> None:
    """One column per arm: q, qd, qdd against time, then the tool path seen from above (x-y)
    and from the side (x-z)."""
    plt = _pyplot()
    arms = list(trajectories)
    if not arms:
        fig, ax = plt.subplots(figsize=(6, 2))
        ax.text(0.5, 0.5, "no arm moved", ha="center", va="center")
        ax.set_axis_off()
        fig.savefig(path_or_file, format="png", dpi=100)
        plt.close(fig)
        return
    fig, axes = plt.subplots(4, len(arms), figsize=(6.5 * len(arms), 12), squeeze=False)
    for column, name in enumerate(arms):
        tr = trajectories[name]
        boundaries = sorted({s.t0 for m in plan.motions if m.arm == name for s in m.segments}
                            | {m.t1 for m in plan.motions if m.arm == name})
        for row, (values, label) in enumerate(((tr.q, "position [rad | m]"), (tr.qd, "velocity [/s]"),
                                               (tr.qdd, "acceleration [/s^2]"))):
            ax = axes[row][column]
            for j in range(values.shape[1]):
                ax.plot(tr.t, values[:, j], label=f"q{j + 1}", linewidth=1.2)
            for b in boundaries:
                ax.axvline(b, color="0.7", linewidth=0.8, linestyle="--", zorder=0)
            ax.set_ylabel(label)
            ax.grid(True, linewidth=0.3)
            if row == 0:
                ax.set_title(f"{name}: joints")
                ax.legend(loc="best", fontsize="small", ncol=min(values.shape[1], 4))
            if row == 2:
                ax.set_xlabel("t [s]")
        ax = axes[3][column]
        ax.plot(tr.tool[:, 0], tr.tool[:, 1], label="x-y (from above)")
        ax.plot(tr.tool[:, 0], tr.tool[:, 2], label="x-z (from the side)", linestyle="--")
        ax.plot(tr.tool[:1, 0], tr.tool[:1, 1], "o", color="green", label="start")
        ax.plot(tr.tool[-1:, 0], tr.tool[-1:, 1], "s", color="red", label="end")
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y or z [m]")
        ax.set_title(f"{name}: tool path")
        ax.legend(loc="best", fontsize="small")
        ax.grid(True, linewidth=0.3)
    fig.tight_layout()
    fig.savefig(path_or_file, format="png", dpi=90)
    plt.close(fig)

