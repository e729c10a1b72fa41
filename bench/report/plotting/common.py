"""Shared look and helpers of the report figures: sizes, colours, markers, the
errors the figures raise, saving a figure atomically."""

import os

import matplotlib.pyplot as plt
import numpy as np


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


# The file formats a figure is written in, by file extension; FORMATS is the
# list `save` writes (plot_figures.py sets it from --formats).
FILE_FORMATS = ("png", "pdf", "svg")
FORMATS = ["png"]
# Vector files carry no creation date, so the same data gives the same file.
_NO_DATE = {"png": None, "pdf": {"CreationDate": None}, "svg": {"Date": None}}


def save_file(fig, path, fmt):
    """Write the figure to `path` in format `fmt` (one of FILE_FORMATS), with
    the report's resolution and margins. The caller handles the atomic
    rename and closes the figure."""
    fig.savefig(path, dpi=DPI, bbox_inches="tight", pad_inches=0.08,
                format=fmt, metadata=_NO_DATE[fmt])


def save(fig, out_dir, name):
    """Write the figure atomically (temporary file, then rename) once per
    format of FORMATS, as `name` with that extension; return the paths."""
    stem = os.path.splitext(name)[0]
    paths = []
    try:
        for fmt in FORMATS:
            path = os.path.join(out_dir, f"{stem}.{fmt}")
            tmp = os.path.join(out_dir, f".{stem}.{fmt}.tmp")
            try:
                save_file(fig, tmp, fmt)
                os.replace(tmp, path)
            finally:
                if os.path.exists(tmp):
                    os.remove(tmp)
            paths.append(path)
    finally:
        plt.close(fig)
    return paths


def legend_axes(ax, handles, ncol, title=None):
    """Use an empty axes as a legend box (figure legends are not laid out in 3.6)."""
    ax.axis("off")
    ax.legend(handles=handles, loc="center", ncol=ncol, fontsize=9, frameon=False,
              title=title, title_fontsize=9)
