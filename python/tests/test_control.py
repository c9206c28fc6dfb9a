"""Controllers, commands and prescribed motion from Python, checked against physics and against
independent formulations (SciPy's Riccati solver, the built-in laws, the modes)."""

import numpy as np
import pytest
import scipy.linalg

import flexarm

P1 = np.array([0.45102681179626236, -0.9020536235925247])  # tip at (0.9, 0), elbow up
SEMICIRCLE = {"start": [0.9, 0.0], "segments": [
    {"type": "arc", "center": [0.75, 0.0], "sweep_deg": 180, "duration": 2.0},
    {"type": "line", "to": [0.9, 0.0], "duration": 1.0}]}


@pytest.fixture(scope="module")
def arm(paper_arm):
    return flexarm.Model.from_scenario(paper_arm)


def test_a_python_pd_moves_the_arm_as_the_built_in_pd(arm):
    command = flexarm.PathCommand(flexarm.Trajectory(**SEMICIRCLE), arm.link_lengths)
    joints = arm.joint_indices
    kp, kd = np.array([200.0, 200.0]), np.array([10.0, 10.0])

    def pd(t, q, v):
        reference = command.evaluate(t)
        return kp * (reference["theta"] - q[joints]) + kd * (reference["theta_rate"] - v[joints])

    q0 = np.zeros(arm.coordinate_count)
    q0[joints] = P1
    options = dict(q0=q0, duration=3.5, rtol=1e-9, atol=1e-11)
    built_in = flexarm.simulate(arm, controller=flexarm.PD(kp, kd), command=command, **options)
    in_python = flexarm.simulate(arm, controller=pd, command=command, **options)
    assert built_in.complete and in_python.complete
    # The same motion to the integrator's tolerance.
    assert np.abs(in_python.q - built_in.q).max() < 1e-7
    assert np.abs(in_python.torques - built_in.torques).max() < 1e-4
    # The command columns are the command's.
    assert np.allclose(in_python.theta_ref[-1], command.evaluate(3.5)["theta"])


def test_a_controller_that_raises_stops_the_simulation_with_its_exception(arm):
    class Refused(Exception):
        pass

    def law(t, q, v):
        if t > 0.25:
            raise Refused("no torque after 0.25 s")
        return np.zeros(2)

    # The links ringing, so that the integrator's steps stay short.
    q0 = np.zeros(arm.coordinate_count)
    q0[1] = 1e-3
    with pytest.raises(Refused, match="0.25 s") as raised:
        flexarm.simulate(arm, q0=q0, duration=1.0, controller=law)
    rows = raised.value.result
    assert isinstance(rows, flexarm.Result)
    assert not rows.complete
    assert 0.2 < rows.t[-1] <= 0.25
    assert len(rows) == round(rows.t[-1] / 1e-3) + 1
    assert rows.q.shape == (len(rows), arm.coordinate_count)


def test_lqr_is_scipys_riccati_design_and_its_closed_loop_is_optimal(arm):
    Q, R = flexarm.lqr_weights(arm, [1e4, 1e4], tip_deflection=[1e6, 1e6], dtheta=[10, 10],
                               modal=1.0)
    K = flexarm.lqr(arm, P1, Q, R)
    linear = flexarm.linearize(arm, P1)
    A, B = linear["A"], linear["B"]
    # flexarm's own solver (control.type: lqr) agrees with SciPy's.
    K_own, P_own, residual = flexarm._flexarm._lqr_gain(A, B, Q, R)
    assert np.linalg.norm(K_own - K) < 1e-7 * np.linalg.norm(K)
    assert residual < 1e-9
    # Optimality: the closed-loop eigenvalues are the stable eigenvalues of the Hamiltonian
    # [[A, -B R^-1 B^T], [-Q, -A^T]], which only the optimal gain places there.
    closed = np.sort_complex(np.linalg.eigvals(A - B @ K))
    hamiltonian = np.block([[A, -B @ np.linalg.solve(R, B.T)], [-Q, -A.T]])
    stable = np.sort_complex([z for z in np.linalg.eigvals(hamiltonian) if z.real < 0])
    assert closed.real.max() < 0
    assert np.abs(closed - stable).max() < 1e-6 * np.abs(stable).max()


def test_lqr_on_the_nonlinear_arm_decays_at_its_slowest_closed_loop_rate(arm):
    Q, R = flexarm.lqr_weights(arm, [1e4, 1e4], tip_deflection=[1e6, 1e6], dtheta=[10, 10],
                               modal=1.0)
    K = flexarm.lqr(arm, P1, Q, R)
    linear = flexarm.linearize(arm, P1)
    eigenvalues = np.linalg.eigvals(linear["A"] - linear["B"] @ K)
    slowest = -eigenvalues.real.max()  # 1/s
    rest = np.concatenate([linear["equilibrium"], np.zeros(arm.coordinate_count)])
    controller = flexarm.StateFeedback(K, x_ref=rest, tau_ref=linear["holding_torques"])
    # The next slowest motion decays several times faster: after it has died out, the hub angle's
    # deviation is the slowest pair alone, its peaks falling as exp(-slowest t).
    next_slowest = -sorted(set(np.round(eigenvalues.real, 9)))[-2]
    assert next_slowest > 4 * slowest
    q0 = linear["equilibrium"].copy()
    q0[arm.joint_indices] += [0.01, -0.01]
    duration = 15.0 / slowest
    result = flexarm.simulate(arm, q0=q0, duration=duration, output_step=1e-3,
                              controller=controller, rtol=1e-10, atol=1e-13)
    assert result.complete
    late = result.t > 8.0 / next_slowest
    t = result.t[late]
    deviation = np.abs(result.q[late, arm.joint_indices[0]] - linear["equilibrium"][0])
    peaks = [k for k in range(1, len(t) - 1)
             if deviation[k] >= deviation[k - 1] and deviation[k] >= deviation[k + 1]]
    assert len(peaks) >= 4
    rate = -np.polyfit(t[peaks], np.log(deviation[peaks]), 1)[0]
    assert rate == pytest.approx(slowest, rel=0.05)


def test_deflection_feedback_in_python_damps_what_pd_leaves_ringing(arm):
    command = flexarm.PathCommand(flexarm.Trajectory(**SEMICIRCLE), arm.link_lengths)
    q0 = np.zeros(arm.coordinate_count)
    q0[arm.joint_indices] = P1
    pd = flexarm.simulate(arm, q0=q0, duration=5.0, command=command,
                          controller=flexarm.PD([200, 200], [10, 10]), rtol=3e-5, atol=3e-7)
    damped = flexarm.simulate(arm, q0=q0, duration=5.0, command=command,
                              controller=flexarm.PDDeflection([200, 200], [10, 10], [0, 0], [8, 8]),
                              rtol=3e-5, atol=3e-7)
    # A second after the motion, the first mode has lost 1 - exp(-zeta w 1 s) of its amplitude:
    # about 20 % at PD's 1.9 % damping, 70 % at the 10.6 % that Kv = 8 gives (docs/control.md).
    after = pd.t > 4.0
    assert np.abs(damped.tip_deflection[after]).max() < 0.5 * np.abs(pd.tip_deflection[after]).max()


def _residual_amplitudes(result, frequencies):
    """The amplitudes of the residual tip deflections at the given frequencies (Hz): least squares
    on cosines and sines of each, after the command has come to rest."""
    after = result.t >= result.summary["trajectory"]["settle_time"] + 0.05
    t = result.t[after]
    columns = [np.ones_like(t)]
    for f in frequencies:
        columns += [np.cos(2 * np.pi * f * t), np.sin(2 * np.pi * f * t)]
    basis = np.column_stack(columns)
    amplitudes = []
    for link in range(result.tip_deflection.shape[1]):
        coefficients = np.linalg.lstsq(basis, result.tip_deflection[after, link], rcond=None)[0]
        amplitudes.append([np.hypot(*coefficients[1 + 2 * k: 3 + 2 * k])
                           for k in range(len(frequencies))])
    return np.array(amplitudes)  # (links, modes)


def test_a_two_mode_shaper_leaves_less_vibration_at_both_modes(paper_arm, data_dir):
    scenario = f"{data_dir}/scenarios/semicircle_zvdd.yaml"
    one = flexarm.run(scenario, {"shaper.type": "zvd", "simulation.duration": 6.0})
    two = flexarm.run(scenario, {"shaper.type": "zvd", "shaper.modes": [1, 2],
                                 "simulation.duration": 6.0})
    assert one.complete and two.complete
    # The modes of the arm where it rests (the path's end, P1).
    model = flexarm.Model.from_scenario(scenario)
    modes = flexarm.closed_loop_modes(model, one.q[-1, model.joint_indices], kp=[200, 200],
                                      kd=[10, 10])["frequency_hz"][:2]
    single = _residual_amplitudes(one, modes)
    double = _residual_amplitudes(two, modes)
    # Mode 1 on link 1 and mode 2 on link 2 (where each shows most): both lower.
    assert double[0, 0] < single[0, 0]
    assert double[1, 1] < 0.5 * single[1, 1]
    assert two.summary["shaper"]["modes"] == [1, 2]


def test_commands_built_in_code(arm):
    # Arrays, joint moves, shaped: each followed, each ending where it says.
    t = np.linspace(0.0, 1.0, 11)
    theta = np.column_stack([P1[0] + 0.3 * t ** 2, P1[1] - 0.2 * t])
    arrays = flexarm.JointCommand(t, theta)
    moves = flexarm.JointMoves(P1, [{"type": "joint", "to": P1 + [0.4, -0.3], "duration": 1.0,
                                     "timing": "quintic"}])
    shaper = flexarm.design_shaper("zvd", 1.8, 0.02)
    shaped = flexarm.shape(moves, shaper)
    assert shaped.rest_time == pytest.approx(1.0 + shaper.length)
    assert shaped.added_motion_time == pytest.approx(shaper.length)
    q0 = np.zeros(arm.coordinate_count)
    q0[arm.joint_indices] = P1
    for command, end in ((arrays, theta[-1]), (moves, P1 + [0.4, -0.3]), (shaped, P1 + [0.4, -0.3])):
        result = flexarm.simulate(arm, q0=q0, duration=3.0, command=command,
                                  controller=flexarm.PD([200, 200], [10, 10]))
        assert result.complete
        assert np.allclose(result.theta_ref[-1], end, atol=1e-12)
        # Where the command ends, give or take the residual vibration under PD.
        assert np.allclose(result.q[-1, arm.joint_indices], end, atol=1e-2)
    # One part per rest-to-rest segment, sequential: the added time is the sum of the lengths.
    two_moves = flexarm.JointMoves(P1, [
        {"type": "joint", "to": P1 + [0.4, 0.0], "duration": 1.0},
        {"type": "joint", "to": P1, "duration": 1.0}])
    second = flexarm.design_shaper("zvd", 2.2, 0.02)
    sequential = flexarm.shape(two_moves, [shaper, second], scheme="sequential")
    assert sequential.added_motion_time == pytest.approx(shaper.length + second.length)


def test_prescribed_motion_from_a_callable(arm):
    def motion(t):
        s = min(t, 1.0)
        return (P1 + [0.2 * s * s, 0.0], np.array([0.4 * s if t < 1.0 else 0.0, 0.0]),
                np.array([0.4 if t < 1.0 else 0.0, 0.0]))

    q0 = np.zeros(arm.coordinate_count)
    result = flexarm.simulate(arm, q0=q0, duration=1.5, prescribed=motion)
    assert result.complete
    expected = np.array([motion(t)[0] for t in result.t])
    assert np.abs(result.q[:, arm.joint_indices] - expected).max() < 1e-10
    assert np.abs(result.tip_deflection).max() > 1e-5  # the links respond
    with pytest.raises(ValueError, match="not both"):
        flexarm.simulate(arm, duration=0.1, prescribed=motion, controller=flexarm.PD([1, 1], [1, 1]))


def test_the_namespace_shows_the_api_only():
    names = dir(flexarm)
    for leaked in ("np", "os", "json", "tempfile", "Dict", "Optional", "annotations"):
        assert leaked not in names
    for name in ("simulate", "run", "Result", "PD", "StateFeedback", "lqr", "shape", "JointCommand"):
        assert name in names
