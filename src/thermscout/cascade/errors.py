"""Errors of the cascade trainer and detectors."""

from thermscout.errors import ConfigError, SourceError, ThermscoutError


class CascadeError(ThermscoutError, ValueError):
    """Training data or a cascade model is unusable (no positives, mixed sizes, bad XML)."""


__all__ = ["CascadeError", "ConfigError", "SourceError"]
