"""Per-frame CPU of ``ScanPipeline.process``, split into the detector and everything after it.

    .venv/bin/python benchmarks/bench_scan_stages.py [--frames 900] [--crowd-frames 300]

Frames are synthesised into memory first (not timed); one warm-up scan, then one timed scan per
scene. The process is pinned to one CPU with one OpenCV thread. For each frame, the CPU time of the
calling thread (``time.thread_time``) spent in ``process()`` and, inside it, in
``Detector.update``; "rest" is the difference (tracking, vitals, verdicts, alarms, store, clip
queueing). Clip frames are drawn in the clip writer thread, counted only in "process CPU".
Prints mean / median / p95 / max of "rest" (its spikes are what a live stream's latency sees),
the ratio rest/detector, the ``close()`` time (report) and frames per CPU second of the process.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import cv2  # noqa: E402
import numpy as np  # noqa: E402

from thermscout.detect import Detector  # noqa: E402
from thermscout.scan import ScanPipeline  # noqa: E402
from thermscout.synth import generate  # noqa: E402

FPS = 30.0


class _DetectorClock:
    """Wraps ``Detector.update`` to add up the calling thread's CPU seconds spent in it."""

    def __init__(self) -> None:
        self.s = 0.0
        self._orig = Detector.update
        clock = self

        def update(det, *args, **kw):
            c = time.thread_time()
            try:
                return clock._orig(det, *args, **kw)
            finally:
                clock.s += time.thread_time() - c

        Detector.update = update  # type: ignore[method-assign]


def scan(frames: list, clock: _DetectorClock) -> tuple[np.ndarray, np.ndarray, float, float]:
    """(process ms per frame, detector ms per frame, close() s, process CPU s incl. threads)."""
    with tempfile.TemporaryDirectory() as out:
        c_all = time.process_time()
        p = ScanPipeline(out, fps=FPS, mode="auto", source="bench")
        tot, det = [], []
        for f in frames:
            clock.s = 0.0
            c = time.thread_time()
            p.process(f)
            tot.append(time.thread_time() - c)
            det.append(clock.s)
        c = time.process_time()
        p.close()
        close_s = time.process_time() - c
        p.store.close()
        all_s = time.process_time() - c_all
    return np.array(tot) * 1e3, np.array(det) * 1e3, close_s, all_s


def crowd_window(frames: list, n: int, want: int = 5) -> list:
    counts = np.array([len(f.meta["truth"]["people"]) for f in frames], float)
    best = min(range(0, len(frames) - n + 1, 15), key=lambda i: abs(counts[i:i + n].mean() - want))
    return frames[best:best + n]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=900, help="victim-rubble frames (900 = the 30 s demo)")
    ap.add_argument("--crowd-frames", type=int, default=300)
    args = ap.parse_args()
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})
    cv2.setNumThreads(1)
    rubble = list(generate("victim-rubble", seed=0, frames=args.frames).frames())
    crowd_all = list(generate("crowd-night", seed=0, frames=max(600, args.crowd_frames)).frames())
    scenes = [("victim-rubble (demo)", rubble),
              ("crowd-night, ~5 people", crowd_window(crowd_all, args.crowd_frames))]
    clock = _DetectorClock()
    scan(rubble[:200], clock)  # warm-up, untimed: imports, wavelet banks, caches
    print(f"{'scene':<24} {'frames':>6} {'detector':>8} {'rest':>6} {'median':>6} {'p95':>6} {'max':>6}"
          f" {'rest/det':>8} {'close s':>7} {'fps CPU':>7}")
    for label, frames in scenes:
        tot, det, close_s, all_s = scan(frames, clock)
        rest = tot - det
        print(f"{label:<24} {len(frames):>6} {det.mean():>8.2f} {rest.mean():>6.2f} {np.median(rest):>6.2f}"
              f" {np.percentile(rest, 95):>6.2f} {rest.max():>6.1f} {rest.mean() / det.mean():>8.2f}"
              f" {close_s:>7.2f} {len(frames) / all_s:>7.0f}")
    print("ms of the calling thread's CPU per frame: detector = Detector.update, rest = process() minus it"
          " (mean, then median/p95/max); close s = CPU of close() (report); fps CPU = frames per CPU"
          " second of the whole process, close() and the clip thread included")


if __name__ == "__main__":
    main()
