"""Small pulse scenes built directly in NumPy, for tests and benchmarks (fast, fully known).

A warm rectangle of skin on a cooler background carries a Gaussian pulse spot (an artery) and a
cooler nostril-like spot that breathes; the whole body moves by a fraction of a pixel with the
breath; white pixel noise and row noise make up the NETD; an FFC freezes a few frames. The
truth dict follows the ``thermscout-synth-truth/1`` keys the evaluator reads.
"""

from __future__ import annotations

import numpy as np

from thermscout.types import Frame, Units


def toy_scene(
    *, bpm: float | None = 72.0, breaths_per_min: float = 15.0, seconds: float = 20.0,
    fps: float = 30.0, size: int = 64, pulse_k: float = 0.06, netd_k: float = 0.045,
    motion_px: float = 0.2, spot_sigma_px: float = 2.0, ffc_at_s: float | None = 8.0,
    rng: np.random.Generator | int | None = 0,
) -> tuple[np.ndarray, dict]:
    """(frames (T, H, W) float32 kelvin, truth dict). ``bpm=None``: the same body, no pulse."""
    gen = np.random.default_rng(rng)
    n = int(round(seconds * fps))
    t = np.arange(n) / fps
    yy, xx = np.mgrid[0:size, 0:size].astype(np.float32)
    bx, by, bw, bh = size // 4, size // 6, size // 2, (2 * size) // 3
    cx, cy = bx + bw / 2.0, by + bh / 3.0  # the artery, upper body
    nx, ny = bx + bw / 2.0, by + bh / 8.0  # the nostril
    breath = np.sin(2 * np.pi * breaths_per_min / 60.0 * t)
    pulse = np.zeros(n) if bpm is None else np.sin(2 * np.pi * bpm / 60.0 * t + 0.3)
    frames = np.empty((n, size, size), np.float32)
    ffc = set()
    if ffc_at_s is not None:
        i0 = int(round(ffc_at_s * fps))
        ffc = set(range(i0, min(i0 + int(0.4 * fps), n)))
    for i in range(n):
        if i in ffc:
            frames[i] = frames[i - 1]
            continue
        dy = motion_px * breath[i]
        # soft-edged body so sub-pixel motion changes edge coverage smoothly
        inside = (1 / (1 + np.exp(-(xx - bx) * 2))) * (1 / (1 + np.exp((xx - bx - bw) * 2)))
        inside *= (1 / (1 + np.exp(-(yy - by - dy) * 2))) * (1 / (1 + np.exp((yy - by - bh - dy) * 2)))
        img = 295.0 + (307.0 - 295.0) * inside
        r2 = (xx - cx) ** 2 + (yy - cy - dy) ** 2
        img += 0.5 * pulse_k * pulse[i] * np.exp(-0.5 * r2 / spot_sigma_px**2)
        r2n = (xx - nx) ** 2 + (yy - ny - dy) ** 2
        img += 0.3 * breath[i] * np.exp(-0.5 * r2n / 1.5**2)
        img += gen.standard_normal((size, size)) * netd_k * 0.97
        img += gen.standard_normal((size, 1)) * netd_k * 0.25
        frames[i] = img
    box = [bx - 2, by - 2, bw + 4, bh + 4]
    mask_h, mask_w = box[3], box[2]
    m = np.zeros((mask_h, mask_w), bool)
    m[2:-2, 2:-2] = True
    flat = m.reshape(-1)
    runs, cur, k = [], False, 0
    for v in flat:
        if v != cur:
            runs.append(k)
            cur, k = v, 0
        k += 1
    runs.append(k)
    art = [int(cx - 3 * spot_sigma_px / 2 - 1), int(cy - 3 * spot_sigma_px / 2 - 1),
           int(3 * spot_sigma_px + 2), int(3 * spot_sigma_px + 2)]
    alive = bpm is not None
    truth = {
        "format": "thermscout-synth-truth/1", "fps": fps, "n_frames": n, "size": [size, size],
        "people": {"1": {"id": 1, "alive": alive,
                         "heart_rate_bpm": [float(bpm)] * n if alive else None,
                         "breath_rate_bpm": [float(breaths_per_min)] * n if alive else None}},
        "ffc_frames": sorted(ffc)[:1],
        "frames": [{"index": i, "t_s": float(t[i]), "ffc": i in ffc, "negatives": [],
                    "people": [{"id": 1, "box_xywh": box, "alive": alive,
                                "mask": {"size": [mask_h, mask_w], "rle": runs},
                                "arteries": {"carotid": art}}]} for i in range(n)],
    }
    return frames, truth


def toy_frames(frames: np.ndarray, fps: float) -> list[Frame]:
    """The arrays as kelvin Frames at ``fps``."""
    return [Frame(frames[i], i / fps, Units.KELVIN, i) for i in range(len(frames))]
