"""``thermscout render SOURCE --palette iron --out PATH``: false-colour video, PNG frames or one PNG."""

from __future__ import annotations

import argparse
from pathlib import Path

import cv2
import numpy as np

from thermscout.cli.common import open_from_args, progress
from thermscout.errors import ConfigError, SourceError
from thermscout.radiometry import c_to_k, robust_span_k, to_kelvin
from thermscout.radiometry.palette import PALETTES, render_frame
from thermscout.types import Frame, Units

VIDEO_CODECS = {".mp4": "mp4v", ".avi": "MJPG", ".mkv": "MJPG"}


def register(sub: argparse._SubParsersAction, parent: argparse.ArgumentParser) -> None:
    p = sub.add_parser("render", parents=[parent], help="write a false-colour video, PNG frames or one PNG")
    p.add_argument("--palette", choices=PALETTES, default="iron")
    p.add_argument("--out", required=True, help="OUT.mp4/.avi/.mkv, a directory for PNG frames, or OUT.png")
    p.add_argument("--frame", type=int, default=None, help="render only frame N (0-based) to a PNG")
    p.add_argument("--span-c", default=None, help="fixed colour span LO,HI in °C (default: follows the scene)")
    p.add_argument("--no-colorbar", action="store_true", help="leave out the colour bar")
    p.set_defaults(func=run)


def parse_span(text: str | None) -> tuple[float, float] | None:
    if text is None:
        return None
    try:
        lo, hi = (float(v) for v in text.split(","))
    except ValueError:
        raise ConfigError(f"--span-c must be LO,HI in °C, got {text!r}") from None
    if hi <= lo:
        raise ConfigError(f"--span-c needs HI > LO, got {text!r}")
    return float(c_to_k(lo)), float(c_to_k(hi))


class SmoothSpan:
    """A colour span that follows the scene slowly, like a camera's AGC, so colours do not flicker."""

    def __init__(self, alpha: float = 0.1) -> None:
        self.alpha = alpha
        self.span: np.ndarray | None = None

    def __call__(self, frame: Frame) -> tuple[float, float] | None:
        if not frame.radiometric or (frame.units is Units.COUNTS and frame.calib is None):
            return None
        now = np.array(robust_span_k(to_kelvin(frame).data))
        self.span = now if self.span is None else (1 - self.alpha) * self.span + self.alpha * now
        return float(self.span[0]), float(self.span[1])


def _frame_image(frame: Frame, args: argparse.Namespace, span: tuple[float, float] | None) -> np.ndarray:
    if frame.units is Units.COUNTS and frame.calib is None:
        frame = Frame(_stretch(frame.data), frame.t_s, Units.AGC, frame.index)
    return render_frame(frame, args.palette, span_k=span, colorbar=not args.no_colorbar)


def _stretch(counts: np.ndarray) -> np.ndarray:
    lo, hi = np.percentile(counts, [1, 99])
    return np.clip((counts.astype(np.float32) - lo) * (255.0 / max(hi - lo, 1.0)), 0, 255).astype(np.uint8)


def _write_image(path: Path, img: np.ndarray) -> None:
    try:
        ok = cv2.imwrite(str(path), img)
    except cv2.error as err:  # OpenCV raises for a suffix it has no encoder for
        raise ConfigError(f"{path}: cannot write this kind of image ({path.suffix})") from err
    if not ok:
        raise SourceError(f"{path}: could not write")


def run(args: argparse.Namespace) -> int:
    out = Path(args.out)
    fixed = parse_span(args.span_c)
    smooth = SmoothSpan()
    with open_from_args(args) as src:
        if args.frame is not None:
            last = -1
            for frame in src:
                if frame.index == args.frame:
                    img = _frame_image(frame, args, fixed or smooth(frame))
                    _write_image(out if out.suffix else out.with_suffix(".png"), img)
                    return 0
                if frame.index > args.frame:  # the reader skipped it
                    raise SourceError(f"--frame {args.frame}: that frame is unreadable (skipped)")
                last = frame.index
            if src.skipped and args.frame < (src.count or 0):  # skipped at the end
                raise SourceError(f"--frame {args.frame}: that frame is unreadable (skipped)")
            raise ConfigError(f"--frame {args.frame}: the source has frames 0..{last}")
        suffix = out.suffix.lower()
        writer = None
        if suffix and suffix not in VIDEO_CODECS:
            raise ConfigError(f"--out {out}: use .mp4, .avi, .mkv, a directory, or --frame N with .png")
        if not suffix:
            try:
                out.mkdir(parents=True, exist_ok=True)
            except OSError as err:
                raise SourceError(f"{out}: cannot create the folder: {err.strerror or err}") from err
        n = 0
        try:
            for frame in progress(src, total=src.count, desc="render"):
                img = _frame_image(frame, args, fixed or smooth(frame))
                if suffix:
                    if writer is None:
                        out.parent.mkdir(parents=True, exist_ok=True)
                        fourcc = cv2.VideoWriter.fourcc(*VIDEO_CODECS[suffix])
                        writer = cv2.VideoWriter(str(out), fourcc, src.fps, (img.shape[1], img.shape[0]))
                        if not writer.isOpened():
                            raise SourceError(f"{out}: cannot open a video writer")
                    writer.write(img)
                else:
                    _write_image(out / f"{frame.index + 1:06d}.png", img)  # source numbering
                n += 1
        finally:
            if writer is not None:
                writer.release()
    print(f"wrote {n} frames to {out}" + (f" ({src.skipped} unreadable, skipped)" if src.skipped else ""))
    return 0
