"""sensor_msgs/Image <-> arrays and Frames: round trips and every malformed-message branch."""

from __future__ import annotations

import numpy as np
import pytest

from thermscout.ros import missing_ros

pytestmark = pytest.mark.skipif(missing_ros() is not None, reason=str(missing_ros()))

if missing_ros() is None:
    from thermscout.ros.convert import (
        array_to_image,
        frame_to_image,
        image_to_array,
        image_to_frame,
    )
    from thermscout.ros.errors import ImageMessageError

from thermscout.errors import FrameError
from thermscout.types import Frame, Units

RNG = np.random.default_rng(7)


def _array(encoding: str, h: int = 5, w: int = 7) -> np.ndarray:
    if encoding == "mono16":
        return RNG.integers(0, 65536, size=(h, w), dtype=np.uint16)
    if encoding in ("rgb8", "bgr8"):
        return RNG.integers(0, 256, size=(h, w, 3), dtype=np.uint8)
    return RNG.integers(0, 256, size=(h, w), dtype=np.uint8)


@pytest.mark.parametrize("encoding", ["mono8", "mono16", "rgb8", "bgr8"])
def test_round_trip(encoding: str) -> None:
    a = _array(encoding)
    msg = array_to_image(a, encoding, frame_id="cam")
    assert msg.step == a.shape[1] * a.itemsize * (3 if a.ndim == 3 else 1)
    back = image_to_array(msg)
    assert back.dtype == a.dtype and np.array_equal(back, a)


@pytest.mark.parametrize("encoding", ["mono8", "mono16", "rgb8"])
def test_round_trip_through_serialisation(encoding: str) -> None:
    from io import BytesIO

    from sensor_msgs.msg import Image

    a = _array(encoding, 4, 9)
    buf = BytesIO()
    array_to_image(a, encoding).serialize(buf)
    msg = Image()
    msg.deserialize(buf.getvalue())
    assert np.array_equal(image_to_array(msg), a)


def test_row_padding_is_skipped() -> None:
    a = _array("mono16", 3, 4)
    msg = array_to_image(a, "mono16")
    pad = 6  # bytes of padding after each 8-byte row
    rows = [a[i].tobytes() + bytes([0xEE] * pad) for i in range(3)]
    msg.step, msg.data = 8 + pad, b"".join(rows)
    assert np.array_equal(image_to_array(msg), a)


def test_big_endian_mono16() -> None:
    a = np.array([[1, 256], [0x1234, 0xFFFE]], dtype=np.uint16)
    msg = array_to_image(a, "mono16")
    msg.is_bigendian, msg.data = 1, a.astype(">u2").tobytes()
    out = image_to_array(msg)
    assert np.array_equal(out, a) and out.dtype == np.dtype(np.uint16)


def test_16uc1_alias_reads_as_mono16() -> None:
    a = _array("mono16")
    msg = array_to_image(a, "mono16")
    msg.encoding = "16UC1"
    assert np.array_equal(image_to_array(msg), a)


def test_wrong_step_raises() -> None:
    msg = array_to_image(_array("mono16", 4, 6), "mono16")
    msg.step = 6  # a row of 6 mono16 pixels needs 12 bytes
    with pytest.raises(ImageMessageError, match="wrong step 6"):
        image_to_array(msg)


def test_size_mismatch_raises() -> None:
    msg = array_to_image(_array("mono8", 4, 6), "mono8")
    msg.data = msg.data[:-1]
    with pytest.raises(ImageMessageError, match="23 bytes, expected"):
        image_to_array(msg)


def test_unknown_encoding_raises() -> None:
    msg = array_to_image(_array("mono8"), "mono8")
    msg.encoding = "yuv422"
    with pytest.raises(ImageMessageError, match="unsupported image encoding 'yuv422'"):
        image_to_array(msg)


def test_empty_image_raises() -> None:
    msg = array_to_image(_array("mono8"), "mono8")
    msg.height, msg.data = 0, b""
    with pytest.raises(ImageMessageError, match="no pixels"):
        image_to_array(msg)


def test_array_of_wrong_dtype_is_refused() -> None:
    with pytest.raises(ImageMessageError, match="mono16 needs a uint16"):
        array_to_image(np.zeros((2, 2), np.uint8), "mono16")


def test_malformed_image_is_a_frame_error() -> None:
    """The station skips FrameErrors; a malformed message must be one."""
    msg = array_to_image(_array("mono8"), "mono8")
    msg.step = 1
    with pytest.raises(FrameError):
        image_to_frame(msg, t_s=0.0)


def test_kelvin_frame_travels_as_centikelvin() -> None:
    temp_k = (290.0 + 20.0 * RNG.random((16, 20))).astype(np.float32)
    frame = Frame(temp_k, 1.5, Units.KELVIN, 3)
    msg = frame_to_image(frame, frame_id="thermal")
    assert msg.encoding == "mono16" and msg.header.frame_id == "thermal"
    back = image_to_frame(msg, t_s=1.5, index=3)
    assert back.units is Units.KELVIN
    assert np.abs(back.data - temp_k).max() <= 0.005 + 1e-4  # 0.01 K quantisation
    assert back.meta["frame_id"] == "thermal"


def test_counts_frame_travels_as_kelvin() -> None:
    from thermscout.radiometry import counts_to_kelvin, kelvin_to_counts
    from thermscout.types import PlanckCalib

    calib = PlanckCalib()
    counts = kelvin_to_counts(np.full((4, 4), 305.0), calib)
    msg = frame_to_image(Frame(counts, 0.0, Units.COUNTS, calib=calib))
    back = image_to_frame(msg, t_s=0.0)
    assert np.allclose(back.data, counts_to_kelvin(counts, calib), atol=0.006)


def test_agc_frame_travels_as_mono8() -> None:
    a = _array("mono8")
    msg = frame_to_image(Frame(a, 0.0, Units.AGC))
    assert msg.encoding == "mono8"
    back = image_to_frame(msg, t_s=0.0)
    assert back.units is Units.AGC and np.array_equal(back.data, a)
    assert back.data.flags.writeable


def test_decikelvin_scale() -> None:
    msg = array_to_image(np.full((2, 3), 3000, np.uint16), "mono16")
    assert np.allclose(image_to_frame(msg, t_s=0.0, mono16_scale=10.0).data, 300.0)


def test_colour_image_is_not_a_thermal_frame() -> None:
    msg = array_to_image(_array("rgb8"), "rgb8")
    with pytest.raises(ImageMessageError, match="not a thermal image"):
        image_to_frame(msg, t_s=0.0)
