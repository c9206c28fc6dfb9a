"""What a controller written in Python costs (issue 13), measured, not assumed.

The paper's arm held at P1 by PD (Kp = 200, Kd = 10) after its links were released bent, for 2 s,
once with the built-in law and once with the same law as a Python callable. Both runs take the same
steps (the motion agrees to the tolerance), so the difference of their wall times, divided by the
callable's calls, is what one call costs inside the integrator; the bare cost of the same function
called from a Python loop is printed beside it, to separate the law's own numpy work from the
crossing between C++ and Python.

    PYTHONPATH=build/release/python /usr/bin/python3 bench/python_controller.py
"""

import time

import numpy as np

import flexarm

P1 = np.array([0.45102681179626236, -0.9020536235925247])


def best_of(repeats, run):
    times = []
    for _ in range(repeats):
        begun = time.perf_counter()
        out = run()
        times.append(time.perf_counter() - begun)
    return min(times), out


def main():
    arm = flexarm.Model.from_scenario(f"{flexarm.data_dir()}/scenarios/paper_arm.yaml")
    joints = arm.joint_indices
    kp, kd = np.array([200.0, 200.0]), np.array([10.0, 10.0])
    calls = 0

    def pd(t, q, v):
        nonlocal calls
        calls += 1
        return kp * (P1 - q[joints]) - kd * v[joints]

    q0 = np.zeros(arm.coordinate_count)
    q0[joints] = P1
    q0[1] = 2e-3  # link 1 released bent
    options = dict(q0=q0, duration=2.0, output_step=1e-3, rtol=1e-8, atol=1e-10)
    built_in_s, built_in = best_of(5, lambda: flexarm.simulate(
        arm, controller=flexarm.PD(kp, kd), command=flexarm.HoldCommand(P1), **options))
    calls = 0
    python_s, in_python = best_of(5, lambda: flexarm.simulate(arm, controller=pd, **options))
    per_run = calls // 5
    assert np.abs(in_python.q - built_in.q).max() < 1e-6, "the two runs must be the same motion"
    q, v = np.array(q0), np.zeros(arm.coordinate_count)
    bare_s, _ = best_of(5, lambda: [pd(0.0, q, v) for _ in range(per_run)])
    print(f"built-in PD:       {1e3 * built_in_s:8.2f} ms for 2 s simulated")
    print(f"Python PD:         {1e3 * python_s:8.2f} ms, {per_run} calls")
    print(f"per call in the integrator: {1e6 * (python_s - built_in_s) / per_run:6.2f} µs")
    print(f"per call from a Python loop: {1e6 * bare_s / per_run:6.2f} µs (the law's numpy work)")


if __name__ == "__main__":
    main()
