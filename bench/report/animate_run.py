#!/usr/bin/python3
"""Animate one run folder of `herdbench simulate`.

Usage:
    /usr/bin/python3 bench/report/animate_run.py --run RUN_DIR --out FILE
        --format gif|mp4 [--fps N] [--speed X] [--ffmpeg PROGRAM]

`herdbench animate` runs this (docs/plotting.md): it checks the flags and the
folder, finds ffmpeg for an MP4, passes a temporary FILE in the target folder
and renames it when this script succeeds. Needs matplotlib (Agg backend),
numpy and Pillow; an MP4 needs ffmpeg with libx264 (Debian's ffmpeg).

Inputs: RUN_DIR/summary.json and RUN_DIR/trajectory.csv, as for plot_run.py.

Output: FILE in the format given. Frame f shows the run at simulated time
t0 + f * X / N (the last sample at or before it; a last frame the final
state): the plane as `herdbench plot` draws it (robot runs in their arena,
robots as discs with headings), trails up to that time, and the evaders'
distances to their references with a cursor at that time. The film plays N
frames per second, X simulated seconds per second. A GIF loops; its delays
are hundredths of a second, so N is at most 50.

Progress goes to stderr: `animate: frame k/N (p %)`, one line rewritten in
place on a terminal, a few plain lines otherwise. A missing or malformed
input prints `animate_run: error: <file>: <what was expected>` and exits 2;
an encoder failure exits 1.
"""

import argparse
import math
import os
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import matplotlib  # noqa: E402

matplotlib.use("Agg")

from plotting.common import InputError  # noqa: E402
from plotting.run_animation import animate_run  # noqa: E402
from plotting.run_folder import read_run_folder  # noqa: E402

MAX_GIF_FPS = 50


def main(argv=None):
    parser = argparse.ArgumentParser(
        description="Animate a run folder of herdbench simulate.")
    parser.add_argument("--run", required=True, metavar="RUN_DIR",
                        help="folder with summary.json and trajectory.csv")
    parser.add_argument("--out", required=True, metavar="FILE", help="file to write")
    parser.add_argument("--format", required=True, choices=("gif", "mp4"))
    parser.add_argument("--fps", type=int, default=20,
                        help="frames per second (default: %(default)s)")
    parser.add_argument("--speed", type=float, default=1.0,
                        help="simulated seconds per second (default: %(default)s)")
    parser.add_argument("--ffmpeg", default="ffmpeg",
                        help="the ffmpeg program, for mp4 (default: %(default)s)")
    args = parser.parse_args(sys.argv[1:] if argv is None else argv)
    limit = MAX_GIF_FPS if args.format == "gif" else 1000
    if not 1 <= args.fps <= limit:
        parser.error(f"--fps: expected a whole number in [1, {limit}]")
    if not (math.isfinite(args.speed) and args.speed > 0):
        parser.error("--speed: expected a number > 0")
    try:
        run = read_run_folder(args.run)
    except InputError as e:
        print(f"animate_run: error: {e}", file=sys.stderr)
        return 2
    try:
        animate_run(run, args.out, args.format, args.fps, args.speed, args.ffmpeg)
    except (OSError, RuntimeError) as e:
        print(f"animate_run: error: {args.out}: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
