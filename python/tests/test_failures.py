"""Failures are never silent from Python (docs/interface.md, "Python"): a run that does not complete
raises flexarm.SimulationError with the rows so far, unless asked not to; every warning of a run is
also a flexarm.FlexarmWarning; a sweep keeps each run's status in its table and never raises."""

import warnings

import numpy as np
import pytest

import flexarm

# One aluminium link, 0.8 m, 40 x 3 mm, a 0.2 kg payload under a soft PD: a move of 90 "radians"
# (degrees under a radian key) bends it past its own length within a fraction of a second.
ALUMINIUM = """arm:
  payload: {mass: 0.2, inertia: 1.0e-4}
  links:
    - {length: 0.8, density: 2700, youngs_modulus: 70.0e9,
       section: {width: 0.04, thickness: 0.003}, modes: 3, hub_inertia: 0.02}
control: {kp: [2], kd: [0.5]}
trajectory:
  start_theta: [0]
  segments:
    - {type: joint, to: [TARGET], duration: 1.5, timing: quintic}
simulation: {output_step: 0.002}
"""


def aluminium(target):
    return ALUMINIUM.replace("TARGET", str(target))


def test_a_diverged_run_raises_with_its_rows():
    with pytest.warns(flexarm.FlexarmWarning, match="if degrees were meant"):
        with pytest.raises(flexarm.SimulationError, match="tip deflection exceeded") as raised:
            flexarm.run(aluminium(90))
    result = raised.value.result
    assert isinstance(result, flexarm.Result)
    assert not result.complete
    assert result.summary["within_model"] is False
    assert 0 < len(result) < 1000
    # The rows so far are the run's: the tip deflection grows to a fair fraction of the length.
    assert np.abs(result.tip_deflection).max() > 0.1 * 0.8


def test_asked_not_to_it_returns_the_incomplete_result():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", flexarm.FlexarmWarning)
        result = flexarm.run(aluminium(90), raise_on_failure=False)
    assert not result.complete
    assert result.summary["time_reached"] < 1.5


def test_a_plausible_run_gives_no_warning_and_is_within_the_model():
    with warnings.catch_warnings():
        warnings.simplefilter("error", flexarm.FlexarmWarning)
        result = flexarm.run(aluminium(1.5708))
    assert result.complete and result.summary["within_model"] is True


def test_each_warning_of_a_run_is_a_flexarm_warning():
    text = aluminium(1.5708).replace("youngs_modulus: 70.0e9", "youngs_modulus: 70")
    with pytest.warns(flexarm.FlexarmWarning) as caught:
        result = flexarm.run(text, raise_on_failure=False)
    issued = [str(w.message) for w in caught if issubclass(w.category, flexarm.FlexarmWarning)]
    assert issued == result.summary["warnings"]
    assert any("if GPa were meant, give 7e+10" in message for message in issued)


def test_simulate_raises_when_the_arm_diverges():
    link = flexarm.LinkParameters(length=0.8, mass_per_length=0.324, flexural_rigidity=6.3,
                                  modes=2)
    model = flexarm.Model([link])
    with pytest.raises(flexarm.SimulationError) as raised:
        flexarm.simulate(model, duration=1.0, controller=lambda t, q, v: np.array([500.0]))
    assert not raised.value.result.complete
    quiet = flexarm.simulate(model, duration=1.0, controller=lambda t, q, v: np.array([500.0]),
                             raise_on_failure=False)
    assert not quiet.complete


def test_a_sweep_keeps_each_runs_status_and_never_raises(tmp_path):
    scenario = tmp_path / "aluminium.yaml"
    scenario.write_text(aluminium(1.5708))
    spec = tmp_path / "spec.yaml"
    spec.write_text(f"scenario: {scenario}\nmode: grid\nparameters:\n"
                    "  - {key: \"trajectory.segments[0].to[0]\", values: [1.5708, 90]}\n")
    frame = flexarm.sweep(str(spec), threads=1, progress=False)
    assert list(frame["complete"]) == [1, 0]
    assert list(frame["within_model"]) == [1, 0]
