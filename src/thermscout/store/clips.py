"""Clip recorder: a false-colour clip around each alarm, with a pre- and a post-buffer.

Frames are kept as cheap items (whatever ``render`` turns into a BGR image) in a ring buffer and
rendered only when a clip needs them, so a scan without alarms pays nothing. Rendering and encoding
run in one writer thread, off the caller's per-frame path (an alarm's 2 s pre-buffer is ~60
renders), so ``render`` must only read its item. A clip is written to ``<name>.part.avi`` and
renamed to ``<name>.avi`` when it is complete, so a killed scan loses at most the clip in progress
(the alarm row is already committed). Alarms close together share one clip (``joinable``), so a
crowd costs one encoder, not one per alarm.
"""

from __future__ import annotations

import logging
import os
import queue
import threading
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from thermscout.errors import ConfigError
from thermscout.store.errors import StoreError

log = logging.getLogger("thermscout.store.clips")

CLIP_SUFFIX = ".avi"
PART_SUFFIX = ".part.avi"
_NOTHING = object()


@dataclass
class _Clip:
    name: str
    remaining: int  # post-buffer frames still to write
    written: int = 0


class ClipRecorder:
    """Record ``pre_s`` seconds before and ``post_s`` seconds after each :meth:`start`.

    ``render(item) -> BGR uint8`` turns a pushed item into a picture; all pictures of one
    recorder must have the same size.
    """

    def __init__(
        self,
        clip_dir: str | Path,
        *,
        fps: float,
        render: Callable[[Any], np.ndarray],
        pre_s: float = 2.0,
        post_s: float = 4.0,
        fourcc: str = "MJPG",
        max_queue: int = 256,
        max_clip_s: float = 30.0,
    ) -> None:
        if fps <= 0:
            raise ConfigError(f"fps must be positive, got {fps}")
        if pre_s < 0 or post_s < 0:
            raise ConfigError("pre_s and post_s must not be negative")
        self.clip_dir = Path(clip_dir)
        self.fps = float(fps)
        self.render = render
        self.pre_frames = int(round(pre_s * fps))
        self.post_frames = max(1, int(round(post_s * fps)))
        self.max_clip_frames = max(self.pre_frames + self.post_frames, int(round(max_clip_s * fps)))
        self.fourcc = fourcc
        self._buffer: deque[Any] = deque(maxlen=max(1, self.pre_frames))
        self._active: list[_Clip] = []
        self._queue: queue.Queue[tuple[str, str, Any]] = queue.Queue(maxsize=max_queue)
        self._thread: threading.Thread | None = None
        self._errors: list[str] = []
        self.finished: list[Path] = []
        self._closed = False

    # -- writer thread -------------------------------------------------------------------------
    def _ensure_thread(self) -> None:
        if self._thread is None:
            try:
                self.clip_dir.mkdir(parents=True, exist_ok=True)
            except OSError as err:
                raise StoreError(f"cannot create the clip directory {self.clip_dir}: {err}") from err
            self._thread = threading.Thread(target=self._writer, name="thermscout-clips", daemon=True)
            self._thread.start()

    def _writer(self) -> None:
        writers: dict[str, cv2.VideoWriter] = {}
        broken: set[str] = set()  # clips that failed: their later frames are dropped, not restarted
        last_item: Any = _NOTHING  # clips recording together get the same item: render it once
        last_img: np.ndarray | None = None
        while True:
            op, name, payload = self._queue.get()
            if op == "stop":
                for vw in writers.values():  # clips never closed: release, leave them as .part
                    vw.release()
                break
            part = self.clip_dir / f"{name}{PART_SUFFIX}"
            if name in broken:
                continue
            try:
                if op == "frame":
                    if payload is not last_item:
                        last_item = _NOTHING
                        last_img = self.render(payload)
                        last_item = payload
                    payload = last_img
                    vw = writers.get(name)
                    if vw is None:
                        h, w = payload.shape[:2]
                        vw = cv2.VideoWriter(str(part), cv2.VideoWriter_fourcc(*self.fourcc), self.fps, (w, h))
                        if not vw.isOpened():
                            raise StoreError(f"cannot write clip {part} ({self.fourcc})")
                        writers[name] = vw
                    vw.write(payload)
                elif op == "close":
                    vw = writers.pop(name, None)
                    if vw is not None:
                        vw.release()
                        final = self.clip_dir / f"{name}{CLIP_SUFFIX}"
                        os.replace(part, final)
                        self.finished.append(final)
            except Exception as err:  # OSError, cv2.error, or a render failure: this clip only
                failed = writers.pop(name, None)
                if failed is not None:
                    failed.release()
                broken.add(name)
                self._errors.append(f"{name}: {err}")
                log.warning("clip %s not written: %s", name, err)

    # -- public --------------------------------------------------------------------------------
    def push(self, item: Any) -> None:
        """Add one frame's item; feeds every clip in progress."""
        if self._closed:
            return
        if self._active:
            for clip in self._active:
                self._queue.put(("frame", clip.name, item))
                clip.remaining -= 1
                clip.written += 1
            for clip in [c for c in self._active if c.remaining <= 0]:
                self._queue.put(("close", clip.name, None))
            self._active = [c for c in self._active if c.remaining > 0]
        if self.pre_frames:
            self._buffer.append(item)

    def joinable(self) -> str | None:
        """The clip in progress that a new alarm can extend (one encoder at a time, however many
        alarms come close together), or None when a new clip must start."""
        for clip in self._active:
            if clip.written + self.post_frames <= self.max_clip_frames:
                return clip.name
        return None

    def start(self, name: str) -> str:
        """Begin a clip named ``name`` with the pre-buffer, or, if ``name`` is in progress, extend
        it to cover ``post_s`` from now; returns its final file name."""
        if self._closed:
            raise StoreError("the clip recorder is closed")
        for clip in self._active:
            if clip.name == name:
                clip.remaining = max(clip.remaining, self.post_frames)
                return f"{name}{CLIP_SUFFIX}"
        self._ensure_thread()
        for item in self._buffer:
            self._queue.put(("frame", name, item))
        self._active.append(_Clip(name, self.post_frames, len(self._buffer)))
        return f"{name}{CLIP_SUFFIX}"

    @property
    def recording(self) -> bool:
        return bool(self._active)

    @property
    def errors(self) -> list[str]:
        return list(self._errors)

    def close(self) -> None:
        """Finish clips in progress (with what post-buffer they have) and stop the writer."""
        if self._closed:
            return
        self._closed = True
        if self._thread is None:
            return
        for clip in self._active:
            self._queue.put(("close", clip.name, None))
        self._active = []
        self._queue.put(("stop", "", None))
        self._thread.join()
        self._buffer.clear()
