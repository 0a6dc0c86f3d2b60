"""A synthetic scene: world layers, moving bodies, a camera path and a sensor, rendered lazily.

``Scene`` renders frame ``i`` as a pure function of ``i`` (all randomness is drawn when the
scene is built, from ``numpy.random.default_rng`` streams keyed by the seed), so every pass over
a scene gives the same bytes, and frames frozen by a flat-field correction need no rendering.
"""

from __future__ import annotations

import copy
from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any

import cv2
import numpy as np

from thermscout.synth import body as bodies
from thermscout.synth.camera import Trajectory
from thermscout.synth.environment import Layer, Negative
from thermscout.synth.sensor import Sensor, SensorModel
from thermscout.synth.truth import (
    MIN_VISIBLE_PX,
    TRUTH_FORMAT,
    bbox_xywh,
    encode_rle,
    solid_box,
)
from thermscout.synth.vitals import (
    Vitals,
    breath_rate_series,
    breath_waveform,
    heart_rate_series,
    nostril_waveform,
    phase_from_rate,
    pulse_waveform,
)
from thermscout.types import Frame, Units

# Pulse transit: the pressure wave reaches the temple ~30 ms and the wrist ~80 ms after the
# carotid (pulse wave velocity 5-10 m/s over 0.2-0.7 m of artery).
PULSE_DELAY_S = {"carotid": 0.0, "temporal": 0.03, "radial": 0.08}
# Newton cooling of a body after death: skin 3-5 h time constant at room temperature
# (algor mortis ~0.8-1 K/h for the core in the first hours; Henssge's nomogram).
DEAD_COOLING_TAU_S = 4 * 3600.0
# spots that do not follow the pulse or the breath (alive, dead): warm canthi, cool nose tip
_STATIC_SPOTS = {
    True: {"canthus": bodies.CANTHUS_K, "nose": bodies.NOSE_TIP_K},
    False: {"canthus": 0.3, "nose": bodies.NOSE_TIP_K / 2},
}
# an ROI smaller than this (2 x 2 px) is left out of the truth: too small to average noise
MIN_ROI_PX = 4
STATIC_POSES = ("standing", "sitting", "lying", "buried", "supine")
# Postural sway of the centre of pressure: standing quietly 5-10 mm RMS at 0.1-0.5 Hz (Prieto
# et al., IEEE TBME 43:956, 1996); seated ~2 mm; lying still only the breath moves the body.
SWAY_M = {"standing": 0.006, "sitting": 0.002}


@dataclass
class BodySpec:
    """A person (``kind="person"``) or an animal in the world.

    ``path`` is ``((t_s, x_px, y_px), ...)``: the body origin (on the ground below the pelvis)
    in world pixels, linearly interpolated; outside ``[path[0].t, path[-1].t]`` the body is
    absent. ``distance_m`` sets the scale (``focal_px / distance_m`` pixels per metre).
    """

    id: int
    pose: str
    height_m: float
    distance_m: float
    path: tuple[tuple[float, float, float], ...]
    vitals: Vitals
    skin_k: float
    clothing_k: float
    hair_k: float
    shoe_k: float
    kind: str = "person"
    roll_deg: float = 0.0
    mirror: bool | None = None  # None: face the direction of motion
    arm_raise_deg: float = 0.0
    elbow_deg: float = 0.0
    cooling: bool = False
    stride_m: float | None = None


@dataclass
class SceneSpec:
    """Everything a preset decides; rendering adds nothing random except the sensor noise."""

    name: str
    size: tuple[int, int]  # view (W, H)
    fps: float
    n_frames: int
    ambient_k: float
    background_k: np.ndarray  # world (Hw, Ww) float32
    layers: list[Layer]
    negatives: list[Negative]
    bodies: list[BodySpec]
    trajectory: Trajectory
    sensor: SensorModel
    focal_px: float
    pulse_amplitude_k: float
    meta: dict[str, Any] = field(default_factory=dict)


@dataclass
class _Track:
    """Per-body time series evaluated once per scene."""

    spec: BodySpec
    px_per_m: float
    hr_bpm: np.ndarray | None
    br_bpm: np.ndarray | None
    hr_phase: np.ndarray | None
    br_phase: np.ndarray | None
    gait_phase: np.ndarray
    origin_xy: np.ndarray  # (n, 2) world pixels, NaN where absent
    mirror: np.ndarray  # (n,) bool
    breath: np.ndarray  # (n,) chest displacement in [0, 1]
    spots_k: dict[str, np.ndarray]  # spot name -> (n,) temperature change (pulse, nostril)
    static: bool  # drawn once and blended (see Scene._static_layer)
    sway_px: np.ndarray  # (n, 2) whole-body displacement in pixels (static bodies)


class Scene:
    """A rendered-on-demand synthetic recording with its ground truth.

    Iterate :meth:`frames` for :class:`~thermscout.types.Frame` objects, :meth:`arrays` for the
    raw output arrays, :meth:`scene_k` for the noiseless kelvin scene; :attr:`truth` is the
    ``truth.json`` content.
    """

    def __init__(self, spec: SceneSpec, *, seed: int, units: str) -> None:
        self.spec = spec
        self.name = spec.name
        self.seed = int(seed)
        self.units = units
        self.fps = float(spec.fps)
        self.n_frames = int(spec.n_frames)
        self.size = (int(spec.size[0]), int(spec.size[1]))
        self.netd_k = float(spec.sensor.netd_k)
        self.calib = spec.sensor.calib if units == "counts" else None
        self.ffc_frames, self._frozen = spec.sensor.ffc_frames(self.n_frames, self.fps)
        self._t = np.arange(self.n_frames) / self.fps
        rng = np.random.default_rng([self.seed, 101])
        self._tracks = [self._track(b, rng) for b in spec.bodies]
        self._truth: dict[str, Any] | None = None
        self._static: dict[int, tuple[bodies.BodyLayer, bodies.BodyLayer] | None] = {}

    def __len__(self) -> int:
        return self.n_frames

    def __repr__(self) -> str:
        w, h = self.size
        return (f"Scene({self.name!r}, seed={self.seed}, {self.n_frames} frames {w}x{h} "
                f"@ {self.fps:g} fps, {self.units})")

    # ---- public iteration -------------------------------------------------------------------

    def frames(self) -> Iterator[Frame]:
        """Frames in the scene's units, each with ``meta["truth"]`` (its entry of the truth)."""
        units = {"agc": Units.AGC, "counts": Units.COUNTS}.get(self.units, Units.KELVIN)
        for i, out, entry in self._run():
            if self.units == "centikelvin":
                data = out.astype(np.float32) / np.float32(100.0)
            else:
                data = out
            yield Frame(data, float(self._t[i]), units, index=i, calib=self.calib,
                        meta={"synth": self.name, "truth": entry})

    def arrays(self) -> Iterator[np.ndarray]:
        """The output arrays (uint16 centikelvin or counts, uint8 AGC, float32 kelvin)."""
        for _, out, _ in self._run():
            yield out

    def scene_k(self) -> Iterator[np.ndarray]:
        """The noiseless kelvin scene at every frame (no optics, noise, drift or FFC)."""
        for i in range(self.n_frames):
            yield self._render(i)[0]

    @property
    def truth(self) -> dict[str, Any]:
        if self._truth is None:
            # the truth needs the renderer, but the camera only for the AGC span it records
            for _ in self._run(expose=self.units == "agc"):
                pass
        assert self._truth is not None
        return self._truth

    # ---- construction -----------------------------------------------------------------------

    def _track(self, b: BodySpec, rng: np.random.Generator) -> _Track:
        t = self._t
        px_per_m = self.spec.focal_px / b.distance_m
        path = np.asarray(b.path, dtype=np.float64)
        inside = (t >= path[0, 0]) & (t <= path[-1, 0])
        ox = np.interp(t, path[:, 0], path[:, 1])
        oy = np.interp(t, path[:, 0], path[:, 2])
        origin = np.stack([np.where(inside, ox, np.nan), np.where(inside, oy, np.nan)], 1)
        vx = np.gradient(ox) if len(t) > 1 else np.zeros_like(ox)
        if b.mirror is None:
            last = np.zeros(len(t), bool)
            facing_left = False
            for i, v in enumerate(vx):  # hold the last direction when standing still
                if abs(v) > 1e-6:
                    facing_left = v < 0
                last[i] = facing_left
            mirror = last
        else:
            mirror = np.full(len(t), bool(b.mirror))
        # gait phase: distance walked over stride length (stride ~0.8 x stature; a crawling
        # "stride" ~0.3 x stature); standing people sway at ~0.2 Hz
        dist_m = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(ox), np.diff(oy)))]) / px_per_m
        stride = b.stride_m or (0.3 if b.pose == "crawling" else 0.8) * b.height_m
        gait = dist_m / stride if b.pose in ("walking", "crawling") or b.kind != "person" \
            else 0.2 * t + rng.uniform()
        hr = br = hr_ph = br_ph = None
        v = b.vitals
        if v.breath_rate_bpm is not None:
            br = breath_rate_series(t, v, rng)
            br_ph = phase_from_rate(br, t, rng.uniform())
        if v.heart_rate_bpm is not None:
            hr = heart_rate_series(t, v, rng, br)
            hr_ph = phase_from_rate(hr, t, rng.uniform())
        spots: dict[str, np.ndarray] = {}
        breath = np.zeros(len(t))
        if hr_ph is not None:
            for name, delay in PULSE_DELAY_S.items():
                ph = np.interp(t - delay, t, hr_ph, left=hr_ph[0] - delay * hr[0] / 60.0)
                spots[name] = v.pulse_amplitude_k * pulse_waveform(ph)
        if br_ph is not None:
            breath = breath_waveform(br_ph)
            spots["nostril"] = v.nostril_amplitude_k * nostril_waveform(br_ph)
        static = (b.kind == "person" and b.pose in STATIC_POSES
                  and bool(np.all(path[:, 1:] == path[0, 1:])))
        sway = np.zeros((len(t), 2))
        amp = SWAY_M.get(b.pose, 0.0) * px_per_m if b.vitals.alive else 0.0
        if static and amp:
            ph = rng.uniform(0, 2 * np.pi, 4)
            f = (0.13, 0.37)  # two incommensurate sway components
            sway[:, 0] = amp * (0.8 * np.sin(2 * np.pi * f[0] * t + ph[0])
                                + 0.4 * np.sin(2 * np.pi * f[1] * t + ph[1]))
            sway[:, 1] = 0.3 * amp * (np.sin(2 * np.pi * f[0] * t + ph[2])
                                      + 0.5 * np.sin(2 * np.pi * f[1] * t + ph[3]))
        return _Track(b, px_per_m, hr, br, hr_ph, br_ph, gait, origin, mirror, breath, spots,
                      static, sway)

    # ---- rendering --------------------------------------------------------------------------

    def _run(self, *, expose: bool = True) -> Iterator[tuple[int, Any, dict[str, Any]]]:
        """Render, expose and describe every frame (output None when not ``expose``);
        caches the truth after a full pass."""
        spec = self.spec
        w, h = self.size
        sensor = Sensor(spec.sensor, (h, w), self.fps, self.units,
                        np.random.default_rng([self.seed, 202]))
        entries: list[dict[str, Any]] = []
        out = shown = None
        prev_offset = spec.trajectory.offsets_xy[0]
        was_frozen = False
        for i in range(self.n_frames):
            frozen = i in self._frozen and shown is not None
            if frozen:
                assert shown is not None
                entry = copy.deepcopy(shown)
                entry.update(index=i, t_s=round(float(self._t[i]), 6), ffc=True,
                             shift_xy=[0.0, 0.0], moving=bool(spec.trajectory.moving[i]))
                self._vitals_fields(entry, i)
                if self.units == "agc" and sensor.agc_range_k is not None:
                    entry["agc_range_k"] = [round(v, 4) for v in sensor.agc_range_k]
            else:
                if was_frozen:
                    sensor.flat_field()
                scene, entry = self._render(i, truth=True)
                if expose:
                    _, out = sensor.expose(scene)
                off = spec.trajectory.offsets_xy[i]
                d = -(off - prev_offset)
                entry["shift_xy"] = [round(float(d[0]), 4), round(float(d[1]), 4)]
                prev_offset = off
                entry["agc_range_k"] = (
                    [round(v, 4) for v in sensor.agc_range_k] if self.units == "agc" else None
                )
                shown = entry
            was_frozen = frozen
            entries.append(entry)
            yield i, (out.copy() if frozen and out is not None else out), entry
        self._truth = self._truth_doc(entries)

    def _render(self, i: int, *, truth: bool = False) -> tuple[np.ndarray, dict[str, Any]]:
        spec = self.spec
        w, h = self.size
        off = spec.trajectory.offsets_xy[i]
        m = np.float32([[1, 0, -off[0]], [0, 1, -off[1]]])
        img = cv2.warpAffine(spec.background_k, m, (w, h), flags=cv2.INTER_LINEAR,
                             borderMode=cv2.BORDER_REPLICATE)
        owner = np.zeros((h, w), np.int16)
        pure = np.ones((h, w), bool)  # the pixel shows one surface only (no blended edge)
        items: list[tuple[float, Any]] = [(tr.spec.distance_m, tr) for tr in self._tracks]
        items += [(layer.depth_m, layer) for layer in spec.layers]
        items.sort(key=lambda it: -it[0])
        drawn: list[tuple[_Track, bodies.BodyLayer]] = []
        for _, item in items:
            if isinstance(item, Layer):
                lt = cv2.warpAffine(item.pm_k, m, (w, h), flags=cv2.INTER_LINEAR,
                                    borderMode=cv2.BORDER_CONSTANT)
                la = cv2.warpAffine(item.alpha, m, (w, h), flags=cv2.INTER_LINEAR,
                                    borderMode=cv2.BORDER_CONSTANT)
                img *= 1.0 - la
                img += lt
                owner[la > 0.5] = 0
                pure[(la > 0.01) & (la < 0.99)] = False
                continue
            layer = self._body_layer(item, i, off)
            if layer is None:
                continue
            tag = item.spec.id if item.spec.kind == "person" else -item.spec.id
            if _composite(img, owner, pure, layer, tag):
                drawn.append((item, layer))
        entry: dict[str, Any] = {}
        if truth:
            entry = self._frame_truth(i, off, owner, pure, drawn)
        return img, entry

    def _body_layer(self, tr: _Track, i: int, off: np.ndarray) -> bodies.BodyLayer | None:
        o = tr.origin_xy[i]
        if not np.isfinite(o[0]):
            return None
        b = tr.spec
        w, h = self.size
        # cheap cull: bodies wholly outside the view (with their full size as margin)
        reach = 1.2 * b.height_m * tr.px_per_m
        vx, vy = o[0] - off[0], o[1] - off[1]
        if vx < -reach or vx > w + reach or vy < -reach or vy > h + reach:
            return None
        if tr.static:
            return self._static_layer(tr, i, off)
        sk = self._skeleton(tr, i)
        return bodies.render_body(
            sk, origin_xy=(vx, vy), px_per_m=tr.px_per_m, roll_deg=b.roll_deg,
            mirror=bool(tr.mirror[i]), temps_k=self._temps(b, i), ambient_k=self.spec.ambient_k,
            spot_k={**_STATIC_SPOTS[b.vitals.alive], **{k: float(v[i]) for k, v in
                                                         tr.spots_k.items()}},
            clip_xywh=(0, 0, w, h),
        )

    def _skeleton(self, tr: _Track, i: int, breath: float | None = None) -> bodies.Skeleton:
        b = tr.spec
        if b.kind != "person":
            return bodies.animal_skeleton(b.height_m, phase=float(tr.gait_phase[i]))
        return bodies.skeleton(
            b.pose, b.height_m, phase=float(tr.gait_phase[i]),
            breath=float(tr.breath[i]) if breath is None else breath,
            chest_excursion_m=b.vitals.chest_excursion_m, arm_raise_deg=b.arm_raise_deg,
            elbow_deg=b.elbow_deg)

    def _temps(self, b: BodySpec, i: int) -> dict[str, float]:
        amb = self.spec.ambient_k
        decay = float(np.exp(-self._t[i] / DEAD_COOLING_TAU_S)) if b.cooling else 1.0
        temps = {"skin": b.skin_k, "cloth": b.clothing_k, "hair": b.hair_k, "shoe": b.shoe_k,
                 "fur": b.clothing_k}
        return {k: amb + (v - amb) * decay for k, v in temps.items()}

    def _static_layer(self, tr: _Track, i: int, off: np.ndarray) -> bodies.BodyLayer | None:
        """A body that does not move except by breathing: rendered once at rest and once at
        full inhalation in world pixels; each frame blends the two (sub-pixel chest motion
        changes edge coverage linearly), adds the pulse and breath spots, cools a dead body,
        and follows the camera with a sub-pixel warp like the background."""
        cache = self._static.get(tr.spec.id)
        if cache is None:
            cache = self._static[tr.spec.id] = self._render_static(tr)
        if cache is None:
            return None
        rest, full = cache
        b = tr.spec
        amb = np.float32(self.spec.ambient_k)
        br = np.float32(tr.breath[i])
        alpha = rest.alpha + br * (full.alpha - rest.alpha)
        pm = rest.pm_k + br * (full.pm_k - rest.pm_k)
        if b.cooling:
            decay = np.float32(np.exp(-self._t[i] / DEAD_COOLING_TAU_S))
            pm = alpha * amb + decay * (pm - alpha * amb)
        for key, (sx0, sy0, g, _) in rest.spot_weights.items():
            series = tr.spots_k.get(key.split("#")[0])
            if series is not None and series[i]:
                gh, gw = g.shape
                pm[sy0:sy0 + gh, sx0:sx0 + gw] += np.float32(series[i]) * g * alpha[
                    sy0:sy0 + gh, sx0:sx0 + gw]
        off = off - tr.sway_px[i]  # the body sways, i.e. moves against the view
        ix, iy = int(np.floor(off[0])), int(np.floor(off[1]))
        fx, fy = float(off[0] - ix), float(off[1] - iy)
        m = np.float32([[1, 0, 1 - fx], [0, 1, 1 - fy]])
        h, w = alpha.shape
        size = (w + 2, h + 2)
        pm_v = cv2.warpAffine(pm, m, size, flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT)
        a_v = cv2.warpAffine(alpha, m, size, flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT)
        part = cv2.warpAffine(rest.part_index, m, size, flags=cv2.INTER_NEAREST,
                              borderMode=cv2.BORDER_CONSTANT)
        spots = {}
        for key, (sx0, sy0, g, roi) in rest.spot_weights.items():
            spots[key] = (sx0 + 1 if fx < 0.5 else sx0, sy0 + 1 if fy < 0.5 else sy0, g, roi)
        return bodies.BodyLayer(rest.x0 - ix - 1, rest.y0 - iy - 1, pm_v, a_v, part,
                                rest.part_names, spots, rest.full_area_px)

    def _render_static(self, tr: _Track) -> tuple[bodies.BodyLayer, bodies.BodyLayer] | None:
        b = tr.spec
        offs = self.spec.trajectory.offsets_xy
        w, h = self.size
        lo = np.floor((offs - tr.sway_px).min(axis=0)).astype(int) - 2
        hi = np.ceil((offs - tr.sway_px).max(axis=0)).astype(int) + 2
        clip = (int(lo[0]), int(lo[1]), int(hi[0] - lo[0]) + w, int(hi[1] - lo[1]) + h)
        i0 = int(np.flatnonzero(np.isfinite(tr.origin_xy[:, 0]))[0])
        o = tr.origin_xy[i0]
        temps = {k: v for k, v in self._temps(b, 0).items()}
        layers = []
        for breath in (0.0, 1.0):
            layer = bodies.render_body(
                self._skeleton(tr, i0, breath), origin_xy=(float(o[0]), float(o[1])),
                px_per_m=tr.px_per_m, roll_deg=b.roll_deg, mirror=bool(tr.mirror[i0]),
                temps_k=temps, ambient_k=self.spec.ambient_k, spot_k=_STATIC_SPOTS[b.vitals.alive],
                clip_xywh=clip)
            if layer is None:
                return None
            layers.append(layer)
        rest, full = layers
        if rest.alpha.shape != full.alpha.shape or (rest.x0, rest.y0) != (full.x0, full.y0):
            full = _reframe(full, rest)
        return rest, full

    # ---- truth ------------------------------------------------------------------------------

    def _vitals_fields(self, entry: dict[str, Any], i: int) -> None:
        by_id = {tr.spec.id: tr for tr in self._tracks if tr.spec.kind == "person"}
        for p in entry["people"]:
            tr = by_id[p["id"]]
            p["heart_rate_bpm"] = None if tr.hr_bpm is None else round(float(tr.hr_bpm[i]), 3)
            p["breath_rate_bpm"] = None if tr.br_bpm is None else round(float(tr.br_bpm[i]), 3)

    def _frame_truth(self, i: int, off: np.ndarray, owner: np.ndarray, pure: np.ndarray,
                     drawn: list[tuple[_Track, bodies.BodyLayer]]) -> dict[str, Any]:
        w, h = self.size
        people: list[dict[str, Any]] = []
        negatives: list[dict[str, Any]] = []
        # ROI pixels keep a pixel's distance from any blended edge (edges move sub-pixel)
        clean = cv2.erode(pure.astype(np.uint8), np.ones((3, 3), np.uint8)) > 0
        for tr, layer in drawn:
            b = tr.spec
            lh, lw = layer.alpha.shape
            vx0, vy0 = max(layer.x0, 0), max(layer.y0, 0)
            vx1, vy1 = min(layer.x0 + lw, w), min(layer.y0 + lh, h)
            cx0, cy0 = vx0 - layer.x0, vy0 - layer.y0
            csl = np.s_[cy0:cy0 + (vy1 - vy0), cx0:cx0 + (vx1 - vx0)]
            tag = b.id if b.kind == "person" else -b.id
            vis = owner[vy0:vy1, vx0:vx1] == tag
            n_vis = int(vis.sum())
            if n_vis < MIN_VISIBLE_PX:
                continue
            box = bbox_xywh(vis, vx0, vy0)
            assert box is not None
            if b.kind != "person":
                negatives.append({"kind": "animal", "id": b.id, "box_xywh": box})
                continue
            full_box = bbox_xywh(layer.alpha[csl] > 0.5, vx0, vy0)
            n_full = max(layer.full_area_px, float(n_vis))
            x, y, bw, bh = box
            crop = vis[y - vy0:y - vy0 + bh, x - vx0:x - vx0 + bw]
            # part index -> truth group number (0 = none), then one bounding box per group
            lut = np.zeros(len(layer.part_names) + 1, np.uint8)
            for k, name in enumerate(layer.part_names):
                group = name if name in bodies.TRUTH_PARTS else bodies.PART_GROUPS.get(name)
                if group is not None:
                    lut[k + 1] = bodies.TRUTH_PARTS.index(group) + 1
            groups = np.where(vis, lut[layer.part_index[csl]], 0)
            parts: dict[str, list[int]] = {}
            for g, group in enumerate(bodies.TRUTH_PARTS, start=1):
                pb = bbox_xywh(groups == g, vx0, vy0)
                if pb is not None:
                    parts[group] = pb
            if "face" in parts and "head" in parts:  # the face is part of the head
                parts["head"] = _union(parts["head"], parts["face"])
            best: dict[str, tuple[int, list[int]]] = {}
            for key, (sx0, sy0, g, spot_roi) in layer.spot_weights.items():
                name = key.split("#")[0]
                if name not in bodies.ARTERIES and name != "nostril":
                    continue
                roi = np.zeros(layer.alpha.shape, bool)
                gh, gw = g.shape
                roi[sy0:sy0 + gh, sx0:sx0 + gw] = spot_roi
                roi_vis = roi[csl] & vis & clean[vy0:vy1, vx0:vx1]
                rb = solid_box(roi_vis, vx0, vy0)  # nothing of an occluder inside the box
                n = 0 if rb is None else rb[2] * rb[3]
                if n >= MIN_ROI_PX and (name not in best or n > best[name][0]):
                    best[name] = (n, rb)
            arteries = {k: v[1] for k, v in sorted(best.items()) if k != "nostril"}
            breathing = {"nostril": best["nostril"][1]} if "nostril" in best else {}
            people.append({
                "id": b.id,
                "box_xywh": box,
                "full_box_xywh": full_box,
                "visible": round(min(n_vis / n_full, 1.0), 4),
                "alive": b.vitals.alive,
                "mask": encode_rle(crop),
                "parts": parts,
                "arteries": arteries,
                "breathing": breathing,
                "heart_rate_bpm": None,
                "breath_rate_bpm": None,
            })
        for neg in self.spec.negatives:
            x, y, bw, bh = neg.box_xywh
            vx0, vy0 = x - off[0], y - off[1]
            x0, y0 = int(np.floor(max(vx0, 0))), int(np.floor(max(vy0, 0)))
            x1, y1 = int(np.ceil(min(vx0 + bw, w))), int(np.ceil(min(vy0 + bh, h)))
            if x1 - x0 >= 1 and y1 - y0 >= 1:
                negatives.append({"kind": neg.kind, "box_xywh": [x0, y0, x1 - x0, y1 - y0]})
        people.sort(key=lambda p: p["id"])
        entry = {
            "index": i,
            "t_s": round(float(self._t[i]), 6),
            "moving": bool(self.spec.trajectory.moving[i]),
            "shift_xy": [0.0, 0.0],
            "offset_xy": [round(float(off[0] - self.spec.trajectory.offsets_xy[0][0]), 4),
                          round(float(off[1] - self.spec.trajectory.offsets_xy[0][1]), 4)],
            "ffc": False,
            "agc_range_k": None,
            "people": people,
            "negatives": negatives,
        }
        self._vitals_fields(entry, i)
        return entry

    def _truth_doc(self, entries: list[dict[str, Any]]) -> dict[str, Any]:
        spec = self.spec
        people = {}
        for tr in self._tracks:
            b = tr.spec
            if b.kind != "person":
                continue
            people[str(b.id)] = {
                "id": b.id,
                "alive": b.vitals.alive,
                "pose": b.pose,
                "distance_m": b.distance_m,
                "height_m": b.height_m,
                "skin_k": round(b.skin_k, 3),
                "clothing_k": round(b.clothing_k, 3),
                "pulse_amplitude_k": b.vitals.pulse_amplitude_k if b.vitals.alive else 0.0,
                "heart_rate_bpm": None if tr.hr_bpm is None else np.round(tr.hr_bpm, 3).tolist(),
                "breath_rate_bpm": None if tr.br_bpm is None else np.round(tr.br_bpm, 3).tolist(),
                "cooling": b.cooling,
            }
        c = self.calib
        return {
            "format": TRUTH_FORMAT,
            "scenario": self.name,
            "seed": self.seed,
            "fps": self.fps,
            "n_frames": self.n_frames,
            "size": list(self.size),
            "units": self.units,
            "calib": None if c is None else {"r1": c.r1, "r2": c.r2, "b": c.b, "f": c.f, "o": c.o},
            "netd_k": self.netd_k,
            "ambient_k": round(spec.ambient_k, 3),
            "pulse_amplitude_k": spec.pulse_amplitude_k,
            "focal_px": round(spec.focal_px, 3),
            "ffc_frames": list(self.ffc_frames),
            "people": people,
            "negatives": [{"kind": n.kind, "temp_k": round(n.temp_k, 2)} for n in spec.negatives]
            + [{"kind": "animal", "id": tr.spec.id, "temp_k": round(tr.spec.clothing_k, 2)}
               for tr in self._tracks if tr.spec.kind != "person"],
            "frames": entries,
        }


def _composite(img: np.ndarray, owner: np.ndarray, pure: np.ndarray, layer: bodies.BodyLayer,
               tag: int) -> bool:
    """Paint ``layer`` over ``img`` (in place); mark its covered pixels in ``owner`` and its
    partly covered ones as not ``pure``."""
    h, w = img.shape
    lh, lw = layer.alpha.shape
    x0, y0 = max(layer.x0, 0), max(layer.y0, 0)
    x1, y1 = min(layer.x0 + lw, w), min(layer.y0 + lh, h)
    if x1 <= x0 or y1 <= y0:
        return False
    csl = np.s_[y0 - layer.y0:y1 - layer.y0, x0 - layer.x0:x1 - layer.x0]
    a = layer.alpha[csl]
    sl = img[y0:y1, x0:x1]
    sl *= 1.0 - a
    sl += layer.pm_k[csl]
    owner[y0:y1, x0:x1][a > 0.5] = tag
    p = pure[y0:y1, x0:x1]
    p[(a > 0.01) & (a < 0.99)] = False
    p[a >= 0.99] = True
    return True


def _union(a: list[int], b: list[int]) -> list[int]:
    x0, y0 = min(a[0], b[0]), min(a[1], b[1])
    x1, y1 = max(a[0] + a[2], b[0] + b[2]), max(a[1] + a[3], b[1] + b[3])
    return [x0, y0, x1 - x0, y1 - y0]


def _reframe(layer: bodies.BodyLayer, like: bodies.BodyLayer) -> bodies.BodyLayer:
    """``layer`` re-cut to the canvas of ``like`` (zero where it has no pixels)."""
    h, w = like.alpha.shape
    out = []
    for arr in (layer.pm_k, layer.alpha):
        o = np.zeros((h, w), arr.dtype)
        dx, dy = layer.x0 - like.x0, layer.y0 - like.y0
        lh, lw = arr.shape
        x0, y0 = max(dx, 0), max(dy, 0)
        x1, y1 = min(dx + lw, w), min(dy + lh, h)
        if x1 > x0 and y1 > y0:
            o[y0:y1, x0:x1] = arr[y0 - dy:y1 - dy, x0 - dx:x1 - dx]
        out.append(o)
    return bodies.BodyLayer(like.x0, like.y0, out[0], out[1], like.part_index, like.part_names,
                            like.spot_weights, like.full_area_px)
