"""The move statement: its path points, its with and where clauses, and the clauses that go together."""

from __future__ import annotations

import enum
from dataclasses import dataclass, replace

from ...errors import ClauseError, Span
from ...planning.choices import CARTESIAN_PROFILES, Profile, Solver
from ...values.dimension import DIMENSIONLESS, LENGTH, TIME
from .. import ast
from ..arms import ModelInfo
from ..types import Kind
from .scope import Context, Scope, Variable
from .words import suggest


class With(enum.Enum):
    """The ``with`` clauses of a move (docs/motion.md)."""

    DURATION = "duration"
    SPEED_FACTOR = "speed_factor"
    VELOCITY = "velocity"
    ACCELERATION = "acceleration"
    SPEED = "speed"
    PROFILE = "profile"
    SYNCHRONIZED = "synchronized"
    SOLVER = "solver"
    DEPARTURE = "departure"
    APPROACH = "approach"
    BLEND = "blend"


class Where(enum.Enum):
    """The ``where`` items of a via point."""

    DURATION = "duration"
    VELOCITY = "velocity"


_EQ, _LE, _GE = ast.Relation.EQ, ast.Relation.LE, ast.Relation.GE
#: The relations each clause takes.
RELATIONS: dict[With | Where, tuple[ast.Relation, ...]] = {
    With.DURATION: (_EQ, _LE, _GE), With.SPEED_FACTOR: (_EQ,), With.VELOCITY: (_EQ, _LE),
    With.ACCELERATION: (_EQ, _LE), With.SPEED: (_EQ, _LE), With.PROFILE: (_EQ,), With.SYNCHRONIZED: (_EQ,),
    With.SOLVER: (_EQ,), With.DEPARTURE: (_EQ,), With.APPROACH: (_EQ,), With.BLEND: (_EQ,),
    Where.DURATION: (_EQ,), Where.VELOCITY: (_EQ,),
}
#: What ``with profile`` and ``with solver`` name.
CHOICES: dict[With, type[Profile] | type[Solver]] = {With.PROFILE: Profile, With.SOLVER: Solver}


def _or(words: list[str]) -> str:
    """``a, b or c``."""
    return ", ".join(words[:-1]) + " or " + words[-1] if len(words) > 1 else "".join(words)


@dataclass(frozen=True)
class Mover:
    """What a move moves: an arm (``info``, its model, is None for a procedure's arm parameter,
    whose model is known when the program runs) or a part affixed to an arm (``part``)."""

    info: ModelInfo | None
    part: bool = False


class MoveClauses:
    """``move``: the mover, its path points, and its clauses, each alone and together."""

    def _move(self, s: ast.Move, scope: Scope, ctx: Context) -> ast.Stmt:
        var = self._lookup(s.mover, scope)
        if isinstance(var, Variable) and var.kind is Kind.FRAME and not var.constant:
            # `move PART to F`: the arm the part is affixed to moves so that the part arrives at F;
            # which arm that is is known when it runs. `here` is then the part's frame.
            arm = Mover(None, part=True)
        else:
            arm = Mover(self._arm(s.mover, scope).arm)
        inner = Context(ctx.procedure, ctx.in_monitor, moving=arm)
        target = self._path_point(s.target, scope, inner, arm, "the target")
        vias = []
        for i, via in enumerate(s.via):
            point = self._path_point(via.point, scope, inner, arm, f"via point {i + 1}")
            items, seen = [], set()
            for item in via.where:
                where = self._clause_relation(item.name, item.relation, Where, "where", item.span)
                if where in seen:
                    raise ClauseError(f"via point {i + 1} has two 'where {where.value}'", item.span)
                seen.add(where)
                items.append(replace(item, value=self._where_value(where, item.value, scope, inner, arm)))
            vias.append(replace(via, point=point, where=tuple(items)))
        clauses, seen_clauses, flags = [], {}, set()
        for clause in s.clauses:
            match clause:
                case ast.WithClause(name, relation, value):
                    kind = self._clause_relation(name, relation, With, "with", clause.span)
                    if kind in seen_clauses:
                        raise ClauseError(f"'with {name.name}' is given twice in this move", clause.span)
                    seen_clauses[kind] = clause
                    clauses.append(replace(clause, value=self._with_value(kind, value, scope, inner, arm)))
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

    def _clause_relation(self, name: ast.Ident, relation: ast.Relation, clauses: type[With] | type[Where],
                         word: str, span: Span | None) -> With | Where:
        """The clause ``name`` names, if it takes ``relation``."""
        names = [c.value for c in clauses]
        if name.name not in names:
            raise ClauseError(f"there is no '{word} {name.name}' clause", name.span,
                              hint=suggest(name.name, names, f"the {word} clauses are " + ", ".join(names)))
        clause = clauses(name.name)
        if relation not in RELATIONS[clause]:
            allowed = " or ".join(f"'{r.value}'" for r in RELATIONS[clause])
            raise ClauseError(f"'{word} {name.name}' takes {allowed}, not '{relation.value}'", span)
        return clause

    def _path_point(self, e: ast.Expr, scope: Scope, ctx: Context, arm: Mover, what: str) -> ast.Expr:
        if isinstance(e, ast.Construct) and e.type is ast.TypeName.JOINTS and not arm.part:
            return self._per_joint(e, scope, ctx, arm.info, 0, what, joints_only=True)
        value, st = self._expr(e, scope, ctx)
        kinds = (Kind.FRAME, Kind.VECTOR) if arm.part else (Kind.FRAME, Kind.VECTOR, Kind.JOINTS)
        self._expect_kind(value, st, kinds, what,
                          hint="a frame (a tool pose), a vector (a position) or joints(...)")
        if st.kind is Kind.VECTOR:
            value = self._agree(value, st, LENGTH, f"{what}, a position,")
        if st.kind is Kind.JOINTS:
            value = self._joints_value(value, st, arm.info, 0, what)
        return value

    def _where_value(self, where: Where, e: ast.Expr, scope: Scope, ctx: Context, arm: Mover) -> ast.Expr:
        if where is Where.DURATION:
            value, st = self._expr(e, scope, ctx)
            return self._require(value, st, Kind.SCALAR, TIME, "where duration")
        if isinstance(e, ast.Construct) and e.type is ast.TypeName.JOINTS:
            if arm.part:
                raise ClauseError("joint rates belong to an arm: move the arm rather than the part", e.span)
            return self._per_joint(e, scope, ctx, arm.info, 1, "where velocity", joints_only=True)
        value, st = self._expr(e, scope, ctx)
        self._expect_kind(value, st, (Kind.VECTOR, Kind.JOINTS), "where velocity",
                          hint="a Cartesian velocity, e.g. vector(0, 0.1, 0)*m/seconds, or joints(...) of rates")
        if st.kind is Kind.VECTOR:
            value = self._agree(value, st, LENGTH / TIME, "where velocity")
        if st.kind is Kind.JOINTS and not arm.part:
            value = self._joints_value(value, st, arm.info, 1, "where velocity")
        return value

    def _with_value(self, clause: With, e: ast.Expr, scope: Scope, ctx: Context, arm: Mover) -> ast.Expr:
        name = clause.value
        if arm.part and clause in (With.VELOCITY, With.ACCELERATION):
            raise ClauseError(f"'with {name}' bounds an arm's joints: move the arm rather than the part",
                              e.span)
        match clause:
            case With.PROFILE | With.SOLVER:
                allowed = [c.value for c in CHOICES[clause]]
                if not isinstance(e, ast.Name) or e.name not in allowed:
                    raise ClauseError(f"'with {name}' takes one of " + ", ".join(allowed), e.span,
                                      hint=suggest(e.name, allowed, "") if isinstance(e, ast.Name) else None)
                return e
            case With.VELOCITY:
                return self._per_joint(e, scope, ctx, arm.info, 1, "with velocity")
            case With.ACCELERATION:
                return self._per_joint(e, scope, ctx, arm.info, 2, "with acceleration")
        value, st = self._expr(e, scope, ctx)
        match clause:
            case With.DURATION:
                return self._require(value, st, Kind.SCALAR, TIME, "with duration")
            case With.SPEED_FACTOR:
                self._expect_kind(value, st, (Kind.SCALAR,), "with speed_factor")
                return self._agree(value, st, DIMENSIONLESS, "with speed_factor")
            case With.SYNCHRONIZED:
                self._expect_kind(value, st, (Kind.BOOLEAN,), "with synchronized")
                return value
            case With.SPEED:
                return self._require(value, st, Kind.SCALAR, LENGTH / TIME, "with speed")
            case With.BLEND:
                return self._require(value, st, Kind.SCALAR, LENGTH, "with blend")
            case With.DEPARTURE | With.APPROACH:
                self._expect_kind(value, st, (Kind.VECTOR, Kind.TRANS), f"with {name}",
                                  hint="a displacement vector, e.g. 5*cm*zhat, or a trans")
                if st.kind is Kind.VECTOR:
                    value = self._agree(value, st, LENGTH, f"with {name}")
                return value
        raise AssertionError(clause)

    def _move_consistency(self, s: ast.Move, clauses: dict[With, ast.WithClause], flags: set,
                          vias: list[ast.ViaPoint]) -> None:
        profile = clauses.get(With.PROFILE)
        law = Profile(profile.value.name) if profile is not None else None
        if law in (Profile.POLY434, Profile.POLY353):
            missing = [c.value for c in (With.DEPARTURE, With.APPROACH) if c not in clauses]
            if missing:
                raise ClauseError(f"a {law.value} motion needs a lift-off and a set-down point: add "
                                  + " and ".join(f"'with {c} = ...'" for c in missing), profile.span)
            if vias:
                raise ClauseError(f"a {law.value} motion goes through its lift-off and set-down points "
                                  "only; it takes no via points", vias[0].span)
        where_velocity = any(i.name.name == Where.VELOCITY.value for v in vias for i in v.where)
        if law is Profile.TRAPEZOID and where_velocity:
            raise ClauseError("a trapezoid motion stops at every via point, so 'where velocity' "
                              "cannot apply", profile.span, hint="use cubic, quintic or spline")
        if ast.Flag.DIRECTLY in flags and (With.DEPARTURE in clauses or With.APPROACH in clauses):
            raise ClauseError("'directly' means no departure or approach point, but this move "
                              "gives one", s.span)
        cartesian = flags & {ast.Flag.LINEARLY, ast.Flag.CIRCULARLY}
        if len(cartesian) == 2:
            raise ClauseError("a move is either 'linearly' or 'circularly', not both", s.span)
        if ast.Flag.CIRCULARLY in flags and len(vias) != 1:
            raise ClauseError("a circular move goes from the start through one via point to the target: "
                              f"give exactly one via point (this move has {len(vias)})", s.span)
        if cartesian and law is not None and law not in CARTESIAN_PROFILES:
            raise ClauseError(f"a Cartesian motion times its path with {_or([p.value for p in CARTESIAN_PROFILES])}, "
                              f"not {law.value}", profile.span)
        if cartesian and where_velocity:
            raise ClauseError("'where velocity' applies to joint-space motion", s.span)
        for only_cartesian in (With.SPEED, With.SOLVER, With.BLEND):
            if only_cartesian in clauses and not cartesian:
                raise ClauseError(f"'with {only_cartesian.value}' applies to Cartesian motion",
                                  clauses[only_cartesian].span, hint="add 'linearly'")
        speed = clauses.get(With.SPEED)
        if speed is not None and speed.relation is ast.Relation.EQ and With.DURATION in clauses:
            # The tool cruising at v gives the motion its time: a duration cannot fix it too.
            raise ClauseError("'with speed =' and 'with duration' both decide how long this motion takes: "
                              "give one of them", speed.span,
                              hint="to keep the tool's speed under a bound and fix the duration, write "
                                   "`with speed <= ...`")
        if With.SYNCHRONIZED in clauses and law is not Profile.TRAPEZOID:
            raise ClauseError("'with synchronized' applies to trapezoid motions", clauses[With.SYNCHRONIZED].span,
                              hint="add `with profile = trapezoid`")
