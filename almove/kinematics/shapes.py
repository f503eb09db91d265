"""Link shapes of the built-in arms: what the viewer draws (and, later, what collision checks
use), as capsules, cylinders and boxes on the arm's bodies (docs/robots.md, "Link geometry").

The PUMA 560, UR5, Panda and Stanford arm have shapes sized to the real arms (link radii,
pedestals, joint housings, the Stanford arm's boom as long as its travel), written here in the
base frame with every joint at 0 (where the DH tables put each joint: see the comment of each
arm) and placed on the bodies by :func:`placed`. Other arms get sticks and housings read off
their joints (:func:`segments_of`).
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from .model import HandShape, Paint, Segment, Shape, segments_of

CAPSULE, CYLINDER, BOX = Shape.CAPSULE, Shape.CYLINDER, Shape.BOX
LINK, JOINT, BASE = Paint.LINK, Paint.JOINT, Paint.BASE

#: (body, start, end, radius, shape, paint), start and end in the base frame at q = 0 [m]
Solid = tuple[int, tuple[float, float, float], tuple[float, float, float], float, Shape, Paint]


def _s(body: int, start, end, radius: float, shape: Shape = CAPSULE, paint: Paint = LINK) -> Solid:
    return (body, tuple(map(float, start)), tuple(map(float, end)), float(radius), shape, paint)


def placed(model: pin.Model, solids: list[Solid]) -> tuple[Segment, ...]:
    """Solids given in the base frame with every joint at 0, each moving with the body of its
    joint, as Segments in their joints' frames."""
    data = model.createData()
    pin.forwardKinematics(model, data, np.zeros(model.nq))
    out = []
    for body, start, end, radius, shape, paint in solids:
        to_body = data.oMi[body].inverse()
        out.append(Segment(body, tuple(map(float, to_body.act(np.array(start)))),
                           tuple(map(float, to_body.act(np.array(end)))), radius, shape, paint))
    return tuple(out)


# The PUMA 560 (RTB's DH, d1 including the pedestal) at q = 0: joint 2 at (0, 0, 0.672) about -y,
# the upper arm along +x to the elbow (0.432, 0, 0.672), the forearm 0.150 m along -y from the
# upper arm's plane, straight up to the wrist centre (0.452, -0.150, 1.104), where joints 4-6
# and the tool point are. The upper arm is drawn beside the trunk (any offset along joint 2's
# axis rides with it), the forearm inside it, as on the real arm.
def _puma560() -> list[Solid]:
    wx, wy, wz = 0.4521, -0.15005, 1.10363
    return [
        _s(0, (0, 0, 0), (0, 0, 0.03), 0.17, CYLINDER, BASE),  # the pedestal's foot
        _s(0, (0, 0, 0.03), (0, 0, 0.50), 0.10, CYLINDER, BASE),  # the pedestal: a column
        _s(1, (0, 0, 0.50), (0, 0, 0.76), 0.10, CYLINDER),  # the trunk (joint 1)
        _s(1, (0, -0.06, 0.672), (0, -0.20, 0.672), 0.085, CYLINDER, JOINT),  # shoulder motor
        _s(2, (0, -0.20, 0.672), (0, -0.31, 0.672), 0.10, CYLINDER),  # the upper arm's hub
        _s(2, (0, -0.255, 0.672), (0.4318, -0.255, 0.672), 0.06),  # the upper arm
        _s(2, (0.4318, -0.20, 0.672), (0.4318, -0.31, 0.672), 0.07, CYLINDER),  # elbow end
        _s(3, (0.4318, -0.20, 0.672), (0.4318, -0.105, 0.672), 0.055, CYLINDER, JOINT),  # elbow
        _s(3, (wx, wy, 0.60), (wx, wy, 1.00), 0.045),  # the forearm
        _s(4, (wx, wy, 1.00), (wx, wy, 1.07), 0.04, CYLINDER),  # wrist roll (joint 4)
        _s(4, (wx, wy - 0.04, wz), (wx, wy + 0.04, wz), 0.032, CYLINDER, JOINT),  # joint 5
        _s(5, (wx, wy, wz), (wx, wy, wz + 0.045), 0.027, CYLINDER),  # joint 6
        _s(6, (wx, wy, wz + 0.045), (wx, wy, wz + 0.056), 0.032, CYLINDER, JOINT),  # the flange
    ]


# The UR5 (RTB's DH) at q = 0: stretched out along -x at the shoulder's height 0.089 m, joint 2
# about -y, elbow at x = -0.425, wrist 1 at -0.817; wrist 2 0.109 m along -y (about -z), wrist 3
# 0.095 m below it (about -y), the tool point on the flange 0.082 m further along -y. The
# upper arm and forearm tubes are offset along the shoulder axis as on the real arm (0.136 and
# 0.016 m), which the DH table leaves out.
def _ur5() -> list[Solid]:
    x3, x4, z = -0.425, -0.81725, 0.089459
    y5, z6, y7 = -0.10915, 0.089459 - 0.09465, -0.10915 - 0.0823
    return [
        _s(0, (0, 0, 0), (0, 0, 0.045), 0.075, CYLINDER, BASE),  # the base
        _s(1, (0, 0, 0.045), (0, 0, 0.14), 0.06, CYLINDER, JOINT),  # joint 1
        _s(1, (0, 0.065, z), (0, -0.085, z), 0.06, CYLINDER, JOINT),  # joint 2 (shoulder)
        _s(2, (0, -0.085, z), (0, -0.19, z), 0.06, CYLINDER, JOINT),
        _s(2, (0, -0.13585, z), (x3, -0.13585, z), 0.045, CYLINDER),  # the upper arm
        _s(2, (x3, -0.19, z), (x3, -0.085, z), 0.05, CYLINDER, JOINT),  # joint 3 (elbow)
        _s(3, (x3, -0.085, z), (x3, 0.03, z), 0.05, CYLINDER, JOINT),
        _s(3, (x3, -0.01615, z), (x4, -0.01615, z), 0.038, CYLINDER),  # the forearm
        _s(3, (x4, 0.03, z), (x4, -0.06, z), 0.045, CYLINDER, JOINT),  # joint 4 (wrist 1)
        _s(4, (x4, -0.06, z), (x4, y5, z), 0.045, CYLINDER, JOINT),
        _s(4, (x4, y5, z + 0.05), (x4, y5, z - 0.045), 0.045, CYLINDER, JOINT),  # joint 5
        _s(5, (x4, y5 + 0.05, z6), (x4, y7 + 0.0125, z6), 0.045, CYLINDER, JOINT),  # joint 6
        _s(6, (x4, y7 + 0.0125, z6), (x4, y7, z6), 0.032, CYLINDER),  # the flange
    ]


# The Panda (RTB's modified DH) at q = 0: standing straight up, joints 2-3 at z = 0.333 m,
# joint 4 at (0.0825, 0, 0.649), joints 5-6 back on the axis, joint 6 at z = 1.033, joint 7 at
# (0.088, 0, 1.033) pointing down, the flange 0.107 m below it and the tool point 0.103 m
# further (the Franka hand's fingertips).
def _panda() -> list[Solid]:
    return [
        _s(0, (0, 0, 0), (0, 0, 0.14), 0.08, CYLINDER, BASE),  # link 0
        _s(1, (0, 0, 0.14), (0, 0, 0.28), 0.06),  # link 1
        _s(1, (0, 0.065, 0.333), (0, -0.065, 0.333), 0.06, CYLINDER, JOINT),  # joint 2
        _s(2, (0, 0, 0.333), (0, 0, 0.46), 0.06),  # link 2
        _s(3, (0, 0, 0.46), (0, 0, 0.60), 0.06),  # link 3
        _s(3, (0, 0, 0.60), (0.0825, 0, 0.649), 0.055),
        _s(3, (0.0825, 0.065, 0.649), (0.0825, -0.065, 0.649), 0.055, CYLINDER, JOINT),  # joint 4
        _s(4, (0.0825, 0, 0.649), (0, 0, 0.72), 0.055),  # link 4
        _s(5, (0, 0, 0.72), (0, 0, 1.033), 0.055),  # link 5, the forearm
        _s(5, (0, 0.06, 1.033), (0, -0.06, 1.033), 0.055, CYLINDER, JOINT),  # joint 6
        _s(6, (0, 0, 1.033), (0.088, 0, 1.033), 0.05),  # link 6
        _s(6, (0.088, 0, 1.075), (0.088, 0, 0.98), 0.045, CYLINDER, JOINT),  # joint 7
        _s(7, (0.088, 0, 0.98), (0.088, 0, 0.926), 0.04, CYLINDER),  # the flange
    ]


# The Stanford arm (RTB's DH) at q = 0: joint 2 at (0, 0, 0.412) about +y, the boom 0.154 m
# along y from it, along +z; the prismatic joint 3 slides the boom, the wrist (joints 4-6 and
# the tool point) at its end, q3 (0.30-1.27 m) from the shoulder: at q = 0 it would be at
# (0, 0.134, 0.412). The boom is drawn in full, a square tube that slides through a sleeve on
# the shoulder and, as on the real arm, reaches out behind it when drawn in.
STANFORD_SLEEVE = (-0.12, 0.24)  # [m] along the boom from the shoulder (the wrist comes no nearer than 0.30)
STANFORD_BOOM = 1.27 - STANFORD_SLEEVE[1] + 0.03  # [m]: still in the sleeve at full travel


def _stanford_arm() -> list[Solid]:
    y, z = 0.154, 0.412
    wy = 0.154 - 0.0203
    return [
        _s(0, (0, 0, 0), (0, 0, 0.03), 0.16, CYLINDER, BASE),  # foot
        _s(0, (0, 0, 0.03), (0, 0, 0.30), 0.09, CYLINDER, BASE),  # pedestal
        _s(1, (0, 0, 0.30), (0, 0, 0.47), 0.09, CYLINDER),  # the turret (joint 1)
        _s(1, (0, 0, z), (0, 0.09, z), 0.075, CYLINDER, JOINT),  # joint 2
        _s(2, (0, 0.09, z), (0, 0.21, z), 0.08, CYLINDER),  # the shoulder
        _s(2, (0, y, z + STANFORD_SLEEVE[0]), (0, y, z + STANFORD_SLEEVE[1]), 0.05, BOX),  # sleeve
        _s(3, (0, y, z - 0.045), (0, y, z - STANFORD_BOOM), 0.032, BOX),  # the boom
        _s(4, (0, wy, z - 0.05), (0, wy, z - 0.015), 0.036, CYLINDER, JOINT),  # joint 4
        _s(4, (-0.035, wy, z), (0.035, wy, z), 0.028, CYLINDER, JOINT),  # joint 5
        _s(5, (0, wy, z), (0, wy, z + 0.04), 0.024, CYLINDER),  # joint 6
        _s(6, (0, wy, z + 0.04), (0, wy, z + 0.05), 0.03, CYLINDER, JOINT),  # the flange
    ]


_SOLIDS = {"puma560": _puma560, "ur5": _ur5, "panda": _panda, "stanford_arm": _stanford_arm}

#: The hands, in the tool frame: the Franka hand's own sizes on the Panda (the tool point
#: between its fingertips); fingers from the flange on the others, whose tool point is the
#: wrist centre (PUMA, Stanford arm) or the flange (UR5).
HANDS = {
    "puma560": HandShape(tip=0.12, finger_length=0.064, palm_depth=0.0),
    "stanford_arm": HandShape(tip=0.11, finger_length=0.06, palm_depth=0.0),
    "ur5": HandShape(tip=0.07, finger_length=0.07, palm_depth=0.012),
    "panda": HandShape(tip=0.005, finger_length=0.05, finger_width=0.022, finger_thickness=0.014,
                       palm_depth=0.0584, palm_width=0.2),
}


def builtin_shapes(name: str, model: pin.Model, radius: float) -> tuple[Segment, ...]:
    """The link shapes of built-in model ``name``: its own where it has them, else read off
    its joints with links of ``radius`` [m]."""
    if name in _SOLIDS:
        return placed(model, _SOLIDS[name]())
    return segments_of(model, radius)


def builtin_hand(name: str) -> HandShape:
    return HANDS.get(name, HandShape())
