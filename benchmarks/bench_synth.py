"""Synthetic scene speed.

For each preset: CPU time to render N frames (default 600) at a resolution (default 320x256)
through the sensor model into output arrays, as ms per frame and frames per second, and the
ratio to a plain baseline run in the same process: the sensor noise alone (NETD white noise +
quantisation to 16-bit, i.e. the least any generator of noisy thermal frames must do). Then
``write_scene`` to a temporary folder (PNG encoding included) for one preset.

Run: .venv/bin/python benchmarks/bench_synth.py [--frames N] [--size WxH] [--preset NAME ...]
CPU time (time.process_time) is reported beside wall time: the machine is shared.
"""

from __future__ import annotations

import argparse
import tempfile
import time

import numpy as np

from thermscout.synth import PRESETS, generate, write_scene


def _baseline(n: int, w: int, h: int) -> float:
    rng = np.random.default_rng(0)
    t0 = time.process_time()
    for _ in range(n):
        img = np.float32(300.0) + rng.standard_normal((h, w), dtype=np.float32) * np.float32(0.05)
        np.clip(np.rint(img * 100.0), 0, 65535).astype(np.uint16)
    return time.process_time() - t0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=600)
    ap.add_argument("--size", default="320x256")
    ap.add_argument("--preset", nargs="*", default=list(PRESETS))
    args = ap.parse_args()
    w, h = (int(v) for v in args.size.split("x"))
    base = _baseline(args.frames, w, h)
    print(f"baseline (noise + quantisation only): {base / args.frames * 1e3:.2f} ms/frame CPU")
    print(f"{'preset':<20} {'ms/frame':>9} {'fps':>7} {'x baseline':>10} {'wall s':>7}")
    for name in args.preset:
        scene = generate(name, frames=args.frames, size=(w, h))
        t0, c0 = time.perf_counter(), time.process_time()
        for _ in scene.arrays():
            pass
        cpu, wall = time.process_time() - c0, time.perf_counter() - t0
        print(f"{name:<20} {cpu / args.frames * 1e3:9.2f} {args.frames / cpu:7.0f} "
              f"{cpu / base:10.1f} {wall:7.1f}")
    name = args.preset[0]
    with tempfile.TemporaryDirectory() as tmp:
        scene = generate(name, frames=args.frames, size=(w, h))
        t0, c0 = time.perf_counter(), time.process_time()
        write_scene(scene, tmp)
        cpu, wall = time.process_time() - c0, time.perf_counter() - t0
    print(f"write_scene {name} ({args.frames} PNGs + truth): {cpu:.1f} s CPU, {wall:.1f} s wall")


if __name__ == "__main__":
    main()
