"""Victims as visualization_msgs/MarkerArray for RViz, in the thermal camera's optical frame.

A thermal image has no depth, so each victim's box is drawn on a plane ``depth_m`` in front of
the camera (x right, y down, z forward, REP 103 optical frame), through the camera's pinhole
``K`` from camera_info, or an assumed horizontal field of view when the camera is uncalibrated.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

from geometry_msgs.msg import Point
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray

# verdict -> RGBA; alive victims stand out, "no vital signs" stays visible but muted
VERDICT_COLOURS = {
    "alive": (0.1, 1.0, 0.2, 1.0),
    "undetermined": (1.0, 0.85, 0.1, 1.0),
    "no-vital-signs": (0.6, 0.6, 0.9, 1.0),
}


def pinhole(width: int, height: int, k: Sequence[float] | None = None, *,
            hfov_deg: float = 50.0) -> tuple[float, float, float, float]:
    """(fx, fy, cx, cy) from camera_info ``K`` (row-major 3x3), or from ``hfov_deg`` if K is 0."""
    if k is not None and len(k) == 9 and k[0] > 0 and k[4] > 0:
        return float(k[0]), float(k[4]), float(k[2]), float(k[5])
    f = 0.5 * width / math.tan(math.radians(hfov_deg) / 2.0)
    return f, f, (width - 1) / 2.0, (height - 1) / 2.0


def _label(v: Mapping[str, Any]) -> str:
    text = f"#{v['id']} {v.get('verdict') or 'undetermined'}"
    if v.get("bpm") is not None:
        text += f" {float(v['bpm']):.0f} bpm"
    if v.get("peak_skin_c") is not None:
        text += f" {float(v['peak_skin_c']):.1f}°C"
    return text


def victim_markers(victims: Sequence[Mapping[str, Any]], header: Any, *,
                   camera: tuple[float, float, float, float], depth_m: float = 2.0,
                   lifetime_s: float = 1.0, ns: str = "thermscout") -> MarkerArray:
    """One box outline (LINE_STRIP) and one label (TEXT_VIEW_FACING) per victim.

    The first marker is DELETEALL, so victims no longer tracked disappear.
    """
    fx, fy, cx, cy = camera
    out = MarkerArray()
    clear = Marker()
    clear.header = header
    clear.ns = ns
    clear.action = Marker.DELETEALL
    out.markers.append(clear)

    def point(u: float, v: float) -> Point:
        return Point(x=(u - cx) / fx * depth_m, y=(v - cy) / fy * depth_m, z=depth_m)

    for v in victims:
        box = v.get("box")
        if box is None or len(box) != 4:
            continue
        x, y, w, h = (float(b) for b in box)
        r, g, b, a = VERDICT_COLOURS.get(str(v.get("verdict")), VERDICT_COLOURS["undetermined"])
        outline = Marker()
        outline.header = header
        outline.ns, outline.id = ns, 2 * int(v["id"])
        outline.type, outline.action = Marker.LINE_STRIP, Marker.ADD
        outline.pose.orientation.w = 1.0
        outline.scale.x = 0.01 * depth_m
        outline.color = ColorRGBA(r, g, b, a)
        outline.points = [point(x, y), point(x + w, y), point(x + w, y + h), point(x, y + h),
                          point(x, y)]
        outline.lifetime.secs = int(lifetime_s)
        outline.lifetime.nsecs = int((lifetime_s % 1) * 1e9)
        label = Marker()
        label.header = header
        label.ns, label.id = ns, 2 * int(v["id"]) + 1
        label.type, label.action = Marker.TEXT_VIEW_FACING, Marker.ADD
        label.pose.position = point(x + w / 2.0, y)
        label.pose.position.y -= 0.04 * depth_m
        label.pose.orientation.w = 1.0
        label.scale.z = 0.05 * depth_m
        label.color = ColorRGBA(r, g, b, a)
        label.text = _label(v)
        label.lifetime = outline.lifetime
        out.markers.append(outline)
        out.markers.append(label)
    return out
