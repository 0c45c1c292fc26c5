"""Tests of paradyn.motion and paradyn.io.motion_csv: eq. (5), array checks, and the CSV reader."""

import math
import os

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import paradyn
from paradyn.errors import MotionError, ParadynError
from paradyn.io.motion_csv import read_motion_csv
from paradyn.motion import Cosine, Motion, cosine_motion, motion_from_arrays

HOME = 0.65 + 0.1  # l1 + l6 of the paper's example, m
HEADER = "t,z,alpha1,alpha2"
DERIVATIVES = "z_dot,alpha1_dot,alpha2_dot,z_ddot,alpha1_ddot,alpha2_ddot"


def paper_motion(samples=301):
    return cosine_motion(np.linspace(0.0, 3.0, samples), home_height=HOME)


def csv_text(motion, with_derivatives=False, newline="\n"):
    """The motion as CSV text, every float written so that it reads back exactly."""
    header = f"{HEADER},{DERIVATIVES}" if with_derivatives else HEADER
    blocks = [motion.t[:, None], motion.q]
    if with_derivatives:
        blocks += [motion.qd, motion.qdd]
    rows = [",".join(f"{x:.17g}" for x in row) for row in np.hstack(blocks)]
    return newline.join([header, *rows]) + newline


def write(tmp_path, text, name="motion.csv"):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8", newline="")
    return path


def raises_one_line(path, match):
    """Read `path`, expect a one-line MotionError starting with it and matching `match`."""
    with pytest.raises(MotionError, match=match) as info:
        read_motion_csv(path)
    message = str(info.value)
    assert message.startswith(f"{os.fspath(path)}: ")
    assert "\n" not in message
    return message


def rows(*lines):
    return "\n".join(lines) + "\n"


# --- eq. (5) ----------------------------------------------------------------


def test_cosine_motion_values():
    motion = paper_motion()
    amplitude = np.array([0.1, math.pi / 12, math.pi / 18])
    # At rest in the home pose at t = 0 and t = T, at the peak 2 q* at T / 2.
    for i in (0, 300):
        np.testing.assert_allclose(motion.q[i], [HOME, 0.0, 0.0], atol=1e-15)
        np.testing.assert_allclose(motion.qd[i], 0.0, atol=1e-15)
    np.testing.assert_allclose(motion.q[150], [HOME, 0.0, 0.0] + 2 * amplitude, rtol=1e-15)
    omega = 2 * math.pi / 3.0
    np.testing.assert_allclose(motion.qdd[0], amplitude * omega**2, rtol=1e-15)
    np.testing.assert_allclose(motion.qd[75], amplitude * omega, rtol=1e-15)


def test_cosine_motion_options():
    t = np.linspace(0.0, 2.0, 5)
    motion = cosine_motion(
        t,
        home_height=1.0,
        z_amplitude=0.2,
        alpha1_amplitude=0.0,
        alpha2_amplitude=-0.1,
        period=2.0,
    )
    np.testing.assert_allclose(motion.q[2], [1.4, 0.0, -0.2])
    np.testing.assert_allclose(motion.q[4], [1.0, 0.0, 0.0], atol=1e-15)


def test_cosine_motion_derivatives_match_finite_differences():
    t = np.linspace(0.0, 3.0, 61)
    h = 1e-4
    before = cosine_motion(t - h, home_height=HOME)
    motion = cosine_motion(t, home_height=HOME)
    after = cosine_motion(t + h, home_height=HOME)
    # Central differences err by h^2 / 6 times the third derivative, here
    # q* omega^3 <= 2.4, so about 4e-9; rounding adds eps / h ~ 1e-11.
    np.testing.assert_allclose((after.q - before.q) / (2 * h), motion.qd, rtol=0, atol=1e-8)
    np.testing.assert_allclose((after.qd - before.qd) / (2 * h), motion.qdd, rtol=0, atol=1e-8)


def test_cosine_motion_bad_period():
    with pytest.raises(MotionError, match=r"^period: must be positive and finite, got 0$"):
        cosine_motion([0.0, 1.0], home_height=HOME, period=0)


def test_cosine_motion_bad_times():
    match = r"^t: expected shape \(N,\) with N >= 1, got shape \(2, 2\)$"
    with pytest.raises(MotionError, match=match):
        cosine_motion([[0.0, 1.0], [2.0, 3.0]], home_height=HOME)


# --- arrays -----------------------------------------------------------------


def test_motion_from_arrays_copies_to_read_only_float64():
    t = [0, 1, 2]
    q = [[1, 0, 0]] * 3
    source = np.zeros((3, 3), dtype=np.float32)
    motion = motion_from_arrays(t, q, source, source)
    for array, shape in ((motion.t, (3,)), (motion.q, (3, 3)), (motion.qd, (3, 3))):
        assert array.dtype == np.float64
        assert array.shape == shape
        assert not array.flags.writeable
    source[0, 0] = 1.0
    assert motion.qd[0, 0] == 0.0
    with pytest.raises(ValueError):
        motion.q[0, 0] = 2.0


def test_motion_constructor_checks_too():
    with pytest.raises(MotionError, match=r"^qdd: expected shape \(2, 3\)"):
        Motion(np.arange(2.0), np.zeros((2, 3)), np.zeros((2, 3)), np.zeros(6))


@pytest.mark.parametrize(
    ("arrays", "match"),
    [
        (dict(q=np.zeros((4, 2))),
         r"^q: expected shape \(4, 3\) \(N = 4 samples of t\), got shape \(4, 2\)$"),
        (dict(qd=np.zeros((3, 3))), r"^qd: expected shape \(4, 3\) .*got shape \(3, 3\)$"),
        (dict(qdd=np.zeros(12)), r"^qdd: expected shape \(4, 3\) .*got shape \(12,\)$"),
        (dict(t=np.zeros((4, 1))), r"^t: expected shape \(N,\) with N >= 1, got shape \(4, 1\)$"),
        (dict(t=5.0), r"^t: expected shape \(N,\) with N >= 1, got shape \(\)$"),
        (dict(t=[]), r"^t: expected shape \(N,\) with N >= 1, got shape \(0,\)$"),
        (dict(t=[0.0, 1.0, 1.0, 2.0]),
         r"^t: times must be strictly increasing, but t\[2\] = 1\.0 follows t\[1\] = 1\.0$"),
        (dict(t=[0.0, 1.0, math.inf, 2.0]), r"^t\[2\]: not finite \(inf\)$"),
        (dict(qd=np.where(np.eye(4, 3, -1) > 0, np.nan, 0.0)),
         r"^qd\[1\]\[0\]: not finite \(nan\)$"),
        (dict(q=[["a", 0, 0]] * 4), r"^q: not an array of numbers \("),
        (dict(q=[[0, 0, 0], [0, 0]] * 2), r"^q: not an array of numbers \("),
    ],
)
def test_motion_from_arrays_errors(arrays, match):
    good = dict(t=np.arange(4.0), q=np.zeros((4, 3)), qd=np.zeros((4, 3)), qdd=np.zeros((4, 3)))
    with pytest.raises(MotionError, match=match) as info:
        motion_from_arrays(**(good | arrays))
    assert "\n" not in str(info.value)


def test_errors_are_paradyn_and_value_errors():
    assert issubclass(MotionError, ParadynError)
    assert issubclass(MotionError, ValueError)


# --- CSV --------------------------------------------------------------------


def test_csv_with_derivatives_reads_back_exactly(tmp_path):
    exact = paper_motion(31)
    motion = read_motion_csv(write(tmp_path, csv_text(exact, with_derivatives=True)))
    for name in ("t", "q", "qd", "qdd"):
        np.testing.assert_array_equal(getattr(motion, name), getattr(exact, name))


def test_csv_columns_in_any_order_with_spaces(tmp_path):
    text = rows(
        " alpha2_ddot, z, alpha1_dot , t, z_ddot, alpha2, alpha1_ddot, z_dot, alpha1, alpha2_dot",
        "12, 2, 6, 0.0, 10, 4, 11, 5, 3, 7",
        "12, 2, 6, 0.5, 10, 4, 11, 5, 3, 7",
    )
    motion = read_motion_csv(write(tmp_path, text))
    np.testing.assert_array_equal(motion.t, [0.0, 0.5])
    np.testing.assert_array_equal(motion.q, [[2, 3, 4]] * 2)
    np.testing.assert_array_equal(motion.qd, [[5, 6, 7]] * 2)
    np.testing.assert_array_equal(motion.qdd, [[10, 11, 12]] * 2)


def test_csv_two_samples_with_derivatives(tmp_path):
    text = rows(f"{HEADER},{DERIVATIVES}", "0,1,0,0,0,0,0,0,0,0", "1,1,0,0,0,0,0,0,0,0")
    assert read_motion_csv(write(tmp_path, text)).t.shape == (2,)


def test_csv_spline_derivatives_of_the_papers_motion(tmp_path):
    exact = paper_motion(301)
    motion = read_motion_csv(write(tmp_path, csv_text(exact)))
    np.testing.assert_array_equal(motion.t, exact.t)
    np.testing.assert_array_equal(motion.q, exact.q)
    # Errors relative to the peak of each column. Measured with 301 samples
    # (h = 0.01 s): velocities 4.1e-10, accelerations 9.4e-8, both largest at
    # the ends (not-a-knot conditions); 4.3e-10 for accelerations 5 samples
    # away from the ends.
    velocity_error = np.abs(motion.qd - exact.qd).max(axis=0) / np.abs(exact.qd).max(axis=0)
    acceleration_error = np.abs(motion.qdd - exact.qdd) / np.abs(exact.qdd).max(axis=0)
    assert velocity_error.max() < 1e-9
    assert acceleration_error.max() < 2e-7
    assert acceleration_error[5:-5].max() < 1e-9


def test_csv_spline_error_falls_with_the_step(tmp_path):
    def acceleration_error(samples):
        exact = paper_motion(samples)
        motion = read_motion_csv(write(tmp_path, csv_text(exact), f"m{samples}.csv"))
        return np.abs(motion.qdd - exact.qdd).max()

    # A quintic spline's second derivative converges as h^4 (16x per halving)
    # away from the ends; the end error falls a little slower.
    assert acceleration_error(61) / acceleration_error(121) > 8


def test_csv_bom_crlf_and_blank_lines(tmp_path):
    exact = paper_motion(11)
    text = csv_text(exact, newline="\r\n")
    path = tmp_path / "motion.csv"
    path.write_bytes(b"\xef\xbb\xbf" + text.encode() + b"\r\n\r\n")
    motion = read_motion_csv(path)
    np.testing.assert_array_equal(motion.t, exact.t)
    np.testing.assert_array_equal(motion.q, exact.q)


def test_csv_line_numbers_count_blank_lines(tmp_path):
    text = rows(HEADER, "", "0,0,0,0", "1,0,0,0", "", "1,0,0,0")
    raises_one_line(write(tmp_path, text), r": line 6: t = 1\.0 is not after t = 1\.0")


SIX_ROWS = [f"{i},0.75,0,0" for i in range(6)]


@pytest.mark.parametrize(
    ("text", "match"),
    [
        ("", r": empty file$"),
        ("\n  \n,,\n", r": empty file$"),
        (rows("0,0.75,0,0", "1,0.75,0,0"),
         r": line 1: expected a header row naming the columns"
         r" \(t, z, alpha1, alpha2, \.\.\.\), got numbers$"),
        (rows("t,z,alpha1"),
         r": line 1: missing column\(s\): alpha2 \(expected t, z, alpha1, alpha2 and"),
        (rows("t;z;alpha1;alpha2"),
         r": line 1: unknown column\(s\): t;z;alpha1;alpha2;"
         r" missing column\(s\): t, z, alpha1, alpha2 "),
        (rows("t,z,alpha1,alpha2,beta,gamma"), r": line 1: unknown column\(s\): beta, gamma \("),
        (rows("t,z,alpha1,alpha2,z"), r": line 1: duplicated column\(s\): z$"),
        (rows("t,z,,alpha1,alpha2"), r": line 1: column 3 has no name$"),
        (rows("t,z,alpha1,alpha2,z_dot,alpha1_dot,alpha2_dot"),
         r": line 1: derivative columns must be all six or none;"
         r" missing z_ddot, alpha1_ddot, alpha2_ddot "),
        (rows("t,z,alpha1,alpha2,z_ddot"),
         r"all six or none; missing z_dot, alpha1_dot, alpha2_dot, alpha1_ddot, alpha2_ddot "),
        (rows(HEADER, *SIX_ROWS[:3], "3,0.75,0", *SIX_ROWS[4:]),
         r": line 5: expected 4 values, got 3$"),
        (rows(HEADER, *SIX_ROWS[:2], "2,0.75,abc,0", *SIX_ROWS[3:]),
         r": line 4, column alpha1: not a number: 'abc'$"),
        (rows(HEADER, *SIX_ROWS[:2], "2,0.75,,0", *SIX_ROWS[3:]),
         r": line 4, column alpha1: empty cell$"),
        (rows(HEADER, *SIX_ROWS[:5], "5,nan,0,0"), r": line 7, column z: not finite: 'nan'$"),
        (rows(HEADER, "-inf,0.75,0,0", *SIX_ROWS[1:]), r": line 2, column t: not finite: '-inf'$"),
        (rows(HEADER, *SIX_ROWS[:3], "2,0.75,0,0", *SIX_ROWS[4:]),
         r": line 5: t = 2\.0 is not after t = 2\.0 of the previous row;"
         r" times must be strictly increasing$"),
        (rows(HEADER, "1,0.75,0,0", *SIX_ROWS[1:]), r": line 3: t = 1\.0 is not after t = 1\.0"),
        (rows(HEADER), r": need at least 6 samples to differentiate them with a quintic spline"
                       r" \(or give the six derivative columns\), got 0$"),
        (rows(HEADER, *SIX_ROWS[:5]), r": need at least 6 samples .*, got 5$"),
        (rows(f"{HEADER},{DERIVATIVES}", "0,1,0,0,0,0,0,0,0,0"),
         r": need at least 2 samples, got 1$"),
        (rows(HEADER, '"' + "x" * 200_000), r": line 2: field larger than field limit"),
    ],
)
def test_csv_errors(tmp_path, text, match):
    raises_one_line(write(tmp_path, text), match)


def test_csv_missing_file(tmp_path):
    path = tmp_path / "absent.csv"
    raises_one_line(path, r"absent\.csv: cannot read: No such file or directory$")


def test_csv_folder_instead_of_file(tmp_path):
    raises_one_line(tmp_path, r": cannot read: Is a directory$")


def test_csv_binary_file(tmp_path):
    path = tmp_path / "motion.csv"
    path.write_bytes(np.arange(100.0).tobytes())
    raises_one_line(path, r": binary content, not a CSV text file$")


def test_csv_not_utf8(tmp_path):
    path = tmp_path / "motion.csv"
    path.write_bytes(b"t,z,alpha1,alpha2\n0,0.75,\xb10,0\n")
    raises_one_line(path, r": not UTF-8 text \(byte 0xb1 at offset 25\)$")
    # Offsets count the byte-order mark, so they match a hex dump of the file.
    path.write_bytes(b"\xef\xbb\xbf" + path.read_bytes())
    raises_one_line(path, r": not UTF-8 text \(byte 0xb1 at offset 28\)$")


# --- coordinates by name ----------------------------------------------------

NAME = st.from_regex(r"[a-z][a-z0-9]{0,5}", fullmatch=True).filter(lambda name: name != "t")
NAMES = st.lists(NAME, min_size=1, max_size=6, unique=True).map(tuple)


@settings(derandomize=True, database=None, max_examples=40, deadline=None)
@given(names=NAMES, data=st.data())
def test_cosine_motion_of_any_coordinates_is_eq_5_with_exact_derivatives(names, data):
    k = len(names)
    home = np.array(data.draw(st.lists(st.floats(-2, 2), min_size=k, max_size=k)))
    amplitude = np.array(data.draw(st.lists(st.floats(-0.5, 0.5), min_size=k, max_size=k)))
    period = data.draw(st.floats(0.5, 5.0))
    t = np.linspace(0.0, period, 41)
    motion = cosine_motion(t, home=home, names=names, period=period,
                           **{f"{name}_amplitude": a for name, a in zip(names, amplitude)})
    assert motion.names == names and motion.q.shape == motion.qd.shape == motion.qdd.shape == (41, k)
    omega = 2 * math.pi / period
    phase = omega * t[:, None]
    np.testing.assert_allclose(motion.q, home + amplitude * (1 - np.cos(phase)), rtol=1e-14, atol=1e-14)
    np.testing.assert_allclose(motion.qd, amplitude * omega * np.sin(phase), rtol=1e-14, atol=1e-14)
    np.testing.assert_allclose(motion.qdd, amplitude * omega**2 * np.cos(phase), rtol=1e-14, atol=1e-14)
    np.testing.assert_array_equal(motion.q[0], home)  # at rest in the home pose at t = 0
    np.testing.assert_array_equal(motion.qd[0], 0.0)


def test_cosine_motion_amplitudes_default_to_zero_for_any_coordinates():
    motion = cosine_motion(np.linspace(0, 1, 5), home=[0.1, 0.2], names=("x", "yaw"), x_amplitude=0.3)
    np.testing.assert_array_equal(motion.q[:, 1], 0.2)
    np.testing.assert_array_equal(motion.qd[:, 1], 0.0)
    assert motion.q[2, 0] == pytest.approx(0.1 + 0.3 * (1 - math.cos(math.pi / 3)))  # t = 0.5 s, T = 3 s


def test_the_papers_cosine_motion_is_the_general_one_with_its_home_and_amplitudes():
    t = np.linspace(0.0, 3.0, 301)
    paper = cosine_motion(t, home_height=HOME, z_amplitude=-0.2, alpha1_amplitude=-0.1)
    general = cosine_motion(t, home=[HOME, 0.0, 0.0], names=("z", "alpha1", "alpha2"), z_amplitude=-0.2,
                            alpha1_amplitude=-0.1, alpha2_amplitude=math.pi / 18)
    for name in ("q", "qd", "qdd"):  # bit for bit, the sign of zeros included
        assert getattr(paper, name).tobytes() == getattr(general, name).tobytes(), name
    assert np.signbit(paper.q[0, 1])  # -0.1 * (1 - cos 0) is -0.0, not moved by the zero home


@pytest.mark.parametrize(("call", "error", "match"), [
    (lambda t: cosine_motion(t, home_height=HOME, w_amplitude=0.1), MotionError,
     r"^w_amplitude: no coordinate 'w' \(the coordinates are z, alpha1, alpha2\)$"),
    (lambda t: cosine_motion(t, home=[0, 0], names=("x", "y"), z_amplitude=0.1), MotionError,
     r"^z_amplitude: no coordinate 'z' \(the coordinates are x, y\)$"),
    (lambda t: cosine_motion(t, home=[0, 0, 0], names=("x", "y")), MotionError,
     r"^home: expected shape \(2,\), one value per coordinate, got \(3,\)$"),
    (lambda t: cosine_motion(t, home=[0, math.nan], names=("x", "y")), MotionError, r"^home\[1\]: not finite \(nan\)$"),
    (lambda t: cosine_motion(t, home_height=HOME, names=("x", "y", "w")), MotionError,
     r"^home_height: only for the paper's coordinates z, alpha1, alpha2; give home for others$"),
    (lambda t: cosine_motion(t), TypeError, "either home_height .* or home"),
    (lambda t: cosine_motion(t, home_height=HOME, home=[HOME, 0, 0]), TypeError, "either home_height"),
    (lambda t: cosine_motion(t, home_height=HOME, perod=3.0), TypeError, "unexpected keyword argument 'perod'"),
])
def test_cosine_motion_bad_coordinates_or_amplitudes(call, error, match):
    with pytest.raises(error, match=match):
        call(np.linspace(0.0, 1.0, 3))


def test_motion_of_any_coordinates():
    motion = motion_from_arrays([0.0, 1.0], np.ones((2, 6)), np.zeros((2, 6)), np.zeros((2, 6)),
                                names=["x", "y", "z", "yaw", "pitch", "roll"])
    assert motion.names == ("x", "y", "z", "yaw", "pitch", "roll") and motion.q.shape == (2, 6)
    assert Motion(motion.t, motion.q[:, :3], motion.qd[:, :3], motion.qdd[:, :3]).names == ("z", "alpha1", "alpha2")


@pytest.mark.parametrize(("names", "match"), [
    ("xyz", r"^names: expected a sequence of coordinate names, got the string 'xyz'$"),
    ((), r"^names: expected 1 to 6 coordinate names, got 0$"),
    (tuple("abcdefg"), r"^names: expected 1 to 6 coordinate names, got 7$"),
    (("x", "2y"), r"^names\[1\]: expected an identifier \(\[A-Za-z_\]\[A-Za-z0-9_\]\*\), got '2y'$"),
    (("x", 3), r"^names\[1\]: expected an identifier"),
    (("t",), r'^names\[0\]: "t" is the time column, got \'t\'$'),
    (("x", "x_dot"), r"^names\[1\]: must not end in _dot or _ddot \(the names of its rates\), got 'x_dot'$"),
    (("x", "y", "x"), r"^names\[2\]: 'x' is also names\[0\]$"),
])
def test_motion_names_are_checked(names, match):
    k = 2
    with pytest.raises(MotionError, match=match):
        motion_from_arrays([0.0, 1.0], np.zeros((2, k)), np.zeros((2, k)), np.zeros((2, k)), names=names)


def test_motion_arrays_must_have_a_column_per_name():
    with pytest.raises(MotionError, match=r"^q: expected shape \(2, 2\) \(N = 2 samples of t\), got shape \(2, 3\)$"):
        motion_from_arrays([0.0, 1.0], np.zeros((2, 3)), np.zeros((2, 2)), np.zeros((2, 2)), names=("x", "y"))


@settings(derandomize=True, database=None, max_examples=25, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(names=NAMES, with_derivatives=st.booleans(), data=st.data())
def test_csv_of_any_coordinates_reads_back_exactly(tmp_path, names, with_derivatives, data):
    k = len(names)
    t = np.linspace(0.0, 1.0, 8)
    q, qd, qdd = (np.array(data.draw(st.lists(st.floats(-3, 3), min_size=8 * k, max_size=8 * k))).reshape(8, k)
                  for _ in range(3))
    columns = {"t": t, **dict(zip(names, q.T))}
    if with_derivatives:
        columns |= {f"{n}_dot": c for n, c in zip(names, qd.T)} | {f"{n}_ddot": c for n, c in zip(names, qdd.T)}
    order = data.draw(st.permutations(list(columns)))
    text = rows(",".join(order), *(",".join(repr(float(columns[c][i])) for c in order) for i in range(8)))
    motion = read_motion_csv(write(tmp_path, text), names)
    assert motion.names == names
    np.testing.assert_array_equal(motion.t, t)
    np.testing.assert_array_equal(motion.q, q)
    if with_derivatives:
        np.testing.assert_array_equal(motion.qd, qd)
        np.testing.assert_array_equal(motion.qdd, qdd)
    else:  # the quintic spline's, as for the paper's coordinates
        assert motion.qd.shape == motion.qdd.shape == (8, k)


@pytest.mark.parametrize(("text", "match"), [
    (rows("t,x", "0,1", "1,2"), r": line 1: missing column\(s\): yaw \(expected t, x, yaw and optionally all of "
     r"x_dot, yaw_dot, x_ddot, yaw_ddot\)$"),
    (rows("t,x,yaw,z", "0,1,2,3", "1,2,3,4"), r": line 1: unknown column\(s\): z \(expected t, x, yaw"),
    (rows("t,x,yaw,x_dot,yaw_dot", "0,1,2,3,4", "1,2,3,4,5"),
     r": line 1: derivative columns must be all four or none; missing x_ddot, yaw_ddot \("),
    (rows("t,x,yaw", *(f"{i},0,0" for i in range(3))),
     r": need at least 6 samples to differentiate them with a quintic spline \(or give the four derivative "
     r"columns\), got 3$"),
    (rows("1,2,3", "2,3,4"), r": line 1: expected a header row naming the columns \(t, x, yaw, \.\.\.\), got numbers$"),
])
def test_csv_errors_name_the_coordinates(tmp_path, text, match):
    with pytest.raises(MotionError, match=match) as info:
        read_motion_csv(write(tmp_path, text), ("x", "yaw"))
    assert str(info.value).startswith(f"{tmp_path / 'motion.csv'}: ")


def test_csv_reader_checks_the_names_before_the_file():
    with pytest.raises(MotionError, match=r"^names\[0\]: "):
        read_motion_csv("no-such-file.csv", ("1x",))


def test_a_robot_runs_only_a_motion_of_its_coordinates():
    robot = paradyn.Robot()
    assert robot.coordinates == ("z", "alpha1", "alpha2")
    np.testing.assert_array_equal(robot.home, [robot.home_height, 0.0, 0.0])
    other = cosine_motion(np.linspace(0, 1, 3), home=robot.home, names=("z", "beta1", "beta2"))
    with pytest.raises(MotionError, match=r"^motion: its coordinates \(z, beta1, beta2\) are not the robot's "
                                          r"\(z, alpha1, alpha2\)$"):
        robot.run(other)


def test_a_cosine_checked_once_gives_eq_5_at_any_times():
    # The runner makes a long motion chunk by chunk from one Cosine.
    cosine = Cosine(home=[1.0, 0.0], names=("x", "y"), period=2.0, x_amplitude=0.1)
    t = np.linspace(0.0, 2.0, 21)
    whole = cosine.at(t)
    np.testing.assert_allclose(whole.q[:, 0], 1.0 + 0.1 * (1 - np.cos(np.pi * t)), rtol=0, atol=1e-15)
    np.testing.assert_allclose(whole.qdd[:, 0], 0.1 * np.pi**2 * np.cos(np.pi * t), rtol=0, atol=1e-14)
    assert np.array_equal(whole.q[:, 1], np.zeros(21))
    chunks = [cosine.at(t[:7]), cosine.at(t[7:])]
    assert np.array_equal(np.concatenate([chunk.qd for chunk in chunks]), whole.qd)
    assert not whole.q.flags.writeable
    part = whole.samples(5, 9)
    assert np.array_equal(part.t, t[5:9]) and np.array_equal(part.q, whole.q[5:9]) and part.names == ("x", "y")
    assert not part.qd.flags.writeable
    with pytest.raises(MotionError, match="^x_amplitude: expected a finite number, got nan$"):
        Cosine(home=[1.0, 0.0], names=("x", "y"), x_amplitude=math.nan)
