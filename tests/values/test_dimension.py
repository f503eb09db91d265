"""Dimension algebra, SI unit strings, descriptions and the dimension words of docs/language.md section 3."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from almove.values.dimension import (ANGLE, DIMENSION_NAMES, DIMENSION_WORDS, DIMENSIONLESS,
                                     FORCE, LENGTH, MASS, TIME, TORQUE, Dimension)

exponent = st.integers(min_value=-6, max_value=6)
dimensions = st.builds(Dimension, exponent, exponent, exponent, exponent)

VELOCITY = LENGTH / TIME
ACCELERATION = LENGTH / TIME**2


# --- algebra -----------------------------------------------------------------------------------


def test_base_dimensions_have_one_exponent_each():
    assert LENGTH == Dimension(1, 0, 0, 0)
    assert TIME == Dimension(0, 1, 0, 0)
    assert ANGLE == Dimension(0, 0, 1, 0)
    assert MASS == Dimension(0, 0, 0, 1)
    assert DIMENSIONLESS == Dimension(0, 0, 0, 0)


def test_keyword_construction_matches_positional_order():
    assert Dimension(length=2, time=-1, angle=3, mass=-4) == Dimension(2, -1, 3, -4)


def test_mul_adds_exponents():
    assert Dimension(1, -2, 3, 0) * Dimension(2, 5, -3, 1) == Dimension(3, 3, 0, 1)
    assert LENGTH * LENGTH == Dimension(length=2)
    assert MASS * ACCELERATION == FORCE == Dimension(1, -2, 0, 1)


def test_div_subtracts_exponents():
    assert Dimension(1, -2, 3, 0) / Dimension(2, 5, -3, 1) == Dimension(-1, -7, 6, -1)
    assert LENGTH / TIME == Dimension(length=1, time=-1)
    assert ANGLE / TIME / TIME == Dimension(angle=1, time=-2)
    assert LENGTH / LENGTH == DIMENSIONLESS


def test_pow_scales_exponents():
    assert TIME**2 == Dimension(time=2)
    assert Dimension(1, -2, 3, -1) ** 3 == Dimension(3, -6, 9, -3)
    assert Dimension(1, -2, 3, -1) ** -2 == Dimension(-2, 4, -6, 2)
    assert Dimension(1, -2, 3, -1) ** 0 == DIMENSIONLESS
    assert Dimension(1, -2, 3, -1) ** 1 == Dimension(1, -2, 3, -1)


def test_root_exact_and_impossible():
    assert Dimension(length=2).root(2) == LENGTH
    assert Dimension(2, -4, 0, 6).root(2) == Dimension(1, -2, 0, 3)
    assert Dimension(3, -6, 9, 0).root(3) == Dimension(1, -2, 3, 0)
    assert Dimension(-2, 0, 0, 0).root(2) == Dimension(-1, 0, 0, 0)
    assert DIMENSIONLESS.root(2) == DIMENSIONLESS
    assert LENGTH.root(2) is None
    assert Dimension(length=2, time=-1).root(2) is None  # m^2/s
    assert Dimension(length=-1).root(2) is None  # 1/m: -1 is odd
    assert Dimension(length=4).root(3) is None


def test_root_of_force_is_none_but_of_force_squared_is_force():
    assert FORCE.root(2) is None
    assert (FORCE * FORCE).root(2) == FORCE


def test_is_dimensionless():
    assert DIMENSIONLESS.is_dimensionless
    assert (LENGTH / LENGTH).is_dimensionless
    assert not LENGTH.is_dimensionless
    assert not Dimension(mass=-1).is_dimensionless


def test_dimensions_are_hashable_values():
    assert hash(Dimension(1, 0, 0, 0)) == hash(LENGTH)
    assert {LENGTH: "a"}[Dimension(length=1)] == "a"
    with pytest.raises(AttributeError):
        LENGTH.length = 2  # type: ignore[misc]


@given(dimensions, dimensions, dimensions)
def test_mul_is_associative_and_commutative(a, b, c):
    assert (a * b) * c == a * (b * c)
    assert a * b == b * a
    assert a * DIMENSIONLESS == a


@given(dimensions, dimensions)
def test_div_undoes_mul(a, b):
    assert (a * b) / b == a
    assert a / a == DIMENSIONLESS
    assert DIMENSIONLESS / a == a ** -1


@given(dimensions, dimensions, st.integers(-4, 4), st.integers(-4, 4))
def test_pow_laws(a, b, m, n):
    assert (a * b) ** n == a**n * b**n
    assert a ** (m + n) == a**m * a**n
    assert (a**m) ** n == a ** (m * n)


@given(dimensions, st.integers(1, 4))
def test_root_inverts_pow(a, n):
    assert (a**n).root(n) == a


@given(dimensions, st.integers(2, 4))
def test_root_none_exactly_when_an_exponent_is_not_divisible(a, n):
    divisible = all(e % n == 0 for e in (a.length, a.time, a.angle, a.mass))
    r = a.root(n)
    if divisible:
        assert r is not None and r**n == a
    else:
        assert r is None


# --- SI unit strings ---------------------------------------------------------------------------


@pytest.mark.parametrize(("dim", "text"), [
    (DIMENSIONLESS, ""),
    (LENGTH, "m"),
    (TIME, "s"),
    (ANGLE, "rad"),
    (MASS, "kg"),
    (LENGTH / TIME, "m/s"),
    (LENGTH / TIME**2, "m/s^2"),
    (ANGLE / TIME, "rad/s"),
    (ANGLE / TIME**2, "rad/s^2"),
    (FORCE, "N"),
    (MASS * LENGTH / TIME**2, "N"),
    (TORQUE, "N*m"),
    (FORCE * LENGTH, "N*m"),
    (MASS * LENGTH**2, "kg*m^2"),
    (Dimension(time=-1), "1/s"),
    (Dimension(length=-1, time=-1), "1/(m*s)"),
    (Dimension(length=2, time=-1, mass=-1), "m^2/(kg*s)"),
    (LENGTH**2, "m^2"),
    (LENGTH**3, "m^3"),
    (LENGTH * ANGLE, "m*rad"),
    (MASS / TIME**2, "kg/s^2"),
    (FORCE * TIME, "kg*m/s"),
    (Dimension(length=1, time=-2, angle=-1, mass=-1), "m/(kg*rad*s^2)"),
    (Dimension(angle=-2), "1/rad^2"),
    (Dimension(length=-3, mass=1), "kg/m^3"),
])
def test_si_unit(dim, text):
    assert dim.si_unit() == text


def test_named_units_are_exactly_force_and_torque():
    assert FORCE == Dimension(length=1, time=-2, mass=1)
    assert TORQUE == Dimension(length=2, time=-2, mass=1)
    assert FORCE.si_unit() == "N"
    assert TORQUE.si_unit() == "N*m"
    # Near misses are spelled out, not named.
    assert (FORCE / LENGTH).si_unit() == "kg/s^2"
    assert (FORCE * ANGLE).si_unit() == "kg*m*rad/s^2"


@given(dimensions)
def test_si_unit_lists_each_base_unit_at_most_once(d):
    text = d.si_unit()
    assert (text == "") == d.is_dimensionless
    if d in (FORCE, TORQUE):
        return
    for sym, e in (("kg", d.mass), ("rad", d.angle)):
        assert text.count(sym) == (1 if e else 0)


# --- describe ----------------------------------------------------------------------------------


@pytest.mark.parametrize(("dim", "text"), [
    (DIMENSIONLESS, "a dimensionless number"),
    (LENGTH, "a length (m)"),
    (TIME, "a time (s)"),
    (ANGLE, "an angle (rad)"),
    (MASS, "a mass (kg)"),
    (LENGTH / TIME, "a velocity (m/s)"),
    (ANGLE / TIME, "an angular velocity (rad/s)"),
    (LENGTH / TIME**2, "an acceleration (m/s^2)"),
    (ANGLE / TIME**2, "an angular acceleration (rad/s^2)"),
    (FORCE, "a force (N)"),
    (TORQUE, "a torque (N*m)"),
    (LENGTH**2, "a quantity in m^2"),
    (Dimension(time=-1), "a quantity in 1/s"),
    (Dimension(length=2, time=-1, mass=-1), "a quantity in m^2/(kg*s)"),
])
def test_describe(dim, text):
    assert dim.describe() == text


# --- dimension words ---------------------------------------------------------------------------


def test_dimension_words_of_language_md():
    expected = {
        "distance": Dimension(length=1),
        "time": Dimension(time=1),
        "angle": Dimension(angle=1),
        "velocity": Dimension(length=1, time=-1),
        "angular_velocity": Dimension(angle=1, time=-1),
        "acceleration": Dimension(length=1, time=-2),
        "angular_acceleration": Dimension(angle=1, time=-2),
        "force": Dimension(length=1, time=-2, mass=1),
        "torque": Dimension(length=2, time=-2, mass=1),
        "dimensionless": DIMENSIONLESS,
    }
    for word, dim in expected.items():
        assert DIMENSION_WORDS[word] == dim, word
    # The only word beyond AL's list is `mass` (docs/language.md marks it [ext]).
    assert set(DIMENSION_WORDS) - set(expected) == {"mass"}
    assert DIMENSION_WORDS["mass"] == MASS


def test_dimension_words_are_distinct_dimensions():
    dims = list(DIMENSION_WORDS.values())
    assert len(set(dims)) == len(dims)


def test_dimension_names_call_length_a_length_and_skip_dimensionless():
    assert DIMENSION_NAMES[LENGTH] == "length"
    assert DIMENSIONLESS not in DIMENSION_NAMES
    assert DIMENSION_NAMES[ANGLE / TIME] == "angular_velocity"
