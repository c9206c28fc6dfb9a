"""flexarm.optimize: the shortest motion along a scenario's path that leaves the arm still.

The problem (variables, constraints, the band's arms, the warm start) is the C++ library's
(src/flexarm/optimize/timing_problem.hpp); this module drives it with SciPy's SLSQP and writes
what `flexarm optimize` writes; main() is that command's back end (python3 -m
flexarm._optimize_command SCENARIO -o DIR).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
import warnings
from typing import Any, Dict, Mapping, Optional

import numpy as np

from . import _flexarm
from ._api import _scenario_text, _write_texts, _yaml_value
from ._result import Result

# SLSQP's stopping tolerance on the motion time (s) and its iteration limit.
_FTOL = 1e-6
_MAX_ITERATIONS = 50
# Wall time after which no new SLSQP run starts, s.
_TIME_BUDGET = 40.0
# A limit counts as met at the optimum when its constraint (1 - value / bound, the bound held
# 0.1 % inside the scenario's) is above this: within the optimiser's feasibility tolerance.
_FEASIBLE = -1e-6
# A candidate meets the scenario's own bounds (not the ones held 0.1 % inside them) above this.
_MEETS_BOUNDS = -1e-3 / (1.0 - 1e-3)


class Optimization:
    """What :func:`optimize` returns.

    - ``scenario``: optimized.yaml's text, a runnable scenario whose segments carry the optimised
      spline timing laws (run by :func:`flexarm.run` or ``flexarm run``);
    - ``result``: its run (a :class:`Result`);
    - ``report``: optimize.json's dict: ``motion_time``, each constraint's value, bound and
      whether it is active, the band checked, the solver's figures and the baselines (the
      scenario's command unshaped and ZV-, ZVD-, ZVDD- and EI-shaped);
    - ``motion_time`` (s); ``save(DIR)`` writes optimized.yaml, optimize.json, timeseries.csv and
      summary.json as ``flexarm optimize`` does.
    """

    def __init__(self, scenario_text: str, report: Dict[str, Any], native_run: Any):
        self.scenario: str = scenario_text
        self.report: Dict[str, Any] = report
        self.result: Result = Result(native_run)
        self.motion_time: float = float(report["motion_time"])

    def save(self, folder: str | os.PathLike) -> None:
        folder = os.fspath(folder)
        os.makedirs(folder, exist_ok=True)
        self.result.save(folder)
        _write_texts(folder, {"optimized.yaml": self.scenario,
                              "optimize.json": json.dumps(self.report, indent=2) + "\n"})

    def __repr__(self) -> str:
        return (f"flexarm.Optimization(motion_time = {self.motion_time:.4g} s, baseline "
                f"{self.report['baseline']['command']} {self.report['baseline']['motion_time']:.4g} s)")


class _Evaluations:
    """The problem's evaluations at the last points asked for: SLSQP asks for the constraints and
    their Jacobian at the same point separately."""

    def __init__(self, problem: Any):
        self.problem = problem
        self.points: Dict[bytes, Any] = {}
        self.jacobians: Dict[bytes, np.ndarray] = {}
        self.jacobian_count = 0
        self.count = 0
        # The shortest candidate seen that meets every bound of the scenario (SLSQP's iterates
        # approach the optimum from outside the feasible set; this is the answer when its last
        # one is not inside).
        self.best_time = np.inf
        self.best_point: Optional[np.ndarray] = None

    def constraints(self, x: np.ndarray) -> np.ndarray:
        key = np.asarray(x, dtype=float).tobytes()
        if key not in self.points:
            if len(self.points) > 8:
                self.points.clear()
            point = np.asarray(x, dtype=float).copy()
            self.points[key] = self.problem.evaluate(point)
            self.count += 1
            motion_time, constraints, complete = self.points[key]
            if complete and constraints.min() >= _MEETS_BOUNDS and motion_time < self.best_time:
                self.best_time, self.best_point = motion_time, point
        return self.points[key][1]

    def jacobian(self, x: np.ndarray) -> np.ndarray:
        key = np.asarray(x, dtype=float).tobytes()
        if key not in self.jacobians:
            if len(self.jacobians) > 4:
                self.jacobians.clear()
            self.jacobian_count += 1
            self.jacobians[key] = self.problem.jacobian(np.asarray(x, dtype=float),
                                                        self.constraints(x))
        return self.jacobians[key]


def _limit_words(group: Mapping[str, Any]) -> str:
    limit, index = group["limit"], group["index"]
    if limit == "max_residual":
        return "the residual"
    if limit == "max_torque":
        return f"joint {index + 1}'s torque"
    if limit == "max_tip_deflection":
        return f"link {index + 1}'s tip deflection"
    return f"segment {index + 1}'s distance from the path"


def _binding_limit(problem: Any, constraints: np.ndarray) -> str:
    """The limit the best point found exceeds most, in words."""
    worst, words = np.inf, ""
    for group in problem.constraint_groups:
        part = constraints[group["begin"]:group["begin"] + group["count"]]
        if part.min() < worst:
            worst = part.min()
            needed = group["bound"] * (1.0 - part.min())
            words = (f"optimize.{group['limit']}: no timing of this path was found within it "
                     f"({_limit_words(group)} reaches {needed:.4g} against {group['bound']:.4g} at "
                     "the best timing found); loosen it or the others")
    return words


def optimize(scenario: str | os.PathLike, overrides: Optional[Mapping[str, Any]] = None, *,
             max_iterations: int = _MAX_ITERATIONS, **limits: Any) -> Optimization:
    """The shortest timing of ``scenario``'s path (or joint moves) under its ``optimize:`` block,
    each keyword (``max_residual=1e-3``, ``max_torque=[0.5, 0.5]``, ``frequency_band=0.1``,
    ``max_error_to_path``, ``max_tip_deflection``, ``band_points``, ``speed_values``) setting
    that key of the block. Raises flexarm.InputError for a bad scenario or limits no timing meets
    (naming the binding one)."""
    from scipy.optimize import minimize  # SciPy only here: the rest of the package runs without

    text, source = _scenario_text(scenario)
    given = [(str(key), value if isinstance(value, _Raw) else _yaml_value(value))
             for key, value in (overrides or {}).items()]
    given += [(f"optimize.{key}", _yaml_value(value)) for key, value in limits.items()]
    begin = time.perf_counter()
    problem = _flexarm._TimingProblem(text, source, given)
    evaluations = _Evaluations(problem)
    segments, values = problem.segment_count, problem.speed_values
    x0 = np.asarray(problem.initial_point, dtype=float)
    objective_gradient = np.zeros_like(x0)
    objective_gradient[:segments] = 1.0

    # The speed values' scale is free (the law divides by their integral): each segment's are held
    # at a mean of 1, so that SLSQP's Hessian has no flat direction.
    equalities = []
    for k in range(segments):
        mask = np.zeros_like(x0)
        mask[segments + k * values: segments + (k + 1) * values] = 1.0
        equalities.append({"type": "eq", "fun": lambda x, m=mask: float(m @ x) - values,
                           "jac": lambda x, m=mask: m})
    # SLSQP on simulated constraints stalls now and then (a line search that finds no descent
    # where a window's maximum switches peaks): it is restarted, with a fresh Hessian, from the
    # shortest candidate that met the bounds, until a run no longer shortens that motion, or the
    # iterations or the time run out.
    start, iterations, runs, messages = x0, 0, 0, []
    last, solution = x0, None
    while iterations < max_iterations and time.perf_counter() - begin < _TIME_BUDGET:
        shortest = evaluations.best_time
        try:
            with warnings.catch_warnings():
                # SLSQP steps past a bound and clips back to it (the bounds hold every candidate
                # run); SciPy says so each time.
                warnings.filterwarnings("ignore", "Values in x were outside bounds",
                                        RuntimeWarning)
                solution = minimize(
                    lambda x: float(np.sum(x[:segments])), start, jac=lambda x: objective_gradient,
                    method="SLSQP",
                    bounds=list(zip(problem.lower_bounds, problem.upper_bounds)),
                    constraints=[{"type": "ineq", "fun": evaluations.constraints,
                                  "jac": evaluations.jacobian}] + equalities,
                    options={"maxiter": int(max_iterations - iterations), "ftol": _FTOL})
        except ValueError as error:  # SciPy's own failure far outside the bounds: a stalled run
            messages.append(f"SLSQP stopped: {error}")
            break
        runs += 1
        iterations += int(solution.nit)
        messages.append(str(solution.message))
        last = np.clip(np.asarray(solution.x, dtype=float), problem.lower_bounds,
                       problem.upper_bounds)
        evaluations.constraints(last)
        if evaluations.best_time > shortest - 1e-3 * shortest:
            break  # no shorter motion found: converged, or stalled where the last run did
        start = evaluations.best_point  # a stalled run's last iterate is often outside them
    x = last
    constraints = evaluations.constraints(x)
    if constraints.min() < _FEASIBLE or evaluations.best_time < float(np.sum(x[:segments])):
        if evaluations.best_point is None:
            raise _flexarm.InputError(f"{source}: {_binding_limit(problem, constraints)}")
        x = evaluations.best_point
    seconds = time.perf_counter() - begin
    solver = {"method": "SLSQP (SciPy), forward-difference Jacobian of the simulated constraints",
              "answer": ("SLSQP's last iterate" if x is not evaluations.best_point else
                         "the shortest candidate that met every bound"),
              "success": bool(solution is not None and solution.success),
              "message": "; ".join(messages),
              "runs": runs, "iterations": iterations, "evaluations": evaluations.count,
              "jacobians": evaluations.jacobian_count, "variables": int(x.size),
              "constraints": int(constraints.size), "seconds": seconds,
              "initial_motion_time": float(np.sum(x0[:segments]))}
    report = json.loads(problem.report_json(x, json.dumps(solver)))
    return Optimization(problem.scenario_yaml(x), report, problem.run(x))


def main(argv: Optional[list] = None) -> int:
    parser = argparse.ArgumentParser(prog="flexarm optimize",
                                     description="The shortest motion along a scenario's path.")
    parser.add_argument("scenario")
    parser.add_argument("-o", "--output", required=True)
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    parser.add_argument("-q", "--quiet", action="store_true")
    parser.add_argument("--no-figure", action="store_true")
    arguments = parser.parse_args(argv)
    try:
        import scipy  # noqa: F401
    except ImportError:
        print("flexarm: optimize needs SciPy (Debian: apt-get install python3-scipy)",
              file=sys.stderr)
        return 1
    overrides = {}
    for item in arguments.set:
        key, equals, value = item.partition("=")
        if not equals or not key:
            print(f"flexarm: optimize: --set {item}: expected KEY=VALUE", file=sys.stderr)
            return 1
        overrides[key] = value
    try:
        found = optimize(arguments.scenario, {k: _Raw(v) for k, v in overrides.items()})
        found.save(arguments.output)
    except (ValueError, OSError) as error:  # flexarm.InputError is a ValueError
        print(f"flexarm: {error}", file=sys.stderr)
        return 1
    if not arguments.no_figure:
        try:
            from .figures.optimize import optimize_figure
            optimize_figure(arguments.output)
        except Exception as error:  # noqa: BLE001 (the results are written; the figure is extra)
            print(f"flexarm: warning: optimize.svg not drawn: {error}", file=sys.stderr)
    if not arguments.quiet:
        report = found.report
        baseline = report["baseline"]
        print(f"{arguments.scenario}: optimised motion {found.motion_time:.4g} s against "
              f"{baseline['command']} {baseline['motion_time']:.4g} s "
              f"({100 * (1 - found.motion_time / baseline['motion_time']):.1f} % shorter); "
              f"{report['solver']['iterations']} iterations in {report['solver']['seconds']:.1f} s")
        for name, entry in report["constraints"].items():
            state = "active" if entry["active"] else "inactive"
            print(f"  {name}: {entry['value']} (bound {entry['bound']}, {state})")
        print(f"  outputs: {os.path.join(arguments.output, 'optimized.yaml')}, optimize.json, "
              "timeseries.csv, summary.json" + ("" if arguments.no_figure else ", optimize.svg"))
    return 0


class _Raw(str):
    """A --set value as typed: YAML text, passed on unquoted."""


