"""``thermscout evaluate heartrate``: paper method vs. Butterworth + Welch baseline on truth."""

from __future__ import annotations

import argparse
import json
import sys

from thermscout.errors import ConfigError


def _seeds(text: str) -> list[int]:
    out: list[int] = []
    for part in text.split(","):
        a, _, b = part.partition("-")
        try:
            out.extend(range(int(a), int(b) + 1) if b else [int(a)])
        except ValueError as err:
            raise ConfigError(f"--seeds: expected e.g. 0-4 or 1,3,5, got {text!r}") from err
    return out


def register(whats: argparse._SubParsersAction) -> None:
    p = whats.add_parser(
        "heartrate", help="heart-rate MAE/RMSE/r/within-5 of the paper's method and a baseline",
        description="Run the vitals monitor on synthetic scenes (or folders with truth.json) and "
        "print MAE, RMSE, Pearson r and the share within 5 bpm for the paper's method (CWT) and a "
        "Butterworth band-pass + Welch baseline, with the ROI given (truth artery) and found "
        "automatically (truth person box).",
    )
    p.add_argument("dirs", nargs="*", metavar="DIR", help="folders with frames + truth.json")
    p.add_argument("--scenario", default="victim-rubble", help="synth preset (when no DIR)")
    p.add_argument("--seeds", default="0-4", help="synth seeds, e.g. 0-4 or 1,3 (default 0-4)")
    p.add_argument("--frames", type=int, default=None, help="frames per synthetic case")
    p.add_argument("--units", default="centikelvin",
                   help="synth output units: centikelvin, kelvin, counts, agc")
    p.add_argument("--window", type=float, default=20.0, help="analysis window, s (default 20)")
    p.add_argument("--equalize", action="store_true",
                   help="apply the paper's per-frame histogram equalisation (eq. 4-5)")
    p.add_argument("--roi-modes", default="given,auto",
                   help="comma list of given (truth artery), auto (pulse map), paper (warmest band)")
    p.add_argument("--json", dest="json_out", default=None, help="also write the metrics here")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from thermscout.evaluate.heartrate import evaluate_cases, folder_cases, format_table, synth_cases

    if args.window <= 0:
        raise ConfigError(f"--window must be > 0, got {args.window}")
    if args.dirs:
        cases = folder_cases(args.dirs)
    else:
        cases = synth_cases(args.scenario, _seeds(args.seeds), frames=args.frames, units=args.units)
    from thermscout.evaluate.heartrate import ALL_ROI_MODES

    modes = tuple(m.strip() for m in args.roi_modes.split(",") if m.strip())
    bad = [m for m in modes if m not in ALL_ROI_MODES]
    if bad or not modes:
        raise ConfigError(f"--roi-modes: choose from {', '.join(ALL_ROI_MODES)}, got {args.roi_modes!r}")
    results = evaluate_cases(cases, window_s=args.window, equalize=args.equalize, roi_modes=modes)
    print(format_table(results))
    if args.json_out:
        with open(args.json_out, "w") as fh:
            json.dump(results, fh, indent=2)
    sys.stdout.flush()
    return 0
