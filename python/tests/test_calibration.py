"""flexarm.run(..., sensitivities=...) and flexarm.fit from Python: the sensitivities against a
difference of whole runs, a fit of a known arm from noisy readings given as a dict, the fit's
refusals, and fit.json / fitted.yaml written by Fit.save."""

import json
import os

import numpy as np
import pytest

import flexarm as fa

ARM = """
arm:
  links:
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2,
       hub_inertia: 0.002, modal_damping: 0.01}
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2,
       hub_inertia: 0.001, modal_damping: 0.01}
  payload: {mass: 0.1}
trajectory:
  start: [0.9, 0.0]
  segments:
    - {type: line, to: [0.75, 0.15], duration: 1.0, timing: bang_bang}
control: {kp: [60, 40], kd: [4, 2]}
simulation: {duration: 2.0, output_step: 0.005, rtol: 1.0e-9, atol: 1.0e-11}
"""


def test_sensitivity_matches_a_difference_of_whole_runs():
    key = "arm.payload.mass"
    result = fa.run(ARM, sensitivities=[key])
    assert result.sensitivity_keys == [key]
    step = 1e-4
    tight = {"simulation.rtol": 1e-12, "simulation.atol": 1e-14}
    plus = fa.run(ARM, overrides={key: 0.1 + step, **tight})
    minus = fa.run(ARM, overrides={key: 0.1 - step, **tight})
    for column in ("tip_deflection_1", "torque_2", "x"):
        difference = (plus[column] - minus[column]) / (2 * step)
        sensitivity = result.sensitivity(key, column)
        assert sensitivity.shape == result[column].shape
        assert np.max(np.abs(sensitivity - difference)) <= 1e-4 * np.max(np.abs(difference))
    with pytest.raises(KeyError):
        result.sensitivity("arm.links[0].flexural_rigidity", "x")


def test_a_key_that_cannot_be_differentiated_is_named():
    with pytest.raises(fa.InputError, match=r"sensitivities: arm.links\[0\].modes: expected a "
                                            r"physical parameter"):
        fa.run(ARM, sensitivities=["arm.links[0].modes"])


def test_fit_recovers_a_known_arm_from_noisy_readings(tmp_path):
    truth = fa.run(ARM, overrides={"arm.links[0].flexural_rigidity": 3.5})
    rng = np.random.default_rng(7)
    data = {"t": truth["t"]}
    for column in ("tip_deflection_1", "tip_deflection_2", "torque_1"):
        clean = truth[column]
        data[column] = clean + 0.01 * np.sqrt(np.mean(clean ** 2)) * rng.standard_normal(clean.size)
    fitted = fa.fit(ARM, data, ["arm.links[0].flexural_rigidity"])
    assert fitted.converged, fitted.message
    value = fitted.values["arm.links[0].flexural_rigidity"]
    std = fitted.std["arm.links[0].flexural_rigidity"]
    assert abs(value / 3.5 - 1) < 0.01
    assert abs(value - 3.5) <= 3 * std
    assert fitted.initial["arm.links[0].flexural_rigidity"] == 3.78
    assert "3.5" in fitted.scenario or str(value)[:5] in fitted.scenario
    rerun = fa.run(fitted.scenario)
    np.testing.assert_array_equal(rerun.values, fitted.result.values)
    fitted.save(tmp_path)
    report = json.loads((tmp_path / "fit.json").read_text())
    assert report["parameters"]["arm.links[0].flexural_rigidity"]["value"] == value
    assert set(report["residual_rms"]) == {"tip_deflection_1", "tip_deflection_2", "torque_1"}
    assert os.path.isfile(tmp_path / "fitted.yaml") and os.path.isfile(tmp_path / "timeseries.csv")


def test_fit_refuses_bad_data():
    with pytest.raises(fa.InputError, match="t: expected times that increase strictly"):
        fa.fit(ARM, {"t": [0.0, 0.1, 0.1], "x": [0.9, 0.9, 0.9]},
               ["arm.links[0].flexural_rigidity"])
    with pytest.raises(fa.InputError, match="elbow: expected a column of the run's timeseries"):
        fa.fit(ARM, {"t": [0.0, 0.1], "elbow": [0.0, 0.0]}, ["arm.links[0].flexural_rigidity"])


SAMPLED_ARM = ARM.replace("hub_inertia: 0.002", "hub_inertia: 0.05").replace(
    "hub_inertia: 0.001", "hub_inertia: 0.02").replace(
    "control: {kp: [60, 40], kd: [4, 2]}", "control: {kp: [60, 40], kd: [1, 0.5], sample_rate: 1000}")
PRESCRIBED_ARM = SAMPLED_ARM.replace(
    "control: {kp: [60, 40], kd: [1, 0.5], sample_rate: 1000}", "control: {type: prescribed}")


@pytest.mark.parametrize("scenario, key, value", [
    (SAMPLED_ARM, "arm.payload.mass", 0.1),
    (SAMPLED_ARM, "control.kp[0]", 60.0),
    (PRESCRIBED_ARM, "arm.links[0].flexural_rigidity", 3.78),
])
def test_sensitivities_of_sampled_and_prescribed_arms(scenario, key, value):
    """A zero-order-hold controller (each perturbed arm samples its own moved state) and joints
    prescribed (only the modal coordinates integrate): the sensitivities against
    Richardson-extrapolated differences of whole runs at rtol 1e-12."""
    assert "sample_rate: 1000" in SAMPLED_ARM and "type: prescribed" in PRESCRIBED_ARM
    result = fa.run(scenario, overrides={"simulation.rtol": 1e-10, "simulation.atol": 1e-12},
                    sensitivities=[key])
    tight = {"simulation.rtol": 1e-12, "simulation.atol": 1e-14}
    step = 1e-3 * value

    def run(offset):
        return fa.run(scenario, overrides={**tight, key: value + offset})

    far, near = (run(step), run(-step)), (run(step / 2), run(-step / 2))
    for column in ("tip_deflection_1", "torque_1", "x", "dd_2_1"):
        coarse = (far[0][column] - far[1][column]) / (2 * step)
        fine = (near[0][column] - near[1][column]) / step
        difference = (4 * fine - coarse) / 3
        error = np.max(np.abs(result.sensitivity(key, column) - difference))
        assert error <= 1e-4 * np.max(np.abs(difference)), (column, error)
