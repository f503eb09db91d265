"""Cartesian motion: the tool on a geometric path (lines, arcs, corner blends), one time law
along it, joint values by inverse kinematics at every sample (docs/motion.md)."""

from .old import *  # noqa: F401,F403
from .old import CartesianRequest, Pose, plan_cartesian_motion  # noqa: F401
