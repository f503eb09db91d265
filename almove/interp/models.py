"""The model catalog: the built-in models and the URDF files a program names.

:class:`ModelCatalog` answers the checker's questions (how many joints, which are prismatic,
which parameters) from :mod:`almove.kinematics.catalog` alone, and builds
:class:`~almove.kinematics.model.ArmModel` objects for the interpreter, with the limits an
``arm`` declaration overrides. Pinocchio is imported only when a model is built or a URDF file
is read, so that ``almove check`` of a program with built-in arms never loads it.
"""

from __future__ import annotations

import difflib
import math
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING

from ..errors import ArmParameterError, JointLimitError, ModelError, Span
from ..kinematics.catalog import BUILTIN_MODELS, JointType
from ..lang.arms import ModelInfo
from ..values.dimension import ANGLE, LENGTH

if TYPE_CHECKING:
    import numpy as np

    from ..kinematics.model import ArmModel


def joint_dimensions(types: tuple[JointType, ...]) -> tuple:
    """Each joint's dimension: an angle for a revolute joint, a length for a prismatic one."""
    return tuple(ANGLE if t is JointType.REVOLUTE else LENGTH for t in types)


class ModelCatalog:
    """The built-in models and the URDF files a program names (each file loaded once)."""

    def __init__(self) -> None:
        self._urdf: dict[tuple[str, str | None], ArmModel] = {}

    def names(self) -> list[str]:
        return list(BUILTIN_MODELS)

    def describe(self, model: str, urdf: tuple[str, str | None] | None = None,
                 span: Span | None = None) -> ModelInfo:
        """What the checker needs to know of a model; a model that does not exist, or a URDF
        file that does not load, is a ModelError at ``span`` (where the program names it)."""
        if urdf is not None:
            try:
                arm = self.urdf(*urdf)
            except ModelError as e:
                raise ModelError(e.message, span, hint=e.hint) from e
            return ModelInfo(arm.name, joint_dimensions(arm.joint_types), {})
        definition = BUILTIN_MODELS.get(model)
        if definition is None:
            close = difflib.get_close_matches(model, list(BUILTIN_MODELS), n=1, cutoff=0.7)
            raise ModelError(f"there is no model '{model}'", span,
                             hint=(f"did you mean '{close[0]}'? " if close else "") +
                                  "the built-in models are " + ", ".join(BUILTIN_MODELS) +
                                  ", or urdf(\"file.urdf\", tip = \"frame\")")
        return ModelInfo(model, joint_dimensions(definition.joint_types),
                         {p.name: p.dimension for p in definition.parameters})

    def urdf(self, path: str, tip: str | None) -> ArmModel:
        from ..kinematics.urdf import load_urdf

        key = (str(Path(path).resolve()), tip)
        if key not in self._urdf:
            self._urdf[key] = load_urdf(path, tip)
        return self._urdf[key]

    def build(self, model: str, urdf: tuple[str, str | None] | None, params: dict[str, float],
              limits: dict[str, np.ndarray], arm_name: str = "", span: Span | None = None) -> ArmModel:
        """The model with its parameters and limits; a parameter out of its range is an
        ArmParameterError, and limits that contradict each other a JointLimitError, at ``span``
        (the declaration's parameters)."""
        from ..kinematics.builtin import build_model

        for name, value in params.items():
            if not (value > 0 and math.isfinite(value)):
                raise ArmParameterError(f"the parameter '{name}' of {arm_name or model} must be positive "
                                        f"and finite, not {value:.9g} m", span)
        arm = self.urdf(*urdf) if urdf is not None else build_model(model, params)
        if "hand_max" in params:
            arm = replace(arm, hand_max=params["hand_max"])
        if limits:
            arm = arm.with_limits(**limits)
        _check_limits(arm, arm_name or arm.name, span)
        return arm


def _check_limits(arm: ArmModel, name: str, span: Span | None) -> None:
    for j in range(arm.dof):
        unit = arm.unit_of(j)
        if not arm.qmin[j] <= arm.qmax[j]:
            raise JointLimitError(f"joint {j + 1} of {name}: qmin ({arm.qmin[j]:.9g} {unit}) is above "
                                  f"qmax ({arm.qmax[j]:.9g} {unit})", span, joint=j, value=arm.qmin[j],
                                  bound=arm.qmax[j], hint="the lower limit comes first: qmin <= qmax")
        for limit in ("vmax", "amax"):
            value = getattr(arm, limit)[j]
            if not (value > 0 and math.isfinite(value)):
                per = "/s" if limit == "vmax" else "/s^2"
                raise JointLimitError(f"joint {j + 1} of {name}: {limit} must be positive and finite, "
                                      f"not {value:.9g} {unit}{per}", span, joint=j, value=value)
