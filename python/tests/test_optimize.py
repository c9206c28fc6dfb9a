"""flexarm.optimize: the shortest timing of the paper's semicircle and line (0 g) under the
residual path-space ZVDD leaves and a 0.5 N m torque bound, checked by runs of its own: the
optimised scenario's run, the arms of the band rebuilt from files and their closed-loop modes, and
the baseline run apart."""

import math
import os

import numpy as np
import pytest

import flexarm as fa

pytest.importorskip("scipy")


def first_link_mode_hz(scenario_path, theta):
    model = fa.Model.from_scenario(scenario_path)
    modes = fa.closed_loop_modes(model, theta, kp=[200.0, 200.0], kd=[10.0, 10.0])
    link = [f for f, share in zip(modes["frequency_hz"], modes["elastic_energy_fraction"])
            if share >= 0.5]
    return link[0]


@pytest.fixture(scope="module")
def semicircle(data_dir):
    return os.path.join(data_dir, "scenarios", "semicircle_flexible.yaml")


@pytest.fixture(scope="module")
def path_zvdd(semicircle):
    """Path-space ZVDD on the paper's task, watched for 2 s once its command rests (the window
    the optimiser watches, the scenario's own 5 s - 3 s)."""
    shaped = {"shaper.type": "zvdd", "shaper.frequency": "auto", "shaper.damping": "auto",
              "shaper.space": "path", "simulation.rtol": 1e-8, "simulation.atol": 1e-10}
    motion = fa.run(semicircle, shaped).summary["trajectory"]["motion_time"]
    run = fa.run(semicircle, {**shaped, "simulation.duration": motion + 2.0})
    return motion, run.summary["residual"]["max_tip_distance"]


@pytest.fixture(scope="module")
def optimum(semicircle, path_zvdd):
    return fa.optimize(semicircle, max_residual=path_zvdd[1], max_torque=0.5)


def test_shorter_than_path_space_zvdd_by_a_quarter(optimum, path_zvdd):
    assert optimum.motion_time <= 0.75 * path_zvdd[0]


def test_optimised_scenario_reproduces_the_report(optimum, tmp_path):
    optimum.save(tmp_path)
    again = fa.run(str(tmp_path / "optimized.yaml"))
    assert again.summary["trajectory"]["motion_time"] == pytest.approx(optimum.motion_time,
                                                                       abs=1e-12)
    residuals = optimum.report["constraints"]["max_residual"]["value"]
    nominal = residuals[len(residuals) // 2]  # the band's arms in order of frequency
    assert again.summary["residual"]["max_tip_distance"] == pytest.approx(nominal, rel=1e-9)
    peak = optimum.report["constraints"]["max_torque"]["value"]
    np.testing.assert_allclose(again.summary["max_abs_torque"], peak, rtol=1e-9)
    # The command stays on the geometric path: its rigid tip never leaves it.
    for segment in again.summary["tracking"]["segments"]:
        assert segment["command_max_deviation_from_path"] <= 1e-6
    assert max(again.summary["max_abs_torque"]) <= 0.5


def test_residual_bound_holds_across_the_band(optimum, path_zvdd, tmp_path):
    optimum.save(tmp_path)
    text = (tmp_path / "optimized.yaml").read_text()
    theta0 = fa.run(str(tmp_path / "optimized.yaml"))["theta_1"][0]
    start = None
    band = optimum.report["band"]
    nominal_hz = None
    for ratio, factor in zip(band["frequency_ratios"], band["stiffness_factors"]):
        assert "youngs_modulus: 210.0e9" in text
        scaled = text.replace("youngs_modulus: 210.0e9", f"youngs_modulus: {210e9 * factor!r}")
        path = tmp_path / f"arm_{ratio:.2f}.yaml"
        path.write_text(scaled)
        run = fa.run(str(path))
        if start is None:
            start = np.array([run["theta_1"][0], run["theta_2"][0]])
        hz = first_link_mode_hz(str(path), start)
        if math.isclose(ratio, 1.0):
            nominal_hz = hz
        assert run.summary["residual"]["max_tip_distance"] <= path_zvdd[1]
        band.setdefault("checked_hz", []).append(hz)
    assert theta0 == pytest.approx(start[0])
    for ratio, hz in zip(band["frequency_ratios"], band["checked_hz"]):
        assert hz / nominal_hz == pytest.approx(ratio, abs=1e-6)
    assert band["frequency_ratios"][0] == pytest.approx(0.9)
    assert band["frequency_ratios"][-1] == pytest.approx(1.1)
    assert 1.0 in band["frequency_ratios"]


def test_limits_no_timing_meets_name_the_binding_one(semicircle):
    with pytest.raises(fa.InputError, match="optimize.max_torque"):
        fa.optimize(semicircle, max_residual=1e-3, max_torque=1e-3, max_iterations=3)
    with pytest.raises(fa.InputError, match="optimize.max_torque"):
        fa.optimize(semicircle, max_residual=1e-3, max_torque=[0.5])
