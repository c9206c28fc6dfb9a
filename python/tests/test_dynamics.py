"""Model, dynamics, energies and modes through the bindings, checked against physics and numpy."""

import numpy as np
import pytest

import flexarm


@pytest.fixture(scope="module")
def arm(paper_arm):
    return flexarm.Model.from_scenario(paper_arm)


@pytest.fixture(scope="module")
def heavy_arm():
    # Built in code: three links, gravity, a payload, hubs and modal damping.
    links = [flexarm.LinkParameters(0.6, 1.2, 40.0, modes=2, hub_inertia=0.01, modal_damping=0.02),
             flexarm.LinkParameters.from_section(0.5, 2700.0, 70e9, 0.03, 0.003, modes=3),
             flexarm.LinkParameters(0.3, 0.8, 12.0, modes=1)]
    return flexarm.Model(links, payload_mass=0.2, payload_inertia=1e-4, gravity=9.81)


def random_state(model, seed):
    rng = np.random.default_rng(seed)
    n = model.coordinate_count
    q = rng.uniform(-1.0, 1.0, n)
    v = rng.uniform(-2.0, 2.0, n)
    for i, k in enumerate(model.joint_indices):
        q[k + 1: k + 1 + model.modes_per_link[i]] *= 0.01  # modest deflections, m
        v[k + 1: k + 1 + model.modes_per_link[i]] *= 0.1
    return q, v


def test_model_layout(heavy_arm):
    assert heavy_arm.link_count == 3
    assert heavy_arm.coordinate_count == 3 + 2 + 3 + 1
    assert heavy_arm.joint_indices == [0, 3, 7]
    assert heavy_arm.coordinate_names[:4] == ["theta_1", "d_1_1", "d_1_2", "theta_2"]
    section = heavy_arm.links[1]
    assert section.mass_per_length == pytest.approx(2700.0 * 0.03 * 0.003)
    assert section.flexural_rigidity == pytest.approx(70e9 * 0.03 * 0.003**3 / 12)
    assert heavy_arm.total_mass == pytest.approx(0.72 + section.mass_per_length * 0.5 + 0.24 + 0.2)


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_mass_matrix_is_symmetric_positive_definite(heavy_arm, seed):
    q, _ = random_state(heavy_arm, seed)
    mass = flexarm.mass_matrix(heavy_arm, q)
    assert mass.shape == (heavy_arm.coordinate_count,) * 2
    assert np.allclose(mass, mass.T, atol=1e-12 * np.abs(mass).max())
    assert np.linalg.eigvalsh(mass).min() > 0


@pytest.mark.parametrize("seed", [4, 5, 6])
def test_forward_dynamics_solves_the_equations_of_motion(heavy_arm, seed):
    q, v = random_state(heavy_arm, seed)
    torques = np.array([1.5, -0.7, 0.3])
    mass = flexarm.mass_matrix(heavy_arm, q)
    # Everything but inertia: h + g + K q + D v = inverse dynamics at zero acceleration.
    bias = flexarm.inverse_dynamics(heavy_arm, q, v, np.zeros_like(q))
    applied = np.zeros_like(q)
    applied[heavy_arm.joint_indices] = torques
    expected = np.linalg.solve(mass, applied - bias)
    acceleration = flexarm.forward_dynamics(heavy_arm, q, v, torques)
    assert np.allclose(acceleration, expected, rtol=1e-9, atol=1e-9 * np.abs(expected).max())
    # ... and inverse dynamics gives the torques back.
    assert np.allclose(flexarm.inverse_dynamics(heavy_arm, q, v, acceleration), applied, atol=1e-9)


def test_bias_splits_into_its_named_parts(heavy_arm):
    q, v = random_state(heavy_arm, 7)
    total = flexarm.inverse_dynamics(heavy_arm, q, v, np.zeros_like(q))
    parts = (flexarm.velocity_products(heavy_arm, q, v) + flexarm.gravity_forces(heavy_arm, q)
             + flexarm.elastic_forces(heavy_arm, q, v))
    assert np.allclose(total, parts, atol=1e-10)


def test_energies_are_consistent_with_the_mass_matrix_and_gravity(heavy_arm):
    q, v = random_state(heavy_arm, 8)
    energy = flexarm.energies(heavy_arm, q, v)
    mass = flexarm.mass_matrix(heavy_arm, q)
    assert energy["kinetic"] == pytest.approx(0.5 * v @ mass @ v, rel=1e-10)
    # g(q) = dV/dq: check by central differences of the gravity energy.
    step = 1e-6
    gradient = []
    for k in range(len(q)):
        dq = np.zeros_like(q)
        dq[k] = step
        gradient.append((flexarm.energies(heavy_arm, q + dq, v)["gravity"]
                         - flexarm.energies(heavy_arm, q - dq, v)["gravity"]) / (2 * step))
    assert np.allclose(gradient, flexarm.gravity_forces(heavy_arm, q), atol=1e-6)


def test_free_undamped_arm_conserves_energy(free_fall_scenario):
    # The validation arm (two 1 m links under gravity, no control, no damping), released from
    # the horizontal so that it swings through tens of joules.
    model = flexarm.load_scenario(free_fall_scenario).model()
    q0 = np.zeros(model.coordinate_count)
    q0[model.joint_indices] = [0.0, 0.5]
    v0 = np.zeros_like(q0)
    result = flexarm.simulate(model, q0=q0, v0=v0, duration=1.0, output_step=0.01,
                              rtol=1e-10, atol=1e-12)
    assert result.complete
    assert result.q.shape == (101, model.coordinate_count)
    energy = flexarm.energy_history(model, result.q, result.v)
    swing = np.ptp(energy["gravity"])  # the energy exchanged: tens of joules
    assert swing > 1.0
    assert np.max(np.abs(energy["total"] - energy["total"][0])) < 1e-5 * swing
    # The arm did fall and bend.
    assert np.abs(result.tip_deflection).max() > 1e-4
    assert np.allclose(result.tip[0], flexarm.tip_position(model, q0))


def test_pd_held_arm_rings_at_its_first_closed_loop_mode(arm):
    # Displace the PD-held paper arm slightly; once the faster modes have died out, theta_1
    # oscillates about the held angle at the first mode's damped frequency and decays at its
    # damping ratio, as the modal analysis predicts.
    hold = np.array([0.45102681179626236, -0.9020536235925247])
    mode = flexarm.closed_loop_modes(arm, hold, kp=[200, 200], kd=[10, 10])
    frequency, damping = mode["frequency_hz"][0], mode["damping_ratio"][0]
    q0 = np.zeros(arm.coordinate_count)
    q0[arm.joint_indices] = hold + [0.01, 0.0]
    result = flexarm.simulate(arm, q0=q0, duration=10.0, output_step=1e-3, 
                              controller=flexarm.PD([200, 200], [10, 10]),
                              command=flexarm.HoldCommand(hold))
    assert result.complete
    t = result.t
    signal = result.q[:, 0] - hold[0]
    late = t > 3.0
    t, signal = t[late], signal[late]
    rising = np.nonzero((signal[:-1] < 0) & (signal[1:] >= 0))[0]
    crossings = t[rising] - signal[rising] * (t[rising + 1] - t[rising]) / (
        signal[rising + 1] - signal[rising])
    measured = 1.0 / np.mean(np.diff(crossings))
    assert measured == pytest.approx(frequency * np.sqrt(1 - damping**2), rel=0.01)
    peaks = [np.max(signal[(t >= a) & (t < b)]) for a, b in zip(crossings[:-1], crossings[1:])]
    decrement = np.mean(np.log(np.array(peaks[:-1]) / np.array(peaks[1:])))
    assert decrement / (2 * np.pi) == pytest.approx(damping, rel=0.1)


def test_mode_shapes_have_the_documented_normalisation(arm):
    length = arm.link_lengths[0]
    x = np.linspace(0.0, length, 2001)
    shapes = arm.mode_shapes(0, x)
    assert shapes.shape == (2, x.size)
    assert np.allclose(shapes[:, 0], 0.0)
    assert np.allclose(np.abs(shapes[:, -1]), 2.0)
    weights = np.full(x.size, x[1] - x[0])
    weights[[0, -1]] /= 2
    gram = (shapes * weights) @ shapes.T  # int phi_i phi_j dx = L delta_ij
    assert np.allclose(gram, length * np.eye(2), atol=1e-5)
    slopes = arm.mode_shapes(0, [0.0], derivative=1)
    assert np.allclose(slopes, 0.0)  # clamped


def test_deformed_points_end_at_the_tip(arm):
    q, _ = random_state(arm, 9)
    points = arm.deformed_points(q, points_per_link=11)
    assert points.shape == (2, 11, 2)
    assert np.allclose(points[0, 0], [0.0, 0.0])
    assert np.allclose(points[-1, -1], flexarm.tip_position(arm, q), atol=1e-12)
    assert np.allclose(points[0, -1], points[1, 0], atol=1e-12)  # links meet at the joint
    # Magnified: the straight arm at the same hub angles plus 10 times the deviation from it.
    magnified = arm.deformed_points(q, points_per_link=11, magnification=10.0)
    rigid = q.copy()
    for i, k in enumerate(arm.joint_indices):
        rigid[k + 1: k + 1 + arm.modes_per_link[i]] = 0.0
    straight = arm.deformed_points(rigid, points_per_link=11)
    assert np.allclose(magnified, straight + 10.0 * (points - straight), atol=1e-12)
    assert np.allclose(magnified[0, -1], magnified[1, 0], atol=1e-12)  # still joined


def test_closed_loop_modes(arm):
    theta = [0.45102681179626236, -0.9020536235925247]
    modes = flexarm.closed_loop_modes(arm, theta, kp=[200, 200], kd=[10, 10])
    frequency, damping = modes["frequency_hz"], modes["damping_ratio"]
    assert len(frequency) >= 2
    assert np.all(np.diff(frequency) >= 0)
    assert np.all((damping >= 0) & (damping < 1))
    # Stiffer joints raise the first mode.
    stiffer = flexarm.closed_loop_modes(arm, theta, kp=[2000, 2000], kd=[10, 10])
    assert stiffer["frequency_hz"][0] > frequency[0]
    # Clamped joints: the limit of infinitely stiff joints lies above every finite stiffness.
    clamped = flexarm.clamped_frequencies(arm, theta)
    assert np.allclose(flexarm.clamped_frequencies(arm, theta, unit="rad/s"), 2 * np.pi * clamped)
    assert clamped[0] > stiffer["frequency_hz"][0]


def test_wrong_sizes_raise_value_error(arm):
    with pytest.raises(ValueError, match="q"):
        flexarm.mass_matrix(arm, np.zeros(3))
    with pytest.raises(ValueError):
        flexarm.closed_loop_modes(arm, [0.0, 0.0], kp=[1.0, 1.0])


def test_bad_link_raises_input_error():
    with pytest.raises(flexarm.InputError, match="length"):
        flexarm.Model([flexarm.LinkParameters(0.0, 1.0, 1.0)])


def test_rotating_beam_stiffens_with_foreshortening_and_softens_without():
    # A unit cantilever on a hub turning at gamma (units of sqrt(EI / rho A L^4)): in the plane of
    # rotation the stiffened frequency is sqrt(w_flap^2 - gamma^2), 3.62 at gamma = 2 (the
    # flapwise 4.1373); the paper's model keeps only the softening, sqrt(3.5160^2 - gamma^2).
    link = flexarm.LinkParameters(1.0, 1.0, 1.0, modes=6)
    stiffened = flexarm.Model([link], geometric_stiffening=True)
    plain = flexarm.Model([link])
    assert stiffened.geometric_stiffening and not plain.geometric_stiffening
    first = 2 * np.pi * flexarm.rotating_modes(stiffened, [0.0], 2.0)["frequency_hz"][0]
    assert first == pytest.approx(np.sqrt(4.1373**2 - 4.0), rel=1e-3)
    softened = 2 * np.pi * flexarm.rotating_modes(plain, [0.0], 2.0)["frequency_hz"][0]
    assert softened == pytest.approx(np.sqrt(3.5160**2 - 4.0), rel=1e-4)
    with pytest.raises(flexarm.InputError):
        flexarm.rotating_modes(flexarm.Model([link], gravity=9.81), [0.0], 1.0)


def test_clamped_mass_modes_carry_the_tip_load_of_the_motor_at_the_elbow():
    # De Luca and Siciliano's arm: the 1 kg motor as link 1's tip mass; with each link's modes
    # those of a cantilever carrying everything outboard, the held arm's lowest frequency is
    # 0.438 Hz (the exact value of the issue, to 2 %).
    def link(**extra):
        return flexarm.LinkParameters(0.5, 0.2, 1.0, modes=2, hub_inertia=0.1,
                                 mode_shapes="clamped_mass", **extra)
    model = flexarm.Model([link(tip_mass=1.0), link()], payload_mass=0.1, payload_inertia=0.0005,
                     load_configuration=[0.0, 0.0])
    assert model.links[0].tip_mass == 1.0 and model.links[0].mode_shapes == "clamped_mass"
    assert model.total_mass == pytest.approx(0.2 + 1.0 + 0.1)
    lowest = flexarm.clamped_frequencies(model, [0.0, 0.0])[0]
    assert lowest == pytest.approx(0.438, rel=0.02)
    with pytest.raises(flexarm.InputError, match="mode_shapes"):
        flexarm.LinkParameters(0.5, 0.2, 1.0, mode_shapes="pinned")
