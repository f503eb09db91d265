"""The built-in models as the checker knows them: names, joint types and parameters.

Nothing here builds a model, so this module needs neither Pinocchio nor numpy, and ``almove
check`` loads neither. :mod:`almove.kinematics.builtin` builds the models named here.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass

from ..values.dimension import LENGTH, Dimension


class JointType(enum.Enum):
    REVOLUTE = "revolute"
    PRISMATIC = "prismatic"


@dataclass(frozen=True)
class Parameter:
    """A model parameter of its own (``l1`` of planar2r): name, dimension, default [SI]."""

    name: str
    dimension: Dimension
    default: float
    doc: str


@dataclass(frozen=True)
class ModelDef:
    """What the checker needs to know of a built-in model without building it."""

    name: str
    description: str
    joint_types: tuple[JointType, ...]
    parameters: tuple[Parameter, ...]

    @property
    def dof(self) -> int:
        return len(self.joint_types)


R, P = JointType.REVOLUTE, JointType.PRISMATIC
_L1 = Parameter("l1", LENGTH, 1.0, "length of link 1 [m]")
_L2 = Parameter("l2", LENGTH, 1.0, "length of link 2 [m]")

BUILTIN_MODELS: dict[str, ModelDef] = {
    d.name: d for d in (
        ModelDef("onelink", "one revolute joint about z", (R,), (_L1,)),
        ModelDef("oneslide", "one prismatic joint along x", (P,), ()),
        ModelDef("planar2r", "two revolute joints in the plane", (R, R), (_L1, _L2)),
        ModelDef("puma560", "Unimation PUMA 560", (R,) * 6, ()),
        ModelDef("ur5", "Universal Robots UR5", (R,) * 6, ()),
        ModelDef("stanford_arm", "the Stanford arm", (R, R, P, R, R, R), ()),
        ModelDef("panda", "Franka Emika Panda", (R,) * 7, ()),
    )
}
