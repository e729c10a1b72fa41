"""The Monte Carlo success rate against the perturbation radius."""

import matplotlib.pyplot as plt

from plotting.common import save, solver_styles

GOAL_RATE = 0.95  # the root-tracking goal (bench/report/root_tracking.h)

TITLES = {"table1-inverse": "Inverse herd (Table I)",
          "table1-exponential": "Exponential herd (Table I)"}


def figure_montecarlo_sweep(data, out_dir):
    """Success rate with its 95 % Wilson interval against the radius of the
    start perturbation, one panel per scenario (None: no sweep rows)."""
    sweep = data.montecarlo_sweep()
    if sweep is None:
        return None
    scenarios = list(sweep)
    methods = list(dict.fromkeys(m for s in scenarios for m in sweep[s]))
    styles = solver_styles([m.split(" ")[0] for m in methods])
    fig, axes = plt.subplots(1, len(scenarios), figsize=(5.2 * len(scenarios), 4.2),
                             layout="constrained", squeeze=False, sharey=True)
    for ax, scenario in zip(axes[0], scenarios):
        for k, method in enumerate(methods):
            points = sorted(sweep[scenario].get(method, []))
            if not points:
                continue
            st = styles[method.split(" ")[0]]
            # A small sideways shift per method keeps the error bars apart.
            x = [p[0] * (1 + 0.03 * (k - len(methods) / 2)) for p in points]
            y = [p[1] for p in points]
            err = [[p[1] - p[2] for p in points], [p[3] - p[1] for p in points]]
            ax.errorbar(x, y, yerr=err, marker=st["marker"], color=st["color"],
                        capsize=3, lw=1.3, label=method)
        ax.set_title(TITLES.get(scenario, scenario), fontsize=11)
        ax.set_xlabel("radius of the start perturbation (m)")
        ax.set_ylim(-0.03, 1.03)
        ax.grid(True, alpha=0.3)
    axes[0][0].set_ylabel("success rate (95 % Wilson interval)")
    handles = {}
    for ax in axes[0]:
        for h, label in zip(*ax.get_legend_handles_labels()):
            handles.setdefault(label, h)
    axes[0][-1].legend(list(handles.values()), list(handles.keys()),
                       loc="upper left", bbox_to_anchor=(1.01, 1.0),
                       fontsize=9, frameon=False)
    return save(fig, out_dir, "montecarlo-sweep.png")


def figure_root_tracking(data, out_dir):
    """Success rate with its 95 % Wilson interval per configuration of the
    root-tracking grid, one panel per scenario, the explicit design's rate
    dashed (None: no tracking rows)."""
    rows = data.root_tracking()
    if rows is None:
        return None
    scenarios = list(rows)
    height = max(len(r) for r in rows.values())
    fig, axes = plt.subplots(1, len(scenarios),
                             figsize=(6.0 * len(scenarios), 0.9 + 0.24 * height),
                             layout="constrained", squeeze=False)
    for ax, scenario in zip(axes[0], scenarios):
        entries = rows[scenario]
        y = list(range(len(entries)))[::-1]
        for yi, (method, rate, low, high) in zip(y, entries):
            special = not method.count(" / ") or "nearest" in method
            ax.errorbar([rate], [yi], xerr=[[rate - low], [high - rate]],
                        fmt="s" if special else "o", capsize=2, lw=1.1,
                        color="black" if special else "tab:blue")
            if method.startswith("explicit"):
                ax.axvline(rate, color="grey", ls="--", lw=1)
        ax.axvline(GOAL_RATE, color="tab:red", ls=":", lw=1)
        ax.set_yticks(y)
        ax.set_yticklabels([e[0] for e in entries], fontsize=7)
        ax.set_xlim(-0.02, 1.02)
        ax.set_xlabel("success rate (95 % Wilson interval)")
        ax.set_title(TITLES.get(scenario, scenario), fontsize=11)
        ax.grid(True, axis="x", alpha=0.3)
    axes[0][0].set_ylabel("configuration: solver / predictor / step limit")
    return save(fig, out_dir, "root-tracking.png")
