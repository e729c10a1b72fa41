"""Figures 5 and 6: the Robotarium emulation (arena, robots, headings)."""

import math
import os

from matplotlib.lines import Line2D
import matplotlib.pyplot as plt
import numpy as np

from plotting.common import ErrorGroup, FIG_WIDTH_IN, InputError, legend_axes, save
from plotting.data import read_csv, read_trajectory, to_float


ROBOTARIUM_ARENA = (1.6, 1.0)      # half width, half height (m)
ROBOTARIUM_CLIP = (1.5, 0.9)       # the clipping box of the experiments (m)
ROBOT_RADIUS = 0.055               # GRITSBot X, 0.11 m diameter
# The Robotarium's arena as summary.json's scene.arena gives it (bounds in m).
ROBOTARIUM_SCENE_ARENA = {"x_m": [-1.6, 1.6], "y_m": [-1.0, 1.0],
                          "clip_x_m": [-1.5, 1.5], "clip_y_m": [-0.9, 0.9]}
ROBOTARIUM_COLOURS = {"inverse": "tab:green", "exponential": "tab:purple"}
ROBOTARIUM_HERDER = "tab:blue"


def read_headings(path, run):
    """The heading columns p{j}_th, h{i}_th of a unicycle run (None if absent)."""
    names = [f"p{j}_th" for j in range(1, run["m"] + 1)] + \
            [f"h{i}_th" for i in range(1, run["n"] + 1)]
    header, rows = read_csv(path, names)
    index = [header.index(c) for c in names]
    th = np.array([[to_float(path, k + 2, c, row[i]) for c, i in zip(names, index)]
                   for k, row in enumerate(rows)])
    if not np.all(np.isfinite(th)):
        raise InputError(path, "expected finite headings in every row")
    return th


def read_robotarium_models(path):
    """experiment -> list of evader models in evader order."""
    if not os.path.isfile(path):
        raise InputError(path, "expected the evader models of the Robotarium runs")
    header, rows = read_csv(path, ["experiment", "evader", "model"])
    out = {}
    for k, row in enumerate(rows):
        exp, model = row[header.index("experiment")].strip(), \
            row[header.index("model")].strip()
        if model not in ROBOTARIUM_COLOURS:
            raise InputError(path, f"line {k + 2}: expected inverse or exponential, "
                             f"found '{model}'")
        out.setdefault(exp, []).append(model)
    return out


def robotarium_run(data, exp):
    name = f"trajectory-robotarium-{exp}-explicit.csv"
    run = data._get(name, read_trajectory)
    if "th" not in run:
        run["th"] = read_headings(run["path"], run)
    return run


def draw_robots(ax, xy, th, colours, alpha=1.0, radius=ROBOT_RADIUS):
    """Robots as discs of `radius` (m) with a heading tick (th: the headings
    in rad, or None for robots without one)."""
    from matplotlib.patches import Circle
    for k, ((x, y), c) in enumerate(zip(xy, colours)):
        ax.add_patch(Circle((x, y), radius, facecolor=c, edgecolor="black",
                            lw=0.6, alpha=alpha, zorder=4))
        if th is None:
            continue
        a = th[k]
        ax.plot([x, x + 1.6 * radius * math.cos(a)],
                [y, y + 1.6 * radius * math.sin(a)], "-", color="black",
                lw=1.2, alpha=alpha, zorder=5)


def draw_arena(ax, arena=None, labels=True):
    """The arena's walls and its clipping box, the axes fitted to them, in
    metres. `arena` is summary.json's scene.arena (default: the
    Robotarium's); `labels` writes the axis labels."""
    from matplotlib.patches import Rectangle
    arena = arena or ROBOTARIUM_SCENE_ARENA
    (x0, x1), (y0, y1) = arena["x_m"], arena["y_m"]
    (cx0, cx1), (cy0, cy1) = arena["clip_x_m"], arena["clip_y_m"]
    ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False, lw=1.6,
                           edgecolor="black", zorder=1))
    ax.add_patch(Rectangle((cx0, cy0), cx1 - cx0, cy1 - cy0, fill=False, lw=0.8,
                           ls=":", edgecolor="grey", zorder=1))
    ax.set_xlim(x0 - 0.05, x1 + 0.05)
    ax.set_ylim(y0 - 0.05, y1 + 0.05)
    ax.set_aspect("equal")
    if arena == ROBOTARIUM_SCENE_ARENA:
        ax.set_xticks([-1.5, -1, -0.5, 0, 0.5, 1, 1.5])
        ax.set_yticks([-1, -0.5, 0, 0.5, 1])
    ax.tick_params(labelsize=8)
    if labels:
        ax.set_xlabel("x (m)", fontsize=9)
        ax.set_ylabel("y (m)", fontsize=9)


def draw_robotarium_state(ax, run, models, k, trails=True, reference_path=False,
                          radius=ROBOT_RADIUS, colours=None):
    """The robots at sample k (discs of `radius`, m, with heading ticks when
    the run has headings), the desired positions at k as red circles, and
    with `trails` every path up to k; `reference_path` draws the references'
    path up to k. Evaders are coloured by model, or by `colours` when given
    (one per evader)."""
    from matplotlib.patches import Circle
    m, n = run["m"], run["n"]
    colours = list(colours) if colours is not None else \
        [ROBOTARIUM_COLOURS[x] for x in models]
    if reference_path:
        for j in range(m):
            ax.plot(run["r"][:k + 1, j, 0], run["r"][:k + 1, j, 1], "-", color="red",
                    lw=4, alpha=0.3, solid_capstyle="round", zorder=2)
    for j in range(m):
        ax.add_patch(Circle(tuple(run["r"][k, j]), radius, fill=False,
                            edgecolor="red", lw=1.8, zorder=3))
    if trails:
        for i in range(n):
            ax.plot(run["h"][:k + 1, i, 0], run["h"][:k + 1, i, 1], "--",
                    color=ROBOTARIUM_HERDER, lw=1.0, zorder=2)
        for j in range(m):
            ax.plot(run["p"][:k + 1, j, 0], run["p"][:k + 1, j, 1], "-",
                    color=colours[j], lw=1.3, zorder=2)
    xy = np.concatenate([run["p"][k], run["h"][k]])
    th = run["th"][k] if run.get("th") is not None else None
    draw_robots(ax, xy, th, colours + [ROBOTARIUM_HERDER] * n, radius=radius)


def arena_label(arena=None):
    """'arena (3.2 m x 2 m)' for summary.json's scene.arena (default: the
    Robotarium's)."""
    arena = arena or ROBOTARIUM_SCENE_ARENA
    (x0, x1), (y0, y1) = arena["x_m"], arena["y_m"]
    return f"arena ({x1 - x0:g} m x {y1 - y0:g} m)"


def robotarium_handles(arena=None):
    from matplotlib.patches import Circle
    return [Line2D([], [], marker="o", ls="none", markerfacecolor=ROBOTARIUM_HERDER,
                   markeredgecolor="black", markersize=8, label="herders"),
            Line2D([], [], marker="o", ls="none", markerfacecolor="tab:green",
                   markeredgecolor="black", markersize=8, label="Inverse evaders"),
            Line2D([], [], marker="o", ls="none", markerfacecolor="tab:purple",
                   markeredgecolor="black", markersize=8, label="Exponential evaders"),
            Line2D([], [], marker="o", ls="none", markerfacecolor="none",
                   markeredgecolor="red", markeredgewidth=1.8, markersize=8,
                   label="desired positions"),
            Line2D([], [], ls="-", color="black", lw=1.6, label=arena_label(arena)),
            Line2D([], [], ls=":", color="grey", lw=0.8, label="clipping box")]


def figure5_robotarium(data, out_dir):
    models = data._get("robotarium-models.csv", read_robotarium_models)
    fig = plt.figure(figsize=(FIG_WIDTH_IN, 8.6))
    grid = fig.add_gridspec(3, 2, height_ratios=[1, 1, 0.12], hspace=0.5,
                            wspace=0.15)
    errors = []
    for k, (exp, title) in enumerate([
            ("fig5a", "(a) 3 herders vs 3 Inverse"),
            ("fig5b", "(b) 3 herders vs 3 Exponential"),
            ("fig5c", "(c) 3 herders vs 2 Inverse + 1 Exponential"),
            ("fig5d", "(d) 4 herders vs 2 Inverse + 2 Exponential")]):
        ax = fig.add_subplot(grid[k // 2, k % 2])
        draw_arena(ax)
        try:
            run = robotarium_run(data, exp)
            if exp not in models or len(models[exp]) != run["m"]:
                raise InputError(os.path.join(data.root, "robotarium-models.csv"),
                                 f"expected {run['m']} evader models for {exp}")
            draw_robotarium_state(ax, run, models[exp], len(run["t"]) - 1)
            err = np.max(np.linalg.norm(run["p"][-1] - run["r"][-1], axis=1))
            ax.set_title(f"{title}\nt = {run['t'][-1]:.0f} s, largest final error "
                         f"{100 * err:.1f} cm", fontsize=9)
        except InputError as e:
            errors.append(e)
            ax.set_title(f"{title}: no data", fontsize=9)
    legend_axes(fig.add_subplot(grid[2, :]), robotarium_handles(), ncol=6)
    if errors:
        plt.close(fig)
        raise ErrorGroup(errors)
    return save(fig, out_dir, "fig5-robotarium.png")


def figure6_robotarium(data, out_dir):
    models = data._get("robotarium-models.csv", read_robotarium_models)
    run = robotarium_run(data, "fig6-time-varying")
    exp_models = models.get("fig6-time-varying", [])
    if len(exp_models) != run["m"]:
        raise InputError(os.path.join(data.root, "robotarium-models.csv"),
                         f"expected {run['m']} evader models for fig6-time-varying")
    fig = plt.figure(figsize=(FIG_WIDTH_IN, 5.0))
    grid = fig.add_gridspec(2, 2, height_ratios=[1, 0.14], hspace=0.3)
    ax = fig.add_subplot(grid[0, 0])
    draw_arena(ax)
    draw_robotarium_state(ax, run, exp_models, 0, trails=False)
    ax.set_title("initial configuration (t = 0)", fontsize=9)
    ax = fig.add_subplot(grid[0, 1])
    draw_arena(ax)
    last = len(run["t"]) - 1
    draw_robotarium_state(ax, run, exp_models, last, reference_path=True)
    err = np.max(np.linalg.norm(run["p"][-1] - run["r"][-1], axis=1))
    ax.set_title(f"final configuration (t = {run['t'][-1]:.0f} s) with desired (red) and "
                 f"performed paths; largest final error {100 * err:.1f} cm", fontsize=9)
    legend_axes(fig.add_subplot(grid[1, :]), robotarium_handles()[:4] + [
        Line2D([], [], ls="-", color="red", lw=4, alpha=0.3, label="desired path")], ncol=5)
    return save(fig, out_dir, "fig6-robotarium.png")
