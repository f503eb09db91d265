"""Closed-form inverse kinematics, one module per arm: every solution of a pose at once, for
many poses at once (docs/robots.md, "Inverse kinematics")."""

from __future__ import annotations

from typing import assert_never

from ..model import ClosedForm
from .base import ClosedFormIK, Family
from .puma import Puma560
from .stanford import StanfordArm
from .ur5 import UR5

__all__ = ["ClosedFormIK", "Family", "solver"]


def solver(kind: ClosedForm) -> ClosedFormIK:
    """The closed form an arm's model names."""
    match kind:
        case ClosedForm.PUMA:
            return Puma560()
        case ClosedForm.UR5:
            return UR5()
        case ClosedForm.STANFORD:
            return StanfordArm()
        case _:
            assert_never(kind)
