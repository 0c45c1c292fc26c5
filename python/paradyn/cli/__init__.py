"""The ``paradyn`` command: one module per sub-command, the set-up they share
in :mod:`paradyn.cli.common`.

Every failure caused by the input is printed as one line
``paradyn: error: <message>`` with exit code 2, and writes nothing.
"""

import os
import sys

from .. import __version__
from ..errors import ParadynError
from . import (animate, calibrate, calibration_poses, draw, excite, export_mjcf, fk, identify, report, run, simulate, size,
               study, view, workspace)
from .common import EPILOG, FORMATTER, Parser, UsageError

_DESCRIPTION = """\
Inverse kinematics and dynamics of parallel robots whose platform is held by
a passive chain of revolute and prismatic joints (its joint coordinates q
are the robot's coordinates) and by as many actuated legs, each UPS (Hooke
joint, actuated prismatic joint, ball joint), PUS (actuated slider, Hooke
joint, rod, ball joint) or RUS (motor turning a crank, Hooke joint, rod,
ball joint; its stroke a crank angle in rad, its force a torque in N m): the
Gough-Stewart platform, the Tricept, the Hexaglide, the 6-RUS motion
platform, the Delta robot, and the 3-DOF robot with prismatic actuators of D. Zhang and
St. Staicu ("Dynamics analysis of the 3-DOF parallel robot with prismatic
actuators"), one member of the family. Given a motion of q, paradyn
computes at every instant each actuator's stroke, stroke rate and
acceleration, the Hooke joint angles, the Jacobian and its singularity
measure, and the forces and powers the actuators must deliver (method of
virtual powers, eq. (19)-(21); Newton-Euler with every joint reaction);
it simulates the robot under given forces or a controller, and writes it
as a MuJoCo model.

"paradyn run" alone evaluates the paper's example (section 4, the motion of
eq. (5)) and writes results.csv (every quantity at every sample), power.png
(the paper's Figs. 3-5), force.png and stroke.png into ./paradyn-out; a TOML
config file describes another robot or trajectory: the paper's robot in its
own keys, or any member with [[chain]] and [[leg]] tables (the presets in
examples/: gough_stewart.toml, tricept.toml, hexaglide.toml,
pus3_paper_leg.toml).
"""

_COMMANDS = (run, view, fk, workspace, simulate, size, excite, identify, calibration_poses, calibrate, report, draw,
             animate, export_mjcf, study)  # in the order of the help


def main(argv=None) -> int:
    """Run the ``paradyn`` command.

    Parameters
    ----------
    argv : list of str, optional
        The arguments after the command name; default ``sys.argv[1:]``.

    Returns
    -------
    int
        Exit code: 0 on success, 2 on bad input (after printing one line
        ``paradyn: error: <message>`` to stderr), 130 when interrupted.
    """
    parser = _parser()
    try:
        args = parser.parse_args(argv)
        args.command(args)
    except SystemExit as done:  # --help and --version
        return done.code or 0
    except (UsageError, ParadynError) as error:
        print(f"paradyn: error: {error}", file=sys.stderr)
        return 2
    except MemoryError:
        print("paradyn: error: out of memory (too many samples?)", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("paradyn: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        # The reader of stdout went away (paradyn run | head): not an error of
        # ours; keep Python from complaining again when it flushes at exit.
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 141
    return 0


def _parser():
    parser = Parser(prog="paradyn", description=_DESCRIPTION, epilog=EPILOG, formatter_class=FORMATTER)
    parser.add_argument("--version", action="version", version=f"paradyn {__version__}")
    commands = parser.add_subparsers(title="commands", metavar="COMMAND", required=True)
    for command in _COMMANDS:
        command.add_command(commands)
    return parser
