"""Project exceptions. Each also subclasses the builtin it refines, so callers may catch either."""


class ThermscoutError(Exception):
    """Base of every error thermscout raises on purpose."""


class SourceError(ThermscoutError, OSError):
    """A frame source cannot be opened or read (missing, empty, corrupt, unsupported)."""


class FrameError(ThermscoutError, ValueError):
    """A frame has the wrong dtype, shape, units or values (NaN, mixed sizes)."""


class UnitsError(ThermscoutError, ValueError):
    """A conversion between units was asked for without what it needs."""


class ConfigError(ThermscoutError, ValueError):
    """An option or parameter is out of range or inconsistent."""
