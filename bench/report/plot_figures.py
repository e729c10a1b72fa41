#!/usr/bin/python3
"""Draw the report's figures from the CSV files the report step writes.

Usage:
    /usr/bin/python3 bench/report/plot_figures.py --data DATA_DIR --out OUT_DIR
        [--fig4-models inverse,inverse,exponential] [--success-radius 0.05]

Needs matplotlib (Agg backend) and numpy only.

Inputs, all in DATA_DIR, all CSV with a header row; columns are found by their
header name, never by position, and extra columns are ignored:

  trajectory-<scenario>-<design>.csv
      for <scenario> in table1-inverse, table1-exponential, fig4-time-varying
      and <design> in implicit, explicit: the columns of `herdbench simulate`'s
      trajectory.csv (docs/contracts.md). Used here: t, p{j}_x, p{j}_y (j = 1..m),
      h{i}_x, h{i}_y (i = 1..n), r{j}_x, r{j}_y, all finite numbers in every
      row, at least two rows, t strictly increasing. The rows may be a
      decimation of the samples. The controller fields (iterations, residual,
      solve_time_s, status) are not read, so they may be empty or "nan" (as in
      the last row, status "end").
  scaling.csv
      solver, m, n, tau_median_s, success_rate: one row per solver and size,
      with whole m >= 1 and n = m (square) or n = 2m (wide), tau_median_s > 0
      in seconds (an empty or "nan" value means no time: the point is left
      out), 0 <= success_rate <= 1. Sizes a solver could not run are simply
      absent.
  profile.csv
      solver, factor, fraction: the Dolan-More step points of each solver, with
      factor >= 1 ascending within a solver (factor "inf" allowed as the last
      point: the curve holds its last level up to the plot's right edge) and
      0 <= fraction <= 1.

Outputs, written into OUT_DIR (created if needed), each one PNG of at most about
1600 px wide, saved to a temporary name and then renamed:

  fig2-trajectories.png      table1-* trajectories, both designs (paper Fig. 2)
  fig3-action-difference.png explicit minus implicit herder positions (Fig. 3);
                             the explicit run is interpolated onto the implicit
                             run's times when the grids differ
  fig4-time-varying.png      fig4-time-varying, both designs (paper Fig. 4)
  scaling.png                solve time against system size 2m, per solver
  performance-profile.png    Dolan-More performance profile, per solver
  fig5-robotarium.png        Robotarium emulation, Fig. 5a-d style (four panels)
  fig6-robotarium.png        Robotarium emulation, Fig. 6 style (start, end)

The Robotarium figures read trajectory-robotarium-<exp>-explicit.csv for <exp>
in fig5a, fig5b, fig5c, fig5d, fig6-time-varying (trajectory.csv columns, with
the headings p{j}_th, h{i}_th of unicycle runs) and robotarium-models.csv
(experiment, evader, model with model inverse or exponential), which gives each
evader's colour (Inverse green, Exponential purple).
  testset-profile.png        the same over the herd-v1 test set (from
                             testset-profile.csv, same columns as
                             profile.csv; skipped when it has no rows)

The path of every figure written is printed on stdout, one per line. A missing
or malformed input prints `plot_figures: error: <file>: <what was expected>` on
stderr; the figures whose inputs are fine are still written, and the exit status
is 2. Bad command-line arguments exit with status 2 as well (argparse).

--fig4-models gives the evader models of the time-varying scenario, in evader
order, only to colour them (Inverse purple, Exponential red); the trajectory
file does not carry them. --success-radius draws that distance (m) on the
error-versus-time panel of Fig. 4.
"""

import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

DPI = 120
FIG_WIDTH_IN = 13.0  # 1560 px at DPI

DESIGNS = ("implicit", "explicit")

# The solvers `herdbench` knows, in a fixed order so that each keeps its colour
# and marker from one figure to the next; other names get the next free ones.
KNOWN_SOLVERS = ("lm", "lm-adaptive", "ceres-tiny", "ceres", "nlopt-slsqp",
                 "nlopt-lsq", "ipopt", "kinsol", "eigen-hybrid")
MARKERS = ("o", "s", "^", "D", "v", "P", "X", "<", ">", "h", "*", "p")

# Paper conventions.
HERDER_COLOUR = "tab:blue"
EVADER_COLOUR = "black"
START_STYLE = dict(marker="s", color="tab:green", markersize=6, linestyle="none")
END_STYLE = dict(marker="p", color="magenta", markersize=8, linestyle="none")
GOAL_STYLE = dict(marker="o", markerfacecolor="none", markeredgecolor="red",
                  markeredgewidth=1.6, markersize=9, linestyle="none")
MODEL_COLOURS = {"inverse": "tab:purple", "exponential": "tab:red"}


class InputError(Exception):
    """A missing or malformed input file."""

    def __init__(self, path, what):
        super().__init__(f"{path}: {what}")
        self.path = path
        self.what = what


class ErrorGroup(Exception):
    """Several input errors found while preparing one figure."""

    def __init__(self, errors):
        super().__init__("; ".join(str(e) for e in errors))
        self.errors = errors


# --------------------------------------------------------------------------
# Reading
# --------------------------------------------------------------------------

def read_csv(path, required):
    """Return (header, rows) of a CSV file that has the `required` columns."""
    if not os.path.isfile(path):
        raise InputError(path, "expected a CSV file, found none")
    try:
        with open(path, newline="", encoding="utf-8") as f:
            lines = [row for row in csv.reader(f) if any(c.strip() for c in row)]
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        raise InputError(path, f"expected a readable UTF-8 CSV file ({e})")
    if not lines:
        raise InputError(path, "expected a header row, the file is empty")
    header = [c.strip() for c in lines[0]]
    missing = [c for c in required if c not in header]
    if missing:
        raise InputError(path, "expected column(s) " + ", ".join(missing)
                         + " in the header row")
    rows = lines[1:]
    for k, row in enumerate(rows):
        if len(row) != len(header):
            raise InputError(path, f"line {k + 2}: expected {len(header)} "
                             f"fields as in the header, found {len(row)}")
    return header, rows


def to_float(path, line, column, text, allow_empty=False):
    """Parse one field as a float (None for an empty/nan field if allowed)."""
    text = text.strip()
    if allow_empty and text.lower() in ("", "nan"):
        return None
    try:
        return float(text)
    except ValueError:
        raise InputError(path, f"line {line}, column '{column}': expected a "
                         f"number, found '{text}'")


def read_trajectory(path):
    """Read a trajectory CSV into arrays t (k), p (k, m, 2), h (k, n, 2), r (k, m, 2)."""
    if not os.path.isfile(path):
        raise InputError(path, "expected a trajectory CSV file, found none")
    header, _ = read_csv(path, ["t", "p1_x", "p1_y", "h1_x", "h1_y"])
    m = 0
    while f"p{m + 1}_x" in header:
        m += 1
    n = 0
    while f"h{n + 1}_x" in header:
        n += 1
    p_cols = [f"p{j}_{a}" for j in range(1, m + 1) for a in "xy"]
    h_cols = [f"h{i}_{a}" for i in range(1, n + 1) for a in "xy"]
    r_cols = [f"r{j}_{a}" for j in range(1, m + 1) for a in "xy"]
    columns = ["t"] + p_cols + h_cols + r_cols
    header, rows = read_csv(path, columns)
    if len(rows) < 2:
        raise InputError(path, f"expected at least 2 data rows, found {len(rows)}")
    index = [header.index(c) for c in columns]
    data = np.empty((len(rows), len(columns)))
    for k, row in enumerate(rows):
        for c, (name, i) in enumerate(zip(columns, index)):
            value = to_float(path, k + 2, name, row[i])
            if not math.isfinite(value):
                raise InputError(path, f"line {k + 2}, column '{name}': "
                                 f"expected a finite number, found '{row[i].strip()}'")
            data[k, c] = value
    t = data[:, 0]
    if np.any(np.diff(t) <= 0):
        k = int(np.argmax(np.diff(t) <= 0))
        raise InputError(path, f"line {k + 3}: expected t to increase strictly")
    p = data[:, 1:1 + 2 * m].reshape(-1, m, 2)
    h = data[:, 1 + 2 * m:1 + 2 * m + 2 * n].reshape(-1, n, 2)
    r = data[:, 1 + 2 * m + 2 * n:].reshape(-1, m, 2)
    return dict(path=path, t=t, p=p, h=h, r=r, m=m, n=n)


def read_scaling(path):
    """Read scaling.csv into a list of dicts (solver, m, n, tau, success)."""
    columns = ["solver", "m", "n", "tau_median_s", "success_rate"]
    header, rows = read_csv(path, columns)
    if not rows:
        raise InputError(path, "expected at least one data row, found none")
    col = {c: header.index(c) for c in columns}
    points = []
    for k, row in enumerate(rows):
        line = k + 2
        solver = row[col["solver"]].strip()
        if not solver:
            raise InputError(path, f"line {line}, column 'solver': expected a name")
        m = to_float(path, line, "m", row[col["m"]])
        n = to_float(path, line, "n", row[col["n"]])
        if not (m >= 1 and m == int(m) and n == int(n)):
            raise InputError(path, f"line {line}: expected whole m >= 1 and n")
        if n != m and n != 2 * m:
            raise InputError(path, f"line {line}: expected n = m or n = 2m, "
                             f"found m = {int(m)}, n = {int(n)}")
        tau = to_float(path, line, "tau_median_s", row[col["tau_median_s"]],
                       allow_empty=True)
        if tau is not None and not (math.isfinite(tau) and tau > 0):
            raise InputError(path, f"line {line}, column 'tau_median_s': "
                             "expected seconds > 0, empty or nan")
        success = to_float(path, line, "success_rate", row[col["success_rate"]])
        if not 0 <= success <= 1:
            raise InputError(path, f"line {line}, column 'success_rate': "
                             "expected a number in [0, 1]")
        points.append(dict(solver=solver, m=int(m), n=int(n), tau=tau,
                           success=success))
    return points


def read_profile(path):
    """Read profile.csv into {solver: (factors, fractions)} in file order."""
    columns = ["solver", "factor", "fraction"]
    header, rows = read_csv(path, columns)
    if not rows:
        raise InputError(path, "expected at least one data row, found none")
    col = {c: header.index(c) for c in columns}
    curves = {}
    for k, row in enumerate(rows):
        line = k + 2
        solver = row[col["solver"]].strip()
        if not solver:
            raise InputError(path, f"line {line}, column 'solver': expected a name")
        factor = to_float(path, line, "factor", row[col["factor"]])
        fraction = to_float(path, line, "fraction", row[col["fraction"]])
        if math.isnan(factor) or factor < 1:
            raise InputError(path, f"line {line}, column 'factor': "
                             "expected a ratio >= 1 or inf")
        if not 0 <= fraction <= 1:
            raise InputError(path, f"line {line}, column 'fraction': "
                             "expected a number in [0, 1]")
        factors, fractions = curves.setdefault(solver, ([], []))
        if factors and (factor < factors[-1] or math.isinf(factors[-1])):
            raise InputError(path, f"line {line}: expected the factors of "
                             f"'{solver}' ascending, with inf only last")
        factors.append(factor)
        fractions.append(fraction)
    return curves


class DataDir:
    """Reads each input file once and remembers the result or the error."""

    def __init__(self, root):
        self.root = root
        self.cache = {}

    def _get(self, name, reader):
        if name not in self.cache:
            path = os.path.join(self.root, name)
            try:
                self.cache[name] = reader(path)
            except InputError as e:
                self.cache[name] = e
        value = self.cache[name]
        if isinstance(value, InputError):
            raise value
        return value

    def trajectory(self, scenario, design):
        return self._get(f"trajectory-{scenario}-{design}.csv", read_trajectory)

    def header_only(self, name):
        """True when `name` is missing or has its header line only: the run
        (a filtered one) had no benchmarks of that family. Such a figure is
        left out; a file with malformed rows is still an error."""
        path = os.path.join(self.root, name)
        if not os.path.exists(path):
            return True
        with open(path, encoding="utf-8") as f:
            return sum(1 for line in f if line.strip()) <= 1

    def scaling(self):
        """The scaling points, or None when the run had no scaling/ entries."""
        if self.header_only("scaling.csv"):
            return None
        return self._get("scaling.csv", read_scaling)

    def profile(self):
        """The Table II profile, or None when the run had no Table II entries."""
        if self.header_only("profile.csv"):
            return None
        return self._get("profile.csv", read_profile)

    def testset_profile(self):
        """The test-set profile, or None when the run had no testset/ entries."""
        if self.header_only("testset-profile.csv"):
            return None
        return self._get("testset-profile.csv", read_profile)


# --------------------------------------------------------------------------
# Helpers
# --------------------------------------------------------------------------

def solver_styles(names):
    """Colour and marker per solver: the known ones fixed, the others after."""
    order = list(KNOWN_SOLVERS) + sorted(set(names) - set(KNOWN_SOLVERS))
    cmap = plt.get_cmap("tab10" if len(order) <= 10 else "tab20")
    return {s: dict(color=cmap(k % cmap.N), marker=MARKERS[k % len(MARKERS)])
            for k, s in enumerate(order)}


def component_colours(count):
    """Distinct colours for `count` curves."""
    if count <= 10:
        return [plt.get_cmap("tab10")(k) for k in range(count)]
    if count <= 20:
        return [plt.get_cmap("tab20")(k) for k in range(count)]
    return [plt.get_cmap("turbo")(k / (count - 1)) for k in range(count)]


def padded_limits(values, pad=0.08):
    """(low, high) of the values with a margin."""
    low, high = float(np.min(values)), float(np.max(values))
    span = max(high - low, 1e-3)
    return low - pad * span, high + pad * span


def save(fig, out_dir, name):
    """Write the figure atomically (temporary file, then rename); return its path."""
    path = os.path.join(out_dir, name)
    tmp = os.path.join(out_dir, f".{name}.tmp")
    try:
        fig.savefig(tmp, dpi=DPI, bbox_inches="tight", pad_inches=0.08,
                    format="png")
        os.replace(tmp, path)
    finally:
        plt.close(fig)
        if os.path.exists(tmp):
            os.remove(tmp)
    return path


def herd_size(runs):
    """'m evaders by n herders' when all runs agree, else a neutral phrase."""
    sizes = {(r["m"], r["n"]) for r in runs}
    if len(sizes) != 1:
        return "several herd sizes"
    m, n = sizes.pop()
    return f"{m} evader{'s' if m > 1 else ''} by {n} herder{'s' if n > 1 else ''}"


def legend_axes(ax, handles, ncol, title=None):
    """Use an empty axes as a legend box (figure legends are not laid out in 3.6)."""
    ax.axis("off")
    ax.legend(handles=handles, loc="center", ncol=ncol, fontsize=9, frameon=False,
              title=title, title_fontsize=9)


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


def parse_args(argv):
    parser = argparse.ArgumentParser(
        description="Draw the herdbench report figures from DATA_DIR's CSV files.")
    parser.add_argument("--data", required=True, metavar="DATA_DIR",
                        help="folder with the trajectory-*.csv, scaling.csv and "
                             "profile.csv files")
    parser.add_argument("--out", required=True, metavar="OUT_DIR",
                        help="folder the PNG files are written to (created)")
    parser.add_argument("--fig4-models", default="inverse,inverse,exponential",
                        help="evader models of the time-varying scenario, comma "
                             "separated, for colours (default: %(default)s)")
    parser.add_argument("--success-radius", type=float, default=0.05,
                        help="success radius (m) drawn in Fig. 4 (default: %(default)s)")
    args = parser.parse_args(argv)
    args.fig4_models = [s.strip().lower() for s in args.fig4_models.split(",")
                        if s.strip()]
    bad = [s for s in args.fig4_models if s not in MODEL_COLOURS]
    if bad:
        parser.error("--fig4-models: expected inverse or exponential, found "
                     + ", ".join(bad))
    if not (math.isfinite(args.success_radius) and args.success_radius > 0):
        parser.error("--success-radius: expected a number > 0")
    return args


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    if not os.path.isdir(args.data):
        print(f"plot_figures: error: {args.data}: expected a data folder",
              file=sys.stderr)
        return 2
    try:
        os.makedirs(args.out, exist_ok=True)
    except OSError as e:
        print(f"plot_figures: error: {args.out}: expected a writable folder ({e})",
              file=sys.stderr)
        return 2

    data = DataDir(args.data)
    figures = [
        lambda: figure2_trajectories(data, args.out),
        lambda: figure3_action_difference(data, args.out),
        lambda: figure4_time_varying(data, args.out, args.fig4_models,
                                     args.success_radius),
        lambda: figure_scaling(data, args.out),
        lambda: figure_profile(data, args.out),
        lambda: figure5_robotarium(data, args.out),
        lambda: figure6_robotarium(data, args.out),
        lambda: figure_testset_profile(data, args.out),
    ]
    reported = set()
    failed = False
    for draw in figures:
        try:
            path = draw()
        except (InputError, ErrorGroup) as e:
            failed = True
            for err in getattr(e, "errors", [e]):
                if str(err) not in reported:
                    reported.add(str(err))
                    print(f"plot_figures: error: {err}", file=sys.stderr)
            continue
        if path is not None:
            print(path, flush=True)
    return 2 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
