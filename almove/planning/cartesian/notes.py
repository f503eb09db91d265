"""What the summary line and the errors of a Cartesian motion say."""

from __future__ import annotations


import numpy as np

from ...errors import LimitError, Quantity
from ...execution.limits import Violation, ceil_ms
from ..request import Relation


def motion_notes(req, path, duration: float, asked: float, law=None, grid=None) -> list[str]:
    """How much longer than asked the motion runs; where it passes near a singularity (a
    joint's rate along the path peaks sharply there, and the timing slows for it); how near
    each blended via point the path passes."""
    notes = []
    if law is not None and grid is not None:
        s, dq, jac = grid
        peaked = [j for j in range(dq.shape[1]) if rate_peaks(s, dq[:, j])]
        smallest = _smallest_singular_values(jac) if peaked else None
        i = int(np.argmin(smallest)) if peaked else 0
        if peaked and near_singularity(smallest):
            j = max(peaked, key=lambda j: float(np.abs(dq[i, j]) / req.limits.vmax[j]))
            where = float(s[i])
            t = req.t0 + float(law.times_at(np.array([where]))[0])
            notes.append(f"slows near t = {t:.3f} s, where the path passes near a singularity of the arm "
                         f"(joint {j + 1} turns fastest there)")
    spec = req.duration
    if spec is not None and spec.relation is not None and duration > asked * (1 + 1e-6):
        notes.append(f"stretched {duration / asked:.3f}x to stay within the joint limits")
    misses = [(i, m) for i, m in enumerate(path.misses) if m > 1e-9]
    if misses and any(k == "blend" for k in path.kinds):
        names = req.point_names[1:-1] if req.point_names else tuple(f"via point {i + 1}" for i in range(len(path.misses)))
        notes.append("passes " + ", ".join(f"{names[i]} within {m * 1000:.3g} mm" for i, m in misses))
    return notes


def _smallest_singular_values(jacobians: np.ndarray) -> np.ndarray:
    return np.linalg.svd(jacobians, compute_uv=False)[:, -1]


def near_singularity(smallest: np.ndarray, ratio: float = 0.3) -> bool:
    """Does the path pass near a singularity: the Jacobian's smallest singular value falling
    below ``ratio`` times its median along the path?"""
    return len(smallest) > 2 and float(np.min(smallest)) < ratio * float(np.median(smallest))


def rate_peaks(s: np.ndarray, rates: np.ndarray, ratio: float = 4.0) -> bool:
    """Does a joint's rate along the path (per unit s, at the grid s) peak sharply (its largest
    more than ``ratio`` times its mean over the path)? The mark of a path that passes near a
    singularity (Craig 7.41)."""
    mean = float(np.trapezoid(np.abs(rates), s) / (s[-1] - s[0])) if s[-1] > s[0] else 0.0
    return mean > 0 and float(np.max(np.abs(rates))) > ratio * mean


def limit_error(req, v: Violation | None, shortest: float, grid=None, pinned: bool = False,
                margin: tuple[float, float] | None = None) -> LimitError:
    """The LimitError of a duration too short for the path: the joint, its time, value and limit,
    and the shortest duration that fits, rounded up to the millisecond (which runs)."""
    spec = req.duration
    fits = ceil_ms(shortest)
    if v is None:  # a law that no grid point shows too fast: only rounding can bring this here
        return LimitError(f"the motion cannot be timed in {spec.value:.6g} s", spec.span or req.span,
                          hint=f"allow more time: `with duration >= {fits:.3f}*seconds`")
    unit = req.limits.units[v.joint] + v.quantity.per
    singular = grid is not None and rate_peaks(grid[0], grid[1][:, v.joint]) and \
        near_singularity(_smallest_singular_values(grid[2]))
    near = " (the path passes near a singularity of the arm)" if singular else ""
    if pinned:
        what = "with the `where duration`s given"
        hint = "give the pinned segments more time, or leave their durations to the planner"
        span = req.span
    else:
        relation = spec.relation.value if spec.relation is not Relation.GE else "="
        what = f"with duration {relation} {spec.value:.6g} s"
        hint = f"allow more time: `with duration >= {fits:.3f}*seconds`"
        span = spec.span or req.span
    if margin is not None:  # within the limit, but nearer it than the planner keeps to
        share = margin[0] if v.quantity is Quantity.VELOCITY else margin[1]
        limit = v.bound / share
        above = (f"within {(1 - share) * 100:.3g}% of its limit of {limit:.6g} {unit} (the planner keeps "
                 "that much below each limit, for the path between the points it checks)")
    else:
        above = f"above its limit of {v.bound:.6g} {unit}"
    return LimitError(
        f"{what}, joint {v.joint + 1} of {req.arm} would reach {v.quantity.with_article} of {abs(v.value):.6g} "
        f"{unit} at t = {v.time:.6g} s, {above}{near}", span, hint=hint,
        joint=v.joint, time=v.time, value=float(v.value), bound=v.bound, quantity=v.quantity,
        suggestion=None if pinned else fits)
