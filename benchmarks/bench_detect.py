"""Detector speed, single thread, beside OpenCV's MOG2 background subtractor on the same frames.

    .venv/bin/python benchmarks/bench_detect.py [--frames 150]

For 320×256 and 768×576: writes a kelvin ``.npy`` clip (a textured room, three warm people
walking, the camera panning for the moving mode), reads it back through
``thermscout.io.open_source``, and times ``Detector.update`` per mode and
``cv2.createBackgroundSubtractorMOG2().apply`` (on the 8-bit view of the same frames).
Prints frames/s and the ratio detector/MOG2 (> 1: faster than MOG2).  Each figure is the best of
``--repeats`` runs, the detector's and MOG2's alternating, so a busy moment of the machine does
not fall on one side only (timeit's rule: the fastest run is the one least disturbed).
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import cv2
import numpy as np

from thermscout.detect import Detector
from thermscout.io import open_source
from thermscout.radiometry import to_display8


def make_clip(path: Path, size: tuple[int, int], n: int, *, pan_px: float, seed: int = 0) -> None:
    w, h = size
    rng = np.random.default_rng(seed)
    pad = int(pan_px * n) + 8
    big = 293.0 + cv2.GaussianBlur(rng.normal(0, 1, (h + 8, w + pad)).astype(np.float32), (0, 0), 4) * 4.0
    yy, xx = np.mgrid[0:h, 0:w]
    out = np.empty((n, h, w), np.float32)
    for t in range(n):
        off = pan_px * t
        m = np.float32([[1, 0, -off], [0, 1, 0]])
        f = cv2.warpAffine(big, m, (w, h), flags=cv2.INTER_LINEAR)
        for k in range(3):
            cx = (0.2 + 0.3 * k) * w + (1.5 - k) * t
            cy = 0.5 * h
            f[((xx - cx) / (0.03 * w)) ** 2 + ((yy - cy) / (0.12 * h)) ** 2 < 1] = 305.0
        out[t] = f + rng.normal(0, 0.05, (h, w)).astype(np.float32)
    np.save(path, out)


def read(path: Path) -> list:
    with open_source(path, units="kelvin") as src:
        return list(src)


def fps_of(fn, items) -> float:
    fn(items[0])  # warm-up
    t0 = time.perf_counter()
    for it in items[1:]:
        fn(it)
    return (len(items) - 1) / (time.perf_counter() - t0)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=150)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    cv2.setNumThreads(1)
    print(f"{'size':>9} {'mode':>7} {'detector fps':>13} {'MOG2 fps':>9} {'ratio':>6}")
    with tempfile.TemporaryDirectory() as tmp:
        for size in ((320, 256), (768, 576)):
            still, moving = Path(tmp) / "still.npy", Path(tmp) / "moving.npy"
            make_clip(still, size, args.frames, pan_px=0.0)
            make_clip(moving, size, args.frames, pan_px=2.0)
            clips = {"still": read(still), "moving": read(moving)}
            span = (288.15, 318.15)
            for mode, clip in (("still", "still"), ("moving", "moving"), ("single", "still"), ("auto", "moving")):
                frames = clips[clip]
                eight = [to_display8(f, span_k=span) for f in frames]
                mog_fps = det_fps = 0.0
                for _ in range(max(1, args.repeats)):
                    mog = cv2.createBackgroundSubtractorMOG2()
                    mog_fps = max(mog_fps, fps_of(mog.apply, eight))
                    det = Detector(mode=mode, fps=30.0)
                    det_fps = max(det_fps, fps_of(det.update, frames))
                label = f"{size[0]}x{size[1]}"
                print(f"{label:>9} {mode:>7} {det_fps:13.0f} {mog_fps:9.0f} {det_fps / mog_fps:6.2f}")


if __name__ == "__main__":
    main()
