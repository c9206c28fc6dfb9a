"""Figures of merit of any Result (flexarm.metrics), against closed forms and against the figures
the C++ pipeline computes as the rows arrive (an independent formulation: exact distance to the
path there, distance to a polyline through the desired points here)."""

import math
from types import SimpleNamespace

import numpy as np
import pytest

import flexarm


@pytest.fixture(scope="module")
def shaped_run(data_dir):
    return flexarm.run(f"{data_dir}/scenarios/semicircle_zvdd.yaml")


def test_the_distance_to_a_circle_is_the_radial_offset():
    # The tip runs 2 mm outside a circle of radius 0.15 m sampled every 1 ms at 0.5 rad/s.
    t = np.arange(0.0, 2.0, 1e-3)
    angle = 0.5 * t
    on_circle = np.column_stack([0.75 + 0.15 * np.cos(angle), 0.15 * np.sin(angle)])
    outside = np.column_stack([0.75 + 0.152 * np.cos(angle), 0.152 * np.sin(angle)])
    run = SimpleNamespace(t=t, tip=outside, tip_ref=on_circle)
    # Chords of 75 µm on R = 0.15 m are off the circle by c^2 / (8 R) < 1e-8 m.
    assert np.abs(flexarm.error_to_path(run) - 0.002).max() < 1e-8
    # Time-aligned, the same points at the same times: the radial offset too.
    assert np.abs(flexarm.tracking_error(run) - 0.002).max() < 1e-12


def test_settling_time_of_a_decaying_deflection():
    sigma, amplitude, tolerance, step = 2.0, 5e-3, 1e-4, 1e-3
    t = np.arange(0.0, 4.0, step)
    run = SimpleNamespace(t=t, tip_deflection=np.column_stack([amplitude * np.exp(-sigma * t),
                                                               np.zeros_like(t)]))
    exact = math.log(amplitude / tolerance) / sigma
    assert abs(flexarm.settling_time(run, tolerance) - exact) <= step
    assert flexarm.settling_time(run, tolerance, link=1) == 0.0
    # Still outside at the last row: None, and the reason as a FlexarmWarning.
    with pytest.warns(flexarm.FlexarmWarning, match="does not settle within the run"):
        assert flexarm.settling_time(run, 1e-9) is None


def test_the_figures_agree_with_the_pipelines(shaped_run):
    summary = shaped_run.summary
    np.testing.assert_allclose(flexarm.peak_tip_deflection(shaped_run),
                               summary["max_abs_tip_deflection"], rtol=1e-12)
    np.testing.assert_allclose(flexarm.peak_torque(shaped_run), summary["max_abs_torque"],
                               rtol=1e-12)
    residual = flexarm.residual_motion(shaped_run)
    assert residual["measured"] and residual["from_time"] == summary["residual"]["from_time"]
    np.testing.assert_allclose(residual["max_abs_tip_deflection"],
                               summary["residual"]["max_abs_tip_deflection"], rtol=1e-12)
    assert residual["max_tip_distance"] == pytest.approx(summary["residual"]["max_tip_distance"],
                                                         rel=1e-9)
    # Per segment: the time-aligned error is the same maximum; the distance to the path differs
    # only by the polyline's chords (0.5 mm long at most on R = 0.15 m: under 1e-6 m).
    times = [0.0, 2.0, 3.0]  # the scenario's arc and line (a segment's rows end at its end)
    aligned, to_path = flexarm.tracking_error(shaped_run), flexarm.error_to_path(shaped_run)
    t = shaped_run.t
    for k, segment in enumerate(summary["tracking"]["segments"]):
        rows = (t >= times[k] - 1e-12) & (t <= times[k + 1] + 1e-12)
        assert aligned[rows].max() == pytest.approx(segment["max_error_time_aligned"], rel=1e-9)
        assert abs(to_path[rows].max() - segment["max_error_to_path"]) < 1e-6


def test_a_run_without_a_command_needs_its_window(paper_arm):
    arm = flexarm.Model.from_scenario(paper_arm)
    q0 = np.zeros(arm.coordinate_count)
    q0[1] = 1e-3
    free = flexarm.simulate(arm, q0=q0, duration=0.2)
    with pytest.raises(ValueError, match="after="):
        flexarm.residual_motion(free)
    late = flexarm.residual_motion(free, after=0.5)
    assert not late["measured"] and math.isnan(late["max_tip_distance"])
    with pytest.raises(ValueError, match="no command"):
        flexarm.tracking_error(free)
