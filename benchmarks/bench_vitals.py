"""Speed of the vitals stage: one heart-rate update on a 512-sample window (CWT + inverse CWT +
zero-padded FFT peak + SNR), against a Butterworth + Welch baseline run in the same process,
and the per-frame cost of VitalsMonitor.update (given ROI and automatic ROI).

    .venv/bin/python benchmarks/bench_vitals.py
"""

from __future__ import annotations

import time

import numpy as np

from thermscout.vitals import VitalsMonitor, heart_rate
from thermscout.vitals.toy import toy_frames, toy_scene

FPS = 30.0


def best_ms(fn, repeat: int = 7, number: int = 20) -> float:
    """Best of ``repeat`` means over ``number`` calls, in ms (least disturbed by other load)."""
    fn()
    out = []
    for _ in range(repeat):
        t = time.perf_counter()
        for _ in range(number):
            fn()
        out.append((time.perf_counter() - t) / number * 1000.0)
    return min(out)


def main() -> None:
    rng = np.random.default_rng(0)
    t = np.arange(512) / FPS
    x = 0.03 * np.sin(2 * np.pi * 1.3 * t) + 0.01 * rng.standard_normal(512)
    paper = best_ms(lambda: heart_rate(x, FPS, method="paper"))
    base = best_ms(lambda: heart_rate(x, FPS, method="baseline"))
    print(f"heart_rate, 512 samples: paper (CWT+iCWT+FFT) {paper:.2f} ms, "
          f"baseline (Butterworth+Welch) {base:.2f} ms, ratio paper/baseline {paper / base:.2f}")

    frames, truth = toy_scene(bpm=72.0, seconds=40.0, size=96, rng=1)
    fr = toy_frames(frames, FPS)
    p = truth["frames"][0]["people"][0]
    for name, roi in (("given ROI", p["arteries"]["carotid"]), ("auto ROI", None)):
        mon = VitalsMonitor(FPS, roi_xywh=roi)
        half = len(fr) // 2
        for f in fr[:half]:  # fill the window first: steady state is what runs for hours
            mon.update(f, p["box_xywh"])
        ts = []
        for f in fr[half:]:
            t0 = time.perf_counter()
            mon.update(f, p["box_xywh"])
            ts.append((time.perf_counter() - t0) * 1000.0)
        ts = np.asarray(ts)
        est = ts[ts > 5 * np.median(ts)]
        print(f"VitalsMonitor.update ({name}, 96x96 toy, steady state): median {np.median(ts):.2f} ms"
              f" per frame, mean {ts.mean():.2f} ms incl. the once-a-second estimate"
              f" (~{est.mean() if len(est) else float('nan'):.1f} ms each)")


if __name__ == "__main__":
    main()
