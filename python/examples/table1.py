"""Table I of the paper from Python: both models, both designs, with the
herd's error over time plotted (docs/python.md).

    PYTHONPATH=build/release/python /usr/bin/python3 python/examples/table1.py table1.png
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import herdbench  # noqa: E402

RUNS = [  # (scenario, design keywords, label)
    ("paper/table1-inverse", {"controller": "implicit", "solver": "lm"}, "inverse, implicit lm"),
    ("paper/table1-inverse", {"controller": "explicit", "integrator": "euler"}, "inverse, explicit euler"),
    ("paper/table1-exponential", {"controller": "implicit", "solver": "lm"}, "exponential, implicit lm"),
    ("paper/table1-exponential", {"controller": "explicit", "integrator": "euler"}, "exponential, explicit euler"),
]


def herd_error(trajectory):
    """||x - x*||_2 of the whole herd at every sample (m)."""
    evaders = sorted({name[:-2] for name in trajectory if name.startswith("p") and name.endswith("_x")})
    squares = sum((trajectory[f"{e}_{c}"] - trajectory[f"r{e[1:]}_{c}"]) ** 2
                  for e in evaders for c in ("x", "y"))
    return np.sqrt(squares)


def main(out):
    figure, axes = plt.subplots(figsize=(6, 3.5))
    print(f"{'run':30} {'final max error (m)':>20} {'k mean':>8} {'eta mean (m/s)':>15}")
    for scenario, design, label in RUNS:
        run = herdbench.simulate(scenario, **design)
        s = run.summary
        print(f"{label:30} {s['final_error_max']:20.4f} {s['k_mean']:8.2f} {s['eta_mean']:15.2e}")
        t = run.trajectory["t"]
        axes.semilogy(t, herd_error(run.trajectory), label=label)
    axes.set_xlabel("time (s)")
    axes.set_ylabel("herd error ||x - x*|| (m)")
    axes.grid(True, which="both", alpha=0.3)
    axes.legend()
    figure.tight_layout()
    figure.savefig(out)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "table1.png")
