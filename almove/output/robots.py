"""``almove robots``: every built-in model with its joints, limits and home pose."""

from __future__ import annotations

import math

from ..kinematics.builtin import build_model
from ..kinematics.catalog import BUILTIN_MODELS, JointType
from ..kinematics.model import ArmModel, TaskSpace

_TASK = {TaskSpace.POSE: "frame targets set the whole tool pose",
         TaskSpace.POSITION: "frame targets set the tool position",
         TaskSpace.PLANAR: "frame targets set the tool's x and y"}


def _angle_or_length(value: float, kind: JointType, per: str = "") -> str:
    if kind is JointType.REVOLUTE:
        return f"{math.degrees(value):.6g} deg{per}"
    return f"{value:.6g} m{per}"


def describe_model(arm: ArmModel, parameters: str = "") -> str:
    ik = "closed form, every branch" if arm.closed_form else "damped least squares"
    lines = [f"{arm.name}: {arm.description}",
             f"  {arm.dof} joint{'s' if arm.dof != 1 else ''}; {_TASK[arm.task_space]}; inverse kinematics: {ik}; "
             f"hand opens to {arm.hand_max:.6g} m{parameters}"]
    header = ("joint", "type", "qmin", "qmax", "vmax", "amax", "home")
    rows = [header]
    for j, kind in enumerate(arm.joint_types):
        rows.append((arm.joint_names[j], kind.value,
                     _angle_or_length(arm.qmin[j], kind), _angle_or_length(arm.qmax[j], kind),
                     _angle_or_length(arm.vmax[j], kind, "/s"), _angle_or_length(arm.amax[j], kind, "/s^2"),
                     _angle_or_length(arm.home[j], kind)))
    widths = [max(len(r[i]) for r in rows) for i in range(len(header))]
    for row in rows:
        lines.append("  " + "  ".join(cell.ljust(w) for cell, w in zip(row, widths)).rstrip())
    return "\n".join(lines) + "\n"


def describe_robots() -> str:
    parts = []
    for name, definition in BUILTIN_MODELS.items():
        params = "".join(f"; {p.name} = {p.default:.6g} m ({p.doc})" for p in definition.parameters)
        parts.append(describe_model(build_model(name), params))
    return "\n".join(parts)
