"""The robot as built: its dynamics identified from measurements
(docs/identification.md).

- :func:`base_parameters`: which combinations of the inertial and friction
  parameters (:attr:`paradyn.Robot.inertial_parameters`) the forces
  determine (Gautier 1990);
- :func:`excitation`: a periodic motion that determines them well (Swevers
  et al. 1997);
- :func:`identify`: from a measured run to the parameters, with their
  standard deviations, and a physically consistent robot that has them;
- :func:`measured_run`: a rehearsal, the robot as built run in MuJoCo and
  measured.
"""


from ..lazy import lazy_exports

_EXPORTS = {  # name -> the submodule that defines it
    "BaseParameters": ".base",
    "Excitation": ".excitation_design",
    "Identification": ".estimate",
    "Measurements": ".measurements",
    "base_parameters": ".base",
    "excitation": ".excitation_design",
    "filtered": ".measurements",
    "identify": ".estimate",
    "measured_run": ".rehearsal",
    "read_measurements": ".measurements",
    "state_samples": ".base",
    "write_measurements": ".measurements",
}
__all__ = list(_EXPORTS)
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
