"""flexarm.sweep on a real Dask scheduler with worker processes on 127.0.0.1: the same results.csv
as `flexarm sweep` (compute_seconds aside), for a grid and a Monte Carlo sweep, also when a worker
is killed part-way; and on local threads without a scheduler."""

import csv
import os
import signal
import subprocess
import threading
import time

import pytest

import flexarm

distributed = pytest.importorskip("distributed")

SPEC_GRID = """scenario: {scenario}
set: {{simulation.rtol: 1.0e-4, simulation.atol: 1.0e-6, simulation.duration: {duration},
       simulation.output_step: 0.01}}
mode: grid
parameters:
  - {{key: arm.payload.mass, values: [0.0, 0.05]}}
  - {{key: "control.kp[0]", range: [150, 250], count: {count}}}
  - {{key: shaper.type, values: [none, ZVD]}}
"""

SPEC_MONTE_CARLO = """scenario: {scenario}
set: {{simulation.rtol: 1.0e-4, simulation.atol: 1.0e-6, simulation.duration: 1.0,
       simulation.output_step: 0.01, shaper.design_payload: 0.0}}
mode: monte_carlo
samples: 16
seed: 11
parameters:
  - {{key: arm.payload.mass, distribution: uniform, low: 0.0, high: 0.05}}
  - {{key: shaper.frequency_scale, distribution: normal, mean: 1.0, std: 0.1}}
"""


def table(path):
    """results.csv without its compute_seconds column."""
    with open(path, newline="") as stream:
        rows = list(csv.reader(stream))
    drop = rows[0].index("compute_seconds")
    return [row[:drop] + row[drop + 1:] for row in rows]


def cli_table(flexarm_binary, spec, folder):
    subprocess.run([flexarm_binary, "sweep", str(spec), "-o", str(folder)], check=True,
                   stdout=subprocess.DEVNULL)
    return table(folder / "results.csv")


@pytest.fixture(scope="module")
def flexarm_binary():
    here = os.path.dirname(os.path.dirname(os.path.abspath(flexarm.__file__)))
    binary = os.path.join(here, "..", "flexarm")
    if not os.path.exists(binary):
        pytest.skip("the flexarm binary is not beside the package")
    return binary


@pytest.fixture(scope="module")
def cluster():
    """A scheduler and two worker processes on 127.0.0.1, stopped (with their processes) after."""
    local = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                     host="127.0.0.1", dashboard_address=None,
                                     silence_logs=50)
    client = distributed.Client(local)
    pids = list(client.run(os.getpid).values())
    yield client, local
    client.close()
    local.close()
    time.sleep(0.5)
    for pid in pids + list(getattr(local, "_flexarm_pids", [])):
        with pytest.raises(ProcessLookupError):
            os.kill(pid, 0)  # every worker process is gone


def write(folder, name, text, data_dir, **fields):
    spec = folder / name
    spec.write_text(text.format(scenario=os.path.join(data_dir, "scenarios",
                                                      fields.pop("scenario")), **fields))
    return spec


def test_a_grid_through_the_scheduler_equals_the_command_line(cluster, tmp_path, data_dir,
                                                               flexarm_binary):
    client, _ = cluster
    spec = write(tmp_path, "grid.yaml", SPEC_GRID, data_dir, scenario="semicircle_zvdd.yaml",
                 duration=1.0, count=3)
    expected = cli_table(flexarm_binary, spec, tmp_path / "cli")
    frame = flexarm.sweep(str(spec), output_dir=str(tmp_path / "dask"), client=client, chunk=2,
                          progress=False)
    assert table(tmp_path / "dask" / "results.csv") == expected
    assert len(frame) == 12 and list(frame["index"]) == list(range(12))
    assert set(frame["shaper.type"]) == {"none", "ZVD"}
    assert not os.path.exists(tmp_path / "dask" / ".results.partial.csv")


def test_a_monte_carlo_sweep_through_the_scheduler_equals_the_command_line(
        cluster, tmp_path, data_dir, flexarm_binary):
    client, _ = cluster
    spec = write(tmp_path, "mc.yaml", SPEC_MONTE_CARLO, data_dir, scenario="semicircle_zvdd.yaml")
    expected = cli_table(flexarm_binary, spec, tmp_path / "cli")
    flexarm.sweep(str(spec), output_dir=str(tmp_path / "dask"), client=client, chunk=3,
                  progress=False)
    assert table(tmp_path / "dask" / "results.csv") == expected


def test_a_worker_killed_part_way_loses_and_duplicates_no_row(cluster, tmp_path, data_dir,
                                                              flexarm_binary):
    client, local = cluster
    spec = write(tmp_path, "long.yaml", SPEC_GRID, data_dir, scenario="semicircle_zvdd.yaml",
                 duration=2.0, count=12)
    expected = cli_table(flexarm_binary, spec, tmp_path / "cli")
    partial = tmp_path / "dask" / ".results.partial.csv"
    killed = []

    def kill_one_worker():
        # Once some rows are in, kill one worker process outright (its nanny starts another).
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            if partial.exists() and sum(1 for _ in open(partial)) >= 2 + 6:
                pid = next(iter(client.run(os.getpid).values()))
                os.kill(pid, signal.SIGKILL)
                killed.append(pid)
                return
            time.sleep(0.01)

    killer = threading.Thread(target=kill_one_worker)
    killer.start()
    frame = flexarm.sweep(str(spec), output_dir=str(tmp_path / "dask"), client=client, chunk=2,
                          progress=False)
    killer.join()
    assert killed, "the sweep ended before a worker could be killed"
    local._flexarm_pids = killed
    assert table(tmp_path / "dask" / "results.csv") == expected
    assert sorted(frame["index"]) == list(range(48))


def test_without_a_scheduler_local_threads_give_the_same_table(tmp_path, data_dir,
                                                               flexarm_binary):
    spec = write(tmp_path, "grid.yaml", SPEC_GRID, data_dir, scenario="semicircle_zvdd.yaml",
                 duration=1.0, count=2)
    expected = cli_table(flexarm_binary, spec, tmp_path / "cli")
    frame = flexarm.sweep(spec, threads=2, progress=False)  # nothing kept on disk
    assert len(frame) == 8
    flexarm.sweep(spec, output_dir=str(tmp_path / "threads"), threads=2, progress=False)
    assert table(tmp_path / "threads" / "results.csv") == expected


def test_the_command_line_module_runs_a_spec(tmp_path, data_dir, flexarm_binary):
    spec = write(tmp_path, "grid.yaml", SPEC_GRID, data_dir, scenario="semicircle_zvdd.yaml",
                 duration=1.0, count=2)
    expected = cli_table(flexarm_binary, spec, tmp_path / "cli")
    done = subprocess.run(["/usr/bin/python3", "-m", "flexarm.sweep", str(spec), "-o",
                           str(tmp_path / "module"), "-q"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert table(tmp_path / "module" / "results.csv") == expected
    bad = subprocess.run(["/usr/bin/python3", "-m", "flexarm.sweep", str(tmp_path / "none.yaml"),
                          "-o", str(tmp_path / "bad")], capture_output=True, text=True)
    assert bad.returncode == 1 and bad.stderr.startswith("flexarm.sweep: ")


def test_flexarm_sweep_scheduler_delegates_to_the_python_driver(cluster, tmp_path, data_dir,
                                                                flexarm_binary):
    _, local = cluster
    spec = write(tmp_path, "grid.yaml", SPEC_GRID, data_dir, scenario="semicircle_zvdd.yaml",
                 duration=1.0, count=2)
    expected = cli_table(flexarm_binary, spec, tmp_path / "cli")
    done = subprocess.run([flexarm_binary, "sweep", str(spec), "-o", str(tmp_path / "delegated"),
                           "--scheduler", local.scheduler_address, "--chunk", "3"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert table(tmp_path / "delegated" / "results.csv") == expected
