"""Inverse kinematics: every branch of the PUMA's closed form, and damped least squares on
Pinocchio for every other arm.

Targets are tool poses in the arm's base frame. What a target constrains follows the arm's
:class:`~almove.kinematics.model.TaskSpace` (the whole pose for six joints or more, the
position, or x and y for planar arms). The solution returned is the one nearest a given
configuration among those inside the joint limits; no solution is an
:class:`~almove.errors.IKError` carrying the target and the residual, never a best effort.
"""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin

from ..errors import IKError
from .catalog import JointType
from .model import ArmModel, ClosedForm, Kinematics, TaskSpace

POSITION_TOLERANCE = 1e-9  # [m]
ORIENTATION_TOLERANCE = 1e-9  # [rad]
TWO_PI = 2.0 * math.pi


def wrap_into_limits(q: np.ndarray, near: np.ndarray, model: ArmModel) -> np.ndarray | None:
    """Shift each revolute joint of ``q`` by whole turns to lie inside the limits and as
    near ``near`` as possible; None if some joint cannot be brought inside."""
    wrapped, inside = _wrap_many(np.asarray(q, dtype=float), np.asarray(near, dtype=float), model)
    return wrapped if inside else None


def residual(kin: Kinematics, q: np.ndarray, rot: np.ndarray, pos: np.ndarray) -> tuple[float, float]:
    """(position error [m], orientation error [rad]) of configuration ``q`` for a target."""
    r, p = kin.tool_pose(q)
    space = kin.model.task_space
    if space is TaskSpace.PLANAR:
        return float(np.linalg.norm((p - pos)[:2])), 0.0
    position_error = float(np.linalg.norm(p - pos))
    if space is TaskSpace.POSITION:
        return position_error, 0.0
    return position_error, float(np.linalg.norm(pin.log3(r.T @ rot)))


class InverseKinematics:
    """Solves tool poses for one arm: ``solve(rot, pos, near)``."""

    def __init__(self, kin: Kinematics, *, max_iterations: int = 200, damping: float = 1e-3,
                 restarts: int = 8):
        self.kin = kin
        self.model = kin.model
        self.max_iterations = max_iterations
        self.damping = damping
        self.restarts = restarts

    def solve(self, rot: np.ndarray, pos: np.ndarray, near: np.ndarray) -> np.ndarray:
        """The configuration inside the limits, nearest ``near``, whose tool is at the target."""
        near = np.asarray(near, dtype=float)
        if self.model.closed_form is ClosedForm.PUMA:
            candidates = puma_solutions(self.model, rot[None], pos[None])[0]
            best = _nearest_valid(self.model, candidates, near)
            if best is not None:
                err = residual(self.kin, best, rot, pos)
                if err[0] > 10 * POSITION_TOLERANCE or err[1] > 10 * ORIENTATION_TOLERANCE:
                    raise self._failure(rot, pos, best, "the closed form lost precision", err)
                return best
            raise self._failure(rot, pos, near, "no solution of the closed form is inside the joint limits"
                                if np.isfinite(candidates).any() else "the target is out of reach")
        return self._numeric(rot, pos, near)

    def solve_all(self, rot: np.ndarray, pos: np.ndarray) -> np.ndarray:
        """Every closed-form solution (branches x dof; rows of NaN where a branch has none)."""
        if self.model.closed_form is not ClosedForm.PUMA:
            raise ValueError(f"{self.model.name} has no closed-form inverse kinematics")
        return puma_solutions(self.model, rot[None], pos[None])[0]

    def solve_path(self, rots: np.ndarray, positions: np.ndarray, start: np.ndarray) -> np.ndarray:
        """Solve a sequence of poses, each on the branch nearest the previous solution."""
        out = np.empty((len(positions), self.model.dof))
        previous = np.asarray(start, dtype=float)
        if self.model.closed_form is ClosedForm.PUMA:
            i = 0
            while i < len(positions):
                every = puma_solutions(self.model, rots[i:i + 1], positions[i:i + 1])[0]
                branch, best = _nearest(self.model, every, previous)
                if branch is None:
                    error = self._failure(rots[i], positions[i], previous, "the target is out of reach")
                    error.index = i
                    raise error
                # Along the path the same branch usually stays the nearest: follow it as far as
                # it provably does, all those samples at once, then choose again.
                window = slice(i, i + TRACK_WINDOW)
                arm = puma_arm(rots[window], positions[window], branch // 4, (branch // 2) % 2)
                count = _follow(self.model, arm, branch, best, out[i:],
                                lambda k, i=i: puma_solutions(self.model, rots[i + k:i + k + 1],
                                                              positions[i + k:i + k + 1])[0])
                previous = out[i + count - 1]
                i += count
            return out
        return self._numeric_path(rots, positions, previous, out)

    def _numeric_path(self, rots: np.ndarray, positions: np.ndarray, start: np.ndarray,
                      out: np.ndarray) -> np.ndarray:
        """Damped least squares along a path: every KNOT_STRIDE-th sample from the solution
        before it, one after another; the samples between from the knots' interpolation by
        Newton steps on all of them at once (vectorised forward kinematics and Jacobians). A
        sample whose batch solution does not converge, leaves the limits or jumps is solved on
        its own from the one before it."""
        n = len(positions)
        knots = np.unique(np.append(np.arange(0, n, KNOT_STRIDE), n - 1))
        previous, last = start, 0
        for k in knots:
            try:
                # From the knot before, moved by one Newton step toward this one, so that the
                # solve stays on the branch the path is on.
                out[k] = self._numeric(rots[k], positions[k], self._predict(previous, rots[k], positions[k]),
                                       near=previous)
            except IKError:
                for i in range(last + 1 if k else 0, k + 1):  # the first sample since the last knot that fails
                    out[i] = self._sample(rots, positions, i, out[i - 1] if i else start)
            previous, last = out[k], k
        guess = np.array([np.interp(np.arange(n), knots, out[knots, j]) for j in range(self.model.dof)]).T
        q, converged = self._newton(rots, positions, guess)
        step_limit = np.max(np.abs(np.diff(out[knots], axis=0)), initial=0.0) + 1e-3
        good = converged & np.all(np.abs(q - guess) <= step_limit, axis=1) & np.all(self.model.within_limits(q), axis=1)
        good[knots] = False  # already solved
        out[good] = q[good]
        for i in np.flatnonzero(~good):
            if i not in knots or i == 0:
                out[i] = self._sample(rots, positions, i, out[i - 1] if i else start)
        # A jump between neighbours that the path's own steps do not explain means a knot
        # landed on another branch: from the knot before it, solve sample by sample.
        steps = np.max(np.abs(np.diff(np.vstack([start, out]), axis=0)), axis=1)
        jumps = np.flatnonzero(steps > max(JUMP, 10 * float(np.median(steps))))
        if len(jumps):
            first = int(knots[np.searchsorted(knots, jumps[0] - 1, side="right") - 1]) if jumps[0] > 0 else 0
            for i in range(first, n):
                out[i] = self._sample(rots, positions, i, out[i - 1] if i else start)
        return out

    def follow(self, rots: np.ndarray, positions: np.ndarray, start: np.ndarray) -> np.ndarray:
        """A sequence of poses, each solved from the solution before by Newton steps with the
        least-norm correction: for a redundant arm, the path of resolved motion rate control,
        whose joint rates are J^+ times the tool's."""
        out = np.empty((len(positions), self.model.dof))
        previous = np.asarray(start, dtype=float)
        rows = self.model.task_space.rows
        task = self.model.task_space
        damping = (self.damping ** 2) * np.eye(len(range(6)[rows]))
        for i in range(len(positions)):
            q = previous.copy()
            for _ in range(NEWTON_STEPS + 1):  # one configuration at a time: Pinocchio directly
                r, p = self.kin.tool_pose(q)
                miss = positions[i] - p
                turn = np.array(pin.log3(rots[i] @ r.T))
                position = float(np.linalg.norm(miss[:2] if task is TaskSpace.PLANAR else miss))
                angle = float(np.linalg.norm(turn)) if task is TaskSpace.POSE else 0.0
                error = np.concatenate([miss, turn])[rows]
                if float(np.linalg.norm(error)) < 1e-12:
                    break
                jac = self.kin.jacobian(q)[rows]
                q = q + jac.T @ np.linalg.solve(jac @ jac.T + damping, error)
            if position > POSITION_TOLERANCE or angle > ORIENTATION_TOLERANCE or \
                    not np.all(self.model.within_limits(q)):
                failure = self._failure(rots[i], positions[i], previous, "the target is out of reach from the "
                                        "configuration before it")
                failure.index = i
                raise failure
            out[i] = previous = q
        return out

    def refine(self, rots: np.ndarray, positions: np.ndarray, guess: np.ndarray) -> np.ndarray:
        """Each guess moved onto its pose by least-norm Newton steps (all at once)."""
        q, ok = self._newton(rots, positions, np.asarray(guess, dtype=float))
        if not ok.all():
            i = int(np.flatnonzero(~ok)[0])
            error = self._failure(rots[i], positions[i], guess[i], "the target is out of reach")
            error.index = i
            raise error
        return q

    def _predict(self, q: np.ndarray, rot: np.ndarray, pos: np.ndarray) -> np.ndarray:
        """q moved by one damped Newton step toward the target pose (rot, pos)."""
        rows = self.model.task_space.rows
        r, p = self.kin.tool_pose(q)
        error = np.concatenate([pos - p, rotation_vectors((rot @ r.T)[None])[0]])[rows]
        if not np.all(np.isfinite(error)):
            return q
        jac = self.kin.jacobian(q)[rows]
        step = jac.T @ np.linalg.solve(jac @ jac.T + self.damping ** 2 * np.eye(len(error)), error)
        return np.clip(q + step, self.model.qmin, self.model.qmax)

    def _sample(self, rots, positions, i: int, near: np.ndarray) -> np.ndarray:
        try:
            return self._numeric(rots[i], positions[i], near)
        except IKError as error:
            error.index = int(i)
            raise

    def _newton(self, rots: np.ndarray, positions: np.ndarray, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Newton steps q += J^+ e for all rows at once, e the pose error in base axes
        (position, and the rotation vector from the tool's orientation to the target's);
        (q, which rows converged)."""
        rows = self.model.task_space.rows
        q = q.copy()
        converged = np.zeros(len(q), bool)
        for _ in range(NEWTON_STEPS):
            r, p = self.kin.tool_poses(q)
            error = np.hstack([positions - p, rotation_vectors(rots @ r.transpose(0, 2, 1))])[:, rows]
            size = np.linalg.norm(error, axis=1)
            converged = size < 1e-12
            if converged.all():
                break
            jac = self.kin.jacobians(q)[:, rows]
            damped = jac @ jac.transpose(0, 2, 1) + (self.damping ** 2) * np.eye(jac.shape[1])
            q += (jac.transpose(0, 2, 1) @ np.linalg.solve(damped, error[:, :, None]))[:, :, 0]
        r, p = self.kin.tool_poses(q)
        position_error = np.linalg.norm(positions - p, axis=1)
        angle_error = np.linalg.norm(rotation_vectors(rots @ r.transpose(0, 2, 1)), axis=1)
        if self.model.task_space is not TaskSpace.POSE:
            angle_error = np.zeros(len(q))
        if self.model.task_space is TaskSpace.PLANAR:
            position_error = np.linalg.norm((positions - p)[:, :2], axis=1)
        return q, (position_error <= POSITION_TOLERANCE) & (angle_error <= ORIENTATION_TOLERANCE)

    # -- damped least squares on Pinocchio
    def _numeric(self, rot: np.ndarray, pos: np.ndarray, seed: np.ndarray, near: np.ndarray | None = None) -> np.ndarray:
        """Damped least squares from ``seed`` (then from home, then from fixed random
        configurations), the result shifted by whole turns as near ``near`` (default: the seed)
        as the limits allow."""
        near = seed if near is None else near
        lo, hi = self.model.qmin, self.model.qmax

        def seeds():
            yield seed
            if near is not seed:
                yield near
            yield self.model.home
            rng = np.random.default_rng(0)  # the same restarts for every target: a solve does not depend on the ones before
            for _ in range(self.restarts):
                yield rng.uniform(lo, hi)

        best_q, best_err = near, (math.inf, math.inf)
        for start in seeds():
            q, err = self._dls(rot, pos, np.clip(start, lo, hi))
            if err[0] <= POSITION_TOLERANCE * 10 and err[1] <= ORIENTATION_TOLERANCE * 10:
                wrapped = wrap_into_limits(q, near, self.model)
                if wrapped is not None:
                    return wrapped
            if sum(err) < sum(best_err):
                best_q, best_err = q, err
        raise self._failure(rot, pos, best_q, "damped least squares did not converge inside the "
                            "joint limits", best_err)

    def _dls(self, rot: np.ndarray, pos: np.ndarray, q: np.ndarray) -> tuple[np.ndarray, tuple[float, float]]:
        model, kin = self.model, self.kin
        space = model.task_space
        rows = space.rows
        target = pin.SE3(rot, pos)
        lam2 = self.damping ** 2
        for _ in range(self.max_iterations):
            current = kin.tool_se3(q)
            if space is TaskSpace.POSE:
                error = pin.log6(current.actInv(target)).vector  # in the tool frame
                jac = pin.Jlog6(current.actInv(target)) @ kin.jacobian(q, local=True)
            else:
                error = (pos - current.translation)
                jac = kin.jacobian(q)[:3]
            error, jac = error[rows], jac[rows]
            if np.linalg.norm(error) < 1e-12:
                break
            step = jac.T @ np.linalg.solve(jac @ jac.T + lam2 * np.eye(len(error)), error)
            q = np.clip(q + step, model.qmin, model.qmax)
        return q, residual(kin, q, rot, pos)

    def _failure(self, rot, pos, q, reason: str, err: tuple[float, float] | None = None) -> IKError:
        err = err if err is not None else residual(self.kin, q, rot, pos)
        return IKError.for_target(self.model.name, pos, err, reason)


TRACK_WINDOW = 4096  # samples followed on one branch at a time
KNOT_STRIDE = 50  # numeric IK along a path: samples solved one after another, the rest in batches
NEWTON_STEPS = 6
JUMP = 0.1  # [rad or m]: a step between samples at least this large, and ten times the usual, is a jump


def rotation_vectors(rots: np.ndarray) -> np.ndarray:
    """log3 of each rotation (N x 3 x 3 -> N x 3), for angles below pi: theta / (2 sin theta)
    times the vector of R - R^T (1/2 of it near 0). Angles near pi are NaN (the caller's rows
    then do not converge and are solved another way)."""
    vee = np.stack([rots[:, 2, 1] - rots[:, 1, 2], rots[:, 0, 2] - rots[:, 2, 0],
                    rots[:, 1, 0] - rots[:, 0, 1]], axis=1)
    cos = np.clip((np.trace(rots, axis1=1, axis2=2) - 1.0) / 2.0, -1.0, 1.0)
    theta = np.arccos(cos)
    with np.errstate(invalid="ignore", divide="ignore"):
        scale = np.where(theta < 1e-6, 0.5 + theta ** 2 / 12.0, theta / (2.0 * np.sin(theta)))
    scale = np.where(theta > math.pi - 1e-3, np.nan, scale)
    return vee * scale[:, None]


def _wrap_many(q: np.ndarray, near: np.ndarray, model: ArmModel) -> tuple[np.ndarray, np.ndarray]:
    """wrap_into_limits for arrays (..., dof) at once: (the wrapped values, whether each row
    could be brought inside the limits and is finite). For a revolute joint, the whole turns k
    that put q + 2 pi k inside the limits, the one nearest ``near``."""
    slack = 1e-9 * np.maximum(1.0, model.qmax - model.qmin)
    lo, hi = model.qmin - slack, model.qmax + slack
    revolute = np.array([kind is JointType.REVOLUTE for kind in model.joint_types])
    with np.errstate(invalid="ignore"):
        k_lo, k_hi = np.ceil((lo - q) / TWO_PI), np.floor((hi - q) / TWO_PI)
        k = np.clip(np.round((near - q) / TWO_PI), k_lo, k_hi)
        wrapped = np.where(revolute, q + TWO_PI * k, q)
        inside = np.where(revolute, k_lo <= k_hi, (lo <= q) & (q <= hi))
    return wrapped, np.all(inside & np.isfinite(q), axis=-1)


def _nearest(model: ArmModel, candidates: np.ndarray, near: np.ndarray) -> tuple[int | None, np.ndarray]:
    """(which of the candidates (rows), wrapped into the limits, is nearest ``near``, or None if
    none can be brought inside; that candidate wrapped)."""
    wrapped, valid = _wrap_many(candidates, near[None, :], model)
    distance = np.where(valid, np.sum((wrapped - near) ** 2, axis=-1), np.inf)
    index = int(np.argmin(distance))
    return (index if np.isfinite(distance[index]) else None), wrapped[index]


def _nearest_valid(model: ArmModel, candidates: np.ndarray, near: np.ndarray) -> np.ndarray | None:
    index, wrapped = _nearest(model, candidates, near)
    return None if index is None else wrapped


def _follow(model: ArmModel, arm, branch: int, first: np.ndarray, out: np.ndarray, candidates_at) -> int:
    """Write into ``out`` the samples (from the first, which is ``first``) for which following
    ``branch`` of the PUMA's closed form gives what choosing the nearest valid solution one
    sample after another would: each sample's branch value, wrapped near the one before, is the
    nearest valid candidate. ``arm`` is puma_arm's answer for the branch's shoulder and elbow;
    ``candidates_at(k)`` all eight solutions at sample k, for the samples where the other
    branches cannot be ruled out cheaply. Returns how many samples (at least one)."""
    both, other_q1, other_q3 = arm
    path, flipped = both[:, branch % 2], both[:, 1 - branch % 2]
    # The branch's values made continuous, starting from ``first`` (a whole-turn shift of it).
    run = np.where(np.isfinite(path), path, 0.0)
    run = np.unwrap(run, axis=0) + (first - run[0])
    out[0] = first
    if len(path) == 1:
        return 1
    previous = run[:-1]
    own, valid = _wrap_many(path[1:], previous, model)
    own_distance = np.sum((own - previous) ** 2, axis=-1)

    def turns(x):  # |x| up to whole turns: wrapping into the limits never brings an angle nearer
        return np.abs(x - TWO_PI * np.round(x * (1 / TWO_PI)))

    # Lower bounds of how near the other seven branches can be: the other wrist in full, the other
    # elbow by q3 alone, the other shoulder by q1 alone (a branch that does not reach: never).
    bound = np.fmin(np.fmin(np.sum(turns(flipped[1:] - previous) ** 2, axis=-1),
                            turns(other_q3[1:] - previous[:, 2]) ** 2),
                    turns(other_q1[1:] - previous[:, 0]) ** 2)
    nearest = ~(bound <= own_distance)  # (NaN: no other branch reaches)
    for k in np.flatnonzero(~nearest & valid):
        nearest[k] = _nearest(model, candidates_at(k + 1), previous[k])[0] == branch
    good = nearest & valid & np.all(np.abs(own - run[1:]) <= 1e-12, axis=1)
    count = 1 + (int(np.argmin(good)) if not good.all() else len(good))
    out[1:count] = own[:count - 1]
    return count


# --- the PUMA 560's closed form --------------------------------------------------------------


def puma_solutions(model: ArmModel, rots: np.ndarray, positions: np.ndarray) -> np.ndarray:
    """All eight solutions (N x 8 x 6) for N tool poses of the PUMA 560 in its base frame, in
    the order (shoulder, elbow, wrist) = (+,+,+), (+,+,-), (+,-,+), ... ; NaN where a branch
    does not reach. Vectorised over the N poses.

    With Robotics Toolbox's standard DH parameters the wrist centre is the tool point:
    - q1 from ``px sin q1 - py cos q1 = d3`` (two shoulder branches),
    - q3 from the distance of the wrist centre to the shoulder (two elbow branches),
    - q2 from the direction to the wrist centre in the arm's plane,
    - q4, q5, q6 from R36 = R03^T R = Rz(q4) Ry(-q5) Rz(q6) (two wrist branches).
    """
    rots = np.asarray(rots, dtype=float)
    positions = np.asarray(positions, dtype=float)
    n = len(positions)
    # The four shoulder and elbow branches as one batch of 4n poses (one pass of numpy calls).
    shoulder, elbow = np.repeat([0, 0, 1, 1], n), np.repeat([0, 1, 0, 1], n)
    both, _, _ = puma_arm(np.tile(rots, (4, 1, 1)), np.tile(positions, (4, 1)), shoulder, elbow)
    return both.reshape(4, n, 2, 6).transpose(1, 0, 2, 3).reshape(n, 8, 6)


PUMA = dict(d1=0.67183, a2=0.4318, d3=0.15005, a3=0.0203, d4=0.4318)  # [m], Robotics Toolbox's Puma560


def puma_arm(rots: np.ndarray, positions: np.ndarray, shoulder, elbow):
    """One shoulder and elbow branch (0 or 1 each, or one per pose) of the PUMA's closed form
    for N poses: (its two wrist solutions N x 2 x 6, NaN where the branch does not reach; q1 of
    the other shoulder; q3 of the other elbow), the last two for bounding how near those
    branches can be."""
    d1, a2, d3, a3, d4 = (PUMA[k] for k in ("d1", "a2", "d3", "a3", "d4"))
    n = len(positions)
    px, py, pz = positions[:, 0], positions[:, 1], positions[:, 2] - d1
    r = np.hypot(px, py)
    phi = np.arctan2(py, px)
    with np.errstate(invalid="ignore", divide="ignore"):
        s = np.arcsin(np.clip(d3 / r, -1.0, 1.0))
        shoulder_ok = r >= d3 * (1 - 1e-12)
        rho = math.hypot(a3, d4)
        beta = math.atan2(d4, a3)
        right, left = phi + s, phi + math.pi - s
        q1, other_q1 = np.where(shoulder == 0, right, left), np.where(shoulder == 0, left, right)
        c1, s1 = np.cos(q1), np.sin(q1)
        u = c1 * px + s1 * py
        v = pz
        k = (u * u + v * v - a2 * a2 - a3 * a3 - d4 * d4) / (2 * a2)
        elbow_ok = shoulder_ok & (np.abs(k) <= rho * (1 + 1e-12))
        gamma = np.arccos(np.clip(k / rho, -1.0, 1.0))
        up, down = gamma - beta, -gamma - beta
        q3, other_q3 = np.where(elbow == 0, up, down), np.where(elbow == 0, down, up)
        c3, s3 = np.cos(q3), np.sin(q3)
        q2 = np.arctan2(v, u) - np.arctan2(a3 * s3 + d4 * c3, a2 + a3 * c3 - d4 * s3)
        r36 = np.matmul(_puma_r03(q1, q2, q3).transpose(0, 2, 1), rots)  # R03^T R
        out = np.empty((n, 2, 6))
        for i_wr, wrist in enumerate(_zyz_minus(r36)):
            for j, value in enumerate((q1, q2, q3, *wrist)):
                out[:, i_wr, j] = value
        out[~elbow_ok] = np.nan
    return out, np.where(shoulder_ok, other_q1, np.nan), np.where(elbow_ok, other_q3, np.nan)


def _puma_r03(q1, q2, q3) -> np.ndarray:
    """R01 R12 R23 = Rz(q1) Rx(pi/2) Rz(q2 + q3) Rx(-pi/2) = Rz(q1) Ry(-(q2 + q3))."""
    c1, s1 = np.cos(q1), np.sin(q1)
    c23, s23 = np.cos(q2 + q3), np.sin(q2 + q3)
    r = np.empty((len(q1), 3, 3))
    r[:, 0, 0] = c1 * c23
    r[:, 0, 1] = -s1
    r[:, 0, 2] = -c1 * s23
    r[:, 1, 0] = s1 * c23
    r[:, 1, 1] = c1
    r[:, 1, 2] = -s1 * s23
    r[:, 2, 0] = s23
    r[:, 2, 1] = 0.0
    r[:, 2, 2] = c23
    return r


def _zyz_minus(r: np.ndarray):
    """Both (q4, q5, q6) with R = Rz(q4) Ry(-q5) Rz(q6). q5 comes from atan2 (precise), q4 from
    the third column, and q6 from what is left, M = (Rz(q4) Ry(-q5))^T R, so that the three
    reproduce R even where q4 alone is ill-determined (q5 near 0). At the wrist singularity
    (q5 = 0) q4 = 0 and q6 takes the whole turn."""
    sb = np.hypot(r[:, 0, 2], r[:, 1, 2])
    b = np.arctan2(sb, r[:, 2, 2])
    a = np.where(sb < 1e-12, 0.0, np.arctan2(r[:, 1, 2], r[:, 0, 2]))
    c4, s4 = np.cos(a), np.sin(a)
    cb, sbeta = np.cos(b), np.sin(b)
    # rows 0 and 1 of M = Ry(-q5)^T Rz(q4)^T R give cos and sin of q6
    rz_t_r0 = c4 * r[:, 0, 0] + s4 * r[:, 1, 0]  # (Rz^T R)[0, 0]
    rz_t_r1 = -s4 * r[:, 0, 0] + c4 * r[:, 1, 0]  # (Rz^T R)[1, 0]
    m00 = cb * rz_t_r0 - sbeta * r[:, 2, 0]
    m10 = rz_t_r1
    yield a, -b, np.arctan2(m10, m00)
    # The other wrist, q4 + pi and -q5: cos and sin of q4 change sign, and so do both of M's entries.
    yield a + math.pi, b, np.arctan2(-m10, -m00)
