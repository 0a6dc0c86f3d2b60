"""The scale prior: expected person size from the camera pose, and what the detector does with it."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import cv2
import numpy as np
import pytest

from thermscout.cli import main
from thermscout.detect import Detector, GroundView
from thermscout.errors import ConfigError
from thermscout.types import Frame, Units

ROOT = Path(__file__).resolve().parents[2]
HIT_UAV = ROOT.parent / "shared" / "data" / "hit_uav"


def _body(alpha: float) -> float:
    return math.sqrt(0.5 * (1.7 * math.cos(alpha) + 0.3 * math.sin(alpha)))


def test_person_size_follows_the_ground_geometry():
    # camera 1 m up, looking level, f = 500 px: a person 5 m away has their feet on the ray
    # depressed by atan(1/5), i.e. at row c_y + f / 5
    view = GroundView(1.0, 0.0, 500.0)
    alpha = math.atan(1 / 5)
    assert view.person_px(128 + 500 / 5, 256) == pytest.approx(500 / math.hypot(5, 1) * _body(alpha), rel=1e-6)
    near, far = view.person_px(np.array([128 + 500 / 2.5, 128 + 500 / 10]), 256)
    assert near > 1.9 * far  # twice as far, about half the size
    assert np.isnan(view.person_px(100.0, 256))  # above the horizon: no ground there
    # straight down from 100 m: the image centre is 100 m away, the person seen from above
    top = GroundView(100.0, 90.0, 1000.0)
    assert top.person_px(256.0, 512) == pytest.approx(10.0 * math.sqrt(0.5 * 0.3), rel=1e-6)


def test_plausible_sizes():
    view = GroundView(100.0, 90.0, 1000.0)  # expected √(w·h) ≈ 3.9 px at the centre
    e = float(view.person_px(256.0, 512))
    boxes = np.array([[300, 250, e, e], [300, 240, 4 * e, 4 * e], [300, 254, 0.15 * e, 0.15 * e]])
    boxes[:, 1] = 256 - boxes[:, 3]  # feet on the centre row
    assert view.plausible(boxes, (512, 640)).tolist() == [True, False, False]
    edge = boxes.copy()
    edge[:, 0] = 640 - edge[:, 2]  # on the image's edge: maybe part of a person, only too large is out
    assert view.plausible(edge, (512, 640)).tolist() == [True, False, True]
    level = GroundView(1.0, 0.0, 500.0)
    assert level.plausible(np.array([[10, 0, 200, 60]]), (256, 320)).tolist() == [True]  # above the horizon


def test_a_person_hidden_to_the_waist_is_still_plausible():
    # camera 1.2 m up, 5° down, f = 400: a person 8 m away behind a 0.9 m wall
    view, f, d = GroundView(1.2, 5.0, 400.0), 400.0, 8.0

    def row(height_m):
        return 128 + f * math.tan(math.atan((1.2 - height_m) / d) - math.radians(5.0))

    top, bottom = row(1.7), row(0.9)
    box = np.array([[100.0, top, 0.5 * f / d, bottom - top]])
    q_feet = math.sqrt(box[0, 2] * box[0, 3]) / float(view.person_px(bottom, 256))
    assert q_feet > 2.4  # read from the bottom row alone: too far, so too large
    assert float(view.person_px_from_head(top, 256)) == pytest.approx(f / math.hypot(d, 0.5) * 0.92, rel=0.05)
    assert view.plausible(box, (256, 320)).tolist() == [True]
    car = np.array([[60.0, row(1.5), 4.5 * f / d, row(0.0) - row(1.5)]])  # a warm car, same distance
    assert view.plausible(car, (256, 320)).tolist() == [False]  # too large by either reading


@pytest.mark.parametrize("args", [(0.0, 30.0, 1000.0), (50.0, 95.0, 1000.0), (50.0, 30.0, float("nan"))])
def test_bad_poses_are_refused(args):
    with pytest.raises(ConfigError):
        GroundView(*args)


def _aerial_frame() -> tuple[Frame, tuple[int, int, int, int], tuple[int, int, int, int]]:
    """An 8-bit aerial frame: a person-sized warm blob and a car-sized one on textured ground."""
    rng = np.random.default_rng(4)
    img = 90 + cv2.GaussianBlur(rng.normal(0, 1, (512, 640)).astype(np.float32), (0, 0), 3) * 20
    yy, xx = np.mgrid[0:512, 0:640]
    person = ((xx - 200) / 3.5) ** 2 + ((yy - 256) / 5.5) ** 2 < 1
    car = ((xx - 420) / 9.0) ** 2 + ((yy - 250) / 18.0) ** 2 < 1
    img[person | car] = 200
    img += rng.normal(0, 1.5, img.shape)
    frame = Frame(np.clip(img, 0, 255).astype(np.uint8), 0.0, Units.AGC)
    return frame, (196, 250, 9, 13), (411, 232, 19, 37)


def _best(dets, box) -> float:
    hit = [s for b, s in zip(dets.boxes_xywh, dets.scores) if abs(b[0] - box[0]) < 6 and abs(b[1] - box[1]) < 6]
    return max(hit, default=0.0)


def test_detector_caps_what_cannot_be_a_person_there():
    frame, person, car = _aerial_frame()
    plain = Detector(mode="single", min_area_frac=1 / 20000, min_score=0.0).update(frame)
    assert _best(plain, person) >= 0.5 and _best(plain, car) >= 0.5  # heat alone: both
    # 100 m straight down, 25 mm lens at 17 µm pixels: a person is ≈ 5.7 px, the car ≈ 4× that
    view = GroundView(100.0, 90.0, 1471.0)
    prior = Detector(mode="single", min_area_frac=1 / 20000, min_score=0.0, ground=view).update(frame)
    assert _best(prior, person) >= 0.5 and 0.0 < _best(prior, car) <= 0.3
    # per frame: a camera ten times lower makes the car person-sized and the person a speck
    low = Detector(mode="single", min_area_frac=1 / 20000, min_score=0.0).update(frame, ground=GroundView(10.0, 90.0, 1471.0))
    assert _best(low, car) >= 0.5 and _best(low, person) <= 0.3


def test_cli_poses(tmp_path: Path):
    frame, person, car = _aerial_frame()
    folder = tmp_path / "imgs"
    folder.mkdir()
    cv2.imwrite(str(folder / "0_100_90_0_00001.png"), frame.data)
    cv2.imwrite(str(folder / "0_025_90_0_00002.png"), frame.data)
    poses = tmp_path / "poses.csv"
    out = subprocess.run([sys.executable, str(ROOT / "scripts" / "hit_uav_poses.py"), str(folder)],
                         capture_output=True, text=True, check=True).stdout
    assert out.splitlines() == ["file,height_m,pitch_deg", "0_025_90_0_00002.png,25,90", "0_100_90_0_00001.png,100,90"]
    poses.write_text(out)
    js = tmp_path / "d.json"
    assert main(["detect", str(folder), "--mode", "single", "--json", str(js), "--poses", str(poses),
                 "--focal-px", "1471", "--min-area-frac", "0.00005", "--min-score", "0"]) == 0
    frames = {f["file"]: f["detections"] for f in json.loads(js.read_text())["frames"]}

    def score(name, box):
        return max((d["score"] for d in frames[name] if abs(d["box_xywh"][0] - box[0]) < 6), default=0.0)

    assert score("0_100_90_0_00001.png", car) <= 0.3 < 0.5 <= score("0_100_90_0_00001.png", person)
    assert score("0_025_90_0_00002.png", car) >= 0.5


@pytest.mark.parametrize("extra,needle", [
    (["--focal-px", "1000"], "needs a camera pose"),
    (["--camera-height", "10", "--pitch", "30"], "needs --focal-px"),
    (["--camera-height", "10", "--focal-px", "900"], "together"),
    (["--poses", "{bad}", "--focal-px", "900"], "header"),
    (["--poses", "{short}", "--focal-px", "900"], "line 2"),
])
def test_cli_pose_errors(tmp_path: Path, extra: list[str], needle: str):
    frame, _, _ = _aerial_frame()
    cv2.imwrite(str(tmp_path / "a.png"), frame.data)
    (tmp_path / "bad.csv").write_text("name,alt\na.png,3\n")
    (tmp_path / "short.csv").write_text("file,height_m,pitch_deg\na.png,3\n")
    extra = [a.format(bad=tmp_path / "bad.csv", short=tmp_path / "short.csv") for a in extra]
    out = subprocess.run([sys.executable, "-m", "thermscout.cli", "detect", str(tmp_path / "a.png"), "--mode", "single",
                          "--json", str(tmp_path / "o.json"), *extra], capture_output=True, text=True, timeout=120)
    assert out.returncode == 2 and "Traceback" not in out.stderr and needle in out.stderr


@pytest.mark.skipif(not (HIT_UAV / "test").is_dir(), reason="../shared/data/hit_uav not present")
def test_hit_uav_names_give_a_pose_for_every_image():
    out = subprocess.run([sys.executable, str(ROOT / "scripts" / "hit_uav_poses.py"), str(HIT_UAV / "test")],
                         capture_output=True, text=True, check=True).stdout.splitlines()
    assert out[0] == "file,height_m,pitch_deg" and len(out) - 1 == len(list((HIT_UAV / "test").glob("*.jpg")))
    heights = [int(r.split(",")[1]) for r in out[1:]]
    pitches = [int(r.split(",")[2]) for r in out[1:]]
    assert 60 <= min(heights) and max(heights) <= 130 and 30 <= min(pitches) and max(pitches) <= 90
