"""``ScanPipeline``: frames -> detection -> tracking -> vital signs -> verdicts, alarms, store, report.

One object per scan session. ``process()`` is called once per frame by whichever shell owns the
frames (the CLI, the ROS station, the web console); ``close()`` ends the session and writes
``report.html`` and ``victims.json``. Nothing here knows about ROS, the web or the CLI.
"""

from __future__ import annotations

import json
import logging
import os
from collections.abc import Callable
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from thermscout.errors import ConfigError, ThermscoutError
from thermscout.radiometry import ZERO_C_K, to_kelvin
from thermscout.radiometry.palette import PALETTES, box_stats, render_frame
from thermscout.report import write_report
from thermscout.scan.results import Alarm, FrameResult, Summary, Victim
from thermscout.store import ClipRecorder, EventStore
from thermscout.track import ALIVE, NO_VITAL_SIGNS, UNDETERMINED, LivenessJudge, Track, Tracker
from thermscout.types import Detections, Frame, Units

log = logging.getLogger("thermscout.scan")

VERDICT_BGR = {ALIVE: (60, 220, 60), NO_VITAL_SIGNS: (60, 60, 235), UNDETERMINED: (40, 220, 250)}
TENTATIVE_BGR = (170, 170, 170)


@dataclass(frozen=True)
class ScanConfig:
    """Options of a scan; every field has a physical or paper-given meaning."""

    # Paper 001 §2: "an alarm is triggered if a human is detected in at least three different
    # close-in-time frames" -> k of the last n frames.
    alarm_k: int = 3
    alarm_n: int = 5
    max_age_s: float = 5.0  # a track survives this long unseen (occlusion, camera swing)
    vitals_window_s: float = 20.0  # sliding window of the vitals monitor
    estimate_every_s: float = 1.0  # a vitals estimate per victim this often (stream time)
    min_confidence: float = 0.5  # vitals confidence at their calibrated detection threshold
    confirm_readings: int = 2  # consecutive confident estimates to call a victim alive
    absent_after_s: float = 20.0  # good signal without vitals before no-vital-signs
    min_window_s: float = 10.0  # a vitals window counts as good signal once this full
    clips: bool = True
    clip_pre_s: float = 2.0
    clip_post_s: float = 4.0
    palette: str = "iron"
    counts_every_s: float = 1.0  # bin width of the detection-count series
    save_every_s: float = 5.0  # victims to DB + victims.json this often (stream time)
    # A body's median surface temperature (skin, clothes, hair) stays below the 37 C core even
    # with fever; a warm blob whose median is hotter is a pipe, radiator or engine, not a person.
    # Radiometric frames only; None turns the check off.
    max_body_median_c: float | None = 39.0
    report: bool = True
    # Frames wider than this are searched for people at 1/k size (k the smallest integer that
    # brings them within it); boxes and masks come back at full size, and the vital signs are
    # read at full size.  A person is many pixels wide at 640x512 long before they are at 320x256,
    # and the detector's cost grows with the pixels.  None: always at full size.
    detect_max_width: int | None = 400
    detector: dict[str, Any] = field(default_factory=dict)  # extra Detector keywords
    vitals: dict[str, Any] = field(default_factory=dict)  # extra VitalsMonitor keywords

    def __post_init__(self) -> None:
        if self.detect_max_width is not None and not (isinstance(self.detect_max_width, int) and self.detect_max_width >= 64):
            raise ConfigError(f"detect_max_width must be None or at least 64 pixels, got {self.detect_max_width!r}")
        if not 1 <= self.alarm_k <= self.alarm_n:
            raise ConfigError(f"alarm rule needs 1 <= k <= n, got k={self.alarm_k} n={self.alarm_n}")
        for name in ("max_age_s", "vitals_window_s", "estimate_every_s", "absent_after_s",
                     "min_window_s", "counts_every_s", "save_every_s"):
            if not getattr(self, name) > 0:
                raise ConfigError(f"{name} must be positive, got {getattr(self, name)}")
        if self.palette not in PALETTES:
            raise ConfigError(f"unknown palette {self.palette!r}; choose from {', '.join(PALETTES)}")

    @classmethod
    def from_any(cls, config: ScanConfig | dict[str, Any] | None) -> ScanConfig:
        if config is None:
            return cls()
        if isinstance(config, cls):
            return config
        if isinstance(config, dict):
            unknown = set(config) - set(cls.__dataclass_fields__)
            if unknown:
                raise ConfigError(f"unknown scan options {sorted(unknown)}")
            return cls(**config)
        raise ConfigError(f"config must be a ScanConfig or a dict, got {type(config).__name__}")


@dataclass
class _VictimState:
    victim_id: int
    track: Track
    monitor: Any
    judge: LivenessJudge
    first_seen_s: float
    first_frame: int
    last_seen_s: float
    last_frame: int
    box: np.ndarray
    next_estimate_s: float
    reading: Any = None
    peak_skin_c: float | None = None
    alive_alarmed: bool = False
    in_view: bool = True
    thumb_score: float = -1.0
    thumb_png: bytes | None = None
    thumb_dirty: bool = False
    thumb_saved: bytes | None = None  # the thumbnail last written to the store

    def view(self) -> Victim:
        v = self.judge.verdict
        r = self.reading
        return Victim(
            id=self.victim_id,
            verdict=v.state,
            confidence=v.confidence,
            bpm=self.judge.bpm if v.state == ALIVE else None,
            bpm_confidence=float(r.bpm_confidence) if r is not None else 0.0,
            breaths_per_min=self.judge.breaths_per_min if v.state == ALIVE else None,
            breath_confidence=float(r.breath_confidence) if r is not None else 0.0,
            first_seen_s=self.first_seen_s,
            last_seen_s=self.last_seen_s,
            first_frame=self.first_frame,
            last_frame=self.last_frame,
            box_xywh=tuple(float(b) for b in self.box),  # type: ignore[arg-type]
            peak_skin_c=self.peak_skin_c,
            visible=self.in_view and self.track.matched,
            evidence=v.evidence,
        )


def _write_atomic(path: Path, data: bytes) -> None:
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_bytes(data)
    os.replace(tmp, path)


class ScanPipeline:
    """A scan session writing into ``out_dir`` (``events.sqlite``, ``clips/``, report files).

    ``on_event(event: dict)`` is called after each new alarm (``{"type": "alarm", "alarm": ...}``)
    and verdict change (``{"type": "verdict", "victim": ..., "previous": ...}``), once the event
    is committed to the store, in the thread calling :meth:`process`.
    """

    def __init__(
        self,
        out_dir: str | Path,
        *,
        fps: float,
        mode: str = "auto",
        config: ScanConfig | dict[str, Any] | None = None,
        source: str = "",
        on_event: Callable[[dict[str, Any]], None] | None = None,
    ) -> None:
        from thermscout.detect import Detector
        from thermscout.detect.alarm import KOfN
        from thermscout.vitals import VitalsMonitor

        if not fps or not fps > 0:
            raise ConfigError(f"fps must be positive, got {fps}")
        if mode not in ("auto", "still", "moving", "single"):
            raise ConfigError(f"mode must be auto, still, moving or single, got {mode!r}")
        self.config = ScanConfig.from_any(config)
        cfg = self.config
        self.fps = float(fps)
        self.mode = mode
        self.out_dir = Path(out_dir)
        try:
            self.out_dir.mkdir(parents=True, exist_ok=True)
        except OSError as err:
            raise ConfigError(f"cannot create the output directory {self.out_dir}: {err}") from err
        self.on_event = on_event
        self._VitalsMonitor = VitalsMonitor
        # wavelet banks built now (once per process) rather than at a victim's first estimates
        VitalsMonitor(self.fps, window_s=cfg.vitals_window_s, **cfg.vitals).warm_up()
        # The tracks' k-of-n alarm rule is the scan's confirmation: the detector's own (a
        # detection seen in 3 frames in a row) would only start every track two frames later.
        self.detector = Detector(mode=mode, fps=self.fps, **{"confirm_frames": 1, **cfg.detector})
        self.tracker = Tracker(lambda: KOfN(k=cfg.alarm_k, n=cfg.alarm_n), max_age_s=cfg.max_age_s)
        self.clips = (
            ClipRecorder(
                self.out_dir / "clips", fps=self.fps, render=self.render,
                pre_s=cfg.clip_pre_s, post_s=cfg.clip_post_s,
            )
            if cfg.clips
            else None
        )
        self._lock = _take_lock(self.out_dir)
        try:
            self.store = EventStore(self.out_dir / "events.sqlite")
        except BaseException:
            self._lock.close()
            raise
        try:
            # We hold the lock, so a session still marked running was cut short (kill -9,
            # power loss): it is closed as interrupted, with what it stored kept.
            stale = self.store.interrupt_stale_sessions()
            if stale:
                log.warning("session(s) %s in %s ended without closing; marked interrupted",
                            ", ".join(map(str, stale)), self.out_dir)
            self.session_id = self.store.start_session(
                source=str(source), fps=self.fps, mode=mode, config=asdict(cfg)
            )
        except BaseException:
            self.store.close()
            self._lock.close()
            raise
        self.source = str(source)
        self._victims: dict[int, _VictimState] = {}
        self._first_frame: dict[int, int] = {}
        self.frames = 0
        self.skipped_frames = 0
        self.dropped_frames = 0  # frames a paced (--realtime) run could not keep up with
        self._t0_s: float | None = None
        self._t_last_s: float | None = None
        self._bin_start_s: float | None = None
        self._bin = [0, 0, 0]  # frames, detections, victims in view
        self._next_save_s = 0.0
        self._alarm_count = 0
        self._last_update = None  # the tracker's answer to the last new image
        self._mode_now = "still" if mode == "single" else mode
        self._summary: Summary | None = None
        self._render_memo: tuple[FrameResult, str, np.ndarray] | None = None
        self._detect_scale = 1
        log.info("session %d: writing to %s", self.session_id, self.out_dir)

    # -- per frame -----------------------------------------------------------------------------
    def process(self, frame: Frame, *, moving: bool | None = None) -> FrameResult:
        """Run one frame through the pipeline. A bad frame raises a ``FrameError`` subclass
        and leaves the pipeline as it was (the caller logs and skips it)."""
        if self._summary is not None:
            raise ConfigError("the scan is closed")
        cfg = self.config
        self._clip_this_frame: str | None = None
        dets = self._plausible(frame, self._detect(frame, moving))
        self._mode_now = str(self.detector.mode_now)
        t = float(frame.t_s)
        if self._t0_s is None:
            self._t0_s = t
            self._bin_start_s = t
            self._next_save_s = t + cfg.save_every_s
        self._t_last_s = t
        self.frames += 1
        shift = self.detector.camera_shift
        if shift is not None and self._detect_scale != 1:
            shift = (shift[0] * self._detect_scale, shift[1] * self._detect_scale)
        if self.detector.frozen and self._last_update is not None:
            # The camera repeated its last image (an FFC): no new evidence for any track's alarm
            # rule; the vital signs see the frame and record it as a gap.
            upd = replace(self._last_update, confirmed_now=[], ended=[])
        else:
            upd = self._last_update = self.tracker.update(dets, t_s=t, camera_shift=shift)
        for tr in upd.active:  # frame each track was first seen, for its victim's first_frame
            self._first_frame.setdefault(tr.key, frame.index)
        for tr in upd.ended:
            self._first_frame.pop(tr.key, None)
        events: list[dict[str, Any]] = []
        new_alarms: list[Alarm] = []

        for tr in upd.confirmed_now:
            assert tr.victim_id is not None
            box = upd.detections.boxes_xywh[tr.det_index] if tr.det_index >= 0 else self.tracker.box_in_image(tr)
            st = _VictimState(
                victim_id=tr.victim_id, track=tr,
                monitor=self._VitalsMonitor(self.fps, window_s=cfg.vitals_window_s, **cfg.vitals),
                judge=LivenessJudge(
                    self.fps, min_confidence=cfg.min_confidence, confirm_readings=cfg.confirm_readings,
                    absent_after_s=cfg.absent_after_s, min_window_s=cfg.min_window_s,
                ),
                first_seen_s=tr.first_seen_s, first_frame=self._first_frame.get(tr.key, frame.index),
                last_seen_s=t,
                last_frame=frame.index, box=np.array(box, dtype=np.float64),
                # Stagger estimates of different victims so their CWTs do not share a frame.
                next_estimate_s=t + cfg.estimate_every_s * (1.0 + 0.17 * (tr.victim_id % 6)),
            )
            self._victims[tr.victim_id] = st
            new_alarms.append(self._raise_alarm(st, frame, "person"))

        active_keys = {tr.key for tr in upd.active}
        for st in self._victims.values():
            if not st.in_view:
                continue
            if st.track.key not in active_keys:
                st.in_view = False  # track ended: the victim keeps its last facts
                continue
            tr = st.track
            if tr.matched:
                st.box = np.array(upd.detections.boxes_xywh[tr.det_index], dtype=np.float64)
                st.last_seen_s, st.last_frame = t, frame.index
                mask = None if upd.detections.masks is None else upd.detections.masks[tr.det_index]
                try:
                    st.monitor.update(frame, tuple(float(b) for b in st.box), mask)
                except ThermscoutError as err:  # one unusable ROI must not stop the search
                    log.debug("victim %d: vitals sample skipped at frame %d: %s", st.victim_id, frame.index, err)
                if tr.score > st.thumb_score:
                    st.thumb_score, st.thumb_dirty = tr.score, True
            else:
                st.box = self.tracker.box_in_image(tr)
            st.judge.observe(t, seen=tr.matched)
            if t >= st.next_estimate_s:
                st.next_estimate_s = t + cfg.estimate_every_s
                events.extend(self._estimate(st, frame, new_alarms))

        visible = [st.view() for st in self._victims.values() if st.in_view]
        self._count(t, len(dets), sum(1 for v in visible if v.visible))
        for a in new_alarms:
            events.insert(0, {"type": "alarm", "alarm": a.to_dict()})
        result = FrameResult(frame, upd.detections, visible, new_alarms, events, self._mode_now)

        for st in self._victims.values():
            if st.thumb_dirty and st.in_view and st.track.matched:
                st.thumb_png = self._thumbnail(frame, st.box)
                st.thumb_dirty = False
        if new_alarms:
            snap = self.render(result)
            for a in new_alarms:
                if a.row.get("snapshot"):
                    ok, jpg = cv2.imencode(".jpg", snap, [cv2.IMWRITE_JPEG_QUALITY, 90])
                    if ok:
                        (self.out_dir / "clips").mkdir(exist_ok=True)
                        _write_atomic(self.out_dir / a.row["snapshot"], jpg.tobytes())
                if self.clips is not None and a.row.get("clip"):
                    self.clips.start(Path(a.row["clip"]).stem)
        if self.clips is not None:
            self.clips.push(result)
        if t >= self._next_save_s:
            self._next_save_s = t + cfg.save_every_s
            self._save_victims()
        for ev in events:
            self._emit(ev)
        return result

    def _plausible(self, frame: Frame, dets: Detections) -> Detections:
        """Drop detections too hot to be a person (see ``ScanConfig.max_body_median_c``)."""
        limit = self.config.max_body_median_c
        if limit is None or not len(dets) or frame.units is Units.AGC:
            return dets
        temp_k = to_kelvin(frame).data if frame.units is not Units.KELVIN else frame.data
        limit_k = np.float32(limit + ZERO_C_K)
        keep = np.ones(len(dets), dtype=bool)
        for i, box in enumerate(dets.boxes_xywh):
            x, y, w, h = (int(round(v)) for v in box)
            x0, y0 = max(0, x), max(0, y)
            crop = temp_k[y0 : y + h, x0 : x + w]
            if crop.size == 0:
                continue
            vals = crop
            if dets.masks is not None:
                m = dets.masks[i][y0 - y : y0 - y + crop.shape[0], x0 - x : x0 - x + crop.shape[1]]
                if m.shape == crop.shape and m.any():
                    vals = crop[m]
            # median above the limit <=> more than half the pixels above it (no sort needed)
            if np.count_nonzero(vals > limit_k) * 2 > vals.size:
                keep[i] = False
                log.debug("frame %d: dropped a blob hotter than a body at %s", frame.index, [x, y, w, h])
        return dets if keep.all() else dets[keep]

    def _detect(self, frame: Frame, moving: bool | None) -> Detections:
        """The detector's answer at full size, from a frame reduced per ``detect_max_width``."""
        limit = self.config.detect_max_width
        h, w = frame.shape
        k = 1 if limit is None else -(-w // limit)
        if k <= 1 or min(h, w) // k < 32:
            k = 1
        self._detect_scale = k
        if k == 1:
            return self.detector.update(frame, moving=moving)
        small = cv2.resize(frame.data, (w // k, h // k), interpolation=cv2.INTER_AREA)
        view = self.detector.ground  # a scale prior sees the reduced image through a k× shorter lens
        d = self.detector.update(replace(frame, data=small), moving=moving,
                                 ground=None if view is None else replace(view, focal_px=view.focal_px / k))
        boxes = np.asarray(d.boxes_xywh, dtype=np.float64) * k
        boxes[:, 2] = np.minimum(boxes[:, 2], w - boxes[:, 0])
        boxes[:, 3] = np.minimum(boxes[:, 3], h - boxes[:, 1])
        masks = None
        if d.masks is not None:
            masks = tuple(
                cv2.resize(m.astype(np.uint8), (int(b[2]), int(b[3])), interpolation=cv2.INTER_NEAREST) > 0
                for m, b in zip(d.masks, boxes))
        return Detections(boxes, d.scores, d.ids, masks)

    def _estimate(self, st: _VictimState, frame: Frame, new_alarms: list[Alarm]) -> list[dict[str, Any]]:
        try:
            r = st.monitor.estimate()
        except ThermscoutError as err:
            log.debug("victim %d: no vitals estimate at frame %d: %s", st.victim_id, frame.index, err)
            return []
        st.reading = r
        if r.peak_skin_k is not None:
            st.peak_skin_c = float(r.peak_skin_k) - ZERO_C_K
        before = st.judge.verdict.state
        verdict = st.judge.judge(r, frame.t_s)
        self.store.add_measurement(
            self.session_id, victim_id=st.victim_id, t_s=frame.t_s, frame=frame.index, bpm=r.bpm,
            bpm_confidence=r.bpm_confidence, breaths_per_min=r.breaths_per_min,
            breath_confidence=r.breath_confidence, peak_skin_c=st.peak_skin_c,
            n_samples=r.n_samples, verdict=verdict.state,
        )
        events: list[dict[str, Any]] = []
        if verdict.state != before:
            self.store.add_verdict(
                self.session_id, victim_id=st.victim_id, t_s=frame.t_s, frame=frame.index,
                verdict=verdict.state, previous=before, confidence=verdict.confidence,
                evidence=verdict.evidence,
            )
            log.info("victim %d: %s -> %s (%s)", st.victim_id, before, verdict.state,
                     verdict.evidence.get("reason", ""))
            self._save_victims([st])
            events.append({"type": "verdict", "victim": st.view().to_dict(), "previous": before})
            if verdict.state == ALIVE and not st.alive_alarmed:
                st.alive_alarmed = True
                new_alarms.append(self._raise_alarm(st, frame, "alive"))
        return events

    def _raise_alarm(self, st: _VictimState, frame: Frame, kind: str) -> Alarm:
        temp_max_c = temp_mean_c = None
        if frame.units is not Units.AGC:
            try:
                x, y, w, h = (int(round(v)) for v in st.box)
                stats = box_stats(frame, x, y, max(1, w), max(1, h))
                temp_max_c, temp_mean_c = stats["max"] - ZERO_C_K, stats["mean"] - ZERO_C_K
            except ThermscoutError as err:
                log.debug("no temperatures for alarm box: %s", err)
        v = st.view()
        clips = self.clips

        def media(alarm_id: int) -> tuple[str | None, str]:
            snapshot = f"clips/alarm_{alarm_id:04d}.jpg"
            if clips is None:
                return None, snapshot
            name = clips.joinable() or self._clip_this_frame or f"alarm_{alarm_id:04d}"
            self._clip_this_frame = name  # alarms of one frame share their clip too
            return f"clips/{name}.avi", snapshot

        row = self.store.add_alarm(
            self.session_id, victim_id=st.victim_id, kind=kind, t_s=frame.t_s, frame=frame.index,
            box=list(st.box), temp_max_c=temp_max_c, temp_mean_c=temp_mean_c,
            peak_skin_c=st.peak_skin_c, bpm=v.bpm, breaths_per_min=v.breaths_per_min,
            verdict=v.verdict, confidence=v.confidence, media=media,
        )
        self._alarm_count += 1
        # Reported only after the commit: whatever a log reader saw is in the database.
        log.warning(
            "ALARM %d %s victim %d t=%.2fs frame %d box=[%s]%s%s", row["id"], kind, st.victim_id,
            frame.t_s, frame.index, ", ".join(f"{b:.0f}" for b in st.box),
            "" if temp_max_c is None else f" max {temp_max_c:.1f} C",
            "" if v.bpm is None else f" {v.bpm:.1f} bpm",
        )
        return Alarm(row)

    def _emit(self, event: dict[str, Any]) -> None:
        if self.on_event is None:
            return
        try:
            self.on_event(event)
        except Exception:  # a listener must never stop the scan
            log.exception("on_event listener failed")

    def _count(self, t: float, n_det: int, n_vic: int) -> None:
        assert self._bin_start_s is not None
        if t - self._bin_start_s >= self.config.counts_every_s and self._bin[0]:
            self.store.add_counts(self.session_id, t_s=self._bin_start_s - (self._t0_s or 0.0),
                                  frames=self._bin[0], detections=self._bin[1], victims=self._bin[2])
            self._bin_start_s, self._bin = t, [0, 0, 0]
        self._bin[0] += 1
        self._bin[1] += n_det
        self._bin[2] += n_vic

    def _thumbnail(self, frame: Frame, box: np.ndarray) -> bytes | None:
        img = render_frame(frame, self.config.palette, colorbar=False)
        x, y, w, h = box
        m = 0.15 * max(w, h)
        x0, y0 = max(0, int(x - m)), max(0, int(y - m))
        x1, y1 = min(img.shape[1], int(x + w + m) + 1), min(img.shape[0], int(y + h + m) + 1)
        if x1 <= x0 or y1 <= y0:
            return None
        crop = img[y0:y1, x0:x1]
        scale = 96.0 / max(crop.shape[:2])
        if scale > 1:
            crop = cv2.resize(crop, None, fx=scale, fy=scale, interpolation=cv2.INTER_NEAREST)
        ok, png = cv2.imencode(".png", crop)
        return png.tobytes() if ok else None

    # -- views ---------------------------------------------------------------------------------
    def victims(self) -> list[Victim]:
        # list(): a console thread may call this while process() adds a victim
        return [st.view() for st in list(self._victims.values())]

    def victims_json(self) -> dict[str, Any]:
        """The content of victims.json (also valid before close)."""
        vs = [v.to_dict() for v in self.victims()]
        counts: dict[str, int] = {}
        for v in vs:
            counts[v["verdict"]] = counts.get(v["verdict"], 0) + 1
        return {
            "session": self.session_id,
            "source": self.source,
            "fps": self.fps,
            "frames": self.frames,
            "skipped_frames": self.skipped_frames,
            "dropped_frames": self.dropped_frames,
            "duration_s": round(self.duration_s, 3),
            "mode": self._mode_now,
            "alarms": self._alarm_count,
            "verdicts": counts,
            "victims": vs,
        }

    @property
    def duration_s(self) -> float:
        if self._t0_s is None or self._t_last_s is None:
            return 0.0
        return self._t_last_s - self._t0_s + 1.0 / self.fps

    def vitals_debug(self, victim_id: int) -> dict[str, Any] | None:
        st = self._victims.get(int(victim_id))
        if st is None:
            return None
        return {**st.monitor.debug(), "fps": self.fps}

    def render(self, result: FrameResult, palette: str | None = None) -> np.ndarray:
        """False colour with boxes, victim ids, verdicts and rates (BGR uint8)."""
        palette = palette or self.config.palette
        # the clip writer and a shell (ROS station, console) often render the same result
        memo = self._render_memo
        if memo is not None and memo[0] is result and memo[1] == palette:
            return memo[2].copy()
        img = self._draw(result, palette)
        self._render_memo = (result, palette, img.copy())
        return img

    def _draw(self, result: FrameResult, palette: str) -> np.ndarray:
        img = render_frame(result.frame, palette)
        by_id = {v.id: v for v in result.victims}
        det = result.detections
        for i in range(len(det)):
            x, y, w, h = (int(round(b)) for b in det.boxes_xywh[i])
            vid = int(det.ids[i])
            v = by_id.get(vid)
            if v is None:
                cv2.rectangle(img, (x, y), (x + w, y + h), TENTATIVE_BGR, 1)
                continue
            colour = VERDICT_BGR.get(v.verdict, TENTATIVE_BGR)
            cv2.rectangle(img, (x, y), (x + w, y + h), colour, 2)
            label = f"V{v.id} {v.verdict}"
            if v.bpm is not None:
                label += f" {v.bpm:.0f}bpm"
            if v.breaths_per_min is not None:
                label += f" {v.breaths_per_min:.0f}br"
            ty = y - 4 if y > 12 else y + h + 11
            cv2.putText(img, label, (x, ty), cv2.FONT_HERSHEY_SIMPLEX, 0.35, (0, 0, 0), 2, cv2.LINE_AA)
            cv2.putText(img, label, (x, ty), cv2.FONT_HERSHEY_SIMPLEX, 0.35, colour, 1, cv2.LINE_AA)
        for v in result.victims:
            if not v.visible:  # coasting through an occlusion: dotted outline at the prediction
                x, y, w, h = (int(round(b)) for b in v.box_xywh)
                for xx in range(x, x + w, 6):
                    cv2.line(img, (xx, y), (min(xx + 2, x + w), y), VERDICT_BGR[v.verdict], 1)
                    cv2.line(img, (xx, y + h), (min(xx + 2, x + w), y + h), VERDICT_BGR[v.verdict], 1)
        cv2.putText(img, f"t={result.frame.t_s:.1f}s {result.mode}", (3, img.shape[0] - 4),
                    cv2.FONT_HERSHEY_SIMPLEX, 0.33, (255, 255, 255), 1, cv2.LINE_AA)
        return img

    # -- persistence ---------------------------------------------------------------------------
    def _save_victims(self, which: list[_VictimState] | None = None) -> None:
        # one transaction for all of them; a thumbnail is written only when it changed
        rows = []
        for st in which if which is not None else list(self._victims.values()):
            thumb = st.thumb_png if st.thumb_png is not st.thumb_saved else None
            rows.append((st.view().to_dict(), thumb))
            st.thumb_saved = st.thumb_png
        self.store.upsert_victims(self.session_id, rows)
        if which is None:
            self.store.update_session(self.session_id, frames=self.frames, skipped_frames=self.skipped_frames,
                                      duration_s=self.duration_s, mode=self._mode_now)
            self._write_victims_json()

    def _write_victims_json(self) -> Path:
        path = self.out_dir / "victims.json"
        _write_atomic(path, (json.dumps(self.victims_json(), indent=2) + "\n").encode())
        return path

    def note_skipped(self, n: int = 1) -> None:
        """Count frames the source could not deliver (shown in the summary and report)."""
        self.skipped_frames += int(n)

    def close(self, *, status: str = "complete") -> Summary:
        """End the session: finish clips, save victims, write victims.json and report.html.

        Idempotent. The store stays open for reading (``pipeline.store.close()`` to release it).
        """
        if self._summary is not None:
            return self._summary
        if self.clips is not None:
            self.clips.close()
        if self._bin[0] and self._bin_start_s is not None:
            self.store.add_counts(self.session_id, t_s=self._bin_start_s - (self._t0_s or 0.0),
                                  frames=self._bin[0], detections=self._bin[1], victims=self._bin[2])
            self._bin = [0, 0, 0]
        self._save_victims()
        self.store.end_session(self.session_id, status=status)
        report = None
        if self.config.report:
            report = write_report(self.store, self.session_id, self.out_dir, min_confidence=self.config.min_confidence)
        vj = self._write_victims_json()
        self._summary = Summary(
            session_id=self.session_id, status=status, frames=self.frames,
            skipped_frames=self.skipped_frames, duration_s=self.duration_s,
            victims=[v.to_dict() for v in self.victims()], alarms=self._alarm_count,
            out_dir=self.out_dir, report=report, victims_json=vj,
        )
        log.info("session %d %s: %d frames, %d victims, %d alarms", self.session_id, status,
                 self.frames, len(self._victims), self._alarm_count)
        self._lock.close()  # the folder is free for the next scan
        return self._summary

    def __enter__(self) -> ScanPipeline:
        return self

    def __exit__(self, exc_type: Any, exc: Any, tb: Any) -> None:
        self.close(status="complete" if exc_type is None else "interrupted")
        self.store.close()



def _take_lock(out_dir: Path) -> Any:
    """An exclusive lock on ``out_dir`` (``scan.lock``, released when the process ends however it
    ends); a ``ConfigError`` if another scan holds it."""
    import fcntl

    f = open(out_dir / "scan.lock", "a+")  # held for the scan's lifetime  # noqa: SIM115
    try:
        fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError as err:
        f.close()
        raise ConfigError(f"another scan is writing to {out_dir}; give this one its own --out") from err
    return f
