"""How raw pixel values become frames: the ``--units`` option, decided once per source."""

from __future__ import annotations

from typing import Any

import numpy as np

from thermscout.errors import FrameError, SourceError
from thermscout.radiometry.convert import centikelvin_to_kelvin
from thermscout.types import Frame, PlanckCalib, Units

UNITS_CHOICES = ("auto", "agc", "counts", "centikelvin", "decikelvin", "kelvin")

# A uint16 frame is read as centikelvin when its 1st-99th percentiles lie in 200-600 K;
# FLIR raw counts of room scenes fall below that with their usual Planck constants.
_CK_RANGE = (20_000, 60_000)


def _guess_uint16(raw: np.ndarray) -> str:
    lo, hi = np.percentile(raw[::4, ::4], [1, 99])
    return "centikelvin" if _CK_RANGE[0] <= lo and hi <= _CK_RANGE[1] else "counts"


class UnitsResolver:
    """Turns raw arrays into frames in one set of units, fixed by the first frame."""

    def __init__(self, units: str = "auto", calib: PlanckCalib | None = None) -> None:
        if units not in UNITS_CHOICES:
            raise SourceError(f"unknown units {units!r}; choose from {', '.join(UNITS_CHOICES)}")
        self.requested = units
        self.calib = calib
        self.resolved: str | None = None if units == "auto" else units

    def frame(self, raw: np.ndarray, t_s: float, index: int, meta: dict[str, Any]) -> Frame:
        raw = np.asarray(raw)
        if raw.ndim != 2:
            raise FrameError(f"frame {index} has shape {raw.shape}; a thermal frame is 2-D")
        if self.resolved is None:
            self.resolved = self._guess(raw)
        units = self.resolved
        if units == "agc":
            if raw.dtype != np.uint8:
                raise FrameError(f"frame {index}: --units agc needs 8-bit data, got {raw.dtype}")
            return Frame(raw, t_s, Units.AGC, index, meta=meta)
        if units in ("centikelvin", "decikelvin", "counts"):
            if raw.dtype not in (np.uint16, np.uint8):
                raise FrameError(f"frame {index}: --units {units} needs integer data, got {raw.dtype}")
            if units == "counts":
                return Frame(raw.astype(np.uint16, copy=False), t_s, Units.COUNTS, index, self.calib, meta)
            scale = 100.0 if units == "centikelvin" else 10.0
            return Frame(centikelvin_to_kelvin(raw, scale=scale), t_s, Units.KELVIN, index, meta=meta)
        # kelvin
        if raw.dtype.kind != "f":
            raise FrameError(f"frame {index}: --units kelvin needs float data, got {raw.dtype}")
        data = raw.astype(np.float32, copy=False)
        if not np.isfinite(data).all():
            raise FrameError(f"frame {index} has NaN or infinite values")
        return Frame(data, t_s, Units.KELVIN, index, meta=meta)

    def _guess(self, raw: np.ndarray) -> str:
        if raw.dtype == np.uint8:
            return "agc"
        if raw.dtype == np.uint16:
            return _guess_uint16(raw)
        if raw.dtype.kind == "f":
            return "kelvin"
        raise FrameError(f"unsupported pixel type {raw.dtype}; expected uint8, uint16 or float")
