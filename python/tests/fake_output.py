"""A small stand-in for the folder `flexarm reproduce -o DIR` writes, for the report's tests.

free_fall is a real run of scenarios/free_fall_validation.yaml through the pipeline; the
semicircle runs are built from the bindings (the trajectory's rigid inverse kinematics, with a
made-up lag and vibration), frequencies are the real closed-loop modes of the paper's arm along
the semicircle, and the shapers study has summaries only (no run folders). The payloads, bsplines
and sampling studies are left out on purpose: the report must cope with missing studies.
"""

from __future__ import annotations

import json
import os

import numpy as np

import flexarm

SCENARIOS = os.path.join(flexarm.data_dir(), "scenarios")
PAPER_ARM = os.path.join(SCENARIOS, "paper_arm.yaml")
FREE_FALL = os.path.join(SCENARIOS, "free_fall_validation.yaml")

SEMICIRCLE = dict(start=[0.9, 0.0], segments=[
    {"type": "arc", "center": [0.75, 0.0], "sweep_deg": 180, "duration": 2.0,
     "timing": "bang_bang"}])


def _write_csv(path: str, columns: dict) -> None:
    names = list(columns)
    data = np.column_stack([np.asarray(columns[n], dtype=float) for n in names])
    os.makedirs(os.path.dirname(path), exist_ok=True)
    np.savetxt(path, data, delimiter=",", header=",".join(names), comments="", fmt="%.10g")


def _semicircle_run(folder: str, shaped: bool, rigid: bool) -> dict:
    model = flexarm.Model.from_scenario(PAPER_ARM)
    trajectory = flexarm.Trajectory(**SEMICIRCLE)
    reference = flexarm.PathInverseKinematics(trajectory, model.link_lengths)
    arm = flexarm.RigidArm(model.link_lengths)
    t = np.arange(0.0, 3.0 + 1e-9, 0.005)
    delay = 0.12 if shaped else 0.0
    command = reference.evaluate(np.clip(t - delay, 0.0, None))
    lag = reference.evaluate(np.clip(t - delay - 0.02, 0.0, None))
    desired = trajectory.evaluate(t)["position"]
    amplitude = 0.0 if rigid else (0.002 if shaped else 0.012)
    columns = {"t": t}
    for i in range(2):
        columns[f"theta_{i + 1}"] = lag["theta"][:, i]
    for i in range(2):
        columns[f"dtheta_{i + 1}"] = lag["theta_rate"][:, i]
    wobble = amplitude * np.sin(2 * np.pi * 3.6 * t) * np.exp(-0.3 * np.clip(t - 2.0, 0, None))
    wobble *= np.clip(t / 0.5, 0, 1)
    deflections = [0.4 * wobble, wobble]
    for i in range(2):
        columns[f"tip_deflection_{i + 1}"] = deflections[i]
    tips = np.array([arm.tip_position(theta) for theta in lag["theta"]])
    columns["x"], columns["y"] = tips[:, 0] + 0.3 * wobble, tips[:, 1] - 0.3 * wobble
    for i in range(2):
        columns[f"torque_{i + 1}"] = 200 * (command["theta"][:, i] - lag["theta"][:, i])
    columns["x_ref"], columns["y_ref"] = desired[:, 0], desired[:, 1]
    for i in range(2):
        columns[f"theta_ref_{i + 1}"] = command["theta"][:, i]
    for i in range(2):
        tip_shape = model.mode_shapes(i, [model.link_lengths[i]])[:, 0]
        columns[f"d_{i + 1}_1"] = deflections[i] / tip_shape[0]
        columns[f"d_{i + 1}_2"] = np.zeros_like(t)
    _write_csv(os.path.join(folder, "timeseries.csv"), columns)
    summary = {"complete": True, "max_abs_tip_deflection": [float(np.max(np.abs(d)))
                                                            for d in deflections]}
    if shaped:
        summary["shaper"] = {"type": "zvdd", "frequency_hz": 3.6, "damping_ratio": 0.02,
                             "length_s": 0.42, "delay_s": 0.21}
    with open(os.path.join(folder, "summary.json"), "w", encoding="utf-8") as stream:
        json.dump(summary, stream)
    return summary


def _write_study(root: str, name: str, description: dict) -> None:
    os.makedirs(os.path.join(root, name), exist_ok=True)
    with open(os.path.join(root, name, "study.json"), "w", encoding="utf-8") as stream:
        json.dump(description, stream, indent=1)


def make_fake_output(root: str) -> str:
    os.makedirs(root, exist_ok=True)
    # free_fall: the real pipeline.
    folder = os.path.join(root, "free_fall", "free_fall")
    summary = flexarm.run(FREE_FALL, output_dir=folder).summary
    _write_study(root, "free_fall", {
        "name": "free_fall", "title": "Free fall under gravity",
        "text": "The paper's validation: two links released under gravity.",
        "runs": [{"name": "free_fall", "label": "free fall", "folder": "free_fall",
                  "scenario": "scenarios/free_fall_validation.yaml", "rigid": False,
                  "summary": summary}],
        "tables": [{"title": "Peaks", "columns": ["run", "peak |tip deflection 2| [mm]"],
                    "rows": [["free fall", 1e3 * summary["max_abs_tip_deflection"][1]]]}]})
    # semicircle: synthetic runs of the paper's arm.
    runs = []
    for name, label, shaped, rigid in (("rigid", "rigid arm", False, True),
                                       ("flexible", "flexible, unshaped", False, False),
                                       ("flexible_zvdd", "flexible, ZVDD-shaped", True, False)):
        summary = _semicircle_run(os.path.join(root, "semicircle", name), shaped, rigid)
        runs.append({"name": name, "label": label, "folder": name,
                     "scenario": "scenarios/paper_arm.yaml", "payload_kg": 0.0,
                     "shaper": "zvdd" if shaped else "none", "rigid": rigid, "summary": summary})
    _write_study(root, "semicircle", {
        "name": "semicircle", "title": "Semicircle", "text": "The paper's semicircle.",
        "runs": runs,
        "tables": [{"title": "Deflections", "columns": ["run", "peak [mm]", "complete"],
                    "rows": [[r["label"], 1e3 * max(r["summary"]["max_abs_tip_deflection"]),
                              True] for r in runs]}]})
    # frequencies: the real first closed-loop mode along the semicircle.
    model = flexarm.Model.from_scenario(PAPER_ARM)
    trajectory = flexarm.Trajectory(**SEMICIRCLE)
    reference = flexarm.PathInverseKinematics(trajectory, model.link_lengths)
    t = np.linspace(0.0, trajectory.duration, 21)
    theta = reference.evaluate(t)["theta"]
    position = trajectory.evaluate(t)["position"]
    modes = [flexarm.closed_loop_modes(model, th, kp=[200, 200], kd=[10, 10]) for th in theta]
    os.makedirs(os.path.join(root, "frequencies"), exist_ok=True)
    _write_csv(os.path.join(root, "frequencies", "frequency_along_path.csv"), {
        "payload_kg": np.zeros_like(t), "t": t, "x_ref": position[:, 0], "y_ref": position[:, 1],
        "theta_ref_1": theta[:, 0], "theta_ref_2": theta[:, 1],
        "frequency_hz": [m["frequency_hz"][0] for m in modes],
        "damping_ratio": [m["damping_ratio"][0] for m in modes]})
    _write_study(root, "frequencies", {
        "name": "frequencies", "title": "First mode along the path", "text": "Frequencies.",
        "runs": [], "tables": [{"title": "Range", "columns": ["payload [kg]", "min [Hz]"],
                                "rows": [[0.0, float(min(m["frequency_hz"][0] for m in modes))]]}]})
    # shapers: summaries only.
    shaper_runs = [{"name": kind, "label": kind.upper(), "shaper": kind, "rigid": False,
                    "summary": {"complete": True, "max_abs_tip_deflection": [0.001, 0.002 + k * 1e-4],
                                "shaper": {"type": kind, "frequency_hz": 3.6,
                                           "damping_ratio": 0.02}}}
                   for k, kind in enumerate(["zv", "zvd", "zvdd", "mzv", "ei", "ei2", "ei3"])]
    _write_study(root, "shapers", {"name": "shapers", "title": "Shapers compared",
                                   "text": "Every shaper on the flexible semicircle.",
                                   "runs": shaper_runs, "tables": []})
    return root
