"""The scaling figure and the performance profiles (Table II and the test set)."""

import math

from matplotlib.lines import Line2D
import matplotlib.pyplot as plt
import matplotlib.ticker
import numpy as np

from plotting.common import save, solver_styles


def scaling_series(points, solver, shape):
    """The points of one solver and shape ("square": n = m, "wide": n = 2m)
    that have a time, by size."""
    return sorted((p for p in points if p["solver"] == solver
                   and (p["n"] == p["m"]) == (shape == "square")
                   and p["tau"] is not None), key=lambda p: p["m"])


def figure_scaling(data, out_dir):
    """Median solve time against the number of equations 2m, per solver and
    shape. When scaling.csv carries the spread over the repetitions (the
    smallest and the largest of the repetitions' medians), it is drawn as
    error bars and, since on the time axis's decades it hides behind the
    markers, again as a percentage of the median in a panel below (None: no
    scaling/ entries in the run)."""
    points = data.scaling()
    if points is None:
        return None
    solvers = list(dict.fromkeys(p["solver"] for p in points))
    styles = solver_styles(solvers)
    spread = any(p.get("low") is not None for p in points)
    if spread:
        fig, (ax, ax_spread) = plt.subplots(
            2, 1, figsize=(9.5, 7.2), layout="constrained", sharex=True,
            gridspec_kw=dict(height_ratios=[3, 1]))
    else:
        fig, ax = plt.subplots(figsize=(9.5, 5.6), layout="constrained")
    for solver in solvers:
        st = styles[solver]
        for shape, line in (("square", "-"), ("wide", "--")):
            pts = scaling_series(points, solver, shape)
            if not pts:
                continue
            x = np.array([2 * p["m"] for p in pts])
            y = np.array([p["tau"] for p in pts])
            ax.plot(x, y, line, color=st["color"], lw=1.4)
            bars = [(xi, yi, p) for p, xi, yi in zip(pts, x, y)
                    if p.get("low") is not None]
            if bars:
                ax.errorbar([b[0] for b in bars], [b[1] for b in bars],
                            yerr=[[b[1] - b[2]["low"] for b in bars],
                                  [b[2]["high"] - b[1] for b in bars]],
                            fmt="none", ecolor=st["color"], elinewidth=1.1,
                            capsize=3, zorder=3)
                ax_spread.plot([b[0] for b in bars],
                               [100 * (b[2]["high"] - b[2]["low"]) / b[1]
                                for b in bars],
                               line, color=st["color"], marker=st["marker"],
                               markersize=5, lw=0.9)
            for p, xi, yi in zip(pts, x, y):
                full = p["success"] >= 1
                ax.plot(xi, yi, st["marker"], color=st["color"], markersize=7,
                        markerfacecolor=st["color"] if full else "white",
                        markeredgewidth=1.4)
    ax.set_xscale("log")
    ax.set_yscale("log")
    sizes = sorted({2 * p["m"] for p in points})
    ax.set_xticks(sizes)
    ax.set_xticklabels([str(s) for s in sizes])
    ax.xaxis.set_minor_locator(matplotlib.ticker.NullLocator())
    x_label = ("equations 2m (m evaders; square systems have 2m unknowns, "
               "wide ones 2n = 4m)")
    ax.set_ylabel(r"median solve time $\tau$ per sample (s)")
    ax.set_title("Solve time against the number of equations", fontsize=12)
    ax.grid(True, which="major", alpha=0.3)
    ax.grid(True, which="minor", axis="y", alpha=0.12)
    handles = [Line2D([], [], color=styles[s]["color"], marker=styles[s]["marker"],
                      lw=1.4, label=s) for s in solvers]
    handles += [Line2D([], [], color="black", ls="-", lw=1.4, label="square (n = m)"),
                Line2D([], [], color="black", ls="--", lw=1.4, label="wide (n = 2m)"),
                Line2D([], [], color="black", marker="o", ls="none",
                       markerfacecolor="white", label="success rate < 1")]
    if spread:
        reps = sorted({p["repetitions"] for p in points
                       if p.get("repetitions")})
        counts = "/".join(str(r) for r in reps) or "several"
        handles.append(ax.errorbar([], [], yerr=[], fmt="none", ecolor="black",
                                   capsize=3, label="smallest to largest\n"
                                   f"median of {counts}\nrepetitions"))
        ax.tick_params(labelbottom=False)
        ax_spread.set_xlabel(x_label)
        ax_spread.set_ylabel("spread over the\nrepetitions (%)")
        ax_spread.set_ylim(bottom=0)
        ax_spread.grid(True, which="major", alpha=0.3)
        ax_spread.set_title("(largest - smallest) repetition median, in % of "
                            "the median", fontsize=10)
    else:
        ax.set_xlabel(x_label)
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0),
              fontsize=9, frameon=False)
    return save(fig, out_dir, "scaling.png")


def figure_profile(data, out_dir):
    """Dolan-More performance profile: fraction solved within a factor of the
    best (None: no Table II entries in the run)."""
    curves = data.profile()
    if curves is None:
        return None
    return draw_profile(curves, out_dir, "performance-profile.png",
                        "Performance profile (Dolan and Moré)")


def figure_testset_profile(data, out_dir):
    """The same profile over the herd-v1 test set (None: no testset/ entries)."""
    curves = data.testset_profile()
    if curves is None:
        return None
    return draw_profile(curves, out_dir, "testset-profile.png",
                        "Performance profile over the herd-v1 test set")


def draw_profile(curves, out_dir, name, title):
    """One step curve per "<solver>/<profile>" entry of a profile CSV."""
    # Entries are "<solver>/<profile>": colour and marker by solver, solid
    # for warm-start, dashed for library-defaults.
    styles = solver_styles(list(dict.fromkeys(k.split("/")[0] for k in curves)))
    finite = [f for factors, _ in curves.values() for f in factors if math.isfinite(f)]
    right = max(max(finite, default=1.0) * 1.5, 2.0)
    fig, ax = plt.subplots(figsize=(9.5, 5.6), layout="constrained")
    for solver, (factors, fractions) in curves.items():
        x = [min(f, right) for f in factors]
        y = list(fractions)
        if x[0] > 1:
            x.insert(0, 1.0)
            y.insert(0, 0.0)
        if x[-1] < right:
            x.append(right)
            y.append(y[-1])
        base, _, profile = solver.partition("/")
        ax.step(x, y, where="post", color=styles[base]["color"], lw=1.7,
                linestyle="--" if profile == "library-defaults" else "-",
                label=f"{base} {profile} ({y[-1]:.0%} solved)".replace("  ", " "))
    ax.set_xscale("log")
    ax.set_xlim(1.0, right)
    ticks = [b * 10 ** e for e in range(0, int(math.log10(right)) + 1)
             for b in (1, 2, 5) if b * 10 ** e <= right]
    ax.set_xticks(ticks)
    ax.xaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
    ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.set_ylim(-0.02, 1.02)
    ax.set_xlabel(r"performance ratio factor $\theta$ (solve time / best solve time)")
    ax.set_ylabel(r"fraction of problems solved within $\theta$")
    ax.set_title(title, fontsize=12)
    ax.grid(True, which="major", alpha=0.3)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=9,
              frameon=False)
    return save(fig, out_dir, name)


# --------------------------------------------------------------------------
# Main
# --------------------------------------------------------------------------

# --------------------------------------------------------------------------
# Robotarium emulation (paper Sec. V)
# --------------------------------------------------------------------------
