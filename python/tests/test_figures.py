"""The report's figures: the geometry and the references they draw (distance to the path, the rigid
double pendulum, energy drift, the points of the frequencies study), and what the figures show
(diverged runs kept off the scale, one colour per shaper, commands dashed beside their responses),
read off the matplotlib figures as they are saved."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

import flexarm
from flexarm import figures
from flexarm.results import Run, Study, distance_to_polyline, load_study, read_csv_columns

from fake_output import SEMICIRCLE


def _brute_force_distance(points, vertices):
    out = []
    for p in points:
        best = np.inf
        for a, b in zip(vertices[:-1], vertices[1:]):
            chord = b - a
            length2 = chord @ chord
            s = 0.0 if length2 == 0 else np.clip((p - a) @ chord / length2, 0.0, 1.0)
            best = min(best, np.linalg.norm(a + s * chord - p))
        out.append(best)
    return np.array(out)


def test_distance_to_polyline_is_exact_against_every_chord():
    rng = np.random.default_rng(7)
    for trial in range(12):
        vertices = np.cumsum(rng.normal(size=(rng.integers(2, 120), 2)), axis=0)
        vertices = np.repeat(vertices, rng.integers(1, 4, size=len(vertices)), axis=0)  # rests
        points = rng.normal(scale=8.0, size=(300, 2))
        expected = _brute_force_distance(points, vertices)
        got = distance_to_polyline(points, vertices, block=int(rng.integers(1, 40)), chunk=64)
        assert np.allclose(got, expected, rtol=0, atol=1e-12)


def test_distance_to_polyline_corner_and_nan():
    square = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]])
    points = np.array([[0.5, -0.2], [1.3, 0.5], [2.0, -1.0], [np.nan, 0.0], [0.5, 0.1]])
    got = distance_to_polyline(points, square)
    assert np.allclose(got[[0, 1, 4]], [0.2, 0.3, 0.1])
    assert got[2] == pytest.approx(np.sqrt(2.0))
    assert np.isnan(got[3])
    assert distance_to_polyline(points[:1], square[:1])[0] == pytest.approx(np.hypot(0.5, 0.2))


def _write_run(root, study, name, columns, summary):
    folder = os.path.join(root, study, name)
    os.makedirs(folder, exist_ok=True)
    names = list(columns)
    np.savetxt(os.path.join(folder, "timeseries.csv"),
               np.column_stack([columns[n] for n in names]), delimiter=",",
               header=",".join(names), comments="", fmt="%.12g")
    with open(os.path.join(folder, "summary.json"), "w", encoding="utf-8") as stream:
        json.dump(summary, stream)


def _write_study(root, name, runs, **extra):
    with open(os.path.join(root, name, "study.json"), "w", encoding="utf-8") as stream:
        json.dump({"name": name, "title": name, "text": "", "runs": runs, **extra}, stream)


class Captured(dict):
    """The figures as they are saved, file stem -> matplotlib figure (no file is written), and a
    folder to give the figure functions."""

    folder = ""


@pytest.fixture
def captured(monkeypatch, tmp_path):
    from matplotlib.figure import Figure

    drawn = Captured()
    drawn.folder = str(tmp_path / "figures")

    def savefig(fig, path, **_):
        drawn[os.path.splitext(os.path.basename(path))[0]] = fig

    monkeypatch.setattr(Figure, "savefig", savefig)
    return drawn


def test_importing_the_figures_selects_no_backend_and_changes_no_setting():
    # Raw rcParams (dict's own view: reading "backend" through RcParams would resolve it).
    code = ("import matplotlib\n"
            "before = dict.copy(matplotlib.rcParams)\n"
            "import flexarm.figures, flexarm.animation, flexarm.quicklook\n"
            "after = dict.copy(matplotlib.rcParams)\n"
            "print(sorted(key for key in before.keys() | after.keys()\n"
            "             if before.get(key) != after.get(key)))\n")
    env = {key: value for key, value in os.environ.items() if key != "MPLBACKEND"}
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                         check=True).stdout
    assert out.strip() == "[]"


def test_the_figures_style_holds_only_while_they_are_drawn(diverging_study, captured):
    import matplotlib

    grid = matplotlib.rcParams["axes.grid"]
    figures.sampling_figures(diverging_study, captured.folder)
    assert matplotlib.rcParams["axes.grid"] == grid
    ax = captured["sampling_tip_deflections"].axes[0]
    assert ax.xaxis.get_gridlines()[0].get_visible()  # drawn with the style's grid


def test_path_error_of_a_run_is_the_distance_to_its_desired_polyline(tmp_path):
    # A tip 3 mm outside the semicircle, half a second late: 3 mm from the path, far more from
    # the point it should be at.
    trajectory = flexarm.Trajectory(**SEMICIRCLE)
    t = np.arange(0.0, 2.5, 2e-3)
    desired = trajectory.evaluate(t)["position"]
    late = trajectory.evaluate(np.clip(t - 0.5, 0.0, None))["position"]
    centre = np.array([0.75, 0.0])
    tip = centre + (late - centre) * (0.153 / 0.15)
    os.makedirs(tmp_path / "semi")
    _write_run(str(tmp_path), "semi", "late", {"t": t, "theta_1": t, "x": tip[:, 0],
                                                "y": tip[:, 1], "x_ref": desired[:, 0],
                                                "y_ref": desired[:, 1]}, {"complete": True})
    _write_study(str(tmp_path), "semi", [{"name": "late", "label": "late"}])
    run = load_study(str(tmp_path), "semi").run("late")
    assert np.abs(run.path_error - 0.003).max() < 2e-6
    assert figures.tip_error(run).max() > 0.1


@pytest.fixture
def diverging_study(tmp_path):
    """Two runs: one that completes with deflections of a few mm, one that blows up at 0.05 s."""
    root = str(tmp_path)
    os.makedirs(os.path.join(root, "sampling"))
    t = np.arange(0.0, 2.0 + 1e-9, 1e-3)
    smooth = {"t": t, "theta_1": 0 * t, "theta_2": 0 * t,
              "tip_deflection_1": 0.004 * np.sin(3 * t), "tip_deflection_2": 0.001 * np.sin(5 * t),
              "torque_1": np.sin(t), "torque_2": np.cos(t), "x": 0.9 - 0.01 * t,
              "y": 0.01 * t, "x_ref": 0.9 - 0.01 * t, "y_ref": 0.0 * t}
    _write_run(root, "sampling", "steady", smooth, {"complete": True, "time_reached": 2.0})
    short = t[t <= 0.05]
    blowup = np.exp(short / 0.004) * 1e-6
    _write_run(root, "sampling", "wild",
               {"t": short, "theta_1": 0 * short, "theta_2": 0 * short,
                "tip_deflection_1": blowup, "tip_deflection_2": -blowup,
                "torque_1": 1e3 * blowup, "torque_2": -1e3 * blowup, "x": 0.9 + blowup,
                "y": blowup, "x_ref": 0.9 - 0.01 * short, "y_ref": 0.0 * short},
               {"complete": False, "time_reached": 0.05,
                "message": "the simulation diverged at t = 0.05 s"})
    _write_study(root, "sampling", [{"name": "steady", "label": "steady"},
                                    {"name": "wild", "label": "wild"}])
    return load_study(root, "sampling")


def test_a_diverged_run_does_not_set_the_scale(diverging_study, captured):
    records = figures.sampling_figures(diverging_study, captured.folder)
    assert {r.name for r in records} == {"sampling_tip_deflections", "sampling_tip_path",
                                         "sampling_torques"}
    fig = captured["sampling_tip_deflections"]
    titled = {ax.get_title(): ax for ax in fig.axes}
    link1 = titled["Tip deflection of link 1"]
    low, high = link1.get_ylim()
    assert 4.0 <= high < 5.0 and -5.0 < low <= -4.0  # the steady run's ±4 mm, not the blow-up
    labels = [text.get_text() for text in link1.get_legend().get_texts()]
    assert "wild: diverged at t = 0.05 s" in labels
    # The diverged curve stops just past the edge, and a marker sits on the edge at 0.05 s.
    lines = [line for line in link1.get_lines() if len(line.get_xdata()) > 1]
    wild = [line for line in lines if np.max(line.get_xdata()) <= 0.05]
    assert wild and max(np.max(line.get_ydata()) for line in wild) < 50
    markers = [line for line in link1.get_lines() if line.get_marker() == "X"
               and len(line.get_xdata()) == 1]
    assert any(line.get_xdata()[0] == pytest.approx(0.05)
               and line.get_ydata()[0] == pytest.approx(high) for line in markers)
    # Zoomed panels show the first milliseconds where it diverged.
    assert any(ax.get_title().startswith("zoom") and ax.get_xlim()[1] < 0.1 for ax in fig.axes)
    torques = captured["sampling_torques"].axes
    assert max(ax.get_ylim()[1] for ax in torques) < 2.0


def test_free_fall_follows_the_rigid_pendulum_and_keeps_its_energy(fake_output):
    study = load_study(fake_output, "free_fall")
    run = study.runs[0]
    t, theta, chain = figures.rigid_reference(run)
    assert list(chain.lengths) == [1.0, 1.0] and list(chain.mass_per_length) == [1.0, 1.0]
    assert chain.gravity == pytest.approx(9.81)
    early = t <= 2.0
    for i in range(2):
        deviation = np.degrees(run.column(f"theta_{i + 1}") - theta[:, i])
        assert np.abs(deviation[early]).max() < 0.02  # degrees; the swing is 5-10 degrees
    error = figures.energy_error(run)
    assert error["scale"] > 1e-3  # J exchanged between kinetic and potential
    assert np.abs(error["relative"]).max() < 1e-5
    assert error["source"] == "timeseries.csv"  # the rates dtheta_i and dd_i_j, not a re-run


def test_the_velocities_are_the_rate_columns_of_the_timeseries(fake_output):
    run = load_study(fake_output, "free_fall").runs[0]
    model = flexarm.Model.from_scenario(run.scenario_path())
    v, source = figures.run_velocities(run, model)
    assert v.shape == (len(run.column("t")), model.coordinate_count)
    assert np.array_equal(v[:, 1], run.column("dd_1_1"))
    run.timeseries.pop("dd_2_2")
    v, source = figures.run_velocities(run, model)
    assert v is None and "dd_2_2" in source


def test_the_rigid_chain_is_flexarms_rigid_arm_and_conserves_energy():
    # An independent check of the rigid equations: flexarm with rigid links (no modes), hub
    # inertias, a load at the elbow and a payload, against RigidChain's own Lagrange equations,
    # and the chain flexarm's Model describes.
    links = [flexarm.LinkParameters(0.7, 1.3, modes=0, hub_inertia=0.02, tip_mass=0.3,
                                    tip_inertia=0.004),
             flexarm.LinkParameters(0.5, 0.8, modes=0, hub_inertia=0.01)]
    model = flexarm.Model(links, payload_mass=0.2, payload_inertia=0.003, gravity=9.81)
    chain = figures.RigidChain(np.array([0.7, 0.5]), np.array([1.3, 0.8]),
                               np.array([0.02, 0.01]), 0.2, 0.003, 9.81,
                               tip_mass=np.array([0.3, 0.0]), tip_inertia=np.array([0.004, 0.0]))
    from_model = figures.RigidChain.from_model(model)
    for name in ("lengths", "mass_per_length", "hub_inertia", "payload_mass", "payload_inertia",
                 "gravity", "tip_mass", "tip_inertia"):
        assert np.array_equal(getattr(from_model, name), getattr(chain, name)), name
    theta0, dtheta0 = np.array([0.3, 1.1]), np.array([0.5, -1.0])
    result = flexarm.simulate(model, q0=theta0, v0=dtheta0, duration=2.0, output_step=0.01,
                              rtol=1e-11, atol=1e-12)
    theta, rate = chain.simulate(theta0, dtheta0, result.t)
    assert np.abs(theta - result.q).max() < 1e-6
    energies = [chain.energy(np.cumsum(th), np.cumsum(w)) for th, w in zip(theta, rate)]
    flexarm_energy = flexarm.energy_history(model, result.q, result.v)["total"]
    assert np.ptp(energies) < 1e-8
    assert energies[0] == pytest.approx(flexarm_energy[0], abs=1e-9)


def test_points_of_the_path_are_timed_where_the_tip_passes_them():
    trajectory = flexarm.Trajectory(start=[0.9, 0.0], segments=SEMICIRCLE["segments"] + [
        {"type": "line", "to": [0.9, 0.0], "duration": 1.0, "timing": "bang_bang"}])
    t = np.arange(0.0, 3.0 + 1e-9, 0.01)
    position = trajectory.evaluate(t)["position"]
    data = {"payload_kg": np.zeros_like(t), "t": t, "x_ref": position[:, 0],
            "y_ref": position[:, 1]}
    points = [{"name": "P1", "where": "start of the arc", "tip": [0.9, 0.0]},
              {"name": "P2", "tip": [0.75 + 0.15 / np.sqrt(2), 0.15 / np.sqrt(2)]},
              {"name": "P3", "tip": [0.6, 0.0]}, {"name": "P4", "tip": [0.75, 0.0]}]
    times = {name: time for name, _, time in figures.point_times(data, points)}
    # P1 is also the end of the line (t = 3 s): the earliest passage counts. P2, a quarter of
    # the arc's bang-bang sweep: 2 (t / 2)^2 = 1/4.
    assert times == pytest.approx({"P1": 0.0, "P2": 0.71, "P3": 2.0, "P4": 2.5}, abs=0.006)


def _semicircle_and_line(step):
    """The paper's path (the arc in 2 s, the line back in 1 s) sampled every `step` s."""
    trajectory = flexarm.Trajectory(start=[0.9, 0.0], segments=SEMICIRCLE["segments"] + [
        {"type": "line", "to": [0.9, 0.0], "duration": 1.0, "timing": "bang_bang"}])
    t = np.arange(0.0, 3.5 + 1e-9, step)  # and half a second at rest at the end
    return t, trajectory.evaluate(t)["position"]


def test_the_segments_end_where_the_desired_tip_comes_to_rest_between_motions():
    for step in (0.01, 0.1, 0.03):
        t, position = _semicircle_and_line(step)
        data = {"t": t, "x_ref": position[:, 0], "y_ref": position[:, 1]}
        ends = figures.segment_ends(data)
        assert len(ends) == 1 and abs(ends[0] - 2.0) <= step + 1e-12
    assert figures.segment_ends({"t": t[t <= 2.0], "x_ref": position[t <= 2.0, 0],
                                 "y_ref": position[t <= 2.0, 1]}) == []  # the arc alone


def test_the_frequency_figure_marks_the_points_and_the_junction(fake_output, tmp_path, captured):
    # The fake study's modes, along the arc and the line back (a row every 0.1 s).
    t, position = _semicircle_and_line(0.1)
    study = load_study(fake_output, "frequencies")
    fake = read_csv_columns(os.path.join(study.folder, "frequency_along_path.csv"))
    frequency = np.interp(t, fake["t"], fake["frequency_hz"])
    os.makedirs(tmp_path / "frequencies")
    np.savetxt(tmp_path / "frequencies" / "frequency_along_path.csv",
               np.column_stack([0 * t, t, position, frequency, 0.02 + 0 * t]), delimiter=",",
               header="payload_kg,t,x_ref,y_ref,frequency_hz,damping_ratio", comments="")
    _write_study(str(tmp_path), "frequencies", [], tables=study.tables)
    figures.frequencies_figures(load_study(str(tmp_path), "frequencies"), captured.folder)
    ax = captured["frequencies_along_path"].axes[0]
    names = [text.get_text() for text in ax.texts]
    assert {"P1", "P2", "P3", "P4"} <= set(names)  # the points of the shipped study file
    junction = next(text for text in ax.texts if text.get_text() == "arc | line")
    assert junction.xy[0] == pytest.approx(2.0)  # the arc ends at 2 s
    vertical = {round(float(line.get_xdata()[0]), 2) for line in ax.get_lines()
                if len(set(line.get_xdata())) == 1}
    assert {0.0, 0.7, 2.0, 2.5} <= vertical


def test_every_shaper_has_its_own_colour(tmp_path, captured):
    root = str(tmp_path)
    os.makedirs(os.path.join(root, "shapers"))
    t = np.arange(0.0, 1.0, 1e-3)
    entries = []
    kinds = ["zv", "zvd", "zvdd", "zvddd", "mzv", "ei", "ei2", "ei3", "si"]
    for k, name in enumerate(["unshaped"] + kinds):
        _write_run(root, "shapers", name, {"t": t, "theta_1": 0 * t, "theta_2": 0 * t,
                                           "tip_deflection_1": np.sin((k + 1) * t),
                                           "tip_deflection_2": np.cos((k + 1) * t)},
                   {"complete": True})
        entries.append({"name": name, "label": name.upper(),
                        "shaper": None if name == "unshaped" else name})
    _write_study(root, "shapers", entries)
    figures.shaper_tip_deflections_figure(load_study(root, "shapers"), captured.folder)
    fig = captured["shapers_tip_deflections"]
    colours = {}
    for ax in fig.axes:
        for line in ax.get_lines():
            if not line.get_label().startswith("_"):
                colours.setdefault(line.get_label(), set()).add(line.get_color())
    assert set(colours) == {"UNSHAPED"} | {kind.upper() for kind in kinds}
    assert colours["UNSHAPED"] == {figures.UNSHAPED}
    shaper_colours = [next(iter(colours[kind.upper()])) for kind in kinds]
    assert all(len(colours[kind.upper()]) == 1 for kind in kinds)
    assert len(set(shaper_colours)) == len(kinds)
    assert not {figures.UNSHAPED, figures.RIGID, figures.DESIRED} & set(shaper_colours)
    legend = fig.axes[0].get_legend() or fig.axes[1].get_legend()
    assert legend is not None


def test_hub_angle_commands_are_dashed_in_their_runs_colour(fake_output, captured):
    figures.semicircle_figures(load_study(fake_output, "semicircle"), captured.folder)
    ax = captured["semicircle_hub_angles"].axes[0]
    responses = {line.get_color() for line in ax.get_lines()
                 if line.get_linestyle() == "-" and len(line.get_xdata()) > 1}
    commands = {line.get_color() for line in ax.get_lines()
                if line.get_linestyle() == "--" and len(line.get_xdata()) > 1}
    assert {figures.UNSHAPED, figures.SHAPED} <= responses
    assert {figures.UNSHAPED, figures.SHAPED} <= commands
    labels = [text.get_text() for text in ax.get_legend().get_texts()]
    assert any("response" in label for label in labels)
    assert any("command" in label for label in labels)


def test_tracking_figures_lead_with_the_error_to_the_path(fake_output, captured):
    figures.semicircle_figures(load_study(fake_output, "semicircle"), captured.folder)
    titles = [ax.get_title() for ax in captured["semicircle_tip_path"].axes]
    assert titles.index(figures.PATH_ERROR_TITLE) < titles.index(figures.TIME_ALIGNED_TITLE)
    assert "includes the shaper's delay" in figures.TIME_ALIGNED_TITLE


def test_a_comparison_study_has_no_figures():
    study = Study(root="", name="paper_comparison", title="", text="", kind="comparison")
    study.runs.append(Run(study, "x", "x", None, None, None, None, False, {}))
    assert figures.study_figures(study, "unused") == []


def test_a_study_figures_does_not_know_is_drawn_per_path_in_distinct_colours(tmp_path, captured):
    # Runs on two paths, three of them shaped: one set of figures per path, no shared colour.
    root = str(tmp_path)
    os.makedirs(os.path.join(root, "path_shaping"))
    t = np.arange(0.0, 1.0, 1e-2)
    entries = []
    for path, x_end in (("semicircle", 0.6), ("BS1", 0.4)):
        for kind, shaper in (("unshaped", None), ("joint-space ZVDD", "zvdd"),
                             ("path-space ZVDD", "zvdd")):
            name = f"{path}_{kind.split()[0]}".lower().replace("-", "_")
            x_ref = 0.9 + (x_end - 0.9) * t
            _write_run(root, "path_shaping", name,
                       {"t": t, "theta_1": t, "theta_2": -t, "tip_deflection_1": 0 * t,
                        "tip_deflection_2": 0 * t, "x": x_ref, "y": 0 * t, "x_ref": x_ref,
                        "y_ref": 0 * t, "theta_ref_1": t, "theta_ref_2": -t},
                       {"complete": True})
            entries.append({"name": name, "label": f"{path}, {kind}", "shaper": shaper})
    _write_study(root, "path_shaping", entries)
    study = load_study(root, "path_shaping")
    groups = figures.path_groups(study.runs)
    assert [name for name, _ in groups] == ["semicircle", "BS1"]
    records = figures.study_figures(study, captured.folder)
    assert {r.name for r in records} == {f"path_shaping_{g}_{kind}" for g in ("semicircle", "bs1")
                                         for kind in ("hub_angles", "tip_deflections",
                                                      "tip_path")}
    ax = captured["path_shaping_semicircle_tip_path"].axes[0]
    colours = {line.get_label(): line.get_color() for line in ax.get_lines()
               if not line.get_label().startswith("_")}
    assert colours["semicircle, unshaped"] == figures.UNSHAPED
    assert colours["semicircle, joint-space ZVDD"] == figures.SHAPED
    assert len(set(colours.values())) == len(colours)
    assert not figures.run_style_override  # the study's colours do not leak into the next
