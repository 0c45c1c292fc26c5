"""paradyn: kinematics and dynamics of parallel robots with a passive chain
and UPS, PUS or RUS legs (the Gough-Stewart platform, the Tricept, the
Hexaglide, the 6-RUS motion platform, the Delta robot, and the 3-DOF robot
with prismatic actuators of Zhang & Staicu).

Give the robot's dimensions and masses and a motion of its coordinates; get,
at every instant, every joint's position, velocity and acceleration, the
Jacobian, the singularity measure, and each actuator's stroke, force and
power.
"""

from .errors import ConfigError, LimitError, MotionError, ParadynError, PoseError, SingularityError
from .limits import Limits, default_limits
from .io.config import Config, config_from_document, load_config
from .io.motion_csv import read_motion_csv
from .mechanism import Mechanism
from .motion import Motion, cosine_motion, motion_from_arrays
from .robot import METHODS, OUTPUTS, REACTIONS, Results, Robot
from .assembly import assembly_modes
from .forward import forward_kinematics, forward_rates
from .workspace import workspace_map

__version__ = "0.1.0"

__all__ = [
    "METHODS",
    "OUTPUTS",
    "REACTIONS",
    "Config",
    "ConfigError",
    "LimitError",
    "Limits",
    "Mechanism",
    "Motion",
    "MotionError",
    "ParadynError",
    "PoseError",
    "Results",
    "Robot",
    "SingularityError",
    "assembly_modes",
    "config_from_document",
    "cosine_motion",
    "default_limits",
    "forward_kinematics",
    "forward_rates",
    "load_config",
    "motion_from_arrays",
    "read_motion_csv",
    "workspace_map",
]
