"""The well: trajectory (minimum curvature), hole geometry, torque and drag, inclined buckling."""

from .hole import hole_diameter, open_hole_diameter, wall_friction
from .survey_io import path_or_vertical, read_survey_file, trajectory
from .trajectory import PathPoints, Trajectory

__all__ = [
    "PathPoints",
    "Trajectory",
    "hole_diameter",
    "open_hole_diameter",
    "path_or_vertical",
    "read_survey_file",
    "trajectory",
    "wall_friction",
]
