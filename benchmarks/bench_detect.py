"""Detector speed, single thread, beside OpenCV's MOG2 background subtractor on the same frames.

    .venv/bin/python benchmarks/bench_detect.py [--frames 150]

For 320×256 and 768×576 and two kinds of clip: ``plain`` (a textured room, three warm ellipses
walking, the camera panning for the moving mode) and ``scene`` (the synthetic presets
surveillance-still for the still and single modes and patrol-moving for moving and auto: people,
radiators, lamps, pipes, sensor noise; the frames the accuracy figures come from).  Each clip is
written as a kelvin ``.npy``, read back through ``thermscout.io.open_source``, and timed with
``Detector.update`` per mode beside ``cv2.createBackgroundSubtractorMOG2().apply`` (on the 8-bit
view of the same frames).
Prints frames/s and the ratio detector/MOG2 (> 1: faster than MOG2).  The two run interleaved in
chunks of ``CHUNK`` frames (MOG2 on a chunk, then the detector on the same chunk; longer chunks
leave each less of the other's cache misses), each with its
own state over the whole clip, ``--repeats`` times; each chunk's time is its best over the repeats
(timeit's rule: the fastest run is the one least disturbed).  A busy moment of the machine then
falls on both sides alike: MOG2's own rate moves up to 2× between runs here, the ratio far less.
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
from thermscout.synth import generate

SCENES = {"still": "surveillance-still", "moving": "patrol-moving"}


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


def make_scene(path: Path, size: tuple[int, int], n: int, kind: str) -> None:
    scene = generate(SCENES[kind], seed=0, frames=n, size=size, units="kelvin")
    np.save(path, np.stack(list(scene.arrays())))


def read(path: Path) -> list:
    with open_source(path, units="kelvin") as src:
        return list(src)


CHUNK = 25


def paired_fps(make_det, make_mog, frames: list, eight: list, repeats: int) -> tuple[float, float]:
    """(detector fps, MOG2 fps) over ``frames`` (MOG2 on ``eight``), interleaved by chunks."""
    n = len(frames) - 1
    chunks = [range(i, min(i + CHUNK, n + 1)) for i in range(1, n + 1, CHUNK)]
    best_det = np.full(len(chunks), np.inf)
    best_mog = np.full(len(chunks), np.inf)
    for _ in range(max(1, repeats)):
        det, mog = make_det(), make_mog()
        det.update(frames[0])  # warm-up
        mog.apply(eight[0])
        for k, idx in enumerate(chunks):
            t0 = time.perf_counter()
            for i in idx:
                mog.apply(eight[i])
            t1 = time.perf_counter()
            for i in idx:
                det.update(frames[i])
            t2 = time.perf_counter()
            best_mog[k] = min(best_mog[k], t1 - t0)
            best_det[k] = min(best_det[k], t2 - t1)
    return n / best_det.sum(), n / best_mog.sum()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=150)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--clips", default="plain,scene", help="comma list of plain, scene")
    args = ap.parse_args()
    kinds = [k for k in args.clips.split(",") if k]
    if not kinds or set(kinds) - {"plain", "scene"}:
        ap.error("--clips takes plain and/or scene")
    cv2.setNumThreads(1)
    print(f"{'clip':>6} {'size':>9} {'mode':>7} {'detector fps':>13} {'MOG2 fps':>9} {'ratio':>6}")
    with tempfile.TemporaryDirectory() as tmp:
        for kind, size in ((k, s) for k in kinds for s in ((320, 256), (768, 576))):
            clips = {}
            for clip in ("still", "moving"):
                path = Path(tmp) / f"{clip}.npy"
                if kind == "plain":
                    make_clip(path, size, args.frames, pan_px=2.0 if clip == "moving" else 0.0)
                else:
                    make_scene(path, size, args.frames, clip)
                clips[clip] = read(path)
            span = (288.15, 318.15)
            for mode, clip in (("still", "still"), ("moving", "moving"), ("single", "still"), ("auto", "moving")):
                frames = clips[clip]
                eight = [to_display8(f, span_k=span) for f in frames]
                det_fps, mog_fps = paired_fps(lambda: Detector(mode=mode, fps=30.0),
                                              cv2.createBackgroundSubtractorMOG2, frames, eight, args.repeats)
                label = f"{size[0]}x{size[1]}"
                print(f"{kind:>6} {label:>9} {mode:>7} {det_fps:13.0f} {mog_fps:9.0f} {det_fps / mog_fps:6.2f}")


if __name__ == "__main__":
    main()
