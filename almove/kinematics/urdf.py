"""Arms from URDF files: ``urdf("robot.urdf", tip = "tool0")``.

Pinocchio parses the file; the tool is the frame named by ``tip`` (default: the last frame of
the model). Joint position and velocity limits come from the URDF's ``<limit>`` elements; URDF
has no acceleration limits, so each joint gets ``DEFAULT_ACCELERATION`` until the arm
declaration overrides ``amax``. Revolute and prismatic joints (about any axis) are supported;
continuous joints (no limits) and floating bases are not.
"""

from __future__ import annotations

import contextlib
import os
import sys
from pathlib import Path
from xml.etree import ElementTree

import numpy as np
import pinocchio as pin

from ..errors import ModelError
from .builtin import HAND_MAX
from .catalog import JointType
from .model import ArmModel, TaskSpace, segments_of

DEFAULT_ACCELERATION = 10.0  # [rad/s^2] or [m/s^2]


@contextlib.contextmanager
def _quiet_stderr():
    """Pinocchio's URDF parser prints its own complaints on file descriptor 2; almove reports
    the error itself."""
    try:
        fd = sys.stderr.fileno()
    except (AttributeError, OSError, ValueError):
        yield
        return
    sys.stderr.flush()
    saved = os.dup(fd)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, fd)
        yield
    finally:
        os.dup2(saved, fd)
        os.close(saved)
        os.close(devnull)


def _joint_type(joint: pin.JointModel, name: str, path: str) -> JointType:
    kind = joint.shortname()
    if kind.startswith("JointModelRUB") or "Unbounded" in kind or joint.nq != joint.nv:
        raise ModelError(f"joint '{name}' of {path} is continuous (unbounded); almove needs joint "
                         "limits", hint="declare it as a revolute joint with <limit lower=... upper=...>")
    if kind.startswith("JointModelR"):
        return JointType.REVOLUTE
    if kind.startswith("JointModelP") and not kind.startswith("JointModelPlanar"):
        return JointType.PRISMATIC
    raise ModelError(f"joint '{name}' of {path} is a {kind.removeprefix('JointModel')} joint; "
                     "almove supports revolute and prismatic joints")


def load_urdf(path: str | Path, tip: str | None = None) -> ArmModel:
    """The arm described by the URDF file at ``path``, its tool at the frame ``tip``."""
    path = Path(path)
    if not path.is_file():
        raise ModelError(f"no URDF file at '{path}'", hint="the path is relative to the program's directory")
    try:
        root = ElementTree.parse(path).getroot()
    except (ElementTree.ParseError, UnicodeDecodeError) as e:
        raise ModelError(f"'{path}' is not a URDF file: it is not XML ({e})") from None
    if root.tag != "robot":
        raise ModelError(f"'{path}' is not a URDF file: its root element is <{root.tag}>, not <robot>")
    try:
        with _quiet_stderr():
            model = pin.buildModelFromUrdf(str(path))
    except (RuntimeError, ValueError) as e:
        raise ModelError(f"'{path}' is not a URDF file almove can read: {str(e).strip()[:200]}") from None
    if model.nq == 0:
        raise ModelError(f"'{path}' has no movable joints")
    types = tuple(_joint_type(model.joints[j], model.names[j], str(path)) for j in range(1, model.njoints))
    names = [f.name for f in model.frames]
    tip = tip or model.frames[len(model.frames) - 1].name
    if tip not in names:
        raise ModelError(f"'{path}' has no frame named '{tip}'",
                         hint="frames: " + ", ".join(n for n in names if n != "universe"))
    frame = model.frames[model.getFrameId(tip)]
    model.addFrame(pin.Frame("tool", frame.parentJoint, frame.placement, pin.FrameType.OP_FRAME))
    qmin, qmax = np.array(model.lowerPositionLimit), np.array(model.upperPositionLimit)
    vmax = np.array(model.velocityLimit)
    home = np.clip(np.zeros(model.nq), qmin, qmax)
    return ArmModel(name=path.stem, description=f"from {path.name}, tool at '{tip}'", pin_model=model,
                    joint_types=types, qmin=qmin, qmax=qmax, vmax=vmax,
                    amax=np.full(model.nq, DEFAULT_ACCELERATION), home=home,
                    task_space=TaskSpace.POSE if model.nq >= 6 else TaskSpace.POSITION,
                    hand_max=HAND_MAX, geometry=segments_of(model, 0.03),
                    joint_names=tuple(model.names[j] for j in range(1, model.njoints)))
