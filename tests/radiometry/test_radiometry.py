"""Radiometry against known values."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import quad

from thermscout.errors import ConfigError, UnitsError
from thermscout.radiometry import (
    EMISSIVITY,
    SIGMA,
    agc_span_from_reference,
    agc_to_kelvin,
    apparent_temperature_k,
    c_to_k,
    centikelvin_to_kelvin,
    counts_to_kelvin,
    exitance,
    kelvin_to_centikelvin,
    kelvin_to_counts,
    object_temperature_k,
    planck_radiance,
    to_display8,
    to_kelvin,
    wien_peak_m,
)
from thermscout.types import Frame, PlanckCalib, Units


def test_wien_peak_of_body_temperature() -> None:
    # paper 000 §II: 9.37 µm at 36.6 °C (the paper rounds Wien's constant)
    assert wien_peak_m(c_to_k(36.6)) * 1e6 == pytest.approx(9.37, abs=0.02)


def test_planck_peaks_where_wien_says() -> None:
    lam = np.linspace(5e-6, 15e-6, 20001)
    rad = planck_radiance(lam, 310.0)
    assert lam[np.argmax(rad)] == pytest.approx(wien_peak_m(310.0), rel=1e-3)


@pytest.mark.parametrize("temp_k", [250.0, 310.0, 600.0])
def test_integrated_planck_is_stefan_boltzmann(temp_k: float) -> None:
    # π ∫ B_λ dλ = σ T⁴ (within 0.1 %)
    total, _ = quad(lambda lam: planck_radiance(lam, temp_k), 1e-7, 1e-3, limit=400, points=[1e-5, 3e-5])
    assert np.pi * total == pytest.approx(SIGMA * temp_k**4, rel=1e-3)


def test_exitance_scales_with_emissivity() -> None:
    assert exitance(300.0, 0.5) == pytest.approx(0.5 * SIGMA * 300.0**4)


@pytest.mark.parametrize("emissivity,tau", [(0.98, 1.0), (0.9, 0.8), (0.6, 0.95)])
def test_equation_1_and_2_are_inverses(emissivity: float, tau: float) -> None:
    obj = np.array([280.0, 305.0, 309.8, 350.0])
    kw = dict(emissivity=emissivity, transmittance=tau, reflected_k=295.0, atmosphere_k=290.0)
    app = apparent_temperature_k(obj, **kw)
    np.testing.assert_allclose(object_temperature_k(app, **kw), obj, rtol=1e-9)


def test_equation_1_pulls_a_grey_body_toward_its_surroundings() -> None:
    app = apparent_temperature_k(310.0, emissivity=EMISSIVITY, reflected_k=290.0)
    assert 309.0 < app < 310.0
    assert apparent_temperature_k(310.0, emissivity=1.0) == pytest.approx(310.0)


def test_bad_emissivity() -> None:
    with pytest.raises(ConfigError, match="emissivity"):
        object_temperature_k(300.0, emissivity=0.0)


def test_counts_round_trip_with_planck_constants() -> None:
    calib = PlanckCalib()
    temp = np.array([260.0, 300.0, 310.0, 373.15])
    counts = kelvin_to_counts(temp, calib)
    assert np.all(np.diff(counts.astype(int)) > 0)
    np.testing.assert_allclose(counts_to_kelvin(counts, calib), temp, atol=0.02)


def test_centikelvin_round_trip() -> None:
    temp = np.array([273.15, 310.15, 400.0])
    np.testing.assert_allclose(centikelvin_to_kelvin(kelvin_to_centikelvin(temp)), temp, atol=0.005)
    assert kelvin_to_centikelvin(np.array([300.004]))[0] == 30000


def test_agc_span_and_reference() -> None:
    np.testing.assert_allclose(agc_to_kelvin(np.array([0, 255]), 290.0, 300.0), [290.0, 300.0])
    agc = np.full((8, 8), 51, np.uint8)
    lo, hi = agc_span_from_reference(agc, 293.15, span_k=10.0)
    assert agc_to_kelvin(np.array([51]), lo, hi)[0] == pytest.approx(293.15, abs=1e-4)
    with pytest.raises(UnitsError, match="t_max_k > t_min_k"):
        agc_to_kelvin(agc, 300.0, 290.0)


def test_to_kelvin_is_explicit() -> None:
    agc = Frame(np.zeros((4, 4), np.uint8), 0.0, Units.AGC)
    with pytest.raises(UnitsError, match="span_k"):
        to_kelvin(agc)
    assert to_kelvin(agc, span_k=(290.0, 300.0)).units is Units.KELVIN
    counts = Frame(np.full((4, 4), 18715, np.uint16), 0.0, Units.COUNTS)
    with pytest.raises(UnitsError, match="Planck constants"):
        to_kelvin(counts)


def test_display8_spans_the_requested_range() -> None:
    temp = np.linspace(290.0, 310.0, 256, dtype=np.float32).reshape(16, 16)
    img = to_display8(Frame(temp, 0.0, Units.KELVIN), span_k=(290.0, 310.0))
    assert img.dtype == np.uint8 and img.min() == 0 and img.max() == 255
    assert np.all(np.diff(img.reshape(-1).astype(int)) >= 0)
