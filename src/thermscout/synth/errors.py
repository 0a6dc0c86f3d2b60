"""Errors of the scene generator."""

from thermscout.errors import ConfigError


class SynthError(ConfigError):
    """A scenario, option or parameter of the scene generator is unknown or out of range."""
