"""User-facing errors of paradyn.

Every error raised for bad user input derives from :class:`ParadynError` and
its ``str()`` is a single line that says where the problem is (file, line,
key) and what was expected, so a command-line front end can print it as is
instead of a traceback.
"""


class ParadynError(Exception):
    """Base of paradyn's user-facing errors; ``str()`` is one line."""


class ConfigError(ParadynError, ValueError):
    """A bad configuration file, key or value.

    The message starts with the file path and names the dotted TOML key,
    e.g. ``config.toml: cylinder.mass: expected a number, got string "abc"``.
    """


class MotionError(ParadynError, ValueError):
    """A bad motion: a malformed CSV file or inconsistent arrays.

    The message names the file and line (or the array) and, where relevant,
    the column and the time of the offending sample.
    """


class PoseError(ParadynError, ValueError):
    """A pose the legs cannot take: a degenerate leg axis, a singular Hooke
    joint or a singular Jacobian. The message names the sample's time and,
    where one is at fault, the leg, e.g.
    ``t = 1.5 s (sample 150), leg B: Hooke joint singular (...)``.
    """


class SingularityError(PoseError):
    """A singular pose: the singularity measure of the Jacobian or of a leg's
    Hooke-joint system above ``limits.singularity_condition``. The message
    names the sample's time, the leg if one is at fault, and the measure, e.g.
    ``t = 1.5 s (sample 150): Jacobian singular (strokes do not fix the
    platform): singularity measure 4.9e+10 above limits.singularity_condition 1e+08``.
    """


class LimitError(ParadynError, ValueError):
    """A sample past a joint limit of the ``[limits]`` table, naming the
    sample's time, the leg, the joint, the value and the limit, e.g.
    ``t = 1.2 s (sample 120), leg B: stroke 0.352 m above limits.stroke_max = 0.3 m``.
    """


def from_status(status, message: str) -> PoseError:
    """The error for a pose the core could not evaluate, by its status.

    Parameters
    ----------
    status : int or str
        The core's status: its code (the batches' ``status`` arrays) or its
        name (``"singular_jacobian"``, as a failure names it).
    message : str
        The error's one line.

    Returns
    -------
    SingularityError for a singular pose, PoseError for any other.
    """
    from . import _core  # the core, when an error is made: errors.py is imported by everything

    code = _core.STATUS_CODES[status] if isinstance(status, str) else int(status)
    return (SingularityError if code in _core.SINGULAR_STATUSES else PoseError)(message)
