"""Errors of the operator console."""

from thermscout.errors import ConfigError, ThermscoutError


class ConsoleError(ThermscoutError, OSError):
    """The console server cannot start (address in use, bad host) or was used wrongly."""


class ConsoleConfigError(ConfigError):
    """A console option is invalid (port out of range, empty token)."""
