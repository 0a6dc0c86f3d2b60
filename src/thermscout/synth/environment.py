"""Static surroundings in kelvin: walls, floors, sky, rubble, and warm things that are not people.

Everything here is drawn once per scene onto world-sized layers (the view is a window into the
world that the camera moves over). Textures are multi-octave value noise: Gaussian noise on a
coarse grid upsampled with bicubic interpolation, which OpenCV does in one call per octave.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

# Surfaces in a building sit within ~1 K of the air; floors a little cooler than walls, ceilings
# warmer (stratification). A clear night sky looks 15-40 K colder than the air to a LWIR camera
# (sky radiance; e.g. Berdahl & Fromberg, Solar Energy 29:299, 1982).
SKY_DEPRESSION_K = 25.0
# Hard negatives: heating pipes 40-80 C, panel radiators 35-70 C, incandescent bulb glass
# 100-250 C, a warm engine block 60-100 C; animals' fur surface 25-35 C with warmer eyes/nose.
PIPE_K_RANGE = (313.15, 353.15)
RADIATOR_K_RANGE = (308.15, 343.15)
LAMP_K_RANGE = (373.15, 523.15)
ENGINE_K_RANGE = (333.15, 373.15)


@dataclass(frozen=True)
class Negative:
    """A warm non-human object fixed in the world: kind, world box (x, y, w, h), temperature."""

    kind: str
    box_xywh: tuple[int, int, int, int]
    temp_k: float


@dataclass
class Layer:
    """A world-sized occluding layer (rubble in front of a victim, a pillar) at a depth.

    ``temp_k`` matters only where ``alpha > 0``; the layer is composited premultiplied
    (``pm_k = temp_k * alpha``) so sub-pixel warps never blend in the undefined outside.
    """

    temp_k: np.ndarray
    alpha: np.ndarray
    depth_m: float

    def __post_init__(self) -> None:
        self.alpha = np.clip(self.alpha, 0.0, 1.0).astype(np.float32)
        self.pm_k = (self.temp_k * self.alpha).astype(np.float32)


def value_noise(rng: np.random.Generator, shape: tuple[int, int], scale_px: float,
                octaves: int = 3) -> np.ndarray:
    """Zero-mean, unit-ish std smooth noise with features of ``scale_px`` and finer octaves."""
    h, w = shape
    out = np.zeros(shape, np.float32)
    amp, total = 1.0, 0.0
    for k in range(octaves):
        s = max(scale_px / (2 ** k), 1.0)
        gh, gw = max(int(h / s) + 2, 2), max(int(w / s) + 2, 2)
        grid = rng.standard_normal((gh, gw)).astype(np.float32)
        out += amp * cv2.resize(grid, (w, h), interpolation=cv2.INTER_CUBIC)
        total += amp * amp
        amp *= 0.5
    return out / np.float32(np.sqrt(total))


def indoor(rng: np.random.Generator, shape: tuple[int, int], ambient_k: float, *,
           floor_y: int, wall_k: float = 0.3, floor_k: float = -0.6) -> np.ndarray:
    """A room: wall above ``floor_y`` (warmer towards the ceiling), floor below, textured."""
    h, w = shape
    temp = np.full(shape, ambient_k, np.float32)
    rows = np.arange(h, dtype=np.float32)[:, None]
    wall = ambient_k + wall_k + 0.6 * (1.0 - rows / max(floor_y, 1))  # stratification
    floor = ambient_k + floor_k + 0.4 * (rows - floor_y) / max(h - floor_y, 1)
    temp[:] = np.where(rows < floor_y, wall, floor)
    temp += 0.15 * value_noise(rng, shape, 40.0)
    temp += 0.05 * value_noise(rng, shape, 4.0, octaves=1)
    # a door frame and a window: cooler panels in the wall
    for _ in range(2):
        x0 = int(rng.uniform(0, w - 60))
        pw, ph = int(rng.uniform(30, 60)), int(rng.uniform(0.4, 0.8) * floor_y)
        temp[max(floor_y - ph, 0):floor_y, x0:x0 + pw] -= np.float32(rng.uniform(0.4, 1.5))
    temp[floor_y:floor_y + 2, :] += np.float32(0.4)  # skirting board
    return temp


def outdoor_night(rng: np.random.Generator, shape: tuple[int, int], ambient_k: float, *,
                  horizon_y: int) -> np.ndarray:
    """Night street: cold sky, building silhouettes with lit windows, ground holding day heat."""
    h, w = shape
    rows = np.arange(h, dtype=np.float32)[:, None]
    sky = ambient_k - SKY_DEPRESSION_K * (1.0 - 0.6 * rows / max(horizon_y, 1))
    ground = ambient_k + 1.5 - 1.0 * (rows - horizon_y) / max(h - horizon_y, 1)
    temp = np.where(rows < horizon_y, sky, ground).astype(np.float32)
    temp = np.broadcast_to(temp, shape).copy()
    x = 0
    while x < w:  # buildings
        bw = int(rng.uniform(40, 120))
        bh = int(rng.uniform(0.3, 0.8) * horizon_y)
        temp[horizon_y - bh:horizon_y, x:x + bw] = np.float32(ambient_k + rng.uniform(-1.0, 1.5))
        for _ in range(int(rng.integers(0, 4))):  # lit windows leak heat
            wx, wy = x + int(rng.uniform(0, max(bw - 8, 1))), horizon_y - int(rng.uniform(8, bh))
            temp[wy:wy + 5, wx:wx + 6] += np.float32(rng.uniform(2, 5))
        x += bw + int(rng.uniform(0, 30))
    temp += 0.2 * value_noise(rng, shape, 30.0)
    return temp


def rubble(rng: np.random.Generator, temp: np.ndarray, alpha: np.ndarray | None,
           region_xywh: tuple[int, int, int, int], ambient_k: float, *, pieces: int,
           size_px: tuple[float, float], spread_k: float = 1.5) -> None:
    """Scatter concrete/brick pieces (random convex polygons) in ``region`` of ``temp``.

    Pieces sit within ``spread_k`` of ambient (thermal mass lags the air; sunlit ones warmer).
    With ``alpha`` given the pieces are also written there, for a foreground occluder layer.
    """
    x, y, w, h = region_xywh
    grain = 0.35 * value_noise(rng, temp.shape, 6.0, octaves=2)
    H, W = temp.shape
    for _ in range(pieces):
        cx, cy = rng.uniform(x, x + w), rng.uniform(y, y + h)
        r = rng.uniform(*size_px)
        n = int(rng.integers(5, 9))
        ang = np.sort(rng.uniform(0, 2 * np.pi, n))
        rad = r * rng.uniform(0.6, 1.0, n)
        pts = np.stack([cx + rad * np.cos(ang), cy + 0.7 * rad * np.sin(ang)], 1)
        t_base = ambient_k + rng.uniform(-spread_k, spread_k)
        x0, y0 = max(int(pts[:, 0].min()) - 1, 0), max(int(pts[:, 1].min()) - 1, 0)
        x1, y1 = min(int(pts[:, 0].max()) + 2, W), min(int(pts[:, 1].max()) + 2, H)
        if x1 <= x0 or y1 <= y0:
            continue
        canvas = np.zeros((y1 - y0, x1 - x0), np.uint8)  # drawn locally: pieces are small
        local = (pts - np.array([x0, y0])) * 16
        cv2.fillConvexPoly(canvas, np.round(local).astype(np.int32), 255, cv2.LINE_AA, 4)
        sl = np.s_[y0:y1, x0:x1]
        a = canvas.astype(np.float32) / 255.0
        # lit from above: the top of a piece a little warmer than its underside
        shade = np.linspace(0.3, -0.3, a.shape[0], dtype=np.float32)[:, None]
        t_piece = np.float32(t_base) + shade + grain[sl]
        temp[sl] += a * (t_piece - temp[sl])
        if alpha is not None:
            alpha[sl] = np.maximum(alpha[sl], a)


def pipe(temp: np.ndarray, p0: tuple[float, float], p1: tuple[float, float], radius_px: float,
         temp_k: float, ambient_k: float) -> Negative:
    """A hot pipe: a thick line, hottest along its axis (cylinder seen side-on)."""
    canvas = np.zeros(temp.shape, np.uint8)
    cv2.line(canvas, _pt(p0), _pt(p1), 255, max(int(round(2 * radius_px)), 1), cv2.LINE_AA, 4)
    a = canvas.astype(np.float32) / 255.0
    core = cv2.GaussianBlur(a, (0, 0), max(radius_px * 0.6, 0.5))
    t = ambient_k + (temp_k - ambient_k) * (0.75 + 0.25 * core / max(float(core.max()), 1e-6))
    temp += a * (t - temp)
    return Negative("pipe", _box(a), temp_k)


def radiator(rng: np.random.Generator, temp: np.ndarray, box_xywh: tuple[int, int, int, int],
             temp_k: float, ambient_k: float) -> Negative:
    """A panel radiator: vertical fins, hotter at the top (water enters above)."""
    x, y, w, h = box_xywh
    cols = np.arange(w, dtype=np.float32)
    fins = 0.5 + 0.5 * np.cos(2 * np.pi * cols / max(w / 12.0, 2.0))
    rows = np.linspace(1.0, 0.75, h, dtype=np.float32)[:, None]
    panel = ambient_k + (temp_k - ambient_k) * rows * (0.85 + 0.15 * fins)[None, :]
    temp[y:y + h, x:x + w] = panel + 0.1 * value_noise(rng, (h, w), 8.0, octaves=1)
    return Negative("radiator", box_xywh, temp_k)


def lamp(temp: np.ndarray, centre: tuple[float, float], radius_px: float, temp_k: float,
         ambient_k: float) -> Negative:
    """An incandescent bulb: a small very hot disc with a warm halo of heated fitting."""
    h, w = temp.shape
    cx, cy = centre
    r = int(radius_px * 4) + 2
    x0, y0 = max(int(cx) - r, 0), max(int(cy) - r, 0)
    x1, y1 = min(int(cx) + r, w), min(int(cy) + r, h)
    yy, xx = np.mgrid[y0:y1, x0:x1].astype(np.float32)
    d = np.hypot(xx - cx, yy - cy)
    disc = np.clip(radius_px + 0.5 - d, 0, 1)
    halo = np.exp(-0.5 * (d / (2.5 * radius_px)) ** 2)
    sl = np.s_[y0:y1, x0:x1]
    temp[sl] += 0.08 * (temp_k - ambient_k) * halo
    temp[sl] += disc * (temp_k - temp[sl])
    r_box = int(np.ceil(radius_px + 0.5))
    side = 2 * r_box + 1
    return Negative("lamp", (int(cx) - r_box, int(cy) - r_box, side, side), temp_k)


def engine(rng: np.random.Generator, temp: np.ndarray, box_xywh: tuple[int, int, int, int],
           temp_k: float, ambient_k: float) -> Negative:
    """A parked vehicle's engine bay: a hot block with fins and cooler bodywork around."""
    x, y, w, h = box_xywh
    body = np.full((h, w), ambient_k + 2.0, np.float32)
    bx, by, bw, bh = w // 6, h // 5, (2 * w) // 3, (3 * h) // 5
    body[by:by + bh, bx:bx + bw] = temp_k
    tex = value_noise(rng, (h, w), 5.0, octaves=1)
    body += 0.3 * tex
    body[by:by + bh, bx:bx + bw] += 0.04 * (temp_k - ambient_k) * tex[by:by + bh, bx:bx + bw]
    body = cv2.GaussianBlur(body, (0, 0), 1.2)
    temp[y:y + h, x:x + w] = body
    return Negative("engine", box_xywh, temp_k)


def _pt(p: tuple[float, float]) -> tuple[int, int]:
    return int(round(p[0] * 16)), int(round(p[1] * 16))


def _box(a: np.ndarray) -> tuple[int, int, int, int]:
    ys, xs = np.nonzero(a > 0.5)
    return int(xs.min()), int(ys.min()), int(xs.max() - xs.min() + 1), int(ys.max() - ys.min() + 1)
