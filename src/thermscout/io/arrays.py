"""Array stacks: ``.npy``/``.npz`` shaped (T, H, W) and multi-page TIFF."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import numpy as np

from thermscout.errors import FrameError, SourceError
from thermscout.io.base import FrameSource, RawItem


class NumpySource(FrameSource):
    """A (T, H, W) array; ``.npy`` is memory-mapped, so a huge recording is not loaded whole.

    ``.npz`` members are decompressed when read, so prefer ``.npy`` for long recordings; the
    array named ``frames`` is used, else the only one.
    """

    def __init__(self, path: Path, *, fps: float | None, units: str, on_error: str = "raise") -> None:
        self.path = path
        try:
            if path.suffix.lower() == ".npz":
                with np.load(path) as z:
                    names = list(z.files)
                    if not names:
                        raise SourceError(f"{path}: empty .npz")
                    key = "frames" if "frames" in names else names[0]
                    if len(names) > 1 and key != "frames":
                        raise SourceError(f"{path}: several arrays {names}; name the frames 'frames'")
                    self.array = z[key]
                    npz_fps = float(z["fps"]) if "fps" in names else None
            else:
                self.array = np.load(path, mmap_mode="r")
                npz_fps = None
        except (OSError, ValueError, EOFError) as err:
            raise SourceError(f"{path}: not a readable NumPy file ({err})") from err
        if self.array.ndim != 3:
            raise SourceError(f"{path}: frames must be shaped (T, H, W), got {self.array.shape}")
        super().__init__(str(path), fps=fps or npz_fps, units=units, count=len(self.array), on_error=on_error)

    def _raw(self) -> Iterator[RawItem]:
        for i in range(len(self.array)):
            yield np.asarray(self.array[i]), i / self.fps, {}


class TiffStackSource(FrameSource):
    """The pages of a (multi-page) TIFF, read one at a time."""

    def __init__(self, path: Path, *, fps: float | None, units: str, on_error: str = "raise") -> None:
        import tifffile

        self.path = path
        try:
            self._tif = tifffile.TiffFile(path)
            pages = len(self._tif.pages)
            series = self._tif.series[0].shape if self._tif.series else ()
        except Exception as err:  # tifffile raises many types for damaged files
            raise SourceError(f"{path}: not a readable TIFF ({err})") from err
        # a single page may hold a (T, H, W) stack written as one 3-D image
        self._stacked = pages == 1 and len(series) == 3
        count = series[0] if self._stacked else pages
        if not count:
            self._tif.close()
            raise SourceError(f"{path}: not a readable TIFF (no image pages)")
        super().__init__(str(path), fps=fps, units=units, count=count, on_error=on_error)

    def _raw(self) -> Iterator[RawItem]:
        if self._stacked:
            import tifffile

            try:
                stack = tifffile.memmap(self.path, mode="r")
            except ValueError:  # compressed or tiled: not mappable
                stack = self._tif.asarray()
            for i in range(len(stack)):
                yield np.asarray(stack[i]), i / self.fps, {}
            return
        for i, page in enumerate(self._tif.pages):
            try:
                img = page.asarray()
            except Exception as err:  # a damaged page: report it, keep the rest
                yield FrameError(f"{self.path.name} page {i}: unreadable ({err})")
                continue
            yield img, i / self.fps, {}

    def close(self) -> None:
        tif = getattr(self, "_tif", None)
        if tif is not None:
            tif.close()
