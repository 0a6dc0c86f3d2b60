"""The person detector of paper 001: static candidates, motion evidence, fusion, mode."""

from __future__ import annotations

from collections import deque
from collections.abc import Callable
from dataclasses import replace

import cv2
import numpy as np

from thermscout.boxes import union
from thermscout.detect.confirm import CONFIRM_FRAMES, UNCONFIRMED_CAP, Confirmer
from thermscout.detect.difference import DIFF_THRESHOLD, moving_mask
from thermscout.detect.errors import DetectError
from thermscout.detect.flow import (
    LK_WINDOW,
    MU_HARD,
    MU_SOFT,
    OPEN_SIZE,
    PAPER_FPS,
    lk_ridge,
    lucas_kanade,
    moments_image,
    refined_moments,
)
from thermscout.detect.fusion import Blob, fuse, split_people
from thermscout.detect.heights import HeightModel
from thermscout.detect.motion import MOVING_LEAVE_PX, ModeSwitch, Reduced, ShiftEstimator, compensate, valid_mask
from thermscout.detect.objects import StillObjects, cut_fixtures, without_fixtures
from thermscout.detect.occlusion import MergeKeeper
from thermscout.detect.parts import absorb_parts
from thermscout.detect.scale import SIZE_CAP, GroundView
from thermscout.detect.static import (
    BACKGROUND_EVERY,
    BACKGROUND_FRAC,
    MAX_SKIN_K,
    MIN_AREA_FRAC,
    SUB_AREA_FRAC,
    Background,
    StaticResult,
    agc_faint_limit,
    agc_masks,
    faint_blobs,
    faint_limit,
    masks_with_background,
    min_area_px,
    paper_threshold,
    soft_mask,
    static_blobs,
    tie_kernel,
    warmest,
)
from thermscout.detect.working import check_frame, motion_image, static_image
from thermscout.errors import ConfigError
from thermscout.types import Detections, Frame, Units, is_frozen

MODES = ("auto", "still", "moving", "single")
# The LK ridge follows the sensor noise, measured again every this many flow frames.
RIDGE_EVERY = 15
# A camera pitched down this far (degrees) sees people from above.
TOP_VIEW_DEG = 60.0
AGC_THRESHOLDS = ("contrast", "paper")
Verifier = Callable[[Frame, Detections], Detections]


class Detector:
    """Finds people in a stream of thermal frames (paper 001 §3), one ``update`` per frame.

    ``mode``: ``"still"`` (image subtraction), ``"moving"`` (compensated LK flow), ``"auto"``
    (chosen per frame from the measured camera motion, with hysteresis, unless ``update`` is
    told ``moving=``), ``"single"`` (every frame an unrelated still image: static analysis only).
    ``min_score``: detections below it are dropped (0 keeps every candidate, for ROC sweeps).
    ``paper_fusion``: the paper's AND/OR rules exactly (drops people who do not move when the
    camera moves).  ``background_frac``: window of the local background of the static threshold,
    as a fraction of the shorter side, or None for the frame-wide level; "auto" = local
    (``static.BACKGROUND_FRAC``), frame-wide for AGC with ``agc_threshold="paper"``.  ``verifier(frame, detections)`` is
    applied last (e.g. a Haar-cascade check).  ``split``: cut blobs of people standing side by
    side (``split.py``).  ``grow``: hysteresis, blobs grow from their warm core into connected
    pixels past half the threshold (``static.grow``).  ``keep_merges``: a blob that swallows
    people seen apart just before is cut back into them (``occlusion.py``; not in single mode).
    ``agc_threshold``: for 8-bit AGC frames, ``"contrast"`` (the kelvin variant's contrast to the
    local background, in grey levels: ``static.agc_masks``) or ``"paper"`` (eq. 1-5 as published:
    a ratio to the frame mean).  ``ground``: the camera's pose over flat ground (``scale.py``), a
    scale prior: blobs of a size no person could have where they stand score under 0.5;
    ``update(..., ground=)`` sets it per frame.  ``confirm_frames``: in a stream a detection scores
    0.5 or more only once seen in that many consecutive frames (``confirm.py``; 1: off).
    ``box_margin``: every reported box grows by that many pixels per side (clipped to the frame),
    for truth drawn by hand round the whole person (HIT-UAV's boxes hold the mixed pixels at a
    person's rim that the threshold leaves out; 0: the box of the blob's pixels, the synthetic
    truth's convention).  ``side_view``: people are seen from the side, so a compact speck a few
    B_min in size is no person (``fusion.SPECK_BOX``); None: in a stream, unless ``ground`` looks
    down steeply (a drone); False for aerial footage.
    """

    def __init__(
        self,
        *,
        mode: str = "auto",
        fps: float = 30.0,
        verifier: Verifier | None = None,
        min_score: float = 0.5,
        paper_fusion: bool = False,
        background_frac: float | None | str = "auto",
        min_area_frac: float = MIN_AREA_FRAC,
        diff_threshold: float = DIFF_THRESHOLD,
        mu_soft: float = MU_SOFT,
        mu_hard: float = MU_HARD,
        flow_scale: float = 0.5,
        split: bool = True,
        grow: bool = True,
        keep_merges: bool = True,
        agc_threshold: str = "contrast",
        ground: GroundView | None = None,
        confirm_frames: int = CONFIRM_FRAMES,
        box_margin: int = 0,
        side_view: bool | None = None,
    ) -> None:
        if mode not in MODES:
            raise ConfigError(f"mode must be one of {', '.join(MODES)}, got {mode!r}")
        if not (np.isfinite(fps) and fps > 0):
            raise ConfigError(f"fps must be positive, got {fps}")
        if not 0.0 <= min_score <= 1.0:
            raise ConfigError(f"min_score must be in [0, 1], got {min_score}")
        if not 0.0 < min_area_frac < 0.5:
            raise ConfigError(f"min_area_frac must be in (0, 0.5), got {min_area_frac}")
        if not 0.0 < flow_scale <= 1.0:
            raise ConfigError(f"flow_scale must be in (0, 1], got {flow_scale}")
        if background_frac != "auto" and background_frac is not None and not (
            isinstance(background_frac, float | int) and 0.0 < background_frac <= 1.0
        ):
            raise ConfigError(f"background_frac must be in (0, 1], got {background_frac}")
        if agc_threshold not in AGC_THRESHOLDS:
            raise ConfigError(f"agc_threshold must be one of {', '.join(AGC_THRESHOLDS)}, got {agc_threshold!r}")
        _check_ground(ground)
        if not (isinstance(confirm_frames, int) and confirm_frames >= 1):
            raise ConfigError(f"confirm_frames must be an integer >= 1, got {confirm_frames!r}")
        if not (isinstance(box_margin, int) and box_margin >= 0):
            raise ConfigError(f"box_margin must be an integer >= 0, got {box_margin!r}")
        if side_view is not None and not isinstance(side_view, bool):
            raise ConfigError(f"side_view must be True, False or None, got {side_view!r}")
        if verifier is not None and not callable(verifier):
            raise ConfigError("verifier must be callable (frame, detections) -> Detections")
        self.mode = mode
        self.fps = float(fps)
        self.verifier = verifier
        self.min_score = float(min_score)
        self.paper_fusion = paper_fusion
        self.background_frac = background_frac
        self.min_area_frac = min_area_frac
        self.diff_threshold = diff_threshold
        self.mu_soft, self.mu_hard = mu_soft, mu_hard
        self.flow_scale = flow_scale
        self.split = split
        self.grow = grow
        self.keep_merges = keep_merges
        self.agc_threshold = agc_threshold
        self.ground = ground
        self.confirm_frames = confirm_frames
        self.box_margin = box_margin
        self.side_view = side_view
        self._confirm = Confirmer()
        self._merges = MergeKeeper(self.fps)
        self._objects = StillObjects(self.fps)
        self._heights = HeightModel()
        # Subtract the frame one paper frame interval (1/5 s) back, so θ = 20 sees the motion
        # the paper's 5 fps camera saw, at any frame rate.
        self.diff_lag = max(1, int(round(self.fps / PAPER_FPS)))
        self._switch = ModeSwitch()
        self._shift = ShiftEstimator()
        self.reset()

    def reset(self) -> None:
        """Forget every previous frame."""
        self._size: tuple[int, int] | None = None
        self._units: Units | None = None
        self._history: deque[tuple[np.ndarray, float, float]] = deque(maxlen=self.diff_lag)
        self._prev_small: Reduced | None = None
        self._prev_flow: np.ndarray | None = None
        self._ridge: float | None = None
        self._ridge_age = 0
        self._offset = (0.0, 0.0)
        self._background: Background | None = None
        self._background_age = 0
        self._switch.reset()
        self._shift.reset()
        self._merges.reset()
        self._objects.reset()
        self._heights.reset()
        self._confirm.reset()
        self.camera_shift: tuple[float, float] | None = None
        self.motion_frac = np.zeros(0)
        self.mode_now = "still" if self.mode in ("auto", "single") else self.mode
        self._last: tuple[np.ndarray, Detections] | None = None
        self._frozen_run = 0  # frames the camera repeated since its last new image
        self.frozen = False

    def update(self, frame: Frame | np.ndarray, *, moving: bool | None = None,
               ground: GroundView | None = None) -> Detections:
        """Detections in ``frame`` (uint8 arrays are AGC, float32 arrays kelvin); ``ground``: the
        camera pose of this frame (default: the detector's ``ground``).  In a stream, a frame that
        repeats the last new one exactly (a camera frozen for a flat-field correction) returns the
        last answer unchanged and sets ``frozen``."""
        frame = check_frame(_as_frame(frame))
        self._check_stream(frame)
        self.frozen = self._repeats(frame.data)
        if self.frozen:  # no new image: no new evidence, the last answer stands
            self._frozen_run += 1
            if self.mode == "auto" and moving is not None:  # (odometry is news)
                self.mode_now = self._switch.update(None, moving)
            return self._last[1]  # type: ignore[index]
        view = _check_ground(ground) or self.ground
        side = self._side_view(view)
        shape = frame.shape
        img = static_image(frame)
        top = bg = None
        if frame.units is Units.AGC and self.agc_threshold == "contrast":
            bf = BACKGROUND_FRAC if self.background_frac == "auto" else self.background_frac
            mask, soft, contrast, hot, bg, top = agc_masks(img, background_frac=bf, side_view=side,
                                                           known=self._known_background(moving))
            self._keep_background(bg)
            soft = soft if self.grow else None
        elif frame.units is Units.AGC:
            bf = None if self.background_frac == "auto" else self.background_frac
            mask, contrast, hot = paper_threshold(img, background_frac=bf)
            soft = soft_mask(contrast) if self.grow else None
        else:
            bf = BACKGROUND_FRAC if self.background_frac == "auto" else self.background_frac
            mask, soft, contrast, hot, bg = masks_with_background(img, self._known_background(moving),
                                                                  background_frac=bf)
            self._keep_background(bg)
            soft = soft if self.grow else None
        ties = tie_kernel(shape)
        exclude = mask
        overheat = cv2.compare(img, MAX_SKIN_K, cv2.CMP_GT) if frame.units is not Units.AGC else None
        if overheat is not None and not cv2.countNonZero(overheat):
            overheat = None
        st = static_blobs(mask, contrast, hot, min_area=min_area_px(shape, min_area_frac=self.min_area_frac),
                          ties=ties, soft=soft, overheat=overheat)
        # Blobs (and, after a split, parts) holding neither skin nor clothing: their warmest
        # pixel under the faint limit (static.faint_limit).
        limit = warm = None
        if frame.units is not Units.AGC:
            limit = faint_limit(bg)
        elif self.agc_threshold == "contrast":  # levels: skin at its least, from the blobs in view
            warm = warmest(st, contrast)  # (a fixture in a walker's blob is no skin)
            limit = agc_faint_limit(st, without_fixtures(st, img, bg.level, contrast, warm), bg, top)
        faint = None
        if limit is not None:
            faint = faint_blobs(st, warmest(st, contrast) if warm is None else warm, limit)
        parts = None if limit is None else (contrast, limit)  # (for the parts a split cuts)
        level = None if bg is None else bg.level
        scoring = {"min_score": self.min_score, "side_view": side, "faint": faint}
        if self.mode == "single":
            self.camera_shift = None
            return self._finish(frame, fuse(st, None, kind="static", **scoring), view, img, side, parts, level)

        mimg = motion_image(frame, img)
        self._measure_shift(mimg, exclude, moving)
        mode = self._switch.update(
            None if self.camera_shift is None else float(np.hypot(*self.camera_shift)),
            moving if self.mode == "auto" else (self.mode == "moving"),
        )
        self.mode_now = mode
        if mode == "moving":
            motion = self._flow(mimg, st)
            blobs = fuse(st, motion, kind="flow", paper=self.paper_fusion, **scoring)
        else:
            motion = self._subtraction(mimg, ties)
            if motion is None:
                blobs = fuse(st, None, kind="static", **scoring)
            elif not self.paper_fusion and self.min_score >= 0.5:
                # Spots without heat score below 0.5: at this min_score the subtraction result
                # is needed as evidence only (same blobs as the full path, which a ROC sweep uses).
                blobs = fuse(st, motion, kind="evidence", **scoring)
            else:
                dl = cv2.connectedComponentsWithStatsWithAlgorithm(motion, 8, cv2.CV_32S, cv2.CCL_BBDT)
                blobs = fuse(st, motion, kind="subtraction", paper=self.paper_fusion,
                             motion_labels=(dl[0], dl[1], dl[2]), **scoring)
        self._remember(mimg)
        return self._finish(frame, blobs, view, img, side, parts, level)

    # -- stages -----------------------------------------------------------------------------

    def _side_view(self, view: GroundView | None) -> bool:
        """Are people seen from the side (``side_view``; by default in a stream, unless the pose
        looks down by TOP_VIEW_DEG or more)?  Image collections are often aerial."""
        if self.side_view is not None:
            return self.side_view
        return self.mode != "single" and (view is None or view.pitch_deg < TOP_VIEW_DEG)

    def _known_background(self, moving: bool | None) -> Background | None:
        """The background measured on an earlier frame, while the camera stands still (did not
        move since the last frame, and the caller does not say it moves now) and it is under
        ``BACKGROUND_EVERY`` frames old (in single mode every frame is a new scene).  Whether it
        still fits this frame ``Background.fits`` decides (this frame's shift is measured later,
        on the static stage's own mask)."""
        if self.mode == "single" or self.mode_now != "still" or self._background_age >= BACKGROUND_EVERY:
            return None
        if moving and self.mode == "auto":
            return None
        if self.camera_shift is not None and float(np.hypot(*self.camera_shift)) >= MOVING_LEAVE_PX:
            return None
        return self._background

    def _keep_background(self, bg: Background) -> None:
        self._background_age = self._background_age + 1 if bg is self._background else 1
        self._background = bg

    def _measure_shift(self, mimg: np.ndarray, exclude: np.ndarray, moving: bool | None) -> None:
        if self.mode == "still":
            self.camera_shift = None
            return
        small = self._shift.prepare(mimg, exclude)
        if self._prev_small is None:
            self.camera_shift = None
        else:
            dx, dy, _ = self._shift.shift(self._prev_small, small)
            self.camera_shift = (dx, dy)
            self._offset = (self._offset[0] + dx, self._offset[1] + dy)
        self._prev_small = small

    def _subtraction(self, mimg: np.ndarray, ties: np.ndarray | None) -> np.ndarray | None:
        if len(self._history) == 0:
            return None
        prev, ox, oy = self._history[0]
        dx, dy = self._offset[0] - ox, self._offset[1] - oy
        valid = None
        if abs(dx) + abs(dy) > 0.05:
            prev = compensate(prev, dx, dy)
            valid = valid_mask(mimg.shape, dx, dy, margin=2)
        return moving_mask(prev, mimg, theta=self.diff_threshold, ties=ties, valid=valid)

    def _flow(self, mimg: np.ndarray, st: StaticResult) -> np.ndarray | None:
        h, w = mimg.shape
        small = self._flow_image(mimg)
        prev, self._prev_flow = self._prev_flow, small
        if prev is None or prev.shape != small.shape:
            return None
        fh, fw = small.shape
        if self._ridge is None or self._ridge_age >= RIDGE_EVERY:  # the sensor's noise: it drifts slowly
            self._ridge, self._ridge_age = lk_ridge(small), 0
        self._ridge_age += 1
        # The flow only scores static candidates: it is computed in their box (widened by the
        # reach of the LK window and the opening, so the flow inside it is the full frame's).
        box = _candidate_box(st, (fw / w, fh / h), LK_WINDOW // 2 + 2 + OPEN_SIZE, (fh, fw))
        if box is None:
            return np.zeros((h, w), np.uint8)
        x0, y0, x1, y1 = box
        dx, dy = self.camera_shift or (0.0, 0.0)
        sx, sy = dx * fw / w, dy * fh / h
        # Warp both frames half-way, so bilinear interpolation blurs them alike: a one-sided
        # warp leaves a residue at sharp hot edges that LK reads as motion.
        a, b = compensate(prev, sx / 2, sy / 2), compensate(small, -sx / 2, -sy / 2)
        u, v = lucas_kanade(a[y0:y1, x0:x1], b[y0:y1, x0:x1], ridge=self._ridge)
        moments, _ = moments_image(u, v, px_scale=w / fw, angle=False)
        valid = valid_mask(small.shape, sx, sy, margin=LK_WINDOW // 2 + 2)
        crop = refined_moments(moments, mu_soft=self.mu_soft, mu_hard=self.mu_hard,
                               valid=None if valid is None else valid[y0:y1, x0:x1])
        refined = np.zeros(small.shape, np.uint8)
        refined[y0:y1, x0:x1] = crop
        if small.shape != mimg.shape:
            refined = cv2.resize(refined, (w, h), interpolation=cv2.INTER_NEAREST)
        return refined

    def _remember(self, mimg: np.ndarray) -> None:
        self._history.append((mimg, *self._offset))
        if self.mode == "auto" and self.mode_now == "still":
            self._prev_flow = self._flow_image(mimg)  # ready for a switch to moving

    def _flow_image(self, mimg: np.ndarray) -> np.ndarray:
        h, w = mimg.shape
        f = self.flow_scale
        if f == 1.0:
            return mimg
        return cv2.resize(mimg, (max(8, int(w * f)), max(8, int(h * f))), interpolation=cv2.INTER_AREA)

    def _check_stream(self, frame: Frame) -> None:
        size = (frame.shape[1], frame.shape[0])
        if self.mode == "single":
            return
        if self._size is not None and size != self._size:
            raise DetectError(
                f"frame {frame.index} is {size[0]}x{size[1]}, the stream started at "
                f"{self._size[0]}x{self._size[1]}; call reset() between streams or use mode='single'"
            )
        if self._units is not None and frame.units is not self._units:
            raise DetectError(f"frame {frame.index} is {frame.units.value}, the stream started in {self._units.value}")
        self._size, self._units = size, frame.units

    def _finish(self, frame: Frame, blobs: list[Blob], view: GroundView | None,
                heat: np.ndarray | None, side: bool,
                faint: tuple[np.ndarray, float] | None = None, level: float | None = None) -> Detections:
        still = self.mode != "single" and self.mode_now == "still"
        if level is not None and heat is not None and not self.paper_fusion:
            min_area = min_area_px(frame.shape, min_area_frac=self.min_area_frac)
            if still:
                blobs = self._objects.apply(blobs, heat, level, min_area)
            if faint is not None:
                blobs = cut_fixtures(blobs, heat, level, min_area, faint)
        if not still:
            self._objects.reset()  # (a camera that moved sees its fixtures elsewhere)
        blobs = [b for b in blobs if b.score >= self.min_score]  # (fuse keeps fixtures for the memory)
        # The ground's heights: from a still camera, learned from the heat blobs of walkers (the
        # paper's fusion reports motion regions, whose boxes do not follow the ground).
        heights = self._heights if still and self.split and not self.paper_fusion else None
        if heights is None:
            self._heights.reset()  # (a camera that moved sees another ground)
        if self.split:
            blobs = split_people(blobs, heat, faint=faint, trim=not self.paper_fusion)
        if self.keep_merges and self.mode != "single":
            blobs = self._merges.apply(blobs, frame.shape, still=still, heights=heights, gap=self._frozen_run,
                                        shift=self.camera_shift)
            if heights is not None:
                heights.learn(self._merges.walkers, frame.shape)
                blobs = [replace(b, score=min(b.score, SIZE_CAP))
                         if b.motion_frac == 0.0 and heights.groundless(b.box_xywh, frame.shape[0]) else b
                         for b in blobs]
                blobs = [b for b in blobs if b.score >= self.min_score]
        if side:  # (from above a person beside a car lies in its box)
            blobs = absorb_parts(blobs)
        if view is not None and blobs:
            ok = view.plausible(np.array([b.box_xywh for b in blobs], dtype=np.float64), frame.shape)
            blobs = [b if k else replace(b, score=min(b.score, SIZE_CAP)) for b, k in zip(blobs, ok)]
            blobs = [b for b in blobs if b.score >= self.min_score]
        if self.mode != "single" and self.confirm_frames > 1:
            blobs = self._confirmed(blobs)
        # Motion evidence per detection, before the verifier (0 in single mode).
        self.motion_frac = np.array([b.motion_frac for b in blobs])
        if blobs:
            dets = Detections.from_lists(
                [b.box_xywh for b in blobs], [b.score for b in blobs], masks=tuple(b.mask for b in blobs)
            )
        else:
            dets = Detections(np.zeros((0, 4)), np.zeros(0), np.zeros(0, dtype=np.int64), ())
        if self.verifier is not None:
            dets = self._verified(frame, dets)
        dets = dets.widened(self.box_margin, frame.shape)  # (after the verifier: it scores the blob's box)
        if self.mode != "single":
            buf = self._last[0] if self._last is not None else None
            if buf is None or buf.shape != frame.data.shape or buf.dtype != frame.data.dtype:
                buf = np.empty_like(frame.data)
            np.copyto(buf, frame.data)  # (into the same buffer: a fresh one costs page faults)
            self._last = (buf, dets)
            self._frozen_run = 0
        return dets

    def _repeats(self, data: np.ndarray) -> bool:
        """Does a stream's frame repeat the last new one exactly (``types.is_frozen``)?"""
        return self.mode != "single" and self._last is not None and is_frozen(self._last[0], data)

    def _verified(self, frame: Frame, dets: Detections) -> Detections:
        """``dets`` through the verifier, then those under ``min_score`` dropped (a verifier may
        score them anew, or part one into several, each with its id); ``motion_frac`` follows
        the detections kept, which the verifier's ids (it passes them through) name."""
        n = len(dets)
        out = self.verifier(frame, replace(dets, ids=np.arange(n)))
        if not isinstance(out, Detections):
            raise ConfigError(f"verifier returned {type(out).__name__}, not Detections")
        kept = out.ids
        if len(kept) and (kept.min() < 0 or kept.max() >= n):
            raise ConfigError("verifier must pass each detection's id through")
        keep = out.scores >= self.min_score
        self.motion_frac = self.motion_frac[kept[keep]]
        return replace(out, ids=dets.ids[kept])[keep]

    def _confirmed(self, blobs: list[Blob]) -> list[Blob]:
        """Blobs not yet seen in ``confirm_frames`` consecutive frames capped under 0.5
        (``confirm.py``)."""
        boxes = np.array([b.box_xywh for b in blobs], dtype=np.float64).reshape(-1, 4)
        runs = self._confirm.update(boxes, np.array([b.score for b in blobs]), self.camera_shift,
                                   still=self.mode_now == "still", gap_s=self._frozen_run / self.fps)
        blobs = [b if r >= self.confirm_frames or b.score <= UNCONFIRMED_CAP else replace(b, score=UNCONFIRMED_CAP)
                 for b, r in zip(blobs, runs)]
        return [b for b in blobs if b.score >= self.min_score]


def _candidate_box(st: StaticResult, scale: tuple[float, float], margin: int,
                   shape: tuple[int, int]) -> tuple[int, int, int, int] | None:
    """(x0, y0, x1, y1) at ``scale`` of the blobs fusion scores (from SUB_AREA_FRAC × B_min),
    widened by ``margin`` and clipped to ``shape``; None if there are none."""
    s = st.stats[1:]
    s = s[s[:, 4] >= SUB_AREA_FRAC * st.min_area]
    if len(s) == 0:
        return None
    x, y, w, h = union(s[:, :4])
    fx, fy = scale
    return (max(0, int(np.floor(x * fx)) - margin), max(0, int(np.floor(y * fy)) - margin),
            min(shape[1], int(np.ceil((x + w) * fx)) + margin), min(shape[0], int(np.ceil((y + h) * fy)) + margin))


def _check_ground(ground: object) -> GroundView | None:
    if ground is not None and not isinstance(ground, GroundView):
        raise ConfigError(f"ground must be a GroundView, got {type(ground).__name__}")
    return ground


def _as_frame(data: Frame | np.ndarray) -> Frame:
    if isinstance(data, Frame):
        return data
    if isinstance(data, np.ndarray):
        if data.dtype == np.uint8:
            return Frame(data, 0.0, Units.AGC)
        if data.dtype == np.float32:
            return Frame(data, 0.0, Units.KELVIN)
        raise DetectError(
            f"a bare array must be uint8 (AGC) or float32 (kelvin), got {data.dtype}; "
            "wrap counts in a Frame with their calib"
        )
    raise DetectError(f"expected a Frame or an array, got {type(data).__name__}")
