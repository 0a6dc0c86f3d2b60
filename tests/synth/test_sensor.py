"""The sensor model: NETD, flat-field corrections, output units."""

from __future__ import annotations

import numpy as np
import pytest

from thermscout.radiometry import agc_to_kelvin, counts_to_kelvin
from thermscout.synth import SYNTH_CALIB, SensorModel, generate
from thermscout.synth.sensor import COUNTS_MAX, Sensor
from thermscout.types import Units


def _temporal_std(stack: np.ndarray) -> np.ndarray:
    """Per-pixel std over time after removing a straight line (the slow drift)."""
    t = np.arange(len(stack), dtype=np.float64)
    a = np.vstack([t, np.ones_like(t)]).T
    flat = stack.reshape(len(stack), -1).astype(np.float64)
    coef, *_ = np.linalg.lstsq(a, flat, rcond=None)
    resid = flat - a @ coef
    return resid.std(axis=0, ddof=2).reshape(stack.shape[1:])


@pytest.mark.parametrize("netd_k", [0.04, 0.05, 0.08])
def test_noise_of_a_flat_scene_equals_netd(netd_k):
    sensor = Sensor(SensorModel(netd_k=netd_k), (64, 80), 30.0, "kelvin",
                    np.random.default_rng(1))
    scene = np.full((64, 80), 300.0, np.float32)
    stack = np.stack([sensor.expose(scene)[1] for _ in range(300)])
    measured = float(np.sqrt(np.mean(_temporal_std(stack) ** 2)))
    assert measured == pytest.approx(netd_k, rel=0.03)
    # the fixed pattern is not temporal noise but is there: frames differ from the scene
    assert np.abs(stack.mean(axis=0) - 300.0).std() > 0.01


def test_noise_of_a_flat_region_of_a_scene_equals_the_netd_set():
    """End to end: centikelvin frames of a still scene, on wall pixels that do not change in
    the noiseless scene, vary over time by the NETD (quantisation adds 3 mK in quadrature)."""
    netd = 0.06
    scene = generate("vitals-closeup", seed=4, frames=150, size=(160, 128),
                     overrides={"netd_k": netd, "ffc_times_s": ()})
    clean = np.stack(list(scene.scene_k()))
    noisy = np.stack([f.data for f in scene.frames()])
    flat = (clean.max(axis=0) - clean.min(axis=0)) < 0.003
    flat[:, :4] = flat[:, -4:] = False  # vignetting is static; edges are fine, but keep clear
    assert flat.sum() > 2000
    measured = float(np.sqrt(np.mean(_temporal_std(noisy)[flat] ** 2)))
    expected = np.hypot(netd, 0.01 / np.sqrt(12))
    assert measured == pytest.approx(expected, rel=0.04)


def test_ffc_freezes_the_image_then_steps():
    scene = generate("vitals-closeup", seed=0, frames=80, fps=10.0, size=(96, 80),
                     overrides={"ffc_times_s": (6.0,)})
    arrays = [a.astype(np.float64) / 100.0 for a in scene.arrays()]
    truth = scene.truth
    assert truth["ffc_frames"] == [60]
    frozen = [fr["index"] for fr in truth["frames"] if fr["ffc"]]
    assert frozen == [60, 61, 62, 63]  # 0.4 s at 10 fps
    for i in frozen:
        assert np.array_equal(arrays[i], arrays[59])
        assert truth["frames"][i]["people"][0]["box_xywh"] == \
            truth["frames"][59]["people"][0]["box_xywh"]
    assert not np.array_equal(arrays[64], arrays[59])
    # the offset that drifted in since the start (4 mK/s) is removed by the FFC: a step
    start = np.mean([a.mean() for a in arrays[0:5]])
    before = np.mean([a.mean() for a in arrays[55:60]]) - start
    after = np.mean([a.mean() for a in arrays[64:69]]) - start
    assert before == pytest.approx(0.004 * 5.7, abs=0.006)
    assert abs(after) < 0.006


def test_counts_invert_through_the_planck_constants():
    scene = generate("victim-rubble", seed=0, frames=3, units="counts")
    kel = generate("victim-rubble", seed=0, frames=3, units="kelvin")
    for fc, fk in zip(scene.frames(), kel.frames()):
        assert fc.units is Units.COUNTS and fc.calib == SYNTH_CALIB
        assert fc.data.max() <= COUNTS_MAX
        back = counts_to_kelvin(fc.data, fc.calib)
        # a count is ~12 mK at 300 K; rounding keeps the error within half of it
        assert np.abs(back - fk.data).max() < 0.02
    assert scene.truth["calib"]["r1"] == SYNTH_CALIB.r1


def test_agc_spans_the_scene_and_records_its_range():
    scene = generate("patrol-moving", seed=0, frames=40, fps=10.0, units="agc")
    kel = generate("patrol-moving", seed=0, frames=40, fps=10.0, units="kelvin")
    for fa, fk, fr in zip(scene.frames(), kel.frames(), scene.truth["frames"]):
        assert fa.units is Units.AGC
        lo, hi = fr["agc_range_k"]
        assert fa.data.min() == 0 and fa.data.max() == 255
        inside = (fk.data > lo) & (fk.data < hi)
        back = agc_to_kelvin(fa.data, lo, hi)
        assert np.abs(back - fk.data)[inside].max() <= (hi - lo) / 255 * 0.51 + 1e-4
    # the gain is smoothed: the span changes slowly while the robot drives
    spans = np.array([fr["agc_range_k"][1] - fr["agc_range_k"][0] for fr in scene.truth["frames"]])
    assert np.abs(np.diff(spans)).max() < 0.2 * spans.mean()


def test_centikelvin_frames_are_quantised_kelvin():
    scene = generate("warm-room", seed=0, frames=2)
    raw = list(scene.arrays())
    frames = list(scene.frames())
    assert raw[0].dtype == np.uint16
    assert frames[0].units is Units.KELVIN and frames[0].data.dtype == np.float32
    np.testing.assert_allclose(frames[0].data * 100.0, raw[0].astype(np.float64), atol=1e-3)
