"""False-colour palettes, a colour bar in °C, and temperature readouts (display only)."""

from __future__ import annotations

import cv2
import numpy as np

from thermscout.errors import ConfigError, FrameError
from thermscout.radiometry.convert import ZERO_C_K, robust_span_k, to_display8, to_kelvin
from thermscout.types import Frame, Units

# Control points (level 0..255, RGB) of the palettes OpenCV does not ship.
_POINTS = {
    "iron": [
        (0, (0, 0, 0)),
        (40, (32, 0, 100)),
        (90, (140, 0, 160)),
        (140, (220, 50, 70)),
        (190, (250, 140, 0)),
        (230, (255, 215, 40)),
        (255, (255, 255, 240)),
    ],
    "lava": [
        (0, (0, 0, 0)),
        (60, (20, 30, 110)),
        (110, (10, 110, 120)),
        (160, (200, 60, 20)),
        (210, (250, 170, 30)),
        (255, (255, 250, 220)),
    ],
}

PALETTES = ("iron", "rainbow", "white-hot", "black-hot", "lava")


def _lut_from_points(points: list[tuple[int, tuple[int, int, int]]]) -> np.ndarray:
    levels = np.arange(256)
    xs = [p[0] for p in points]
    rgb = np.stack([np.interp(levels, xs, [p[1][c] for p in points]) for c in range(3)], axis=1)
    return np.rint(rgb[:, ::-1]).astype(np.uint8)  # BGR


def _build_luts() -> dict[str, np.ndarray]:
    grey = np.arange(256, dtype=np.uint8)
    ramp = grey.reshape(256, 1)
    luts = {name: _lut_from_points(pts) for name, pts in _POINTS.items()}
    luts["rainbow"] = cv2.applyColorMap(ramp, cv2.COLORMAP_TURBO).reshape(256, 3)
    luts["white-hot"] = np.repeat(grey[:, None], 3, axis=1)
    luts["black-hot"] = np.repeat(grey[::-1, None], 3, axis=1)
    return luts


LUTS: dict[str, np.ndarray] = _build_luts()


def lut(palette: str) -> np.ndarray:
    """The (256, 3) BGR table of ``palette``."""
    try:
        return LUTS[palette]
    except KeyError:
        raise ConfigError(f"unknown palette {palette!r}; choose from {', '.join(PALETTES)}") from None


def colorize(img8: np.ndarray, palette: str = "iron") -> np.ndarray:
    """Map an 8-bit image to BGR through ``palette``."""
    if img8.dtype != np.uint8 or img8.ndim != 2:
        raise FrameError(f"colorize needs a 2-D uint8 image, got {img8.dtype} {img8.shape}")
    # cv2.LUT on a 3-channel grey image is ~4x faster than NumPy fancy indexing here.
    table = lut(palette).reshape(256, 1, 3)
    return cv2.LUT(cv2.cvtColor(img8, cv2.COLOR_GRAY2BGR), table)


def colorbar_image(height: int, span_k: tuple[float, float] | None, palette: str, *, width: int = 44) -> np.ndarray:
    """A vertical colour bar, hot at the top, labelled in °C (unlabelled for AGC)."""
    levels = np.linspace(255, 0, height).astype(np.uint8)
    bar = np.zeros((height, width, 3), np.uint8)
    bar[:, :10] = lut(palette)[levels][:, None, :]
    if span_k is not None:
        lo_c, hi_c = span_k[0] - ZERO_C_K, span_k[1] - ZERO_C_K
        n = 5 if height >= 160 else 3
        for i in range(n):
            frac = i / (n - 1)
            y = int(round(frac * (height - 1)))
            text = f"{hi_c - frac * (hi_c - lo_c):.1f}"
            ty = min(max(y + 4, 9), height - 2)
            cv2.putText(bar, text, (12, ty), cv2.FONT_HERSHEY_SIMPLEX, 0.3, (255, 255, 255), 1, cv2.LINE_AA)
    return bar


def render_frame(
    frame: Frame,
    palette: str = "iron",
    *,
    span_k: tuple[float, float] | None = None,
    colorbar: bool = True,
) -> np.ndarray:
    """False-colour BGR image of ``frame`` with a colour bar in °C where temperatures are known."""
    if frame.units is Units.AGC:
        img8, span = frame.data, None
    else:
        temp = to_kelvin(frame).data
        span = span_k or robust_span_k(temp)
        img8 = to_display8(Frame(temp, frame.t_s, Units.KELVIN, frame.index), span_k=span)
    out = colorize(img8, palette)
    if colorbar:
        out = np.hstack([out, colorbar_image(out.shape[0], span, palette)])
    return out


def temperature_at(frame: Frame, x: int, y: int) -> float:
    """Kelvin at pixel (x, y) of a radiometric frame."""
    h, w = frame.shape
    if not (0 <= x < w and 0 <= y < h):
        raise FrameError(f"pixel ({x}, {y}) is outside the {w}x{h} frame")
    if not frame.radiometric:
        raise FrameError("an AGC frame has no temperature; use a radiometric source")
    if frame.units is Units.KELVIN:
        return float(frame.data[y, x])
    return float(to_kelvin(Frame(frame.data[y : y + 1, x : x + 1], frame.t_s, frame.units, calib=frame.calib)).data[0, 0])


def box_stats(frame: Frame, x: int, y: int, w: int, h: int) -> dict[str, float]:
    """min / mean / max kelvin (or AGC levels) in a box, clipped to the frame."""
    fh, fw = frame.shape
    x0, y0 = max(0, int(x)), max(0, int(y))
    x1, y1 = min(fw, int(x) + int(w)), min(fh, int(y) + int(h))
    if x1 <= x0 or y1 <= y0:
        raise FrameError(f"box ({x}, {y}, {w}, {h}) does not overlap the {fw}x{fh} frame")
    crop = Frame(frame.data[y0:y1, x0:x1].copy(), frame.t_s, frame.units, calib=frame.calib)
    data = crop.data if crop.units is Units.AGC else to_kelvin(crop).data
    return {"min": float(data.min()), "mean": float(data.mean()), "max": float(data.max())}
