"""Scan results (victims.json entries, alarm rows) as the fields of the thermscout messages.

Shared by the ROS 1 messages (:mod:`thermscout.ros.results`) and the ROS 2 ones written to
MCAP (:mod:`thermscout.ros.mcap_out`), so the two cannot drift apart. Needs no rospy.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

NAN = float("nan")


def _num(value: Any) -> float:
    """A float field: None (not measured) -> NaN."""
    if value is None:
        return NAN
    v = float(value)
    return v if math.isfinite(v) else NAN


def roi_fields(box: Any, *, width: int | None = None, height: int | None = None) -> dict[str, Any]:
    """[x, y, w, h] pixels -> RegionOfInterest fields, clipped to the image when its size is known."""
    if box is None or len(box) != 4:
        return {"x_offset": 0, "y_offset": 0, "width": 0, "height": 0, "do_rectify": False}
    x, y, w, h = (float(v) for v in box)
    x0, y0 = max(0, int(round(x))), max(0, int(round(y)))
    x1, y1 = int(round(x + w)), int(round(y + h))
    if width is not None:
        x1 = min(x1, int(width))
    if height is not None:
        y1 = min(y1, int(height))
    return {"x_offset": x0, "y_offset": y0, "width": max(0, x1 - x0), "height": max(0, y1 - y0),
            "do_rectify": False}


def victim_fields(v: Mapping[str, Any], **size: int | None) -> dict[str, Any]:
    """A victims.json entry -> Victim fields (header and box as nested dicts)."""
    return {
        "id": int(v["id"]),
        "box": roi_fields(v.get("box"), **size),
        "verdict": str(v.get("verdict") or "undetermined"),
        "confidence": _num(v.get("confidence")),
        "heart_rate_bpm": _num(v.get("bpm")),
        "heart_rate_confidence": _num(v.get("bpm_confidence")),
        "breathing_rate_bpm": _num(v.get("breaths_per_min")),
        "breathing_confidence": _num(v.get("breath_confidence")),
        "peak_skin_c": _num(v.get("peak_skin_c")),
        "first_seen_s": _num(v.get("first_seen_s")),
        "last_seen_s": _num(v.get("last_seen_s")),
    }


def alarm_fields(a: Mapping[str, Any], **size: int | None) -> dict[str, Any]:
    """An alarm row (``Alarm.to_dict()``) -> Alarm fields."""
    return {
        "id": int(a["id"]),
        "session_id": int(a.get("session_id") or 0),
        "victim_id": int(a.get("victim_id") if a.get("victim_id") is not None else -1),
        "kind": str(a.get("kind") or ""),
        "verdict": str(a.get("verdict") or "undetermined"),
        "box": roi_fields(a.get("box"), **size),
        "frame": max(0, int(a.get("frame") or 0)),
        "temp_max_c": _num(a.get("temp_max_c")),
        "temp_mean_c": _num(a.get("temp_mean_c")),
        "peak_skin_c": _num(a.get("peak_skin_c")),
        "heart_rate_bpm": _num(a.get("bpm")),
        "breathing_rate_bpm": _num(a.get("breaths_per_min")),
        "clip": str(a.get("clip") or ""),
    }
