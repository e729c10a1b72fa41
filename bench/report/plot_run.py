#!/usr/bin/python3
"""Draw one run folder of `herdbench simulate` as one figure.

Usage:
    /usr/bin/python3 bench/report/plot_run.py --run RUN_DIR --out FILE
        --format png|pdf|svg

`herdbench plot` runs this (docs/plotting.md): it checks the flags and the
folder, passes a temporary FILE in the target folder and renames it when
this script succeeds. Needs matplotlib (Agg backend) and numpy only.

Inputs: RUN_DIR/summary.json and RUN_DIR/trajectory.csv (docs/contracts.md);
columns are found by their header names. The summary's `scene` gives the
success radius, the residual tolerance, the evader models, the robot radius
and the arena; a folder written before `scene` existed is drawn without them
(a Robotarium run then in the Robotarium's arena).

Output: FILE, in the format given (written as is; FILE's name is not read).
The figure: the plane (paths, start and end markers, desired positions or
the references' path; robot runs in their arena with robot discs and heading
ticks at the end and, faded, at earlier times), each evader's distance to
its reference against time with the success radius, and per sample the
solver's iterations (implicit design) and the residual, the samples that
did not converge marked by status. Axes in m, s and m/s.

A missing or malformed input prints `plot_run: error: <file>: <what was
expected>` on stderr and exits with status 2; bad arguments exit 2 too.
"""

import argparse
import os
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import matplotlib  # noqa: E402

matplotlib.use("Agg")

from plotting.common import FILE_FORMATS, InputError  # noqa: E402
from plotting.run_figure import figure_run  # noqa: E402
from plotting.run_folder import read_run_folder  # noqa: E402


def main(argv=None):
    parser = argparse.ArgumentParser(
        description="Draw a run folder of herdbench simulate as one figure.")
    parser.add_argument("--run", required=True, metavar="RUN_DIR",
                        help="folder with summary.json and trajectory.csv")
    parser.add_argument("--out", required=True, metavar="FILE",
                        help="file to write")
    parser.add_argument("--format", required=True, choices=FILE_FORMATS,
                        help="file format")
    args = parser.parse_args(sys.argv[1:] if argv is None else argv)
    try:
        run = read_run_folder(args.run)
    except InputError as e:
        print(f"plot_run: error: {e}", file=sys.stderr)
        return 2
    figure_run(run, args.out, args.format)
    return 0


if __name__ == "__main__":
    sys.exit(main())
