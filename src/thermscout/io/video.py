"""8-bit video files (AVI, MP4, MKV, …) through OpenCV."""

from __future__ import annotations

import logging
from collections.abc import Iterator
from pathlib import Path

import cv2

from thermscout.errors import SourceError
from thermscout.io.base import FrameSource, RawItem

log = logging.getLogger(__name__)

VIDEO_SUFFIXES = (".avi", ".mp4", ".mkv", ".mov", ".m4v", ".webm", ".mpg", ".mpeg", ".wmv", ".ts")


class VideoSource(FrameSource):
    """Frames of a video file as 8-bit grey levels, timed by the file's frame rate."""

    def __init__(self, path: Path, *, fps: float | None, units: str, on_error: str = "raise") -> None:
        self.path = path
        if path.stat().st_size == 0:
            raise SourceError(f"{path}: empty file")
        cap = self._open()
        file_fps = cap.get(cv2.CAP_PROP_FPS)
        count = int(cap.get(cv2.CAP_PROP_FRAME_COUNT))
        cap.release()
        good_fps = file_fps if 0 < file_fps < 1000 else None
        super().__init__(
            str(path), fps=fps or good_fps, units=units, count=count if count > 0 else None, on_error=on_error
        )

    def _open(self) -> cv2.VideoCapture:
        cap = cv2.VideoCapture(str(self.path))
        if not cap.isOpened():
            raise SourceError(f"{self.path}: not a readable video (corrupt or unknown codec)")
        return cap

    def _raw(self) -> Iterator[RawItem]:
        cap = self._open()
        try:
            i = 0
            while True:
                ok, img = cap.read()
                if not ok:
                    break
                if img.ndim == 3:
                    img = cv2.cvtColor(img, cv2.COLOR_BGR2GRAY)
                yield img, i / self.fps, {}
                i += 1
            if self.count is not None and i < self.count:
                log.warning("%s: video ended after %d of %d frames (truncated?)", self.path, i, self.count)
        finally:
            cap.release()
