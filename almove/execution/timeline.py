"""The program's timeline: what each arm and hand did when, sampled at the path-update rate.

Motions are sampled as they execute (t0, t0 + 1/rate, ..., and the exact end; see
:mod:`~almove.execution.executor`). At the end of a run the samples of all motions,
pauses and hand moves are merged onto one time axis: every arm has a row at every time (held
still where it was not moving), and where one motion ends and the next begins there is one row,
holding the state of the motion that starts.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..planning.plan import SAMPLE_TOLERANCE, Motion, samples

MERGE_TOLERANCE = SAMPLE_TOLERANCE  # [s]: sample times closer than this are one time


@dataclass
class HandMove:
    t0: float
    duration: float
    start: float  # [m]
    end: float  # [m]

    def at(self, t: np.ndarray) -> np.ndarray:
        """The opening [m]: a rest-to-rest cubic from start to end."""
        if self.duration <= 0:
            return np.full(len(t), self.end)
        s = np.clip((t - self.t0) / self.duration, 0.0, 1.0)
        return self.start + (self.end - self.start) * (3 * s ** 2 - 2 * s ** 3)


@dataclass(frozen=True)
class Grip:
    """At program time ``t`` [s] the arm took hold of the frame ``part`` (``pose``: its 4x4 pose
    on the tool) or, with ``pose`` None, let go of it (the viewer draws parts from these)."""

    t: float
    part: str
    pose: np.ndarray | None


@dataclass
class ArmTimeline:
    """What one arm did: its motions, hand moves and grips, in time order."""

    name: str
    start_q: np.ndarray
    start_hand: float = 0.0
    motions: list[Motion] = field(default_factory=list)
    hand_moves: list[HandMove] = field(default_factory=list)
    grips: list[Grip] = field(default_factory=list)

    @property
    def busy_until(self) -> float:
        ends = [m.t1 for m in self.motions] + [h.t0 + h.duration for h in self.hand_moves]
        return max(ends, default=0.0)

    def state(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(q, qd, qdd, hand) of the arm at each time in ``t`` (sorted)."""
        n, dof = len(t), len(self.start_q)
        q = samples(n, dof)
        qd = samples(n, dof, zeros=True)
        qdd = samples(n, dof, zeros=True)
        held, done = self.start_q, 0
        motions = self.motions
        if n and motions:
            # Only the motions that overlap these times (a block of a long run) are evaluated;
            # before the first of them the arm is where the one before it left it.
            ends = np.array([m.t1 for m in motions])
            first = int(np.searchsorted(ends, t[0] - MERGE_TOLERANCE, side="left"))
            starts = np.array([m.t0 for m in motions])
            last = int(np.searchsorted(starts, t[-1] + MERGE_TOLERANCE, side="right"))
            if first > 0:
                held = motions[first - 1].end
            motions = motions[first:last]
        for m in motions:
            # From its start on, the arm is where this motion puts it (held after its end);
            # at the time one motion ends and the next starts, the next one's state holds.
            a = int(np.searchsorted(t, m.t0 - MERGE_TOLERANCE, side="left"))
            b = int(np.searchsorted(t, m.t1 + MERGE_TOLERANCE, side="right"))
            q[done:a] = held
            if a < b:
                m.fill(np.clip(t[a:b], m.t0, m.t1), q[a:b], qd[a:b], qdd[a:b])
            held, done = m.end, max(b, done)
        q[done:] = held
        hand = np.full(n, self.start_hand)
        starts = np.searchsorted(t, [h.t0 - MERGE_TOLERANCE for h in self.hand_moves], side="left")
        for h, a, b in zip(self.hand_moves, starts, [*starts[1:], n]):
            hand[a:b] = h.at(t[a:b])  # held at its end until the next hand move begins
        return q, qd, qdd, hand
