"""``thermscout info SOURCE``: what a recording holds."""

from __future__ import annotations

import argparse
import json
from typing import Any

import numpy as np

from thermscout.cli.common import open_from_args, progress
from thermscout.radiometry import k_to_c, to_kelvin
from thermscout.types import Frame, Units


def register(sub: argparse._SubParsersAction, parent: argparse.ArgumentParser) -> None:
    p = sub.add_parser("info", parents=[parent], help="print frame count, size, fps, units, temperatures")
    p.add_argument("--max-frames", type=int, default=None, help="read at most this many frames")
    p.add_argument("--json", action="store_true", help="print JSON instead of text")
    p.set_defaults(func=run)


def _has_temperature(frame: Frame) -> bool:
    return frame.units is Units.KELVIN or (frame.units is Units.COUNTS and frame.calib is not None)


def describe(args: argparse.Namespace) -> dict[str, Any]:
    with open_from_args(args) as src:
        n, lo, hi, known = 0, np.inf, -np.inf, False
        for frame in progress(src, total=src.count, desc="info"):
            known = _has_temperature(frame)
            data = to_kelvin(frame).data if known else frame.data
            lo, hi = min(lo, float(data.min())), max(hi, float(data.max()))
            n += 1
            if args.max_frames and n >= args.max_frames:
                break
        w, h = src.size or (0, 0)
        out: dict[str, Any] = {
            "source": src.name,
            "kind": type(src).__name__,
            "frames": n,
            "width": w,
            "height": h,
            "dtype": str(src.units.dtype),
            "fps": round(src.fps, 3),
            "units": src.units.value,
            "skipped": src.skipped,
        }
        if known:
            out["min_c"], out["max_c"] = round(float(k_to_c(lo)), 2), round(float(k_to_c(hi)), 2)
        else:
            out["min_level"], out["max_level"] = int(lo), int(hi)
        if getattr(src, "topic", None):
            out["topic"] = src.topic
        return out


def run(args: argparse.Namespace) -> int:
    facts = describe(args)
    if args.json:
        print(json.dumps(facts, indent=1))
    else:
        width = max(len(k) for k in facts)
        for key, value in facts.items():
            print(f"{key:<{width}}  {value}")
    return 0
