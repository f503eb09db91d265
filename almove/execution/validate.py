"""An independent check of a run's sampled trajectories against the arms' limits.

The interpreter checks each motion's own samples as it executes it (executor.check_samples);
this module checks what a run hands back: every row of every arm's merged trajectory, including
the rows a motion gets from other arms' samples, pauses and hand moves, and the rows where one
motion ends and the next begins. Usage::

    session = almove.Session()
    result = session.run(source)
    assert validate(result.trajectories, session.models) == []

It takes plain data (trajectories and models), so it sits below the session that makes them.

Checked, per arm and sample: ``t``, ``q``, ``qd`` and ``qdd`` are finite; ``t`` increases
strictly; ``qmin <= q <= qmax``, ``|qd| <= vmax`` and ``|qdd| <= amax`` per joint, within

- position: ``LIMIT_RTOL * max(1, qmax - qmin)`` [rad or m], a billionth of the joint's
  range, and never less than 1e-9 rad (or m) so that a bound at or near zero still has slack;
- velocity and acceleration: ``LIMIT_RTOL * limit + RATE_ATOL`` (a billionth of the limit plus
  1e-12 /s or /s^2),

the one tolerance of :mod:`~almove.execution.limits`, which the interpreter's own checks use.

Why these numbers: the planner holds joint-space motions to their limits at the polynomials'
exact extremes (solved in closed form), and the interpreter checks every sample of a Cartesian
motion, so a sample may cross a bound only by floating-point rounding; a row a motion was not
checked at (another arm's sample time) is held to the same standard. Evaluating a polynomial
or a finite difference of joint values of order one rounds at about 1e-15 of that order; 1e-9
leaves six orders of magnitude for that, and is still a nanoradian (or nanometre) of position
and a billionth of a rate limit, far below anything a controller could follow. It is also the
slack the interpreter itself grants (``execution/limits.py``, ``ArmModel.within_limits`` for
targets), so a violation here is a breach of the documented contract, never a disagreement
about rounding: a target accepted a nanoradian beyond its bound passes both. The absolute
1e-12 on rates adds nothing for any real limit; it only keeps the test meaningful if a limit
were ever as small as its own rounding.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from ..errors import Quantity
from ..kinematics.model import ArmModel
from .limits import LIMIT_RTOL, RATE_ATOL, Kind, Violation, position_slack, rate_slack
from .trajectory import Trajectory

POSITION_RTOL = RATE_RTOL = LIMIT_RTOL  # the one tolerance of execution/limits.py
__all__ = ["POSITION_RTOL", "RATE_ATOL", "RATE_RTOL", "Kind", "Quantity", "Violation", "validate",
           "validate_trajectory"]
_ORDER = (Quantity.TIME, Quantity.POSITION, Quantity.VELOCITY, Quantity.ACCELERATION)


def validate(trajectories: Mapping[str, Trajectory], models: Mapping[str, ArmModel]) -> list[Violation]:
    """Every wrong sample of every arm's trajectory (per arm name, as a run's result holds
    them), arm by arm in their order, each arm's in sample order. ``models`` gives each arm's
    limits (a session's ``models``); raises KeyError for an arm it does not have."""
    violations: list[Violation] = []
    for arm, trajectory in trajectories.items():
        violations += validate_trajectory(arm, trajectory, models[arm])
    return violations


def validate_trajectory(arm: str, trajectory: Trajectory, model: ArmModel) -> list[Violation]:
    """Every wrong sample of one arm's trajectory, in sample order (see the module docstring
    for what is checked and within what tolerance). Raises ValueError if the arrays' shapes do
    not fit together or the model's number of joints."""
    t = np.asarray(trajectory.t, dtype=float)
    if t.ndim != 1:
        raise ValueError(f"the times of {arm} are {t.shape}, not one row of {len(t)} times")
    checks = (  # quantity, values (N, dof), lower and upper bounds (dof,), slack (dof,)
        (Quantity.POSITION, trajectory.q, model.qmin, model.qmax, position_slack(model.qmin, model.qmax)),
        (Quantity.VELOCITY, trajectory.qd, -model.vmax, model.vmax, rate_slack(model.vmax)),
        (Quantity.ACCELERATION, trajectory.qdd, -model.amax, model.amax, rate_slack(model.amax)),
    )
    found = _time_violations(arm, t)
    for quantity, values, low, high, slack in checks:
        values = np.asarray(values, dtype=float)
        if values.shape != (len(t), model.dof):
            raise ValueError(f"the {quantity.value}s of {arm} are {values.shape}, not "
                             f"({len(t)}, {model.dof}) for {len(t)} times and {model.dof} joints")
        found += _joint_violations(arm, t, quantity, values, low, high, slack)
    found.sort(key=lambda v: (v.index, _ORDER.index(v.quantity), -1 if v.joint is None else v.joint))
    return found


def _time_violations(arm: str, t: np.ndarray) -> list[Violation]:
    """Time stamps that are not finite, or not later than the one before."""
    found = [Violation(None, float(t[i]), float(t[i]), None, Quantity.TIME, Kind.NOT_FINITE, int(i), arm)
             for i in np.flatnonzero(~np.isfinite(t))]
    later = np.flatnonzero(t[1:] <= t[:-1]) + 1  # a NaN compares false: it is reported above
    found += [Violation(None, float(t[i]), float(t[i]), float(t[i - 1]), Quantity.TIME, Kind.NOT_INCREASING,
                        int(i), arm) for i in later]
    return found


def _joint_violations(arm: str, t: np.ndarray, quantity: Quantity, values: np.ndarray,
                      low: np.ndarray, high: np.ndarray, slack: np.ndarray) -> list[Violation]:
    """Samples (N x dof) that are not finite, or beyond [low - slack, high + slack] per joint."""
    finite = np.isfinite(values)
    found = [Violation(int(j), float(t[i]), float(values[i, j]), None, quantity, Kind.NOT_FINITE, int(i), arm)
             for i, j in np.argwhere(~finite)]
    for bound, beyond in ((low, values < low - slack), (high, values > high + slack)):
        # An infinite value is beyond every bound but was reported as not finite already.
        found += [Violation(int(j), float(t[i]), float(values[i, j]), float(bound[j]), quantity,
                            Kind.BEYOND_LIMIT, int(i), arm) for i, j in np.argwhere(beyond & finite)]
    return found
