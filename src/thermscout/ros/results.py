"""Scan results as ROS 1 thermscout_msgs messages."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from sensor_msgs.msg import RegionOfInterest

from thermscout.ros.fields import alarm_fields, victim_fields
from thermscout.ros.msgs import Alarm, Victim, VictimArray


def _with_header(cls: type, fields: dict[str, Any], header: Any) -> Any:
    f = dict(fields)
    f["box"] = RegionOfInterest(**f["box"])
    msg = cls(**f)
    msg.header.stamp = header.stamp
    msg.header.frame_id = header.frame_id
    return msg


def victim_msg(v: Mapping[str, Any], header: Any, **size: int | None) -> Victim:
    return _with_header(Victim, victim_fields(v, **size), header)


def alarm_msg(a: Mapping[str, Any], header: Any, **size: int | None) -> Alarm:
    return _with_header(Alarm, alarm_fields(a, **size), header)


def victim_array_msg(victims: list[Mapping[str, Any]], header: Any, *, frame: int, mode: str,
                     **size: int | None) -> VictimArray:
    msg = VictimArray(frame=max(0, int(frame)), mode=str(mode),
                      victims=[victim_msg(v, header, **size) for v in victims])
    msg.header.stamp = header.stamp
    msg.header.frame_id = header.frame_id
    return msg
