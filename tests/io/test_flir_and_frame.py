"""FLIR JPEG detection and the Frame type's own checks."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import pytest

from thermscout.errors import FrameError, SourceError
from thermscout.io import open_source
from thermscout.io.flir import is_flir_jpeg
from thermscout.types import Detections, Frame, Units


def test_plain_jpeg_is_an_8bit_image(tmp_path: Path) -> None:
    img = np.tile(np.arange(0, 256, 8, dtype=np.uint8), (16, 1))
    cv2.imwrite(str(tmp_path / "a.jpg"), img)
    assert not is_flir_jpeg(tmp_path / "a.jpg")
    with open_source(tmp_path / "a.jpg") as src:
        frame = next(iter(src))
    assert frame.units is Units.AGC and abs(int(frame.data[0, -1]) - 248) < 6


def test_flir_marked_jpeg_with_damaged_payload(tmp_path: Path) -> None:
    ok, buf = cv2.imencode(".jpg", np.zeros((8, 8), np.uint8))
    data = buf.tobytes()
    # an APP1 segment that claims to be FLIR's but holds garbage
    app1 = b"\xff\xe1" + (4 + 5 + 40).to_bytes(2, "big") + b"FLIR\x00" + b"\x01" * 42
    (tmp_path / "f.jpg").write_bytes(data[:2] + app1 + data[2:])
    assert is_flir_jpeg(tmp_path / "f.jpg")
    with pytest.raises(SourceError, match="FLIR"):
        open_source(tmp_path / "f.jpg")


@pytest.mark.parametrize(
    "data,units,needle",
    [
        (np.zeros((4, 4), np.uint8), Units.KELVIN, "must be float32"),
        (np.zeros((4, 4, 2), np.float32), Units.KELVIN, "2-D"),
        (np.zeros((0, 4), np.uint8), Units.AGC, "empty"),
        (np.full((4, 4), np.nan, np.float32), Units.KELVIN, "NaN"),
    ],
)
def test_frame_rejects_bad_data(data: np.ndarray, units: Units, needle: str) -> None:
    with pytest.raises(FrameError, match=needle):
        Frame(data, 0.0, units)


def test_detections_index_and_validate() -> None:
    det = Detections.from_lists([[0, 0, 2, 3], [5, 5, 1, 1]], [0.9, 0.2], masks=(np.ones((3, 2), bool), np.ones((1, 1), bool)))
    kept = det[det.scores > 0.5]
    assert len(kept) == 1 and kept.masks[0].shape == (3, 2) and kept.ids[0] == -1
    assert len(Detections.empty()) == 0
    with pytest.raises(FrameError, match="one entry per box"):
        Detections(np.zeros((2, 4)), np.zeros(3), np.zeros(2, dtype=np.int64))
