"""``generate``: build a :class:`~thermscout.synth.scene.Scene` from a named preset."""

from __future__ import annotations

import numpy as np

from thermscout.synth.errors import SynthError
from thermscout.synth.presets import PRESETS, Ctx
from thermscout.synth.scene import Scene
from thermscout.synth.sensor import OUTPUT_UNITS

MAX_FRAMES = 1_000_000
MIN_SIZE, MAX_SIZE = 32, 4096


def generate(
    scenario: str,
    *,
    seed: int = 0,
    frames: int | None = None,
    fps: float | None = None,
    size: tuple[int, int] | None = None,
    units: str = "centikelvin",
) -> Scene:
    """A synthetic scene with ground truth; nothing is rendered until it is iterated.

    ``frames``, ``fps`` and ``size`` ((W, H) pixels) override the preset's; ``units`` is
    ``centikelvin`` (16-bit K x 100), ``kelvin`` (float32), ``counts`` (14-bit raw with Planck
    constants) or ``agc`` (8-bit, smoothed automatic gain). The same arguments give the same
    bytes.
    """
    preset = PRESETS.get(scenario)
    if preset is None:
        raise SynthError(f"unknown scenario {scenario!r}; choose from {', '.join(PRESETS)}")
    if units not in OUTPUT_UNITS:
        raise SynthError(f"units must be one of {', '.join(OUTPUT_UNITS)}, got {units!r}")
    n = preset.n_frames if frames is None else frames
    if not isinstance(n, (int, np.integer)) or not 1 <= n <= MAX_FRAMES:
        raise SynthError(f"frames must be an integer in 1..{MAX_FRAMES}, got {frames!r}")
    rate = preset.fps if fps is None else fps
    if not isinstance(rate, (int, float)) or not np.isfinite(rate) or not 0.5 <= rate <= 1000:
        raise SynthError(f"fps must be in 0.5..1000, got {fps!r}")
    wh = preset.size if size is None else size
    try:
        w, h = (int(v) for v in wh)
    except (TypeError, ValueError) as err:
        raise SynthError(f"size must be (width, height), got {size!r}") from err
    if not (MIN_SIZE <= w <= MAX_SIZE and MIN_SIZE <= h <= MAX_SIZE):
        raise SynthError(f"size must be {MIN_SIZE}..{MAX_SIZE} pixels a side, got {w}x{h}")
    if not isinstance(seed, (int, np.integer)) or seed < 0:
        raise SynthError(f"seed must be a non-negative integer, got {seed!r}")
    ctx = Ctx(np.random.default_rng([int(seed), 1]), scenario, (w, h), float(rate), int(n))
    return Scene(preset.build(ctx), seed=int(seed), units=units)
