"""Small thermal test scenes for the ROS tests (kept tiny: the station runs the full pipeline)."""

from __future__ import annotations

from functools import lru_cache

from thermscout.types import Frame


@lru_cache(maxsize=8)
def _scene(n: int, size: tuple[int, int], fps: float, scenario: str, seed: int) -> tuple[Frame, ...]:
    from thermscout.synth import generate

    return tuple(generate(scenario, seed=seed, frames=n, fps=fps, size=size).frames())


def scene_frames(n: int, *, size: tuple[int, int] = (160, 128), fps: float = 30.0,
                 scenario: str = "surveillance-still", seed: int = 0) -> list[Frame]:
    """``n`` kelvin frames of a synthetic scene with people in view from the first frame."""
    return list(_scene(n, size, fps, scenario, seed))
