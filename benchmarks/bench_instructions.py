"""Instructions per frame of the detector and of MOG2, counted by valgrind's callgrind.

    .venv/bin/python benchmarks/bench_instructions.py [--frames 40] [--clips plain,scene]

Wall-clock rates on this machine move by 20 % between runs of the same code (its cores are
shared), so two versions of the code a few per cent apart cannot be told apart by timing.  An
instruction count is deterministic: each figure is the count of a run over ``1 + frames`` frames
minus that of a run over 1 frame (imports, clip loading and the first frame cancel out), divided
by ``frames``.  Compare two versions of the code with ``PYTHONPATH`` on each.  It is no rate:
MOG2 does more instructions a frame than the detector's still mode and runs faster (one tight
loop over the pixels against some 1,000 NumPy / OpenCV calls), so ``bench_detect.py``'s ratio
stays the measure of speed; this one is for telling code changes apart.  Needs ``valgrind``
(Debian package); clips as in ``bench_detect.py`` at 320×256.
"""

from __future__ import annotations

import argparse
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import cv2

import bench_detect as bench

MODES = ("still", "moving", "single")


def child(path: Path, mode: str, n: int) -> None:
    """Run ``n`` frames of the clip through the detector (``mode``) or MOG2 (``mog2``)."""
    cv2.setNumThreads(1)
    frames = bench.read(path)  # (the whole clip whatever ``n``: its cost cancels out)
    if mode == "mog2":
        eight = [bench.to_display8(f, span_k=(288.15, 318.15)) for f in frames]  # as bench_detect.py
        mog = cv2.createBackgroundSubtractorMOG2()
        for e in eight[:n]:
            mog.apply(e)
        return
    det = bench.Detector(mode=mode, fps=30.0)
    for f in frames[:n]:
        det.update(f)


def count(path: Path, mode: str, n: int) -> int:
    cmd = ["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null", sys.executable, __file__,
           "--child", str(path), mode, str(n)]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stderr
    found = re.search(r"Collected : (\d+)", out)
    if found is None:
        raise SystemExit(f"no instruction count in callgrind's output:\n{out[-2000:]}")
    return int(found.group(1))


def per_frame(path: Path, mode: str, frames: int) -> float:
    return (count(path, mode, 1 + frames) - count(path, mode, 1)) / frames


def main() -> None:
    if len(sys.argv) == 5 and sys.argv[1] == "--child":
        child(Path(sys.argv[2]), sys.argv[3], int(sys.argv[4]))
        return
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--frames", type=int, default=40)
    p.add_argument("--clips", default="plain,scene")
    args = p.parse_args()
    if shutil.which("valgrind") is None:
        raise SystemExit("valgrind is not installed (apt-get install valgrind)")
    print(f"{'clip':>6} {'mode':>7} {'M instr/frame':>14}")
    with tempfile.TemporaryDirectory() as tmp:
        for clip in args.clips.split(","):
            for mode in MODES:
                path = Path(tmp) / f"{clip}_{mode}.npy"
                n = 2 + args.frames
                if clip == "plain":
                    bench.make_clip(path, (320, 256), n, pan_px=2.0 if mode == "moving" else 0.0)
                else:
                    bench.make_scene(path, (320, 256), n, "moving" if mode == "moving" else "still")
                for m in (mode, "mog2") if mode != "single" else (mode,):
                    print(f"{clip:>6} {m if m != 'mog2' else 'MOG2':>7} {per_frame(path, m, args.frames) / 1e6:>14.3f}",
                          flush=True)


if __name__ == "__main__":
    main()
