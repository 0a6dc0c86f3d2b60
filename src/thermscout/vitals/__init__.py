"""Vital signs from thermal video: ROI signals, wavelet filtering, heart and breathing rate."""

from thermscout.vitals.breathing import BREATH_BAND_PER_MIN, best_breathing_rate, breathing_rate
from thermscout.vitals.monitor import VitalsMonitor, VitalsReading
from thermscout.vitals.rate import HR_BAND_BPM, RateEstimate, estimate_rate, heart_rate

__all__ = [
    "BREATH_BAND_PER_MIN", "HR_BAND_BPM", "RateEstimate", "VitalsMonitor", "VitalsReading",
    "best_breathing_rate", "breathing_rate", "estimate_rate", "heart_rate",
]
