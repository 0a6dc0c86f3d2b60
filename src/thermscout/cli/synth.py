"""``thermscout synth``: write a synthetic scene (frames + ground truth) to a folder."""

from __future__ import annotations

import argparse
import logging
import time

from thermscout.errors import ConfigError

log = logging.getLogger("thermscout.synth")


def _size(text: str) -> tuple[int, int]:
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError as err:
        raise argparse.ArgumentTypeError(f"size must be WxH, e.g. 320x256, got {text!r}") from err
    return w, h


def register(subparsers: argparse._SubParsersAction,
             source_parent: argparse.ArgumentParser) -> None:
    from thermscout.synth import OUTPUT_UNITS

    p = subparsers.add_parser(
        "synth",
        help="generate a synthetic thermal scene with ground truth",
        description="Render a synthetic thermal recording (frames, thermscout.json, gt.txt in "
        "MOTChallenge format, truth.json) into --out. Same seed, same bytes.",
    )
    p.add_argument("scenario", nargs="?", help="preset name (see --list)")
    p.add_argument("--list", action="store_true", help="describe the presets and exit")
    p.add_argument("--out", metavar="DIR", help="output folder (created; must hold no frames)")
    p.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    p.add_argument("--frames", type=int, default=None, help="number of frames (preset default)")
    p.add_argument("--fps", type=float, default=None, help="frame rate (preset default)")
    p.add_argument("--size", type=_size, default=None, metavar="WxH",
                   help="resolution, e.g. 320x256, 640x512, 768x576 (preset default)")
    p.add_argument("--units", choices=[u for u in OUTPUT_UNITS], default="centikelvin",
                   help="output: 16-bit centikelvin (default), 14-bit counts, 8-bit agc, "
                   "or float kelvin (TIFF)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", type=_override,
                   help="fix a parameter (repeatable): heart_rate_bpm, breath_rate_bpm, "
                   "pulse_amplitude_k, alive, netd_k, ffc_times_s (comma list), and where the "
                   "preset allows ambient_k, distance_m, pose")
    p.set_defaults(func=run)


def _override(text: str) -> tuple[str, object]:
    key, sep, value = text.partition("=")
    if not sep or not key:
        raise argparse.ArgumentTypeError(f"--set wants KEY=VALUE, got {text!r}")
    low = value.strip().lower()
    if key == "ffc_times_s":
        try:
            return key, tuple(float(v) for v in value.split(",") if v.strip())
        except ValueError as err:
            raise argparse.ArgumentTypeError(f"ffc_times_s wants seconds, got {value!r}") from err
    if low in ("true", "false"):
        return key, low == "true"
    try:
        return key, float(value)
    except ValueError:
        return key, value


def run(args: argparse.Namespace) -> int:
    from thermscout.synth import PRESETS, generate, write_scene

    if args.list:
        width = max(len(n) for n in PRESETS)
        for name, preset in PRESETS.items():
            w, h = preset.size
            print(f"{name:<{width}}  {preset.n_frames} frames {w}x{h} @ {preset.fps:g} fps: "
                  f"{preset.description}")
        return 0
    if not args.scenario:
        raise ConfigError("name a scenario (thermscout synth --list shows them)")
    if not args.out:
        raise ConfigError("--out DIR is required")
    scene = generate(args.scenario, seed=args.seed, frames=args.frames, fps=args.fps,
                     size=args.size, units=args.units, overrides=dict(args.set) or None)
    t0 = time.perf_counter()
    out = write_scene(scene, args.out)
    truth = scene.truth
    n_people = len(truth["people"])
    print(f"{out}: {scene.n_frames} frames {scene.size[0]}x{scene.size[1]} {scene.units} "
          f"@ {scene.fps:g} fps, {n_people} people, FFC at {truth['ffc_frames']}, "
          f"{time.perf_counter() - t0:.1f} s")
    return 0
