"""thermscout_msgs: shipped genpy code is current, fields map the pipeline's dicts, MCAP decodes."""

from __future__ import annotations

import math
from io import BytesIO
from pathlib import Path

import numpy as np
import pytest

from thermscout.ros import missing_ros
from thermscout.ros.fields import alarm_fields, roi_fields, victim_fields
from thermscout.types import Frame, Units

VICTIM = {
    "id": 4, "verdict": "alive", "bpm": 72.5, "breaths_per_min": 14.0, "confidence": 0.8,
    "bpm_confidence": 0.7, "breath_confidence": None, "first_seen_s": 1.25, "last_seen_s": 9.5,
    "box": [10.4, 20.6, 30.0, 40.0], "peak_skin_c": 35.2, "visible": True, "evidence": {},
}
ALARM = {
    "id": 2, "session_id": 1, "victim_id": 4, "kind": "person", "t_s": 3.0, "frame": 90,
    "box": [300, 250, 40, 40], "temp_max_c": 36.0, "temp_mean_c": 31.0, "peak_skin_c": None,
    "bpm": None, "breaths_per_min": None, "verdict": "undetermined", "clip": None,
    "raised_at": "2026-01-01T00:00:00Z", "acked_at": None,
}


def test_victim_fields_map_the_victims_json_entry() -> None:
    f = victim_fields(VICTIM)
    assert f["id"] == 4 and f["verdict"] == "alive"
    assert f["heart_rate_bpm"] == 72.5 and f["breathing_rate_bpm"] == 14.0
    assert f["heart_rate_confidence"] == 0.7 and math.isnan(f["breathing_confidence"])
    assert f["box"] == {"x_offset": 10, "y_offset": 21, "width": 30, "height": 40,
                        "do_rectify": False}


def test_alarm_fields_none_is_nan_and_box_clipped_to_image() -> None:
    f = alarm_fields(ALARM, width=320, height=256)
    assert math.isnan(f["peak_skin_c"]) and math.isnan(f["heart_rate_bpm"])
    assert f["clip"] == "" and f["kind"] == "person" and f["frame"] == 90
    assert f["box"]["width"] == 20 and f["box"]["height"] == 6  # 300+40 > 320, 250+40 > 256


def test_roi_of_negative_origin_is_clipped() -> None:
    assert roi_fields([-5.0, -2.0, 10.0, 4.0]) == {
        "x_offset": 0, "y_offset": 0, "width": 5, "height": 2, "do_rectify": False}


needs_ros = pytest.mark.skipif(missing_ros() is not None, reason=str(missing_ros()))


@needs_ros
def test_shipped_code_matches_the_msg_files(tmp_path: Path) -> None:
    from thermscout.ros.genmsg import GEN_DIR, GENMSG_PY, PACKAGE, generate

    if not GENMSG_PY.exists():
        pytest.skip(f"{GENMSG_PY} is not installed")
    fresh = generate(tmp_path) / "msg"
    shipped = GEN_DIR / PACKAGE / "msg"
    names = sorted(p.name for p in fresh.glob("*.py"))
    assert names == sorted(p.name for p in shipped.glob("*.py"))
    for name in names:
        assert (fresh / name).read_text() == (shipped / name).read_text(), (
            f"{name} is stale: run python -m thermscout.ros.genmsg")


@needs_ros
def test_victim_array_survives_serialisation() -> None:
    from std_msgs.msg import Header

    from thermscout.ros.msgs import VictimArray
    from thermscout.ros.results import alarm_msg, victim_array_msg

    header = Header(frame_id="thermal_camera")
    msg = victim_array_msg([VICTIM], header, frame=12, mode="still")
    buf = BytesIO()
    msg.serialize(buf)
    back = VictimArray().deserialize(buf.getvalue())
    v = back.victims[0]
    assert back.frame == 12 and back.mode == "still" and v.id == 4 and v.verdict == "alive"
    assert v.heart_rate_bpm == pytest.approx(72.5) and math.isnan(v.breathing_confidence)
    assert v.header.frame_id == "thermal_camera" and v.box.width == 30
    assert alarm_msg(ALARM, header).id == 2


@needs_ros
def test_victims_become_markers() -> None:
    from std_msgs.msg import Header
    from visualization_msgs.msg import Marker

    from thermscout.ros.markers import pinhole, victim_markers

    cam = pinhole(320, 256, [0.0] * 9, hfov_deg=50.0)
    out = victim_markers([VICTIM], Header(frame_id="thermal_camera"), camera=cam, depth_m=2.0)
    kinds = [m.type for m in out.markers]
    assert out.markers[0].action == Marker.DELETEALL
    assert kinds[1:] == [Marker.LINE_STRIP, Marker.TEXT_VIEW_FACING]
    box = out.markers[1].points
    fx = cam[0]
    assert box[1].x - box[0].x == pytest.approx(30.0 / fx * 2.0)  # box width on the 2 m plane
    assert all(p.z == 2.0 for p in box) and "72 bpm" in out.markers[2].text
    # a calibrated K wins over the assumed field of view
    assert pinhole(320, 256, [400.0, 0, 150.0, 0, 410.0, 120.0, 0, 0, 1])[:2] == (400.0, 410.0)


def test_mcap_results_decode_as_ros2(tmp_path: Path) -> None:
    pytest.importorskip("mcap_ros2")
    from mcap_ros2.reader import read_ros2_messages

    from thermscout.ros.mcap_out import McapResults

    temp_k = np.full((8, 10), 295.0, np.float32)
    temp_k[2:5, 3:6] = 309.25
    color = np.zeros((8, 10, 3), np.uint8)
    color[..., 0] = 255  # blue in BGR
    path = tmp_path / "out.mcap"
    with McapResults(path) as out:
        for i in range(3):
            out.write(1_000_000_000 + i * 33_333_333, frame_id="cam",
                      frame=Frame(temp_k, i / 30, Units.KELVIN, i), color_bgr=color,
                      victims=[VICTIM], alarms=[ALARM] if i == 2 else [], frame_index=i,
                      mode="still")
    got: dict[str, list] = {}
    for m in read_ros2_messages(str(path)):
        got.setdefault(m.channel.topic, []).append(m)
    assert {t: len(v) for t, v in got.items()} == {
        "/thermal/image_raw": 3, "/thermscout/image_color": 3, "/thermscout/victims": 3,
        "/thermscout/alarms": 1}
    raw = got["/thermal/image_raw"][0].ros_msg
    assert raw.encoding == "mono16" and raw.width == 10
    ck = np.frombuffer(bytes(raw.data), np.uint16).reshape(8, 10)
    assert ck[3, 4] == 30925 and ck[0, 0] == 29500
    rgb = got["/thermscout/image_color"][0].ros_msg
    assert rgb.encoding == "rgb8" and bytes(rgb.data)[:3] == b"\x00\x00\xff"
    va = got["/thermscout/victims"][2].ros_msg
    assert va.frame == 2 and va.victims[0].id == 4 and va.victims[0].verdict == "alive"
    assert got["/thermscout/victims"][1].log_time_ns == 1_033_333_333
    assert got["/thermscout/alarms"][0].ros_msg.victim_id == 4
    assert got["/thermscout/alarms"][0].schema.name == "thermscout_msgs/msg/Alarm"


def test_fast_centikelvin_equals_the_exact_conversion() -> None:
    from thermscout.radiometry import kelvin_to_centikelvin
    from thermscout.ros.units import kelvin_to_centikelvin_f32

    rng = np.random.default_rng(3)
    temp_k = np.concatenate([
        (250.0 + 150.0 * rng.random(20000)),
        np.arange(29000, 31000) / 100.0 + 0.005,  # exactly on the rounding step
        [0.0, -5.0, 655.35, 700.0],
    ]).astype(np.float32)
    fast, exact = kelvin_to_centikelvin_f32(temp_k), kelvin_to_centikelvin(temp_k)
    assert fast.dtype == np.uint16
    assert np.abs(fast.astype(int) - exact.astype(int)).max() <= 1  # ties may round either way
    assert np.mean(fast[:20000] != exact[:20000]) < 0.005
    assert list(fast[-4:]) == [0, 0, 65535, 65535]
