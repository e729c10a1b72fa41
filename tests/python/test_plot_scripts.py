"""Unit tests of the run plot's and the animation's Python helpers
(bench/report/plotting/): frames chosen by time, the streamed GIF (read back
with Pillow), the palette mapping, and reading a run folder with and
without summary.json's `scene`."""
import json
import os
import sys

import numpy as np
import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "bench", "report"))
sys.dont_write_bytecode = True

import matplotlib  # noqa: E402

matplotlib.use("Agg")

from PIL import Image, ImageSequence  # noqa: E402

from plotting.common import InputError  # noqa: E402
from plotting.frame_writers import GifWriter, PaletteMapper, gif_delays  # noqa: E402
from plotting.run_animation import frame_samples  # noqa: E402
from plotting.run_folder import read_run_folder  # noqa: E402


def test_frames_are_taken_by_time_not_by_row():
    # 0.033 s samples for 2 s: frames every 0.25 s show the last sample at or
    # before each frame time, then the final state (t = 2.013 s).
    t = 0.033 * np.arange(62)
    samples = frame_samples(t, fps=4, speed=1)
    assert len(samples) == 10
    for f, s in enumerate(samples[:-1]):
        assert t[s] <= 0.25 * f < t[s + 1]
    assert list(samples[:3]) == [0, 7, 15]
    assert samples[-1] == 61
    # Twice the speed: half the frames; a sample landing on a frame time up
    # to rounding is that frame's.
    t = 0.01 * np.arange(401)
    assert len(frame_samples(t, fps=5, speed=2)) == 11
    assert list(frame_samples(t, fps=5, speed=2)) == list(range(0, 401, 40))


def test_gif_delays_keep_the_clock():
    delays = gif_delays(30, fps=30)
    assert delays.sum() == 100  # 30 frames at 30 per second: one second
    assert set(delays) <= {3, 4}


def test_palette_mapper_takes_the_nearest_colour():
    mapper = PaletteMapper([255, 255, 255, 0, 0, 0, 252, 252, 252, 10, 20, 200])
    pixels = np.array([[[255, 255, 255], [253, 253, 253], [1, 1, 1],
                        [12, 18, 190]]], dtype=np.uint8)
    assert mapper.indices(pixels).tolist() == [[0, 2, 1, 3]]


def test_streamed_gif_reads_back_frame_by_frame(tmp_path):
    colours = [255, 255, 255, 0, 0, 0, 200, 30, 30] + [0] * (3 * 253)
    frames = []
    for k in range(4):
        frame = np.full((20, 30, 4), 255, dtype=np.uint8)
        frame[5:9, 3 + 5 * k:7 + 5 * k, :3] = (200, 30, 30)
        frames.append(frame)
    frames.append(frames[-1].copy())  # equal to the one before
    path = tmp_path / "film.gif"
    writer = GifWriter(str(path), fps=10, colours=colours, total=len(frames))
    for frame in frames:
        writer.add(frame)
    writer.close()
    with Image.open(path) as gif:
        assert gif.info["loop"] == 0
        decoded = [np.asarray(f.convert("RGB")) for f in ImageSequence.Iterator(gif)]
        durations = []
        for f in ImageSequence.Iterator(gif):
            durations.append(f.info["duration"])
    assert len(decoded) == 4  # the repeated frame lengthens the last one
    for k in range(4):
        assert np.array_equal(decoded[k], frames[k][..., :3])
    assert durations == [100, 100, 100, 200]


def write_run(folder, summary, rows):
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "summary.json"), "w") as f:
        json.dump(summary, f)
    header = "t,p1_x,p1_y,h1_x,h1_y,r1_x,r1_y,iterations,residual,solve_time_s," \
             "status,root_jump\n"
    with open(os.path.join(folder, "trajectory.csv"), "w") as f:
        f.write(header + "".join(rows))


ROWS = ["0,0,0,1,1,2,2,3,0.5,1e-6,max_iterations,nan\n",
        "0.1,0.5,0.5,1,1,2,2,1,1e-4,1e-6,converged,nan\n",
        "0.2,1,1,1,1,2,2,0,nan,0,end,nan\n"]


def test_run_folder_with_scene(tmp_path):
    scene = {"success_radius_m": 0.05, "residual_tolerance": 0.001,
             "reference": "static", "evader_models": ["exponential"],
             "robot_radius_m": None, "arena": None}
    write_run(str(tmp_path), {"m": 1, "n": 1, "controller": "implicit",
                              "scene": scene}, ROWS)
    run = read_run_folder(str(tmp_path))
    assert run["samples"] == 2  # the final row is not a sample
    assert run["scene"]["models"] == ["exponential"]
    assert run["scene"]["success_radius"] == 0.05
    assert not run["scene"]["robots"] and not run["scene"]["time_varying"]
    assert list(run["status"][:2]) == ["max_iterations", "converged"]


def test_run_folder_without_scene_falls_back(tmp_path):
    # A folder written before `scene`: a robot run drawn in the Robotarium's
    # arena with its robots; no success radius, no models.
    write_run(str(tmp_path), {"m": 1, "n": 1, "controller": "explicit",
                              "robot_model": "unicycle", "arena": True}, ROWS)
    scene = read_run_folder(str(tmp_path))["scene"]
    assert scene["arena"]["x_m"] == [-1.6, 1.6]
    assert scene["robot_radius"] == pytest.approx(0.055)
    assert scene["success_radius"] is None and scene["models"] is None


def test_run_folder_errors_name_the_file(tmp_path):
    write_run(str(tmp_path), {"m": 0, "n": 1, "controller": "implicit"}, ROWS)
    with pytest.raises(InputError, match="summary.json: key 'm'"):
        read_run_folder(str(tmp_path))
    write_run(str(tmp_path), {"m": 1, "n": 1, "controller": "implicit"},
              [ROWS[0], ROWS[0]])
    with pytest.raises(InputError, match="trajectory.csv: line 3: expected t"):
        read_run_folder(str(tmp_path))
