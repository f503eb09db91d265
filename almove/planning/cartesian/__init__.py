"""Cartesian motion: the tool on a geometric path (lines, arcs, corner blends), one time law
along it, joint values by inverse kinematics at every sample (docs/motion.md)."""

from .geometry import Pose
from .planner import CartesianRequest, plan_cartesian_motion

__all__ = ["CartesianRequest", "Pose", "plan_cartesian_motion"]
