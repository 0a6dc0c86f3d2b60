"""sensor_msgs/Image <-> NumPy arrays and thermscout Frames.

Written here because ``cv_bridge`` only works with NumPy 1; this honours ``encoding``,
``is_bigendian`` and ``step`` (row padding) as the message definition specifies.

On the wire thermal images are ``mono16`` in centikelvin (K x 100, the TLinear convention of
FLIR Lepton/Boson cores) when radiometric, else ``mono8`` AGC levels.
"""

from __future__ import annotations

import sys
from typing import Any

import numpy as np
from sensor_msgs.msg import Image

from thermscout.radiometry import centikelvin_to_kelvin, to_kelvin
from thermscout.ros.errors import ImageMessageError
from thermscout.ros.units import kelvin_to_centikelvin_f32
from thermscout.types import Frame, Units

# encoding -> (element dtype, channels); 8UC1/16UC1 are the OpenCV-style aliases drivers use.
ENCODINGS: dict[str, tuple[np.dtype, int]] = {
    "mono8": (np.dtype(np.uint8), 1),
    "8UC1": (np.dtype(np.uint8), 1),
    "mono16": (np.dtype(np.uint16), 1),
    "16UC1": (np.dtype(np.uint16), 1),
    "rgb8": (np.dtype(np.uint8), 3),
    "bgr8": (np.dtype(np.uint8), 3),
}
_THERMAL_16 = {"mono16", "16UC1"}
_THERMAL_8 = {"mono8", "8UC1"}
_LITTLE = sys.byteorder == "little"


def image_to_array(msg: Any) -> np.ndarray:
    """The pixels of a sensor_msgs/Image: (H, W) for mono, (H, W, 3) for colour, native order.

    The result may be a read-only view of the message's bytes.

    Raises :class:`ImageMessageError` for an unknown encoding, a step shorter than a row, or
    data whose length is not ``step * height``.
    """
    enc = msg.encoding
    if enc not in ENCODINGS:
        raise ImageMessageError(
            f"unsupported image encoding {enc!r} (supported: {', '.join(ENCODINGS)})"
        )
    dtype, channels = ENCODINGS[enc]
    h, w, step = int(msg.height), int(msg.width), int(msg.step)
    if h <= 0 or w <= 0:
        raise ImageMessageError(f"image has no pixels ({w}x{h})")
    row_bytes = w * channels * dtype.itemsize
    if step < row_bytes:
        raise ImageMessageError(f"wrong step {step} for {w} px of {enc}: a row needs {row_bytes} bytes")
    data = msg.data
    if len(data) != step * h:
        raise ImageMessageError(
            f"image data has {len(data)} bytes, expected step*height = {step}*{h} = {step * h}"
        )
    rows = np.frombuffer(data, dtype=np.uint8).reshape(h, step)[:, :row_bytes]
    order = ">" if msg.is_bigendian else "<"
    arr = np.ascontiguousarray(rows).view(dtype.newbyteorder(order)).astype(dtype, copy=False)
    return arr.reshape(h, w, channels) if channels > 1 else arr.reshape(h, w)


def array_to_image(array: np.ndarray, encoding: str, *, stamp: Any = None,
                   frame_id: str = "") -> Image:
    """A sensor_msgs/Image holding ``array`` (native byte order, no row padding)."""
    if encoding not in ENCODINGS:
        raise ImageMessageError(f"unsupported image encoding {encoding!r}")
    dtype, channels = ENCODINGS[encoding]
    a = np.asarray(array)
    want_ndim = 3 if channels > 1 else 2
    if a.ndim != want_ndim or (channels > 1 and a.shape[2] != channels) or a.dtype != dtype:
        raise ImageMessageError(
            f"{encoding} needs a {dtype} array of {'(H, W, 3)' if channels > 1 else '(H, W)'}, "
            f"got {a.dtype} {a.shape}"
        )
    msg = Image()
    if stamp is not None:
        msg.header.stamp = stamp
    msg.header.frame_id = frame_id
    msg.height, msg.width = int(a.shape[0]), int(a.shape[1])
    msg.encoding = encoding
    msg.is_bigendian = 0 if (_LITTLE or dtype.itemsize == 1) else 1
    msg.step = int(a.shape[1] * channels * dtype.itemsize)
    msg.data = np.ascontiguousarray(a).tobytes()
    return msg


def frame_to_image(frame: Frame, *, stamp: Any = None, frame_id: str = "thermal_camera") -> Image:
    """A thermal Frame as ``mono16`` centikelvin (radiometric) or ``mono8`` (AGC)."""
    if frame.radiometric:
        ck = kelvin_to_centikelvin_f32(to_kelvin(frame).data)
        return array_to_image(ck, "mono16", stamp=stamp, frame_id=frame_id)
    return array_to_image(frame.data, "mono8", stamp=stamp, frame_id=frame_id)


def image_to_frame(msg: Any, *, t_s: float, index: int = 0, mono16_scale: float = 100.0,
                   meta: dict[str, Any] | None = None) -> Frame:
    """A Frame from a thermal sensor_msgs/Image.

    ``mono16``/``16UC1`` are linear temperature, ``mono16_scale`` counts per kelvin (100 for
    centikelvin, 10 for decikelvin) -> KELVIN frames; ``mono8``/``8UC1`` -> AGC frames.
    Colour images carry no temperature and raise :class:`ImageMessageError`.
    """
    arr = image_to_array(msg)
    info = dict(meta or {})
    info.setdefault("frame_id", msg.header.frame_id)
    if msg.encoding in _THERMAL_16:
        return Frame(centikelvin_to_kelvin(arr, scale=mono16_scale), t_s, Units.KELVIN, index,
                     None, info)
    if msg.encoding in _THERMAL_8:
        return Frame(arr.copy(), t_s, Units.AGC, index, None, info)
    raise ImageMessageError(f"a {msg.encoding} image is not a thermal image (need mono8 or mono16)")
