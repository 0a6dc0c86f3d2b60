"""The station's results as ROS 2 messages in one MCAP file (Foxglove opens it directly).

Topics: ``/thermal/image_raw`` (mono16 centikelvin or mono8, as received),
``/thermscout/image_color`` (rgb8), ``/thermscout/victims`` (thermscout_msgs/msg/VictimArray),
``/thermscout/alarms`` (thermscout_msgs/msg/Alarm). CDR encoding and ``ros2msg`` schemas come
from rosbags' type store, with the thermscout messages registered from the same ``.msg`` files
as the ROS 1 ones. Needs no rospy.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from mcap.writer import Writer
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

from thermscout.errors import SourceError
from thermscout.radiometry import to_kelvin
from thermscout.ros.fields import alarm_fields, victim_fields
from thermscout.ros.genmsg import MSG_DIR, PACKAGE
from thermscout.ros.units import kelvin_to_centikelvin_f32
from thermscout.types import Frame

IMAGE = "sensor_msgs/msg/Image"
VICTIMS = f"{PACKAGE}/msg/VictimArray"
ALARM = f"{PACKAGE}/msg/Alarm"


def typestore() -> Any:
    """ROS 2 Humble types plus thermscout_msgs."""
    ts = get_typestore(Stores.ROS2_HUMBLE)
    types: dict[str, Any] = {}
    for f in sorted(MSG_DIR.glob("*.msg")):
        types.update(get_types_from_msg(f.read_text(), f"{PACKAGE}/msg/{f.stem}"))
    ts.register(types)
    return ts


class McapResults:
    """Writes results frame by frame; ``close()`` finishes the file (also as context manager)."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        try:
            self._file = open(self.path, "wb")  # noqa: SIM115
        except OSError as err:
            raise SourceError(f"cannot write {self.path}: {err}") from err
        self._writer = Writer(self._file)
        self._writer.start(profile="ros2", library="thermscout")
        self._ts = typestore()
        self._schemas: dict[str, int] = {}
        self._channels: dict[str, int] = {}
        self._seq = 0
        self.messages = 0

    def _channel(self, topic: str, typename: str) -> int:
        if topic not in self._channels:
            if typename not in self._schemas:
                text, _ = self._ts.generate_msgdef(typename, ros_version=2)
                self._schemas[typename] = self._writer.register_schema(
                    name=typename, encoding="ros2msg", data=text.encode()
                )
            self._channels[topic] = self._writer.register_channel(
                topic=topic, message_encoding="cdr", schema_id=self._schemas[typename]
            )
        return self._channels[topic]

    def _write(self, topic: str, typename: str, msg: Any, t_ns: int) -> None:
        data = self._ts.serialize_cdr(msg, typename)
        self._writer.add_message(channel_id=self._channel(topic, typename), log_time=t_ns,
                                 publish_time=t_ns, data=data, sequence=self._seq)
        self._seq += 1
        self.messages += 1

    def _header(self, t_ns: int, frame_id: str) -> Any:
        t = self._ts.types
        return t["std_msgs/msg/Header"](
            stamp=t["builtin_interfaces/msg/Time"](sec=t_ns // 1_000_000_000,
                                                   nanosec=t_ns % 1_000_000_000),
            frame_id=frame_id,
        )

    def _image(self, arr: np.ndarray, encoding: str, header: Any) -> Any:
        a = np.ascontiguousarray(arr)
        channels = a.shape[2] if a.ndim == 3 else 1
        return self._ts.types[IMAGE](
            header=header, height=a.shape[0], width=a.shape[1], encoding=encoding,
            is_bigendian=0, step=a.shape[1] * channels * a.dtype.itemsize,
            data=a.view(np.uint8).reshape(-1),
        )

    def _nested(self, typename: str, fields: Mapping[str, Any], header: Any) -> Any:
        t = self._ts.types
        f = dict(fields)
        f["box"] = t["sensor_msgs/msg/RegionOfInterest"](**f["box"])
        return t[typename](header=header, **f)

    def write(self, t_ns: int, *, frame_id: str, frame: Frame | None = None,
              color_bgr: np.ndarray | None = None,
              victims: Sequence[Mapping[str, Any]] = (), alarms: Sequence[Mapping[str, Any]] = (),
              frame_index: int = 0, mode: str = "") -> None:
        """One processed image: the thermal frame, its false colour, victims, new alarms."""
        header = self._header(int(t_ns), frame_id)
        size: dict[str, int | None] = {"width": None, "height": None}
        if frame is not None:
            size = {"width": frame.shape[1], "height": frame.shape[0]}
            if frame.radiometric:
                raw, enc = kelvin_to_centikelvin_f32(to_kelvin(frame).data), "mono16"
            else:
                raw, enc = frame.data, "mono8"
            self._write("/thermal/image_raw", IMAGE, self._image(raw, enc, header), t_ns)
        if color_bgr is not None:
            rgb = np.ascontiguousarray(color_bgr[:, :, ::-1])
            self._write("/thermscout/image_color", IMAGE, self._image(rgb, "rgb8", header), t_ns)
        victim_msgs = [self._nested(f"{PACKAGE}/msg/Victim", victim_fields(v, **size), header)
                       for v in victims]
        self._write("/thermscout/victims", VICTIMS,
                    self._ts.types[VICTIMS](header=header, frame=max(0, frame_index), mode=mode,
                                            victims=victim_msgs), t_ns)
        for a in alarms:
            self._write("/thermscout/alarms", ALARM,
                        self._nested(ALARM, alarm_fields(a, **size), header), t_ns)

    def close(self) -> None:
        if self._file.closed:
            return
        self._writer.finish()
        self._file.close()

    def __enter__(self) -> McapResults:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
