"""Per-frame display data: kelvin image, colour span, hottest point, boxes, encoded images.

Computed once per published frame in the server thread (never in the pipeline thread) and
shared by every client; the JPEG is encoded once per palette in use.
"""

from __future__ import annotations

import json
import struct
import threading
from collections import OrderedDict
from dataclasses import dataclass, field
from typing import Any

import cv2
import numpy as np

from thermscout.radiometry import ZERO_C_K, robust_span_k, to_display8, to_kelvin
from thermscout.radiometry.palette import lut, render_frame
from thermscout.types import Frame, Units
from thermscout.web.state import Published, clean_json

JPEG_QUALITY = 85


@dataclass(eq=False)
class FrameView:
    """Display data of one published frame."""

    pub: Published
    temp_k: np.ndarray | None  # (H, W) kelvin, None for AGC frames
    span_k: tuple[float, float] | None
    hot: dict[str, Any] | None
    boxes: list[dict[str, Any]]
    img8: np.ndarray
    _jpeg: dict[str, bytes] = field(default_factory=dict)
    _lock: threading.Lock = field(default_factory=threading.Lock)

    @property
    def width(self) -> int:
        return int(self.img8.shape[1])

    @property
    def height(self) -> int:
        return int(self.img8.shape[0])

    def jpeg(self, palette: str) -> bytes:
        with self._lock:
            data = self._jpeg.get(palette)
        if data is None:
            ok, buf = cv2.imencode(".jpg", colorize_fast(self.img8, palette), [cv2.IMWRITE_JPEG_QUALITY, JPEG_QUALITY])
            if not ok:  # pragma: no cover - OpenCV encodes any BGR uint8 image
                raise RuntimeError("JPEG encoding failed")
            data = buf.tobytes()
            with self._lock:
                self._jpeg[palette] = data
        return data

    def probe(self, xy: tuple[int, int] | None, box: tuple[int, int, int, int] | None) -> dict[str, Any]:
        """Temperature at ``xy`` and min/mean/max in ``box`` (°C; AGC levels for AGC frames)."""
        out: dict[str, Any] = {"seq": self.pub.seq}
        if xy is not None:
            x, y = xy
            if 0 <= x < self.width and 0 <= y < self.height:
                out["x"], out["y"] = x, y
                if self.temp_k is not None:
                    out["temp_c"] = round(float(self.temp_k[y, x]) - ZERO_C_K, 3)
                else:
                    out["level"] = int(self.img8[y, x])
        if box is not None:
            stats = box_stats_c(self, box)
            if stats is not None:
                out["box"] = stats
        return out


def colorize_fast(img8: np.ndarray, palette: str) -> np.ndarray:
    """``palette.colorize`` through ``cv2.LUT`` (identical output, ~2x faster than NumPy indexing)."""
    return cv2.LUT(cv2.cvtColor(img8, cv2.COLOR_GRAY2BGR), lut(palette).reshape(256, 1, 3))


def box_stats_c(view: FrameView, box: tuple[int, int, int, int]) -> dict[str, Any] | None:
    x, y, w, h = box
    x0, y0 = max(0, x), max(0, y)
    x1, y1 = min(view.width, x + w), min(view.height, y + h)
    if x1 <= x0 or y1 <= y0:
        return None
    if view.temp_k is None:
        crop = view.img8[y0:y1, x0:x1]
        return {"xywh": [x0, y0, x1 - x0, y1 - y0], "min": int(crop.min()), "mean": float(crop.mean()),
                "max": int(crop.max()), "units": "level"}
    crop_k = view.temp_k[y0:y1, x0:x1]
    return {
        "xywh": [x0, y0, x1 - x0, y1 - y0],
        "min": round(float(crop_k.min()) - ZERO_C_K, 3),
        "mean": round(float(crop_k.mean()) - ZERO_C_K, 3),
        "max": round(float(crop_k.max()) - ZERO_C_K, 3),
        "units": "C",
    }


def make_view(pub: Published) -> FrameView:
    frame = pub.frame
    if frame.units is Units.AGC:
        temp_k, span_k, img8 = None, None, frame.data
        iy, ix = np.unravel_index(int(np.argmax(img8)), img8.shape)
        hot = {"x": int(ix), "y": int(iy), "level": int(img8[iy, ix])}
    else:
        kframe = to_kelvin(frame)
        temp_k = kframe.data
        span_k = robust_span_k(temp_k)
        img8 = to_display8(kframe, span_k=span_k)
        iy, ix = np.unravel_index(int(np.argmax(temp_k)), temp_k.shape)
        hot = {"x": int(ix), "y": int(iy), "temp_c": round(float(temp_k[iy, ix]) - ZERO_C_K, 2)}
    return FrameView(pub, temp_k, span_k, hot, frame_boxes(pub.result), img8)


def frame_boxes(result: Any | None) -> list[dict[str, Any]]:
    """Boxes of a ``FrameResult`` with victim id, verdict and rates for the overlay."""
    if result is None or getattr(result, "detections", None) is None:
        return []
    det = result.detections
    victims = {}
    for victim in getattr(result, "victims", ()) or ():
        entry = victim.to_dict()
        victims[int(entry["id"])] = entry
    boxes = []
    for i in range(len(det)):
        vid = int(det.ids[i])
        entry = victims.get(vid, {})
        boxes.append(clean_json({
            "xywh": [round(float(v), 1) for v in det.boxes_xywh[i]],
            "score": round(float(det.scores[i]), 3),
            "id": vid,
            "verdict": entry.get("verdict", "tentative" if vid < 0 else "undetermined"),
            "bpm": entry.get("bpm"),
            "breaths_per_min": entry.get("breaths_per_min"),
        }))
    return boxes


class ViewCache:
    """The views of the last few published frames (computed on first use)."""

    def __init__(self, size: int = 4) -> None:
        self._size = size
        self._views: OrderedDict[int, FrameView] = OrderedDict()
        self._lock = threading.Lock()

    def get(self, pub: Published) -> FrameView:
        with self._lock:
            view = self._views.get(pub.seq)
            if view is not None and view.pub is pub:
                return view
        view = make_view(pub)
        with self._lock:
            self._views[pub.seq] = view
            while len(self._views) > self._size:
                self._views.popitem(last=False)
        return view


def frame_header(view: FrameView, *, probe: dict[str, Any] | None, fps_in: float) -> dict[str, Any]:
    pub = view.pub
    span_c = None if view.span_k is None else [round(view.span_k[0] - ZERO_C_K, 2), round(view.span_k[1] - ZERO_C_K, 2)]
    mode = getattr(pub.result, "mode", None) if pub.result is not None else None
    return {
        "type": "frame",
        "seq": pub.seq,
        "session": pub.session,
        "index": pub.frame.index,
        "t_s": round(float(pub.frame.t_s), 4),
        "t_pub_ms": round(pub.t_wall * 1000.0, 2),
        "w": view.width,
        "h": view.height,
        "units": "level" if view.temp_k is None else "C",
        "span_c": span_c,
        "hot": view.hot,
        "boxes": view.boxes,
        "mode": mode,
        "fps_in": round(fps_in, 2),
        "probe": probe,
    }


def pack_frame(header: dict[str, Any], jpeg: bytes) -> bytes:
    """One binary WebSocket message: uint32 big-endian header length, JSON header, JPEG."""
    head = json.dumps(header, separators=(",", ":"), allow_nan=False).encode()
    return struct.pack(">I", len(head)) + head + jpeg


def unpack_frame(message: bytes) -> tuple[dict[str, Any], bytes]:
    """Inverse of :func:`pack_frame` (used by tools and the benchmark)."""
    (n,) = struct.unpack(">I", message[:4])
    return json.loads(message[4 : 4 + n]), message[4 + n :]


def encode_png(image: np.ndarray) -> bytes:
    ok, buf = cv2.imencode(".png", image)
    if not ok:  # pragma: no cover
        raise RuntimeError("PNG encoding failed")
    return buf.tobytes()


def encode_jpeg(image: np.ndarray, quality: int = JPEG_QUALITY) -> bytes:
    ok, buf = cv2.imencode(".jpg", image, [cv2.IMWRITE_JPEG_QUALITY, quality])
    if not ok:  # pragma: no cover
        raise RuntimeError("JPEG encoding failed")
    return buf.tobytes()


def thumbnail(frame: Frame, box_xywh: tuple[float, float, float, float], palette: str, *, side: int = 96) -> bytes:
    """A JPEG of the victim's box (with a margin) in false colour, ``side`` pixels high."""
    h, w = frame.shape
    x, y, bw, bh = box_xywh
    m = 0.15 * max(bw, bh)
    x0, y0 = int(max(0, x - m)), int(max(0, y - m))
    x1, y1 = int(min(w, x + bw + m)), int(min(h, y + bh + m))
    if x1 - x0 < 2 or y1 - y0 < 2:
        x0, y0, x1, y1 = 0, 0, w, h
    crop = Frame(np.ascontiguousarray(frame.data[y0:y1, x0:x1]), frame.t_s, frame.units, frame.index, frame.calib)
    img = render_frame(crop, palette, colorbar=False)
    scale = side / img.shape[0]
    img = cv2.resize(img, (max(1, int(round(img.shape[1] * scale))), side), interpolation=cv2.INTER_NEAREST)
    return encode_jpeg(img)
