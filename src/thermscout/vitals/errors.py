"""Errors of the vitals stage."""

from thermscout.errors import ConfigError


class VitalsConfigError(ConfigError):
    """A vitals option is out of range (band, frame rate, window)."""
