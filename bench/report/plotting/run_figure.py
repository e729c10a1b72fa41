"""The figure of one run folder (`herdbench plot`) and the panels it shares
with the animation (`herdbench animate`): the plane (trajectories, targets or
reference path; for robot runs the arena, robot discs and headings), each
evader's distance to its reference over time, and for the implicit design the
solver's iterations and residual per sample with the non-converged samples
marked by status."""

from matplotlib.lines import Line2D
import matplotlib.pyplot as plt
import matplotlib.ticker
import numpy as np

from plotting.common import (
    FIG_WIDTH_IN,
    component_colours,
    legend_axes,
    padded_limits,
    save_file)
from plotting.robotarium import (
    ROBOTARIUM_COLOURS,
    ROBOTARIUM_HERDER,
    arena_label,
    draw_arena,
    draw_robotarium_state,
    draw_robots,
    robotarium_handles)
from plotting.run_folder import END_STATUSES, evader_errors, run_title
from plotting.trajectories import draw_xy, label_evaders, xy_legend_handles

# Non-converged samples, one marker per status (docs/contracts.md).
STATUS_STYLES = {
    "max_iterations": dict(marker="x", color="tab:red"),
    "stalled": dict(marker="^", color="tab:orange"),
    "time_limit": dict(marker="s", color="tab:brown"),
    "numerical_failure": dict(marker="D", color="black"),
    "evaluation_failed": dict(marker="P", color="tab:pink"),
    "not_run": dict(marker="o", color="tab:gray"),
    "diverged": dict(marker="v", color="tab:purple"),
}
OTHER_STATUS = dict(marker="*", color="black")
LINE_STYLES = ("-", "--", ":", "-.")
# Lines with more points than this are rasterised in PDF and SVG files,
# which keeps them small; the axes, labels and text stay vector.
RASTER_POINTS = 5000
# The earlier poses a robot run's plane shows, faded, as fractions of the run.
GHOST_FRACTIONS = (0.0, 1 / 3, 2 / 3)


def evader_styles(run):
    """(colours, line styles, labels) of the m evaders: robot runs colour
    them by model (the Robotarium figures' convention) and tell evaders of
    one model apart by line style; point runs give each its own colour."""
    m, models = run["m"], run["scene"]["models"]
    named = models or [None] * m
    labels = [f"evader {j + 1}" + (f" ({x.capitalize()})" if x else "")
              for j, x in enumerate(named)]
    if run["scene"]["robots"] and models:
        colours = [ROBOTARIUM_COLOURS[x] for x in models]
        seen = {}
        styles = []
        for x in models:
            styles.append(LINE_STYLES[seen.get(x, 0) % len(LINE_STYLES)])
            seen[x] = seen.get(x, 0) + 1
        return colours, styles, labels
    return component_colours(m), ["-"] * m, labels


def plane_limits(run):
    """Fixed x and y limits (m) holding every position of the run."""
    values = [run[key][..., a].ravel() for key in ("p", "h", "r") for a in (0, 1)]
    x = np.concatenate(values[0::2])
    y = np.concatenate(values[1::2])
    return padded_limits(x[np.isfinite(x)], 0.05), padded_limits(y[np.isfinite(y)], 0.05)


def is_wide(run):
    """True when the plane (the arena, or the run's extent) is much wider
    than high: figures then put it on top across their width."""
    (x0, x1), (y0, y1) = (run["scene"]["arena"]["x_m"], run["scene"]["arena"]["y_m"]) \
        if run["scene"]["arena"] is not None else plane_limits(run)
    return (y1 - y0) / (x1 - x0) < 0.45


def sample_at(run, t):
    """The last sample at or before time t (s)."""
    return max(int(np.searchsorted(run["t"], t, side="right")) - 1, 0)


def draw_plane(ax, run, k, limits=None, ghosts=False):
    """The plane at sample k: paths up to k, the agents at k and the desired
    positions at k (robot runs: in their arena, robots as discs with heading
    ticks; `ghosts` adds faded robots at GHOST_FRACTIONS of the run). Axes
    in metres; `limits` (plane_limits) fixes them for point runs."""
    scene = run["scene"]
    colours, _, _ = evader_styles(run)
    if scene["robots"]:
        if scene["arena"] is not None:
            draw_arena(ax, scene["arena"])
        else:
            ax.set_xlabel("x (m)")
            ax.set_ylabel("y (m)")
        if ghosts:
            t0, t1 = run["t"][0], run["t"][k]
            for fraction in GHOST_FRACTIONS:
                g = sample_at(run, t0 + fraction * (t1 - t0))
                th = run["th"][g] if run["th"] is not None else None
                draw_robots(ax, np.concatenate([run["p"][g], run["h"][g]]), th,
                            colours + [ROBOTARIUM_HERDER] * run["n"], alpha=0.3,
                            radius=scene["robot_radius"])
        draw_robotarium_state(ax, run, None, k, trails=True,
                              reference_path=scene["time_varying"],
                              radius=scene["robot_radius"], colours=colours)
    else:
        draw_xy(ax, run, 0, k, evader_colours=colours,
                reference="path" if scene["time_varying"] else "points")
        label_evaders(ax, run, 0, colours)
    if limits is not None and scene["arena"] is None:
        ax.set_xlim(limits[0])
        ax.set_ylim(limits[1])
    ax.set_aspect("equal", adjustable="box")


def plane_handles(run, ghosts=True, now=False):
    """Legend entries of the plane panel (`ghosts`: with the faded earlier
    poses of robot runs; `now`: the agents' marker is the current position,
    not the end)."""
    scene = run["scene"]
    colours, styles, labels = evader_styles(run)
    evaders = [Line2D([], [], color=c, ls=s, lw=1.4, label=lab)
               for c, s, lab in zip(colours, styles, labels)]
    if not scene["robots"]:
        handles = xy_legend_handles(list(zip(labels, colours)),
                                    reference_path=scene["time_varying"])
        for h in handles:
            if now and h.get_label() == "end":
                h.set_label("now")
        return handles
    handles = [robotarium_handles(scene["arena"])[0]] + evaders
    handles.append(Line2D([], [], marker="o", ls="none", markerfacecolor="none",
                          markeredgecolor="red", markeredgewidth=1.8,
                          markersize=8, label="desired positions"))
    if scene["time_varying"]:
        handles.append(Line2D([], [], ls="-", color="red", lw=4, alpha=0.3,
                              label="desired path"))
    if scene["arena"] is not None:
        handles += [Line2D([], [], ls="-", color="black", lw=1.6,
                           label=arena_label(scene["arena"])),
                    Line2D([], [], ls=":", color="grey", lw=0.8,
                           label="clipping box")]
    if ghosts:
        handles.append(Line2D([], [], marker="o", ls="none", markersize=8,
                              markerfacecolor="grey", markeredgecolor="black",
                              alpha=0.3, label="earlier poses (faded)"))
    return handles


def draw_errors(ax, run, until=None):
    """Each evader's distance to its reference (m) against time (s), log
    scale, with the success radius when known; up to sample `until`."""
    end = len(run["t"]) if until is None else until + 1
    colours, styles, labels = evader_styles(run)
    errors = np.maximum(evader_errors(run), 1e-12)
    for j in range(run["m"]):
        ax.semilogy(run["t"][:end], errors[:end, j], ls=styles[j],
                    color=colours[j], lw=1.2, label=labels[j])
    radius = run["scene"]["success_radius"]
    if radius is not None:
        ax.axhline(radius, color="grey", lw=1.0, ls=":",
                   label=f"success radius ({radius:g} m)")
    ax.set_xlim(run["t"][0], run["t"][-1])
    ax.set_ylabel("distance to\nreference (m)")
    ax.grid(True, which="major", alpha=0.3)


def mark_statuses(ax, t, values, status):
    """Markers at the samples whose status is not `converged`, one style per
    status, labelled with their counts."""
    for name in dict.fromkeys(status):
        if name == "converged" or name in END_STATUSES:
            continue
        which = status == name
        style = STATUS_STYLES.get(name, OTHER_STATUS)
        ax.plot(t[which], values[which], ls="none", markersize=4,
                label=f"{name} ({int(which.sum())} samples)", **style)


def draw_iterations(ax, run):
    """The solver's iterations per sample, the non-converged samples marked."""
    k = run["samples"]
    t, it, status = run["t"][:k], run["iterations"][:k], run["status"][:k]
    ax.plot(t, it, drawstyle="steps-post", color="tab:blue", lw=0.8,
            label="iterations")
    mark_statuses(ax, t, it, status)
    ax.yaxis.set_major_locator(matplotlib.ticker.MaxNLocator(integer=True))
    ax.set_xlim(run["t"][0], run["t"][-1])
    ax.set_ylabel("solver iterations\nper sample")
    ax.grid(True, alpha=0.3)


def draw_residual(ax, run):
    """The residual ||h|| per sample (m/s), log scale, with the converged
    threshold of the implicit design and the non-converged samples marked."""
    k = run["samples"]
    t, eta, status = run["t"][:k], run["residual"][:k], run["status"][:k]
    eta = np.where(np.isfinite(eta), np.maximum(eta, 1e-16), np.nan)
    ax.semilogy(t, eta, color="tab:green", lw=0.8, label="residual")
    mark_statuses(ax, t, eta, status)
    tolerance = run["scene"]["residual_tolerance"]
    if tolerance is not None:
        ax.axhline(tolerance, color="grey", lw=1.0, ls=":",
                   label=f"residual tolerance ({tolerance:g} m/s)")
    ax.set_xlim(run["t"][0], run["t"][-1])
    ax.set_ylabel("residual ||h||\nper sample (m/s)")
    ax.grid(True, which="major", alpha=0.3)


def rasterise_dense_lines(fig):
    for ax in fig.axes:
        for line in ax.get_lines():
            if len(line.get_xdata()) > RASTER_POINTS:
                line.set_rasterized(True)


def figure_run(run, path, fmt):
    """Draw the run's figure into `path` in format `fmt` (png, pdf, svg).
    A plane much wider than high goes on top across the figure, the time
    panels below it; otherwise the plane is on the left, the time panels on
    the right."""
    implicit = run["summary"]["controller"] == "implicit"
    panels = ["errors", "iterations", "residual"] if implicit else \
        ["errors", "residual"]
    limits = plane_limits(run)
    if is_wide(run):
        (x0, x1), (y0, y1) = limits
        plane_height = min(max(FIG_WIDTH_IN * (y1 - y0) / (x1 - x0), 2.4), 5.0)
        fig = plt.figure(figsize=(FIG_WIDTH_IN, plane_height + 1.9 * len(panels)
                                  + 1.2), layout="constrained")
        grid = fig.add_gridspec(len(panels) + 2, 1, height_ratios=[
            plane_height] + [1.9] * len(panels) + [0.7])
        plane = fig.add_subplot(grid[0, 0])
        cells = [grid[1 + row, 0] for row in range(len(panels))]
        legend_cell = grid[len(panels) + 1, 0]
    else:
        fig = plt.figure(figsize=(FIG_WIDTH_IN, 7.4), layout="constrained")
        grid = fig.add_gridspec(len(panels) + 1, 2, width_ratios=[1.2, 1],
                                height_ratios=[1] * len(panels) + [0.22])
        plane = fig.add_subplot(grid[:len(panels), 0])
        cells = [grid[row, 1] for row in range(len(panels))]
        legend_cell = grid[len(panels), :]
    last = len(run["t"]) - 1
    draw_plane(plane, run, last, limits, ghosts=run["scene"]["robots"])
    plane.set_title("trajectories" + (" in the arena" if run["scene"]["arena"]
                                      else ""), fontsize=10)
    axes = []
    for row, (name, cell) in enumerate(zip(panels, cells)):
        ax = fig.add_subplot(cell, sharex=axes[0] if axes else None)
        axes.append(ax)
        if name == "errors":
            draw_errors(ax, run)
            ax.set_title("each evader's distance to its reference", fontsize=10)
            ax.legend(fontsize=7, ncol=2 if run["m"] > 3 else 1, loc="best")
        elif name == "iterations":
            draw_iterations(ax, run)
            ax.set_title("iterations per sample (non-converged samples "
                         "marked by status)", fontsize=10)
            if len(ax.get_lines()) > 1:
                ax.legend(fontsize=7, loc="best")
        else:
            draw_residual(ax, run)
            ax.set_title("residual per sample" + (
                "" if implicit else " (the explicit design's ||h(x, u, t)||)"),
                fontsize=10)
            ax.legend(fontsize=7, loc="best")
        if row < len(panels) - 1:
            ax.tick_params(labelbottom=False)
    axes[-1].set_xlabel("time (s)")
    legend_axes(fig.add_subplot(legend_cell), plane_handles(run), ncol=6)
    s = run["summary"]
    error = s.get("final_error_max")
    fig.suptitle(run_title(run) + (f"; largest final distance {error:.3g} m"
                                   if isinstance(error, (int, float)) else ""),
                 fontsize=12)
    rasterise_dense_lines(fig)
    try:
        save_file(fig, path, fmt)
    finally:
        plt.close(fig)
