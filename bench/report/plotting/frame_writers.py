"""Writing animation frames as they are drawn, one at a time, so memory does
not grow with the number of frames: a GIF through Pillow, an MP4 through
ffmpeg. Both take RGB(A) frames of one fixed size as numpy arrays."""

import io
import subprocess

import numpy as np
from PIL import Image


def gif_delays(count, fps):
    """Each frame's delay in hundredths of a second (a GIF's unit), rounded
    so that the frames' total stays on the fps clock."""
    ends = np.round(100.0 * np.arange(1, count + 1) / fps).astype(int)
    return np.diff(np.concatenate([[0], ends]))


def gif_image_block(image):
    """(global colour table, image block) of a one-frame GIF of `image` (a
    "P" image): the block is the image descriptor with its LZW data, as
    Pillow encodes it. The palette is kept as it is (no optimisation), so
    every frame quantised to one palette image shares the table."""
    buffer = io.BytesIO()
    image.save(buffer, format="GIF", optimize=False)
    data = buffer.getvalue()
    if data[:3] != b"GIF" or data[-1:] != b";":
        raise RuntimeError("Pillow wrote an unexpected GIF layout")
    flags = data[10]
    pos = 13
    if flags & 0x80:
        pos += 3 * 2 ** ((flags & 0x07) + 1)
    table = (flags, data[13:pos])
    while data[pos] == 0x21:  # extensions before the image: skipped
        pos += 2
        while data[pos] != 0:
            pos += data[pos] + 1
        pos += 1
    if data[pos] != 0x2C:
        raise RuntimeError("Pillow wrote an unexpected GIF layout")
    return table, bytearray(data[pos:-1])


class PaletteMapper:
    """Maps RGB pixels to the index of the nearest colour of a fixed palette
    (squared RGB distance, ties to the lower index), without dithering. Each
    colour is looked up once and remembered, so frames of one animation,
    which share most colours, map fast."""

    def __init__(self, colours):
        self.colours = np.asarray(colours, dtype=np.int64).reshape(-1, 3)
        self.known = np.full(1 << 24, -1, dtype=np.int16)

    def indices(self, rgb):
        rgb = rgb.astype(np.int64)
        codes = (rgb[..., 0] << 16) | (rgb[..., 1] << 8) | rgb[..., 2]
        found = self.known[codes]
        missing = np.unique(codes[found < 0])
        if missing.size:
            wanted = np.stack([missing >> 16, (missing >> 8) & 255, missing & 255],
                              axis=1)
            distance = ((wanted[:, None, :] - self.colours[None, :, :]) ** 2).sum(2)
            self.known[missing] = np.argmin(distance, axis=1)
            found = self.known[codes]
        return found.astype(np.uint8)


class GifWriter:
    """An endlessly looping GIF written frame by frame. Frames are mapped to
    `colours` (a palette of at most 256 RGB triples, flattened) without
    dithering; each is stored as the rectangle that changed since the frame
    before (which stays on screen), and a frame equal to the one before
    lengthens its delay instead."""

    def __init__(self, path, fps, colours, total):
        self.file = open(path, "wb")
        self.colours = list(colours)
        self.mapper = PaletteMapper(self.colours)
        self.delays = gif_delays(total, fps)
        self.count = 0
        self.previous = None   # the last frame's palette indices
        self.pending = None    # [image block, delay] not yet written
        self.table = None

    def add(self, frame):
        indices = self.mapper.indices(frame[..., :3])
        image = Image.fromarray(indices, mode="P")
        image.putpalette(self.colours)
        delay = int(self.delays[min(self.count, len(self.delays) - 1)])
        self.count += 1
        if self.previous is not None:
            changed = np.nonzero(indices != self.previous)
            if changed[0].size == 0:
                self.pending[1] += delay
                return
            top, bottom = int(changed[0].min()), int(changed[0].max()) + 1
            left, right = int(changed[1].min()), int(changed[1].max()) + 1
        else:
            top, left = 0, 0
            bottom, right = indices.shape
        table, block = gif_image_block(image.crop((left, top, right, bottom)))
        block[1:5] = left.to_bytes(2, "little") + top.to_bytes(2, "little")
        if self.table is None:
            self.table = table
            self.write_header(image.size, table)
        elif table != self.table:
            raise RuntimeError("GIF frames came out with different palettes")
        self.flush()
        self.pending = [block, delay]
        self.previous = indices

    def write_header(self, size, table):
        flags, colours = table
        width, height = size
        self.file.write(b"GIF89a" + width.to_bytes(2, "little")
                        + height.to_bytes(2, "little") + bytes([flags, 0, 0])
                        + colours)
        # Loop forever (the NETSCAPE2.0 application extension, count 0).
        self.file.write(b"!\xff\x0bNETSCAPE2.0\x03\x01\x00\x00\x00")

    def flush(self):
        if self.pending is None:
            return
        block, delay = self.pending
        # Graphic control: disposal 1 (leave the frame), the delay.
        self.file.write(b"!\xf9\x04\x04" + min(delay, 65535).to_bytes(2, "little")
                        + b"\x00\x00")
        self.file.write(block)
        self.pending = None

    def close(self):
        self.flush()
        self.file.write(b";")
        self.file.close()

    def abort(self):
        self.file.close()


class Mp4Writer:
    """An H.264 MP4 (yuv420p, so most players read it) encoded by ffmpeg from
    the raw RGBA frames piped to it."""

    def __init__(self, path, fps, size, ffmpeg):
        width, height = size
        self.process = subprocess.Popen(
            [ffmpeg, "-nostdin", "-y", "-loglevel", "error",
             "-f", "rawvideo", "-pix_fmt", "rgba", "-s", f"{width}x{height}",
             "-framerate", str(fps), "-i", "-", "-an",
             "-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", "20",
             "-movflags", "+faststart", "-f", "mp4", path],
            stdin=subprocess.PIPE, stderr=subprocess.PIPE)

    def add(self, frame):
        try:
            self.process.stdin.write(np.ascontiguousarray(frame).tobytes())
        except BrokenPipeError:
            self.close()  # raises with ffmpeg's message

    def close(self):
        try:
            self.process.stdin.close()
        except BrokenPipeError:
            pass
        error = self.process.stderr.read().decode("utf-8", "replace").strip()
        if self.process.wait() != 0:
            raise RuntimeError("ffmpeg failed (exit "
                               f"{self.process.returncode}): {error}")

    def abort(self):
        self.process.kill()
        self.process.wait()
