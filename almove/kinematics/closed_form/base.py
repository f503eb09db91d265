"""What every closed-form inverse kinematics gives: all its solutions for many poses at once, and
one branch with what bounds how near the others can be (for following a branch along a path).

A closed form's solutions are numbered by binary branch choices, the most significant first
(the PUMA's shoulder, elbow, wrist): solution ``b`` has bit ``b % 2`` as its last choice. The
choices before the last split the solutions into groups of two, the *pairs*, that share every
value the last choice does not change.
"""

from __future__ import annotations

import abc
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Family:
    """One pair of solutions for N poses and the joints that tell it from the other pairs.

    ``pair`` (N x 2 x dof) holds the two solutions that differ in the last choice (NaN where the
    pair does not reach). ``others`` lists (joint, values (N,)): for each earlier choice made the
    other way, the value of that joint that every solution on that side shares (NaN where none
    reaches). A solution on that side is then at least as far from any configuration, in that one
    joint (up to whole turns), as that value is."""

    pair: np.ndarray
    others: tuple[tuple[int, np.ndarray], ...]


class ClosedFormIK(abc.ABC):
    """An arm's analytic inverse kinematics: tool poses in the base frame -> joint values."""

    #: How many solutions (2 ** the number of choices).
    branches: int
    #: What the choices are, the most significant first (docs/robots.md).
    choices: tuple[str, ...]

    @abc.abstractmethod
    def family(self, rots: np.ndarray, positions: np.ndarray, branch) -> Family:
        """The pair holding solution ``branch`` (one int, or one per pose: only the bits above the
        last are used) for N poses (rotations N x 3 x 3, positions N x 3 [m])."""

    def solutions(self, rots: np.ndarray, positions: np.ndarray) -> np.ndarray:
        """Every solution (N x branches x dof, in branch order; NaN where a branch does not
        reach) for N poses: every pair of the N poses as one batch of (branches / 2) N poses, so
        that the work is one pass of numpy calls."""
        rots = np.asarray(rots, dtype=float)
        positions = np.asarray(positions, dtype=float)
        n, groups = len(positions), self.branches // 2
        branch = 2 * np.repeat(np.arange(groups), n)
        pair = self.family(np.tile(rots, (groups, 1, 1)), np.tile(positions, (groups, 1)), branch).pair
        dof = pair.shape[-1]
        return pair.reshape(groups, n, 2, dof).transpose(1, 0, 2, 3).reshape(n, self.branches, dof)
