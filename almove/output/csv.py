"""``--csv FILE``: one row per sample (DESIGN.md, "Command line").

Header ``t``, then for each arm in the order the arms came to exist: ``ARM.q1..ARM.qN``,
``ARM.qd1..``, ``ARM.qdd1..``, ``ARM.x``, ``ARM.y``, ``ARM.z`` (the tool point in the station),
``ARM.rx``, ``ARM.ry``, ``ARM.rz`` (the tool's orientation in the station as a rotation vector,
as URScript's poses write it: the axis times the angle in rad), ``ARM.hand``; ARM in lower case, SI units, numbers as Python's ``repr`` of the float (they
round-trip). Rows are written in blocks, so the file is streamed rather than built whole.
"""

from __future__ import annotations

from typing import TextIO

import numpy as np

from ..execution.trajectory import Recording

BLOCK = 4096  # rows sampled and formatted at a time


def header(trajectories: Recording) -> list[str]:
    columns = ["t"]
    for name in trajectories:
        arm = name.lower()
        dof = trajectories.dof(name)
        for prefix in ("q", "qd", "qdd"):
            columns += [f"{arm}.{prefix}{j + 1}" for j in range(dof)]
        columns += [f"{arm}.{c}" for c in ("x", "y", "z", "rx", "ry", "rz", "hand")]
    return columns


def write_csv(out: TextIO, trajectories: Recording, progress=None) -> None:
    """The run's samples, sampled and written BLOCK rows at a time: a long run's CSV is never
    held whole, in memory or as text."""
    out.write(",".join(header(trajectories)) + "\n")
    if not trajectories:
        return
    total, done = len(trajectories.t), 0
    for block in trajectories.blocks(BLOCK):
        parts = [next(iter(block.values())).t[:, None]]
        for tr in block.values():
            parts += [tr.q, tr.qd, tr.qdd, tr.tool, tr.tool_rotation, tr.hand[:, None]]
        rows = np.hstack(parts)
        out.write("".join(",".join(map(repr, row)) + "\n" for row in rows.tolist()))
        done += len(rows)
        if progress is not None:
            progress(done, total)
