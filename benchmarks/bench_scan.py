"""Speed of the whole scan pipeline (detection, tracking, vital signs, store, clips) on one core.

    .venv/bin/python benchmarks/bench_scan.py [--frames 300] [--repeat 1]

Frames are synthesised into memory first (not timed). Three runs per scene, in this process:
``baseline`` (render each frame to false colour, the cheapest useful per-frame work),
``detect`` (the Detector alone) and ``scan`` (the full ScanPipeline writing its database, clips and
report). Scenes (320x256, 30 fps): ``vitals-closeup`` (1 person), the stretch of ``crowd-night``
with ~5 people in view, and the ``victim-rubble`` demo scene. Speed is frames per CPU second of
this process (``time.process_time``), so other jobs on the machine do not distort it. The process is pinned to one CPU with one OpenCV
thread. Prints frames/s, the real-time factor against 30 fps and the share of everything after
detection (scan/detect); "tracked" is the mean number of confirmed victims in view.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("MKL_NUM_THREADS", "1")

import cv2  # noqa: E402
import numpy as np  # noqa: E402

from thermscout.detect import Detector  # noqa: E402
from thermscout.radiometry.palette import render_frame  # noqa: E402
from thermscout.scan import ScanPipeline  # noqa: E402
from thermscout.synth import generate  # noqa: E402

REALTIME_FPS = 30.0


def scene_frames(name: str, n: int, seed: int) -> tuple[list, float, int]:
    scene = generate(name, seed=seed, frames=n)
    frames = list(scene.frames())
    people = {p["id"] for f in scene.truth["frames"] for p in f["people"]}
    return frames, float(scene.fps), len(people)


def people_in_view(frames: list) -> float:
    return float(np.mean([len(f.meta["truth"]["people"]) for f in frames]))


def timed(fn, frames) -> tuple[float, float]:
    """(frames per CPU second of this process, frames per wall second)."""
    c, t = time.process_time(), time.perf_counter()
    fn(frames)
    return len(frames) / (time.process_time() - c), len(frames) / (time.perf_counter() - t)


def run_baseline(frames) -> None:
    for f in frames:
        render_frame(f, "iron")


def run_detect(frames) -> None:
    det = Detector(mode="auto", fps=REALTIME_FPS)
    for f in frames:
        det.update(f)


TRACKED: list[float] = []


def run_scan(frames) -> None:
    with tempfile.TemporaryDirectory() as out:
        p = ScanPipeline(out, fps=REALTIME_FPS, mode="auto", source="bench")
        n = 0
        for f in frames:
            n += len(p.process(f).victims)
        p.close()
        p.store.close()
    TRACKED.append(n / len(frames))


def pick_crowd_window(frames: list, n: int, want: int) -> list:
    """The ``n``-frame stretch of a crowd scene whose mean people-in-view is closest to ``want``."""
    counts = np.array([len(f.meta["truth"]["people"]) for f in frames], float)
    best = min(range(0, len(frames) - n + 1, 15), key=lambda i: abs(counts[i:i + n].mean() - want))
    return frames[best:best + n]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=300)
    ap.add_argument("--repeat", type=int, default=1)
    args = ap.parse_args()
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})
    cv2.setNumThreads(1)

    rubble, _, _ = scene_frames("victim-rubble", args.frames, 0)
    closeup, _, _ = scene_frames("vitals-closeup", args.frames, 0)
    crowd_all, _, _ = scene_frames("crowd-night", 600, 0)
    scenes = [
        ("vitals-closeup, 1 person", closeup),
        ("crowd-night window, ~5 people", pick_crowd_window(crowd_all, args.frames, 5)),
        ("victim-rubble (demo scene)", rubble),
    ]
    run_scan(rubble)  # warm-up, untimed: JIT compilation of the wavelet code, imports, caches
    TRACKED.clear()
    rows = []
    for label, frames in scenes:
        res = {}
        for name, fn in (("baseline", run_baseline), ("detect", run_detect), ("scan", run_scan)):
            runs = [timed(fn, frames) for _ in range(args.repeat)]
            res[name] = max(r[0] for r in runs)
            res[name + "_wall"] = max(r[1] for r in runs)
        rows.append((label, people_in_view(frames), TRACKED[-1], res))
    print(f"{'scene':<30} {'people':>6} {'tracked':>7} {'baseline':>8} {'detect':>7} {'scan':>6}"
          f" {'x realtime':>10} {'scan/detect':>11} {'scan wall':>9}")
    for label, ppl, trk, r in rows:
        print(
            f"{label:<30} {ppl:>6.1f} {trk:>7.1f} {r['baseline']:>8.0f} {r['detect']:>7.0f} {r['scan']:>6.0f}"
            f" {r['scan'] / REALTIME_FPS:>10.1f} {r['scan'] / r['detect']:>11.2f} {r['scan_wall']:>9.0f}"
        )
    print(f"frames per CPU second on one core, {args.frames} frames of 320x256 (scan wall: per wall second,"
          f" shows contention); x realtime = scan / {REALTIME_FPS:.0f}")


if __name__ == "__main__":
    main()
