"""Tracking with persistent victim ids, and the liveness verdict per victim."""

from thermscout.track.liveness import (
    ALIVE,
    NO_VITAL_SIGNS,
    UNDETERMINED,
    VERDICTS,
    LivenessJudge,
    Verdict,
)
from thermscout.track.tracker import Track, Tracker, TrackUpdate, iou_matrix

__all__ = [
    "ALIVE",
    "NO_VITAL_SIGNS",
    "UNDETERMINED",
    "VERDICTS",
    "LivenessJudge",
    "Track",
    "TrackUpdate",
    "Tracker",
    "Verdict",
    "iou_matrix",
]
