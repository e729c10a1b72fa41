"""The animation of one run folder (`herdbench animate`): frames at fixed
steps of simulated time, each the plane of the run figure at that time
(drawn by plotting.run_figure, the same code as `herdbench plot`) beside the
evaders' distances to their references with a moving time cursor."""

import math
import sys
import time

import matplotlib.pyplot as plt
import numpy as np
from PIL import Image

from plotting.frame_writers import GifWriter, Mp4Writer
from plotting.run_figure import (
    draw_errors, draw_plane, is_wide, plane_handles, plane_limits)
from plotting.run_folder import run_title
from plotting.common import legend_axes

FRAME_DPI = 100
# Trails are drawn from at most about this many samples (every k-th, plus
# each frame's own), so a frame of a long run draws as fast as a short one's.
TRAIL_SAMPLES = 3000


def frame_samples(t, fps, speed):
    """The sample each frame shows: frame f is the state at simulated time
    t[0] + f * speed / fps (the last sample at or before it); a last frame
    shows the final state when the steps do not end on it. Frames are chosen
    by time, so runs of any sample time play at `speed` simulated seconds
    per second."""
    step = speed / fps
    count = int(math.floor((t[-1] - t[0]) / step * (1 + 1e-12))) + 1
    times = t[0] + step * np.arange(count)
    # A tolerance of a millionth of a step: a frame time that lands on a
    # sample up to rounding shows that sample.
    samples = np.searchsorted(t, times + 1e-6 * step, side="right") - 1
    if samples[-1] != len(t) - 1:
        samples = np.append(samples, len(t) - 1)
    return np.maximum(samples, 0)


def thinned(run, frames):
    """The run restricted to every k-th sample plus the frames' samples
    (TRAIL_SAMPLES in all, about), and each frame's index in it."""
    stride = max(1, len(run["t"]) // TRAIL_SAMPLES)
    keep = np.union1d(np.arange(0, len(run["t"]), stride), frames)
    view = dict(run)
    for key in ("t", "p", "h", "r", "iterations", "residual", "status"):
        view[key] = run[key][keep]
    if run["th"] is not None:
        view["th"] = run["th"][keep]
    return view, np.searchsorted(keep, frames)


class Progress:
    """'animate: frame k/N (p %)' on stderr: one line rewritten in place on a
    terminal (at most ten times a second), otherwise a plain line at the
    start and at each quarter."""

    def __init__(self, total, stream=sys.stderr):
        self.total, self.stream = total, stream
        self.tty = hasattr(stream, "isatty") and stream.isatty()
        self.last = 0.0
        self.quarter = -1

    def update(self, done):
        percent = 100 * done // self.total
        text = f"animate: frame {done}/{self.total} ({percent} %)"
        if self.tty:
            now = time.monotonic()
            if done == self.total or now - self.last >= 0.1:
                self.last = now
                self.stream.write("\r" + text + ("\n" if done == self.total else ""))
                self.stream.flush()
        elif done == 1 or 4 * done // self.total > self.quarter:
            self.quarter = 4 * done // self.total
            print(text, file=self.stream, flush=True)


class RunAnimation:
    """The figure of the frames: the plane (redrawn per frame) and, beside or
    below it, the distances to the references with a cursor at the frame's
    time."""

    def __init__(self, run):
        self.run = run
        self.limits = plane_limits(run)
        wide = is_wide(run)
        # Even pixel sizes: H.264's yuv420p needs them.
        width_in, height_in = (9.6, 7.2) if wide else (11.2, 5.4)
        self.fig = plt.figure(figsize=(width_in, height_in), dpi=FRAME_DPI)
        self.fig.set_layout_engine("constrained", w_pad=0.1, h_pad=0.06)
        if wide:
            grid = self.fig.add_gridspec(3, 1, height_ratios=[2.2, 1, 0.32])
            self.plane = self.fig.add_subplot(grid[0, 0])
            errors = self.fig.add_subplot(grid[1, 0])
            legend = grid[2, 0]
        else:
            grid = self.fig.add_gridspec(2, 2, width_ratios=[1.3, 1],
                                         height_ratios=[1, 0.22])
            self.plane = self.fig.add_subplot(grid[0, 0])
            errors = self.fig.add_subplot(grid[0, 1])
            legend = grid[1, :]
        draw_errors(errors, run)
        errors.set_xlabel("time (s)")
        errors.set_title("each evader's distance to its reference", fontsize=9)
        errors.legend(fontsize=7, loc="best")
        self.cursor = errors.axvline(run["t"][0], color="black", lw=1.0)
        legend_axes(self.fig.add_subplot(legend),
                    plane_handles(run, ghosts=False, now=True), ncol=4)
        self.fig.suptitle(run_title(run), fontsize=11)
        self.background = None

    def frame(self, view, k):
        """The RGBA pixels (h, w, 4) of the frame showing sample k of `view`.
        The first call lays the figure out and keeps everything but the
        plane and the cursor as a background; later frames draw only those
        two over it."""
        self.plane.clear()
        draw_plane(self.plane, view, k, self.limits)
        t = view["t"][k]
        self.plane.set_title(f"t = {t:.2f} s", fontsize=10)
        self.cursor.set_xdata([t, t])
        canvas = self.fig.canvas
        if self.background is None:
            canvas.draw()
            # Freeze the layout, so the axes do not shift from frame to
            # frame as the title changes, then keep the static parts.
            self.fig.set_layout_engine("none")
            self.plane.set_visible(False)
            self.cursor.set_visible(False)
            canvas.draw()
            self.background = canvas.copy_from_bbox(self.fig.bbox)
            self.plane.set_visible(True)
            self.cursor.set_visible(True)
        canvas.restore_region(self.background)
        self.fig.draw_artist(self.plane)
        self.fig.draw_artist(self.cursor)
        return np.asarray(canvas.buffer_rgba()).copy()

    def size(self):
        return self.fig.canvas.get_width_height()

    def close(self):
        plt.close(self.fig)


def frame_palette(frame):
    """A palette (256 RGB triples, flattened) for `frame` (the last one,
    which holds every trail): exact white and black, then 254 colours of the
    frame."""
    quantised = Image.fromarray(np.ascontiguousarray(frame[..., :3])).quantize(
        colors=254)
    colours = quantised.getpalette()[:3 * 254]
    return [255, 255, 255, 0, 0, 0] + colours + [0] * (3 * 254 - len(colours))


def animate_run(run, path, fmt, fps, speed, ffmpeg=None, progress=None):
    """Write the run's animation to `path` as `fmt` ("gif" or "mp4"); returns
    the number of frames."""
    frames = frame_samples(run["t"], fps, speed)
    view, ks = thinned(run, frames)
    scene = RunAnimation(run)
    progress = progress or Progress(len(ks))
    writer = None
    try:
        if fmt == "gif":
            writer = GifWriter(path, fps, frame_palette(scene.frame(view, ks[-1])),
                               len(ks))
        else:
            writer = Mp4Writer(path, fps, scene.size(), ffmpeg)
        for done, k in enumerate(ks, start=1):
            writer.add(scene.frame(view, k))
            progress.update(done)
        writer.close()
        writer = None
    finally:
        if writer is not None:
            writer.abort()
        scene.close()
    return len(ks)
