"""Plans: immutable segments that evaluate q, qd, qdd in closed form, vectorised over time.

Every joint-space profile almove plans (cubic, quintic, the pieces of a spline, linear segments
with parabolic blends, trapezoids, 4-3-4 and 3-5-3) is a polynomial of degree at most five
between breakpoints. A :class:`Segment` holds, for each joint, the start times of its pieces
(relative to the segment's start) and each piece's coefficients in powers of the time since the
piece began; so one evaluator serves every profile, and sampling is a handful of numpy
operations per joint.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from ..errors import Span
from .choices import Profile

DEGREE = 5
NCOEF = DEGREE + 1
SAMPLE_TOLERANCE = 1e-9  # [s]: sample times closer than this are one time


def clip(x, low, high):
    """np.clip without its wrapper's cost, which dominates on small arrays (time laws)."""
    return np.minimum(np.maximum(x, low), high)


def sample_times(t0: float, duration: float, rate: float) -> np.ndarray:
    """t0, t0 + 1/rate, ... and the exact end t0 + duration (never two samples closer than
    SAMPLE_TOLERANCE)."""
    count = int(np.floor(duration * rate + 1e-9))
    times = t0 + np.arange(count + 1) / rate
    end = t0 + duration
    if end - times[-1] > SAMPLE_TOLERANCE:
        times = np.append(times, end)
    else:
        times[-1] = end
    return times


class Space(enum.Enum):
    JOINT = "joint"
    CARTESIAN = "cartesian"


_POWERS = np.arange(NCOEF)  # the power of each coefficient


def derivative(coeffs: np.ndarray) -> np.ndarray:
    """Coefficients (..., NCOEF) of the derivative, in the same layout."""
    out = np.zeros_like(coeffs)
    out[..., :-1] = coeffs[..., 1:] * _POWERS[1:]
    return out


def _horner(coeffs: np.ndarray, s: np.ndarray) -> np.ndarray:
    """sum_k coeffs[..., k] s^k for coefficient rows matching s."""
    out = coeffs[..., DEGREE].copy()
    for k in range(DEGREE - 1, -1, -1):
        out = out * s + coeffs[..., k]
    return out


def _horner_into(out: np.ndarray, coeffs: np.ndarray, degree: int, s: np.ndarray) -> None:
    """out[j, n] = sum_k coeffs[j, k] s[n]^k for k <= degree, in place. Joints are rows (out is
    dof x n) so that each numpy loop runs along the samples."""
    out[:] = coeffs[:, degree, None]
    for k in range(degree - 1, -1, -1):
        out *= s
        out += coeffs[:, k, None]


def _degree(coeffs: np.ndarray) -> np.ndarray:
    """The highest power with a non-zero coefficient, per row of (..., NCOEF) (0 for none)."""
    return np.max(np.where(coeffs != 0, _POWERS, 0), axis=-1)


def _taylor_shift(coeffs: np.ndarray, shift: np.ndarray) -> np.ndarray:
    """Coefficients of p(s + shift) from those of p(s), for rows (..., NCOEF) and shifts (...):
    c'_i = sum_{k >= i} binom(k, i) shift^(k - i) c_k."""
    if not np.any(shift):
        return coeffs.copy()
    out = np.zeros_like(coeffs)
    for i in range(NCOEF):
        for k in range(i, NCOEF):
            out[..., i] += math.comb(k, i) * shift ** (k - i) * coeffs[..., k]
    return out


def polynomial_ranges(coeffs: np.ndarray, lengths: np.ndarray) -> tuple[np.ndarray, ...]:
    """(lowest, highest, where lowest, where highest) of each polynomial row (K, NCOEF) over
    [0, lengths[k]], exactly: at an end or where the derivative vanishes. The derivative's roots
    come in closed form up to degree 2 and as companion-matrix eigenvalues above, all rows of a
    degree at once."""
    K = len(coeffs)
    slope = derivative(coeffs)
    # The derivative's degree for its roots: terms that change it by less than a part in 1e15
    # over the piece are rounding (they cannot move an extreme's value by more than that).
    powers = np.abs(slope) * np.maximum(lengths, 1e-300)[:, None] ** _POWERS
    degree = _degree(np.where(powers > 1e-15 * powers.max(axis=1, keepdims=True), slope, 0.0))
    roots = np.full((K, DEGREE - 1), np.nan)
    with np.errstate(divide="ignore", invalid="ignore"):
        linear = degree == 1
        roots[linear, 0] = -slope[linear, 0] / slope[linear, 1]
        quadratic = np.flatnonzero(degree == 2)
        if len(quadratic):
            c0, c1, c2 = slope[quadratic, 0], slope[quadratic, 1], slope[quadratic, 2]
            # A discriminant below zero by rounding only still gives a candidate (its real part):
            # evaluating p at an extra point can never overstate its range.
            root = np.sqrt(np.maximum(c1 * c1 - 4 * c2 * c0, 0.0))
            half = -0.5 * (c1 + np.where(c1 < 0, -root, root))  # no cancellation (Numerical Recipes 5.6)
            roots[quadratic, 0] = half / c2
            roots[quadratic, 1] = np.where(half != 0, c0 / half, 0.0)
        for d in sorted(set(degree[degree > 2].tolist())):
            rows = np.flatnonzero(degree == d)
            c = slope[rows]
            companion = np.zeros((len(rows), d, d))  # of the monic polynomial: its eigenvalues are the roots
            companion[:, 1:, :-1] = np.eye(d - 1)
            companion[:, :, -1] = -c[:, :d] / c[:, d:d + 1]
            found = np.linalg.eigvals(companion)
            real = np.abs(found.imag) <= 1e-7 * np.maximum(1.0, np.abs(found.real))
            roots[rows, :d] = np.where(real, found.real, np.nan)
    roots[~((roots > 0) & (roots < lengths[:, None]))] = np.nan
    candidates = np.concatenate([np.zeros((K, 1)), lengths[:, None], roots], axis=1)
    missing = np.isnan(candidates)
    at = np.where(missing, 0.0, candidates)
    values = np.empty_like(at)
    values[:] = coeffs[:, DEGREE:]
    for k in range(DEGREE - 1, -1, -1):
        values *= at
        values += coeffs[:, k:k + 1]
    if not np.isfinite(values[:, :2]).all():  # the ends are candidates of every row
        raise ValueError("a polynomial piece whose values are not finite numbers")
    low = np.argmin(np.where(missing, np.inf, values), axis=1)
    high = np.argmax(np.where(missing, -np.inf, values), axis=1)
    rows = np.arange(K)
    return values[rows, low], values[rows, high], candidates[rows, low], candidates[rows, high]


@dataclass(frozen=True, eq=False)
class JointPieces:
    """One joint's piecewise polynomial over a segment: piece i starts at ``starts[i]`` [s]
    after the segment's start and is sum_k ``coeffs[i, k]`` (t - starts[i])^k."""

    starts: np.ndarray  # (P,), starts[0] == 0, increasing
    coeffs: np.ndarray  # (P, NCOEF)

    @staticmethod
    def single(coeffs) -> JointPieces:
        c = np.zeros((1, NCOEF))
        c[0, :len(coeffs)] = coeffs
        return JointPieces(np.zeros(1), c)

    @staticmethod
    def of(pieces: list[tuple[float, list[float]]]) -> JointPieces:
        """From (start, coefficients) pairs, dropping pieces of zero length."""
        starts = np.array([p[0] for p in pieces], dtype=float)
        coeffs = np.zeros((len(pieces), NCOEF))
        for i, (_, c) in enumerate(pieces):
            coeffs[i, :len(c)] = c
        keep = np.ones(len(starts), bool)
        keep[:-1] = np.diff(starts) > 0
        keep[0] = True
        return JointPieces(starts[keep], coeffs[keep])

    def evaluate(self, tau: np.ndarray, order: int = 0) -> np.ndarray:
        coeffs = self.coeffs
        for _ in range(order):
            coeffs = derivative(coeffs)
        if len(self.starts) == 1:
            return _horner(np.broadcast_to(coeffs[0], (len(tau), NCOEF)), tau)
        index = np.clip(np.searchsorted(self.starts, tau, side="right") - 1, 0, len(self.starts) - 1)
        return _horner(coeffs[index], tau - self.starts[index])


@dataclass(frozen=True, eq=False)
class PieceTable:
    """A segment's joints on common breakpoints, for sampling: piece m covers
    [starts[m], starts[m + 1]) of the segment's own time, and ``coeffs[order, m]`` (dof, NCOEF)
    are the coefficients of q, qd and qdd there in powers of the time since starts[m];
    ``degree[order, m]`` is the highest power any joint uses."""

    starts: np.ndarray  # (M,)
    coeffs: np.ndarray  # (3, M, dof, NCOEF)
    degree: np.ndarray  # (3, M)

    @staticmethod
    def of(joints: tuple[JointPieces, ...]) -> PieceTable:
        if all(len(p.starts) == 1 for p in joints):  # one polynomial per joint (cubic, quintic, ...)
            return PieceTable._of_table(np.zeros(1), np.stack([p.coeffs for p in joints], axis=1))
        starts = np.unique(np.concatenate([p.starts for p in joints]))
        rows, shifts = [], []
        for p in joints:  # each joint's piece under each common piece, and how far into it
            own = np.clip(np.searchsorted(p.starts, starts, side="right") - 1, 0, len(p.starts) - 1)
            rows.append(p.coeffs[own])
            shifts.append(starts - p.starts[own])
        return PieceTable._of_table(starts, _taylor_shift(np.stack(rows, axis=1), np.stack(shifts, axis=1)))

    @staticmethod
    def _of_table(starts: np.ndarray, table: np.ndarray) -> PieceTable:
        coeffs = np.stack([table, derivative(table), derivative(derivative(table))])
        return PieceTable(starts, coeffs, _degree(coeffs).max(axis=2))

    def fill(self, tau: np.ndarray, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray) -> None:
        """q, qd, qdd (len(tau), dof) at the sorted segment times tau, written in place (fastest
        when they are column-major, as trajectories are: see ``samples``)."""
        edges = np.concatenate([[0], np.searchsorted(tau, self.starts[1:], side="left"), [len(tau)]])
        for m in range(len(self.starts)):
            a, b = edges[m], edges[m + 1]
            if a == b:
                continue
            s = tau[a:b] - self.starts[m]
            for out, order in ((q, 0), (qd, 1), (qdd, 2)):
                _horner_into(out[a:b].T, self.coeffs[order, m], self.degree[order, m], s)


def samples(n: int, dof: int, zeros: bool = False) -> np.ndarray:
    """An (n, dof) array for samples, column-major: each joint's samples lie together."""
    return (np.zeros if zeros else np.empty)((dof, n)).T


def sorted_evaluation(fill, t: np.ndarray, dof: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(q, qd, qdd) at times t in any order, from ``fill`` that needs them sorted."""
    q, qd, qdd = (samples(len(t), dof) for _ in range(3))
    if len(t) > 1 and np.any(np.diff(t) < 0):
        order = np.argsort(t, kind="stable")
        sq, sqd, sqdd = (samples(len(t), dof) for _ in range(3))
        fill(t[order], sq, sqd, sqdd)
        q[order], qd[order], qdd[order] = sq, sqd, sqdd
    else:
        fill(t, q, qd, qdd)
    return q, qd, qdd


class EndStates:
    """The end states of a segment: q (order 0) or qd (order 1) at its start or end, from its
    own ``at`` unless it knows them more directly."""

    t0: float
    duration: float

    @property
    def t1(self) -> float:
        return self.t0 + self.duration

    def _end(self, order: int, end: bool) -> np.ndarray:
        return self.at(self.t1 if end else self.t0)[order][0]

    @property
    def q0(self) -> np.ndarray:
        return self._end(0, False)

    @property
    def q1(self) -> np.ndarray:
        return self._end(0, True)

    @property
    def qd0(self) -> np.ndarray:
        return self._end(1, False)

    @property
    def qd1(self) -> np.ndarray:
        return self._end(1, True)


@dataclass(frozen=True, eq=False)
class Segment(EndStates):
    """A stretch of one arm's motion from path point to path point.

    ``q0``/``q1`` and ``qd0``/``qd1`` are the state at the segment's ends (for ``lspb`` the
    blends pass near, not through, the via points: ``via`` holds the point the segment aims at).
    """

    arm: str
    space: Space
    profile: Profile
    t0: float  # [s] program time
    duration: float  # [s]
    joints: tuple[JointPieces, ...]
    span: Span | None = None
    via: np.ndarray | None = None

    @cached_property
    def table(self) -> PieceTable:
        return PieceTable.of(self.joints)

    def _end(self, order: int, end: bool) -> np.ndarray:
        """q (order 0) or qd (order 1) of every joint at the segment's start or end."""
        out = np.empty(len(self.joints))
        for j, p in enumerate(self.joints):
            c = p.coeffs[-1] if end else p.coeffs[0]
            for _ in range(order):
                c = derivative(c)
            s = self.duration - p.starts[-1] if end else 0.0
            out[j] = np.polynomial.polynomial.polyval(s, c)
        return out

    def fill(self, t: np.ndarray, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray) -> None:
        """q, qd, qdd at the sorted program times t (clipped to the segment), in place."""
        self.table.fill(np.clip(t - self.t0, 0.0, self.duration), q, qd, qdd)

    def at(self, t) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(q, qd, qdd), each (len(t), dof), at program times t (clipped to the segment)."""
        return sorted_evaluation(self.fill, np.atleast_1d(np.asarray(t, dtype=float)), len(self.joints))

    def __repr__(self) -> str:
        return (f"Segment({self.arm}, {self.space.value}, {self.profile.value}, t0={self.t0:.6g} s, "
                f"duration={self.duration:.6g} s, q0={np.round(self.q0, 6).tolist()}, "
                f"q1={np.round(self.q1, 6).tolist()})")


@dataclass(frozen=True, eq=False)
class SampledSegment(EndStates):
    """A stretch of a Cartesian motion: joint values solved at the samples of the path-update
    rate. Between samples q and qd are interpolated by cubic Hermite polynomials (exact at the
    samples), qdd linearly."""

    arm: str
    space: Space
    profile: Profile
    t0: float
    duration: float
    times: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    span: Span | None = None
    via: np.ndarray | None = None

    def at(self, t) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        t = np.clip(np.atleast_1d(np.asarray(t, dtype=float)), self.t0, self.t1)
        times = self.times
        if len(t) == len(times) and np.array_equal(t, times):  # at the samples themselves
            return self.q.copy(), self.qd.copy(), self.qdd.copy()
        if len(times) == 1:
            n = len(t)
            return np.tile(self.q[0], (n, 1)), np.tile(self.qd[0], (n, 1)), np.tile(self.qdd[0], (n, 1))
        i = np.clip(np.searchsorted(times, t, side="right") - 1, 0, len(times) - 2)
        h = (times[i + 1] - times[i])[:, None]
        u = ((t - times[i])[:, None]) / h
        q0, q1, v0, v1 = self.q[i], self.q[i + 1], self.qd[i], self.qd[i + 1]
        h00, h10, h01, h11 = 2 * u**3 - 3 * u**2 + 1, u**3 - 2 * u**2 + u, -2 * u**3 + 3 * u**2, u**3 - u**2
        q = h00 * q0 + h10 * h * v0 + h01 * q1 + h11 * h * v1
        d00, d10, d01, d11 = 6 * u**2 - 6 * u, 3 * u**2 - 4 * u + 1, -6 * u**2 + 6 * u, 3 * u**2 - 2 * u
        qd = (d00 * q0 + d01 * q1) / h + d10 * v0 + d11 * v1
        qdd = self.qdd[i] + u * (self.qdd[i + 1] - self.qdd[i])
        return q, qd, qdd

    def fill(self, t: np.ndarray, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray) -> None:
        q[:], qd[:], qdd[:] = self.at(t)


@dataclass(frozen=True, eq=False)
class Motion:
    """One motion statement as planned: its segments, and what the planner decided."""

    arm: str
    line: int
    space: Space
    profile: Profile
    t0: float
    duration: float
    segments: tuple[Segment | SampledSegment, ...]
    stretch: float = 1.0  # how much longer than asked the motion was made to meet the limits
    notes: tuple[str, ...] = ()
    span: Span | None = None
    target: np.ndarray | None = None  # where the motion ends, exactly (else its last segment's end)

    @property
    def t1(self) -> float:
        return self.t0 + self.duration

    @property
    def end(self) -> np.ndarray:
        """Where the arm is when the motion ends: the target itself, not the polynomial's value
        there rounded."""
        return self.segments[-1].q1 if self.target is None else self.target

    @property
    def dof(self) -> int:
        return len(self.segments[0].q0)

    def fill(self, t: np.ndarray, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray) -> None:
        """q, qd, qdd at the sorted program times t within the motion, in place: a time where
        one segment ends and the next begins belongs to the one that ends."""
        ends = np.array([s.t1 for s in self.segments[:-1]])
        edges = np.concatenate([[0], np.searchsorted(t, ends, side="right"), [len(t)]])
        for segment, a, b in zip(self.segments, edges[:-1], edges[1:]):
            if a < b:
                segment.fill(t[a:b], q[a:b], qd[a:b], qdd[a:b])

    def at(self, t) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(q, qd, qdd) at program times t within the motion."""
        return sorted_evaluation(self.fill, np.atleast_1d(np.asarray(t, dtype=float)), self.dof)


@dataclass(frozen=True)
class Plan:
    """The motions a program planned, in the order they ran."""

    motions: tuple[Motion, ...] = field(default_factory=tuple)

    @property
    def segments(self) -> tuple[Segment, ...]:
        return tuple(s for m in self.motions for s in m.segments)
