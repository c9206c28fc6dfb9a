"""Trajectories and rigid kinematics through the bindings."""

import numpy as np
import pytest

import flexarm

SEMICIRCLE = dict(start=[0.9, 0.0], segments=[
    {"type": "arc", "center": [0.75, 0.0], "sweep_deg": 180, "duration": 2.0,
     "timing": "bang_bang"},
    {"type": "line", "to": [0.9, 0.0], "duration": 1.0, "timing": "quintic"}])
LINKS = [0.5, 0.5]


def test_trajectory_ends_where_it_should_and_rests():
    trajectory = flexarm.Trajectory(**SEMICIRCLE)
    assert trajectory.duration == pytest.approx(3.0)
    assert trajectory.segment_times == pytest.approx([0.0, 2.0, 3.0])
    half = trajectory.evaluate(2.0)
    assert half["position"] == pytest.approx([0.6, 0.0], abs=1e-12)
    end = trajectory.evaluate(np.array([3.0, 4.0]))
    assert np.allclose(end["position"], [[0.9, 0.0], [0.9, 0.0]], atol=1e-12)
    assert np.allclose(end["velocity"], 0.0) and end["holding"].all()
    assert np.allclose(trajectory.end, [0.9, 0.0])


def test_arc_keeps_its_radius_and_velocity_is_the_derivative():
    trajectory = flexarm.Trajectory(**SEMICIRCLE)
    t = np.linspace(0.0, 2.0, 401)
    sample = trajectory.evaluate(t)
    radius = np.hypot(sample["position"][:, 0] - 0.75, sample["position"][:, 1])
    assert np.allclose(radius, 0.15, atol=1e-12)
    assert np.all(sample["position"][1:-1, 1] > 0)  # counter-clockwise from (0.9, 0): upper half
    numeric = np.gradient(sample["position"], t, axis=0)
    assert np.allclose(numeric[2:-2], sample["velocity"][2:-2], atol=2e-3)
    assert np.allclose(trajectory.segment_length(0), 0.15 * np.pi)


def test_bspline_segment_starts_and_ends_at_its_control_points():
    points = [[0.9, 0.0], [0.8, 0.3], [0.5, 0.4], [0.3, 0.2]]
    trajectory = flexarm.Trajectory([0.9, 0.0], [{"type": "bspline", "degree": 3,
                                                  "control_points": points, "duration": 2.0}])
    assert np.allclose(trajectory.evaluate(0.0)["position"], points[0])
    assert np.allclose(trajectory.evaluate(2.0)["position"], points[-1])


def test_rigid_inverse_kinematics_round_trip():
    arm = flexarm.RigidArm(LINKS)
    for tip in ([0.9, 0.0], [0.3, 0.5], [-0.2, 0.6]):
        for elbow in ("up", "down"):
            theta = arm.inverse(tip, elbow)
            assert np.allclose(arm.tip_position(theta), tip, atol=1e-12)
            assert (theta[1] < 0) == (elbow == "up")
    up = arm.inverse([0.9, 0.0], "up")
    assert np.allclose(up, [0.45102681179626236, -0.9020536235925247])
    assert np.allclose(arm.joint_positions(up)[-1], [0.9, 0.0])
    with pytest.raises(ValueError, match="reach"):
        arm.inverse([2.0, 0.0])


def test_joint_reference_puts_the_rigid_tip_on_the_path():
    trajectory = flexarm.Trajectory(**SEMICIRCLE)
    reference = flexarm.PathInverseKinematics(trajectory, LINKS)
    arm = flexarm.RigidArm(LINKS)
    t = np.linspace(0.0, 3.0, 61)
    theta = reference.evaluate(t)["theta"]
    tips = np.array([arm.tip_position(row) for row in theta])
    assert np.allclose(tips, trajectory.evaluate(t)["position"], atol=1e-9)
    # Rates realise the tip velocity: J theta_dot = p_dot.
    sample = reference.evaluate(1.3)
    velocity = arm.jacobian(sample["theta"]) @ sample["theta_rate"]
    assert np.allclose(velocity, trajectory.evaluate(1.3)["velocity"], atol=1e-10)


def test_bad_segments_name_the_key():
    with pytest.raises(flexarm.InputError, match=r"segments\[0\]\.sweep_deg"):
        flexarm.Trajectory([0.9, 0.0], [{"type": "arc", "center": [0.75, 0.0], "duration": 1.0}])
    with pytest.raises(flexarm.InputError, match=r"segments\[1\]\.colour"):
        flexarm.Trajectory([0.9, 0.0], [{"type": "line", "to": [0.8, 0.0], "duration": 1.0},
                                        {"type": "line", "to": [0.7, 0.0], "duration": 1.0,
                                         "colour": "red"}])
    with pytest.raises(flexarm.InputError, match="out of reach"):
        flexarm.PathInverseKinematics(flexarm.Trajectory([0.9, 0.0], [
            {"type": "line", "to": [1.5, 0.0], "duration": 1.0}]), LINKS)
