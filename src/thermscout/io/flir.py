"""FLIR radiometric JPEGs (with the FLIR APP1 segment), decoded to kelvin by ``flyr``."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import numpy as np

from thermscout.errors import FrameError, SourceError
from thermscout.io.base import FrameSource, RawItem


def is_flir_jpeg(path: Path) -> bool:
    """True when the JPEG carries FLIR's radiometric APP1 block."""
    try:
        with path.open("rb") as f:
            head = f.read(65536)
    except OSError:
        return False
    return head[:2] == b"\xff\xd8" and b"FLIR\x00" in head


def read_flir_kelvin(path: Path) -> np.ndarray:
    try:
        import flyr
    except ImportError as err:
        raise SourceError("FLIR JPEGs need the 'flir' extra: pip install 'thermscout[flir]'") from err
    try:
        thermogram = flyr.unpack(str(path))
        kelvin = np.asarray(thermogram.kelvin, dtype=np.float32)
    except Exception as err:  # flyr raises many types for damaged files
        raise FrameError(f"{path.name}: unreadable FLIR radiometric data ({err})") from err
    return kelvin


class FlirJpegSource(FrameSource):
    """One or more FLIR radiometric JPEGs, yielding kelvin frames."""

    def __init__(self, paths: list[Path], *, fps: float | None, units: str = "kelvin", on_error: str = "raise") -> None:
        if not paths:
            raise SourceError("no FLIR JPEG files")
        self.paths = paths
        if units not in ("auto", "kelvin"):
            raise SourceError(f"FLIR radiometric JPEGs are read as kelvin, not {units}")
        super().__init__(str(paths[0].parent if len(paths) > 1 else paths[0]), fps=fps, units="kelvin",
                         count=len(paths), on_error=on_error)

    def _raw(self) -> Iterator[RawItem]:
        for i, path in enumerate(self.paths):
            try:
                yield read_flir_kelvin(path), i / self.fps, {"file": path.name}
            except FrameError as err:
                yield err
