"""Static checks: ``Checker().check(parse(src))`` on names, scopes, kinds, dimensions, clauses,
``units`` coercions, error spans and the REPL's persistent global scope."""

from __future__ import annotations

import dataclasses
import math
import re

import pytest

from almove.errors import (ClauseError, DimensionError, NameResolutionError, StaticError,
                           TypeMismatchError, UnsupportedError)
from almove.lang import ast
from almove.lang.checker import Checker
from almove.lang.parser import parse
from almove.values.dimension import ANGLE, LENGTH, TIME

CM = 0.01
DEG = math.pi / 180


# --- helpers -----------------------------------------------------------------------------------


def check(src: str, checker: Checker | None = None) -> ast.Program:
    return (checker or Checker()).check(parse(src))


def error(src: str, cls: type[StaticError], checker: Checker | None = None) -> StaticError:
    with pytest.raises(cls) as info:
        check(src, checker)
    assert type(info.value) is cls
    return info.value


def nodes(tree, cls):
    """Every node of type ``cls`` in ``tree``, in field order (depth first)."""
    found = []

    def walk(x):
        if isinstance(x, cls):
            found.append(x)
        if dataclasses.is_dataclass(x) and not isinstance(x, type):
            for f in dataclasses.fields(x):
                if f.name != "span":
                    walk(getattr(x, f.name))
        elif isinstance(x, (tuple, list)):
            for item in x:
                walk(item)

    walk(tree)
    return found


def coerces(tree) -> list[ast.Coerce]:
    return nodes(tree, ast.Coerce)


def at(src: str, text: str, occurrence: int = 1) -> tuple[int, int, int, int]:
    """(line, column, end_line, end_column) of the ``occurrence``-th ``text`` in ``src`` (as a
    whole word where it begins or ends with a letter); 1-based columns, the end column one past
    the last character."""
    pattern = re.escape(text)
    if re.match(r"\w", text[0]):
        pattern = r"\b" + pattern
    if re.match(r"\w", text[-1]):
        pattern = pattern + r"\b"
    matches = list(re.finditer(pattern, src))
    start = matches[occurrence - 1].start()
    end = start + len(text)
    line = src.count("\n", 0, start) + 1
    column = start - (src.rfind("\n", 0, start) + 1) + 1
    end_line = src.count("\n", 0, end) + 1
    end_column = end - (src.rfind("\n", 0, end) + 1) + 1
    return line, column, end_line, end_column


def span_of(e: StaticError) -> tuple[int, int, int, int]:
    assert e.span is not None
    return e.span.line, e.span.column, e.span.end_line, e.span.end_column


def assert_span(e: StaticError, src: str, text: str, occurrence: int = 1) -> None:
    assert span_of(e) == at(src, text, occurrence)
    assert src[e.span.start:e.span.end] == text


# --- programs that pass ------------------------------------------------------------------------


@pytest.mark.parametrize("src", [
    "",
    "scalar s; s <- 2*cm; print(s + 3*mm);",
    "distance scalar d; time scalar t; velocity scalar v; d <- 2*cm; t <- 0.5*seconds; v <- d/t;",
    "acceleration scalar a; a <- 2*cm/seconds^2;",
    "angular_velocity scalar w; w <- 30*deg/seconds;",
    "force scalar f; torque scalar q; f <- 2*newtons; q <- f*3*cm; q <- 1*kg*m^2/seconds^2;",
    "force scalar f; f <- 3*kg*m/sec^2; f <- 2*lbs; f <- 1*oz;",
    "frame f; f <- frame(rot(zhat, 90*deg), vector(1, 2, 3)*cm); print(pos(f), orient(f), inv(f));",
    "frame f; trans t; f <- station; t <- trans(nilrot, nilvect); f <- f*t; f <- f*f; t <- t*t;",
    "frame f; f <- station + 2*cm*zhat - vector(1, 0, 0)*mm;",
    "vector v; v <- station * (2*cm*xhat); v <- (2*cm*xhat) wrt station; v <- cross(v, xhat);",
    "scalar c; c <- (xhat . yhat) + |xhat| / m * m - 1;",
    "print(sqrt(cm^2) + 1*cm, sqrt(4), atan2(1*cm, 2*cm) + 1*deg, asin(0.5), abs(-2*cm));",
    "print(min(1*cm, 2*mm, 3*inches), max(2, 3), cm^-2 * cm^2 + 1);",
    "rot r; r <- rot(xhat, pi*rad) * rot(yhat, 1*rad); print(axis(r), angle(r) + 0*deg);",
    "boolean b; b <- 1*cm < 2*mm and not (3 = 4) or xhat <> yhat;",
    "string s; s <- \"hello\"; print(s);",
    "joints q; q <- joints(30*deg, 2*cm, 1);",
    "event e; signal e; wait e;",
    "scalar i; for i <- 1 step 1 until 10 do print(i);",
    "for k <- 1*cm step 1*mm until 3*cm do print(k);",
    "scalar s; s <- 0; while s < 3 do s <- s + 1;",
    "scalar s; s <- 0; do s <- s + 1; until s >= 3;",
    "if 1*cm < 2*cm then print(1) else print(2);",
    "procedure p(frame f; distance scalar d); print(f, d); p(station, 2*cm);",
    "scalar procedure twice(scalar s); return(2*s); print(twice(2*cm) + 1*cm);",
    "distance scalar procedure half(distance scalar d); return(d/2); print(half(3*cm));",
    "begin \"outer\" scalar s; begin scalar s; s <- 1; end; end \"OUTER\"",
    "pause 2*seconds; pause 30*jiffies + 10*msec;",
    "abort(\"stop here\", 3*cm);",
    "scalar x; x <- 3;",  # programs may declare x, y, z
])
def test_good_programs_pass(src):
    program = check(src)
    assert isinstance(program, ast.Program)


def test_check_returns_the_same_tree_when_nothing_is_coerced():
    src = "scalar s; s <- 2*cm; print(s + 3*mm);"
    assert check(src) == parse(src)
    assert coerces(check(src)) == []


# --- names -------------------------------------------------------------------------------------


def test_unknown_name():
    src = "scalar s;\ns <- 2*cm + widht;"
    e = error(src, NameResolutionError)
    assert e.message == "unknown name 'widht'"
    assert_span(e, src, "widht")
    assert "scalar widht;" in e.hint


def test_unknown_name_did_you_mean():
    src = "scalar length;\nlength <- 2*cm;\nprint(lenght);"
    e = error(src, NameResolutionError)
    assert e.message == "unknown name 'lenght'"
    assert e.hint == "did you mean 'length'?"
    assert_span(e, src, "lenght")


def test_unknown_function_did_you_mean():
    e = error("print(sinn(30*deg));", NameResolutionError)
    assert e.message == "unknown name 'sinn'"
    assert e.hint == "did you mean 'sin'?"


def test_unknown_assignment_target():
    src = "scalar speed; sped <- 2;"
    e = error(src, NameResolutionError)
    assert "'sped'" in e.message
    assert e.hint == "did you mean 'speed'?"
    assert_span(e, src, "sped")


@pytest.mark.parametrize(("src", "hint"), [
    ("distanse scalar d;", "did you mean 'distance'?"),
    ("units cmm;", "did you mean 'mm'?"),
])
def test_misspelled_dimension_and_unit_words(src, hint):
    e = error(src, NameResolutionError)
    assert e.hint == hint


def test_redeclaration_in_the_same_block():
    src = "scalar a;\nframe b;\n  vector a;"
    e = error(src, NameResolutionError)
    assert e.message == "'a' is already declared in this block (line 1)"
    assert span_of(e) == (3, 10, 3, 11)


def test_redeclaration_in_one_declaration_and_of_parameters():
    assert error("scalar a, a;", NameResolutionError).span.column == 11
    e = error("procedure p(scalar s; frame s); print(1);", NameResolutionError)
    assert "'s' is already declared" in e.message
    e = error("procedure p; print(1); scalar p;", NameResolutionError)
    assert "'p' is already declared" in e.message


def test_inner_blocks_may_shadow():
    check("scalar a; a <- 1*cm; begin frame a; a <- station; end; a <- 2*cm;")
    check("procedure p(scalar s); begin frame s; s <- station; end;")


def test_a_name_declared_in_a_block_is_unknown_after_it():
    src = "begin scalar inner; inner <- 1; end;\nprint(inner);"
    e = error(src, NameResolutionError)
    assert_span(e, src, "inner", 3)


def test_constants_cannot_be_assigned():
    e = error("pi <- 3;", NameResolutionError)
    assert "predeclared constant" in e.message
    e = error("cm <- 3*mm;", NameResolutionError)
    assert "predeclared constant" in e.message


def test_variables_and_procedures_are_not_interchangeable():
    assert error("scalar s; s(1);", NameResolutionError).message == "'s' is a variable, not a procedure"
    assert isinstance(error("procedure p; print(1); p <- 1;", NameResolutionError), NameResolutionError)
    e = error("procedure p(scalar s); print(s); print(p);", TypeMismatchError)
    assert "procedure" in e.message
    # A function procedure without parameters may be called without parentheses.
    program = check("scalar procedure f; return(1*cm); print(f + 1*cm);")
    assert nodes(program, ast.Call)[0].name == ast.Ident("f")
    e = error("procedure p; print(1); print(p() + 1);", TypeMismatchError)
    assert "returns no value" in e.message
    e = error("scalar s; print(s(1));", TypeMismatchError)
    assert e.message == "'s' is a variable, not a function"


def test_builtin_functions_cannot_be_called_as_statements():
    e = error("sin(1*rad);", ClauseError)
    assert "its value must be used" in e.message


# --- dimensions: + - comparisons assignments ---------------------------------------------------


@pytest.mark.parametrize(("src", "text", "message"), [
    ("print(2*cm + 1*seconds);", "2*cm + 1*seconds", "cannot add a length (m) and a time (s)"),
    ("print(2*cm - 1*deg);", "2*cm - 1*deg", "cannot subtract a length (m) and an angle (rad)"),
    ("print(2*cm < 1*seconds);", "2*cm < 1*seconds", "cannot compare a length (m) and a time (s)"),
    ("print(2*cm = 1*kg);", "2*cm = 1*kg", "cannot compare a length (m) and a mass (kg)"),
    ("print(2*cm/seconds >= 1*deg/seconds);", "2*cm/seconds >= 1*deg/seconds",
     "cannot compare a velocity (m/s) and an angular velocity (rad/s)"),
    ("print(xhat*cm + yhat*seconds);", "xhat*cm + yhat*seconds",
     "cannot add a vector of length (m) and a vector of time (s)"),
    ("print(min(1*cm, 2*seconds));", "1*cm, 2*seconds",
     "cannot take the min of a length (m) and a time (s)"),
    ("print(atan2(1*cm, 1*seconds));", "1*cm, 1*seconds",
     "cannot take atan2 of a length (m) and a time (s)"),
])
def test_mixed_dimensions(src, text, message):
    e = error(src, DimensionError)
    assert e.message == message
    assert_span(e, src, text)
    assert e.hint == "both sides must have the same dimension"


@pytest.mark.parametrize(("src", "text", "message"), [
    ("distance scalar d; d <- 2*seconds;", "2*seconds", "'d' is a length (m), but this is a time (s)"),
    ("time scalar t; t <- seconds^2;", "seconds^2", "'t' is a time (s), but this is a quantity in s^2"),
    ("velocity scalar v; v <- 2*cm*seconds;", "2*cm*seconds",
     "'v' is a velocity (m/s), but this is a quantity in m*s"),
    ("force scalar f; f <- 2*kg;", "2*kg", "'f' is a force (N), but this is a mass (kg)"),
    ("dimensionless scalar k; k <- 2*cm;", "2*cm", "'k' is a dimensionless number, but this is a length (m)"),
    ("distance vector p; p <- xhat*seconds;", "xhat*seconds",
     "'p' is a vector of length (m), but this is a vector of time (s)"),
    ("frame f; f <- frame(nilrot, xhat*seconds);", "xhat*seconds",
     "the position of a frame is a vector of length (m), but this is a vector of time (s)"),
    ("rot r; r <- rot(zhat, 2*cm);", "2*cm", "the angle of rot is an angle (rad), but this is a length (m)"),
    ("pause 2*cm;", "2*cm", "pause is a time (s), but this is a length (m)"),
    ("print(sin(30*cm));", "30*cm", "the argument of sin is an angle (rad), but this is a length (m)"),
    ("print(asin(1*cm));", "1*cm", "the argument of asin is a dimensionless number, but this is a length (m)"),
    ("procedure p(time scalar t); print(t); p(1*cm);", "1*cm",
     "'t' of 'p' is a time (s), but this is a length (m)"),
])
def test_dimension_mismatch_against_a_required_dimension(src, text, message):
    e = error(src, DimensionError)
    assert e.message == message
    assert_span(e, src, text)


@pytest.mark.parametrize(("src", "text", "what", "unit"), [
    ("frame f; f <- frame(nilrot, vector(1, 2, 3));", "vector(1, 2, 3)",
     "the position of a frame needs a length (m)", "cm"),
    ("trans t; t <- trans(nilrot, xhat);", "xhat", "the position of a trans needs a length (m)", "cm"),
    ("rot r; r <- rot(zhat, 30);", "30", "the angle of rot needs an angle (rad)", "deg"),
    ("distance scalar d; d <- 5;", "5", "'d' needs a length (m)", "cm"),
    ("angle scalar a; a <- 5;", "5", "'a' needs an angle (rad)", "deg"),
    ("frame f; f <- station + xhat;", "xhat", "the vector added to a frame needs a length (m)", "cm"),
    ("vector v; v <- station * xhat;", "xhat", "a point transformed by a frame needs a length (m)", "cm"),
    ("procedure p(distance scalar d); print(d); p(3);", "3", "'d' of 'p' needs a length (m)", "cm"),
])
def test_bare_number_where_length_or_angle_is_needed(src, text, what, unit):
    e = error(src, DimensionError)
    assert e.message == f"{what}, but this is a bare number"
    assert_span(e, src, text)
    assert f"units {unit};" in e.hint
    assert "*cm" in e.hint or "*deg" in e.hint


@pytest.mark.parametrize(("src", "text", "message", "unit"), [
    ("print(2*cm + 1);", "1", "cannot add a length (m) and a bare number", "cm"),
    ("print(1 - 2*cm);", "1", "cannot subtract a bare number and a length (m)", "cm"),
    ("print(2*cm < 1);", "1", "cannot compare a length (m) and a bare number", "cm"),
    ("print(30 = 30*deg);", "30", "cannot compare a bare number and an angle (rad)", "deg"),
    ("print(vector(1, 2*cm, 3));", "1", "each component of this vector needs a length (m), but this is a bare number", "cm"),
])
def test_bare_number_next_to_a_length_or_angle(src, text, message, unit):
    e = error(src, DimensionError)
    assert e.message == message
    assert_span(e, src, text)
    assert f"units {unit};" in e.hint


@pytest.mark.parametrize("src", [
    "time scalar t; t <- 3;",
    "pause 3;",
    "velocity scalar v; v <- 3;",
    "print(1*seconds + 1);",
])
def test_bare_numbers_are_never_times_or_velocities(src):
    # `units` only covers lengths and angles: even with it these stay errors.
    error(src, DimensionError)
    error("units cm, deg; " + src, DimensionError)


def test_bare_time_hint_suggests_seconds():
    e = error("pause 3;", DimensionError)
    assert e.message == "pause needs a time (s), but this is a bare number"
    assert e.hint == "give it a unit, e.g. `2*seconds`"


# --- dimensions: exponents and square roots ----------------------------------------------------


@pytest.mark.parametrize(("src", "name", "kind", "dim"), [
    ("scalar s; s <- seconds^2;", "s", None, (0, 2, 0, 0)),
    ("scalar s; s <- cm^-2;", "s", None, (-2, 0, 0, 0)),
    ("scalar s; s <- cm^3.0;", "s", None, (3, 0, 0, 0)),
    ("scalar s; s <- cm^0;", "s", None, (0, 0, 0, 0)),
    ("scalar s; s <- 2^0.5;", "s", None, (0, 0, 0, 0)),
    ("scalar s; s <- sqrt(cm^2);", "s", None, (1, 0, 0, 0)),
    ("scalar s; s <- sqrt(9.81*m/seconds^2 * 2*cm);", "s", None, (1, -1, 0, 0)),
    ("scalar s; s <- sqrt(1/seconds^2);", "s", None, (0, -1, 0, 0)),
    ("scalar s; s <- sqrt(2);", "s", None, (0, 0, 0, 0)),
])
def test_exponents_and_square_roots_give_dimensions(src, name, kind, dim):
    checker = Checker()
    check(src, checker)
    var = checker.globals.symbols[name]
    assert (var.dim.length, var.dim.time, var.dim.angle, var.dim.mass) == dim


@pytest.mark.parametrize(("src", "text", "occurrence", "message"), [
    ("print(cm^2.5);", "2.5", 1, "a length (m) can only be raised to a constant whole number"),
    ("print(cm^(1+1));", "1+1", 1, "a length (m) can only be raised to a constant whole number"),
    ("scalar n; n <- 2; print(seconds^n);", "n", 3,
     "a time (s) can only be raised to a constant whole number"),
    ("print(cm^seconds);", "seconds", 1, "an exponent must be a dimensionless number, not a time (s)"),
    ("print(2^cm);", "cm", 1, "an exponent must be a dimensionless number, not a length (m)"),
])
def test_exponent_rules(src, text, occurrence, message):
    e = error(src, DimensionError)
    assert e.message == message
    assert_span(e, src, text, occurrence)


def test_exponent_hint():
    assert error("print(cm^2.5);", DimensionError).hint == "write the exponent as a number, e.g. `seconds^2`"


def test_exponent_of_wrong_kind():
    assert error("print(xhat^2);", TypeMismatchError).message == \
        "the base of '^' must be a scalar, not a dimensionless vector"


@pytest.mark.parametrize(("src", "text", "what"), [
    ("print(sqrt(cm));", "cm", "a length (m)"),
    ("print(sqrt(cm^3));", "cm^3", "a quantity in m^3"),
    ("print(sqrt(1/seconds));", "1/seconds", "a quantity in 1/s"),
    ("print(sqrt(cm*cm/seconds));", "cm*cm/seconds", "a quantity in m^2/s"),
    ("print(sqrt(2*newtons));", "2*newtons", "a force (N)"),
])
def test_sqrt_of_odd_dimension(src, text, what):
    e = error(src, DimensionError)
    assert e.message == f"the square root of {what} has no dimension"
    assert_span(e, src, text)


# --- dimensions: the first-assignment rule (docs/language.md §3) ------------------------------------


@pytest.mark.parametrize(("src", "dim"), [
    ("scalar s; s <- 2*cm;", LENGTH),
    ("scalar s; s <- 90*deg;", ANGLE),
    ("vector v; v <- vector(1, 2, 3)*cm;", LENGTH),
    ("scalar s; s <- 1/seconds;", TIME ** -1),
])
def test_first_assignment_decides_the_dimension(src, dim):
    checker = Checker()
    check(src, checker)
    name = "v" if "vector" in src else "s"
    assert checker.globals.symbols[name].dim == dim


def test_undimensioned_declaration_has_no_dimension_until_assigned():
    checker = Checker()
    check("scalar s; vector v;", checker)
    assert checker.globals.symbols["s"].dim is None
    assert checker.globals.symbols["v"].dim is None


def test_later_assignment_must_agree_with_the_first():
    src = "scalar s;\ns <- 2*cm;\ns <- s + 1*cm;\ns <- 3*seconds;"
    e = error(src, DimensionError)
    assert e.message == "'s' is a length (m), but this is a time (s)"
    assert_span(e, src, "3*seconds")


def test_first_bare_number_makes_a_dimensionless_scalar():
    src = "scalar s; s <- 3*pi; s <- 2*cm;"
    e = error(src, DimensionError)
    assert e.message == "'s' is a dimensionless number, but this is a length (m)"
    assert_span(e, src, "2*cm")
    # ... even with `units`: a bare number is only coerced where a length is required.
    error("units cm; scalar s; s <- 3; s <- 2*cm;", DimensionError)


def test_later_bare_number_for_a_length_needs_units():
    src = "scalar s; s <- 2*cm; s <- 3;"
    e = error(src, DimensionError)
    assert e.message == "'s' needs a length (m), but this is a bare number"
    assert "units cm;" in e.hint
    program = check("units cm; " + src)
    assert coerces(program) == [ast.Coerce(ast.Number(3.0), LENGTH, CM)]


def test_first_assignment_is_in_program_text_order_across_branches():
    src = "scalar s;\nif 1 < 2 then s <- 2*cm else s <- 2*seconds;"
    e = error(src, DimensionError)
    assert_span(e, src, "2*seconds")


def test_first_assignment_inside_a_loop_body_counts():
    check("scalar s; while 1 < 2 do s <- 2*cm; s <- 3*mm;")
    error("scalar s; while 1 < 2 do s <- 2*cm; s <- 3*deg;", DimensionError)


def test_vector_first_assignment_rule():
    src = "vector v; v <- xhat; v <- vector(1, 2, 3)*cm;"
    e = error(src, DimensionError)
    assert e.message == "'v' is a dimensionless vector, but this is a vector of length (m)"
    assert_span(e, src, "vector(1, 2, 3)*cm")


@pytest.mark.parametrize(("src", "name", "occurrence", "kind"), [
    ("scalar s;\nprint(s);", "s", 2, "scalar"),
    ("scalar s; s <- s + 1*cm;", "s", 3, "scalar"),
    ("vector v; print(|v|);", "v", 2, "vector"),
    ("scalar s; while s < 1*cm do s <- 2*cm;", "s", 2, "scalar"),
])
def test_reading_before_any_assignment(src, name, occurrence, kind):
    e = error(src, DimensionError)
    assert e.message == (f"'{name}' is used before any value is assigned to it in the program text, "
                         "so its dimension is not known")
    assert f"`distance {kind} {name};`" in e.hint
    # The span is the offending read.
    assert_span(e, src, name, occurrence)


def test_a_dimension_word_fixes_the_dimension_before_any_assignment():
    check("distance scalar d; print(d + 1*cm);")
    check("time scalar t; if t > 1*seconds then print(t);")


def test_for_loop_variable_takes_the_dimension_of_its_start():
    check("for i <- 1*cm step 1*mm until 3*cm do print(i + 1*mm);")
    e = error("for i <- 1*cm step 1*seconds until 3*cm do print(i);", DimensionError)
    assert e.message == "the step is a length (m), but this is a time (s)"
    e = error("for i <- 1*cm step 1*mm until 3 do print(i);", DimensionError)
    assert "units cm;" in e.hint


def test_untyped_result_takes_the_dimension_of_the_first_return():
    check("scalar procedure f(distance scalar d); return(2*d); distance scalar e; e <- f(1*cm);")
    e = error("scalar procedure f(distance scalar d); return(2*d); time scalar t; t <- f(1*cm);",
              DimensionError)
    assert e.message == "'t' is a time (s), but this is a length (m)"


def test_first_assignment_rule_with_a_run_time_dimension():
    from almove.errors import AlmoveError
    from almove.interp.session import Session

    src = "procedure p(scalar s); begin scalar q; q <- s; q <- 2*seconds; print(q); end; p(2*cm);"
    with pytest.raises(AlmoveError):
        Session().run(src)


# --- kinds -------------------------------------------------------------------------------------


@pytest.mark.parametrize(("src", "text", "message"), [
    ("frame f; f <- 3;", "3", "cannot assign a dimensionless number to 'f', which is a frame"),
    ("scalar s; s <- 1*cm; s <- true;", "true", "cannot assign a boolean to 's', which is a length (m)"),
    ("scalar s; s <- station;", "station", "cannot assign a frame to 's', which is a scalar"),
    ("trans t; t <- station;", "station", "cannot assign a frame to 't', which is a trans"),
    ("print(not 3);", "3", "the operand of 'not' must be a boolean, not a dimensionless number"),
    ("print(1 and true);", "1", "each side of 'and' must be a boolean, not a dimensionless number"),
    ("if 3 then print(1);", "3", "the condition of 'if' must be true or false, not a dimensionless number"),
    ("while xhat do print(1);", "xhat",
     "the condition of 'while' must be true or false, not a dimensionless vector"),
    ("print(\"a\" + 1);", "\"a\" + 1", "'+' cannot combine a string and a dimensionless number"),
    ("print(xhat * yhat);", "xhat * yhat", "cannot multiply two vectors with '*'"),
    ("print(xhat . 3);", "xhat . 3", "'.' cannot combine a dimensionless vector and a dimensionless number"),
    ("print(station / 2);", "station / 2", "'/' cannot combine a frame and a dimensionless number"),
    ("print(3 = true);", "3 = true", "cannot compare a dimensionless number with a boolean"),
    ("print(station < station);", "station", "each side of '<' must be a scalar, not a frame"),
    ("print(xhat wrt 3);", "3", "the right side of 'wrt' must be a frame or trans or rot, not a "
                                "dimensionless number"),
    ("print(pos(xhat));", "xhat", "the argument of pos must be a frame or trans, not a dimensionless vector"),
    ("print(angle(station));", "station", "the argument of angle must be a rot, not a frame"),
    ("print(cross(1, xhat));", "1", "each argument of cross must be a vector, not a dimensionless number"),
    ("print(unit(3));", "3", "the argument of unit must be a vector, not a dimensionless number"),
    ("print(rot(3, 1*rad));", "3", "the axis of rot must be a vector, not a dimensionless number"),
    ("print(frame(xhat, nilvect));", "xhat", "the first argument of frame must be a rot, not a dimensionless vector"),
    ("print(-station);", "station", "'-' must be a scalar or vector, not a frame"),
    ("print(vector(1*cm, xhat, 1*cm));", "xhat", "each component of a vector must be a scalar, not a "
                                               "dimensionless vector"),
    ("event e; e <- 1;", "e", "cannot assign to the event 'e'"),
    ("scalar s; wait s;", "s", "'s' is a scalar, not an event"),
    ("signal x;", "x", "'x' is a dimensionless vector, not an event"),
    ("procedure p(frame f); print(f); p(1*cm);", "1*cm", "'f' of 'p' is a frame, not a length (m)"),
    ("scalar procedure f; return(true);", "true", "'f' returns a scalar, not a boolean"),
    ("distance frame g;", "distance", "a dimension word such as 'distance' applies to scalars and vectors, "
                                      "not to a frame"),
])
def test_wrong_kinds(src, text, message):
    e = error(src, TypeMismatchError)
    assert e.message == message
    occurrence = 2 if (src, text) in (("event e; e <- 1;", "e"), ("scalar s; wait s;", "s")) else 1
    assert_span(e, src, text, occurrence)


@pytest.mark.parametrize(("src", "message"), [
    ("procedure p(scalar s); print(s); p(1, 2);", "'p' takes 1 argument, not 2"),
    ("print(sin(1*rad, 2*rad));", "sin takes 1 argument, not 2"),
    ("print(vector(1*cm, 2*cm));", "vector takes 3 arguments, not 2"),
    ("print(joints());", "joints(...) needs at least one joint value"),
])
def test_wrong_argument_counts(src, message):
    assert error(src, TypeMismatchError).message == message


def test_joint_values_are_angles_or_lengths():
    src = "print(joints(1*deg, 2*seconds));"
    e = error(src, DimensionError)
    assert e.message == "a joint value is an angle or a length, not a time (s)"
    assert_span(e, src, "2*seconds")


# --- clauses -----------------------------------------------------------------------------------


def test_stop_outside_a_monitor():
    src = "print(1);\n  stop;"
    e = error(src, ClauseError)
    assert "belongs in a monitor of a move statement" in e.message
    assert span_of(e) == (2, 3, 2, 7)
    assert "abort" in e.hint


def test_stop_inside_a_procedure_or_block_is_still_outside_a_monitor():
    error("procedure p; stop;", ClauseError)
    error("begin if 1 < 2 then stop; end", ClauseError)


def test_return_outside_a_procedure():
    src = "scalar s;\nreturn;"
    e = error(src, ClauseError)
    assert e.message == "'return' outside a procedure"
    assert span_of(e) == (2, 1, 2, 7)
    error("begin return(3); end", ClauseError)


def test_return_with_value_from_an_untyped_procedure():
    src = "procedure p(scalar s);\nbegin\n  return(s + 1);\nend;"
    e = error(src, ClauseError)
    assert e.message == "procedure 'p' has no result type, so it returns no value"
    assert_span(e, src, "s + 1")
    assert "scalar procedure p" in e.hint


def test_return_without_value_from_a_typed_procedure():
    e = error("scalar procedure f; return;", ClauseError)
    assert e.message == "'f' is a scalar procedure: return needs a value"


def test_return_allowed_in_procedures():
    check("procedure p(scalar s); begin if s > 1 then return; print(s); end;")
    check("frame procedure f(frame g); begin return(g * niltrans); end;")


def test_mismatched_block_labels():
    src = 'begin "insertion"\n  print(1);\nend "insert"'
    e = error(src, ClauseError)
    assert e.message == 'this block begins "insertion" but ends "insert"'
    assert (e.span.line, e.span.column) == (1, 1)
    assert e.span.end_line == 3
    assert e.hint == "the labels after begin and end must be the same"


def test_block_labels_compare_without_case():
    check('begin "Insertion" print(1); end "INSERTION"')
    check('begin "only at the start" print(1); end')


def test_here_outside_a_move():
    e = error("print(here);", ClauseError)
    assert "only appear in a move statement" in e.message


# --- unsupported constructs --------------------------------------------------------------------


@pytest.mark.parametrize(("src", "message"), [
    ("move barm to station circularly;",
     "a circular move goes from the start through one via point to the target: give exactly one via "
     "point (this move has 0)"),
    ("move barm to station with speed = 1*m/seconds;", "'with speed' applies to Cartesian motion"),
    ("move barm to station linearly with profile = trapezoid;",
     "a Cartesian motion times its path with cubic, quintic, lspb, lspb_exact or time_optimal, not trapezoid"),
    ("move barm to station linearly with duration >= 2*seconds with speed = 1*m/seconds;",
     "'with speed =' and 'with duration' both decide how long this motion takes: give one of them"),
])
def test_cartesian_clause_errors(src, message):
    from almove.interp.models import ModelCatalog

    checker = Checker(ModelCatalog(), "puma560")
    with pytest.raises(ClauseError) as info:
        checker.check(parse("print(1);\n" + src))
    assert info.value.message == message
    assert info.value.span.line == 2


@pytest.mark.parametrize(("src", "text", "hint"), [
    ("vector v; v <- xhat; print(v.unit);", "unit", "write `unit(v)`: '.' is the dot product of two vectors"),
    ("frame f; f <- station; print(f.orient);", "orient", "write `orient(f)`: '.' is the dot product of two vectors"),
    ("print(pos);", "pos", "call it: `pos(...)`"),
])
def test_a_function_used_as_a_value(src, text, hint):
    e = error(src, NameResolutionError)
    assert e.message == f"'{text}' is a function, not a value" and e.hint == hint
    assert_span(e, src, text, 2 if src.count(text) > 1 else 1)


def test_a_speed_bound_goes_with_a_duration():
    from almove.interp.models import ModelCatalog

    checker = Checker(ModelCatalog(), "puma560")
    checker.check(parse("move barm to station linearly with speed <= 1*m/seconds with duration = 2*seconds;"))
    with pytest.raises(ClauseError) as info:
        checker.check(parse("move barm to station linearly with speed = 1*m/seconds with duration = 2*seconds;"))
    assert info.value.hint == "to keep the tool's speed under a bound and fix the duration, write `with speed <= ...`"


def test_arm_declarations_are_unsupported_without_arm_models():
    # Checker() is given no arm models, so it cannot check an arm declaration.
    src = "print(1);\narm a = puma560;"
    e = error(src, UnsupportedError)
    assert_span(e, src, "arm a = puma560")


@pytest.mark.parametrize(("src", "text"), [
    ("print(barm);", "barm"),
    ("print(bhand);", "bhand"),
    ("barm <- station;", "barm"),
    ("print(hand(barm));", "barm"),
    ("frame f; affix f to barm;", "barm"),
])
def test_barm_and_its_hand_are_not_usable_without_arm_models(src, text):
    # Without arm models there is no default arm: using barm (or its hand) is a static error
    # at the name. (The first version said UnsupportedError; the arm-aware checker reports
    # that there is no arm 'barm'.)
    with pytest.raises((UnsupportedError, NameResolutionError)) as info:
        check(src)
    assert "barm" in info.value.message
    assert_span(info.value, src, text)


def test_errors_stop_the_check_of_what_follows():
    # The first error wins: nothing after it is looked at.
    error("print(2*cm + 1*seconds); print(nosuch);", DimensionError)


# --- spans -------------------------------------------------------------------------------------


def test_error_span_points_into_a_multi_line_program():
    src = ("scalar a;\n"
           "a <- 2*cm;\n"
           "begin\n"
           "    frame f;\n"
           "    f <- frame(nilrot, vector(1, 2, 3)*cm);\n"
           "    print(a +\n"
           "          3*seconds);\n"
           "end")
    e = error(src, DimensionError)
    assert span_of(e) == (6, 11, 7, 20)
    assert src[e.span.start:e.span.end] == "a +\n          3*seconds"
    assert str(e) == "<string>:6:11: cannot add a length (m) and a time (s)"


def test_error_span_of_a_bare_number_is_the_number():
    src = "units deg;\nframe f;\nf <- frame(rot(zhat, 30), vector(10, 20, 30));"
    e = error(src, DimensionError)
    assert_span(e, src, "vector(10, 20, 30)")


# --- units -------------------------------------------------------------------------------------


def test_units_coerce_frame_positions_and_rot_angles():
    program = check("units cm, deg; frame f; f <- frame(rot(zhat, 90), vector(1, 2, 3));")
    (angle, position) = coerces(program)
    assert angle == ast.Coerce(ast.Number(90.0), ANGLE, pytest.approx(DEG, rel=1e-15))
    assert angle.unit == pytest.approx(DEG, rel=1e-15)
    assert position.dim == LENGTH and position.unit == pytest.approx(CM, rel=1e-15)
    assert position.operand == ast.Construct(ast.TypeName.VECTOR,
                                             (ast.Number(1.0), ast.Number(2.0), ast.Number(3.0)))
    # The coerced nodes keep the span of what they wrap.
    assert angle.span.column == at("units cm, deg; frame f; f <- frame(rot(zhat, 90), vector(1, 2, 3));",
                                   "90")[1]


def test_units_coerce_comparisons_and_assignments_to_distance_variables():
    program = check("units cm; distance scalar d; d <- 5; if d > 3 then print(d); print(2 <= d);")
    assert coerces(program) == [ast.Coerce(ast.Number(5.0), LENGTH, CM),
                                ast.Coerce(ast.Number(3.0), LENGTH, CM),
                                ast.Coerce(ast.Number(2.0), LENGTH, CM)]


def test_units_coerce_sums_and_vector_components():
    program = check("units mm; print(2*cm + 1, vector(1, 2, 3*cm));")
    assert [c.operand for c in coerces(program)] == [ast.Number(1.0), ast.Number(1.0), ast.Number(2.0)]
    assert all(c.dim == LENGTH and c.unit == pytest.approx(0.001, rel=1e-15) for c in coerces(program))


def test_units_coerce_procedure_arguments_and_angle_variables():
    program = check("units deg; procedure p(angle scalar a); print(a); p(45); angle scalar b; b <- 30;")
    assert coerces(program) == [ast.Coerce(ast.Number(45.0), ANGLE, DEG),
                                ast.Coerce(ast.Number(30.0), ANGLE, DEG)]


def test_units_set_the_unit_of_bare_trigonometric_arguments():
    (c,) = coerces(check("units deg; print(sin(30));"))
    assert c == ast.Coerce(ast.Number(30.0), ANGLE, DEG)
    # Without `units` a bare argument of sin is in radians.
    (c,) = coerces(check("print(sin(0.5));"))
    assert c == ast.Coerce(ast.Number(0.5), ANGLE, 1.0)


@pytest.mark.parametrize(("word", "factor"), [
    ("m", 1.0), ("cm", 0.01), ("mm", 0.001), ("inches", 0.0254), ("inch", 0.0254), ("ft", 0.3048),
])
def test_every_length_unit_word(word, factor):
    (c,) = coerces(check(f"units {word}; distance scalar d; d <- 2;"))
    assert c.dim == LENGTH and c.unit == pytest.approx(factor, rel=1e-15)


@pytest.mark.parametrize(("word", "factor"), [
    ("deg", DEG), ("degrees", DEG), ("rad", 1.0), ("radians", 1.0),
])
def test_every_angle_unit_word(word, factor):
    (c,) = coerces(check(f"units {word}; rot r; r <- rot(xhat, 2);"))
    assert c.dim == ANGLE and c.unit == pytest.approx(factor, rel=1e-15)


def test_length_units_do_not_make_bare_angles_legal():
    e = error("units cm; rot r; r <- rot(zhat, 30);", DimensionError)
    assert "units deg;" in e.hint


def test_a_later_units_statement_replaces_an_earlier_one():
    program = check("units cm; distance scalar d; d <- 1; units mm; d <- 2;")
    assert [c.unit for c in coerces(program)] == [CM, 0.001]


def test_units_apply_only_after_the_statement():
    error("distance scalar d; d <- 5; units cm;", DimensionError)


def test_units_are_block_scoped():
    src = "begin units cm; distance scalar d; d <- 5; end;\ndistance scalar e; e <- 5;"
    e = error(src, DimensionError)
    assert_span(e, src, "5", 2)
    program = check("units cm; begin units mm; distance scalar d; d <- 5; end; distance scalar e; e <- 5;")
    assert [c.unit for c in coerces(program)] == [0.001, CM]
    # An inner block sees the units of the outer one.
    (c,) = coerces(check("units cm; begin distance scalar d; d <- 5; end;"))
    assert c.unit == CM


def test_units_inside_a_procedure_or_branch_stay_there():
    error("procedure p; begin units cm; end; distance scalar d; d <- 5;", DimensionError)
    error("if 1 < 2 then units cm; distance scalar d; d <- 5;", DimensionError)


def test_units_of_other_dimensions_and_unknown_words():
    e = error("units seconds;", DimensionError)
    assert e.message == "'units' sets the unit of bare lengths and angles; 'seconds' is a time (s)"
    assert_span(e, "units seconds;", "seconds")
    error("units kg;", DimensionError)
    e = error("units foo;", NameResolutionError)
    assert e.message == "'foo' is not a unit word"


def test_each_bare_vector_component_is_coerced_once():
    program = check("units cm; print(vector(2*cm, 3, 4));")
    assert coerces(program) == [ast.Coerce(ast.Number(3.0), LENGTH, CM),
                                ast.Coerce(ast.Number(4.0), LENGTH, CM)]


# --- the REPL's global scope -------------------------------------------------------------------


def test_declarations_persist_between_checks():
    checker = Checker()
    check("scalar a; a <- 2*cm;", checker)
    check("a <- a + 1*cm;", checker)
    error("a <- 1*seconds;", DimensionError, checker)


def test_failed_check_leaves_no_declarations():
    checker = Checker()
    before = dict(checker.globals.symbols)
    error("scalar a;\nprocedure p; print(1);\nprint(nosuch);", NameResolutionError, checker)
    assert checker.globals.symbols == before
    e = error("a <- 1;", NameResolutionError, checker)
    assert e.message == "unknown name 'a'"
    error("p;", NameResolutionError, checker)


def test_failed_check_leaves_existing_variables_as_they_were():
    checker = Checker()
    check("scalar b;", checker)
    # b gets a dimension in a check that then fails: b must still have none.
    error("b <- 2*cm; print(nosuch);", NameResolutionError, checker)
    assert checker.globals.symbols["b"].dim is None
    check("b <- 2*seconds;", checker)
    error("b <- 2*cm;", DimensionError, checker)


def test_failed_check_leaves_a_redeclared_global_as_it_was():
    checker = Checker()
    check("distance scalar d;", checker)
    error("frame d; d <- station; print(nosuch);", NameResolutionError, checker)
    check("d <- 2*cm;", checker)
    error("d <- station;", TypeMismatchError, checker)


def test_failed_check_leaves_units_as_they_were():
    checker = Checker()
    error("units cm; print(nosuch);", NameResolutionError, checker)
    error("distance scalar d; d <- 5;", DimensionError, checker)
    check("units cm;", checker)
    error("units mm; print(nosuch);", NameResolutionError, checker)
    (c,) = coerces(check("distance scalar d; d <- 5;", checker))
    assert c.unit == CM


def test_failed_check_leaves_procedure_results_as_they_were():
    checker = Checker()
    error("scalar procedure f; return(1*cm); print(nosuch);", NameResolutionError, checker)
    error("print(f());", NameResolutionError, checker)


def test_a_later_check_may_redeclare_a_global():
    checker = Checker()
    check("scalar a; a <- 2*cm;", checker)
    check("scalar a; a <- 2*seconds;", checker)  # a new generation: a fresh a
    check("a <- a + 1*seconds;", checker)
    check("frame a; a <- station;", checker)
    error("a <- 2*cm;", TypeMismatchError, checker)
    check("procedure a; print(1); a;", checker)


def test_redeclaration_within_one_check_is_still_an_error_in_a_session():
    checker = Checker()
    check("scalar a;", checker)
    e = error("scalar a; frame a;", NameResolutionError, checker)
    assert "'a' is already declared in this block" in e.message
    # and that failed check did not replace the first a
    check("a <- 1*cm;", checker)


def test_check_without_commit_leaves_the_scope_as_it_was():
    checker = Checker()
    check("scalar a;", checker)
    program = checker.check(parse("units cm; a <- 2*cm; scalar b; distance scalar c; c <- 3;"), commit=False)
    assert coerces(program) == [ast.Coerce(ast.Number(3.0), LENGTH, CM)]
    assert checker.globals.symbols["a"].dim is None
    assert "b" not in checker.globals.symbols
    error("distance scalar c; c <- 3;", DimensionError, checker)


def test_checkers_are_independent():
    one, two = Checker(), Checker()
    check("scalar a;", one)
    error("a <- 1;", NameResolutionError, two)
