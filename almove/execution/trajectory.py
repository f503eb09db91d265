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
import pinocchio as pin

from ..kinematics.ik import rotation_vectors
from .timeline import MERGE_TOLERANCE, ArmTimeline

#: q (N, dof) -> the tool's rotations (N, 3, 3) and positions (N, 3) in the station
ToolPoses = Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]]


@dataclass(frozen=True, eq=False)
class Trajectory:
    """``t`` (N,) [s]; ``q``, ``qd``, ``qdd`` (N, dof) [rad or m, /s, /s^2]; ``hand`` (N,) the
    hand's opening [m]; the tool's pose in the station at every sample, by forward kinematics
    on first use: ``tool`` (N, 3) its point [m], ``tool_rotation`` (N, 3) its orientation as a
    rotation vector [rad] (the axis times the angle, the angle in [0, pi])."""

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    hand: np.ndarray
    tool_poses: ToolPoses | None = None

    @cached_property
    def _pose(self) -> tuple[np.ndarray, np.ndarray]:
        if self.tool_poses is None:
            return np.zeros((len(self.t), 3)), np.zeros((len(self.t), 3))
        rots, points = self.tool_poses(self.q)
        turns = rotation_vectors(rots)
        for i in np.flatnonzero(~np.all(np.isfinite(turns), axis=1)):  # half turns: Pinocchio's log
            turns[i] = pin.log3(rots[i])
        return turns, points

    @property
    def tool(self) -> np.ndarray:
        return self._pose[1]

    @property
    def tool_rotation(self) -> np.ndarray:
        return self._pose[0]

    def __len__(self) -> int:
        return len(self.t)

    def slice(self, start: int, stop: int) -> Trajectory:
        """Samples start..stop-1."""
        part = Trajectory(self.t[start:stop], self.q[start:stop], self.qd[start:stop], self.qdd[start:stop],
                          self.hand[start:stop], self.tool_poses)
        if "_pose" in self.__dict__:
            part.__dict__["_pose"] = tuple(v[start:stop] for v in self._pose)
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


def assemble(timeline: ArmTimeline, times: np.ndarray, tool_poses: ToolPoses) -> Trajectory:
    q, qd, qdd, hand = timeline.state(times)
    return Trajectory(times, q, qd, qdd, hand, tool_poses)


class Recording(Mapping):
    """Per arm name (in the order the arms came to exist), its :class:`Trajectory` on the run's
    time axis ``t``, sampled on first access. ``blocks(n)`` yields the same samples n times at
    a time, without keeping them."""

    def __init__(self, t: np.ndarray, arms: dict[str, tuple[ArmTimeline, ToolPoses]]):
        # The timelines as they are now: a session that goes on running does not change them.
        self.t = t
        self._arms = {name: (replace(tl, motions=list(tl.motions), hand_moves=list(tl.hand_moves),
                                     grips=list(tl.grips)), tool)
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

    def timeline(self, name: str) -> ArmTimeline:
        """What arm ``name`` did in the run: its motions, hand moves and grips."""
        return self._arms[name][0]

    def dof(self, name: str) -> int:
        return len(self._arms[name][0].start_q)

    def blocks(self, size: int) -> Iterator[dict[str, Trajectory]]:
        """The trajectories ``size`` samples at a time, in time order."""
        for start in range(0, len(self.t), size):
            times = self.t[start:start + size]
            yield {name: (self._cache[name].slice(start, start + size) if name in self._cache
                          else assemble(timeline, times, tool))
                   for name, (timeline, tool) in self._arms.items()}
