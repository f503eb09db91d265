"""Sampled trajectories: per arm, numpy arrays on the program's one time axis.

A run's :class:`Recording` holds what each arm did (its timeline: closed-form or sampled
segments) and the run's time axis, and samples an arm's trajectory only when it is asked for,
or block by block for output that is streamed (``--csv``), so that a long run never has to
hold every sample at once."""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator, Mapping
from dataclasses import dataclass, replace
from functools import cached_property

import numpy as np

from .timeline import MERGE_TOLERANCE, ArmTimeline


@dataclass(frozen=True, eq=False)
class Trajectory:
    """``t`` (N,) [s]; ``q``, ``qd``, ``qdd`` (N, dof) [rad or m, /s, /s^2]; ``tool`` (N, 3) the
    tool point in the station [m]; ``hand`` (N,) the hand's opening [m]."""

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    hand: np.ndarray
    tool_points: Callable[[np.ndarray], np.ndarray] | None = None  # q (N, dof) -> (N, 3)

    @cached_property
    def tool(self) -> np.ndarray:
        """The tool point at every sample, by forward kinematics on first use."""
        if self.tool_points is None:
            return np.zeros((len(self.t), 3))
        return self.tool_points(self.q)

    def __len__(self) -> int:
        return len(self.t)

    def slice(self, start: int, stop: int) -> Trajectory:
        """Samples start..stop-1."""
        part = Trajectory(self.t[start:stop], self.q[start:stop], self.qd[start:stop], self.qdd[start:stop],
                          self.hand[start:stop], self.tool_points)
        if "tool" in self.__dict__:
            part.__dict__["tool"] = self.tool[start:stop]
        return part


def merge_times(groups: Iterable[np.ndarray]) -> np.ndarray:
    """The sorted union of sample times, times closer than MERGE_TOLERANCE taken as one."""
    arrays = sorted((np.atleast_1d(g) for g in groups if len(g)), key=lambda g: g[0])
    if not arrays:
        return np.zeros(1)
    t = np.concatenate(arrays)
    if np.any(np.diff(t) < 0):  # groups that overlap in time (cobegin): sort them together
        t = np.sort(t)
    keep = np.ones(len(t), bool)
    keep[1:] = np.diff(t) > MERGE_TOLERANCE
    return t[keep]


def assemble(timeline: ArmTimeline, times: np.ndarray,
             tool_points: Callable[[np.ndarray], np.ndarray]) -> Trajectory:
    q, qd, qdd, hand = timeline.state(times)
    return Trajectory(times, q, qd, qdd, hand, tool_points)


ToolPoints = Callable[[np.ndarray], np.ndarray]


class Recording(Mapping):
    """Per arm name (in the order the arms came to exist), its :class:`Trajectory` on the run's
    time axis ``t``, sampled on first access. ``blocks(n)`` yields the same samples n times at
    a time, without keeping them."""

    def __init__(self, t: np.ndarray, arms: dict[str, tuple[ArmTimeline, ToolPoints]]):
        # The timelines as they are now: a session that goes on running does not change them.
        self.t = t
        self._arms = {name: (replace(tl, motions=list(tl.motions), hand_moves=list(tl.hand_moves)), tool)
                      for name, (tl, tool) in arms.items()}
        self._cache: dict[str, Trajectory] = {}

    def __getitem__(self, name: str) -> Trajectory:
        if name not in self._cache:
            timeline, tool = self._arms[name]
            self._cache[name] = assemble(timeline, self.t, tool)
        return self._cache[name]

    def __iter__(self) -> Iterator[str]:
        return iter(self._arms)

    def __len__(self) -> int:
        return len(self._arms)

    def dof(self, name: str) -> int:
        return len(self._arms[name][0].start_q)

    def blocks(self, size: int) -> Iterator[dict[str, Trajectory]]:
        """The trajectories ``size`` samples at a time, in time order."""
        for start in range(0, len(self.t), size):
            times = self.t[start:start + size]
            yield {name: (self._cache[name].slice(start, start + size) if name in self._cache
                          else assemble(timeline, times, tool))
                   for name, (timeline, tool) in self._arms.items()}
