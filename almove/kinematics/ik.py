"""Inverse kinematics: every branch of an arm's closed form (the PUMA 560, UR5 and Stanford arm:
:mod:`almove.kinematics.closed_form`), and damped least squares on Pinocchio for every other arm.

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
from .closed_form import ClosedFormIK, Family, solver
from .model import ArmModel, Kinematics, TaskSpace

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
                 restarts: int = 32):
        self.kin = kin
        self.model = kin.model
        self.max_iterations = max_iterations
        self.damping = damping
        self.restarts = restarts
        #: The arm's closed form, if it has one.
        self.closed_form: ClosedFormIK | None = None if kin.model.closed_form is None else solver(kin.model.closed_form)
        self._spread: np.ndarray | None = None

    def solve(self, rot: np.ndarray, pos: np.ndarray, near: np.ndarray) -> np.ndarray:
        """The configuration inside the limits, nearest ``near``, whose tool is at the target."""
        near = np.asarray(near, dtype=float)
        if self.closed_form is not None:
            candidates = self.closed_form.solutions(rot[None], pos[None])[0]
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
        if self.closed_form is None:
            raise ValueError(f"{self.model.name} has no closed-form inverse kinematics")
        return self.closed_form.solutions(rot[None], pos[None])[0]

    def solve_path(self, rots: np.ndarray, positions: np.ndarray, start: np.ndarray) -> np.ndarray:
        """Solve a sequence of poses, each on the branch nearest the previous solution."""
        out = np.empty((len(positions), self.model.dof))
        previous = np.asarray(start, dtype=float)
        form = self.closed_form
        if form is not None:
            i = 0
            while i < len(positions):
                every = form.solutions(rots[i:i + 1], positions[i:i + 1])[0]
                branch, best = _nearest(self.model, every, previous)
                if branch is None:
                    error = self._failure(rots[i], positions[i], previous, "the target is out of reach")
                    error.index = i
                    raise error
                # Along the path the same branch usually stays the nearest: follow it as far as
                # it provably does, all those samples at once, then choose again.
                window = slice(i, i + TRACK_WINDOW)
                family = form.family(rots[window], positions[window], branch)
                count = _follow(self.model, family, branch, best, out[i:],
                                lambda k, i=i: form.solutions(rots[i + k:i + k + 1], positions[i + k:i + k + 1])[0])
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
        """Damped least squares from ``seed``; only if that fails, from ``near`` (default: the
        seed), the home pose and the arm's spread configurations (:meth:`spread`), in that
        order, the same for every target. The result shifted by whole turns as near ``near`` as
        the limits allow."""
        near = seed if near is None else near
        lo, hi = self.model.qmin, self.model.qmax

        def seeds():
            yield seed
            if near is not seed:
                yield near
            yield self.model.home
            yield from self.spread()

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

    def spread(self) -> np.ndarray:
        """The restarts of damped least squares: ``restarts`` configurations spread evenly over
        the joint limits (the Halton sequence, a revolute joint's range taken as one turn at most
        about its middle), the same for every call (restarts x dof)."""
        if self._spread is None:
            lo, hi = self.model.qmin, self.model.qmax
            revolute = np.array([kind is JointType.REVOLUTE for kind in self.model.joint_types])
            middle, half = 0.5 * (lo + hi), 0.5 * (hi - lo)
            half = np.where(revolute, np.minimum(half, math.pi), half)
            self._spread = middle - half + 2 * half * halton(self.restarts, self.model.dof)
        return self._spread

    def _dls(self, rot: np.ndarray, pos: np.ndarray, q: np.ndarray) -> tuple[np.ndarray, tuple[float, float]]:
        """Damped least squares (Levenberg-Marquardt) from q, each step the resolved-rate step
        dq = J^# dx of seeds/004 (slide "Resolved Motion Rate Control") with J J^T damped: a step
        that makes the error smaller is taken and the damping lowered tenfold, one that does not
        is refused and the damping raised tenfold; no joint moves more than MAX_DLS_STEP in one
        step; a joint with a range shorter than a turn is kept inside its limits, one that turns
        a full turn or more moves freely (whole turns are taken off at the end). Stops at an
        error below 1e-12, when the damping grows past MAX_DAMPING (no step helps: a local
        minimum or the edge of the limits), when STALL_STEPS steps have not halved the error, or
        after ``max_iterations`` steps. (q, residual)."""
        model, kin = self.model, self.kin
        space = model.task_space
        rows = space.rows
        target = pin.SE3(rot, pos)
        lo, hi = self._dls_bounds()
        lam2 = self.damping ** 2

        def error_at(q):
            current = kin.tool_se3(q)
            if space is TaskSpace.POSE:
                miss = current.actInv(target)
                return pin.log6(miss).vector[rows], miss  # in the tool frame
            return (pos - current.translation)[rows], None

        def jacobian_at(q, miss):
            if space is TaskSpace.POSE:
                return (pin.Jlog6(miss) @ kin.jacobian(q, local=True))[rows]
            return kin.jacobian(q)[rows]

        error, miss = error_at(q)
        size = float(np.linalg.norm(error))
        jac = None
        sizes = []
        for _ in range(self.max_iterations):
            if size < 1e-12:
                break
            sizes.append(size)
            if len(sizes) > STALL_STEPS and size > 0.5 * sizes[-1 - STALL_STEPS]:
                break  # crawling (along a limit, or into a local minimum): a restart does better
            if jac is None:
                jac = jacobian_at(q, miss)
            step = jac.T @ np.linalg.solve(jac @ jac.T + lam2 * np.eye(len(error)), error)
            largest = float(np.max(np.abs(step)))
            if largest > MAX_DLS_STEP:
                step *= MAX_DLS_STEP / largest
            trial = np.clip(q + step, lo, hi)
            trial_error, trial_miss = error_at(trial)
            trial_size = float(np.linalg.norm(trial_error))
            if trial_size < size:
                q, error, miss, size, jac = trial, trial_error, trial_miss, trial_size, None
                lam2 = max(0.1 * lam2, MIN_DAMPING ** 2)
            else:
                lam2 *= 10.0
                if lam2 > MAX_DAMPING ** 2:
                    break
        return q, residual(kin, q, rot, pos)

    def _dls_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """The bounds damped least squares keeps each joint in: its limits, none for a revolute
        joint whose range is a full turn or more."""
        model = self.model
        revolute = np.array([kind is JointType.REVOLUTE for kind in model.joint_types])
        free = revolute & (model.qmax - model.qmin >= TWO_PI * (1 - 1e-12))
        return np.where(free, -np.inf, model.qmin), np.where(free, np.inf, model.qmax)

    def _failure(self, rot, pos, q, reason: str, err: tuple[float, float] | None = None) -> IKError:
        err = err if err is not None else residual(self.kin, q, rot, pos)
        return IKError.for_target(self.model.name, pos, err, reason)


TRACK_WINDOW = 4096  # samples followed on one branch at a time
MAX_DLS_STEP = 0.5  # [rad or m]: the largest joint step of one damped-least-squares iteration
MIN_DAMPING, MAX_DAMPING = 1e-6, 1e3  # the range of damped least squares' damping
STALL_STEPS = 25  # damped least squares gives up when this many steps have not halved the error
KNOT_STRIDE = 50  # numeric IK along a path: samples solved one after another, the rest in batches
NEWTON_STEPS = 6
JUMP = 0.1  # [rad or m]: a step between samples at least this large, and ten times the usual, is a jump


def halton(n: int, dims: int) -> np.ndarray:
    """The first n points (from the second) of the Halton sequence in [0, 1)^dims: in dimension
    j the radical inverse of the point's index in base the j-th prime (n x dims)."""
    primes: list[int] = []
    candidate = 2
    while len(primes) < dims:
        if all(candidate % p for p in primes):
            primes.append(candidate)
        candidate += 1
    out = np.zeros((n, dims))
    for j, base in enumerate(primes):
        for i in range(n):
            k, scale = i + 1, 1.0
            while k:
                scale /= base
                out[i, j] += scale * (k % base)
                k //= base
    return out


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


def _follow(model: ArmModel, family: Family, branch: int, first: np.ndarray, out: np.ndarray,
            candidates_at) -> int:
    """Write into ``out`` the samples (from the first, which is ``first``) for which following
    ``branch`` of a closed form gives what choosing the nearest valid solution one sample after
    another would: each sample's branch value, wrapped near the one before, is the nearest valid
    candidate. ``family`` is the closed form's pair holding the branch along the samples;
    ``candidates_at(k)`` every solution at sample k, for the samples where the other branches
    cannot be ruled out cheaply. Returns how many samples (at least one)."""
    path, sibling = family.pair[:, branch % 2], family.pair[:, 1 - branch % 2]
    revolute = np.array([kind is JointType.REVOLUTE for kind in model.joint_types])
    # The branch's values made continuous, starting from ``first`` (a whole-turn shift of it).
    run = np.where(np.isfinite(path), path, 0.0)
    run = np.where(revolute, np.unwrap(run, axis=0), run) + (first - run[0])
    out[0] = first
    if len(path) == 1:
        return 1
    previous = run[:-1]
    own, valid = _wrap_many(path[1:], previous, model)
    own_distance = np.sum((own - previous) ** 2, axis=-1)

    def turns(x):  # |x| up to whole turns: wrapping into the limits never brings an angle nearer
        return np.abs(x - TWO_PI * np.round(x * (1 / TWO_PI)))

    # Lower bounds of how near the other branches can be: the sibling in full, every other pair
    # by the one joint that tells it (a branch that does not reach: never).
    bound = np.sum(np.where(revolute, turns(sibling[1:] - previous), np.abs(sibling[1:] - previous)) ** 2, axis=-1)
    for joint, values in family.others:
        gap = values[1:] - previous[:, joint]
        bound = np.fmin(bound, (turns(gap) if revolute[joint] else np.abs(gap)) ** 2)
    nearest = ~(bound <= own_distance)  # (NaN: no other branch reaches)
    for k in np.flatnonzero(~nearest & valid):
        nearest[k] = _nearest(model, candidates_at(k + 1), previous[k])[0] == branch
    good = nearest & valid & np.all(np.abs(own - run[1:]) <= 1e-12, axis=1)
    count = 1 + (int(np.argmin(good)) if not good.all() else len(good))
    out[1:count] = own[:count - 1]
    return count
