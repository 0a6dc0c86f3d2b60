"""``thermscout heartrate SOURCE --json OUT``: pulse and breathing of the person in a recording."""

from __future__ import annotations

import argparse
import json

from thermscout.errors import ConfigError

REFIND_S = 1.0  # how often the warm-region finder re-locates the person without --roi


def _roi(text: str) -> tuple[int, int, int, int]:
    try:
        x, y, w, h = (int(round(float(v))) for v in text.split(","))
    except ValueError as err:
        raise argparse.ArgumentTypeError(f"expected X,Y,W,H, got {text!r}") from err
    if w <= 0 or h <= 0 or x < 0 or y < 0:
        raise argparse.ArgumentTypeError(f"ROI needs x, y >= 0 and w, h > 0, got {text!r}")
    return (x, y, w, h)


def register(sub: argparse._SubParsersAction, parent: argparse.ArgumentParser) -> None:
    p = sub.add_parser(
        "heartrate", parents=[parent], help="heart and breathing rate of a person in thermal video",
        description="Estimate the heart rate (paper 000: CWT with a Mexican hat, 40-180 bpm "
        "scales, inverse CWT, FFT peak) and the breathing rate. Null with a reason when no "
        "credible pulse is seen.",
    )
    p.add_argument("--json", dest="json_out", required=True, metavar="OUT", help="result file")
    p.add_argument("--roi", type=_roi, default=None, metavar="X,Y,W,H",
                   help="read the pulse here (default: find the person and the ROI)")
    p.add_argument("--window", type=float, default=20.0, help="analysis window, s (default 20)")
    p.add_argument("--method", choices=("paper", "baseline"), default="paper",
                   help="paper: CWT + FFT; baseline: Butterworth + Welch")
    p.add_argument("--equalize", action="store_true",
                   help="per-frame histogram equalisation first (paper eq. 4-5; less accurate)")
    p.add_argument("--plot", default=None, metavar="DIR", help="write figures 7-9 here")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from thermscout.cli.common import open_from_args, progress
    from thermscout.roi.finder import find_person
    from thermscout.vitals import VitalsMonitor

    if args.window <= 0:
        raise ConfigError(f"--window must be > 0, got {args.window}")
    series = []
    with open_from_args(args) as src:  # a skipped frame: one sample fewer
        fps = float(src.fps)
        mon = VitalsMonitor(fps, window_s=args.window, roi_xywh=args.roi, method=args.method,
                            equalize=args.equalize)
        box = mask = None
        last_find = None
        n = 0
        for frame in progress(src, total=src.count, desc="heartrate"):
            n += 1
            if args.roi is not None:
                x, y, w, h = args.roi
                box = (x - 8, y - 8, w + 16, h + 16)
            elif last_find is None or frame.t_s - last_find >= REFIND_S:
                found = find_person(frame)
                last_find = frame.t_s
                if found is not None:
                    box, mask = found
            if box is None:
                continue
            before = len(mon.series)
            mon.update(frame, box, mask if args.roi is None else None)
            if len(mon.series) > before:
                t, bpm = mon.series[-1]
                series.append({"t": round(t, 3), "bpm": None if bpm is None else round(bpm, 2)})
    if n == 0:
        raise ConfigError(f"{args.source}: no frames")
    reading = mon.refresh()
    out = {
        "bpm": reading.bpm, "confidence": reading.bpm_confidence, "reason": reading.bpm_reason,
        "roi": list(reading.roi_xywh) if reading.roi_xywh is not None else None,
        "breaths_per_min": reading.breaths_per_min, "breath_confidence": reading.breath_confidence,
        "breath_reason": reading.breath_reason, "peak_skin_k": reading.peak_skin_k,
        "n_samples": reading.n_samples, "fps": fps, "frames": n, "skipped_frames": src.skipped,
        "method": args.method,
        "equalize": bool(args.equalize), "series": series,
    }
    with open(args.json_out, "w") as fh:
        json.dump(out, fh, indent=2)
    if args.plot:
        from thermscout.vitals.figures import write_figures

        write_figures(mon.debug(), args.plot)
    bpm = "null" if reading.bpm is None else f"{reading.bpm:.1f}"
    print(f"bpm {bpm} (confidence {reading.bpm_confidence:.2f}"
          + (f"; {reading.bpm_reason}" if reading.bpm_reason else "") + ")")
    return 0
