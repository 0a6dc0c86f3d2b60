"""Alarm policy of paper 001 §2: a person seen in at least k of the last n frames."""

from __future__ import annotations

from collections import deque

from thermscout.errors import ConfigError

# Paper 001 §2: "an alarm is triggered if a human is detected in at least three different
# close-in-time frames"; n = 5 frames is our reading of "close in time" (1 s at its 5 fps).
K_HITS = 3
N_FRAMES = 5


class KOfN:
    """``update(hit)`` is True while at least ``k`` of the last ``n`` updates were hits."""

    def __init__(self, k: int = K_HITS, n: int = N_FRAMES) -> None:
        if not (isinstance(k, int) and isinstance(n, int)) or not 1 <= k <= n:
            raise ConfigError(f"need integers 1 <= k <= n, got k={k!r}, n={n!r}")
        self.k, self.n = k, n
        self._window: deque[bool] = deque(maxlen=n)
        self._hits = 0

    def update(self, hit: bool) -> bool:
        if len(self._window) == self.n:
            self._hits -= self._window[0]
        self._window.append(bool(hit))
        self._hits += bool(hit)
        return self._hits >= self.k

    @property
    def hits(self) -> int:
        """Hits among the last ``n`` updates."""
        return self._hits

    def reset(self) -> None:
        self._window.clear()
        self._hits = 0
