"""Time laws along a path: s(t) from 0 to the path's length, at rest at both ends.

- :func:`fastest`: the time-optimal law under joint velocity and acceleration limits, by
  reachability analysis on a grid of the path (the method of TOPP-RA: a backward pass finds, at
  every grid point, the largest path speed from which the end can still be reached at rest; a
  forward pass accelerates as hard as that set and the limits allow). Each grid interval has
  constant path acceleration, so s(t) is a piecewise quadratic: continuous velocity, bang-bang
  acceleration. The joint constraints at grid point i, with x = sdot^2 and u = sddot:
  |q'_j sdot| <= v_j and |q'_j u + q''_j x| <= a_j (q' and q'' the derivatives along the path).
- :class:`Smoothed`: a law filtered by a moving average of width w in time (a box filter):
  its acceleration is continuous and its jerk bounded by (the acceleration's jump) / w, and it
  takes w longer. Applied to the time-optimal law it gives the default, smooth law.
- :class:`Scaled`: a law run k times slower, s(t / k): rates / k, accelerations / k^2, so that
  any law that fits the limits fits them for every k >= 1 (no gravity, no torques here).
- :func:`rest_to_rest`: the cubic or quintic s(t) of one segment (Craig 7.36, seeds/003).
- :class:`Sequence`: laws one after another, each from rest to rest (a path that stops).
- :class:`Warped`: a law whose time runs at a piecewise constant rate per segment with ramps
  between (``where duration``): its velocity stays continuous.
"""

from __future__ import annotations

import numpy as np

from .plan import JointPieces
from .profiles.polynomial import cubic, quintic
from .plan import clip as _clip


class Law:
    """s(t), t in [0, duration] (clipped); s from 0 to ``length``."""

    duration: float
    length: float

    def evaluate(self, t) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(s, sdot, sddot) at times t [s]."""
        raise NotImplementedError

    def times_at(self, s: np.ndarray) -> np.ndarray:
        """The times at which the law reaches each s (s increasing): from a dense table,
        refined by Newton's method where the law moves."""
        s = np.asarray(s, dtype=float)
        if self.duration <= 0:
            return np.zeros_like(s)
        # The same points are asked for more than once while a motion is planned (its grid):
        # the last few answers are kept.
        key = s.tobytes()
        known = self.__dict__.setdefault("_times", {})
        if key in known:
            return known[key].copy()
        t = self._search(s)
        t = np.where(s <= 0, 0.0, t)
        t = np.where(s >= self.length, self.duration, t)
        if len(known) >= 8:
            known.pop(next(iter(known)))
        known[key] = t
        return t.copy()

    def positions(self, t: np.ndarray) -> np.ndarray:
        """s alone at times t."""
        return self.evaluate(t)[0]

    def rates(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(s, sdot) at times t."""
        s, sd, _ = self.evaluate(t)
        return s, sd

    def _search(self, s: np.ndarray) -> np.ndarray:
        cells = 1024
        table = getattr(self, "_table", None)
        if table is None:
            grid = np.linspace(0.0, self.duration, cells + 1)
            table = self._table = (np.maximum.accumulate(self.positions(grid)), grid)
        t = np.interp(s, *table)
        reach = self.duration / cells  # the interpolation is off by less than a cell
        for _ in range(2):
            value, rate = self.rates(t)
            moving = rate > 1e-9 * max(self.length, 1e-300) / self.duration
            step = np.where(moving, (s - value) / np.where(moving, rate, 1.0), 0.0)
            t = _clip(t + _clip(step, -reach, reach), 0.0, self.duration)
        return t


class Pieces(Law):
    """A piecewise polynomial s(t) (JointPieces over [0, duration])."""

    def __init__(self, pieces: JointPieces, duration: float, length: float):
        self.pieces, self.duration, self.length = pieces, duration, length
        degree = int(np.max(np.nonzero(pieces.coeffs.any(axis=0))[0], initial=0))
        self._c = pieces.coeffs[:, :max(degree, 2) + 1]  # the powers in use
        self._d1 = self._c[:, 1:] * np.arange(1, self._c.shape[1])
        self._d2 = self._d1[:, 1:] * np.arange(1, self._d1.shape[1])

    def evaluate(self, t):
        tau = _clip(np.atleast_1d(np.asarray(t, dtype=float)), 0.0, self.duration)
        starts = self.pieces.starts
        i = np.searchsorted(starts, tau, side="right") - 1
        np.clip(i, 0, len(starts) - 1, out=i)
        u = tau - starts[i]
        out = []
        for c in (self._c, self._d1, self._d2):
            rows = c[i]
            value = rows[:, -1].copy()
            for k in range(c.shape[1] - 2, -1, -1):
                value *= u
                value += rows[:, k]
            out.append(value)
        return out[0], out[1], out[2]

    def positions(self, t: np.ndarray) -> np.ndarray:
        tau = _clip(np.atleast_1d(np.asarray(t, dtype=float)), 0.0, self.duration)
        starts = self.pieces.starts
        i = np.searchsorted(starts, tau, side="right") - 1
        np.clip(i, 0, len(starts) - 1, out=i)
        u, rows = tau - starts[i], self._c[i]
        value = rows[:, -1].copy()
        for k in range(self._c.shape[1] - 2, -1, -1):
            value *= u
            value += rows[:, k]
        return value

    def _search(self, s: np.ndarray) -> np.ndarray:
        p = self.pieces
        if p.coeffs[:, 3:].any():
            return super()._search(s)
        # s = c0 + c1 tau + c2 tau^2 on each piece: its root, without cancellation
        starts_s = p.coeffs[:, 0]
        i = _clip(np.searchsorted(starts_s, s, side="right") - 1, 0, len(p.starts) - 1)
        c0, c1, c2 = p.coeffs[i, 0], p.coeffs[i, 1], p.coeffs[i, 2]
        d = np.maximum(s - c0, 0.0)
        root = np.sqrt(np.maximum(c1 * c1 + 4 * c2 * d, 0.0))
        denominator = c1 + root
        tau = np.where(denominator > 0, 2 * d / np.where(denominator > 0, denominator, 1.0), 0.0)
        ends = np.append(p.starts[1:], self.duration) - p.starts
        return _clip(p.starts[i] + np.minimum(tau, ends[i]), 0.0, self.duration)

    def scaled(self, factor: float) -> Pieces:
        """The same law run ``factor`` times slower, as pieces."""
        p = self.pieces
        coeffs = p.coeffs / factor ** np.arange(p.coeffs.shape[1])
        return Pieces(JointPieces(p.starts * factor, coeffs), self.duration * factor, self.length)


class Scaled(Law):
    """``law`` run ``factor`` times slower."""

    def __init__(self, law: Law, factor: float, duration: float | None = None):
        """``duration``: the duration asked, to the bit (law.duration * factor may round off it)."""
        self.law, self.factor = law, factor
        self.duration, self.length = law.duration * factor if duration is None else duration, law.length

    def times_at(self, s):
        return self.law.times_at(s) * self.factor

    def positions(self, t):
        return self.law.positions(np.atleast_1d(np.asarray(t, dtype=float)) / self.factor)

    def evaluate(self, t):
        k = self.factor
        s, sd, sdd = self.law.evaluate(np.atleast_1d(np.asarray(t, dtype=float)) / k)
        return s, sd / k, sdd / (k * k)


class Smoothed(Law):
    """The moving average of ``law`` over the last ``width`` seconds: s(t) = (F(t) - F(t - w)) / w,
    F the integral of the law (at rest at 0 before it starts, at its end after it ends)."""

    def __init__(self, law: Pieces, width: float):
        self.law, self.width = law, width
        self.duration, self.length = law.duration + width, law.length
        p = law.pieces
        # The integral of each piece, continuous across pieces.
        coeffs = np.zeros((len(p.starts), p.coeffs.shape[1] + 1))
        coeffs[:, 1:] = p.coeffs / np.arange(1, p.coeffs.shape[1] + 1)
        ends = np.append(p.starts[1:], law.duration) - p.starts
        gain = np.zeros(len(ends))  # each piece's integral over its own span
        for k in range(coeffs.shape[1] - 1, 0, -1):
            gain = (gain + coeffs[:, k]) * ends
        totals = np.cumsum(gain)
        coeffs[1:, 0] = totals[:-1]
        self._integral, self._starts, self._total = coeffs, p.starts, float(totals[-1])

    def positions(self, t: np.ndarray) -> np.ndarray:
        t = _clip(t, 0.0, self.duration)
        return _clip((self._area(t) - self._area(t - self.width)) / self.width, 0.0, self.length)

    def rates(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        t = _clip(np.atleast_1d(np.asarray(t, dtype=float)), 0.0, self.duration)
        w = self.width
        ahead, behind = self.law.positions(t), self.law.positions(t - w)
        ahead = np.where(t > self.law.duration, self.length, ahead)
        behind = np.where(t - w < 0, 0.0, behind)
        return _clip((self._area(t) - self._area(t - w)) / w, 0.0, self.length), (ahead - behind) / w

    def _area(self, t: np.ndarray) -> np.ndarray:
        T = self.law.duration
        tau = _clip(t, 0.0, T)
        i = _clip(np.searchsorted(self._starts, tau, side="right") - 1, 0, len(self._starts) - 1)
        c, u = self._integral[i], tau - self._starts[i]
        out = np.zeros_like(t)
        for k in range(c.shape[1] - 1, -1, -1):
            out = out * u + c[:, k]
        return out + np.maximum(t - T, 0.0) * self.length

    def evaluate(self, t):
        t = _clip(np.atleast_1d(np.asarray(t, dtype=float)), 0.0, self.duration)
        w = self.width
        a, b = self.law.evaluate(t), self.law.evaluate(t - w)
        inside_a, inside_b = (t >= 0) & (t <= self.law.duration), (t - w >= 0) & (t - w <= self.law.duration)
        sd = (np.where(inside_a, a[1], 0.0) - np.where(inside_b, b[1], 0.0)) / w
        sa = np.where(t > self.law.duration, self.length, a[0]) - np.where(t - w < 0, 0.0, b[0])
        s = (self._area(t) - self._area(t - w)) / w
        # the acceleration: (s(t) - s(t - w)) / w differentiated twice
        return _clip(s, 0.0, self.length), sa / w, sd


class Sequence(Law):
    """Laws one after another along consecutive stretches of the path, each at rest at its ends."""

    def __init__(self, laws: list[Law]):
        self.laws = laws
        self.ends = np.cumsum([law.duration for law in laws])
        self.offsets = np.cumsum([0.0] + [law.length for law in laws[:-1]])
        self.duration, self.length = float(self.ends[-1]), float(sum(law.length for law in laws))

    def times_at(self, s):
        s = np.atleast_1d(np.asarray(s, dtype=float))
        ends = self.offsets + [law.length for law in self.laws]
        i = _clip(np.searchsorted(ends, s, side="left"), 0, len(self.laws) - 1)
        starts = self.ends - [law.duration for law in self.laws]
        out = np.empty_like(s)
        for k in np.unique(i):
            m = i == k
            out[m] = starts[k] + self.laws[k].times_at(s[m] - self.offsets[k])
        return out

    def evaluate(self, t):
        t = _clip(np.atleast_1d(np.asarray(t, dtype=float)), 0.0, self.duration)
        i = _clip(np.searchsorted(self.ends, t, side="left"), 0, len(self.laws) - 1)
        s, sd, sdd = np.empty_like(t), np.empty_like(t), np.empty_like(t)
        starts = self.ends - [law.duration for law in self.laws]
        for k in np.unique(i):
            m = i == k
            s[m], sd[m], sdd[m] = self.laws[k].evaluate(t[m] - starts[k])
            s[m] += self.offsets[k]
        return s, sd, sdd


def rest_to_rest(kind: str, length: float, duration: float) -> Pieces:
    """The cubic or quintic law of one segment from rest to rest (Craig 7.36)."""
    if duration <= 0:
        return Pieces(JointPieces.single([length]), 0.0, length)
    make = quintic if kind == "quintic" else cubic
    coeffs = make(0.0, length, 0.0, 0.0, 0.0, 0.0, duration) if kind == "quintic" else \
        make(0.0, length, 0.0, 0.0, duration)
    return Pieces(JointPieces.single(coeffs), duration, length)


# --- the time-optimal law ----------------------------------------------------------------------


def _bands(dq: np.ndarray, ddq: np.ndarray, amax: np.ndarray):
    """Per grid point and joint, the band of feasible path accelerations u for a given x:
    -alpha + beta x <= u <= alpha + beta x (alpha = a / |q'|, beta = -q'' / q'), and where q' is
    (nearly) zero, an upper bound on x alone: |q''| x <= a."""
    scale = np.maximum(np.abs(dq).max(axis=1, keepdims=True), 1e-300)
    tiny = np.abs(dq) <= 1e-12 * scale
    safe = np.where(tiny, 1.0, dq)
    alpha = np.where(tiny, np.inf, amax / np.abs(safe))
    beta = np.where(tiny, 0.0, -ddq / safe)
    with np.errstate(divide="ignore"):
        x_only = np.where(tiny & (np.abs(ddq) > 0), amax / np.where(tiny, np.abs(ddq), 1.0), np.inf).min(axis=1)
    return alpha, beta, x_only


def fastest(s: np.ndarray, dq: np.ndarray, ddq: np.ndarray, vmax: np.ndarray, amax: np.ndarray,
            x_bound: np.ndarray | None = None) -> tuple[Pieces, np.ndarray]:
    """The time-optimal law from rest to rest on the grid s (N,), with the path derivatives
    dq, ddq (N x dof) there; ``x_bound`` an extra bound on sdot^2 per grid point (a tool
    speed). Returns the law and sdot^2 at the grid points.

    As TOPP-RA's interpolation scheme, the constant path acceleration u_i of interval i must
    satisfy the joint constraints at both its ends: at s_i with x_i, and at s_(i+1) with
    x_i + 2 delta_i u_i, so that the law keeps the limits at every grid point it passes."""
    n = len(s)
    delta = np.diff(s)
    alpha, beta, x_only = _bands(dq, ddq, amax)
    with np.errstate(divide="ignore", invalid="ignore"):
        x_point = np.minimum(np.min(np.where(np.abs(dq) > 0, vmax**2 / dq**2, np.inf), axis=1), x_only)
        # the far end's band in terms of u: u (1 - 2 delta beta') within -alpha' + beta' x ... alpha' + beta' x
        d = 1.0 - 2.0 * delta[:, None] * beta[1:]
        flat = np.abs(d) <= 1e-12
        far_alpha = np.where(flat, np.inf, alpha[1:] / np.abs(np.where(flat, 1.0, d)))
        far_beta = np.where(flat, 0.0, beta[1:] / np.where(flat, 1.0, d))
        far_x = np.where(flat & (np.abs(beta[1:]) > 0), alpha[1:] / np.abs(np.where(flat, beta[1:], 1.0)), np.inf)
    a_st = np.concatenate([alpha[:-1], far_alpha], axis=1)
    b_st = np.concatenate([beta[:-1], far_beta], axis=1)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        # every pair of bands: the lower edge of one below the upper edge of the other
        gap = b_st[:, :, None] - b_st[:, None, :]
        room = a_st[:, :, None] + a_st[:, None, :]
        pair = np.where(gap > 0, room / np.where(gap > 0, gap, 1.0), np.inf).reshape(n - 1, -1).min(axis=1)
        c = 1.0 / (2.0 * delta)
        # the next point's bound K enters through x (beta_j + c) <= alpha_j + K c
        slope = b_st + c[:, None]
        reach_a = np.where(slope > 0, a_st / np.where(slope > 0, slope, 1.0), np.inf)
        reach_b = np.where(slope > 0, c[:, None] / np.where(slope > 0, slope, 1.0), 0.0)
        # and u >= -x c (the next speed is not negative) below every upper edge
        down = -c[:, None] - b_st
        floor = np.where(down > 0, a_st / np.where(down > 0, down, 1.0), np.inf).min(axis=1)
    x_stage = np.minimum.reduce([x_point[:-1], pair, floor, far_x.min(axis=1)])
    if x_bound is not None:
        x_stage = np.minimum(x_stage, x_bound[:-1])
        x_point = np.minimum(x_point, x_bound)
    x_stage[0] = 0.0
    finite = np.isfinite(reach_a)
    reach_a, reach_b = np.where(finite, reach_a, np.inf), np.where(finite, reach_b, 0.0)
    keep = np.zeros(n)
    ra, rb, xs, xp = reach_a.tolist(), reach_b.tolist(), x_stage.tolist(), x_point.tolist()
    k = 0.0
    for i in range(n - 2, -1, -1):
        best = xs[i] if xs[i] < xp[i] else xp[i]
        for a_, b_ in zip(ra[i], rb[i]):
            v = a_ + b_ * k
            if v < best:
                best = v
        k = best if best > 0 else 0.0
        keep[i] = k
    x = np.zeros(n)
    al, be, dl, kl = a_st.tolist(), b_st.tolist(), delta.tolist(), keep.tolist()
    xi = 0.0
    for i in range(n - 1):
        u = (kl[i + 1] - xi) / (2 * dl[i])
        for a_, b_ in zip(al[i], be[i]):
            v = a_ + b_ * xi
            if v < u:
                u = v
        xi = min(max(xi + 2 * dl[i] * u, 0.0), kl[i + 1])
        x[i + 1] = xi
    x[-1] = 0.0
    return law_of(s, x), x


def law_of(s: np.ndarray, x: np.ndarray) -> Pieces:
    """The piecewise quadratic s(t) through the grid with sdot^2 = x there and constant path
    acceleration between grid points."""
    v = np.sqrt(np.maximum(x, 0.0))
    delta = np.diff(s)
    speed = v[:-1] + v[1:]
    dt = np.where(speed > 0, 2 * delta / np.where(speed > 0, speed, 1.0), 0.0)
    u = np.where(dt > 0, (v[1:] - v[:-1]) / np.where(dt > 0, dt, 1.0), 0.0)
    starts = np.concatenate([[0.0], np.cumsum(dt)[:-1]])
    coeffs = np.zeros((len(dt), 6))
    coeffs[:, 0], coeffs[:, 1], coeffs[:, 2] = s[:-1] - s[0], v[:-1], u / 2
    keep = dt > 0
    keep[0] = True
    duration = float(dt.sum())
    return Pieces(JointPieces(starts[keep], coeffs[keep]), duration, float(s[-1] - s[0]))


class Warped(Law):
    """``law`` with its clock run at rate r(tau) = dt/dtau: constant rho_k over segment k (between
    the law's times ``points``), ramping linearly to the next segment's over half of the
    shorter of the two on each side of their junction, so that the path velocity stays
    continuous; the rhos are solved so that segment k takes ``wanted[k]`` seconds."""

    def __init__(self, law: Law, points: np.ndarray, wanted: np.ndarray):
        base = np.diff(points)
        m = len(base)
        half = np.zeros(m + 1)  # the ramp's half-width at each junction
        for k in range(1, m):
            half[k] = 0.5 * min(base[k - 1], base[k])
        # rho_k (base_k - h_k/4 - h_(k+1)/4) + rho_(k-1) h_k/4 + rho_(k+1) h_(k+1)/4 = wanted_k
        diag = base - half[:-1] / 4 - half[1:] / 4
        lower, upper = half[1:-1] / 4, half[1:-1] / 4
        rho = _thomas(lower, diag, upper, np.asarray(wanted, dtype=float))
        if not np.all(rho > 0):
            raise ValueError("no continuous timing gives these segment times")
        nodes_tau, nodes_r = [0.0], [rho[0]]
        for k in range(1, m):
            nodes_tau += [points[k] - half[k], points[k] + half[k]]
            nodes_r += [rho[k - 1], rho[k]]
        nodes_tau.append(points[-1])
        nodes_r.append(rho[-1])
        tau, r = np.array(nodes_tau), np.array(nodes_r)
        keep = np.concatenate([[True], np.diff(tau) > 0])
        self._tau, self._r = tau[keep], r[keep]
        self._t = np.concatenate([[0.0], np.cumsum(np.diff(self._tau) * (self._r[:-1] + self._r[1:]) / 2)])
        self.law, self.rho = law, rho
        self.duration, self.length = float(self._t[-1]), law.length

    def evaluate(self, t):
        t = _clip(np.atleast_1d(np.asarray(t, dtype=float)), 0.0, self.duration)
        i = _clip(np.searchsorted(self._t, t, side="right") - 1, 0, len(self._t) - 2)
        ra, dtau = self._r[i], self._tau[i + 1] - self._tau[i]
        g = np.where(dtau > 0, (self._r[i + 1] - ra) / np.where(dtau > 0, dtau, 1.0), 0.0)
        e = t - self._t[i]
        d = 2 * e / (ra + np.sqrt(np.maximum(ra * ra + 2 * g * e, 0.0)))
        tau = self._tau[i] + d
        r = ra + g * d
        s, sd, sdd = self.law.evaluate(tau)
        return s, sd / r, (sdd - sd * g / r) / (r * r)


def _thomas(lower: np.ndarray, diag: np.ndarray, upper: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    """The tridiagonal system's solution (diagonally dominant: no pivoting)."""
    n = len(diag)
    c, d = np.zeros(n), np.zeros(n)
    b = diag.astype(float).copy()
    c_prev, d_prev = 0.0, 0.0
    for i in range(n):
        a_i = lower[i - 1] if i > 0 else 0.0
        denom = b[i] - a_i * c_prev
        c[i] = (upper[i] / denom) if i < n - 1 else 0.0
        d[i] = (rhs[i] - a_i * d_prev) / denom
        c_prev, d_prev = c[i], d[i]
    x = np.zeros(n)
    for i in range(n - 1, -1, -1):
        x[i] = d[i] - (c[i] * x[i + 1] if i < n - 1 else 0.0)
    return x
