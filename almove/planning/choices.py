"""The closed choices a move statement names, as enums: its time law (``with profile = NAME``)
and its Cartesian solver (``with solver = NAME``).

This module imports nothing (numpy included), so that the checker lists the names a program may
use from the planner's own enums, and ``almove check`` still loads no numerical library.
"""

from __future__ import annotations

import enum


class Profile(enum.Enum):
    """The time law of a motion (docs/motion.md, "Profiles")."""

    SPLINE = "spline"
    CUBIC = "cubic"
    QUINTIC = "quintic"
    LSPB = "lspb"
    LSPB_EXACT = "lspb_exact"
    TRAPEZOID = "trapezoid"
    POLY434 = "poly434"
    POLY353 = "poly353"
    TIME_OPTIMAL = "time_optimal"


#: The time laws of Cartesian motion (docs/motion.md, "Cartesian motion").
CARTESIAN_PROFILES = (Profile.CUBIC, Profile.QUINTIC, Profile.LSPB, Profile.LSPB_EXACT, Profile.TIME_OPTIMAL)


class Solver(enum.Enum):
    """How a Cartesian motion finds its joint values at the samples (docs/motion.md, "Cartesian
    motion"): inverse kinematics at every sample, or resolved motion rate control."""

    IK = "ik"
    RMRC = "rmrc"
