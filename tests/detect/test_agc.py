"""8-bit AGC frames: a lamp in view stretches the gain, and people must still be found."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from thermscout.boxes import iou as _iou
from thermscout.detect import Detector
from thermscout.errors import ConfigError
from thermscout.synth import generate
from thermscout.types import Frame, Units

from .test_occlusion import _matches


@pytest.fixture(scope="module")
def agc_hall():
    """90 frames of surveillance-still as an 8-bit camera with automatic gain shows them (a
    400+ K lamp and a radiator in view), with the true boxes per frame."""
    scene = generate("surveillance-still", seed=0, frames=90, units="agc")
    frames = list(scene.frames())
    truth = [[p["box_xywh"] for p in f["people"]] for f in scene.truth["frames"]]
    return frames, truth


def _sensitivity(frames, truth, **kw) -> float:
    det = Detector(mode="still", fps=30.0, **kw)
    found = total = 0
    for f, boxes in zip(frames, truth):
        found += _matches(boxes, det.update(f).boxes_xywh)
        total += len(boxes)
    return found / total


def test_people_are_found_in_agc_frames_with_a_lamp_in_view(agc_hall):
    frames, truth = agc_hall
    assert frames[0].units is Units.AGC and sum(map(len, truth)) > 200
    contrast = _sensitivity(frames, truth)
    paper = _sensitivity(frames, truth, agc_threshold="paper")
    # the paper's ratio to the frame mean: the lamp leaves the mean so low that skin counts as
    # incandescent and clothing stays under (5/4)(γ + σ)
    assert contrast >= 0.85
    assert paper <= 0.5


def test_agc_threshold_must_be_known():
    with pytest.raises(ConfigError, match="agc_threshold"):
        Detector(agc_threshold="ratio")


def _near_person_saturated(with_person: bool = True, person: float = 255.0, stone: float = 0.3 * 215.0,
                           hot_objects: bool = True):
    """An 8-bit frame whose linear AGC clips below a near person's clothing: the person (a body
    outline 50 x 90 px) at full scale but for a cooler belt (legs and trunk saturate apart),
    beside a lamp and an engine block also at full scale and a sun-warmed stone a third of the
    way up the scale (``hot_objects=False``: no lamp and no engine)."""
    rng = np.random.default_rng(3)
    img = 40.0 + cv2.GaussianBlur(rng.normal(0, 6, (256, 320)), (0, 0), 2.0)
    body = np.zeros((256, 320), np.uint8)
    cv2.circle(body, (80, 70), 9, 1, -1)                      # head
    cv2.rectangle(body, (66, 80), (94, 125), 1, -1)           # torso
    cv2.rectangle(body, (56, 82), (62, 122), 1, -1)           # arms
    cv2.rectangle(body, (98, 82), (104, 122), 1, -1)
    cv2.rectangle(body, (67, 126), (77, 160), 1, -1)          # legs
    cv2.rectangle(body, (83, 126), (93, 160), 1, -1)
    cv2.rectangle(body, (56, 80), (104, 84), 1, -1)           # shoulders
    if with_person:
        img = np.where(cv2.GaussianBlur(body.astype(np.float32), (0, 0), 1.0) > 0.5, person, img)
        img[124:129, 60:100] = np.where(img[124:129, 60:100] > 0.98 * person, 170.0, img[124:129, 60:100])  # a belt
    if hot_objects:
        cv2.circle(img, (250, 30), 3, 255.0, -1)              # lamp
        cv2.rectangle(img, (200, 150), (244, 176), 255.0, -1)  # engine block
    yy, xx = np.mgrid[0:256, 0:320]
    img[((xx - 160) / 9.0) ** 2 + ((yy - 210) / 6.0) ** 2 < 1.0] = 40.0 + stone
    frame = Frame(np.clip(img + rng.normal(0, 1.0, img.shape), 0, 255).astype(np.uint8), 0.0, Units.AGC, 0)
    return frame, (56, 61, 49, 100)


def _score_at(dets, x0, y0):
    return max([s for (x, y, w, h), s in zip(dets.boxes_xywh, dets.scores) if x <= x0 < x + w and y <= y0 < y + h],
               default=0.0)


def test_a_near_person_saturating_the_agc_is_a_person_not_an_incandescent_spot(iou):
    frame, person = _near_person_saturated()
    dets = Detector(mode="single", min_score=0.0).update(frame)
    found = [(b, s) for b, s in zip(dets.boxes_xywh, dets.scores) if iou(b, person) >= 0.8]  # legs too
    assert found and max(s for _, s in found) >= 0.5
    assert _score_at(dets, 250, 30) < 0.5   # the lamp stays incandescent
    assert _score_at(dets, 222, 163) < 0.5  # the engine block too (it fills its box)


def test_a_near_person_saturating_the_agc_with_nothing_else_at_the_top_is_found(iou):
    """The same person, and no lamp or engine: every pixel at the top of the scale is theirs."""
    frame, person = _near_person_saturated(hot_objects=False)
    for side in (None, True):
        dets = Detector(mode="single", side_view=side).update(frame)
        assert any(iou(b, person) >= 0.8 for b in dets.boxes_xywh)


@pytest.mark.parametrize("with_person", [True, False])
def test_a_faint_stone_beside_a_saturated_body_is_no_person(with_person):
    # the saturated body's top is a level skin reaches, twice as far up as clothing: the stone
    # stands under 0.4 of the way to it.  Without a body an 8-bit frame has no skin level.
    frame, _ = _near_person_saturated(with_person)
    dets = Detector(mode="single", min_score=0.0).update(frame)
    assert (_score_at(dets, 160, 210) < 0.5) == with_person


@pytest.mark.parametrize(("stone", "faint"), [(25.0, True), (45.0, False)])
def test_a_stone_is_faint_beside_a_person_whose_warmest_pixel_it_falls_far_short_of(stone, faint):
    # A linear gain keeps ratios: a person's warmest pixel (150 levels up) is no warmer than skin,
    # so a stone 25 levels up stands under a fifth of the way to skin; 45 levels up it may not.
    frame, person = _near_person_saturated(True, person=190.0, stone=stone)
    dets = Detector(mode="single", min_score=0.0).update(frame)
    assert (_score_at(dets, 160, 210) < 0.5) == faint
    assert _score_at(dets, 80, 100) >= 0.5


def _bright_street_with_a_lamp():
    """8-bit frames of a still camera whose gain stretched a night street to mid-grey (mean ~80,
    so the paper's θ_i = 3.75 × the mean lies past the scale): a lamp's core at full scale with its
    glow, and a person (170 levels)."""
    rng = np.random.default_rng(5)
    yy, xx = np.mgrid[0:120, 0:160]
    img = 80.0 + 175.0 * np.exp(-(((xx - 30) ** 2 + (yy - 20) ** 2) / (2 * 2.5 ** 2)))
    img[(xx - 30) ** 2 + (yy - 20) ** 2 <= 4] = 255.0
    img[55:60, 101:105] = 170.0  # head
    img[60:75, 100:106] = 170.0  # trunk
    img[75:90, 100:102] = 170.0  # legs
    img[75:90, 104:106] = 170.0
    return [Frame(np.clip(img + rng.normal(0, 1.0, img.shape), 0, 255).astype(np.uint8), t / 30.0, Units.AGC, t)
            for t in range(4)]


@pytest.mark.parametrize(("side_view", "lamp_counts"), [(None, False), (False, True)])
def test_a_saturated_lamp_seen_from_the_side_is_incandescent_even_past_the_papers_level(side_view, lamp_counts):
    det = Detector(mode="still", min_score=0.0, side_view=side_view)
    for f in _bright_street_with_a_lamp():
        dets = det.update(f)
    assert (_score_at(dets, 30, 20) >= 0.5) == lamp_counts  # from above a saturated spot may be a person
    assert _score_at(dets, 102, 75) >= 0.5


def test_a_lamp_with_its_glow_is_no_saturated_body_on_a_small_sensor():
    """160 x 120, a dark room: a lamp's saturated core and the glow round it hold 12 B_min past
    half-way to the incandescent level, less than the 1 % of the view a body must fill to saturate
    the gain."""
    rng = np.random.default_rng(6)
    yy, xx = np.mgrid[0:120, 0:160]
    r2 = (xx - 48) ** 2 + (yy - 7) ** 2
    img = 20.0 + 235.0 * np.exp(-r2 / (2 * 3.0 ** 2))
    img[r2 <= 4] = 255.0  # the core, with the fitting's hot spokes
    img[7, 43:54] = 255.0
    img[2:13, 48] = 255.0
    frames = [Frame(np.clip(img + rng.normal(0, 1.0, img.shape), 0, 255).astype(np.uint8), t / 30.0, Units.AGC, t)
              for t in range(4)]
    det = Detector(mode="still", min_score=0.0)
    for f in frames:
        dets = det.update(f)
    assert _score_at(dets, 48, 7) < 0.5


def test_an_engine_block_with_legs_across_it_stays_incandescent(iou):
    """Two walkers (150 levels) whose legs cross a saturated engine block: the block with the
    legs' gaps in it is no body outline, and the walkers come out on their own."""
    rng = np.random.default_rng(7)
    img = 40.0 + cv2.GaussianBlur(rng.normal(0, 6, (256, 320)), (0, 0), 2.0)
    img[150:178, 96:150] = 255.0                    # the engine block
    people = []
    for x in (101, 125):
        walker = np.zeros((256, 320), bool)
        walker[122:130, x + 4:x + 12] = True        # head
        walker[130:150, x:x + 16] = True            # trunk
        walker[150:184, x + 1:x + 6] = True         # legs, across the block and below it
        walker[150:184, x + 10:x + 15] = True
        img[walker] = 150.0
        people.append((x, 122, 16, 62))
    frame = Frame(np.clip(img + rng.normal(0, 1.0, img.shape), 0, 255).astype(np.uint8), 0.0, Units.AGC, 0)
    dets = Detector(mode="single", min_score=0.0).update(frame)
    for person in people:
        assert any(iou(b, person) >= 0.8 and s >= 0.5 for b, s in zip(dets.boxes_xywh, dets.scores))  # no engine in it


@pytest.mark.parametrize("pocket", [245.0, 225.0])
def test_the_unsaturated_pockets_of_a_hot_block_are_no_person(pocket, iou):
    """An engine block clipped at the top of an 8-bit gain, seen from the side, with pockets of
    its texture under the clip (oval dips to ``pocket`` levels, 10 × 24 px and 8 × 20 px): they
    are the block, not warm people in it; a walker (150 levels) beside the block is still found."""
    rng = np.random.default_rng(3)
    img = 70.0 + cv2.GaussianBlur(rng.normal(0, 6, (256, 320)), (0, 0), 2.0)
    img[120:124, 120:128] = 150.0                   # the walker: head,
    img[124:150, 116:132] = 150.0                   # trunk and legs
    img[150:182, 117:122] = 150.0
    img[150:182, 126:131] = 150.0
    img = np.clip(img + rng.normal(0, 1.0, img.shape), 0, 255)
    block = np.zeros(img.shape, np.uint8)
    block[160:190, 180:260] = 1
    for centre, axes in (((190, 175), (5, 12)), ((234, 174), (4, 10))):
        cv2.ellipse(block, centre, axes, 0, 0, 360, 2, -1)
    img[block == 1] = 255.0
    img[block == 2] = np.clip(pocket + rng.normal(0, 2.0, int((block == 2).sum())), 0, 254)
    frame = Frame(img.astype(np.uint8), 0.0, Units.AGC, 0)
    dets = Detector(mode="single", side_view=True).update(frame)
    assert any(iou(b, (116, 120, 16, 62)) >= 0.8 for b in dets.boxes_xywh)
    assert [b for b in dets.boxes_xywh if b[0] >= 176 and b[1] >= 156] == []


def test_a_radiator_whose_hot_fins_were_removed_still_fills_its_box():
    # An 8-bit frame: a radiator (150–190 levels) whose fins' tops pass the hot level (2 px hot in
    # every 6 along its top rows).  The hot pixels, their glow band and the fin gaps the seed
    # erosion took are the radiator's: it is a filled rectangle, no person; the person beside it is.
    rng = np.random.default_rng(5)
    h, w = 256, 320
    img = np.full((h, w), 10.0, np.float32)
    yy, xx = np.mgrid[0:h, 0:w]
    img[90:120, 180:250] = np.linspace(190, 145, 30)[:, None]
    img[92:99, 180:250][:, (np.arange(70) % 6) < 2] = 210.0
    img[((xx - 80) / 10.0) ** 2 + ((yy - 130) / 32.0) ** 2 < 1.0] = 60.0
    img[((xx - 80) / 5.0) ** 2 + ((yy - 96) / 6.0) ** 2 < 1.0] = 100.0
    img = np.clip(img + rng.normal(0, 0.7, img.shape), 0, 255).astype(np.uint8)
    dets = Detector(mode="single", side_view=True, min_score=0.0).update(Frame(img, 0.0, Units.AGC, 0))
    assert 0.0 < _score_at(dets, 215, 110) < 0.5
    assert _score_at(dets, 80, 120) >= 0.5


def _walker_at_radiator(t: int, rng, radiator: float = 170.0, start: int = 40, body: float = 60.0,
                        other: bool = False) -> np.ndarray:
    # An 8-bit still view: a radiator (filled) and a person (body 60, head 100) who stands apart
    # for ``start`` frames, then walks in front of the radiator's left end; ``other``: a second
    # person, alike, standing at the left.
    h, w = 256, 320
    img = np.full((h, w), 10.0, np.float32)
    yy, xx = np.mgrid[0:h, 0:w]
    img[90:120, 180:250] = radiator
    cx = 60.0 if t < start else 175.0 + (t - start)
    for x in (cx, 40.0) if other else (cx,):
        img[((xx - x) / 10.0) ** 2 + ((yy - 130) / 32.0) ** 2 < 1.0] = body
        img[((xx - x) / 5.0) ** 2 + ((yy - 96) / 6.0) ** 2 < 1.0] = 100.0
    return np.clip(img + rng.normal(0, 0.7, img.shape), 0, 255).astype(np.uint8)


@pytest.mark.parametrize(("radiator", "least_iou"), [(90.0, 0.6), (170.0, 0.85)])
def test_a_walker_in_front_of_a_remembered_radiator_is_cut_from_it(radiator, least_iou):
    # The radiator was seen on its own for over a second; the walker who then makes one blob with
    # it is reported with their own box, the radiator's far end in no detection.  At 90 levels
    # it stands too little over the walker for the one-frame rule (cut_fixtures); at 170 the
    # walker's head in front of it (100 levels, far from its remembered 170) stays theirs.
    rng = np.random.default_rng(6)
    det = Detector(mode="still", fps=30.0)
    for t in range(56):
        dets = det.update(Frame(_walker_at_radiator(t, rng, radiator), t / 30.0, Units.AGC, t))
    walker = (180, 90, 21, 73)  # at t = 55: columns 180-200, the head from row 90
    assert len(dets.boxes_xywh) and (dets.scores >= 0.5).all()
    assert max(_iou(walker, b) for b in dets.boxes_xywh) >= least_iou
    assert not any(x <= 240 < x + bw and y <= 100 < y + bh for x, y, bw, bh in dets.boxes_xywh)


@pytest.mark.parametrize(("radiator", "cut"), [(170.0, True), (75.0, False)])
def test_a_walker_in_front_of_a_radiator_far_warmer_than_them_is_cut_from_it(radiator, cut):
    # One frame, nothing remembered: the blob's upper levels hold a filled rectangle, wider than
    # tall, standing ~2.6 times as far over the background as the walker: a fixture, cut off.
    # A panel about as warm as the walker's body is no such fixture: the blob stays whole.
    img = _walker_at_radiator(15, np.random.default_rng(7), radiator, start=0)
    dets = Detector(mode="single").update(Frame(img, 0.0, Units.AGC, 0))
    walker = (180, 98, 21, 65)  # (below the head, which lies in front of the radiator)
    assert len(dets.boxes_xywh) >= 1
    assert (max(_iou(walker, b) for b in dets.boxes_xywh) >= 0.6) == cut


@pytest.mark.parametrize("other", [True, False])
def test_a_radiator_in_a_walkers_blob_sets_no_skin_level(other):
    """A radiator at 180 levels behind a walker whose clothing (40) stands under a fifth of the
    radiator's lead over the background (10): taking the radiator's warmth for skin made that
    clothing faint, and the radiator stayed in the walker's box.  Skin's level comes from the
    walker's own face (100) and from anyone standing apart (``other``): the radiator is cut off."""
    img = _walker_at_radiator(15, np.random.default_rng(7), 180.0, start=0, body=40.0, other=other)
    dets = Detector(mode="single").update(Frame(img, 0.0, Units.AGC, 0))
    walker = (180, 98, 21, 65)  # (below the head, which lies in front of the radiator)
    assert max(_iou(walker, b) for b in dets.boxes_xywh) >= 0.6
    assert any(_iou((30, 90, 21, 73), b) >= 0.6 for b in dets.boxes_xywh) == other  # standing apart
