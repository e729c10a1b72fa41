"""The scaling figure and the performance profiles (Table II and the test set)."""

import math

from matplotlib.lines import Line2D
import matplotlib.pyplot as plt
import matplotlib.ticker
import numpy as np

from plotting.common import save, solver_styles


def figure_scaling(data, out_dir):
    """Median solve time against the system size 2m, per solver and shape
    (None: no scaling/ entries in the run)."""
    points = data.scaling()
    if points is None:
        return None
    solvers = list(dict.fromkeys(p["solver"] for p in points))
    styles = solver_styles(solvers)
    fig, ax = plt.subplots(figsize=(9.5, 5.6), layout="constrained")
    for solver in solvers:
        st = styles[solver]
        for shape, line in (("square", "-"), ("wide", "--")):
            pts = sorted((p for p in points if p["solver"] == solver
                          and (p["n"] == p["m"]) == (shape == "square")
                          and p["tau"] is not None), key=lambda p: p["m"])
            if not pts:
                continue
            x = np.array([2 * p["m"] for p in pts])
            y = np.array([p["tau"] for p in pts])
            ax.plot(x, y, line, color=st["color"], lw=1.4)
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
    ax.set_xlabel("system size 2m (equations; wide systems have 2n = 4m unknowns)")
    ax.set_ylabel(r"median solve time $\tau$ per sample (s)")
    ax.set_title("Solve time against system size", fontsize=12)
    ax.grid(True, which="major", alpha=0.3)
    ax.grid(True, which="minor", axis="y", alpha=0.12)
    handles = [Line2D([], [], color=styles[s]["color"], marker=styles[s]["marker"],
                      lw=1.4, label=s) for s in solvers]
    handles += [Line2D([], [], color="black", ls="-", lw=1.4, label="square (n = m)"),
                Line2D([], [], color="black", ls="--", lw=1.4, label="wide (n = 2m)"),
                Line2D([], [], color="black", marker="o", ls="none",
                       markerfacecolor="white", label="success rate < 1")]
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
