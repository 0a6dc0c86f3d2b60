"""Temperatures, units and the radiometric chain; false-colour palettes live in ``palette``."""

from thermscout.radiometry.convert import (
    ZERO_C_K,
    agc_span_from_reference,
    agc_to_kelvin,
    c_to_k,
    centikelvin_to_kelvin,
    counts_to_kelvin,
    k_to_c,
    kelvin_to_centikelvin,
    kelvin_to_counts,
    robust_span_k,
    to_display8,
    to_kelvin,
)
from thermscout.radiometry.planck import (
    EMISSIVITY,
    SIGMA,
    apparent_temperature_k,
    exitance,
    object_temperature_k,
    planck_radiance,
    wien_peak_m,
)

__all__ = [
    "EMISSIVITY",
    "SIGMA",
    "ZERO_C_K",
    "agc_span_from_reference",
    "agc_to_kelvin",
    "apparent_temperature_k",
    "c_to_k",
    "centikelvin_to_kelvin",
    "counts_to_kelvin",
    "exitance",
    "k_to_c",
    "kelvin_to_centikelvin",
    "kelvin_to_counts",
    "object_temperature_k",
    "planck_radiance",
    "robust_span_k",
    "to_display8",
    "to_kelvin",
    "wien_peak_m",
]
