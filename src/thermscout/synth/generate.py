"""``generate``: build a :class:`~thermscout.synth.scene.Scene` from a named preset."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np

from thermscout.synth.errors import SynthError
from thermscout.synth.presets import PRESETS, Ctx
from thermscout.synth.scene import Scene, SceneSpec
from thermscout.synth.sensor import OUTPUT_UNITS
from thermscout.synth.vitals import Vitals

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
    overrides: dict[str, Any] | None = None,
) -> Scene:
    """A synthetic scene with ground truth; nothing is rendered until it is iterated.

    ``frames``, ``fps`` and ``size`` ((W, H) pixels) override the preset's; ``units`` is
    ``centikelvin`` (16-bit K x 100), ``kelvin`` (float32), ``counts`` (14-bit raw with Planck
    constants) or ``agc`` (8-bit, smoothed automatic gain). The same arguments give the same
    bytes.

    ``overrides`` fixes physical parameters for evaluation sets. Of the subject (person 1):
    ``heart_rate_bpm``, ``breath_rate_bpm``, ``pulse_amplitude_k``, ``alive`` (False: no
    pulse, no breath, skin a few kelvin above the air and cooling). Of the camera: ``netd_k``,
    ``ffc_times_s`` (a sequence; empty for none). Of the layout, where the preset supports it
    (``Preset.layout_overrides``): ``ambient_k``, ``distance_m``, ``pose``.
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
    if not isinstance(rate, (int, float)) or not np.isfinite(rate) or not 1e-4 <= rate <= 1000:
        raise SynthError(f"fps must be in 0.0001..1000, got {fps!r}")
    wh = preset.size if size is None else size
    try:
        w, h = (int(v) for v in wh)
    except (TypeError, ValueError) as err:
        raise SynthError(f"size must be (width, height), got {size!r}") from err
    if not (MIN_SIZE <= w <= MAX_SIZE and MIN_SIZE <= h <= MAX_SIZE):
        raise SynthError(f"size must be {MIN_SIZE}..{MAX_SIZE} pixels a side, got {w}x{h}")
    if not isinstance(seed, (int, np.integer)) or seed < 0:
        raise SynthError(f"seed must be a non-negative integer, got {seed!r}")
    ov = dict(overrides or {})
    allowed = set(preset.layout_overrides) | SUBJECT_KEYS | SENSOR_KEYS
    unknown = sorted(set(ov) - allowed)
    if unknown:
        raise SynthError(f"{scenario} takes no override {', '.join(unknown)}; it takes "
                         f"{', '.join(sorted(allowed))}")
    _check_overrides(ov)
    ctx = Ctx(np.random.default_rng([int(seed), 1]), scenario, (w, h), float(rate), int(n), ov)
    try:
        spec = preset.build(ctx)
    except ValueError as err:
        raise SynthError(str(err)) from err
    _apply_overrides(spec, ov, np.random.default_rng([int(seed), 3]))
    return Scene(spec, seed=int(seed), units=units)


SUBJECT_KEYS = {"heart_rate_bpm", "breath_rate_bpm", "pulse_amplitude_k", "alive"}
SENSOR_KEYS = {"netd_k", "ffc_times_s"}
_RANGES = {
    "heart_rate_bpm": (20.0, 250.0),
    "breath_rate_bpm": (2.0, 80.0),
    "pulse_amplitude_k": (0.0, 1.0),
    "netd_k": (0.0, 1.0),
    "ambient_k": (233.15, 333.15),
    "distance_m": (0.3, 200.0),
}


def _check_overrides(ov: dict[str, Any]) -> None:
    for key, (lo, hi) in _RANGES.items():
        if key in ov:
            v = ov[key]
            if not isinstance(v, (int, float)) or isinstance(v, bool) or not lo <= v <= hi:
                raise SynthError(f"override {key} must be a number in {lo:g}..{hi:g}, got {v!r}")
    if "alive" in ov and not isinstance(ov["alive"], bool):
        raise SynthError(f"override alive must be True or False, got {ov['alive']!r}")
    if "ffc_times_s" in ov:
        try:
            ov["ffc_times_s"] = tuple(float(t) for t in ov["ffc_times_s"])
        except (TypeError, ValueError) as err:
            raise SynthError(f"override ffc_times_s must be a sequence of seconds: {err}") from err


def _apply_overrides(spec: SceneSpec, ov: dict[str, Any], rng: np.random.Generator) -> None:
    sensor = {k: ov[k] for k in SENSOR_KEYS if k in ov}
    if sensor:
        spec.sensor = replace(spec.sensor, **sensor)
    subject = next((b for b in spec.bodies if b.kind == "person" and b.id == 1), None)
    if subject is None or not SUBJECT_KEYS & set(ov):
        return
    v = subject.vitals
    fields = {k: float(ov[k]) for k in ("heart_rate_bpm", "breath_rate_bpm", "pulse_amplitude_k")
              if k in ov}
    if ov.get("alive") is False:
        if fields:
            raise SynthError(f"the subject is dead (alive=False); it takes no {', '.join(fields)}")
        dk = float(rng.uniform(4.0, 6.0))
        amb = spec.ambient_k
        subject.vitals = Vitals(heart_rate_bpm=None, breath_rate_bpm=None, pulse_amplitude_k=0.0)
        subject.skin_k = amb + dk
        subject.clothing_k = amb + 0.5 * dk
        subject.hair_k = amb + 0.45 * dk
        subject.cooling = True
        return
    if v.heart_rate_bpm is None and fields:
        raise SynthError("the subject of this scene is dead; add alive=True to give it vitals")
    subject.vitals = replace(v, **fields)
    if fields.get("pulse_amplitude_k") is not None and spec.bodies[0] is subject:
        spec.pulse_amplitude_k = fields["pulse_amplitude_k"]
