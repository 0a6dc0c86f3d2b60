"""Blackbody physics and the radiometric chain of paper 000 §II–III.

Eq. (1): W_tot = ε τ W_obj + (1 − ε) τ W_refl + (1 − τ) W_atm, the radiation reaching the camera.
Eq. (2): solved for the object term. ``W`` here is the Stefan–Boltzmann exitance σT⁴, so
equations (1)–(2) map temperatures to an apparent (blackbody-equivalent) temperature and back.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

H = 6.626_070_15e-34  # Planck constant, J s
C = 2.997_924_58e8  # speed of light, m/s
KB = 1.380_649e-23  # Boltzmann constant, J/K
SIGMA = 5.670_374_419e-8  # Stefan–Boltzmann constant, W m^-2 K^-4
WIEN_B = 2.897_771_955e-3  # Wien displacement constant, m K

EMISSIVITY = 0.98  # human skin in the LWIR band (paper 000 §III)


def planck_radiance(wavelength_m: ArrayLike, temp_k: ArrayLike) -> np.ndarray:
    """Spectral radiance B_λ(T) in W sr⁻¹ m⁻³ (Planck's law)."""
    lam = np.asarray(wavelength_m, dtype=np.float64)
    t = np.asarray(temp_k, dtype=np.float64)
    return 2.0 * H * C**2 / lam**5 / np.expm1(H * C / (lam * KB * t))


def wien_peak_m(temp_k: ArrayLike) -> np.ndarray:
    """Wavelength of peak spectral radiance, metres (9.37 µm at 36.6 °C)."""
    return WIEN_B / np.asarray(temp_k, dtype=np.float64)


def exitance(temp_k: ArrayLike, emissivity: float = 1.0) -> np.ndarray:
    """Total radiant exitance εσT⁴ in W/m² (Stefan–Boltzmann)."""
    return emissivity * SIGMA * np.asarray(temp_k, dtype=np.float64) ** 4


def apparent_temperature_k(
    object_k: ArrayLike,
    *,
    emissivity: float = EMISSIVITY,
    transmittance: float = 1.0,
    reflected_k: float = 293.15,
    atmosphere_k: float = 293.15,
) -> np.ndarray:
    """Eq. (1): the blackbody temperature the camera sees for an object at ``object_k``."""
    _check_fraction(emissivity, "emissivity")
    _check_fraction(transmittance, "transmittance")
    w = emissivity * transmittance * exitance(object_k) + _surroundings_w(
        emissivity, transmittance, reflected_k, atmosphere_k
    )
    return np.asarray((w / SIGMA) ** 0.25)


def object_temperature_k(
    apparent_k: ArrayLike,
    *,
    emissivity: float = EMISSIVITY,
    transmittance: float = 1.0,
    reflected_k: float = 293.15,
    atmosphere_k: float = 293.15,
) -> np.ndarray:
    """Eq. (2): the object temperature behind an apparent (camera) temperature."""
    _check_fraction(emissivity, "emissivity", allow_zero=False)
    _check_fraction(transmittance, "transmittance", allow_zero=False)
    w_obj = (
        exitance(apparent_k) - _surroundings_w(emissivity, transmittance, reflected_k, atmosphere_k)
    ) / (emissivity * transmittance)
    return np.asarray(np.maximum(w_obj, 0.0) / SIGMA) ** 0.25


def _surroundings_w(
    emissivity: float, transmittance: float, reflected_k: float, atmosphere_k: float
) -> np.ndarray:
    """The reflected and atmospheric terms of eq. (1): (1 − ε) τ W_refl + (1 − τ) W_atm."""
    return (1.0 - emissivity) * transmittance * exitance(reflected_k) + (
        1.0 - transmittance
    ) * exitance(atmosphere_k)


def _check_fraction(value: float, name: str, *, allow_zero: bool = True) -> None:
    from thermscout.errors import ConfigError

    low_ok = value >= 0.0 if allow_zero else value > 0.0
    if not (low_ok and value <= 1.0):
        raise ConfigError(f"{name} must be in {'[0' if allow_zero else '(0'}, 1], got {value}")
