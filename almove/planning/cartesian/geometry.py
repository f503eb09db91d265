"""The tool path of a Cartesian motion, fixed before any timing: lines, arcs and corner blends
as functions of one path parameter s [m].

Craig 7.4 (seeds/003 slides 7.34-7.38): a straight line from pose A to pose B moves the
position on the line and turns the orientation about one axis, R = RA exp(u log(RA^T RB)); a
circle through three points for ``circularly``; via points are joined by the same lines, and
the corners between them are rounded by blend curves whose size is a length along the
neighbouring lines, chosen from the path, never from the timing (docs/motion.md).

The parameter s measures the path in six dimensions: a metre of travel, or a quarter of a
metre per radian of turning (ROTATION_LENGTH), so that a pure turn of the tool has a length too.
Each piece is written in the coordinates of an anchor pose (Ra, pa): y = (p - pa, ROTATION_LENGTH
phi) with R = Ra exp(phi), y a polynomial in the piece's own parameter x. On a line y is linear
in x; a corner blend is a quintic Bezier curve (``lspb``: it cuts the corner) or the two lines
mixed by a quintic weight (``lspb_exact``: it passes through the via point). Both leave and join
the lines with the lines' direction and zero curvature, so the path is smooth to its second
derivative and a timing with continuous path acceleration gives continuous joint accelerations.

Every piece gives, at any s, the pose and its first two derivatives with respect to s: the
tool's velocity and angular velocity per unit ds, and their derivatives, in closed form.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from ...errors import CartesianUnreachable, PlanningError, Span
from ..blends import corner_blend
from ..plan import clip as _clip

ROTATION_LENGTH = 0.25  # [m/rad]: a radian of turning counts as this much path length
STILL = 1e-12  # [m] and [rad]: two poses closer than this are one
HALF_TURN_TOLERANCE = 1e-6  # [rad]: a turn this close to pi has two shortest ways
DEFAULT_BLEND_FRACTION = 0.2  # of the shorter neighbouring segment,
DEFAULT_BLEND_LARGEST = 0.03  # [m] and no more


@dataclass(frozen=True, eq=False)
class Pose:
    rot: np.ndarray
    pos: np.ndarray


def rotation_vector(rot: np.ndarray) -> np.ndarray:
    return np.array(pin.log3(rot))


def pose_step(a: Pose, b: Pose) -> tuple[float, float]:
    """(distance [m], angle [rad]) from pose a to pose b, each 0 below STILL (rounding only)."""
    distance = float(np.linalg.norm(b.pos - a.pos))
    angle = float(np.linalg.norm(rotation_vector(a.rot.T @ b.rot)))
    return (distance if distance >= STILL else 0.0), (angle if angle >= STILL else 0.0)


def has_half_turn(poses) -> bool:
    return any(abs(np.linalg.norm(rotation_vector(a.rot.T @ b.rot)) - math.pi) < HALF_TURN_TOLERANCE
               for a, b in zip(poses[:-1], poses[1:]))


def _skew(v: np.ndarray) -> np.ndarray:
    """N x 3 -> N x 3 x 3 cross-product matrices."""
    kx = np.zeros((len(v), 3, 3))
    kx[:, 0, 1], kx[:, 0, 2] = -v[:, 2], v[:, 1]
    kx[:, 1, 0], kx[:, 1, 2] = v[:, 2], -v[:, 0]
    kx[:, 2, 0], kx[:, 2, 1] = -v[:, 1], v[:, 0]
    return kx


def exp3_batch(vectors: np.ndarray) -> np.ndarray:
    """Rodrigues' formula for N rotation vectors at once (N x 3 x 3)."""
    theta = np.linalg.norm(vectors, axis=1)
    small = theta < 1e-9
    safe = np.where(small, 1.0, theta)
    kx = _skew(vectors / safe[:, None])
    s = np.where(small, 0.0, np.sin(theta))[:, None, None]
    c = np.where(small, 0.0, 1.0 - np.cos(theta))[:, None, None]
    out = np.eye(3) + s * kx + c * (kx @ kx)
    if small.any():  # first order: I + [v]x
        out[small] = np.eye(3) + _skew(vectors[small])
    return out


def _left_jacobian_terms(phi: np.ndarray):
    """Per row of phi (N x 3), with theta = |phi|: a = (1 - cos theta) / theta^2, b = (theta -
    sin theta) / theta^3 and a'/theta, b'/theta (derivatives in theta), by series near 0. The
    left Jacobian of SO(3) is Jl = I + a [phi]x + b [phi]x^2: d/dx (R exp(phi)) = [R Jl phi']x R exp(phi)."""
    t2 = np.einsum("ij,ij->i", phi, phi)
    t = np.sqrt(t2)
    small = t < 1e-3
    ts = np.where(small, 1.0, t)
    c, s = np.cos(ts), np.sin(ts)
    a = np.where(small, 0.5 - t2 / 24 + t2 * t2 / 720, (1 - c) / ts**2)
    b = np.where(small, 1 / 6 - t2 / 120 + t2 * t2 / 5040, (ts - s) / ts**3)
    da = np.where(small, -1 / 12 + t2 / 180, (s / ts**2 - 2 * (1 - c) / ts**3) / ts)
    db = np.where(small, -1 / 60 + t2 / 1260, ((1 - c) / ts**3 - 3 * (ts - s) / ts**4) / ts)
    return a, b, da, db


def angular_rates(rot: np.ndarray, phi: np.ndarray, dphi: np.ndarray, ddphi: np.ndarray):
    """For R(x) = rot exp(phi(x)): the angular velocity per unit x, w = rot Jl(phi) phi', and its
    derivative w' = rot (Jl phi'' + (d/dx Jl) phi'), both in the station (N x 3)."""
    a, b, da, db = _left_jacobian_terms(phi)
    cross = np.cross(phi, dphi)
    w = dphi + a[:, None] * cross + b[:, None] * np.cross(phi, cross)
    dot = np.einsum("ij,ij->i", phi, dphi)[:, None]
    c2 = np.cross(phi, ddphi)
    jl_dd = ddphi + a[:, None] * c2 + b[:, None] * np.cross(phi, c2)
    dw = (jl_dd + da[:, None] * dot * cross + db[:, None] * dot * np.cross(phi, cross)
          + b[:, None] * np.cross(dphi, cross))
    return w @ rot.T, dw @ rot.T


@dataclass(frozen=True, eq=False)
class PathState:
    """A path at N values of s: rotations (N x 3 x 3), positions (N x 3), and per unit s the
    linear and angular velocity (N x 3 each) and their derivatives (N x 3 each), station axes."""

    rot: np.ndarray
    pos: np.ndarray
    dpos: np.ndarray
    domega: np.ndarray
    ddpos: np.ndarray
    ddomega: np.ndarray

    @property
    def twist(self) -> np.ndarray:
        return np.hstack([self.dpos, self.domega])

    @property
    def twist_rate(self) -> np.ndarray:
        return np.hstack([self.ddpos, self.ddomega])

    def carried(self, offset: Pose) -> PathState:
        """The path of a frame fixed at ``offset`` in the moving one (the tool under a part)."""
        lever = self.rot @ offset.pos
        w, dw = self.domega, self.ddomega
        return PathState(self.rot @ offset.rot, self.pos + lever, self.dpos + np.cross(w, lever), w,
                         self.ddpos + np.cross(dw, lever) + np.cross(w, np.cross(w, lever)), dw)

    def seen_from(self, base: Pose) -> PathState:
        """The same path in the axes of ``base`` (an arm's base frame)."""
        r = base.rot
        return PathState(np.matmul(r.T, self.rot), (self.pos - base.pos) @ r, self.dpos @ r,
                         self.domega @ r, self.ddpos @ r, self.ddomega @ r)


class Piece:
    """One stretch of the path, over its own parameter x in [0, length]."""

    length: float
    kind: str

    def state(self, x: np.ndarray) -> PathState:
        raise NotImplementedError


@dataclass(frozen=True, eq=False)
class PolynomialPiece(Piece):
    """y(x) = sum_k coeffs[k] x^k in the coordinates of the anchor pose (see the module)."""

    kind: str  # "line" or "blend"
    anchor: Pose
    coeffs: np.ndarray  # (degree + 1, 6)
    length: float

    def state(self, x: np.ndarray) -> PathState:
        c = self.coeffs
        d1 = np.polynomial.polynomial.polyder(c, 1, axis=0) if len(c) > 1 else np.zeros((1, 6))
        d2 = np.polynomial.polynomial.polyder(c, 2, axis=0) if len(c) > 2 else np.zeros((1, 6))
        y, dy, ddy = (np.polynomial.polynomial.polyval(x, k).T for k in (c, d1, d2))
        y, dy, ddy = (np.broadcast_to(v, (len(x), 6)) for v in (y, dy, ddy))
        phi, dphi, ddphi = (v[:, 3:] / ROTATION_LENGTH for v in (y, dy, ddy))
        if not c[:, 3:].any():  # the orientation stays that of the anchor
            zero = np.zeros((len(x), 3))
            return PathState(np.broadcast_to(self.anchor.rot, (len(x), 3, 3)), self.anchor.pos + y[:, :3],
                             dy[:, :3].copy(), zero, ddy[:, :3].copy(), zero.copy())
        rots = np.matmul(self.anchor.rot, exp3_batch(phi))
        if self.kind == "line":  # phi and phi' are parallel: Jl phi' = phi', and phi'' = 0
            w = np.broadcast_to(dphi @ self.anchor.rot.T, (len(x), 3))
            dw = np.zeros((len(x), 3))
        else:
            w, dw = angular_rates(self.anchor.rot, phi, dphi, ddphi)
        return PathState(rots, self.anchor.pos + y[:, :3], dy[:, :3].copy(), np.array(w), ddy[:, :3].copy(), dw)


@dataclass(frozen=True, eq=False)
class ArcPiece(Piece):
    """The circle through three positions (``circularly``), swept at a constant rate in x, the
    orientation turning about one axis at a constant rate, as on a line."""

    start: Pose
    turn: np.ndarray  # log(RA^T RB)
    center: np.ndarray
    radius_vector: np.ndarray
    normal: np.ndarray
    sweep: float  # [rad]
    length: float
    kind: str = "arc"

    def state(self, x: np.ndarray) -> PathState:
        u = x / self.length
        rate = self.sweep / self.length  # [rad of sweep per unit x]
        angles = u * self.sweep
        n, r0 = self.normal, self.radius_vector
        cos, sin = np.cos(angles)[:, None], np.sin(angles)[:, None]
        nr = np.cross(n, r0)
        radial = r0 * cos + nr * sin
        tangent = (-r0 * sin + nr * cos) * rate
        rots = np.matmul(self.start.rot, exp3_batch(np.outer(u, self.turn)))
        w = np.broadcast_to(self.start.rot @ self.turn / self.length, (len(x), 3))
        return PathState(rots, self.center + radial, tangent, np.array(w), -radial * rate**2, np.zeros((len(x), 3)))


def arc_piece(a: Pose, via: Pose, b: Pose, span: Span | None) -> ArcPiece:
    p0, p1, p2 = a.pos, via.pos, b.pos
    u, v = p1 - p0, p2 - p0
    normal = np.cross(u, v)
    area = float(np.linalg.norm(normal))
    if area < 1e-12 * max(1.0, float(np.dot(u, u) + np.dot(v, v))):
        raise CartesianUnreachable("the start, the via point and the target of a circular move lie on "
                                   "one line, so they fix no circle", span,
                                   hint="move the via point off the line, or move linearly")
    n = normal / area
    center = p0 + (np.dot(u, u) * np.cross(v, normal) + np.dot(v, v) * np.cross(normal, u)) / (2 * area * area)
    r0 = p0 - center
    r2 = p2 - center
    sweep = math.atan2(float(np.dot(np.cross(r0, r2), n)), float(np.dot(r0, r2))) % (2 * math.pi)
    turn = rotation_vector(a.rot.T @ b.rot)
    travel = float(np.linalg.norm(r0)) * sweep
    length = math.hypot(travel, ROTATION_LENGTH * float(np.linalg.norm(turn)))
    return ArcPiece(a, turn, center, r0, n, sweep, length)




# --- the whole path --------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class ToolPath:
    """Pieces end to end over s in [0, length]; ``sections`` are where the path stops (sharp
    corners, and its ends): the tool is at rest at each. ``points`` holds the s of every path
    point (the start, each via point or the middle of its blend, the target)."""

    pieces: tuple[Piece, ...]
    starts: np.ndarray  # s at which each piece begins
    length: float
    points: np.ndarray
    stops: tuple[int, ...]  # indices into points where the tool stops (0 and the last included)
    misses: tuple[float, ...] = ()  # per via point: how far from it the path passes [m]
    kinds: tuple[str, ...] = ()

    def state(self, s) -> PathState:
        s = _clip(np.atleast_1d(np.asarray(s, dtype=float)), 0.0, self.length)
        index = _clip(np.searchsorted(self.starts, s, side="right") - 1, 0, len(self.pieces) - 1)
        if len(index) and (index == index[0]).all():  # all on one piece
            piece = self.pieces[index[0]]
            return piece.state(_clip(s - self.starts[index[0]], 0.0, piece.length))
        n = len(s)
        out = [np.empty((n, 3, 3))] + [np.empty((n, 3)) for _ in range(5)]
        for i in np.unique(index):
            mask = index == i
            piece = self.pieces[i]
            st = piece.state(_clip(s[mask] - self.starts[i], 0.0, piece.length))
            for arr, val in zip(out, (st.rot, st.pos, st.dpos, st.domega, st.ddpos, st.ddomega)):
                arr[mask] = val
        return PathState(*out)

    def piece_bounds(self) -> np.ndarray:
        return np.append(self.starts, self.length)

    def where(self, s: float) -> tuple[int, float]:
        """(path segment index, fraction of the way along it, by path length) at s."""
        k = int(_clip(np.searchsorted(self.points, s, side="left") - 1, 0, len(self.points) - 2))
        a, b = self.points[k], self.points[k + 1]
        return k, (0.0 if b <= a else float(_clip((s - a) / (b - a), 0.0, 1.0)))


def _segment_line(a: Pose, b: Pose, other_way: bool):
    """(unit 6-D direction, 6-D length, distance, rotation vector) of the line from a to b."""
    turn = rotation_vector(a.rot.T @ b.rot)
    if other_way and abs(np.linalg.norm(turn) - math.pi) < HALF_TURN_TOLERANCE:
        turn = -turn
    delta = np.concatenate([b.pos - a.pos, ROTATION_LENGTH * turn])
    length = float(np.linalg.norm(delta))
    return (delta / length if length > 0 else delta), length


def build_path(poses: list[Pose], circular: bool, blend: float | None, exact: bool, stop_at_via: bool,
               legs: tuple[bool, bool], span: Span | None, other_way: bool = False,
               names: tuple[str, ...] = ()) -> ToolPath:
    """The tool path through ``poses`` (the start first). ``blend``: the blend length at each
    corner [m of path] (None: DEFAULT_BLEND_FRACTION of the shorter neighbouring segment; 0: a
    sharp corner, where the tool stops; DEFAULT_BLEND_LARGEST at most); ``stop_at_via``: sharp corners everywhere. ``legs``:
    whether the first and last segments are departure and approach legs, kept straight to
    their ends: the blend at their corner lies wholly on the travel side."""
    if circular:
        piece = arc_piece(poses[0], poses[1], poses[2], span)
        # one segment, from the start to the target (the via point fixes the circle)
        return ToolPath((piece,), np.zeros(1), piece.length, np.array([0.0, piece.length]), (0, 1), (), ("arc",))
    m = len(poses) - 1
    lines = [_segment_line(a, b, other_way) for a, b in zip(poses[:-1], poses[1:])]
    lengths = np.array([length for _, length in lines])
    before, after = np.zeros(m + 1), np.zeros(m + 1)  # blend lengths on each side of path point k
    sharp = np.zeros(m + 1, bool)
    sharp[0] = sharp[m] = True
    for k in range(1, m):
        size = min(DEFAULT_BLEND_FRACTION * min(lengths[k - 1], lengths[k]), DEFAULT_BLEND_LARGEST) \
            if blend is None else blend
        if stop_at_via or size <= 0:
            sharp[k] = True
            continue
        if float(np.dot(lines[k - 1][0], lines[k][0])) > 1 - 1e-12:
            continue  # a via point on the line through its neighbours: nothing to round
        departure, approach = legs[0] and k == 1, legs[1] and k == m - 1
        # A departure or approach leg stays straight to its point: the corner is rounded on the
        # travel side alone, over twice the length unless the size was given.
        travel = size if blend is not None else 2 * size
        before[k] = 0.0 if departure else (travel if approach else size)
        after[k] = 0.0 if approach else (travel if departure else size)
    for k in range(m):
        if after[k] + before[k + 1] > lengths[k] * (1 + 1e-9):
            what = f"from {names[k]} to {names[k + 1]}" if len(names) > k + 1 else f"{k + 1}"
            room = lengths[k] / (2 if after[k] > 0 and before[k + 1] > 0 else 1)
            raise PlanningError(f"a blend of {blend * 100:.4g} cm does not fit the segment {what}, which is "
                                f"{lengths[k] * 100:.4g} cm long (its blends share it)", span,
                                hint=f"give `with blend` at most {math.floor(room * 1e5) / 1e3:.3f}*cm, or 0 "
                                     "to pass through the via points")
    pieces: list[Piece] = []
    points = [0.0]
    misses = []
    s = 0.0
    stops = [0]
    for k in range(m):
        direction, length = lines[k]
        a = poses[k]
        if k > 0 and not sharp[k] and (before[k] > 0 or after[k] > 0):
            coeffs, blend_length = corner_blend(lines[k - 1][0], direction, before[k], after[k], exact)
            piece = PolynomialPiece("blend", a, coeffs, blend_length)
            pieces.append(piece)
            # the path point's s: the middle of its blend, or where a straight leg ends
            mid = s + (0.0 if before[k] == 0 else blend_length if after[k] == 0 else blend_length / 2)
            points.append(mid)
            misses.append(_closest(piece, a.pos))
            s += blend_length
        elif k > 0:
            points.append(s)
            misses.append(0.0)
            if sharp[k]:
                stops.append(k)
        start, end = after[k], length - before[k + 1]
        if end - start > 0:
            coeffs = np.array([start * direction, direction])
            pieces.append(PolynomialPiece("line", a, coeffs, end - start))
            s += end - start
    points.append(s)
    stops.append(m)
    if not pieces:  # nowhere to go
        pieces.append(PolynomialPiece("line", poses[0], np.zeros((2, 6)), 0.0))
    starts = np.cumsum([0.0] + [p.length for p in pieces[:-1]])
    return ToolPath(tuple(pieces), starts, s, np.array(points), tuple(stops), tuple(misses),
                    tuple(p.kind for p in pieces))


def _closest(piece: PolynomialPiece, point: np.ndarray) -> float:
    """How near the blend passes ``point`` [m]: the least distance over a fine grid, refined."""
    x = np.linspace(0.0, piece.length, 401)
    d = np.linalg.norm(piece.state(x).pos - point, axis=1)
    i = int(np.argmin(d))
    lo, hi = x[max(i - 1, 0)], x[min(i + 1, len(x) - 1)]
    fine = np.linspace(lo, hi, 201)
    return float(np.min(np.linalg.norm(piece.state(fine).pos - point, axis=1)))
