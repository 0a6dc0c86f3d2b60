"""Directories of frame images (PNG/TIFF/BMP/JPEG, 8- or 16-bit) and single images."""

from __future__ import annotations

import json
import logging
import re
from collections.abc import Iterable, Iterator
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from thermscout.errors import FrameError, SourceError
from thermscout.io.base import FrameSource, RawItem
from thermscout.types import PlanckCalib

log = logging.getLogger(__name__)

IMAGE_SUFFIXES = (".png", ".tif", ".tiff", ".bmp", ".jpg", ".jpeg")
SIDECAR = "thermscout.json"


def natural_key(name: str) -> list[Any]:
    """Sort key putting frame2 before frame10."""
    return [int(part) if part.isdigit() else part.lower() for part in re.split(r"(\d+)", name)]


def read_image(path: Path) -> np.ndarray:
    """One image file as a 2-D array (colour images become grey)."""
    if path.suffix.lower() in (".tif", ".tiff"):
        import tifffile

        try:
            img = tifffile.imread(path, key=0)
        except Exception as err:  # tifffile raises many types for damaged files
            raise FrameError(f"{path.name}: unreadable TIFF ({err})") from err
    else:
        img = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
        if img is None:
            raise FrameError(f"{path.name}: unreadable or truncated image")
    if img.ndim == 3:
        if img.shape[2] == 4:
            img = img[:, :, :3]
        img = cv2.cvtColor(img, cv2.COLOR_BGR2GRAY)
    return np.ascontiguousarray(img)


def read_sidecar(folder: Path) -> dict[str, Any]:
    path = folder / SIDECAR
    if not path.is_file():
        return {}
    try:
        meta = json.loads(path.read_text())
    except (OSError, ValueError) as err:
        raise SourceError(f"{path}: unreadable sidecar ({err})") from err
    if not isinstance(meta, dict):
        raise SourceError(f"{path}: sidecar must be a JSON object")
    return meta


def calib_from(meta: dict[str, Any]) -> PlanckCalib | None:
    c = meta.get("calib")
    if not c:
        return None
    try:
        return PlanckCalib(**{k: float(c[k]) for k in ("r1", "r2", "b", "f", "o")})
    except (KeyError, TypeError, ValueError) as err:
        raise SourceError(f"sidecar calib needs r1, r2, b, f, o: {err}") from err


class ImageDirSource(FrameSource):
    """Frames from the image files of a folder, in natural file-name order."""

    def __init__(self, folder: Path, *, fps: float | None, units: str, on_error: str = "raise") -> None:
        if not folder.is_dir():
            raise SourceError(f"{folder}: not a directory")
        self.paths = sorted(
            (p for p in folder.iterdir() if p.suffix.lower() in IMAGE_SUFFIXES and p.is_file()),
            key=lambda p: natural_key(p.name),
        )
        if not self.paths:
            raise SourceError(f"{folder}: no frame images (png, tif, bmp, jpg)")
        meta = read_sidecar(folder)
        if units == "auto" and meta.get("units"):
            units = str(meta["units"])
        super().__init__(
            str(folder),
            fps=fps or meta.get("fps"),
            units=units,
            calib=calib_from(meta),
            count=len(self.paths),
            on_error=on_error,
        )

    def _raw(self) -> Iterator[RawItem]:
        for i, path in enumerate(self.paths):
            try:
                img = read_image(path)
            except FrameError as err:
                yield err
                continue
            yield img, i / self.fps, {"file": path.name}


class ImageFileSource(FrameSource):
    """A single image file as a one-frame source."""

    def __init__(self, path: Path, *, fps: float | None, units: str, on_error: str = "raise") -> None:
        self.path = path
        super().__init__(str(path), fps=fps, units=units, count=1, on_error=on_error)

    def _raw(self) -> Iterator[RawItem]:
        try:
            yield read_image(self.path), 0.0, {"file": self.path.name}
        except FrameError as err:
            yield err


def write_frames(
    out_dir: str | Path,
    arrays: Iterable[np.ndarray],
    *,
    fps: float,
    units: str,
    calib: PlanckCalib | None = None,
    start: int = 1,
) -> int:
    """Write numbered PNGs (``000001.png`` …) and the ``thermscout.json`` sidecar.

    ``units`` is what the integers mean (``agc`` uint8, ``centikelvin``/``counts`` uint16); float
    ``kelvin`` frames are written as 32-bit TIFFs. Returns the number of frames written.
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    want = {"agc": np.uint8, "centikelvin": np.uint16, "decikelvin": np.uint16, "counts": np.uint16}
    n = 0
    for n, arr in enumerate(arrays, start=1):
        if units == "kelvin":
            import tifffile

            tifffile.imwrite(out / f"{n + start - 1:06d}.tif", np.asarray(arr, dtype=np.float32))
            continue
        if units not in want:
            raise SourceError(f"cannot write frames in units {units!r}")
        if arr.dtype != want[units]:
            raise FrameError(f"{units} frames must be {np.dtype(want[units])}, got {arr.dtype}")
        if not cv2.imwrite(str(out / f"{n + start - 1:06d}.png"), arr):
            raise SourceError(f"{out}: could not write frame {n}")
    meta: dict[str, Any] = {"fps": fps, "units": units}
    if calib is not None:
        meta["calib"] = {"r1": calib.r1, "r2": calib.r2, "b": calib.b, "f": calib.f, "o": calib.o}
    (out / SIDECAR).write_text(json.dumps(meta, indent=1))
    return n
