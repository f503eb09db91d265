"""The move statement: its path points, its with and where clauses, and the clauses that go together."""

from __future__ import annotations

from dataclasses import replace

from ...errors import ClauseError, Span
from ...values.dimension import DIMENSIONLESS, LENGTH, TIME
from .. import ast
from ..types import Kind
from .scope import Context, Scope, Variable
from .words import suggest


#: Clauses of a move: name -> the relations it takes.
WITH_CLAUSES = {
    "duration": ("=", "<=", ">="), "speed_factor": ("=",), "velocity": ("=", "<="),
    "acceleration": ("=", "<="), "speed": ("=", "<="), "profile": ("=",), "synchronized": ("=",),
    "solver": ("=",), "departure": ("=",), "approach": ("=",), "blend": ("=",),
}
WHERE_ITEMS = {"duration": ("=",), "velocity": ("=",)}
PROFILES = ("spline", "cubic", "quintic", "lspb", "lspb_exact", "trapezoid", "poly434", "poly353", "time_optimal")
SOLVERS = ("ik", "rmrc")


class MoveClauses:
    """``move``: the mover, its path points, and its clauses, each alone and together."""

    def _move(self, s: ast.Move, scope: Scope, ctx: Context) -> ast.Stmt:
        var = self._lookup(s.mover, scope)
        if isinstance(var, Variable) and var.kind is Kind.FRAME and not var.constant:
            # `move PART to F`: the arm the part is affixed to moves so that the part arrives at F;
            # which arm that is is known when it runs. `here` is then the part's frame.
            arm = Variable(Kind.ARM, None, arm=None)
        else:
            arm = self._arm(s.mover, scope)
        inner = Context(ctx.procedure, ctx.in_monitor, moving=arm)
        target = self._path_point(s.target, scope, inner, arm, "the target")
        vias = []
        for i, via in enumerate(s.via):
            point = self._path_point(via.point, scope, inner, arm, f"via point {i + 1}")
            items, seen = [], set()
            for item in via.where:
                name = item.name.name
                self._clause_relation(item.name, item.relation, WHERE_ITEMS, "where", item.span)
                if name in seen:
                    raise ClauseError(f"via point {i + 1} has two 'where {name}'", item.span)
                seen.add(name)
                items.append(replace(item, value=self._where_value(name, item.value, scope, inner, arm)))
            vias.append(replace(via, point=point, where=tuple(items)))
        clauses, seen_clauses, flags = [], {}, set()
        for clause in s.clauses:
            match clause:
                case ast.WithClause(name, relation, value):
                    self._clause_relation(name, relation, WITH_CLAUSES, "with", clause.span)
                    if name.name in seen_clauses:
                        raise ClauseError(f"'with {name.name}' is given twice in this move", clause.span)
                    seen_clauses[name.name] = clause
                    clauses.append(replace(clause, value=self._with_value(name.name, value, scope, inner, arm)))
                case ast.FlagClause(flag):
                    if flag in flags:
                        raise ClauseError(f"'{flag.value}' is given twice", clause.span)
                    flags.add(flag)
                    clauses.append(clause)
                case ast.Monitor(condition, action):
                    condition = self._condition(condition, scope, inner, "on")
                    action = self._stmt(action, Scope(scope), Context(ctx.procedure, True, moving=arm))
                    clauses.append(replace(clause, condition=condition, action=action))
        self._move_consistency(s, seen_clauses, flags, vias)
        return replace(s, target=target, via=tuple(vias), clauses=tuple(clauses))

    def _clause_relation(self, name: ast.Ident, relation: ast.Relation, table: dict, word: str,
                         span: Span | None) -> None:
        if name.name not in table:
            raise ClauseError(f"there is no '{word} {name.name}' clause", name.span,
                              hint=suggest(name.name, table, f"the {word} clauses are " + ", ".join(table)))
        if relation.value not in table[name.name]:
            allowed = " or ".join(f"'{r}'" for r in table[name.name])
            raise ClauseError(f"'{word} {name.name}' takes {allowed}, not '{relation.value}'", span)

    def _path_point(self, e: ast.Expr, scope: Scope, ctx: Context, arm: Variable, what: str) -> ast.Expr:
        if isinstance(e, ast.Construct) and e.type is ast.TypeName.JOINTS and arm.arm is not None:
            return self._per_joint(e, scope, ctx, arm.arm.joint_dims, what, joints_only=True)
        value, st = self._expr(e, scope, ctx)
        kinds = (Kind.FRAME, Kind.VECTOR, Kind.JOINTS) if arm.arm is not None else (Kind.FRAME, Kind.VECTOR)
        self._expect_kind(value, st, kinds, what,
                          hint="a frame (a tool pose), a vector (a position) or joints(...)")
        if st.kind is Kind.VECTOR:
            value = self._agree(value, st, LENGTH, f"{what}, a position,")
        return value

    def _where_value(self, name: str, e: ast.Expr, scope: Scope, ctx: Context, arm: Variable) -> ast.Expr:
        if name == "duration":
            value, st = self._expr(e, scope, ctx)
            return self._require(value, st, Kind.SCALAR, TIME, "where duration")
        if isinstance(e, ast.Construct) and e.type is ast.TypeName.JOINTS:
            if arm.arm is None:
                raise ClauseError("joint rates belong to an arm: move the arm rather than the part", e.span)
            return self._per_joint(e, scope, ctx, tuple(d / TIME for d in arm.arm.joint_dims),
                                   "where velocity", joints_only=True)
        value, st = self._expr(e, scope, ctx)
        self._expect_kind(value, st, (Kind.VECTOR, Kind.JOINTS), "where velocity",
                          hint="a Cartesian velocity, e.g. vector(0, 0.1, 0)*m/seconds, or joints(...) of rates")
        if st.kind is Kind.VECTOR:
            value = self._agree(value, st, LENGTH / TIME, "where velocity")
        return value

    def _with_value(self, name: str, e: ast.Expr, scope: Scope, ctx: Context, arm: Variable) -> ast.Expr:
        if arm.arm is None and name in ("velocity", "acceleration"):
            raise ClauseError(f"'with {name}' bounds an arm's joints: move the arm rather than the part",
                              e.span)
        dims = arm.arm.joint_dims if arm.arm is not None else ()
        if name in ("profile", "solver"):
            allowed = PROFILES if name == "profile" else SOLVERS
            if not isinstance(e, ast.Name) or e.name not in allowed:
                raise ClauseError(f"'with {name}' takes one of " + ", ".join(allowed), e.span,
                                  hint=suggest(e.name, allowed, "") if isinstance(e, ast.Name) else None)
            return e
        if name == "velocity":
            return self._per_joint(e, scope, ctx, tuple(d / TIME for d in dims), "with velocity")
        if name == "acceleration":
            return self._per_joint(e, scope, ctx, tuple(d / TIME**2 for d in dims), "with acceleration")
        value, st = self._expr(e, scope, ctx)
        match name:
            case "duration":
                return self._require(value, st, Kind.SCALAR, TIME, "with duration")
            case "speed_factor":
                self._expect_kind(value, st, (Kind.SCALAR,), "with speed_factor")
                return self._agree(value, st, DIMENSIONLESS, "with speed_factor")
            case "synchronized":
                self._expect_kind(value, st, (Kind.BOOLEAN,), "with synchronized")
                return value
            case "speed":
                return self._require(value, st, Kind.SCALAR, LENGTH / TIME, "with speed")
            case "blend":
                return self._require(value, st, Kind.SCALAR, LENGTH, "with blend")
            case "departure" | "approach":
                self._expect_kind(value, st, (Kind.VECTOR, Kind.TRANS), f"with {name}",
                                  hint="a displacement vector, e.g. 5*cm*zhat, or a trans")
                if st.kind is Kind.VECTOR:
                    value = self._agree(value, st, LENGTH, f"with {name}")
                return value
        raise AssertionError(name)

    def _move_consistency(self, s: ast.Move, clauses: dict[str, ast.WithClause], flags: set,
                          vias: list[ast.ViaPoint]) -> None:
        profile = clauses.get("profile")
        name = profile.value.name if profile is not None else None
        if name in ("poly434", "poly353"):
            missing = [c for c in ("departure", "approach") if c not in clauses]
            if missing:
                raise ClauseError(f"a {name} motion needs a lift-off and a set-down point: add "
                                  + " and ".join(f"'with {c} = ...'" for c in missing), profile.span)
            if vias:
                raise ClauseError(f"a {name} motion goes through its lift-off and set-down points "
                                  "only; it takes no via points", vias[0].span)
        if name == "trapezoid" and any(i.name.name == "velocity" for v in vias for i in v.where):
            raise ClauseError("a trapezoid motion stops at every via point, so 'where velocity' "
                              "cannot apply", profile.span, hint="use cubic, quintic or spline")
        if ast.Flag.DIRECTLY in flags and ("departure" in clauses or "approach" in clauses):
            raise ClauseError("'directly' means no departure or approach point, but this move "
                              "gives one", s.span)
        cartesian = flags & {ast.Flag.LINEARLY, ast.Flag.CIRCULARLY}
        if len(cartesian) == 2:
            raise ClauseError("a move is either 'linearly' or 'circularly', not both", s.span)
        if ast.Flag.CIRCULARLY in flags and len(vias) != 1:
            raise ClauseError("a circular move goes from the start through one via point to the target: "
                              f"give exactly one via point (this move has {len(vias)})", s.span)
        if cartesian and name not in (None, "cubic", "quintic", "lspb", "lspb_exact", "time_optimal"):
            raise ClauseError(f"a Cartesian motion times its path with cubic, quintic, lspb, lspb_exact or "
                              f"time_optimal, "
                              f"not {name}", profile.span)
        if cartesian and any(i.name.name == "velocity" for v in vias for i in v.where):
            raise ClauseError("'where velocity' applies to joint-space motion", s.span)
        for only_cartesian in ("speed", "solver", "blend"):
            if only_cartesian in clauses and not cartesian:
                raise ClauseError(f"'with {only_cartesian}' applies to Cartesian motion", clauses[only_cartesian].span,
                                  hint="add 'linearly'")
        if "synchronized" in clauses and name != "trapezoid":
            raise ClauseError("'with synchronized' applies to trapezoid motions", clauses["synchronized"].span,
                              hint="add `with profile = trapezoid`")
