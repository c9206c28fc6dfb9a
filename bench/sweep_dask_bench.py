"""The same 2000-run sweep (study 2's task over payload x Kp1) run four ways: `flexarm sweep` on
local threads, flexarm.sweep on local threads, and flexarm.sweep through a Dask scheduler with one
and with two worker processes on this machine. Prints runs per second and the overhead of a Dask
task against the local sweep (docs/performance.md, docs/sweeps.md).

    PYTHONPATH=build/release/python /usr/bin/python3 bench/sweep_dask_bench.py [--chunk 25]
"""

import argparse
import os
import subprocess
import sys
import tempfile
import time

import distributed

import flexarm

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
SPEC = """scenario: {scenario}
set: {{simulation.rtol: 1.0e-4, simulation.atol: 1.0e-6, simulation.duration: 3.0}}
mode: grid
parameters:
  - {{key: arm.payload.mass, range: [0.0, 0.1], count: 50}}
  - {{key: "control.kp[0]", range: [100, 300], count: 40}}
"""


def timed(label, runs, action):
    start = time.monotonic()
    action()
    seconds = time.monotonic() - start
    print(f"{label:44s} {seconds:7.2f} s  {runs / seconds:7.1f} runs/s", flush=True)
    return seconds


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--chunk", type=int, default=flexarm.sweep.DEFAULT_CHUNK
                        if hasattr(flexarm.sweep, "DEFAULT_CHUNK") else 25)
    args = parser.parse_args()
    binary = os.path.join(ROOT, "build", "release", "flexarm")
    with tempfile.TemporaryDirectory() as folder:
        spec = os.path.join(folder, "sweep.yaml")
        with open(spec, "w") as stream:
            stream.write(SPEC.format(scenario=os.path.join(ROOT, "scenarios",
                                                           "semicircle_flexible.yaml")))
        runs = flexarm.SweepPlan(spec).run_count
        tasks = -(-runs // args.chunk)
        print(f"{runs} runs, {tasks} tasks of {args.chunk} runs; {os.cpu_count()} cores")
        one_thread = timed("flexarm sweep, 1 thread", runs, lambda: subprocess.run(
            [binary, "sweep", spec, "-o", os.path.join(folder, "cli1"), "--threads", "1"],
            check=True, stdout=subprocess.DEVNULL))
        timed("flexarm sweep, 2 threads", runs, lambda: subprocess.run(
            [binary, "sweep", spec, "-o", os.path.join(folder, "cli2"), "--threads", "2"],
            check=True, stdout=subprocess.DEVNULL))
        timed("flexarm.sweep, 2 local threads", runs, lambda: flexarm.sweep(
            spec, output_dir=os.path.join(folder, "py"), threads=2, chunk=args.chunk,
            progress=False))
        for workers in (1, 2):
            with distributed.LocalCluster(n_workers=workers, threads_per_worker=1,
                                          processes=True, host="127.0.0.1",
                                          dashboard_address=None, silence_logs=50) as cluster, \
                    distributed.Client(cluster) as client:
                seconds = timed(f"flexarm.sweep, Dask, {workers} worker process(es)", runs,
                                lambda: flexarm.sweep(spec, output_dir=os.path.join(
                                    folder, f"dask{workers}"), client=client, chunk=args.chunk,
                                    progress=False))
                if workers == 1:
                    overhead = (seconds - one_thread) / tasks
                    print(f"{'':44s} overhead per task against 1 local thread: "
                          f"{overhead * 1e3:.1f} ms")
    return 0


if __name__ == "__main__":
    sys.exit(main())
