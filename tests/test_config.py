"""Tests of paradyn.io.config: defaults, parsing, and one-line errors."""

import math
import os
import pathlib

import numpy as np
import pytest

from paradyn import _core, schema
from paradyn.errors import ConfigError, ParadynError
from paradyn.io.config import Config, Trajectory, load_config
from paradyn.limits import Limits
from paradyn.schema import ROBOT_KEYS

PAPER_EXAMPLE = """\
gravity = 9.81
[geometry]
platform_edge = 0.75
passive_link_length = 0.65
cylinder_length = 1.2
piston_length = 1.25
cylinder_offset = 0.25
base_offset = 0.1
[passive_link]
mass = 1.0
[cylinder]
mass = 2.5
[piston]
mass = 1.5
[platform]
mass = 5.0
[trajectory]
kind = "cosine"
z_amplitude = 0.1
alpha1_amplitude = 0.2617993877991494
alpha2_amplitude = 0.17453292519943295
period = 3.0
duration = 3.0
samples = 301
"""

EVERY_ROBOT_KEY = """\
gravity = 9.8
[geometry]
platform_edge = 0.8
passive_link_length = 0.6
cylinder_length = 1.1
piston_length = 1.2
cylinder_offset = 0.2
base_offset = 0.15
base_radius = 1.8
[passive_link]
mass = 1
[cylinder]
mass = 2
com = 0.5
inertia_transverse = 0.3
inertia_axial = 0.01
[piston]
mass = 1.25
com = 0.6
inertia_transverse = 0.2
inertia_axial = 0
[platform]
mass = 4
com = [0.01, -0.02, 0.03]
inertia = [[0.1, 0.01, 0], [0.01, 0.2, 0], [0, 0, 0.3]]
[friction]
viscous = 100
coulomb = 20
velocity_scale = 0.002
"""


def write(tmp_path, text, name="config.toml"):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8", newline="")
    return path


def raises_one_line(path, match):
    """Load `path`, expect a one-line ConfigError starting with it and matching `match`."""
    with pytest.raises(ConfigError, match=match) as info:
        load_config(path)
    message = str(info.value)
    assert message.startswith(f"{os.fspath(path)}: ")
    assert "\n" not in message
    return message


def test_no_file_is_the_papers_example():
    config = load_config()
    assert config == Config(robot={}, trajectory=Trajectory(), source=None)
    trajectory = config.trajectory
    assert trajectory.kind == "cosine"
    assert trajectory.amplitudes == {"z": 0.1, "alpha1": math.pi / 12, "alpha2": math.pi / 18}
    assert (trajectory.period, trajectory.duration, trajectory.samples) == (3.0, 3.0, 301)
    assert trajectory.file is None


def test_empty_file_sets_nothing(tmp_path):
    path = write(tmp_path, "")
    config = load_config(path)
    assert config.robot == {}
    assert config.trajectory == Trajectory()
    assert config.source == path.absolute()


def test_papers_example_written_out(tmp_path):
    config = load_config(write(tmp_path, PAPER_EXAMPLE))
    assert config.robot == {
        "gravity": 9.81,
        "platform_edge": 0.75,
        "passive_link_length": 0.65,
        "cylinder_length": 1.2,
        "piston_length": 1.25,
        "cylinder_offset": 0.25,
        "base_offset": 0.1,
        "passive_link_mass": 1.0,
        "cylinder_mass": 2.5,
        "piston_mass": 1.5,
        "platform_mass": 5.0,
    }
    assert config.trajectory == Trajectory()


def test_every_robot_key(tmp_path):
    robot = load_config(write(tmp_path, EVERY_ROBOT_KEY)).robot
    assert list(robot) == list(ROBOT_KEYS)
    assert robot["base_radius"] == 1.8
    assert robot["cylinder_inertia_axial"] == 0.01
    assert robot["platform_com"] == [0.01, -0.02, 0.03]
    assert robot["platform_inertia"] == [[0.1, 0.01, 0.0], [0.01, 0.2, 0.0], [0.0, 0.0, 0.3]]
    # TOML integers become floats, so the C++ Model sees one type.
    assert type(robot["passive_link_mass"]) is float
    assert type(robot["platform_inertia"][0][2]) is float


def test_robot_keys_table():
    assert ROBOT_KEYS["cylinder_mass"] == "cylinder.mass"
    assert ROBOT_KEYS["platform_edge"] == "geometry.platform_edge"
    assert ROBOT_KEYS["gravity"] == "gravity"
    assert ROBOT_KEYS["platform_com"] == "platform.com"
    assert len(set(ROBOT_KEYS.values())) == len(ROBOT_KEYS) == 23


def test_the_schema_s_robot_keys_are_the_core_s_parameters():
    """The one list of parameters (paradyn.schema) names exactly the fields of
    the C++ Parameters, with their defaults where a default is not derived;
    the Parameters also carry limits.singularity_condition, the model's."""
    core = _core.Parameters()
    assert set(ROBOT_KEYS) | {"singularity_condition"} == {name for name in dir(core) if not name.startswith("_")}
    assert core.singularity_condition == Limits().singularity_condition
    for key in schema.PAPER_ROBOT:
        expected = getattr(core, key.flat)
        if key.derived:
            assert expected is None, key.path  # the Model derives it
        else:
            assert np.array_equal(expected, key.default), key.path


def test_cosine_trajectory(tmp_path):
    text = "[trajectory]\nz_amplitude = -0.05\nperiod = 2\nduration = 4.5\nsamples = 10\n"
    trajectory = load_config(write(tmp_path, text)).trajectory
    assert trajectory == Trajectory(
        amplitudes={"z": -0.05, "alpha1": math.pi / 12, "alpha2": math.pi / 18}, period=2.0, duration=4.5,
        samples=10
    )


def test_csv_trajectory_relative_to_config_folder(tmp_path, monkeypatch):
    folder = tmp_path / "runs"
    folder.mkdir()
    (folder / "motion.csv").write_text("t,z,alpha1,alpha2\n")
    write(folder, '[trajectory]\nkind = "csv"\nfile = "motion.csv"\n')
    # A relative config path: the motion file is found next to it, not in the cwd.
    monkeypatch.chdir(tmp_path)
    config = load_config(pathlib.Path("runs") / "config.toml")
    assert config.trajectory.kind == "csv"
    assert config.trajectory.file == folder / "motion.csv"
    assert config.trajectory.file.is_absolute()
    assert config.source == folder / "config.toml"


def test_csv_trajectory_absolute_file(tmp_path):
    motion = tmp_path / "elsewhere.csv"
    motion.write_text("t,z,alpha1,alpha2\n")
    path = write(tmp_path, f'[trajectory]\nkind = "csv"\nfile = "{motion.as_posix()}"\n')
    assert load_config(path).trajectory.file == motion


def test_crlf_line_ends(tmp_path):
    path = write(tmp_path, PAPER_EXAMPLE.replace("\n", "\r\n"))
    assert load_config(path).robot["platform_mass"] == 5.0


def test_errors_are_paradyn_and_value_errors():
    assert issubclass(ConfigError, ParadynError)
    assert issubclass(ConfigError, ValueError)


@pytest.mark.parametrize(
    ("text", "match"),
    [
        # unknown keys and tables, named by their dotted path
        ("[geometry]\nplatform_egde = 1\n",
         r"geometry\.platform_egde: unknown key \(did you mean geometry\.platform_edge\?\)$"),
        ("gravty = 9.8\n", r"gravty: unknown key \(did you mean gravity\?\)$"),
        ("colour = 1\n", r"colour: unknown key$"),
        ("[foo]\nx = 1\n", r"foo: unknown table$"),
        ("[geometry.extra]\nx = 1\n", r"geometry\.extra: unknown table$"),
        ("[cylinder]\nlength = 1.2\n", r"cylinder\.length: unknown key$"),
        ("[trajectory]\nsteps = 3\n", r"trajectory\.steps: unknown key$"),
        ("[trajectory]\nsample = 3\n",
         r"trajectory\.sample: unknown key \(did you mean trajectory\.samples\?\)$"),
        ("[geometri]\nbase_offset = 0.1\n",
         r"geometri: unknown table \(did you mean geometry\?\)$"),
        ('"a\\nb" = 1\n', r'"a\\nb": unknown key'),
        # a quoted key with a dot is one key, not the table geometry
        ('"geometry.base_offset" = 1\n', r'^[^:]*: "geometry\.base_offset": unknown key$'),
        ('[geometry]\n"base.offset" = 1\n',
         r'geometry\."base\.offset": unknown key \(did you mean geometry\.base_offset\?\)$'),
        # tables and numbers of the wrong type
        ("geometry = 1\n", r"geometry: expected a table, got integer 1$"),
        ("[[cylinder]]\nmass = 1\n", r"cylinder: expected a table, got array of 1 item$"),
        ('[cylinder]\nmass = "abc"\n', r'cylinder\.mass: expected a number, got string "abc"$'),
        ("[cylinder]\nmass = true\n", r"cylinder\.mass: expected a number, got boolean true$"),
        ("[cylinder.mass]\nx = 1\n", r"cylinder\.mass: expected a number, got table$"),
        ("gravity = [9.81]\n", r"gravity: expected a number, got array of 1 item$"),
        ("gravity = 1979-05-27\n", r"gravity: expected a number, got date 1979-05-27$"),
        ("gravity = 07:32:00\n", r"gravity: expected a number, got time 07:32:00$"),
        ("gravity = 1979-05-27T07:32:00Z\n", r"got date-time 1979-05-27T07:32:00\+00:00$"),
        ("gravity = nan\n", r"gravity: expected a finite number, got float nan$"),
        ("gravity = -inf\n", r"gravity: expected a finite number, got float -inf$"),
        (f"gravity = {10**400}\n", r"gravity: expected a finite number, got integer 1000+\.\.\.$"),
        ('gravity = "' + "x" * 100 + '"\n', r'got string "x{36}\.\.\.$'),
        # platform centre of mass and inertia
        ("[platform]\ncom = [0, 0]\n",
         r"platform\.com: expected an array of 3 numbers, got array of 2 items$"),
        ("[platform]\ncom = 0\n", r"platform\.com: expected an array of 3 numbers, got integer 0"),
        ('[platform]\ncom = [0, "a", 0]\n', r'platform\.com\[1\]: expected a number, got string'),
        ("[platform]\ncom = [0, nan, 0]\n", r"platform\.com\[1\]: expected a finite number"),
        ("[platform]\ninertia = [1, 2, 3]\n",
         r"platform\.inertia\[0\]: expected an array of 3 numbers, got integer 1$"),
        ("[platform]\ninertia = [[1, 0, 0], [0, 1, 0]]\n",
         r"platform\.inertia: expected a 3x3 array \(3 arrays of 3 numbers\), got array of 2"),
        ("[platform]\ninertia = [[1, 0, 0], [0, 1, 0], [0, 0]]\n",
         r"platform\.inertia\[2\]: expected an array of 3 numbers, got array of 2 items$"),
        ('[platform]\ninertia = [[1, 0, 0], [0, 1, 0], ["0", 0, 1]]\n',
         r'platform\.inertia\[2\]\[0\]: expected a number, got string "0"$'),
        # trajectory
        ('[trajectory]\nkind = "sine"\n',
         r'trajectory\.kind: expected "cosine" or "csv", got string "sine"$'),
        ("[trajectory]\nkind = 3\n", r'trajectory\.kind: expected .*, got integer 3$'),
        ("[trajectory]\nsamples = 1\n", r"trajectory\.samples: must be at least 2, got 1$"),
        ("[trajectory]\nsamples = 301.0\n",
         r"trajectory\.samples: expected an integer, got float 301\.0$"),
        ("[trajectory]\nsamples = true\n", r"trajectory\.samples: expected an integer"),
        ("[trajectory]\nduration = 0\n", r"trajectory\.duration: must be positive, got 0\.0$"),
        ("[trajectory]\nperiod = -3\n", r"trajectory\.period: must be positive, got -3\.0$"),
        ("[trajectory]\nperiod = inf\n", r"trajectory\.period: expected a finite number"),
        ("[trajectory]\nalpha1_amplitude = nan\n",
         r"trajectory\.alpha1_amplitude: expected a finite number, got float nan$"),
        ('[trajectory]\nfile = "m.csv"\n', r'trajectory\.file: only allowed with kind = "csv"$'),
        ('[trajectory]\nkind = "csv"\n', r'trajectory\.file: required with kind = "csv"$'),
        ('[trajectory]\nkind = "csv"\nfile = 3\n',
         r"trajectory\.file: expected a file name, got integer 3$"),
        ('[trajectory]\nkind = "csv"\nfile = ""\n', r"trajectory\.file: expected a file name"),
        ('[trajectory]\nkind = "csv"\nfile = "m.csv"\nsamples = 3\n',
         r'trajectory\.samples: not allowed with kind = "csv" \(the motion file gives'),
    ],
)
def test_bad_keys_and_values(tmp_path, text, match):
    raises_one_line(write(tmp_path, text), match)


def test_csv_trajectory_missing_file_names_it(tmp_path):
    path = write(tmp_path, '[trajectory]\nkind = "csv"\nfile = "nope.csv"\n')
    raises_one_line(path, rf"trajectory\.file: no such file: .*{os.sep}nope\.csv$")


def test_csv_trajectory_file_is_a_folder(tmp_path):
    (tmp_path / "runs").mkdir()
    path = write(tmp_path, '[trajectory]\nkind = "csv"\nfile = "runs"\n')
    raises_one_line(path, r"trajectory\.file: no such file: .*runs$")


@pytest.mark.parametrize(
    ("text", "match"),
    [
        ("a = 1\na = 2\n", r"invalid TOML: Cannot overwrite a value"),
        ("[geometry]\nbase_offset = 0.1\n[geometry]\nbase_offset = 0.2\n",
         r"invalid TOML: Cannot declare \('geometry',\) twice \(at line 3, column 10\)$"),
        ("[geometry\n", r"invalid TOML: .*\(at line 1"),
        ("gravity = 9,81\n", r"invalid TOML: .*\(at line 1"),
        ("gravity = " + "[" * 10000 + "\n", r"invalid TOML: nested too deeply$"),
        ("gravity = " + "9" * 5000 + "\n", r"invalid TOML: Exceeds the limit"),
    ],
)
def test_invalid_toml(tmp_path, text, match):
    raises_one_line(write(tmp_path, text), match)


def test_missing_file(tmp_path):
    raises_one_line(tmp_path / "absent.toml", r"absent\.toml: cannot read: No such file")


def test_folder_instead_of_file(tmp_path):
    raises_one_line(tmp_path, r": cannot read: Is a directory$")


def test_unreadable_file(unprivileged):
    def attempt():  # as a user whom the file's mode binds, also when the suite runs as root
        path = write(unprivileged.path, "gravity = 9.81\n")
        path.chmod(0)
        return raises_one_line(path, r"cannot read: Permission denied$")

    assert unprivileged.run(attempt).endswith("config.toml: cannot read: Permission denied")


def test_byte_order_mark(tmp_path):
    path = tmp_path / "config.toml"
    path.write_bytes(b"\xef\xbb\xbfgravity = 9.81\n")
    raises_one_line(path, r"starts with a byte-order mark \(BOM\); save it as UTF-8 without BOM$")


def test_not_utf8(tmp_path):
    path = tmp_path / "config.toml"
    path.write_bytes(b"# Latin-1 \xe9\ngravity = 9.81\n")
    raises_one_line(path, r"not UTF-8 text \(byte 0xe9 at offset 10\)$")


def test_binary_file(tmp_path):
    path = tmp_path / "config.toml"
    path.write_bytes(b"gravity\x00= 9.81\n")
    raises_one_line(path, r"invalid TOML: ")
