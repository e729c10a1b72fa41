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


def draw_robots(ax, xy, th, colours, alpha=1.0):
    """Robots as 0.11 m discs with a heading tick."""
    from matplotlib.patches import Circle
    for (x, y), a, c in zip(xy, th, colours):
        ax.add_patch(Circle((x, y), ROBOT_RADIUS, facecolor=c, edgecolor="black",
                            lw=0.6, alpha=alpha, zorder=4))
        ax.plot([x, x + 1.6 * ROBOT_RADIUS * math.cos(a)],
                [y, y + 1.6 * ROBOT_RADIUS * math.sin(a)], "-", color="black",
                lw=1.2, alpha=alpha, zorder=5)


def draw_arena(ax):
    from matplotlib.patches import Rectangle
    w, hh = ROBOTARIUM_ARENA
    cw, ch = ROBOTARIUM_CLIP
    ax.add_patch(Rectangle((-w, -hh), 2 * w, 2 * hh, fill=False, lw=1.6,
                           edgecolor="black", zorder=1))
    ax.add_patch(Rectangle((-cw, -ch), 2 * cw, 2 * ch, fill=False, lw=0.8,
                           ls=":", edgecolor="grey", zorder=1))
    ax.set_xlim(-w - 0.05, w + 0.05)
    ax.set_ylim(-hh - 0.05, hh + 0.05)
    ax.set_aspect("equal")
    ax.set_xticks([-1.5, -1, -0.5, 0, 0.5, 1, 1.5])
    ax.set_yticks([-1, -0.5, 0, 0.5, 1])
    ax.tick_params(labelsize=8)


def draw_robotarium_state(ax, run, models, k, trails=True, reference_path=False):
    from matplotlib.patches import Circle
    m, n = run["m"], run["n"]
    colours = [ROBOTARIUM_COLOURS[x] for x in models]
    if reference_path:
        for j in range(m):
            ax.plot(run["r"][:k + 1, j, 0], run["r"][:k + 1, j, 1], "-", color="red",
                    lw=4, alpha=0.3, solid_capstyle="round", zorder=2)
    for j in range(m):
        ax.add_patch(Circle(tuple(run["r"][k, j]), ROBOT_RADIUS, fill=False,
                            edgecolor="red", lw=1.8, zorder=3))
    if trails:
        for i in range(n):
            ax.plot(run["h"][:k + 1, i, 0], run["h"][:k + 1, i, 1], "--",
                    color=ROBOTARIUM_HERDER, lw=1.0, zorder=2)
        for j in range(m):
            ax.plot(run["p"][:k + 1, j, 0], run["p"][:k + 1, j, 1], "-",
                    color=colours[j], lw=1.3, zorder=2)
    xy = np.concatenate([run["p"][k], run["h"][k]])
    draw_robots(ax, xy, run["th"][k], colours + [ROBOTARIUM_HERDER] * n)


def robotarium_handles():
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
            Line2D([], [], ls="-", color="black", lw=1.6, label="arena (3.2 m x 2 m)"),
            Line2D([], [], ls=":", color="grey", lw=0.8, label="clipping box")]


def figure5_robotarium(data, out_dir):
    models = data._get("robotarium-models.csv", read_robotarium_models)
    fig = plt.figure(figsize=(FIG_WIDTH_IN, 8.0))
    grid = fig.add_gridspec(3, 2, height_ratios=[1, 1, 0.12], hspace=0.38)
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
    fig = plt.figure(figsize=(FIG_WIDTH_IN, 4.6))
    grid = fig.add_gridspec(2, 2, height_ratios=[1, 0.14])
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
