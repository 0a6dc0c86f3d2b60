"""Alarm clips from the output folder: safe paths and a browser-playable form.

The scan pipeline writes MJPEG ``.avi`` clips, which browsers do not play; the page gets the
clip as its JPEG frames in one response and plays them on a canvas (no codec, no transcode).
"""

from __future__ import annotations

import json
import os
import struct
import threading
from collections import OrderedDict
from pathlib import Path

import cv2
import numpy as np

from thermscout.web.view import encode_jpeg

CLIP_SUFFIXES = (".avi", ".mp4", ".webm", ".mkv", ".mov", ".gif", ".png", ".jpg", ".jpeg")


class PathEscape(ValueError):
    """A requested path is not a file inside the output folder."""


class ClipError(ValueError):
    """A clip file exists but holds no readable frame."""


def safe_path(root: Path, relative: str) -> Path:
    """``root / relative`` if it is an existing media file inside ``root`` (symlinks resolved).

    Raises :class:`PathEscape` for absolute paths, ``..``, NUL bytes, other suffixes, missing
    files, and anything whose real path leaves ``root``.
    """
    if not relative or "\x00" in relative or "\\" in relative:
        raise PathEscape("bad clip path")
    rel = Path(relative)
    if rel.is_absolute() or ".." in rel.parts:
        raise PathEscape("clip path must stay inside the output folder")
    if rel.suffix.lower() not in CLIP_SUFFIXES:
        raise PathEscape(f"not a clip: {rel.suffix or 'no suffix'}")
    real_root = Path(os.path.realpath(root))
    real = Path(os.path.realpath(real_root / rel))
    if real_root not in real.parents:
        raise PathEscape("clip path must stay inside the output folder")
    if not real.is_file():
        raise PathEscape("no such clip")
    return real


def clip_relative(root: Path | None, clip: str | None) -> str | None:
    """The clip path of an alarm as a path relative to ``root`` (None when outside or absent)."""
    if not clip or root is None:
        return None
    path = Path(clip)
    if not path.is_absolute():
        return path.as_posix()
    try:
        return Path(os.path.realpath(path)).relative_to(os.path.realpath(root)).as_posix()
    except ValueError:
        return None


class ClipCache:
    """Clips decoded to JPEG frame packs, the last few kept in memory (keyed by path and mtime)."""

    def __init__(self, size: int = 4, max_frames: int = 3000) -> None:
        self._size = size
        self._max_frames = max_frames
        self._packs: OrderedDict[tuple[str, float], bytes] = OrderedDict()
        self._lock = threading.Lock()

    def pack(self, path: Path) -> bytes:
        key = (str(path), path.stat().st_mtime)
        with self._lock:
            data = self._packs.get(key)
            if data is not None:
                self._packs.move_to_end(key)
                return data
        data = read_clip_pack(path, max_frames=self._max_frames)
        with self._lock:
            self._packs[key] = data
            while len(self._packs) > self._size:
                self._packs.popitem(last=False)
        return data


def read_clip_pack(path: Path, *, max_frames: int = 3000) -> bytes:
    """``uint32 header length, JSON {fps, n, w, h, sizes}, JPEG frames`` of a video or image."""
    frames: list[bytes] = []
    fps = 0.0
    if path.suffix.lower() in (".png", ".jpg", ".jpeg"):
        img = cv2.imread(str(path), cv2.IMREAD_COLOR)
        if img is not None:
            frames.append(encode_jpeg(img))
    else:
        cap = cv2.VideoCapture(str(path))
        try:
            fps = float(cap.get(cv2.CAP_PROP_FPS) or 0.0)
            while len(frames) < max_frames:
                ok, img = cap.read()
                if not ok:
                    break
                frames.append(encode_jpeg(img))
        finally:
            cap.release()
    if not frames:
        raise ClipError(f"{path.name}: no frames could be read")
    h, w = cv2.imdecode(np.frombuffer(frames[0], np.uint8), cv2.IMREAD_COLOR).shape[:2]
    head = json.dumps({"fps": fps if fps > 0 else 10.0, "n": len(frames), "w": w, "h": h,
                       "sizes": [len(f) for f in frames]}).encode()
    return struct.pack(">I", len(head)) + head + b"".join(frames)
