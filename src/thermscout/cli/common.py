"""Options every SOURCE-taking command shares, and the progress display."""

from __future__ import annotations

import argparse
import math
import signal
import sys
import threading
from collections.abc import Iterable, Iterator
from types import FrameType
from typing import Any, TypeVar

from thermscout.errors import ConfigError
from thermscout.io import UNITS_CHOICES, FrameSource, open_source
from thermscout.types import PlanckCalib

T = TypeVar("T")


def source_parent() -> argparse.ArgumentParser:
    """A parent parser adding SOURCE, --fps, --units and --topic."""
    p = argparse.ArgumentParser(add_help=False)
    p.add_argument(
        "source",
        metavar="SOURCE",
        help="frames: a directory, video, .tif/.npy/.npz, FLIR .jpg, ROS .bag/.db3/.mcap, or cam:N",
    )
    add_source_options(p)
    return p


def add_source_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--fps", type=float, default=None, help="frame rate where the source has none (default 30)")
    p.add_argument("--units", choices=UNITS_CHOICES, default="auto", help="what the pixel values mean")
    p.add_argument("--topic", default=None, help="sensor_msgs/Image topic of a bag (auto when one)")
    p.add_argument("--planck", metavar="R1,R2,B,F,O", default=None,
                   help="the camera's Planck constants, for raw counts that do not carry them "
                        "(T = B / ln(R1 / (R2 (S + O)) + F))")


def calib_from_args(args: argparse.Namespace) -> PlanckCalib | None:
    """The ``PlanckCalib`` of ``--planck`` (None without it)."""
    text = getattr(args, "planck", None)
    if text is None:
        return None
    try:
        r1, r2, b, f, o = (float(v) for v in text.split(","))
    except ValueError as err:
        raise ConfigError(f"--planck wants five numbers R1,R2,B,F,O, got {text!r}") from err
    if not all(math.isfinite(v) for v in (r1, r2, b, f, o)) or r1 <= 0 or r2 <= 0 or b <= 0:
        raise ConfigError(f"--planck: R1, R2 and B must be positive and all finite, got {text!r}")
    return PlanckCalib(r1=r1, r2=r2, b=b, f=f, o=o)


def open_from_args(args: argparse.Namespace) -> FrameSource:
    """The source of ``args``.  Unreadable frames (corrupt, truncated, another size, NaN) are
    logged and skipped, counted in ``source.skipped``: a command never stops for one frame."""
    return open_source(args.source, fps=args.fps, units=args.units, topic=args.topic, on_error="skip",
                       calib=calib_from_args(args))


def add_pose_args(p: argparse.ArgumentParser) -> None:
    """--focal-px, --camera-height, --pitch: the camera's pose over flat ground (a scale prior)."""
    p.add_argument("--focal-px", type=float, default=None,
                   help="focal length in pixels: with a camera pose, a scale prior (blobs of a size no "
                        "person could have where they stand score under 0.5)")
    p.add_argument("--camera-height", type=float, default=None, metavar="M", help="camera height over flat ground, metres")
    p.add_argument("--pitch", type=float, default=None, metavar="DEG", help="camera tilt below the horizon (90 = straight down)")


def ground_from_args(args: argparse.Namespace) -> Any:
    """The constant GroundView of ``add_pose_args`` (None without one).  A command with
    ``--poses`` (per-image poses) may give --focal-px without a constant pose."""
    from thermscout.detect import GroundView

    pose = args.camera_height is not None or args.pitch is not None
    per_image = bool(getattr(args, "poses", None))
    if pose and (args.camera_height is None or args.pitch is None):
        raise ConfigError("give --camera-height and --pitch together")
    if (pose or per_image) and args.focal_px is None:
        raise ConfigError("a camera pose (--camera-height/--pitch or --poses) needs --focal-px")
    if args.focal_px is not None and not (pose or per_image):
        raise ConfigError("--focal-px needs a camera pose: --camera-height and --pitch"
                          + (", or --poses" if hasattr(args, "poses") else ""))
    return GroundView(args.camera_height, args.pitch, args.focal_px) if pose else None


def progress(items: Iterable[T], *, total: int | None, desc: str, unit: str = "frame") -> Iterator[T]:
    """Wrap ``items`` in a progress bar on stderr (hidden when stderr is not a terminal)."""
    from tqdm import tqdm

    yield from tqdm(
        items, total=total, desc=desc, unit=unit, file=sys.stderr, disable=not sys.stderr.isatty(),
        dynamic_ncols=True,
    )


class StopSignals:
    """Context manager: SIGINT / SIGTERM set ``event`` (``why`` names the signal), so a loop can
    finish cleanly at its next step; a second Ctrl-C raises KeyboardInterrupt at once.

    Outside the main thread (where Python cannot catch signals) only callers set ``event``.
    """

    def __init__(self) -> None:
        self.event = threading.Event()
        self.why = ""
        self._old: dict[int, Any] = {}

    def __enter__(self) -> StopSignals:
        if threading.current_thread() is threading.main_thread():
            for sig in (signal.SIGINT, signal.SIGTERM):
                self._old[sig] = signal.signal(sig, self._handle)
        return self

    def _handle(self, signum: int, _frame: FrameType | None) -> None:
        if self.event.is_set() and signum == signal.SIGINT:
            raise KeyboardInterrupt
        self.why = signal.Signals(signum).name
        self.event.set()

    def __exit__(self, *exc: Any) -> None:
        for sig, handler in self._old.items():
            signal.signal(sig, handler)
        self._old.clear()
