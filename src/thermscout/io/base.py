"""The frame-source protocol shared by every reader.

A reader implements ``_raw()``: a generator of ``(array, t_s, meta)`` tuples, or of an exception
instance for a frame it could not read (a generator that raised would end the whole stream).
The base class turns raw arrays into ``Frame`` objects in one set of units, checks sizes, and
either raises on a bad frame or logs and skips it (``on_error="skip"``, used by long scans).
"""

from __future__ import annotations

import dataclasses
import logging
from abc import ABC, abstractmethod
from collections.abc import Iterator
from types import TracebackType
from typing import Any

import numpy as np

from thermscout.errors import FrameError, SourceError, ThermscoutError
from thermscout.io.units import UnitsResolver
from thermscout.types import Frame, PlanckCalib, Units

log = logging.getLogger(__name__)

DEFAULT_FPS = 30.0
# With on_error="skip", this many unreadable frames before the first good one end the opening:
# wrong --units, or a file that is not what it claims to be.
PEEK_LIMIT = 10
RawItem = tuple[np.ndarray, float, dict[str, Any]] | Exception


class FrameSource(ABC):
    """An iterable of ``Frame`` objects read lazily from one recording or device."""

    live: bool = False

    def __init__(
        self,
        name: str,
        *,
        fps: float | None,
        units: str = "auto",
        calib: PlanckCalib | None = None,
        count: int | None = None,
        on_error: str = "raise",
    ) -> None:
        if on_error not in ("raise", "skip"):
            raise ValueError(f"on_error must be 'raise' or 'skip', got {on_error!r}")
        if fps is not None and not fps > 0:
            raise SourceError(f"--fps must be positive, got {fps}")
        self.name = name
        self.fps = float(fps) if fps else DEFAULT_FPS
        self.count = count
        self.on_error = on_error
        self.skipped = 0
        self._resolver = UnitsResolver(units, calib)
        self._first: Frame | None = None
        self._pending: Iterator[RawItem] | None = None
        self._peek()

    # readers implement these
    @abstractmethod
    def _raw(self) -> Iterator[RawItem]: ...

    def close(self) -> None:
        """Release files or devices (readers override when they hold any)."""

    # public
    @property
    def units(self) -> Units:
        assert self._first is not None
        return self._first.units

    def set_calib(self, calib: PlanckCalib) -> None:
        """Read raw counts with these Planck constants (a camera's own, when its stream lacks them)."""
        self._resolver.calib = calib
        if self._first is not None and self._first.units is Units.COUNTS:
            self._first = dataclasses.replace(self._first, calib=calib)

    def require_temperatures(self) -> None:
        """A ``SourceError``, once, when the frames are raw counts without Planck constants (rather
        than a skipped frame each): they cannot be read as temperatures."""
        assert self._first is not None
        if self._first.units is Units.COUNTS and self._first.calib is None:
            raise SourceError(
                f"{self.name}: raw sensor counts without Planck constants cannot be read as temperatures; "
                "give the camera's constants (--planck R1,R2,B,F,O), stream its temperature-linear format "
                "(--units centikelvin or decikelvin), or use FLIR radiometric JPEGs, which carry them")

    @property
    def size(self) -> tuple[int, int] | None:
        if self._first is None:
            return None
        h, w = self._first.shape
        return (w, h)

    def __iter__(self) -> Iterator[Frame]:
        if self._pending is not None and self._first is not None:
            raw, first = self._pending, self._first
            self._pending = None
            yield first
        else:
            raw, first = self._raw(), None
        index = first.index + 1 if first is not None else 0  # the peek may have skipped bad frames
        shape = self._first.shape if self._first is not None else None
        for item in raw:
            frame = self._to_frame(item, index, shape)
            index += 1
            if frame is not None:
                yield frame

    def __enter__(self) -> FrameSource:
        return self

    def __exit__(
        self, exc_type: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> None:
        self.close()

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.name!r}, fps={self.fps}, count={self.count})"

    # internals
    def _peek(self) -> None:
        """Read the first good frame now, so units and size are known at open time."""
        self._pending = iter(self._raw())
        first_err: ThermscoutError | None = None
        held: list[str] = []  # warnings for the frames skipped here, logged once a good one comes
        for index, item in enumerate(self._pending):
            try:
                self._first = self._to_frame(item, index, None, raise_always=True)
                for msg in held:
                    log.warning("%s", msg)
                return
            except ThermscoutError as err:
                if self.on_error == "raise":
                    self.close()
                    raise SourceError(f"{self.name}: first frame unreadable: {err}") from err
                first_err = first_err or err
                self.skipped += 1
                if self.skipped >= PEEK_LIMIT:  # that many in a row, none good: the source, not a frame
                    self.close()
                    raise SourceError(f"{self.name}: the first {self.skipped} frames are unreadable: {first_err}") from err
                held.append(f"{self.name}: skipped frame {index}: {err}")
        self.close()
        if first_err is not None:
            raise SourceError(f"{self.name}: no readable frame ({self.skipped} unreadable): {first_err}")
        raise SourceError(f"{self.name}: no frames")

    def _to_frame(
        self, item: RawItem, index: int, shape: tuple[int, int] | None, *, raise_always: bool = False
    ) -> Frame | None:
        try:
            if isinstance(item, Exception):
                raise item
            array, t_s, meta = item
            frame = self._resolver.frame(array, t_s, index, meta)
            if shape is not None and frame.shape != shape:
                raise FrameError(
                    f"frame {index} is {frame.shape[1]}x{frame.shape[0]}, "
                    f"the source's frames are {shape[1]}x{shape[0]}"
                )
            return frame
        except ThermscoutError as err:
            if self.on_error == "raise" or raise_always:
                if isinstance(err, FrameError | SourceError):
                    raise
                raise FrameError(str(err)) from err
            self.skipped += 1
            log.warning("%s: skipped frame %d: %s", self.name, index, err)
            return None
