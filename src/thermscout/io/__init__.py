"""Frame sources: one entry point, :func:`open_source`, for every kind of recording or device.

The spec picks the reader: ``cam:N`` a live camera; a directory of images (or a ROS 2 bag
directory); ``.npy``/``.npz`` arrays; ``.tif`` stacks; FLIR radiometric ``.jpg``; other images;
video files; ROS ``.bag``/``.db3``/``.mcap`` bags.
"""

from __future__ import annotations

from pathlib import Path

from thermscout.errors import SourceError, ThermscoutError
from thermscout.io.arrays import NumpySource, TiffStackSource
from thermscout.io.base import DEFAULT_FPS, FrameSource
from thermscout.io.camera import CameraSource, parse_camera
from thermscout.io.flir import FlirJpegSource, is_flir_jpeg
from thermscout.io.images import IMAGE_SUFFIXES, ImageDirSource, ImageFileSource, natural_key, write_frames
from thermscout.io.rosbag import BAG_SUFFIXES, RosbagSource, image_to_array
from thermscout.io.units import UNITS_CHOICES
from thermscout.io.video import VIDEO_SUFFIXES, VideoSource
from thermscout.types import PlanckCalib

__all__ = [
    "DEFAULT_FPS",
    "UNITS_CHOICES",
    "FrameSource",
    "image_to_array",
    "open_source",
    "write_frames",
]


def open_source(
    spec: str | Path,
    *,
    fps: float | None = None,
    units: str = "auto",
    topic: str | None = None,
    on_error: str = "raise",
    calib: PlanckCalib | None = None,
) -> FrameSource:
    """Open ``spec`` as a lazy stream of frames.

    ``units`` says what pixel values mean (see ``thermscout.io.units``); ``topic`` picks a bag's
    image topic; ``on_error="skip"`` logs and skips unreadable frames instead of raising;
    ``calib``: the Planck constants for raw counts that do not carry their own.
    """
    try:
        src = _open(spec, fps=fps, units=units, topic=topic, on_error=on_error)
        if calib is not None:
            src.set_calib(calib)
        return src
    except ThermscoutError:
        raise
    except OSError as err:  # e.g. a folder or file we may not read
        raise SourceError(f"{spec}: {err.strerror or err}") from err


def _open(spec: str | Path, *, fps: float | None, units: str, topic: str | None, on_error: str) -> FrameSource:
    text = str(spec)
    if text.startswith("cam:"):
        return CameraSource(parse_camera(text), fps=fps, units=units)
    path = Path(text)
    if not path.exists():
        raise SourceError(f"{path}: no such file or directory")
    kw = {"fps": fps, "units": units, "on_error": on_error}
    if path.is_dir():
        if (path / "metadata.yaml").exists():
            return RosbagSource(path, topic=topic, **kw)
        flir = sorted((p for p in path.iterdir() if p.suffix.lower() in (".jpg", ".jpeg")), key=lambda p: natural_key(p.name))
        if flir and units in ("auto", "kelvin") and is_flir_jpeg(flir[0]):
            return FlirJpegSource(flir, **kw)
        return ImageDirSource(path, **kw)
    if path.stat().st_size == 0:
        raise SourceError(f"{path}: empty file")
    suffix = path.suffix.lower()
    if suffix in BAG_SUFFIXES:
        return RosbagSource(path, topic=topic, **kw)
    if suffix in (".npy", ".npz"):
        return NumpySource(path, **kw)
    if suffix in (".tif", ".tiff"):
        return TiffStackSource(path, **kw)
    if suffix in (".jpg", ".jpeg") and units in ("auto", "kelvin") and is_flir_jpeg(path):
        return FlirJpegSource([path], **kw)
    if suffix in IMAGE_SUFFIXES:
        return ImageFileSource(path, **kw)
    if suffix in VIDEO_SUFFIXES:
        return VideoSource(path, **kw)
    raise SourceError(f"{path}: unknown kind of source (suffix {suffix or 'none'})")
