"""Small thermal test scenes for the ROS tests (kept tiny: the station runs the full pipeline)."""

from __future__ import annotations

import numpy as np

from thermscout.types import Frame, Units


def warm_body_frames(n: int, *, size: tuple[int, int] = (160, 128), fps: float = 30.0,
                     seed: int = 0, start: int = 0) -> list[Frame]:
    """A person-sized 33 °C body with a 1.2 Hz skin pulse lying on 20 °C rubble, 0.05 K noise."""
    w, h = size
    rng = np.random.default_rng(seed)
    out = []
    for i in range(start, start + n):
        temp_k = np.float32(293.15) + rng.normal(0.0, 0.05, (h, w)).astype(np.float32)
        pulse = 0.08 * np.sin(2 * np.pi * 1.2 * i / fps)
        temp_k[h // 4: h // 4 + h // 2, w // 3: w // 3 + w // 6] = 306.15 + pulse
        out.append(Frame(temp_k, i / fps, Units.KELVIN, i))
    return out
