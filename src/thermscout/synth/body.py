"""Articulated people (and animals) drawn as anti-aliased primitives in kelvin.

A body is a 2-D skeleton in metres (x right or forward, y up, origin on the ground below the
pelvis) for one pose at one instant; ``render_body`` scales it by the pixels-per-metre its
distance gives, rolls it, places it and paints each part's coverage with OpenCV's sub-pixel
(``shift``) anti-aliased primitives on a canvas just larger than the body, so sub-pixel motion
(breathing) changes edge coverage smoothly. Segment lengths are fractions of stature from
Drillis & Contini (1966), as tabulated in Winter, *Biomechanics and Motor Control of Human
Movement*, 4th ed., fig. 4.1.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import math

import cv2
import numpy as np

POSES = ("standing", "walking", "sitting", "lying", "crawling", "buried", "supine")

# Skin 32-35.5 C and clothing 26-33 C surface temperatures of people at room temperature
# (issue 3; cf. Fernandez-Cuevas et al., Infrared Phys. Technol. 71:28, 2015).
SKIN_K_RANGE = (305.15, 308.65)
CLOTHING_K_RANGE = (299.15, 306.15)
# A face is warmest at the inner eye canthi (+0.3-0.8 K over the face) and coolest at the nose
# tip (1-3 K below the face, depending on ambient) (Vardasca et al., J. Therm. Biol. 2019).
CANTHUS_K = 0.6
NOSE_TIP_K = -1.2
# Hands run 1-3 K cooler than the face in a cool room (peripheral vasoconstriction).
HAND_K = -1.5
# Apparent temperature falls towards a body's silhouette, where the surface is seen at grazing
# angles and its directional emissivity drops (and skin curves away from the core).
LIMB_DARKENING = 0.12

SHIFT = 4  # OpenCV fixed-point bits: coordinates are drawn to 1/16 pixel
_ONE = 1 << SHIFT

# part name -> truth group; parts drawn in list order, later parts cover earlier ones
PART_GROUPS = {
    "hair": "head",
    "face": "head",
    "neck": "neck",
    "chest": "chest",
    "hand_left": "hand_left",
    "hand_right": "hand_right",
}
TRUTH_PARTS = ("head", "face", "neck", "chest", "hand_left", "hand_right")
ARTERIES = ("carotid", "temporal", "radial")


@dataclass(frozen=True)
class Shape:
    """One drawing primitive of a part, in metres (body frame)."""

    kind: str  # "capsule" (p0, p1, r0, r1) | "ellipse" (centre, semi-axes, angle) | "poly"
    points: tuple[tuple[float, float], ...]
    radii: tuple[float, float] = (0.0, 0.0)
    angle_deg: float = 0.0


@dataclass(frozen=True)
class Part:
    name: str
    material: str  # "skin" | "cloth" | "hair" | "shoe"
    shapes: tuple[Shape, ...]
    offset_k: float = 0.0


@dataclass(frozen=True)
class Spot:
    """A point temperature feature: an artery, the nostrils, an eye canthus, the nose tip."""

    name: str
    xy: tuple[float, float]  # metres, body frame
    sigma_m: float
    on: str  # part name the spot lies on (its effect is masked to that part)


@dataclass
class Skeleton:
    parts: list[Part]
    spots: list[Spot]
    view: str  # "front" | "side"


@dataclass(frozen=True)
class BodyLayer:
    """A rendered body on its canvas: top-left (x0, y0) in view pixels."""

    x0: int
    y0: int
    pm_k: np.ndarray  # (h, w) float32 kelvin premultiplied by alpha (composite: I(1-a) + pm)
    alpha: np.ndarray  # (h, w) float32 coverage in [0, 1]
    part_index: np.ndarray  # (h, w) uint8: 1 + index into part_names, 0 outside
    part_names: tuple[str, ...]
    # spot key -> (x0, y0, effect weight (h, w) float32, ROI mask (h, w) bool) on the canvas
    spot_weights: dict[str, tuple[int, int, np.ndarray, np.ndarray]] = field(default_factory=dict)
    full_area_px: float = 0.0  # whole silhouette, including parts outside the canvas


def _capsule(p0, p1, r0, r1) -> Shape:
    return Shape("capsule", (tuple(p0), tuple(p1)), (r0, r1))


def _chain(start, lengths, angles_deg) -> list[np.ndarray]:
    """Joint positions from ``start``: each segment hangs at an angle from the downward vertical
    (positive towards +x)."""
    pts = [np.asarray(start, dtype=np.float64)]
    for length, a in zip(lengths, angles_deg):
        r = np.radians(a)
        pts.append(pts[-1] + length * np.array([np.sin(r), -np.cos(r)]))
    return pts


def skeleton(
    pose: str, height_m: float, *, phase: float = 0.0, breath: float = 0.0,
    chest_excursion_m: float = 0.003, arm_raise_deg: float = 0.0, elbow_deg: float = 0.0,
) -> Skeleton:
    """The parts and spots of a ``pose`` at gait ``phase`` (cycles) and breath level in [0, 1].

    Front view for standing, buried and supine (on the back, seen from above) people; side
    view (facing +x) for walking, sitting, lying (on the side) and crawling. Breathing lifts
    the shoulders (front) or pushes the chest wall out (side) by ``breath *
    chest_excursion_m``.
    """
    if pose not in POSES:
        raise ValueError(f"unknown pose {pose!r}")
    h = height_m
    d = breath * chest_excursion_m
    if pose in ("standing", "buried", "supine"):
        raise_deg = arm_raise_deg if pose == "buried" else 0.0
        return _front(h, d, raise_deg, elbow_deg if pose == "buried" else 0.0)
    return _side(h, d, phase, pose)


def _front(h: float, d: float, arm_raise_deg: float, elbow_deg: float) -> Skeleton:
    sh_y = 0.818 * h + d
    sh_x = 0.115 * h
    hip_y, hip_x = 0.50 * h, 0.052 * h
    neck_base = np.array([0.0, sh_y])
    chin = np.array([0.0, 0.87 * h + d])
    head_c = np.array([0.0, 0.935 * h + d])
    head_ax = (0.046 * h, 0.066 * h)
    arm_l = [0.186 * h, 0.146 * h]
    right = _chain((-sh_x, sh_y - 0.015 * h), arm_l, [-8.0, -4.0])
    # a raised arm bends at the elbow (by elbow_deg) so the hand comes back towards the head
    left = _chain((sh_x, sh_y - 0.015 * h), arm_l,
                  [8 + arm_raise_deg, 4 + arm_raise_deg - elbow_deg])
    legs = [
        _chain((s * hip_x, hip_y), [0.245 * h, 0.246 * h], [s * 3.0, s * 1.0]) for s in (-1, 1)
    ]
    parts: list[Part] = []
    for s, (hip, knee, ankle) in zip((-1, 1), legs):
        parts.append(Part(f"leg_{'left' if s > 0 else 'right'}", "cloth", (
            _capsule(hip, knee, 0.046 * h, 0.034 * h), _capsule(knee, ankle, 0.034 * h, 0.024 * h),
        )))
        parts.append(Part(f"foot_{'left' if s > 0 else 'right'}", "shoe", (
            Shape("ellipse", ((ankle[0] + s * 0.01 * h, ankle[1] - 0.012 * h),),
                  (0.03 * h, 0.022 * h)),)))
    waist = 0.55 * h + d * 0.3
    parts.append(Part("abdomen", "cloth", (Shape("poly", (
        (-0.105 * h, waist + 0.08 * h), (0.105 * h, waist + 0.08 * h),
        (0.1 * h, hip_y - 0.04 * h), (-0.1 * h, hip_y - 0.04 * h))),), offset_k=0.4))
    parts.append(Part("chest", "cloth", (Shape("poly", (
        (-sh_x - 0.02 * h, sh_y - 0.005 * h), (-0.04 * h, sh_y + 0.012 * h),
        (0.04 * h, sh_y + 0.012 * h), (sh_x + 0.02 * h, sh_y - 0.005 * h),
        (0.105 * h, waist + 0.075 * h), (-0.105 * h, waist + 0.075 * h))),)))
    for name, (sh, el, wr) in (("left", left), ("right", right)):
        parts.append(Part(f"arm_{name}", "cloth", (
            _capsule(sh, el, 0.03 * h, 0.024 * h), _capsule(el, wr, 0.024 * h, 0.019 * h),
        ), offset_k=-0.3))
        hand_dir = (wr - el) / max(np.linalg.norm(wr - el), 1e-9)
        tip = wr + 0.1 * h * hand_dir
        parts.append(Part(f"hand_{name}", "skin", (
            _capsule(wr - 0.02 * h * hand_dir, tip, 0.018 * h, 0.022 * h),), offset_k=HAND_K))
    parts.append(Part("neck", "skin", (_capsule(neck_base, chin, 0.034 * h, 0.032 * h),),
                      offset_k=0.3))
    parts.append(Part("hair", "hair", (
        Shape("ellipse", ((head_c[0], head_c[1] + 0.004 * h),), (head_ax[0] + 0.004 * h,
              head_ax[1] + 0.002 * h)),)))
    parts.append(Part("face", "skin", (
        Shape("ellipse", ((head_c[0], head_c[1] - 0.008 * h),), (head_ax[0] - 0.002 * h,
              head_ax[1] - 0.012 * h)),)))
    eye_y = head_c[1] + 0.002 * h
    nose_y = head_c[1] - 0.022 * h
    left_hand = parts[[p.name for p in parts].index("hand_left")].shapes[0].points[0]
    right_hand = parts[[p.name for p in parts].index("hand_right")].shapes[0].points[0]
    spots = [
        Spot("canthus", (-0.008 * h, eye_y), 0.004 * h, "face"),
        Spot("canthus", (0.008 * h, eye_y), 0.004 * h, "face"),
        Spot("nose", (0.0, nose_y), 0.006 * h, "face"),
        Spot("nostril", (0.0, nose_y - 0.01 * h), 0.006 * h, "face"),
        Spot("temporal", (-0.027 * h, head_c[1] + 0.012 * h), 0.005 * h, "face"),
        Spot("temporal", (0.027 * h, head_c[1] + 0.012 * h), 0.005 * h, "face"),
        Spot("carotid", (-0.017 * h, chin[1] - 0.02 * h - d), 0.006 * h, "neck"),
        Spot("carotid", (0.017 * h, chin[1] - 0.02 * h - d), 0.006 * h, "neck"),
        Spot("radial", tuple(left_hand), 0.0065 * h, "hand_left"),
        Spot("radial", tuple(np.asarray(right_hand)), 0.0065 * h, "hand_right"),
    ]
    return Skeleton(parts, spots, "front")


def _side(h: float, d: float, phase: float, pose: str) -> Skeleton:
    w = 2 * np.pi * phase
    if pose == "walking":
        # sagittal joint angles of normal gait: hip +-25 deg, knee flexion up to ~60 deg in
        # swing, arm swing +-20 deg (Winter 2009, ch. 1)
        hip = (0.0, 0.50 * h)
        sh = (0.01 * h, 0.80 * h + 0.01 * h * np.cos(2 * w))
        thigh = [25 * np.sin(w), 25 * np.sin(w + np.pi)]
        knee = [max(0.0, 55 * np.sin(w + 1.3)), max(0.0, 55 * np.sin(w + np.pi + 1.3))]
        legs = [_chain(hip, [0.245 * h, 0.246 * h], [t, t - k]) for t, k in zip(thigh, knee)]
        arms = [_chain(sh, [0.186 * h, 0.146 * h], [-a, -a + 18]) for a in
                (20 * np.sin(w), 20 * np.sin(w + np.pi))]
        lean = 4.0
    elif pose == "sitting":
        hip = (0.0, 0.27 * h)
        sh = (-0.01 * h, 0.27 * h + 0.29 * h)
        legs = [_chain(hip, [0.245 * h, 0.246 * h], [88, 0 + o]) for o in (0, 6)]
        arms = [_chain(sh, [0.186 * h, 0.146 * h], [8 + o, 70 + o]) for o in (0, 8)]
        lean = -2.0
    elif pose == "crawling":
        # hands and knees: torso roughly level at ~0.3 h, limbs alternate (diagonal gait)
        hip = (0.0, 0.30 * h)
        sh = (0.29 * h, 0.31 * h)
        a = 12 * np.sin(w)
        legs = [_chain(hip, [0.245 * h, 0.246 * h], [o + 2, -92]) for o in (a, -a)]
        arms = [_chain(sh, [0.16 * h, 0.146 * h], [o + 4, o - 4]) for o in (-a, a)]
        lean = 0.0
    else:  # lying on the side, drawn standing and rolled by the caller
        hip = (0.0, 0.50 * h)
        sh = (0.0, 0.80 * h)
        legs = [_chain(hip, [0.245 * h, 0.246 * h], [o, o - 2]) for o in (3, -3)]
        arms = [_chain(sh, [0.186 * h, 0.146 * h], [o, o + 4]) for o in (3, 8)]
        lean = 0.0
    hip_v = np.asarray(hip)
    sh_v = np.asarray(sh)
    axis = sh_v - hip_v
    axis_n = axis / np.linalg.norm(axis)
    fwd = np.array([axis_n[1], -axis_n[0]])  # chest side (+x for an upright torso)
    if pose == "crawling":
        fwd = -fwd  # the chest faces the ground, the back faces up
    neck_base = sh_v + 0.03 * h * axis_n
    tilt = np.radians(lean)
    head_dir = np.array([np.sin(tilt), np.cos(tilt)]) if pose != "crawling" else \
        np.array([0.8, 0.6])
    chin = neck_base + 0.06 * h * head_dir
    head_c = neck_base + 0.12 * h * head_dir + 0.01 * h * np.array([1.0, 0.0])
    parts: list[Part] = []
    names = ("right", "left")  # far side first (facing +x, the near side is the left)
    for name, (hp, kn, an) in zip(names, legs):
        parts.append(Part(f"leg_{name}", "cloth", (
            _capsule(hp, kn, 0.048 * h, 0.034 * h), _capsule(kn, an, 0.034 * h, 0.024 * h)),
            offset_k=-0.5 if name == "right" else 0.0))
        toe_dir = np.array([1.0, 0.0]) if pose != "crawling" else np.array([-1.0, -0.2])
        parts.append(Part(f"foot_{name}", "shoe", (
            _capsule(an, an + 0.11 * h * toe_dir, 0.02 * h, 0.018 * h),)))
    # far arm behind the torso
    far_arm = arms[0]
    parts += _side_arm("right", far_arm, h, offset_k=-0.6)
    back = -fwd
    torso = (
        tuple(sh_v + back * 0.06 * h + axis_n * 0.02 * h),
        tuple(sh_v + fwd * (0.065 * h + d) + axis_n * 0.0),
        tuple(hip_v + axis * 0.45 + fwd * (0.06 * h + 0.6 * d)),
        tuple(hip_v + fwd * 0.055 * h - axis_n * 0.03 * h),
        tuple(hip_v + back * 0.06 * h - axis_n * 0.03 * h),
    )
    parts.append(Part("abdomen", "cloth", (Shape("poly", torso[2:] + (
        tuple(hip_v + axis * 0.45 + back * 0.06 * h),)),), offset_k=0.4))
    parts.append(Part("chest", "cloth", (Shape("poly", (torso[0], torso[1], torso[2],
        tuple(hip_v + axis * 0.45 + back * 0.06 * h))),)))
    parts.append(Part("neck", "skin", (_capsule(neck_base, chin, 0.034 * h, 0.032 * h),),
                      offset_k=0.3))
    parts.append(Part("hair", "hair", (
        Shape("ellipse", (tuple(head_c - np.array([0.008 * h, -0.004 * h])),),
              (0.052 * h, 0.062 * h)),)))
    face_c = head_c + np.array([0.012 * h, -0.008 * h])
    parts.append(Part("face", "skin", (
        Shape("ellipse", (tuple(face_c),), (0.042 * h, 0.05 * h)),
        _capsule(face_c + np.array([0.03 * h, 0.0]), face_c + np.array([0.05 * h, -0.012 * h]),
                 0.01 * h, 0.006 * h)), ))
    parts += _side_arm("left", arms[1], h)
    nose_tip = face_c + np.array([0.05 * h, -0.012 * h])
    wrist = arms[1][2]
    spots = [
        Spot("canthus", tuple(face_c + np.array([0.03 * h, 0.012 * h])), 0.004 * h, "face"),
        Spot("nose", tuple(nose_tip), 0.006 * h, "face"),
        Spot("nostril", tuple(nose_tip + np.array([-0.008 * h, -0.008 * h])), 0.005 * h, "face"),
        Spot("temporal", tuple(face_c + np.array([-0.004 * h, 0.018 * h])), 0.0055 * h, "face"),
        Spot("carotid", tuple(0.5 * (neck_base + chin) + 0.015 * h * fwd), 0.0065 * h, "neck"),
        Spot("radial", tuple(wrist), 0.0065 * h, "hand_left"),
    ]
    return Skeleton(parts, spots, "side")


def _side_arm(name: str, arm: list[np.ndarray], h: float, offset_k: float = 0.0) -> list[Part]:
    sh, el, wr = arm
    hand_dir = (wr - el) / max(float(np.linalg.norm(wr - el)), 1e-9)
    return [
        Part(f"arm_{name}", "cloth", (_capsule(sh, el, 0.03 * h, 0.024 * h),
                                     _capsule(el, wr, 0.024 * h, 0.019 * h)), offset_k - 0.3),
        Part(f"hand_{name}", "skin", (_capsule(wr - 0.02 * h * hand_dir, wr + 0.09 * h * hand_dir,
                                               0.017 * h, 0.015 * h),), HAND_K + offset_k),
    ]


def render_body(
    sk: Skeleton,
    *,
    origin_xy: tuple[float, float],
    px_per_m: float,
    roll_deg: float,
    mirror: bool,
    temps_k: dict[str, float],
    ambient_k: float,
    spot_k: dict[str, float],
    clip_xywh: tuple[int, int, int, int] | None = None,
) -> BodyLayer | None:
    """Paint a skeleton in view pixels; ``None`` when nothing of it falls inside ``clip_xywh``.

    ``origin_xy`` is where the body frame origin lands (pixels, sub-pixel allowed); ``roll_deg``
    rotates the body counter-clockwise on the image; ``mirror`` flips x (facing left).
    ``temps_k`` maps materials to kelvin; ``spot_k`` maps spot names to their temperature change
    (artery pulse, nostril breath, canthus, nose tip), applied as Gaussians masked to the part.
    The canvas is cut to ``clip_xywh`` (the view); ``full_area_px`` still counts the whole body.
    """
    c, s = np.cos(np.radians(roll_deg)), np.sin(np.radians(roll_deg))
    sx = -1.0 if mirror else 1.0

    def to_px(pts: np.ndarray) -> np.ndarray:
        x = pts[..., 0] * sx
        y = pts[..., 1]
        xr, yr = c * x - s * y, s * x + c * y
        return np.stack([origin_xy[0] + px_per_m * xr, origin_xy[1] - px_per_m * yr], -1)

    # transform every shape point once; per-part pixel bounds include radii and the AA rim
    shapes: list[tuple[int, str, int, int, tuple[float, float]]] = []
    pts: list[tuple[float, float]] = []
    for i, part in enumerate(sk.parts):
        for sh in part.shapes:
            shapes.append((i, sh.kind, len(pts), len(sh.points),
                           (sh.radii[0] * px_per_m, sh.radii[1] * px_per_m)))
            pts.extend(sh.points)
    pp = to_px(np.asarray(pts, dtype=np.float64))
    ex = to_px(np.asarray([[0.0, 0.0], [1.0, 0.0]]))
    ell_deg = float(np.degrees(np.arctan2(ex[1, 1] - ex[0, 1], ex[1, 0] - ex[0, 0])))
    n_parts = len(sk.parts)
    # per-shape then per-part bounds, vectorised (shapes are listed part by part)
    starts = np.fromiter((k for _, _, k, _, _ in shapes), np.intp, len(shapes))
    reach = np.fromiter((max(r) + 2.0 for *_, r in shapes), np.float64, len(shapes))[:, None]
    lo = np.minimum.reduceat(pp, starts, axis=0) - reach
    hi = np.maximum.reduceat(pp, starts, axis=0) + reach
    owner = np.fromiter((i for i, *_ in shapes), np.intp, len(shapes))
    first = np.flatnonzero(np.r_[True, owner[1:] != owner[:-1]])
    b = np.full((n_parts, 4), np.nan)
    b[owner[first], :2] = np.minimum.reduceat(lo, first, axis=0)
    b[owner[first], 2:] = np.maximum.reduceat(hi, first, axis=0)
    margin = 3
    x0 = int(np.floor(b[:, 0].min())) - margin
    y0 = int(np.floor(b[:, 1].min())) - margin
    x1 = int(np.ceil(b[:, 2].max())) + margin + 1
    y1 = int(np.ceil(b[:, 3].max())) + margin + 1
    full_area = None
    if clip_xywh is not None:
        cx, cy, cw, ch = clip_xywh
        cut = (max(x0, cx - margin), max(y0, cy - margin), min(x1, cx + cw + margin),
               min(y1, cy + ch + margin))
        if cut[2] <= cut[0] or cut[3] <= cut[1]:
            return None
        if cut != (x0, y0, x1, y1):
            full_area = _full_area(shapes, pp, ell_deg, (x0, y0, x1, y1))
            x0, y0, x1, y1 = cut
    w, h = x1 - x0, y1 - y0
    temp = np.zeros((h, w), np.float32)
    alpha = np.zeros((h, w), np.float32)
    part_index = np.zeros((h, w), np.uint8)
    names = tuple(p.name for p in sk.parts)
    part_alpha: dict[str, tuple[tuple[slice, slice], np.ndarray]] = {}
    by_part: dict[int, list] = {}
    for item in shapes:
        by_part.setdefault(item[0], []).append(item)
    bi = b.tolist()
    for i, part in enumerate(sk.parts):
        if i not in by_part:
            continue
        bx0, by0, bx1, by1 = bi[i]
        px0, py0 = max(int(bx0) - x0, 0), max(int(by0) - y0, 0)
        px1, py1 = min(int(np.ceil(bx1)) - x0 + 1, w), min(int(np.ceil(by1)) - y0 + 1, h)
        if px1 <= px0 or py1 <= py0:
            continue
        cov = np.zeros((py1 - py0, px1 - px0), np.uint8)
        local = ((pp - (x0 + px0, y0 + py0)) * _ONE).tolist()  # fixed-point canvas coordinates
        for _, kind, k, n, radii in by_part[i]:
            _draw(cov, kind, local[k:k + n], radii, ell_deg)
        a = cov.astype(np.float32) * np.float32(1.0 / 255.0)
        sl = np.s_[py0:py1, px0:px1]
        t_part = np.float32(temps_k[part.material] + part.offset_k)
        # "over" compositing of premultiplied temperature; un-premultiplied below
        temp[sl] += a * (t_part - temp[sl])
        alpha[sl] += a * (1.0 - alpha[sl])
        part_index[sl][a > 0.5] = i + 1
        part_alpha[part.name] = (sl, a)
    temp /= np.maximum(alpha, np.float32(1e-6))
    # limb darkening: blend towards ambient near the silhouette
    sigma = max(0.6, 0.02 * px_per_m)
    inner = cv2.GaussianBlur(alpha, (0, 0), sigma)
    rim = np.float32(LIMB_DARKENING) * (1.0 - np.clip(inner, 0, 1))
    temp -= rim * (temp - np.float32(ambient_k))
    spot_weights: dict[str, tuple[int, int, np.ndarray, np.ndarray]] = {}
    for k, spot in enumerate(sk.spots):
        if spot.on not in part_alpha:
            continue
        sig = spot.sigma_m * px_per_m
        if sig < 0.5:  # a spot under a pixel wide neither shows nor makes an ROI
            continue
        centre = to_px(np.asarray(spot.xy))
        rad = int(np.ceil(3 * sig)) + 1
        ccx, ccy = centre[0] - x0, centre[1] - y0
        ix0, iy0 = max(int(ccx) - rad, 0), max(int(ccy) - rad, 0)
        ix1, iy1 = min(int(ccx) + rad + 1, w), min(int(ccy) + rad + 1, h)
        if ix1 <= ix0 or iy1 <= iy0:
            continue
        yy, xx = np.mgrid[iy0:iy1, ix0:ix1].astype(np.float32)
        g = np.exp(-0.5 * ((xx - ccx) ** 2 + (yy - ccy) ** 2) / (sig * sig)).astype(np.float32)
        (psl, pa) = part_alpha[spot.on]
        on = np.zeros_like(g)  # the part's coverage inside the spot window
        oy0, ox0 = max(iy0, psl[0].start), max(ix0, psl[1].start)
        oy1, ox1 = min(iy1, psl[0].stop), min(ix1, psl[1].stop)
        if oy1 > oy0 and ox1 > ox0:
            py, px = psl[0].start, psl[1].start
            on[oy0 - iy0:oy1 - iy0, ox0 - ix0:ox1 - ix0] = pa[oy0 - py:oy1 - py, ox0 - px:ox1 - px]
        # the ROI: a box inside the 2-sigma circle (pulse >= 14 % of its peak), wholly on the
        # part's interior, one pixel clear of its edge so sub-pixel motion never brings
        # background into it
        interior = cv2.erode((on > 0.99).astype(np.uint8), np.ones((3, 3), np.uint8)) > 0
        roi = _inner_box(interior, ccx - ix0, ccy - iy0, 1.41 * sig)
        g *= on
        dk = spot_k.get(spot.name, 0.0)
        if dk:
            temp[iy0:iy1, ix0:ix1] += np.float32(dk) * g
        spot_weights[f"{spot.name}#{k}"] = (ix0, iy0, g, roi)
    if full_area is None:
        full_area = float(np.count_nonzero(alpha > 0.5))
    return BodyLayer(x0, y0, temp * alpha, alpha, part_index, names, spot_weights, full_area)


def _inner_box(ok: np.ndarray, cx: float, cy: float, half: float) -> np.ndarray:
    """The square of half-side ``half`` around (cx, cy), shrunk side by side until every pixel
    is ``ok``; returned as a mask the shape of ``ok`` (empty when nothing is left)."""
    h, w = ok.shape
    x0, x1 = max(int(np.ceil(cx - half)), 0), min(int(np.floor(cx + half)) + 1, w)
    y0, y1 = max(int(np.ceil(cy - half)), 0), min(int(np.floor(cy + half)) + 1, h)
    out = np.zeros_like(ok)
    while x1 > x0 and y1 > y0:
        box = ok[y0:y1, x0:x1]
        if box.all():
            out[y0:y1, x0:x1] = True
            break
        bad = {"top": (~box[0]).sum(), "bottom": (~box[-1]).sum(),
               "left": (~box[:, 0]).sum(), "right": (~box[:, -1]).sum()}
        side = max(bad, key=lambda k: bad[k])
        if side == "top":
            y0 += 1
        elif side == "bottom":
            y1 -= 1
        elif side == "left":
            x0 += 1
        else:
            x1 -= 1
    return out


def _full_area(shapes, pp: np.ndarray, ell_deg: float, box: tuple[int, int, int, int]) -> float:
    """Pixel area of the whole silhouette, drawn at most 96 px across (cheap, +-2 %)."""
    x0, y0, x1, y1 = box
    scale = min(1.0, 96.0 / max(x1 - x0, y1 - y0, 1))
    w, h = int(np.ceil((x1 - x0) * scale)) + 2, int(np.ceil((y1 - y0) * scale)) + 2
    small = ((pp - np.array([x0, y0])) * scale * _ONE).tolist()
    canvas = np.zeros((h, w), np.uint8)
    for _, kind, k, n, (r0, r1) in shapes:
        _draw(canvas, kind, small[k:k + n], (r0 * scale, r1 * scale), ell_deg)
    return float(np.count_nonzero(canvas > 127)) / (scale * scale)


def _draw(canvas: np.ndarray, kind: str, p: list, radii: tuple[float, float],
          ell_deg: float) -> None:
    """Draw one shape with coverage 255: points ``p`` in fixed-point (x 16) canvas
    coordinates, radii in pixels. Plain floats: these shapes are a handful of points."""
    if kind == "capsule":
        (ax, ay), (bx, by) = p
        r0, r1 = radii[0] * _ONE, radii[1] * _ONE
        vx, vy = bx - ax, by - ay
        norm = max(math.hypot(vx, vy), 1e-9)
        nx, ny = -vy / norm, vx / norm
        quad = np.array([[ax + nx * r0, ay + ny * r0], [bx + nx * r1, by + ny * r1],
                         [bx - nx * r1, by - ny * r1], [ax - nx * r0, ay - ny * r0]])
        cv2.fillConvexPoly(canvas, np.rint(quad).astype(np.int32), 255, cv2.LINE_AA, SHIFT)
        cv2.circle(canvas, (round(ax), round(ay)), round(r0), 255, -1, cv2.LINE_AA, SHIFT)
        cv2.circle(canvas, (round(bx), round(by)), round(r1), 255, -1, cv2.LINE_AA, SHIFT)
    elif kind == "ellipse":
        (cx, cy), = p
        axes = (round(radii[0] * _ONE), round(radii[1] * _ONE))
        cv2.ellipse(canvas, (round(cx), round(cy)), axes, ell_deg, 0, 360, 255, -1, cv2.LINE_AA,
                    SHIFT)
    else:
        cv2.fillPoly(canvas, [np.rint(np.asarray(p)).astype(np.int32)], 255, cv2.LINE_AA, SHIFT)


def animal_skeleton(length_m: float, *, phase: float = 0.0) -> Skeleton:
    """A quadruped (dog-like) side view facing +x, ``length_m`` nose to rump, at gait ``phase``."""
    L = length_m
    w = 2 * np.pi * phase
    leg = 0.45 * L
    back_y = leg + 0.12 * L
    rump, chest = np.array([-0.32 * L, back_y]), np.array([0.25 * L, back_y])
    parts = []
    for name, hip, off in (("leg_far", rump, 0.0), ("leg_far2", chest, np.pi / 2),
                           ("leg_near", rump, np.pi), ("leg_near2", chest, 1.5 * np.pi)):
        a = 22 * np.sin(w + off)
        pts = _chain(hip - np.array([0.0, 0.05 * L]), [0.24 * L, 0.24 * L], [a, a - 10])
        parts.append(Part(name, "fur", (_capsule(pts[0], pts[1], 0.05 * L, 0.035 * L),
                                        _capsule(pts[1], pts[2], 0.035 * L, 0.025 * L)),
                          offset_k=-0.6 if "far" in name and "near" not in name else 0.0))
    parts.append(Part("tail", "fur", (_capsule(rump, rump + np.array([-0.2 * L, 0.12 * L]),
                                               0.03 * L, 0.015 * L),), offset_k=-1.0))
    parts.append(Part("body", "fur", (_capsule(rump, chest, 0.13 * L, 0.15 * L),)))
    head = chest + np.array([0.18 * L, 0.16 * L])
    parts.append(Part("neck", "fur", (_capsule(chest, head, 0.09 * L, 0.07 * L),)))
    parts.append(Part("head", "fur", (Shape("ellipse", (tuple(head),), (0.09 * L, 0.075 * L)),
                                      _capsule(head, head + np.array([0.13 * L, -0.04 * L]),
                                               0.05 * L, 0.035 * L)), offset_k=0.8))
    spots = [
        Spot("canthus", tuple(head + np.array([0.03 * L, 0.03 * L])), 0.015 * L, "head"),
        Spot("nose", tuple(head + np.array([0.16 * L, -0.04 * L])), 0.02 * L, "head"),
    ]
    return Skeleton(parts, spots, "side")
