"""Sweeps on one machine's threads or on a Dask cluster: :func:`flexarm.sweep`.

The spec format, the run indexing, the Monte Carlo draws and results.csv are those of
``flexarm sweep`` (docs/sweeps.md): the runs are simulated by the same C++ code
(:class:`flexarm.SweepPlan`), one call per chunk of runs with the GIL released, and their rows are
appended to the same partial file as they come back, so an interrupted sweep resumes the same way
whichever of the two drivers started it. With a ``dask.distributed.Client`` each chunk is a task;
Dask reschedules the tasks of a worker that is lost, and a row that arrives twice is kept once.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor, as_completed
from typing import Any, Iterable, List, Optional, Sequence, Tuple

from ._flexarm import InputError, SweepPlan

#: Runs per task when no chunk is given: large enough that a task's few milliseconds of
#: scheduling are small beside its simulations, small enough to spread a sweep over many workers.
DEFAULT_CHUNK = 25

# Plans built in this process (a worker keeps the one of its sweep between tasks).
_PLANS: dict = {}


def _plan(spec_text: str, spec_file: str) -> SweepPlan:
    key = (spec_file, spec_text)
    plan = _PLANS.get(key)
    if plan is None:
        plan = SweepPlan(spec_text, spec_file)
        _PLANS.clear()  # one sweep at a time per process
        _PLANS[key] = plan
    return plan


def run_chunk(spec_text: str, spec_file: str, indices: Sequence[int]) -> List[str]:
    """A task: the results.csv rows of runs `indices` of the sweep (simulated in this process)."""
    return _plan(spec_text, spec_file).rows(list(indices))


def _chunks(pending: Sequence[int], size: int) -> List[List[int]]:
    return [list(pending[k:k + size]) for k in range(0, len(pending), size)]


class _Progress:
    """A one-line progress bar on a terminal; nothing in batch."""

    def __init__(self, total: int, done: int, enabled: bool):
        self.total, self.done = total, done
        self.enabled = enabled and sys.stderr.isatty()
        self.start = time.monotonic()

    def advance(self, runs: int) -> None:
        self.done += runs
        if self.enabled:
            width = 30
            filled = int(width * self.done / max(self.total, 1))
            elapsed = time.monotonic() - self.start
            sys.stderr.write(f"\rflexarm.sweep [{'#' * filled}{'.' * (width - filled)}] "
                             f"{self.done}/{self.total} runs, {elapsed:.1f} s")
            sys.stderr.flush()

    def close(self) -> None:
        if self.enabled:
            sys.stderr.write("\n")


def _spec_source(spec: Any) -> Tuple[str, str]:
    """(YAML text, file name) of a spec given as a path or as text."""
    if isinstance(spec, os.PathLike) or (isinstance(spec, str) and "\n" not in spec):
        # A spec's text has a line per key: one line is a path.
        path = os.path.abspath(os.fspath(spec))
        try:
            with open(path, encoding="utf-8") as stream:
                return stream.read(), path
        except OSError as error:
            raise InputError(f"{os.fspath(spec)}: cannot open the sweep spec ({error.strerror})")
    if isinstance(spec, str):
        return spec, os.path.join(os.getcwd(), "sweep.yaml")
    raise TypeError("spec: expected a path to a sweep spec or its YAML text")


def _append(partial: str, rows: Iterable[str]) -> int:
    count = 0
    with open(partial, "a", encoding="utf-8") as stream:
        for row in rows:
            stream.write(row)
            count += 1
        stream.flush()
        os.fsync(stream.fileno())
    return count


def run_sweep(spec: Any, output_dir: Optional[str] = None, client: Any = None,
              chunk: Optional[int] = None, threads: Optional[int] = None,
              progress: bool = True) -> str:
    """Runs a sweep into `output_dir` (results.csv) and returns the path of results.csv."""
    text, file = _spec_source(spec)
    plan = SweepPlan(text, file)
    if output_dir is None:
        raise ValueError("output_dir: expected a folder")
    os.makedirs(output_dir, exist_ok=True)
    partial = os.path.join(output_dir, ".results.partial.csv")
    results = os.path.join(output_dir, "results.csv")
    _, _, pending = plan.resume(partial)
    size = chunk if chunk is not None else DEFAULT_CHUNK
    if size < 1:
        raise InputError(f"chunk: expected at least 1 run per task, got {size}")
    chunks = _chunks(pending, size)
    bar = _Progress(plan.run_count, plan.run_count - len(pending), progress)
    try:
        if client is not None:
            from distributed import as_completed as dask_completed

            futures = [client.submit(run_chunk, plan.spec_text, plan.spec_file, indices,
                                     pure=False) for indices in chunks]
            for future in dask_completed(futures):
                bar.advance(_append(partial, future.result()))
                future.release()
        else:
            workers = threads or os.cpu_count() or 1
            with ThreadPoolExecutor(max_workers=workers) as pool:
                futures = [pool.submit(plan.rows, indices) for indices in chunks]
                for future in as_completed(futures):
                    bar.advance(_append(partial, future.result()))
    finally:
        bar.close()
    plan.merge(partial, results)
    return results


def sweep(spec: Any, output_dir: Optional[str] = None, client: Any = None,
          chunk: Optional[int] = None, threads: Optional[int] = None, progress: bool = True):
    """Runs a sweep spec (a path, or its YAML text) and returns its results as a pandas DataFrame.

    The rows are those of ``flexarm sweep SPEC -o DIR``'s results.csv (compute_seconds aside).
    ``output_dir``: where results.csv is written (and the partial file an interrupted sweep resumes
    from); None keeps nothing on disk. ``client``: a ``dask.distributed.Client`` to run the
    chunks of ``chunk`` runs as tasks on its workers; None runs them on ``threads`` local threads
    (default: all cores).
    """
    import pandas

    if output_dir is not None:
        return pandas.read_csv(run_sweep(spec, output_dir, client, chunk, threads, progress),
                               keep_default_na=True)
    with tempfile.TemporaryDirectory(prefix="flexarm_sweep_") as folder:
        return pandas.read_csv(run_sweep(spec, folder, client, chunk, threads, progress),
                               keep_default_na=True)


def main(argv: Optional[Sequence[str]] = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python3 -m flexarm.sweep",
        description="Run a sweep spec (the format of `flexarm sweep`) on a Dask distributed "
                    "scheduler, or on local threads without one; writes DIR/results.csv.")
    parser.add_argument("spec", help="the sweep spec (YAML)")
    parser.add_argument("-o", "--output", required=True, help="output folder")
    parser.add_argument("--scheduler", default=None,
                        help="address of a Dask scheduler, e.g. tcp://10.0.0.1:8786")
    parser.add_argument("--chunk", type=int, default=None,
                        help=f"runs per task (default {DEFAULT_CHUNK})")
    parser.add_argument("--threads", type=int, default=None,
                        help="local threads without a scheduler (default: all cores)")
    parser.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    args = parser.parse_args(argv)
    started = time.monotonic()
    try:
        client = None
        if args.scheduler:
            try:
                from distributed import Client
            except ImportError:
                print("flexarm.sweep: --scheduler needs Dask's distributed package (Debian: "
                      "python3-distributed)", file=sys.stderr)
                return 1
            client = Client(args.scheduler)
        try:
            results = run_sweep(args.spec, args.output, client, args.chunk, args.threads,
                                progress=not args.quiet)
        finally:
            if client is not None:
                client.close()
    except (InputError, OSError) as error:
        print(f"flexarm.sweep: {error}", file=sys.stderr)
        return 1
    if not args.quiet:
        print(f"flexarm.sweep: {results} in {time.monotonic() - started:.3g} s")
    return 0
