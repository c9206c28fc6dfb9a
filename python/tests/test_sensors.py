"""What a real arm measures: the declared outputs (flexarm.outputs), and a digital controller that
reads named measurements, with noise and quantisation, once per sample."""

import re

import numpy as np
import pytest

import flexarm


def aluminium_link():
    link = flexarm.LinkParameters(0.8, 2700 * 0.04 * 0.003, 70e9 * 0.04 * 0.003 ** 3 / 12,
                                  modes=3, hub_inertia=0.02, modal_damping=0.01, thickness=0.003)
    return flexarm.Model([link], payload_mass=0.2, payload_inertia=1e-4)


def test_outputs_declare_every_column_and_summary_key():
    names = {entry["name"] for entry in flexarm.outputs()}
    assert {"root_moment_{link}", "root_strain_{link}", "tip_acceleration_x", "settling_time",
            "max_abs_root_moment", "dd_{link}_{mode}"} <= names
    assert all(set(entry["in"]) <= {"timeseries", "summary", "sweep"} for entry in flexarm.outputs())
    run = flexarm.run(flexarm.data_dir() + "/scenarios/semicircle_zvdd.yaml")
    regexes = [re.compile("[0-9]+".join(re.escape(part) for part in
                                        re.split(r"\{[a-z]+\}", entry["name"])) + "$")
               for entry in flexarm.outputs()]
    for column in run.columns:
        assert any(regex.match(column) for regex in regexes), column
    for key in run.summary:
        assert any(regex.match(key) for regex in regexes), key


def test_a_digital_controller_is_called_once_per_sample_with_the_outputs_of_the_rows():
    arm = aluminium_link()
    calls = []

    def step(t, y):
        calls.append((t, dict(y)))
        return [10.0 * (0.3 - y["theta_1"]) - 2.0 * y["dtheta_1"]]

    law = flexarm.DigitalController(100.0, step, ["theta_1", "dtheta_1", "root_strain_1",
                                                  "tip_acceleration_y"])
    result = flexarm.simulate(arm, duration=1.0, controller=law)
    assert result.complete
    times = np.array([t for t, _ in calls])
    # Samples at 0, 10 ms, ..., 990 ms: the one at the end of the run would act on nothing.
    np.testing.assert_allclose(times, np.arange(100) * 0.01, atol=1e-12)
    rows = np.searchsorted(result.t, times - 1e-9)
    for (t, y), row in zip(calls, rows):
        assert result.t[row] == pytest.approx(t, abs=1e-12)
        for name in ("theta_1", "dtheta_1", "root_strain_1"):
            assert y[name] == pytest.approx(result[name][row], rel=1e-9, abs=1e-15), (t, name)
    # The torque is held between samples: one value per sample period.
    torque = result["torque_1"]
    assert np.all(torque[1:10] == torque[0])


def test_a_digital_pd_on_measured_angles_is_the_sampled_pd():
    arm = aluminium_link()
    command = flexarm.HoldCommand([0.3])
    sampled = flexarm.simulate(arm, duration=1.0, command=command,
                               controller=flexarm.PD([10.0], [2.0], sample_rate=200.0))
    digital = flexarm.simulate(arm, duration=1.0, controller=flexarm.DigitalController(
        200.0, lambda t, y: [10.0 * (0.3 - y["theta_1"]) - 2.0 * y["dtheta_1"]],
        ["theta_1", "dtheta_1"]))
    np.testing.assert_allclose(digital.q, sampled.q, rtol=0, atol=1e-12)


def test_noise_and_quantisation_are_what_the_converters_add():
    arm = aluminium_link()
    seen = []

    def step(t, y):
        seen.append((y["theta_1"], y["root_strain_1"]))
        return [0.0]

    law = flexarm.DigitalController(1000.0, step, ["theta_1", "root_strain_1"],
                                    noise={"theta_1": 1e-3}, quantization={"root_strain_1": 1e-7},
                                    seed=3)
    result = flexarm.simulate(arm, duration=1.0, controller=law,
                              q0=np.r_[0.0, 0.01, 0.0, 0.0])
    theta = np.array([a for a, _ in seen])
    strain = np.array([b for _, b in seen])
    true = result["theta_1"][::1][:len(theta)]
    error = theta - true
    assert abs(np.std(error) / 1e-3 - 1.0) < 0.1
    assert abs(np.mean(error)) < 3e-3 / np.sqrt(len(error)) * 3
    assert np.allclose(strain / 1e-7, np.round(strain / 1e-7), atol=1e-6)
    assert np.max(np.abs(strain)) > 1e-6  # the strip vibrates


def test_a_measurement_that_is_no_output_is_refused():
    with pytest.raises(flexarm.InputError, match=r"measurements\[1\]: expected an output"):
        flexarm.simulate(aluminium_link(), duration=0.1, controller=flexarm.DigitalController(
            100.0, lambda t, y: [0.0], ["theta_1", "strain_gauge"]))
