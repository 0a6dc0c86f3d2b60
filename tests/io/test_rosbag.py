"""Bags written with rosbags (ROS 1 and ROS 2) read back the same frames."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from rosbags.rosbag1 import Writer as Writer1
from rosbags.rosbag2 import StoragePlugin
from rosbags.rosbag2 import Writer as Writer2
from rosbags.typesys import Stores, get_typestore

from thermscout.errors import FrameError, SourceError
from thermscout.io import image_to_array, open_source
from thermscout.types import Units

TS = get_typestore(Stores.ROS2_HUMBLE)
Image = TS.types["sensor_msgs/msg/Image"]
Header = TS.types["std_msgs/msg/Header"]
Time = TS.types["builtin_interfaces/msg/Time"]
String = TS.types["std_msgs/msg/String"]
RNG = np.random.default_rng(3)


def image_msg(arr: np.ndarray, encoding: str, t_s: float, *, step: int | None = None) -> object:
    h, w = arr.shape[:2]
    data = np.frombuffer(arr.astype(arr.dtype.newbyteorder("<")).tobytes(), np.uint8)
    row = data.size // h
    if step is not None and step > row:  # padded rows
        padded = np.zeros((h, step), np.uint8)
        padded[:, :row] = data.reshape(h, row)
        data = padded.reshape(-1)
    sec = int(t_s)
    header = Header(stamp=Time(sec=sec, nanosec=int(round((t_s - sec) * 1e9))), frame_id="thermal")
    return Image(header=header, height=h, width=w, encoding=encoding, is_bigendian=0,
                 step=step or row, data=data)


def frames_of(kind: str) -> tuple[np.ndarray, str]:
    if kind == "mono8":
        return RNG.integers(0, 256, (4, 12, 16), dtype=np.uint8), "mono8"
    return RNG.integers(28000, 31000, (4, 12, 16), dtype=np.uint16), "mono16"


def write_ros1(path: Path, arr: np.ndarray, encoding: str, *, step: int | None = None,
               topic: str = "/thermal/image_raw") -> None:
    with Writer1(path) as w:
        conn = w.add_connection(topic, "sensor_msgs/msg/Image", typestore=TS)
        for i, img in enumerate(arr):
            t = 100.0 + i / 10
            msg = image_msg(img, encoding, t, step=step)
            w.write(conn, int(t * 1e9), TS.serialize_ros1(msg, "sensor_msgs/msg/Image"))


def write_ros2(path: Path, arr: np.ndarray, encoding: str, storage: StoragePlugin) -> None:
    with Writer2(path, version=8, storage_plugin=storage) as w:
        conn = w.add_connection("/thermal/image_raw", "sensor_msgs/msg/Image", typestore=TS)
        other = w.add_connection("/chatter", "std_msgs/msg/String", typestore=TS)
        w.write(other, 1, TS.serialize_cdr(String(data="hi"), "std_msgs/msg/String"))
        for i, img in enumerate(arr):
            t = 100.0 + i / 10
            w.write(conn, int(t * 1e9), TS.serialize_cdr(image_msg(img, encoding, t), "sensor_msgs/msg/Image"))


@pytest.mark.parametrize("kind", ["mono8", "mono16"])
def test_ros1_bag_round_trip(tmp_path: Path, kind: str) -> None:
    arr, enc = frames_of(kind)
    write_ros1(tmp_path / "a.bag", arr, enc, step=arr.shape[2] * arr.itemsize + 6)
    with open_source(tmp_path / "a.bag", units="counts" if kind == "mono16" else "auto") as src:
        frames = list(src)
        assert src.fps == pytest.approx(10.0)
    assert [f.t_s for f in frames] == pytest.approx([0.0, 0.1, 0.2, 0.3])
    for f, a in zip(frames, arr, strict=True):
        np.testing.assert_array_equal(f.data, a)


@pytest.mark.parametrize("storage", [StoragePlugin.SQLITE3, StoragePlugin.MCAP])
@pytest.mark.parametrize("kind", ["mono8", "mono16"])
def test_ros2_bag_round_trip(tmp_path: Path, kind: str, storage: StoragePlugin) -> None:
    arr, enc = frames_of(kind)
    write_ros2(tmp_path / "bag", arr, enc, storage)
    with open_source(tmp_path / "bag") as src:  # one image topic beside a String topic: auto
        assert src.topic == "/thermal/image_raw"
        frames = list(src)
    assert src.units is (Units.AGC if kind == "mono8" else Units.KELVIN)  # mono16 here is centikelvin
    for f, a in zip(frames, arr, strict=True):
        np.testing.assert_allclose(f.data, a if kind == "mono8" else a / 100.0, atol=1e-3)
    # the storage file itself names the same bag
    inner = next(p for p in (tmp_path / "bag").iterdir() if p.suffix in (".db3", ".mcap"))
    with open_source(inner) as src:
        assert src.count == len(arr)


def test_bag_without_image_topic(tmp_path: Path) -> None:
    with Writer2(tmp_path / "bag", version=8) as w:
        conn = w.add_connection("/chatter", "std_msgs/msg/String", typestore=TS)
        w.write(conn, 1, TS.serialize_cdr(String(data="hi"), "std_msgs/msg/String"))
    with pytest.raises(SourceError, match="no sensor_msgs/Image topic"):
        open_source(tmp_path / "bag")


def test_several_image_topics_need_topic(tmp_path: Path) -> None:
    arr, enc = frames_of("mono8")
    with Writer1(tmp_path / "a.bag") as w:
        for topic in ("/a/image", "/b/image"):
            conn = w.add_connection(topic, "sensor_msgs/msg/Image", typestore=TS)
            w.write(conn, 1, TS.serialize_ros1(image_msg(arr[0], enc, 1.0), "sensor_msgs/msg/Image"))
    with pytest.raises(SourceError, match="--topic"):
        open_source(tmp_path / "a.bag")
    with open_source(tmp_path / "a.bag", topic="/b/image") as src:
        assert len(list(src)) == 1


def test_unknown_encoding_is_reported(tmp_path: Path) -> None:
    arr, _ = frames_of("mono8")
    write_ros1(tmp_path / "a.bag", arr, "yuv422")
    with pytest.raises(SourceError, match="unsupported image encoding 'yuv422'"):
        open_source(tmp_path / "a.bag")


def test_corrupt_bag(tmp_path: Path) -> None:
    (tmp_path / "x.bag").write_bytes(b"#ROSBAG V2.0\n" + b"\x00" * 64)
    with pytest.raises(SourceError, match="not a readable bag"):
        open_source(tmp_path / "x.bag")


def test_image_to_array_checks_size_and_step() -> None:
    with pytest.raises(FrameError, match="needs"):
        image_to_array(4, 4, "mono16", 0, 8, bytes(20))
    with pytest.raises(FrameError, match="shorter than a row"):
        image_to_array(4, 4, "mono16", 0, 6, bytes(32))
    big = np.arange(16, dtype=">u2").reshape(4, 4)
    np.testing.assert_array_equal(image_to_array(4, 4, "mono16", 1, 8, big.tobytes()), big.astype(np.uint16))
