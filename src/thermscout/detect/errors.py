"""Errors of the detection stage."""

from thermscout.errors import FrameError


class DetectError(FrameError):
    """A frame the detector cannot use: wrong dtype or units, NaN, a changed size, too few frames."""
