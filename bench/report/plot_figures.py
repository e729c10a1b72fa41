#!/usr/bin/python3
"""Draw the report's figures from the CSV files the report step writes.

Usage:
    /usr/bin/python3 bench/report/plot_figures.py --data DATA_DIR --out OUT_DIR
        [--fig4-models inverse,inverse,exponential] [--success-radius 0.05]
        [--formats png,pdf,svg]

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
      absent. Optional columns tau_low_s, tau_high_s (seconds > 0, the
      smallest and largest repetition median, around tau_median_s) and
      repetitions (whole >= 1) give the spread over the repetitions.
  profile.csv
      solver, factor, fraction: the Dolan-More step points of each solver, with
      factor >= 1 ascending within a solver (factor "inf" allowed as the last
      point: the curve holds its last level up to the plot's right edge) and
      0 <= fraction <= 1.

Outputs, written into OUT_DIR (created if needed), each figure once per format
of --formats (default png; pdf and svg are vector files without a creation
date), a PNG at most about 1600 px wide, each saved to a temporary name and
then renamed (the .png names are listed; the others differ in extension only):

  fig2-trajectories.png      table1-* trajectories, both designs (paper Fig. 2)
  fig3-action-difference.png explicit minus implicit herder positions (Fig. 3);
                             the explicit run is interpolated onto the implicit
                             run's times when the grids differ
  fig4-time-varying.png      fig4-time-varying, both designs (paper Fig. 4)
  scaling.png                solve time against the number of equations 2m,
                             per solver, with the spread over repetitions
                             (error bars and a panel in %) when given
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
import math
import os
import sys
import time

# The figure modules sit next to this script; their compiled copies are not
# written into the source tree.
sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import matplotlib  # noqa: E402

matplotlib.use("Agg")

from plotting import common  # noqa: E402
from plotting.common import (  # noqa: E402
    ErrorGroup, FILE_FORMATS, InputError, MODEL_COLOURS)
from plotting.data import DataDir  # noqa: E402
from plotting.trajectories import (  # noqa: E402
    figure2_trajectories,
    figure3_action_difference,
    figure4_time_varying)
from plotting.profiles import (  # noqa: E402
    figure_profile,
    figure_scaling,
    figure_testset_profile)
from plotting.montecarlo import (  # noqa: E402
    figure_montecarlo_sweep,
    figure_root_tracking)
from plotting.robotarium import figure5_robotarium, figure6_robotarium  # noqa: E402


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
    parser.add_argument("--progress", action="store_true",
                        help="one line per figure on stderr with the elapsed "
                             "time and the time still expected")
    parser.add_argument("--formats", default="png",
                        help="file formats of every figure, comma separated, of "
                             + ", ".join(FILE_FORMATS) + " (default: %(default)s)")
    args = parser.parse_args(argv)
    args.formats = list(dict.fromkeys(
        s.strip().lower() for s in args.formats.split(",") if s.strip()))
    bad = [s for s in args.formats if s not in FILE_FORMATS]
    if bad or not args.formats:
        parser.error("--formats: expected a comma-separated list of "
                     + ", ".join(FILE_FORMATS) + ", found "
                     + (", ".join(bad) or "nothing"))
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

    common.FORMATS[:] = args.formats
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
        lambda: figure_montecarlo_sweep(data, args.out),
        lambda: figure_root_tracking(data, args.out),
    ]
    reported = set()
    failed = False
    start = time.monotonic()
    for index, draw in enumerate(figures):
        if args.progress and index > 0:
            print(progress_stamp(index, len(figures), time.monotonic() - start)
                  + " figures", file=sys.stderr, flush=True)
        try:
            path = draw()
        except (InputError, ErrorGroup) as e:
            failed = True
            for err in getattr(e, "errors", [e]):
                if str(err) not in reported:
                    reported.add(str(err))
                    print(f"plot_figures: error: {err}", file=sys.stderr)
            continue
        for written in path or []:
            print(written, flush=True)
    if args.progress:
        print(progress_stamp(len(figures), len(figures),
                             time.monotonic() - start) + " figures",
              file=sys.stderr, flush=True)
    return 2 if failed else 0


def progress_stamp(done, total, elapsed):
    """The command line's progress stamp (apps/progress_line.h): position,
    elapsed seconds and the remaining time extrapolated by count."""
    remaining = "--"
    if done > 0 and elapsed >= 1:
        left = round(elapsed * (total - done) / done)
        remaining = (f"{left}s" if left < 60 else
                     f"{left // 60}m{left % 60:02d}s" if left < 3600 else
                     f"{left // 3600}h{left % 3600 // 60:02d}m")
    return f"[{done:4d}/{total} {elapsed:6.0f}s, ETA {remaining}]"


if __name__ == "__main__":
    sys.exit(main())
