"""Arms in a running program: :class:`Arm` is one arm, with its model, its base frame in the
station, its joint configuration and its hand (the models come from
:class:`~almove.interp.models.ModelCatalog`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import JointLimitError, Span
from ..kinematics.ik import InverseKinematics
from ..kinematics.model import ArmModel, Kinematics
from ..values.dimension import TIME
from ..values.operations import compose
from ..values.quantities import STATION, Frame, Joints, Scalar
from .affixment import ToolNode
from .models import joint_dimensions


@dataclass(eq=False)
class Arm:
    """One arm of a running program. ``q`` [rad or m] per joint; ``base`` its pose in the
    station; ``hand`` the opening of its hand [m]."""

    name: str
    model: ArmModel
    base: Frame = field(default_factory=lambda: STATION)
    q: np.ndarray = field(default=None)  # type: ignore[assignment]
    hand: float = 0.0

    def __post_init__(self) -> None:
        self.kin = Kinematics(self.model)
        # Joint rates and accelerations: zero at rest, the sample's inside a monitor.
        self.qd = np.zeros(self.model.dof)
        self.qdd = np.zeros(self.model.dof)
        self._ik: InverseKinematics | None = None
        if self.q is None:
            self.q = self.model.home.copy()
        #: The tool in the affixment forest: what is affixed to it moves with the arm.
        self.node = ToolNode(self.name, self)

    @property
    def ik(self) -> InverseKinematics:
        if self._ik is None:
            self._ik = InverseKinematics(self.kin)
        return self._ik

    def tool_frame(self) -> Frame:
        """The tool frame in the station."""
        rot, pos = self.kin.tool_pose(self.q)
        return Frame(*compose(self.base, Frame(rot, pos)))

    def joint_dims(self, per: int = 0) -> tuple:
        """Each joint's dimension (an angle or a length), per second ``per`` times."""
        return tuple(d / TIME ** per for d in joint_dimensions(self.model.joint_types))

    def joints(self) -> Joints:
        dims = joint_dimensions(self.model.joint_types)
        return Joints(tuple(Scalar(float(v), d) for v, d in zip(self.q, dims)))

    def check_within_limits(self, q: np.ndarray, what: str, span: Span | None = None) -> None:
        """A JointLimitError (at ``span``) if q is outside the arm's joint limits."""
        inside = self.model.within_limits(q)
        for j in np.flatnonzero(~inside):
            unit = self.model.unit_of(j)
            low = q[j] < self.model.qmin[j]
            bound = self.model.qmin[j] if low else self.model.qmax[j]
            raise JointLimitError(
                f"{what}: joint {j + 1} of {self.name} is {q[j]:.9g} {unit}, "
                f"{'below its lower' if low else 'above its upper'} limit {bound:.9g} {unit}",
                span, joint=int(j), value=float(q[j]), bound=float(bound),
                hint=f"the limits of joint {j + 1} are [{self.model.qmin[j]:.9g}, "
                     f"{self.model.qmax[j]:.9g}] {unit}")


@dataclass(frozen=True)
class HandRef:
    """A hand as a value: ``bhand``, ``hand(a)``."""

    arm: str
