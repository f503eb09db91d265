"""How ``print`` writes values: 9 significant digits, the SI unit after numbers, readable
vectors, rots, frames, trans and joints (docs/language.md, section 3 "print")."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from almove.values.dimension import (ANGLE, DIMENSIONLESS, FORCE, LENGTH, MASS, TIME, TORQUE,
                                     Dimension)
from almove.values.format import (NOISE, SIGNIFICANT_DIGITS, format_number, format_value,
                                  with_unit)
from almove.values.quantities import (NILROT, NILTRANS, STATION, Event, Frame, Joints, Rot,
                                      Scalar, Trans, Vector, rotation_about)


def vec(*xyz, dim=LENGTH) -> Vector:
    return Vector(np.array(xyz, dtype=float), dim)


def test_constants():
    assert SIGNIFICANT_DIGITS == 9
    assert NOISE == 1e-12


# --- numbers -----------------------------------------------------------------------------------


@pytest.mark.parametrize(("x", "text"), [
    (0.0, "0"),
    (-0.0, "0"),
    (1.0, "1"),
    (2.5, "2.5"),
    (-2.5, "-2.5"),
    (0.0962, "0.0962"),
    (math.pi, "3.14159265"),
    (math.pi / 2, "1.57079633"),
    (2 / 3, "0.666666667"),
    (0.1 + 0.2, "0.3"),  # 0.30000000000000004 at 9 digits
    (123456789.0, "123456789"),
    (1234567891.5, "1.23456789e+09"),
    (1e-5, "1e-05"),
    (1.5e-20, "1.5e-20"),
    (-1.5e-20, "-1.5e-20"),
    (6.02214076e23, "6.02214076e+23"),
    (0.000123456789123, "0.000123456789"),
    (999999999.5, "1e+09"),
])
def test_format_number(x, text):
    assert format_number(x) == text


@given(st.floats(allow_nan=False, allow_infinity=False))
def test_format_number_keeps_nine_significant_digits(x):
    text = format_number(x)
    assert text != "-0"
    assert float(text) == pytest.approx(x, rel=5e-9, abs=0.0) or x == 0.0
    mantissa = text.split("e")[0].lstrip("-").replace(".", "").lstrip("0")
    assert len(mantissa) <= 9


@pytest.mark.parametrize(("x", "dim", "text"), [
    (0.0962, LENGTH, "0.0962 m"),
    (math.pi / 2, ANGLE, "1.57079633 rad"),
    (0.25, LENGTH / TIME, "0.25 m/s"),
    (3.0, TIME, "3 s"),
    (0.5, ANGLE / TIME**2, "0.5 rad/s^2"),
    (9.81, FORCE, "9.81 N"),
    (1.25, TORQUE, "1.25 N*m"),
    (0.001, MASS, "0.001 kg"),
    (2.0, MASS * LENGTH**2, "2 kg*m^2"),
    (60.0, Dimension(time=-1), "60 1/s"),
    (2.0, Dimension(length=2, time=-1, mass=-1), "2 m^2/(kg*s)"),
    (2 / 3, DIMENSIONLESS, "0.666666667"),
    (-0.0, LENGTH, "0 m"),
    (-0.0, DIMENSIONLESS, "0"),
])
def test_scalars_print_with_their_si_unit(x, dim, text):
    assert format_value(Scalar(x, dim)) == text


def test_with_unit():
    assert with_unit("2", LENGTH) == "2 m"
    assert with_unit("2", DIMENSIONLESS) == "2"


def test_values_are_in_si_units():
    # 2 cm is stored as 0.02 m and prints so; 30 deg as 0.523598776 rad.
    assert format_value(Scalar(2 * 0.01, LENGTH)) == "0.02 m"
    assert format_value(Scalar(30 * math.pi / 180, ANGLE)) == "0.523598776 rad"


# --- vectors -----------------------------------------------------------------------------------


def test_vectors():
    assert format_value(vec(1, 2, 3)) == "[1, 2, 3] m"
    assert format_value(vec(0.1, -0.25, 1 / 3, dim=LENGTH / TIME)) == "[0.1, -0.25, 0.333333333] m/s"
    assert format_value(vec(0, 0, 1, dim=DIMENSIONLESS)) == "[0, 0, 1]"
    assert format_value(vec(-0.0, 0.0, -0.0)) == "[0, 0, 0] m"


def test_rounding_noise_in_vectors_prints_as_zero():
    # A rotated x axis: cos(pi/2) = 6.1e-17 is noise.
    r = rotation_about(np.array([0.0, 0.0, 1.0]), math.pi / 2)
    rotated = Vector(r @ np.array([0.02, 0.0, 0.0]), LENGTH)
    assert abs(rotated.xyz[0]) > 0.0  # the noise is there ...
    assert format_value(rotated) == "[0, 0.02, 0] m"  # ... and not printed
    assert format_value(vec(1.0, 2e-17, -3e-13)) == "[1, 0, 0] m"
    assert format_value(vec(1.0, 1e-12, -1e-12)) == "[1, 0, 0] m"  # the bound itself is noise


def test_noise_is_relative_to_the_largest_component_above_one():
    assert format_value(vec(1000.0, 1e-10, 0.0)) == "[1000, 0, 0] m"
    assert format_value(vec(1000.0, 1e-8, 0.0)) == "[1000, 1e-08, 0] m"
    assert format_value(vec(1.0, 2e-12, 0.0)) == "[1, 2e-12, 0] m"


def test_noise_floor_is_absolute_below_one():
    # Components up to 1e-12 (in SI) are noise even when they are all there is.
    assert format_value(vec(1e-13, -5e-13, 0.0)) == "[0, 0, 0] m"
    assert format_value(vec(1e-6, 2e-12, 0.0)) == "[1e-06, 2e-12, 0] m"


# --- rots, frames, trans -----------------------------------------------------------------------


def test_rots():
    assert format_value(NILROT) == "nilrot"
    assert format_value(Rot(rotation_about(np.array([0.0, 0.0, 1.0]), math.pi / 2))) == \
        "rot([0, 0, 1], 1.57079633 rad)"
    assert format_value(Rot(rotation_about(np.array([0.0, 0.0, 1.0]), -math.pi / 2))) == \
        "rot([0, 0, -1], 1.57079633 rad)"
    assert format_value(Rot(rotation_about(np.array([1.0, 1.0, 1.0]), 2 * math.pi / 3))) == \
        "rot([0.577350269, 0.577350269, 0.577350269], 2.0943951 rad)"  # 2.09439510: 'g' drops the 0
    assert format_value(Rot(rotation_about(np.array([1.0, 0.0, 0.0]), math.pi))) == \
        "rot([1, 0, 0], 3.14159265 rad)"
    assert format_value(Rot(rotation_about(np.array([0.0, 3.0, 4.0]), math.radians(30)))) == \
        "rot([0, 0.6, 0.8], 0.523598776 rad)"


def test_rot_below_noise_is_nilrot():
    assert format_value(Rot(rotation_about(np.array([1.0, 2.0, 3.0]), 1e-13))) == "nilrot"


@pytest.mark.parametrize(("axis", "angle", "text"), [
    ([1.0, 1.0, 0.0], math.pi, "rot([0.707106781, 0.707106781, 0], 3.14159265 rad)"),
    ([0.0, 0.0, 1.0], 1e-8, "rot([0, 0, 1], 1e-08 rad)"),
])
def test_rot_prints_nine_correct_digits_near_0_and_pi(axis, angle, text):
    assert format_value(Rot(rotation_about(np.array(axis), angle))) == text


def test_frames_and_trans():
    assert format_value(STATION) == "frame(nilrot, [0, 0, 0] m)"
    assert format_value(NILTRANS) == "trans(nilrot, [0, 0, 0] m)"
    r = rotation_about(np.array([0.0, 0.0, 1.0]), math.pi / 2)
    assert format_value(Frame(r, np.array([0.1, 0.2, 0.3]))) == \
        "frame(rot([0, 0, 1], 1.57079633 rad), [0.1, 0.2, 0.3] m)"
    assert format_value(Trans(r, np.array([0.0, 0.0, -0.05]))) == \
        "trans(rot([0, 0, 1], 1.57079633 rad), [0, 0, -0.05] m)"


def test_frame_times_its_inverse_prints_as_the_station():
    r = rotation_about(np.array([1.0, 2.0, 3.0]), 1.1)
    p = np.array([0.3, -0.7, 1.9])
    product = Frame(r @ r.T, r @ -(r.T @ p) + p)
    assert format_value(product) == "frame(nilrot, [0, 0, 0] m)"


# --- joints, booleans, strings, events ---------------------------------------------------------


def test_joints():
    assert format_value(Joints((Scalar(math.pi / 6, ANGLE), Scalar(0.1, LENGTH), Scalar(2.0)))) == \
        "joints(0.523598776 rad, 0.1 m, 2)"
    assert format_value(Joints((Scalar(-0.0, ANGLE),))) == "joints(0 rad)"


def test_booleans_strings_events():
    assert format_value(True) == "true"
    assert format_value(False) == "false"
    assert format_value("insertion done") == "insertion done"
    assert format_value("") == ""
    assert format_value(Event("ready", [0.5, 1.0])) == "event ready (2 pending)"
    assert format_value(Event("ready")) == "event ready (0 pending)"


def test_unformattable_values_are_a_type_error():
    with pytest.raises(TypeError):
        format_value(3.0)
    with pytest.raises(TypeError):
        format_value(None)
