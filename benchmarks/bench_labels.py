"""Connected components with stats: ``detect.labels.components_with_stats`` beside OpenCV's own
``connectedComponentsWithStatsWithAlgorithm`` on the detector's threshold masks.

    .venv/bin/python benchmarks/bench_labels.py [--frames 40] [--repeats 5]

The masks are the static stage's (``masks_with_background``) of ``bench_detect.py``'s plain
clips at 320×256 and 768×576, labelled in the box of their nonzero pixels as the detector does.
Each call is timed over the clip's masks, best of ``--repeats``; prints µs a mask and the ratio
OpenCV / ours (> 1: ours faster).  Both give the same labels and stats (checked here too).
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import cv2
import numpy as np

import bench_detect as bench
from thermscout.detect.labels import components_with_stats
from thermscout.detect.static import masks_with_background


def opencv(mask: np.ndarray):
    n, labels, stats, _ = cv2.connectedComponentsWithStatsWithAlgorithm(mask, 8, cv2.CV_32S, cv2.CCL_BBDT)
    return n, labels, stats


def best_us(fn, masks: list, repeats: int) -> float:
    best = np.inf
    for _ in range(max(1, repeats)):
        t0 = time.perf_counter()
        for m in masks:
            fn(m)
        best = min(best, time.perf_counter() - t0)
    return best / len(masks) * 1e6


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=40)
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    cv2.setNumThreads(1)
    print(f"{'size':>9} {'ours µs':>8} {'OpenCV µs':>10} {'ratio':>6}")
    with tempfile.TemporaryDirectory() as tmp:
        for size in ((320, 256), (768, 576)):
            path = Path(tmp) / "still.npy"
            bench.make_clip(path, size, args.frames, pan_px=0.0)
            masks = []
            for frame in bench.read(path):
                mask = masks_with_background(frame.data, None)[0]
                x, y, w, h = cv2.boundingRect(mask)
                if w:
                    masks.append(mask[y & ~1:y + h, x & ~1:x + w])
            for m in masks:
                (n, lab, st), (n2, lab2, st2) = components_with_stats(m), opencv(m)
                assert n == n2 and np.array_equal(lab, lab2) and np.array_equal(st, st2)
            ours, theirs = best_us(components_with_stats, masks, args.repeats), best_us(opencv, masks, args.repeats)
            label = f"{size[0]}x{size[1]}"
            print(f"{label:>9} {ours:8.0f} {theirs:10.0f} {theirs / ours:6.2f}")


if __name__ == "__main__":
    main()
