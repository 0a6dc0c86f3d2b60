"""Small PNG plots for the report (matplotlib, off-screen)."""

from __future__ import annotations

import io
from collections.abc import Sequence
from typing import Any

from thermscout.errors import ConfigError


def _pyplot() -> Any:
    try:
        import matplotlib

        matplotlib.use("Agg", force=False)
        import matplotlib.pyplot as plt
    except ImportError as err:  # the "plot" extra
        raise ConfigError("the report's plots need matplotlib: pip install 'thermscout[plot]'") from err
    return plt


def _png(fig: Any) -> bytes:
    buf = io.BytesIO()
    # fixed margins (set by each plot) instead of bbox_inches="tight", which draws the figure
    # twice: a report with many victims is written in about two thirds of the time
    fig.savefig(buf, format="png", dpi=90)
    _pyplot().close(fig)
    return buf.getvalue()


def rates_plot(measurements: Sequence[dict[str, Any]], *, min_confidence: float, title: str) -> bytes:
    """Heart rate (and breathing) over time of one victim; confident estimates are filled."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(4.6, 2.2))
    fig.subplots_adjust(left=0.14, right=0.98, bottom=0.2, top=0.88)
    t = [m["t_s"] for m in measurements if m["bpm"] is not None]
    bpm = [m["bpm"] for m in measurements if m["bpm"] is not None]
    good = [(m["bpm_confidence"] or 0) >= min_confidence for m in measurements if m["bpm"] is not None]
    if t:
        ax.plot(t, bpm, "-", color="#c0392b", lw=1, alpha=0.5)
        ax.plot([x for x, g in zip(t, good) if g], [y for y, g in zip(bpm, good) if g], "o", ms=3,
                color="#c0392b", label="heart rate (confident)")
        ax.plot([x for x, g in zip(t, good) if not g], [y for y, g in zip(bpm, good) if not g], "o",
                ms=3, mfc="none", color="#c0392b", label="heart rate (low confidence)")
    tb = [m["t_s"] for m in measurements if m["breaths_per_min"] is not None]
    br = [m["breaths_per_min"] for m in measurements if m["breaths_per_min"] is not None]
    if tb:
        ax.plot(tb, br, "s-", ms=2, lw=1, color="#2471a3", label="breaths/min")
    if not t and not tb:
        ax.text(0.5, 0.5, "no rate estimated", ha="center", va="center", transform=ax.transAxes)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("per minute")
    ax.set_title(title, fontsize=9)
    ax.grid(alpha=0.3)
    if t or tb:
        ax.legend(fontsize=6, loc="best")
    return _png(fig)


def counts_plot(counts: Sequence[dict[str, Any]]) -> bytes:
    """Detections and tracked victims per frame, averaged over each counting interval."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(7.5, 2.2))
    fig.subplots_adjust(left=0.075, right=0.99, bottom=0.2, top=0.96)
    t = [c["t_s"] for c in counts]
    det = [c["detections"] / max(1, c["frames"]) for c in counts]
    vic = [c["victims"] / max(1, c["frames"]) for c in counts]
    ax.step(t, det, where="post", label="detections / frame", color="#d35400")
    ax.step(t, vic, where="post", label="confirmed victims in view / frame", color="#1e8449")
    ax.set_ylim(0, max([1.0, *det, *vic]) * 1.15)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("count")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    return _png(fig)
