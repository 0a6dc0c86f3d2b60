"""Palettes and temperature readouts."""

from __future__ import annotations

import numpy as np
import pytest

from thermscout.errors import ConfigError, FrameError
from thermscout.radiometry import c_to_k
from thermscout.radiometry.palette import (
    PALETTES,
    box_stats,
    colorize,
    lut,
    render_frame,
    temperature_at,
)
from thermscout.types import Frame, Units


def luminance(bgr: np.ndarray) -> np.ndarray:
    b, g, r = (bgr[..., i].astype(float) for i in range(3))
    return 0.299 * r + 0.587 * g + 0.114 * b


@pytest.mark.parametrize("name", ["iron", "white-hot", "lava"])
def test_hot_is_bright(name: str) -> None:
    assert np.all(np.diff(luminance(lut(name))) >= -1e-9)


def test_black_hot_is_reversed() -> None:
    assert np.all(np.diff(luminance(lut("black-hot"))) <= 0)


def test_rainbow_is_colourful() -> None:
    table = lut("rainbow").astype(int)
    assert (table.max(axis=1) - table.min(axis=1)).mean() > 100


def test_all_palettes_render_with_a_labelled_bar() -> None:
    temp = np.tile(np.linspace(c_to_k(20), c_to_k(36), 64, dtype=np.float32), (48, 1))
    frame = Frame(temp, 0.0, Units.KELVIN)
    for name in PALETTES:
        img = render_frame(frame, name, span_k=(c_to_k(20), c_to_k(36)))
        assert img.shape == (48, 64 + 44, 3)
        bar_text = img[:, 64 + 12 :]
        assert bar_text.max() > 200  # labels drawn
    plain = render_frame(frame, "white-hot", colorbar=False, span_k=(c_to_k(20), c_to_k(36)))
    assert plain[0, 0, 0] == 0 and plain[0, -1, 0] == 255


def test_unknown_palette() -> None:
    with pytest.raises(ConfigError, match="unknown palette"):
        colorize(np.zeros((2, 2), np.uint8), "sepia")


def test_readouts() -> None:
    temp = np.full((10, 10), 300.0, np.float32)
    temp[2:4, 5:8] = 310.0
    frame = Frame(temp, 0.0, Units.KELVIN)
    assert temperature_at(frame, 6, 3) == pytest.approx(310.0)
    stats = box_stats(frame, 4, 1, 5, 4)
    assert stats["max"] == pytest.approx(310.0) and stats["min"] == pytest.approx(300.0)
    assert stats["mean"] == pytest.approx(300.0 + 10.0 * 6 / 20)
    with pytest.raises(FrameError, match="outside"):
        temperature_at(frame, 10, 0)
    with pytest.raises(FrameError, match="does not overlap"):
        box_stats(frame, 20, 20, 3, 3)
    with pytest.raises(FrameError, match="no temperature"):
        temperature_at(Frame(np.zeros((4, 4), np.uint8), 0.0, Units.AGC), 1, 1)
