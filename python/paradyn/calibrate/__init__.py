"""The robot as built: its geometry calibrated from measured poses
(docs/calibration.md).

- :class:`Geometry`: each leg kind's geometric parameters, as the config
  holds them, and the robot a set of values makes;
- :func:`calibrate`: from measured strokes and poses to the calibrated
  geometry, with its standard deviations and what the measurements cannot
  determine (the implicit-loop method, Wampler, Hollerbach and Arai 1995);
- :func:`calibration_poses`: poses that determine the parameters well;
- :func:`accuracy`: the forward kinematics' pose error on validation poses.
"""


from ..lazy import lazy_exports

_EXPORTS = {  # name -> the submodule that defines it
    "Calibration": ".calibration",
    "Geometry": ".geometry",
    "Noise": ".fit",
    "PoseMeasurements": ".measurements",
    "calibrate": ".calibration",
    "read_pose_measurements": ".measurements",
    "write_pose_measurements": ".measurements",
}
__all__ = list(_EXPORTS)
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
