"""Options every SOURCE-taking command shares, and the progress display."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Iterable, Iterator
from typing import TypeVar

from thermscout.io import UNITS_CHOICES, FrameSource, open_source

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


def open_from_args(args: argparse.Namespace) -> FrameSource:
    return open_source(args.source, fps=args.fps, units=args.units, topic=args.topic)


def progress(items: Iterable[T], *, total: int | None, desc: str, unit: str = "frame") -> Iterator[T]:
    """Wrap ``items`` in a progress bar on stderr (hidden when stderr is not a terminal)."""
    from tqdm import tqdm

    yield from tqdm(
        items, total=total, desc=desc, unit=unit, file=sys.stderr, disable=not sys.stderr.isatty(),
        dynamic_ncols=True,
    )
