"""Scenario files and runs through the bindings."""

import json
import os

import numpy as np
import pytest

import flexarm


def test_bad_scenario_raises_with_the_file_and_the_key(tmp_path):
    path = tmp_path / "bad_arm.yaml"
    path.write_text("arm:\n  links:\n    - {length: -0.5, mass_per_length: 1.0, "
                    "flexural_rigidity: 10.0, modes: 2}\n")
    with pytest.raises(flexarm.InputError) as error:
        flexarm.load_scenario(str(path))
    message = str(error.value)
    assert str(path) in message
    assert "arm.links[0].length" in message
    assert isinstance(error.value, ValueError)
    # The same through Model.from_scenario and run().
    with pytest.raises(flexarm.InputError, match="length"):
        flexarm.Model.from_scenario(str(path))
    with pytest.raises(flexarm.InputError, match="bad_arm.yaml"):
        flexarm.run(str(path))


def test_unknown_key_is_an_error(tmp_path):
    path = tmp_path / "typo.yaml"
    path.write_text("arm:\n  links:\n    - {length: 0.5, mass_per_length: 1.0, "
                    "flexural_rigidity: 10.0, modes: 2}\nsimulaton: {duration: 1.0}\n")
    with pytest.raises(flexarm.InputError, match="simulaton"):
        flexarm.load_scenario(str(path))


def test_missing_file_names_it():
    with pytest.raises(flexarm.InputError, match="no_such_file.yaml"):
        flexarm.load_scenario("no_such_file.yaml")


def test_parse_scenario_from_text():
    scenario = flexarm.parse_scenario(
        "arm:\n  links:\n    - {length: 0.5, mass_per_length: 1.0, flexural_rigidity: 10.0, "
        "modes: 1}\ninitial: {theta_deg: [30]}\ncontrol: {kp: [5], kd: [1]}\n", "inline")
    q, v = scenario.initial_state()
    assert q[0] == pytest.approx(np.radians(30))
    assert np.allclose(scenario.kp, [5]) and np.allclose(scenario.kd, [1])
    assert scenario.model().coordinate_count == 2


def test_run_matches_the_files_it_writes(tmp_path, paper_arm):
    result = flexarm.run(paper_arm, output_dir=tmp_path / "out")
    assert result.summary["complete"] is True
    assert os.path.isfile(tmp_path / "out" / "timeseries.csv")
    with open(tmp_path / "out" / "summary.json", encoding="utf-8") as stream:
        assert json.load(stream)["rows"] == len(result.t)
    assert result.t[0] == 0.0 and result.t[-1] == pytest.approx(3.0)
    # The arm starts at rest at the IK of (0.9, 0) and PD holds it there.
    assert np.allclose(result["x"], 0.9, atol=1e-9) and np.allclose(result["y"], 0.0, atol=1e-9)


def test_run_and_simulate_agree(free_fall_scenario):
    scenario = flexarm.load_scenario(free_fall_scenario)
    model = scenario.model()
    q0, v0 = scenario.initial_state()
    direct = flexarm.simulate(model, q0=q0, v0=v0, duration=scenario.duration,
                              output_step=scenario.output_step, rtol=scenario.rtol,
                              atol=scenario.atol)
    piped = flexarm.run(free_fall_scenario)
    assert len(piped.t) == len(direct.t)
    rows = slice(0, 500)  # the first half second: chaotic motion makes later rows diverge
    assert np.allclose(piped["theta_1"][rows], direct.q[rows, 0], atol=1e-6)
    assert np.allclose(piped["tip_deflection_2"][rows], direct.tip_deflection[rows, 1],
                       atol=1e-7)
