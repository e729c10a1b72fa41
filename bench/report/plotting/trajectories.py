"""Figures 2, 3 and 4: closed-loop trajectories in the plane, the action
difference between the designs, and the time-varying reference."""

import sys

from matplotlib.lines import Line2D
import matplotlib.pyplot as plt
import numpy as np

from plotting.common import (
    DESIGNS,
    END_STYLE,
    EVADER_COLOUR,
    ErrorGroup,
    FIG_WIDTH_IN,
    GOAL_STYLE,
    HERDER_COLOUR,
    InputError,
    MODEL_COLOURS,
    START_STYLE,
    component_colours,
    legend_axes,
    padded_limits,
    save)


def herd_size(runs):
    """'m evaders by n herders' when all runs agree, else a neutral phrase."""
    sizes = {(r["m"], r["n"]) for r in runs}
    if len(sizes) != 1:
        return "several herd sizes"
    m, n = sizes.pop()
    return f"{m} evader{'s' if m > 1 else ''} by {n} herder{'s' if n > 1 else ''}"



def draw_xy(ax, run, k0=0, k1=None, evader_colours=None, reference="points"):
    """Herder and evader paths over samples k0..k1 with the paper's markers.

    The desired positions are marked as at the span's last sample; with
    reference="path" each reference's path over the span is drawn as well.
    """
    k1 = len(run["t"]) - 1 if k1 is None else k1
    span = slice(k0, k1 + 1)
    p, h, r = run["p"][span], run["h"][span], run["r"][span]
    colours = evader_colours or [EVADER_COLOUR] * run["m"]
    for i in range(run["n"]):
        ax.plot(h[:, i, 0], h[:, i, 1], "--", color=HERDER_COLOUR, lw=1.1)
    if reference == "path":
        for j in range(run["m"]):
            ax.plot(r[:, j, 0], r[:, j, 1], "-", color="red", lw=5, alpha=0.22,
                    solid_capstyle="round")
    for j in range(run["m"]):
        ax.plot(p[:, j, 0], p[:, j, 1], "-", color=colours[j], lw=1.4)
    ax.plot(p[0, :, 0], p[0, :, 1], **START_STYLE)
    ax.plot(h[0, :, 0], h[0, :, 1], **START_STYLE)
    ax.plot(p[-1, :, 0], p[-1, :, 1], **END_STYLE)
    ax.plot(h[-1, :, 0], h[-1, :, 1], **END_STYLE)
    ax.plot(r[-1, :, 0], r[-1, :, 1], **GOAL_STYLE)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.grid(True, alpha=0.3)


def xy_legend_handles(evader_labels=None, reference_path=False):
    """Legend entries for the x-y panels."""
    handles = [Line2D([], [], ls="--", color=HERDER_COLOUR, label="herders")]
    if evader_labels:
        handles += [Line2D([], [], ls="-", color=c, lw=1.4, label=lab)
                    for lab, c in evader_labels]
    else:
        handles.append(Line2D([], [], ls="-", color=EVADER_COLOUR, label="evaders"))
    if reference_path:
        handles.append(Line2D([], [], ls="-", color="red", lw=5, alpha=0.22,
                              label="reference path"))
    handles += [Line2D([], [], label="start", **START_STYLE),
                Line2D([], [], label="end", **END_STYLE),
                Line2D([], [], label="desired position", **GOAL_STYLE)]
    return handles


# --------------------------------------------------------------------------
# Figures
# --------------------------------------------------------------------------

def figure2_trajectories(data, out_dir):
    """Paper Fig. 2: trajectories (top) and evader coordinates over time (bottom)."""
    panels = [("(a) Inverse, explicit", "table1-inverse", "explicit"),
              ("(b) Exponential, explicit", "table1-exponential", "explicit"),
              ("(c) Inverse, implicit", "table1-inverse", "implicit"),
              ("(d) Exponential, implicit", "table1-exponential", "implicit")]
    runs, errors = [], []
    for _, scenario, design in panels:
        try:
            runs.append(data.trajectory(scenario, design))
        except InputError as e:
            errors.append(e)
    if errors:
        raise ErrorGroup(errors)

    xs = np.concatenate([np.concatenate([r["p"][..., 0].ravel(), r["h"][..., 0].ravel(),
                                         r["r"][..., 0].ravel()]) for r in runs])
    ys = np.concatenate([np.concatenate([r["p"][..., 1].ravel(), r["h"][..., 1].ravel(),
                                         r["r"][..., 1].ravel()]) for r in runs])
    xlim, ylim = padded_limits(xs, 0.05), padded_limits(ys, 0.05)
    m_max = max(r["m"] for r in runs)
    colours = component_colours(m_max)

    coordinate_limits = [padded_limits(np.concatenate(
        [np.concatenate([r["p"][..., a].ravel(), r["r"][..., a].ravel()]) for r in runs]))
        for a in range(2)]

    fig = plt.figure(figsize=(FIG_WIDTH_IN, 9.0), layout="constrained")
    grid = fig.add_gridspec(4, 4, height_ratios=[1.25, 0.8, 0.8, 0.16])
    for c, ((title, _, _), run) in enumerate(zip(panels, runs)):
        ax = fig.add_subplot(grid[0, c])
        draw_xy(ax, run)
        label_evaders(ax, run, 0, colours)
        ax.set_xlim(xlim)
        ax.set_ylim(ylim)
        ax.set_aspect("equal", adjustable="box")
        ax.set_title(title, fontsize=11)
        if c:
            ax.set_ylabel("")

        t = run["t"]
        for row, (axis, name) in enumerate(((0, "x"), (1, "y"))):
            ax = fig.add_subplot(grid[1 + row, c])
            for j in range(run["m"]):
                ax.plot(t, run["p"][:, j, axis], "-", color=colours[j], lw=1.4)
                ax.plot(t, run["r"][:, j, axis], "--", color=colours[j], lw=1.0)
            ax.set_xlim(t[0], t[-1])
            ax.set_ylim(coordinate_limits[axis])
            ax.set_ylabel(f"evader {name} (m)" if c == 0 else f"{name} (m)")
            ax.grid(True, alpha=0.3)
            if row == 1:
                ax.set_xlabel("time (s)")
            else:
                ax.tick_params(labelbottom=False)

    handles = xy_legend_handles()
    handles += [Line2D([], [], color=colours[j], lw=1.4, label=f"evader {j + 1}")
                for j in range(m_max)]
    handles += [Line2D([], [], color="grey", ls="--", lw=1.0, label="reference (dashed)")]
    legend_axes(fig.add_subplot(grid[3, :]), handles, ncol=6)
    fig.suptitle(f"Herding {herd_size(runs)} to static targets: trajectories (top) "
                 "and evader coordinates over time (bottom)", fontsize=12)
    return save(fig, out_dir, "fig2-trajectories.png")


def action_difference(implicit, explicit):
    """(t, d): explicit minus implicit herder positions on the implicit times."""
    if (implicit["m"], implicit["n"]) != (explicit["m"], explicit["n"]):
        raise InputError(explicit["path"], f"expected {implicit['m']} evaders and "
                         f"{implicit['n']} herders as in {implicit['path']}")
    ti, te = implicit["t"], explicit["t"]
    if len(ti) == len(te) and np.allclose(ti, te, rtol=0, atol=1e-9):
        return ti, explicit["h"] - implicit["h"]
    keep = (ti >= te[0] - 1e-9) & (ti <= te[-1] + 1e-9)
    if keep.sum() < 2:
        raise InputError(explicit["path"], "expected times overlapping those of "
                         + implicit["path"])
    t = ti[keep]
    he = np.empty((len(t), implicit["n"], 2))
    for i in range(implicit["n"]):
        for a in range(2):
            he[:, i, a] = np.interp(t, te, explicit["h"][:, i, a])
    return t, he - implicit["h"][keep]


def figure3_action_difference(data, out_dir):
    """Paper Fig. 3: u_explicit(t) - u_implicit(t) per herder coordinate."""
    panels = [("Inverse model", "table1-inverse"),
              ("Exponential model", "table1-exponential")]
    curves, runs, errors = [], [], []
    for _, scenario in panels:
        try:
            implicit = data.trajectory(scenario, "implicit")
            explicit = data.trajectory(scenario, "explicit")
            curves.append(action_difference(implicit, explicit))
            runs.append(implicit)
        except InputError as e:
            errors.append(e)
    if errors:
        raise ErrorGroup(errors)

    n_max = max(d.shape[1] for _, d in curves)
    colours = component_colours(2 * n_max)
    fig = plt.figure(figsize=(FIG_WIDTH_IN, 4.6), layout="constrained")
    grid = fig.add_gridspec(1, 3, width_ratios=[1, 1, 0.16])
    axes = [fig.add_subplot(grid[0, c]) for c in range(2)]
    for ax, (title, _), (t, d) in zip(axes, panels, curves):
        for i in range(d.shape[1]):
            for a in range(2):
                ax.plot(t, d[:, i, a], color=colours[2 * i + a], lw=1.3)
        ax.axhline(0, color="black", lw=0.6)
        ax.set_xlim(t[0], t[-1])
        ax.set_title(title, fontsize=11)
        ax.set_xlabel("time (s)")
        ax.set_ylabel(r"$u_\mathrm{explicit} - u_\mathrm{implicit}$ (m)")
        ax.grid(True, alpha=0.3)
    handles = [Line2D([], [], color=colours[2 * i + a], lw=1.5,
                      label=f"h{i + 1}_{'xy'[a]}")
               for i in range(n_max) for a in range(2)]
    legend_axes(fig.add_subplot(grid[0, 2]), handles, ncol=1,
                title="herder coordinate")
    fig.suptitle("Difference between the explicit and the implicit action "
                 f"(herder positions), {herd_size(runs)}", fontsize=12)
    return save(fig, out_dir, "fig3-action-difference.png")


def sample_span(t, t0, t1):
    """First and last sample index within [t0, t1] (at least two samples)."""
    k0 = min(int(np.searchsorted(t, t0, side="left")), len(t) - 2)
    k1 = int(np.searchsorted(t, t1, side="right")) - 1
    return k0, min(max(k1, k0 + 1), len(t) - 1)


def span_limits(runs, t0, t1, axis, pad=0.06):
    """Axis limits holding every herder, evader and reference of the runs in [t0, t1]."""
    a = "xy".index(axis)
    values = []
    for run in runs:
        k0, k1 = sample_span(run["t"], t0, t1)
        for key in ("p", "h", "r"):
            values.append(run[key][k0:k1 + 1, :, a].ravel())
    return padded_limits(np.concatenate(values), pad)


def label_evaders(ax, run, k, colours):
    """Write each evader's number next to its position at sample k."""
    for j in range(run["m"]):
        x, y = run["p"][k, j]
        ax.annotate(str(j + 1), (x, y), xytext=(4, 4), textcoords="offset points",
                    fontsize=8, color=colours[j])


def time_windows(t_end):
    """The paper's windows: the first instants, then three equal parts to the end."""
    first = min(12.0, t_end / 10)
    edges = np.linspace(first, t_end, 4)
    return [(0.0, first)] + [(edges[k], edges[k + 1]) for k in range(3)]


def figure4_time_varying(data, out_dir, models, success_radius):
    """Paper Fig. 4: the time-varying references, implicit and explicit designs."""
    runs, errors = {}, []
    for design in DESIGNS:
        try:
            runs[design] = data.trajectory("fig4-time-varying", design)
        except InputError as e:
            errors.append(e)
    if errors:
        raise ErrorGroup(errors)
    implicit, explicit = runs["implicit"], runs["explicit"]
    if (implicit["m"], implicit["n"]) != (explicit["m"], explicit["n"]):
        raise InputError(explicit["path"], f"expected {implicit['m']} evaders and "
                         f"{implicit['n']} herders as in {implicit['path']}")
    m = implicit["m"]
    if len(models) == m:
        colours = [MODEL_COLOURS[k] for k in models]
        labels = []
        for model in dict.fromkeys(models):
            which = [str(j + 1) for j in range(m) if models[j] == model]
            noun = "evader" if len(which) == 1 else "evaders"
            labels.append((f"{model.capitalize()} {noun} {', '.join(which)}",
                           MODEL_COLOURS[model]))
    else:
        print(f"plot_figures: warning: --fig4-models lists {len(models)} models, "
              f"the time-varying run has {m} evaders; colouring by index",
              file=sys.stderr)
        colours = component_colours(m)
        labels = [(f"evader {j + 1}", colours[j]) for j in range(m)]

    t_end = min(implicit["t"][-1], explicit["t"][-1])
    windows = time_windows(t_end)
    fig = plt.figure(figsize=(FIG_WIDTH_IN, 12.4), layout="constrained")
    grid = fig.add_gridspec(5, 4, height_ratios=[1.35, 0.14, 1.0, 1.0, 0.85])

    ax = fig.add_subplot(grid[0, :])
    draw_xy(ax, implicit, evader_colours=colours, reference="path")
    label_evaders(ax, implicit, 0, colours)
    ax.set_xlim(span_limits([implicit], 0, implicit["t"][-1], "x", 0.02))
    ax.set_ylim(span_limits([implicit], 0, implicit["t"][-1], "y", 0.04))
    ax.set_aspect("equal", adjustable="box")
    ax.set_title("(a) Implicit design, whole run: t in [0, %.0f] s" % implicit["t"][-1],
                 fontsize=11)
    legend_axes(fig.add_subplot(grid[1, :]),
                xy_legend_handles(labels, reference_path=True), ncol=8)

    for c, (w0, w1) in enumerate(windows):
        xlim = span_limits(runs.values(), w0, w1, "x")
        ylim = span_limits(runs.values(), w0, w1, "y")
        for row, design in enumerate(DESIGNS):
            run = runs[design]
            ax = fig.add_subplot(grid[2 + row, c])
            k0, k1 = sample_span(run["t"], w0, w1)
            draw_xy(ax, run, k0, k1, evader_colours=colours, reference="path")
            if c == 0:
                label_evaders(ax, run, k0, colours)
            ax.set_xlim(xlim)
            ax.set_ylim(ylim)
            t = run["t"]
            ax.set_title(f"({'bcde'[c]}{'' if row == 0 else chr(39)}) {design}, "
                         f"t in [{t[k0]:.0f}, {t[k1]:.0f}] s", fontsize=10)
            if c:
                ax.set_ylabel("")
            if row == 0:
                ax.set_xlabel("")

    ax = fig.add_subplot(grid[4, :])
    for design, style, colour in (("implicit", "-", "tab:blue"),
                                  ("explicit", "--", "tab:orange")):
        run = runs[design]
        worst = np.max(np.linalg.norm(run["p"] - run["r"], axis=2), axis=1)
        ax.semilogy(run["t"], np.maximum(worst, 1e-12), style, lw=1.3,
                    color=colour, label=f"{design} design")
    ax.axhline(success_radius, color="grey", lw=1.0, ls=":",
               label=f"success radius ({success_radius:g} m)")
    for w0, _ in windows[1:]:
        ax.axvline(w0, color="black", lw=0.6, alpha=0.4)
    ax.set_xlim(0, implicit["t"][-1])
    ax.set_xlabel("time (s)")
    ax.set_ylabel("worst evader distance\nto reference (m)")
    ax.set_title("(f) Largest evader-to-reference distance, both designs "
                 "(vertical lines: window limits of (b)-(e))", fontsize=10)
    ax.grid(True, which="major", alpha=0.3)
    ax.legend(loc="upper right", fontsize=9, ncol=3)
    fig.suptitle(f"{implicit['n']} herders herding {m} heterogeneous evaders along "
                 "sinusoidal references: implicit design (a)-(e), explicit (b')-(e')",
                 fontsize=12)
    return save(fig, out_dir, "fig4-time-varying.png")
