"""Errors of the event store and clip recorder."""

from thermscout.errors import ThermscoutError


class StoreError(ThermscoutError, OSError):
    """The event database or a clip cannot be opened or written."""
