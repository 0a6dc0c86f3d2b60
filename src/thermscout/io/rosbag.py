"""ROS bags — ROS 1 ``.bag`` and ROS 2 ``.db3``/``.mcap`` — read with ``rosbags`` (no ROS needed)."""

from __future__ import annotations

import logging
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np

from thermscout.errors import FrameError, SourceError
from thermscout.io.base import FrameSource, RawItem

log = logging.getLogger(__name__)

IMAGE_TYPE = "sensor_msgs/msg/Image"
BAG_SUFFIXES = (".bag", ".db3", ".mcap")

# encoding -> (dtype, channels)
_ENCODINGS: dict[str, tuple[str, int]] = {
    "mono8": ("u1", 1),
    "8UC1": ("u1", 1),
    "mono16": ("u2", 1),
    "16UC1": ("u2", 1),
    "32FC1": ("f4", 1),
    "rgb8": ("u1", 3),
    "bgr8": ("u1", 3),
}


def image_to_array(height: int, width: int, encoding: str, is_bigendian: int, step: int, data: Any) -> np.ndarray:
    """A ``sensor_msgs/Image`` payload as a 2-D array (colour becomes grey), honouring ``step``."""
    if encoding not in _ENCODINGS:
        raise FrameError(f"unsupported image encoding {encoding!r}; known: {', '.join(_ENCODINGS)}")
    kind, channels = _ENCODINGS[encoding]
    dtype = np.dtype(kind).newbyteorder(">" if is_bigendian else "<")
    row_bytes = width * channels * dtype.itemsize
    buf = np.frombuffer(bytes(data) if not isinstance(data, np.ndarray) else data.tobytes(), dtype=np.uint8)
    if height <= 0 or width <= 0:
        raise FrameError(f"image has no pixels ({width}x{height})")
    if step < row_bytes:
        raise FrameError(f"image step {step} is shorter than a row of {row_bytes} bytes")
    if buf.size < step * (height - 1) + row_bytes:
        raise FrameError(f"image data has {buf.size} bytes, {width}x{height} {encoding} needs {step * height}")
    rows = np.lib.stride_tricks.as_strided(buf, shape=(height, row_bytes), strides=(step, 1))
    arr = np.ascontiguousarray(rows).view(dtype).reshape(height, width, channels)
    arr = arr.astype(dtype.newbyteorder("="), copy=False)
    if channels == 1:
        return arr[:, :, 0]
    import cv2

    code = cv2.COLOR_RGB2GRAY if encoding == "rgb8" else cv2.COLOR_BGR2GRAY
    return cv2.cvtColor(arr, code)


def _bag_paths(path: Path) -> Path:
    """The path ``AnyReader`` wants: a ROS 1 file, or a ROS 2 bag directory."""
    if path.suffix.lower() in (".db3", ".mcap") and (path.parent / "metadata.yaml").exists():
        return path.parent
    return path


class RosbagSource(FrameSource):
    """The ``sensor_msgs/Image`` messages of one topic of a bag, in recorded order."""

    def __init__(self, path: Path, *, fps: float | None, units: str, topic: str | None = None,
                 on_error: str = "raise") -> None:
        try:
            from rosbags.highlevel import AnyReader
            from rosbags.typesys import Stores, get_typestore
        except ImportError as err:
            raise SourceError("reading bags needs the 'rosbags' package") from err
        self.path = _bag_paths(path)
        self._typestore = get_typestore(Stores.ROS2_HUMBLE)
        try:
            with AnyReader([self.path], default_typestore=self._typestore) as reader:
                images = {c.topic for c in reader.connections if c.msgtype == IMAGE_TYPE}
                topics = sorted({f"{c.topic} ({c.msgtype})" for c in reader.connections})
                chosen = self._choose(images, topics, topic)
                conns = [c for c in reader.connections if c.topic == chosen]
                count = sum(c.msgcount for c in conns)
                dur_s = (reader.end_time - reader.start_time) * 1e-9
        except SourceError:
            raise
        except Exception as err:  # rosbags raises its own error types for damaged bags
            raise SourceError(f"{path}: not a readable bag ({err})") from err
        self.topic = chosen
        bag_fps = (count - 1) / dur_s if count > 1 and dur_s > 0 else None
        super().__init__(str(path), fps=fps or bag_fps, units=units, count=count, on_error=on_error)

    def _choose(self, images: set[str], topics: list[str], topic: str | None) -> str:
        where = f"{self.path}: topics are {', '.join(topics) or 'none'}"
        if topic is not None:
            if topic not in images:
                raise SourceError(f"no sensor_msgs/Image topic {topic!r}; {where}")
            return topic
        if not images:
            raise SourceError(f"no sensor_msgs/Image topic; {where}")
        if len(images) > 1:
            raise SourceError(f"several image topics {sorted(images)}: pick one with --topic")
        return next(iter(images))

    def _raw(self) -> Iterator[RawItem]:
        from rosbags.highlevel import AnyReader

        with AnyReader([self.path], default_typestore=self._typestore) as reader:
            conns = [c for c in reader.connections if c.topic == self.topic]
            t0: float | None = None
            for conn, stamp_ns, raw in reader.messages(connections=conns):
                try:
                    msg = reader.deserialize(raw, conn.msgtype)
                    st = msg.header.stamp
                    t = st.sec + st.nanosec * 1e-9 if (st.sec or st.nanosec) else stamp_ns * 1e-9
                    t0 = t if t0 is None else t0
                    arr = image_to_array(msg.height, msg.width, msg.encoding, msg.is_bigendian, msg.step, msg.data)
                except FrameError as err:
                    yield err
                    continue
                except Exception as err:  # a message that does not deserialise
                    yield FrameError(f"undecodable message on {self.topic}: {err}")
                    continue
                yield arr, t - t0, {"stamp_ns": stamp_ns}
