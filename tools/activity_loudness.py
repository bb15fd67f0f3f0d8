#!/usr/bin/env python3
"""Mouth activity against loudness in a rendered MP4 (a development measurement; needs ffmpeg).

    tools/activity_loudness.py RENDERED.mp4 CX CY [HALF_W HALF_H]

The mouth box is centred on (CX, CY) in the video's pixels (half sizes 20 x 12 by default).
Per video frame: the box's mean darkness (255 - luma: an open mouth is dark) and its mean
absolute change from the frame before, each against the loudness (dB) of the soundtrack over
that frame. Prints both Pearson r.
"""
import math
import struct
import subprocess
import sys


def pearson(a, b):
    n = len(a)
    ma, mb = sum(a) / n, sum(b) / n
    sa = sum((x - ma) ** 2 for x in a)
    sb = sum((y - mb) ** 2 for y in b)
    return sum((x - ma) * (y - mb) for x, y in zip(a, b)) / math.sqrt(sa * sb)


def probe(path, entry):
    out = subprocess.run(["ffprobe", "-v", "error", "-select_streams", "v:0", "-show_entries",
                          f"stream={entry}", "-of", "csv=p=0", path],
                         check=True, capture_output=True, text=True).stdout
    return out.strip()


def main():
    path, cx, cy = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    hw, hh = (int(sys.argv[4]), int(sys.argv[5])) if len(sys.argv) > 5 else (20, 12)
    w, h = (int(v) for v in probe(path, "width,height").split(","))
    num, den = (int(v) for v in probe(path, "avg_frame_rate").split("/"))
    gray = subprocess.run(["ffmpeg", "-v", "error", "-i", path, "-f", "rawvideo", "-pix_fmt",
                           "gray", "-"], check=True, capture_output=True).stdout
    pcm = subprocess.run(["ffmpeg", "-v", "error", "-i", path, "-vn", "-ac", "1", "-ar", "16000",
                          "-f", "s16le", "-"], check=True, capture_output=True).stdout
    frames = [gray[i * w * h:(i + 1) * w * h] for i in range(len(gray) // (w * h))]
    box = [(x, y) for y in range(cy - hh, cy + hh) for x in range(cx - hw, cx + hw)]
    dark = [sum(255 - f[y * w + x] for x, y in box) / len(box) for f in frames]
    change = [0.0] + [sum(abs(frames[t][y * w + x] - frames[t - 1][y * w + x]) for x, y in box)
                      / len(box) for t in range(1, len(frames))]
    samples = struct.unpack(f"<{len(pcm) // 2}h", pcm)
    per = 16000 * den / num
    loud = []
    for t in range(len(frames)):
        seg = samples[int(t * per):int((t + 1) * per)] or (0,)
        loud.append(10 * math.log10(sum(v * v for v in seg) / len(seg) + 1))
    print(f"{path}: {len(frames)} frames {w}x{h}; r(darkness, loudness) = "
          f"{pearson(dark, loud):.3f}; r(change, loudness) = {pearson(change, loud):.3f}")


if __name__ == "__main__":
    main()
