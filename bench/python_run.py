"""What `flexarm.run` costs against the same run in C++ (issue 21): study 2's flexible semicircle
(scenarios/semicircle_flexible.yaml, 3 s, 3001 rows kept) in one Python process, against Google
Benchmark's BM_Study2InMemory/0 (runScenario keeping the rows, the same overrides) run beside it.
The Python run hands the rows to numpy without copying them (Result.values is a view of the C++
table) and parses summary.json's text (a few kB) into a dict.

    PYTHONPATH=build/release/python /usr/bin/python3 bench/python_run.py [BENCH_BINARY]

Prints the medians of interleaved rounds and their ratio. Both sides run pinned to the same CPU
(the last one this process may use): on a virtual machine one vCPU can be markedly slower than the
other for minutes (here the first ran 40 % slower), and a comparison across CPUs would measure that.
"""

import json
import os
import statistics
import subprocess
import sys
import time

import flexarm

ROUNDS = 7
RUNS = 30


def python_round(path):
    times = []
    for _ in range(RUNS):
        begun = time.perf_counter()
        result = flexarm.run(path, {"simulation.duration": 3.0})
        _ = result.summary, result.q, result.tip_deflection
        times.append(time.perf_counter() - begun)
    return statistics.median(times)


def pinned_cpu():
    return max(os.sched_getaffinity(0))


def cpp_round(binary):
    done = subprocess.run(["taskset", "-c", str(pinned_cpu()), binary, "--benchmark_filter=BM_Study2InMemory/0$",
                           "--benchmark_format=json", "--benchmark_min_time=0.3"],
                          capture_output=True, text=True, check=True)
    benchmark = json.loads(done.stdout)["benchmarks"][0]
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[benchmark["time_unit"]]
    return benchmark["real_time"] * scale


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    binary = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
        here, os.pardir, "build", "release", "bench", "flexarm_bench")
    path = os.path.join(flexarm.data_dir(), "scenarios", "semicircle_flexible.yaml")
    os.sched_setaffinity(0, {pinned_cpu()})
    for _ in range(5):  # warm the caches and the allocator
        flexarm.run(path, {"simulation.duration": 3.0})
    python, cpp = [], []
    for _ in range(ROUNDS):
        python.append(python_round(path))
        cpp.append(cpp_round(binary))
    p, c = statistics.median(python), statistics.median(cpp)
    print(f"flexarm.run of study 2: {1e3 * p:.2f} ms (median of {ROUNDS} rounds of {RUNS})")
    print(f"C++ runScenario, rows kept (BM_Study2InMemory/0): {1e3 * c:.2f} ms")
    print(f"ratio: {p / c:.2f}")


if __name__ == "__main__":
    main()
