"""Executing a plan: its samples at the path-update rate, the run's sample budget, the limit
check of every sample, and the monitors that watch a motion sample by sample.

- :class:`SampleBudget` counts the samples of every motion, pause and hand movement before any
  is made (a run records at most MAX_SAMPLES), and keeps their times for the recording.
- :func:`execute` samples one motion, checks the samples against the arm's limits and runs its
  monitors: at each sample a callback gets the arm's :class:`ArmState` there and says whether
  a monitor stopped the motion; a stopped motion ends at that sample (:func:`truncate`).

The interpreter interprets statements and evaluates the monitors' conditions; what happens to
the samples is decided here (docs/motion.md, "Execution and the timeline").
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np

from ..errors import LimitError, SampleLimitError, Span
from ..kinematics.model import ArmModel
from ..planning.plan import Motion, Segment, sample_times
from .limits import first_violation
from .trajectory import merge_times

#: The samples a session records in all (motions, pauses and hand movements at the path-update
#: rate): about 200 bytes each per arm, so a run stays within a few gigabytes of memory.
MAX_SAMPLES = 10_000_000


def _count(n: float) -> str:
    """A number of samples: with thousands separators, or in scientific notation when huge."""
    return f"{n:,.0f}" if n < 1e15 else f"{n:.3g}"


class SampleBudget:
    """The samples of a run at ``rate`` [Hz]: counted before they are made, and their times
    kept (one array per motion, pause or hand movement) for the recording."""

    def __init__(self, rate: float, limit: int = MAX_SAMPLES):
        self.rate, self.limit = rate, limit
        self.groups: list[np.ndarray] = [np.zeros(1)]
        self.count = 1  # in groups, or that they would hold when only planning

    def reserve(self, duration: float, what: str, span: Span | None, commit: bool = True) -> None:
        """Count the samples of ``what`` lasting ``duration`` [s] (as sample_times makes them);
        more than the limit in all is a SampleLimitError (when only planning too, so that
        `almove plan` refuses what `almove run` would). ``commit``: keep them counted."""
        x = duration * self.rate
        needed = (math.floor(x + 1e-9) if x < 1e15 else x) + 1.0
        if self.count + needed <= self.limit:
            if commit:
                self.count += int(needed)
            return
        hint = "lower the path-update rate (--rate) or the duration"
        if needed > self.limit:
            raise SampleLimitError(f"{what} would take {_count(needed)} samples ({duration:.6g} s at {self.rate:.6g} "
                                   f"samples per second), more than the {self.limit:,} a run can record",
                                   span, hint=hint, samples=needed, limit=self.limit)
        raise SampleLimitError(f"with {what} the run would record {_count(self.count + needed)} samples, more "
                               f"than the {self.limit:,} it can hold", span, hint=hint + " of its motions and pauses",
                               samples=self.count + needed, limit=self.limit)

    def record(self, times: np.ndarray) -> None:
        self.groups.append(times)

    def record_span(self, t0: float, duration: float) -> None:
        """The samples of a pause or a hand movement: every 1/rate from t0, and its end."""
        self.groups.append(sample_times(t0, duration, self.rate))

    def times(self, end: float) -> np.ndarray:
        """Every recorded sample time, and ``end``, on one axis."""
        return merge_times(self.groups + [np.array([end])])


@dataclass(frozen=True)
class ArmState:
    """An arm at one sample of a motion: the time [s], and q, qd, qdd per joint."""

    t: float
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray


def execute(motion: Motion, arm: str, model: ArmModel, rate: float, span: Span | None,
            monitor: Callable[[ArmState], bool] | None = None) -> tuple[Motion, np.ndarray]:
    """Sample ``motion`` (of the arm named ``arm``) at ``rate``, check every sample against the
    model's limits, and call ``monitor`` at each sample until it returns True (a monitor's
    ``stop``): the motion then ends there. Returns the motion executed and its sample times.

    A joint-space motion's limits were checked when it was planned, on the exact extremes of
    its polynomials (between samples too), so it is sampled here only for monitors."""
    times = sample_times(motion.t0, motion.duration, rate)
    closed_form = all(isinstance(seg, Segment) for seg in motion.segments)
    if closed_form and monitor is None:
        return motion, times
    q, qd, qdd = motion.at(times)
    if not closed_form:
        check_samples(arm, model, times, q, qd, qdd, span)
    if monitor is not None:
        for i in range(len(times)):
            if monitor(ArmState(float(times[i]), q[i], qd[i], qdd[i])):
                return truncate(motion, times[i]), times[:i + 1]
    return motion, times


def check_samples(arm: str, model: ArmModel, times: np.ndarray, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray,
                  span: Span | None) -> None:
    """Every sample within the arm's limits, or a LimitError naming the first that is not."""
    v = first_violation(times, q, qd, qdd, model.qmin, model.qmax, model.vmax, model.amax)
    if v is None:
        return
    unit = model.unit_of(v.joint) + v.quantity.per
    raise LimitError(f"joint {v.joint + 1} of {arm} reaches {v.quantity.with_article} of {v.value:.6g} {unit} "
                     f"at t = {v.time:.6g} s, beyond its limit of {v.bound:.6g} {unit}",
                     span, joint=v.joint, time=v.time, value=v.value, bound=v.bound, quantity=v.quantity)


def truncate(motion: Motion, t_stop: float) -> Motion:
    """The motion up to ``t_stop``, after which the arm holds still (an ideal stop)."""
    kept = []
    for seg in motion.segments:
        if seg.t0 >= t_stop and kept:
            break
        if seg.t1 > t_stop:
            seg = replace(seg, duration=t_stop - seg.t0)
        kept.append(seg)
    return replace(motion, duration=t_stop - motion.t0, segments=tuple(kept), target=None,
                   notes=motion.notes + (f"stopped by a monitor at t = {t_stop:.3f} s",))
