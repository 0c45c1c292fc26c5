"""Tests of `paradyn report` for every member of examples/: one self-contained
HTML file, its contents (parameters, 3-D view, peaks per leg, singularity
measure, workspace slice, limits, checks), and that a real browser (headless
Chromium) shows it without errors."""

import base64
import html
import io
import pathlib
import re
import tomllib
from types import SimpleNamespace

import numpy as np
import pytest
from PIL import Image

import paradyn
from paradyn.cli import main
from paradyn.cli.common import evaluate
from paradyn.limits import LimitMonitor, Limits
from paradyn.viz import drawing, report
from paradyn.viz.figures import png_bytes

from chromium_page import find_chromium, load_page

EXAMPLES = pathlib.Path(__file__).resolve().parent.parent / "examples"
MEMBERS = ("paper", "gough_stewart", "tricept", "hexaglide", "pus3_paper_leg")
SECTIONS = ("The answer", "3-D view", "Motion", "Strokes, stroke rates and accelerations",
            "Joint reactions (Newton–Euler)", "Peaks", "Singularity measure",
            "Workspace slice through the motion", "Joint limits", "Verification", "Robot parameters")
"""In this order: the answer first, the parameters last."""


def config_of(name):
    return None if name == "paper" else str(EXAMPLES / f"{name}.toml")


@pytest.fixture(scope="module", params=MEMBERS)
def member(request, tmp_path_factory):
    """`paradyn report [CONFIG] --out DIR` of a member, with what it evaluated."""
    name = request.param
    out = tmp_path_factory.mktemp(name) / "out"
    config = config_of(name)
    code = main(["report", *([config] if config else []), "--out", str(out)])
    setup, title, (results, reactions) = evaluate(config, ("virtual_powers", "newton_euler"))
    path = out / "report.html"
    return SimpleNamespace(name=name, config=config, code=code, path=path, text=path.read_text(encoding="utf-8"),
                           setup=setup, robot=setup.robot, title=title, results=results, reactions=reactions)


@pytest.fixture(scope="module")
def config_report(tmp_path_factory):
    """The report of a paper's config that sets the platform mass, a cylinder com and a stroke limit."""
    folder = tmp_path_factory.mktemp("config")
    config = folder / "robot.toml"
    config.write_text("[platform]\nmass = 8.0\n[cylinder]\ncom = 0.5\n[limits]\nstroke_max = 0.3\n"
                      'on_limit = "warn"\n', encoding="utf-8")
    assert main(["report", str(config), "--out", str(folder / "out")]) == 0
    return (folder / "out" / "report.html").read_text(encoding="utf-8")


def images(text):
    return re.findall(r'<img alt="([^"]+)" src="data:image/png;base64,([^"]+)"', text)


def section(text, heading):
    match = re.search(rf"<h2>{re.escape(html.escape(heading))}</h2>(.*?)</section>", text, re.S)
    assert match, heading
    return match.group(1)


def test_report_is_one_self_contained_file(member):
    assert member.code == 0
    assert [p.name for p in member.path.parent.iterdir()] == ["report.html"]
    text = member.text
    assert text.startswith("<!DOCTYPE html>")
    for heading in SECTIONS:
        assert f"<h2>{html.escape(heading)}</h2>" in text, heading
    positions = [text.index(f"<h2>{html.escape(heading)}</h2>") for heading in SECTIONS]
    assert positions == sorted(positions)
    powers = "Actuator powers (the paper's Figs. 3–5)" if member.name == "paper" else "Actuator powers"
    assert f"<h2>{html.escape(powers)}</h2>" in text
    # Scripts are the 3-D animation's, inlined (plotly): none fetched, and outside them nothing either.
    assert not re.search(r"<script[^>]*\bsrc=", text)
    outside = re.sub(r"<script[^>]*>.*?</script>", "", text, flags=re.S)
    assert "<link" not in outside and "@import" not in outside
    sources = re.findall(r'(?:src|href)="([^"]*)"', outside)
    assert sources and all(source.startswith("data:") for source in sources)
    found = images(text)
    assert len(found) == 9
    for _, data in found:
        with Image.open(io.BytesIO(base64.b64decode(data))) as image:
            assert image.format == "PNG" and image.width > 500


def test_report_embeds_the_results_csv_of_paradyn_run(member):
    data = re.search(r'download="results.csv" href="data:text/csv;base64,([^"]+)"', member.text).group(1)
    lines = base64.b64decode(data).decode().splitlines()
    header = lines[0].split(",")
    robot, results = member.robot, member.results
    assert header[:1 + len(robot.coordinates)] == ["t", *robot.coordinates]
    assert header[-1] == "jacobian_cond"
    assert len(lines) == len(results["t"]) + 1
    table = np.array([line.split(",") for line in lines[1:]], dtype=float)
    for i, leg in enumerate(robot.legs):
        np.testing.assert_array_equal(table[:, header.index(f"force_{leg}")], results["force"][:, i])


def test_the_3d_view_is_the_drawing_at_the_largest_force(member):
    results = member.results
    index = int(np.argmax(np.abs(results["force"]).max(axis=1)))
    (alt, data), = [(alt, data) for alt, data in images(member.text) if alt == "the robot in 3-D"]
    figure = drawing.robot_figure(member.robot, results, index, width=8.5, height=6.0)
    assert base64.b64decode(data) == png_bytes(figure, None)
    assert f"t = {results['t'][index]:.4g} s" in section(member.text, "3-D view")


def parameter_row(text, name):
    match = re.search(rf"<tr( class=\"config\")?><td>[^<]*</td><td><code>{name}</code></td>.*?</tr>", text)
    assert match, name
    return match.group(0)


def part_table(text, heading):
    match = re.search(rf"<h3>{re.escape(html.escape(heading))}</h3><table>(.*?)</table>", text, re.S)
    assert match, heading
    return match.group(1)


def member_row(table, key):
    match = re.search(rf"<tr><td><code>{re.escape(key)}</code></td><td class=\"num\">([^<]*)</td>"
                      r"<td>([^<]*)</td>", table)
    return None if match is None else (html.unescape(match.group(1)), html.unescape(match.group(2)))


def test_a_paper_s_parameters_are_marked_default_or_set(member, config_report):
    if member.name != "paper":
        pytest.skip("the paper's parameters")
    paper = member.text
    assert 'class="config"' not in paper
    assert "1.73205" in parameter_row(paper, "base_radius")
    assert "default, derived: l0 = (l3 + l5) cos β + l4" in parameter_row(paper, "base_radius")
    assert "default (the paper&#x27;s value)" in parameter_row(paper, "platform_mass")
    assert "0.117188" in parameter_row(paper, "platform_inertia")  # 5 * 0.75^2 / 24
    for leg in "ABC":  # sin β = (l1 + l6) / (l3 + l5) = 0.75 / 1.5
        assert re.search(rf"<td>β_{leg}</td><td>[^<]*</td><td class=\"num\">{np.arcsin(0.5):.6g}<", paper), leg

    for name, value in (("platform_mass", ">8<"), ("cylinder_com", ">0.5<")):
        row = parameter_row(config_report, name)
        assert row.startswith('<tr class="config">') and "set by the config" in row and value in row
    # Derived defaults follow what the config set: J4 from m4 = 8 kg, J2t from m2 and l2.
    assert "0.1875" in parameter_row(config_report, "platform_inertia")  # 8 * 0.75^2 / 24
    assert "default, derived" in parameter_row(config_report, "cylinder_inertia_transverse")
    assert 'class="config"' not in parameter_row(config_report, "cylinder_inertia_transverse")


def as_vector(text):
    return np.array([float(v) for v in text.strip("[]").split(",")])


def test_a_member_s_parameters_are_one_table_per_part(member):
    if member.name == "paper":
        pytest.skip("a member in the family's keys")
    document = tomllib.loads(pathlib.Path(member.config).read_text())
    text = section(member.text, "Robot parameters")
    platform = part_table(text, "Platform")
    assert member_row(platform, "mass") == (f"{document['platform']['mass']:g}", "kg")
    np.testing.assert_allclose(as_vector(member_row(platform, "origin")[0]), document["platform"]["origin"])
    for joint in document["chain"]:
        table = part_table(text, f"Chain joint {joint['name']} ({joint['joint']})")
        assert member_row(table, "home")[1] == ("m" if joint["joint"] == "prismatic" else "rad")
        assert member_row(table, "mass")[0] == f"{joint.get('mass', 0.0):g}"
        if "point" not in joint:  # the Model's default, resolved
            assert member_row(table, "point")[0].endswith("(default)")
    for leg in document["leg"]:
        table = part_table(text, f"Leg {leg['name']} ({leg['kind']})")
        np.testing.assert_allclose(as_vector(member_row(table, "base")[0]), leg["base"], atol=1e-6)
        assert member_row(table, "base")[1] == "m"
        if leg["kind"] == "UPS":
            assert member_row(table, "closed_length")[0].split()[0] == f"{leg.get('closed_length', 0.0):g}"
            assert member_row(table, "cylinder.mass") == (f"{leg['cylinder']['mass']:g}", "kg")
            assert member_row(table, "axis") is None and member_row(table, "rod.mass") is None
        else:
            np.testing.assert_allclose(as_vector(member_row(table, "axis")[0]), leg["axis"] / np.linalg.norm(
                leg["axis"]), atol=1e-4)
            assert member_row(table, "slider.mass") == (f"{leg['slider']['mass']:g}", "kg")
            assert member_row(table, "closed_length") is None and member_row(table, "cylinder.mass") is None
            if "com" not in leg["rod"]:
                assert member_row(table, "rod.com")[0] == "default: rod length / 2"


def test_peaks_are_per_leg(member):
    text = section(member.text, "Peaks")
    results = member.results
    header = re.search(r"<tr><th>actuator</th>(.*?)</tr>", text).group(1)
    assert re.findall(r"<th>([^<]*)</th>", header) == list(member.robot.legs)
    row = re.search(r"<tr><td>peak \|force\| \(N\)</td>(.*?)</tr>", text).group(1)
    cells = re.findall(r'<td class="num">([-0-9.]+) at ([0-9.]+) s</td>', row)
    for i, (value, at) in enumerate(cells):
        k = int(np.argmax(np.abs(results["force"][:, i])))
        assert (value, at) == (f"{abs(results['force'][k, i]):.2f}", f"{results['t'][k]:.3f}")
    assert len(cells) == len(member.robot.legs)
    legs = re.search(r"<tr><th>reaction</th>(.*?)</tr>", text).group(1)
    assert re.findall(r"<th>leg ([^<]*)</th>", legs) == list(member.robot.legs)


def test_chain_reactions_are_listed_or_said_to_vanish(member):
    text = section(member.text, "Peaks")
    if member.name in ("gough_stewart", "hexaglide"):  # a free platform's chain carries nothing
        assert "Every reaction at the passive chain's joints is zero along the motion" in text
        assert np.abs(member.reactions["chain_force"]).max() < 1e-9 * np.abs(member.results["force"]).max()
    else:
        assert "Peak magnitude of each reaction at the passive chain's joints" in text
    if member.name == "paper":  # the passive leg D, by the paper's names
        assert "<code>passive_prismatic_force</code>" in text and "chain_force" not in text


def test_the_singularity_measure_along_the_motion(member):
    text = section(member.text, "Singularity measure")
    results = member.results
    k = int(np.argmax(results["jacobian_cond"]))
    assert f"J {results['jacobian_cond'][k]:.4g} at t = {results['t'][k]:.4g} s" in text
    assert f"= {member.robot.model.singularity_condition:g}" in text
    assert len(images(text)) == 1


def test_the_workspace_slice_is_the_library_s_through_the_motion(member):
    text = section(member.text, "Workspace slice through the motion")
    robot, results = member.robot, member.results
    q = results["q"]
    axes, across, plane = report.slice_axes(robot, results)
    # The slices go across the coordinate nearest the vertical; a six-coordinate
    # member's are its constant-orientation workspace (x, y, z), at the
    # motion's mean orientation.
    assert robot.coordinates[across] in ("z", "tube")
    if len(robot.coordinates) == 6:
        assert [robot.coordinates[j] for j in sorted((across, *plane))] == ["x", "y", "z"]
        for j in range(3, 6):
            np.testing.assert_array_equal(axes[j], [q[:, j].mean()])
    np.testing.assert_allclose(axes[across], np.unique([q[:, across].min(), q[:, across].mean(), q[:, across].max()]))
    for j in plane:  # the others span the motion's range, centred on its mean
        assert axes[j][0] < q[:, j].min() and q[:, j].max() < axes[j][-1]
        assert (axes[j][0] + axes[j][-1]) / 2 == pytest.approx(q[:, j].mean())
    limits = member.setup.config.limits
    axes = report.workspace_slices(robot, limits, results)[1]  # the plane as widened to hold the region
    ws = paradyn.workspace_map(robot, *axes, statics=False, stroke_min=limits.stroke_min,
                               stroke_max=limits.stroke_max, hooke_angle_max=limits.hooke_angle_max,
                               ball_angle_max=limits.ball_angle_max, platform_tilt_max=limits.platform_tilt_max)
    reachable = np.moveaxis(ws.reachable, across, 0).reshape(len(axes[across]), -1)
    rows = re.findall(r'<tr><td class="num">[^<]* = ([^<]*) [mrad]+</td><td class="num">([0-9.]+) %</td>', text)
    assert rows == [(f"{value:.4g}", f"{100 * reachable[s].mean():.1f}") for s, value in enumerate(axes[across])]
    assert reachable.any()
    assert len(images(text)) == 1


def test_limits_section_lists_the_samples_past_a_limit(member, config_report):
    text = section(member.text, "Joint limits")
    if member.name == "paper":
        assert "The config sets no joint limit" in text
        assert "<code>limits.stroke_max</code> = 0.3" in config_report
        assert "limits.stroke_max = 0.3 m exceeded by leg B" in config_report
    else:  # every preset sets limits and stays inside them
        for name in ("stroke_min", "stroke_max", "force_max"):
            assert f"<code>limits.{name}</code> = " in text
        assert "No sample passes a limit." in text


def test_a_member_s_limits_are_the_core_s_report_even_with_on_limit_error(tmp_path):
    source = (EXAMPLES / "tricept.toml").read_text()
    config = tmp_path / "tricept.toml"
    config.write_text(source.replace("stroke_max = 0.6 ", "stroke_max = 0.29").replace(
        "platform_tilt_max = 0.4 ", "platform_tilt_max = 0.2"), encoding="utf-8")
    assert main(["report", str(config), "--out", str(tmp_path / "out")]) == 0
    text = section((tmp_path / "out" / "report.html").read_text(encoding="utf-8"), "Joint limits")
    setup, _, (results,) = evaluate(str(config))
    limits = Limits(**{**setup.config.limits.__dict__, "on_limit": "warn"})
    monitor = LimitMonitor(limits, setup.robot.legs)
    monitor.update(setup.robot.run(setup.motion_source().whole(), limits=limits))
    lines = monitor.report()
    assert any("stroke_max = 0.29 m exceeded by leg" in line for line in lines)
    assert any("platform_tilt_max = 0.2 rad exceeded in" in line for line in lines)
    assert re.findall(r'<li class="failed">([^<]*)</li>', text) == [html.escape(line) for line in lines]


def test_verification_is_the_library_s(member):
    results, reactions = member.results, member.reactions
    checks = report.verification(results, reactions)
    residual = np.abs(results.mechanical_power - results.power.sum(axis=1)).max()
    assert checks["power_balance"][0] == residual
    assert checks["power_balance"][1] == np.abs(results.power).max()
    assert checks["newton_euler"][0] == reactions.newton_euler_residual.max()
    assert checks["methods"][0] == np.abs(results.force - reactions.newton_euler_force).max()
    for absolute, _, relative in checks.values():
        assert f"{absolute:.3e}" in member.text
        assert relative < report.VERIFICATION_TOLERANCE
    assert member.text.count('<span class="ok">passed</span>') == 3


def test_verification_fails_when_the_methods_disagree(member):
    results, reactions = member.results, member.reactions
    wrong = dict(reactions)
    wrong["newton_euler_force"] = reactions["newton_euler_force"] * (1 + 1e-6)
    checks = report.verification(results, paradyn.Results(wrong, coordinates=reactions.coordinates,
                                                          legs=reactions.legs))
    assert checks["methods"][2] > report.VERIFICATION_TOLERANCE
    assert checks["power_balance"][2] < report.VERIFICATION_TOLERANCE


def test_report_errors_are_one_line(capsys, tmp_path):
    taken = tmp_path / "file"
    taken.write_text("")
    assert main(["report", "--out", str(taken)]) == 2
    out, err = capsys.readouterr()
    assert out == "" and err == f"paradyn: error: --out {taken}: exists and is not a folder\n"
    assert main(["report", str(tmp_path / "missing.toml"), "--out", str(tmp_path / "out")]) == 2
    assert capsys.readouterr().err.count("\n") == 1
    assert not (tmp_path / "out").exists()


@pytest.mark.skipif(find_chromium() is None,
                    reason="no Chromium to load the report in (apt-get install chromium)")
def test_report_loads_in_a_browser_without_errors(member, tmp_path):
    page = load_page(member.path.as_uri())
    assert page.errors == []
    assert all(url.startswith(("file:", "data:")) for url in page.requests), page.requests
    assert len(page.images) == len(images(member.text))
    assert all(image["complete"] and image["width"] > 0 for image in page.images), page.images
    assert page.title == member.title
    (tmp_path / "report.png").write_bytes(page.screenshot)
    with Image.open(io.BytesIO(page.screenshot)) as shot:
        assert shot.width >= 1000 and shot.height > 5000  # the whole page, every section
        assert shot.width <= 1200  # no table wider than the window
        pixels = np.asarray(shot.convert("L"))
    assert (pixels < 128).mean() > 0.01  # text and plots, not a blank page


def test_the_report_leads_with_the_answer(member):
    text = section(member.text, "The answer")
    results = member.results
    for i, leg in enumerate(member.robot.legs):
        peak = np.abs(results.force[:, i]).max()
        assert f"<td>{leg}</td><td class=\"num\">{peak:.2f}</td>" in text, leg
    measure = np.maximum(results.jacobian_cond, results.leg_cond.max(axis=1)).max()
    assert f"Largest singularity measure {measure:.4g}" in text
    limited = member.setup.config.limits.checked
    assert ("within the joint limits the config sets" in text) == limited
    assert ("sets no joint limit" in text) == (not limited)


def test_the_parameters_come_last_folded_and_without_unset_actuator_keys(member, config_report):
    text = section(member.text, "Robot parameters")
    assert text.lstrip().startswith("<details>")
    assert "actuator.bore" not in text and "the [actuator] value" not in text  # no [actuator]: no such row


@pytest.mark.parametrize("name", ("gough_stewart", "hexaglide", "pus3_paper_leg"))
def test_the_workspace_slices_hold_the_reachable_region(name):
    # Each preset's limits bound its workspace: its slices widen until the region is inside them.
    setup, _, (results,) = evaluate(config_of(name))
    ws, axes, across, plane, _ = report.workspace_slices(setup.robot, setup.config.limits, results)
    assert ws.reachable.any()
    for j in plane:
        assert not np.take(ws.reachable, [0, -1], axis=j).any(), setup.robot.coordinates[j]


@pytest.mark.skipif(find_chromium() is None, reason="no Chromium to load the report in (apt-get install chromium)")
def test_the_report_s_3d_animation_draws_and_moves_with_its_slider(tmp_path):
    from chromium_page import WEBGL

    from paradyn.viz import report_animation

    if not report_animation.plotly_available():
        pytest.skip("plotly (paradyn[view]) draws the animation")
    out = tmp_path / "out"
    assert main(["report", str(EXAMPLES / "gough_stewart.toml"), "--out", str(out)]) == 0
    text = (out / "report.html").read_text(encoding="utf-8")
    assert 'id="robot-animation"' in text and "<script src=" not in text  # plotly inlined
    last = "Plotly.animate('robot-animation', [document.getElementById('robot-animation')._transitionData" \
           "._frames.slice(-31)[0].name], {mode: 'immediate', frame: {duration: 0, redraw: true}})"
    page = load_page((out / "report.html").as_uri(), width=1100, height=900, flags=WEBGL, settle=2.0,
                     element="#robot-animation", actions=(last,))
    assert all(url.startswith(("file:", "data:", "blob:")) for url in page.requests), page.requests
    first, moved = (np.asarray(Image.open(io.BytesIO(png)).convert("RGB"), dtype=np.int16)
                    for png in page.element_shots)
    background = first[2, 2]
    assert (np.abs(first - background).sum(axis=2) > 60).mean() > 0.01  # the robot is drawn
    assert (np.abs(moved - first).sum(axis=2) > 30).mean() > 0.002  # and the slider moved it
