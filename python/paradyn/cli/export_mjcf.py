"""``paradyn export-mjcf``: the robot as a MuJoCo model (MJCF), one XML file."""

from ..errors import ConfigError
from ..io.atomic import atomic_write
from .common import FORMATTER, add_config_argument, load, make_folder, output_file, written

DEFAULT_MODEL = "robot.xml"

_EXPORT_DESCRIPTION = """\
Write the robot of CONFIG (default: the paper's example) as a MuJoCo model:
the passive chain and each leg as a tree of bodies, with paradyn's masses
and inertias, each ball joint closed by an equality constraint (connect),
and one motor per leg, named after it, on its actuated prismatic joint
(gear 1, unlimited): its control is the leg's actuator force in N, as
paradyn computes it; a leg's friction is its joint's damping (viscous) and
frictionloss (Coulomb). The chain's joints are named by the coordinates, with
qpos = q - home: every joint's zero is the home pose. Options: gravity, RK4,
a time step of 0.1 ms, no contacts.
"""


def add_command(commands):
    """Add ``export-mjcf`` to the sub-commands of ``paradyn``."""
    export = commands.add_parser("export-mjcf", help="write the robot as a MuJoCo model (MJCF)",
                                 description=_EXPORT_DESCRIPTION, formatter_class=FORMATTER)
    add_config_argument(export)
    export.add_argument("--out", metavar="FILE", default=DEFAULT_MODEL,
                        help=f"MJCF file to write (default: {DEFAULT_MODEL})")
    export.set_defaults(command=export_command)


def export_command(args) -> int:
    """``paradyn export-mjcf``: the MJCF model of the config's robot, written whole or not at all."""
    from ..export.mjcf import mjcf
    out = output_file(args.out, ".xml", "an")
    setup = load(args.config)
    try:
        text = mjcf(setup.robot, title=f"paradyn: {setup.what}")
    except ConfigError as error:
        raise ConfigError(f"{setup.what}: {error}") from None
    make_folder(out.parent, f"--out {out}")

    def write():
        with atomic_write(out) as file:
            file.write(text)

    written(write)
    print(f"wrote {out}")
    return 0
