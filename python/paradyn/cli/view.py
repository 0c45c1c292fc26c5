"""``paradyn view``: the robot live in the browser, its motion played and any pose at a slider's reach."""

import signal
import threading

from ..io.motion_csv import read_motion_csv
from .common import FORMATTER, add_config_argument, load

_DESCRIPTION = """\
Serve a live 3-D view of the robot of CONFIG (default: the paper's example)
to the browser (docs/getting-started.md): the robot drawn as by 'paradyn
draw', its legs coloured by their actuator forces; play, pause and scrub
its motion (the config's trajectory, or --motion FILE); a slider per
coordinate that moves it to any pose and holds it still there, with the
strokes, the forces, the singularity measure and the config's limits
broken at that pose beside it. Open the address it prints; nothing is
fetched from the internet. Ctrl-C stops it.
"""


def add_command(commands):
    """Add ``view`` to the sub-commands of ``paradyn``."""
    command = commands.add_parser("view", help="a live 3-D view of the robot in the browser",
                                  description=_DESCRIPTION, formatter_class=FORMATTER)
    add_config_argument(command)
    command.add_argument("--motion", metavar="FILE", help="a motion CSV file to play (default: the config's)")
    command.add_argument("--host", default="127.0.0.1",
                         help="the address to serve on (default 127.0.0.1: this machine only; 0.0.0.0: every network)")
    command.add_argument("--port", type=int, default=8080, help="the port (default 8080; the next free one if taken)")
    command.set_defaults(command=view_command)


def view_command(args) -> int:
    """``paradyn view``: serve until interrupted (Ctrl-C, SIGINT), then stop cleanly."""
    from ..viz.view import RobotView, viser

    viser()  # before any work: its absence is not the config's fault
    setup = load(args.config)
    if args.motion is None:
        source = setup.motion_source()
        motion, description = source.whole(), source.description
    else:
        motion, description = read_motion_csv(args.motion, setup.robot.coordinates), f"motion file {args.motion}"
    view = RobotView(setup.robot, motion, limits=setup.config.limits, title=f"{setup.what}, {description}",
                     host=args.host, port=args.port)
    try:  # a Ctrl-C as soon as the address shows stops cleanly too
        print(f"paradyn view: {setup.what}, {description}: open {view.url} (Ctrl-C stops)", flush=True)
        threading.Event().wait()
    except KeyboardInterrupt:
        signal.signal(signal.SIGINT, signal.SIG_IGN)  # a second Ctrl-C does not cut the stop short
    finally:
        view.close()
    print("paradyn view: stopped")
    return 0
