"""Reading a run folder of `herdbench simulate` (summary.json and
trajectory.csv, docs/contracts.md) for `herdbench plot` and `herdbench
animate`: every column, the per-sample controller fields and the headings
included, and what the summary's `scene` says about the drawing."""

import json
import math
import os

import numpy as np

from plotting.common import InputError, MODEL_COLOURS
from plotting.data import read_csv
from plotting.robotarium import ROBOT_RADIUS, ROBOTARIUM_SCENE_ARENA

# Statuses of a sample that are not a solve: the final row's.
END_STATUSES = ("end", "non_finite")


def read_summary(path):
    """summary.json as a dict, with m, n and controller checked."""
    if not os.path.isfile(path):
        raise InputError(path, "expected the summary.json of a run folder "
                         "(herdbench simulate writes it), found none")
    try:
        with open(path, encoding="utf-8") as f:
            summary = json.load(f)
    except (OSError, UnicodeDecodeError, ValueError) as e:
        raise InputError(path, f"expected a JSON object ({e})")
    if not isinstance(summary, dict):
        raise InputError(path, "expected a JSON object")
    for key in ("m", "n"):
        value = summary.get(key)
        if not isinstance(value, int) or isinstance(value, bool) or value < 1:
            raise InputError(path, f"key '{key}': expected a whole number >= 1")
    if summary.get("controller") not in ("implicit", "explicit"):
        raise InputError(path, "key 'controller': expected implicit or explicit")
    return summary


def column(path, header, rows, name):
    """One numeric column as a float array ('nan' allowed)."""
    i = header.index(name)
    try:
        return np.array([row[i] for row in rows], dtype=float)
    except ValueError:
        for k, row in enumerate(rows):
            try:
                float(row[i])
            except ValueError:
                raise InputError(path, f"line {k + 2}, column '{name}': expected "
                                 f"a number, found '{row[i].strip()}'")
        raise


def read_run_trajectory(path, m, n):
    """trajectory.csv of a run of m evaders and n herders: t (k), p (k, m, 2),
    h (k, n, 2), r (k, m, 2), iterations, residual (k), status (k strings),
    th (k, m + n) headings or None, and `samples`, the number of rows that
    are controller samples (all but the final state's)."""
    if not os.path.isfile(path):
        raise InputError(path, "expected the trajectory.csv of a run folder "
                         "(herdbench simulate writes it), found none")
    agents = [("p", m), ("h", n), ("r", m)]
    names = ["t"] + [f"{a}{j}_{c}" for a, count in agents
                     for j in range(1, count + 1) for c in "xy"]
    controller = ["iterations", "residual", "status"]
    header, rows = read_csv(path, names + controller)
    if len(rows) < 2:
        raise InputError(path, f"expected at least 2 data rows, found {len(rows)}")
    t = column(path, header, rows, "t")
    if not np.all(np.isfinite(t)) or np.any(np.diff(t) <= 0):
        k = int(np.argmax(~np.isfinite(t[1:]) | (np.diff(t) <= 0)))
        raise InputError(path, f"line {k + 3}: expected t finite and strictly "
                         "increasing")

    def agents_of(prefix, count):
        cols = [column(path, header, rows, f"{prefix}{j}_{c}")
                for j in range(1, count + 1) for c in "xy"]
        return np.stack(cols, axis=1).reshape(len(rows), count, 2)

    status = np.array([row[header.index("status")].strip() for row in rows])
    headings = [f"p{j}_th" for j in range(1, m + 1)] + \
        [f"h{i}_th" for i in range(1, n + 1)]
    th = None
    if all(name in header for name in headings):
        th = np.stack([column(path, header, rows, name) for name in headings],
                      axis=1)
    samples = len(rows) - (1 if status[-1] in END_STATUSES else 0)
    return dict(path=path, t=t, p=agents_of("p", m), h=agents_of("h", n),
                r=agents_of("r", m), m=m, n=n,
                iterations=column(path, header, rows, "iterations"),
                residual=column(path, header, rows, "residual"),
                status=status, th=th, samples=samples)


def scene_of(summary, run):
    """What to draw the run in, from summary.json's `scene` (docs/contracts.md;
    for older run folders without it, the Robotarium's arena and robots when
    the robot keys say so): arena (its bounds as scene.arena gives them, or
    None), robot_radius (m; None for point agents), robots (bool: draw the
    agents as discs), success_radius (m, or None), residual_tolerance (or
    None), time_varying (bool), models (m model names, or None)."""
    if isinstance(summary.get("scene"), dict):
        scene = summary["scene"]
        arena = scene.get("arena")
        radius = scene.get("robot_radius_m")
    else:
        scene = {}
        arena = ROBOTARIUM_SCENE_ARENA if summary.get("arena") is True else None
        robot = summary.get("robot_model") is not None or run["th"] is not None
        radius = ROBOT_RADIUS if robot else None
    if not (isinstance(arena, dict) and all(
            isinstance(arena.get(k), list) and len(arena[k]) == 2
            for k in ("x_m", "y_m", "clip_x_m", "clip_y_m"))):
        arena = None
    models = scene.get("evader_models")
    if not (isinstance(models, list) and len(models) == run["m"]
            and all(x in MODEL_COLOURS for x in models)):
        models = None
    reference = scene.get("reference")
    if reference is None:  # older folders: does any reference move?
        reference = "sinusoid" if np.ptp(run["r"], axis=0).max() > 1e-12 \
            else "static"

    def positive(value):
        ok = isinstance(value, (int, float)) and not isinstance(value, bool)
        return float(value) if ok and math.isfinite(value) and value > 0 else None

    radius = positive(radius)
    return dict(arena=arena, robot_radius=radius, robots=radius is not None,
                success_radius=positive(scene.get("success_radius_m")),
                residual_tolerance=positive(scene.get("residual_tolerance")),
                time_varying=reference != "static", models=models)


def read_run_folder(folder):
    """The run in `folder`: the trajectory's arrays (read_run_trajectory)
    plus `summary` (the dict) and `scene` (scene_of)."""
    if not os.path.isdir(folder):
        raise InputError(folder, "expected a run folder written by herdbench "
                         "simulate, found none")
    summary = read_summary(os.path.join(folder, "summary.json"))
    run = read_run_trajectory(os.path.join(folder, "trajectory.csv"),
                              summary["m"], summary["n"])
    run["summary"] = summary
    run["scene"] = scene_of(summary, run)
    return run


def evader_errors(run):
    """(k, m): each evader's distance to its reference (m)."""
    return np.linalg.norm(run["p"] - run["r"], axis=2)


def run_title(run):
    """'<scenario>: <design>/<solver or integrator>, success|FAILED'."""
    s = run["summary"]
    how = s.get("integrator") if s["controller"] == "explicit" else s.get("solver")
    outcome = {True: "success", False: "FAILED"}.get(s.get("success"), "")
    return f"{s.get('scenario', '?')}: {s['controller']}/{how}" + \
        (f", {outcome}" if outcome else "")
