"""The joints along a tool path: inverse kinematics at values of s, and the joint path's
derivatives along s from the Jacobian, q' = J^-1 x' and q'' = J^-1 (x'' - J' q'), where x' and
x'' are the tool's twist per unit s and its derivative and J' q' the tool's acceleration at zero
joint acceleration (Kinematics.drifts). Joint rates and accelerations at any timing s(t) are
then qd = q' sdot and qdd = q' sddot + q'' sdot^2, exactly, whatever the path-update rate.

Craig's geometric problems 1 and 3 (seeds/003 slides 7.40, 7.42) are found here: a value of s
the arm cannot reach, and a jump to another solution branch between two neighbouring values.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from ...errors import BranchSwitch, CartesianUnreachable, IKError, Span
from .geometry import PathState, Pose, ToolPath
from ..plan import clip as _clip

SPACING = 0.004  # [m of path] between grid points along a piece
PIECE_POINTS = 16  # at least this many grid intervals per line or arc
BLEND_POINTS = 64  # and per blend, whose curvature changes quickly
MAX_STEP = 0.02  # [rad or m]: grid intervals where a joint moves more are halved
REFINE_ROUNDS = 3
LEAST_NORM_STEP = 1e-4  # [rad or m]: a redundant arm's grid step may differ this much from J^+ x' ds
MAX_GRID = 20000


def grid(path: ToolPath) -> np.ndarray:
    """Values of s covering every piece at SPACING or finer (piece ends included)."""
    parts = []
    bounds = path.piece_bounds()
    for a, b, kind in zip(bounds[:-1], bounds[1:], path.kinds):
        if b > a:
            count = max(BLEND_POINTS if kind == "blend" else PIECE_POINTS, int(np.ceil((b - a) / SPACING)))
            parts.append(np.linspace(a, b, count + 1))
    if not parts:
        return np.array([0.0, path.length])
    return np.unique(np.concatenate(parts))


class JointPath:
    """Solves the arm along one tool path."""

    def __init__(self, path: ToolPath, ik, kin, base: Pose, rows: slice, offset: Pose | None,
                 span: Span | None, between):
        self.path, self.ik, self.kin, self.base, self.rows = path, ik, kin, base, rows
        self.offset, self.span, self.between = offset, span, between
        dof = kin.model.dof
        #: A redundant arm's pose does not fix its joints: its path is the least-norm one,
        #: followed along the grid, and other points of it are taken from the grid.
        self.redundant = len(range(6)[rows]) < dof
        self._known: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None
        #: (s, q', the Jacobians) on the grid
        self.grid_derivatives: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None

    def local(self, s: np.ndarray) -> PathState:
        """The tool's path at s in the arm's base frame."""
        state = self.path.state(s)
        if self.offset is not None:
            state = state.carried(self.offset)
        return state.seen_from(self.base)

    def solve(self, s: np.ndarray, start_q: np.ndarray, state: PathState | None = None) -> np.ndarray:
        """q at s (increasing), each from the one before, on the start's branch (``state``:
        the path's local state at s, if known)."""
        state = self.local(s) if state is None else state
        try:
            if self.redundant:
                return self._least_norm(s, state, np.asarray(start_q, dtype=float))
            return self.ik.solve_path(state.rot, state.pos, np.asarray(start_q, dtype=float))
        except IKError as e:
            i = getattr(e, "index", 0)
            where, p = self._edge(s, i, start_q) if i > 0 else (float(s[i]), state.pos[i])
            segment, fraction = self.path.where(where)
            raise CartesianUnreachable(
                f"the path leaves the arm's reach {fraction:.0%} of the way {self.between(segment)}, "
                f"at [{p[0]:.6g}, {p[1]:.6g}, {p[2]:.6g}] m in the arm's base frame", self.span,
                hint="both ends are reachable but not every point between them: move in joint space "
                     "(leave out 'linearly'), or add a via point that goes around") from None

    def _edge(self, s: np.ndarray, i: int, start_q: np.ndarray) -> tuple[float, np.ndarray]:
        """Where the path leaves the arm's reach between s[i - 1] (reached) and s[i] (not), by
        bisection to a micrometre of path: (its s, the position there in the base frame)."""
        inside, outside = float(s[i - 1]), float(s[i])
        q = self.solve(s[:i], start_q)[-1]
        while outside - inside > 1e-6:
            middle = 0.5 * (inside + outside)
            state = self.local(np.array([middle]))
            try:
                q = self.ik.solve(state.rot[0], state.pos[0], q)
                inside = middle
            except IKError:
                outside = middle
        return outside, self.local(np.array([outside])).pos[0]

    def _least_norm(self, s: np.ndarray, state: PathState, start: np.ndarray) -> np.ndarray:
        """A redundant arm along the path: on the grid, each point from the one before by
        Newton steps with the least-norm correction (resolved motion rate control along s, so
        that q' = J^+ x' is the path's own derivative); elsewhere, from the grid's cubic Hermite
        interpolation (q and q' at its points) by least-norm Newton steps, which stay within
        rounding of the grid's path whatever the spacing."""
        if self._known is None:
            return self.ik.follow(state.rot, state.pos, start)
        gs, gq, gdq = self._known
        k = _clip(np.searchsorted(gs, s, side="right") - 1, 0, len(gs) - 2)
        h = gs[k + 1] - gs[k]
        u = ((s - gs[k]) / h)[:, None]
        h = h[:, None]
        guess = ((2 * u**3 - 3 * u**2 + 1) * gq[k] + (u**3 - 2 * u**2 + u) * h * gdq[k]
                 + (-2 * u**3 + 3 * u**2) * gq[k + 1] + (u**3 - u**2) * h * gdq[k + 1])
        return self.ik.refine(state.rot, state.pos, guess)

    def derivatives(self, s: np.ndarray, q: np.ndarray,
                    state: PathState | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(q', q'', the Jacobians' rows in use) at s, given q there (and the local state, if
        known)."""
        state = self.local(s) if state is None else state
        rows = self.rows
        frames = self.kin.joint_frames(q)  # shared by the Jacobians and the drifts
        jac = self.kin.jacobians(q, frames)[:, rows]
        solve = rate_solver(jac)
        dq = solve(state.twist[:, rows])
        ddq = solve(state.twist_rate[:, rows] - self.kin.drifts(q, dq, frames)[:, rows])
        return dq, ddq, jac

    def on_grid(self, start_q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(s, q, q', q'') on a grid fine enough that no joint moves more than MAX_STEP between
        neighbouring points (halving the intervals where one does)."""
        s = grid(self.path)
        q = self.solve(s, start_q)
        for _ in range(REFINE_ROUNDS):
            steps = np.max(np.abs(np.diff(q, axis=0)), axis=1)
            coarse = steps > MAX_STEP
            if not coarse.any() or len(s) + coarse.sum() > MAX_GRID:
                break
            s = np.sort(np.concatenate([s, 0.5 * (s[:-1] + s[1:])[coarse]]))
            q = self.solve(s, start_q)
        self._branches(s, q)
        dq, ddq, jac = self.derivatives(s, q)
        for _ in range(REFINE_ROUNDS if self.redundant else 0):
            # A redundant arm's path is the least-norm one only as finely as the grid follows it:
            # where its steps are not what q' = J^+ x' makes them, the grid is halved there.
            expected = 0.5 * (dq[:-1] + dq[1:]) * np.diff(s)[:, None]
            mismatch = np.max(np.abs(np.diff(q, axis=0) - expected), axis=1)
            coarse = mismatch > LEAST_NORM_STEP
            if not coarse.any() or len(s) + coarse.sum() > MAX_GRID:
                break
            s = np.sort(np.concatenate([s, 0.5 * (s[:-1] + s[1:])[coarse]]))
            q = self.solve(s, start_q)
            dq, ddq, jac = self.derivatives(s, q)
        if self.redundant:
            self._known = (s, q, dq)
        self.grid_derivatives = (s, dq, jac)
        return s, q, dq, ddq

    def at(self, s: np.ndarray, start_q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(q, q', q'') at the increasing values s."""
        state = self.local(s)
        q = self.solve(s, start_q, state)
        return (q, *self.derivatives(s, q, state)[:2])

    def _branches(self, s: np.ndarray, q: np.ndarray) -> None:
        jump = find_branch_switch(self, s, q)
        if jump is not None:
            i, blocked = jump
            segment, fraction = self.path.where(float(s[i]))
            message = (f"the start and the goal are reachable only in different solution branches: the arm would "
                       f"have to jump from one to another {fraction:.0%} of the way {self.between(segment)}")
            hint = "move in joint space (leave out 'linearly'), or start in a configuration that can reach the goal"
            if blocked is not None:
                # Craig's problem 3 as seeds/003 slide 7.42 poses it: joint limits restrict the branches.
                j, bound = blocked
                model = self.kin.model
                lower = bound == model.qmin[j]
                message += (f", where joint {j + 1} reaches its {'lower' if lower else 'upper'} limit of "
                            f"{_amount(bound, model.unit_of(j))}")
                low, high = model.qmin[j], model.qmax[j]
                if model.unit_of(j) == "rad":
                    low, high, unit = np.degrees(low), np.degrees(high), "deg"
                else:
                    unit = model.unit_of(j)
                hint = (f"on the branch the arm is on, joint {j + 1} would leave its limits [{low:.6g}, {high:.6g}] "
                        f"{unit}: {hint}, or widen the limits (qmin, qmax in the arm's declaration) if the arm allows it")
            raise BranchSwitch(message, self.span, hint=hint)


def _amount(value: float, unit: str) -> str:
    degrees = f" ({np.degrees(value):.6g} deg)" if unit == "rad" else ""
    return f"{value:.6g} {unit}{degrees}"


def find_branch_switch(joints: JointPath, s: np.ndarray, q: np.ndarray,
                       threshold: float = 0.5) -> tuple[int, tuple[int, float] | None] | None:
    """Where the IK solution first jumps to another branch: (the index of the grid point after
    which it does, the joint limit that forces it or None). A jump is a joint step of more than
    ``threshold`` rad that does not shrink when the step is bisected (30 times); a fast but
    continuous change shrinks. The branch the arm was on ends where it cannot go on: at the edge
    of its reach, or where a joint reaches a limit and would go on past it, (joint, bound)."""
    steps = np.max(np.abs(np.diff(q, axis=0)), axis=1)
    for i in np.flatnonzero(steps > threshold):
        s_a, s_b, q_a, q_b = float(s[i]), float(s[i + 1]), q[i], q[i + 1]
        for _ in range(30):
            s_mid = 0.5 * (s_a + s_b)
            state = joints.local(np.array([s_mid]))
            try:
                q_mid = joints.ik.solve(state.rot[0], state.pos[0], q_a)
            except IKError:
                return int(i), None
            if np.max(np.abs(q_mid - q_a)) > np.max(np.abs(q_b - q_mid)):
                s_b, q_b = s_mid, q_mid
            else:
                s_a, q_a = s_mid, q_mid
        if np.max(np.abs(q_b - q_a)) > 0.1:
            return int(i), _blocking_limit(joints, s_a, q_a)
    return None


def _blocking_limit(joints: JointPath, s: float, q: np.ndarray) -> tuple[int, float] | None:
    """(joint, bound) if the last configuration before a jump, q at s, has a joint at one of its
    limits (to 1e-7 rad or m) that the path drives past it (q' points outward); else None."""
    model = joints.kin.model
    try:
        rate = joints.derivatives(np.array([s]), q[None])[0][0]
    except np.linalg.LinAlgError:
        return None
    for j in range(model.dof):
        if abs(q[j] - model.qmin[j]) <= LIMIT_REACHED and rate[j] < 0:
            return j, float(model.qmin[j])
        if abs(q[j] - model.qmax[j]) <= LIMIT_REACHED and rate[j] > 0:
            return j, float(model.qmax[j])
    return None


LIMIT_REACHED = 1e-7  # [rad or m]: a joint this near a limit before a branch jump is at it


def rate_solver(jacobians: np.ndarray):
    """A function solving J qd = v at every row for any v (N x rows): by batched solves where J
    is square, by J^T (J J^T)^-1 (the least-norm solution, formed once) where it has more
    columns than rows and full rank, by least squares row by row otherwise."""
    n, rows, dof = jacobians.shape
    if rows == dof:  # (two batched solves cost less than one batched inversion)
        return lambda v: joint_rates(jacobians, v)
    try:
        if rows < dof:
            inverse = np.matmul(jacobians.transpose(0, 2, 1),
                                np.linalg.inv(np.matmul(jacobians, jacobians.transpose(0, 2, 1))))
        else:
            raise np.linalg.LinAlgError
        if np.all(np.isfinite(inverse)):
            return lambda v: np.einsum("nij,nj->ni", inverse, v)
    except np.linalg.LinAlgError:
        pass
    return lambda v: joint_rates(jacobians, v)


def joint_rates(jacobians: np.ndarray, twists: np.ndarray) -> np.ndarray:
    """qd with J qd = twist at every row (N x rows x dof, N x rows): solved all at once where J
    is square and regular, least squares (the smallest qd) where it is not."""
    n, rows, dof = jacobians.shape
    if rows == dof:
        try:
            return np.linalg.solve(jacobians, twists[:, :, None])[:, :, 0]
        except np.linalg.LinAlgError:
            pass  # a point exactly at a singularity: least squares for all
    return np.array([np.linalg.lstsq(j, v, rcond=None)[0] for j, v in zip(jacobians, twists)]).reshape(n, dof)


def rmrc(kin, times, rots, positions, start_q, home, rows, gain: float = 5.0, damping: float = 1e-4) -> np.ndarray:
    """Resolved motion rate control (seeds/004): dq = J^+ dx + (I - J^+ J) k dt (q_home - q), dx
    the pose error to the next sample's target (so errors do not accumulate), k [1/s] the rate at
    which the null-space term pulls a redundant arm back to its home posture."""
    q = np.empty((len(positions), len(start_q)))
    current = np.asarray(start_q, dtype=float).copy()
    q[0] = current
    n = len(current)
    for i in range(1, len(positions)):
        r, p = kin.tool_pose(current)
        dx = np.concatenate([positions[i] - p, np.array(pin.log3(rots[i] @ r.T))])[rows]
        jac = kin.jacobian(current)[rows]
        pinv = jac.T @ np.linalg.inv(jac @ jac.T + damping * np.eye(len(dx)))
        step = pinv @ dx
        if home is not None:
            step += (np.eye(n) - pinv @ jac) @ (gain * (times[i] - times[i - 1]) * (home - current))
        current = current + step
        q[i] = current
    return q
