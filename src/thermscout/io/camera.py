"""Live cameras (``cam:N``): V4L2/UVC devices such as a PureThermal/Lepton board."""

from __future__ import annotations

import logging
import time
from collections.abc import Iterator
from pathlib import Path

import cv2
import numpy as np

from thermscout.errors import FrameError, SourceError
from thermscout.io.base import FrameSource, RawItem

log = logging.getLogger(__name__)


def parse_camera(spec: str) -> int:
    try:
        return int(spec.split(":", 1)[1])
    except (IndexError, ValueError):
        raise SourceError(f"camera must be cam:N with N a device number, got {spec!r}") from None


class CameraSource(FrameSource):
    """Frames from a V4L2 device; Y16 (16-bit radiometric) is asked for when the device has it."""

    live = True

    def __init__(self, device: int, *, fps: float | None, units: str, on_error: str = "skip",
                 read_timeouts: int = 30) -> None:
        self.device = device
        self.read_timeouts = read_timeouts
        if not Path(f"/dev/video{device}").exists():
            raise SourceError(f"camera cam:{device} not found (/dev/video{device} does not exist)")
        self._cap = cv2.VideoCapture(device, cv2.CAP_V4L2)
        if not self._cap.isOpened():
            raise SourceError(f"camera cam:{device} could not be opened (busy or not a video device)")
        # PureThermal boards give radiometric centikelvin as Y16 when asked for raw frames.
        self._cap.set(cv2.CAP_PROP_FOURCC, cv2.VideoWriter.fourcc(*"Y16 "))
        self._cap.set(cv2.CAP_PROP_CONVERT_RGB, 0)
        dev_fps = self._cap.get(cv2.CAP_PROP_FPS)
        self._t0 = time.monotonic()
        try:
            super().__init__(f"cam:{device}", fps=fps or (dev_fps if dev_fps > 0 else None), units=units,
                             on_error=on_error)
        except BaseException:
            self.close()  # a bad option or no first frame: release the device
            raise

    def _raw(self) -> Iterator[RawItem]:
        misses = 0
        while self._cap.isOpened():
            ok, img = self._cap.read()
            if not ok:
                misses += 1
                if misses >= self.read_timeouts:
                    log.error("cam:%d stopped delivering frames", self.device)
                    return
                yield FrameError(f"cam:{self.device}: frame read failed")
                continue
            misses = 0
            if img.ndim == 3:
                img = cv2.cvtColor(img, cv2.COLOR_BGR2GRAY)
            yield np.ascontiguousarray(img), time.monotonic() - self._t0, {}

    def close(self) -> None:
        cap = getattr(self, "_cap", None)
        if cap is not None:
            cap.release()
