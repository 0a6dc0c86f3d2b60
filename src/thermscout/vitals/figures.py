"""Paper 000 figures 7-9 from ``VitalsMonitor.debug()``: ROI signal, CWT scalogram, spectrum."""

from __future__ import annotations

from pathlib import Path

import numpy as np


def write_figures(debug: dict, out_dir: str | Path) -> list[Path]:
    """fig7_signal.png, fig8_scalogram.png, fig9_spectrum.png in ``out_dir``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    t = np.asarray(debug.get("t_s", []))
    raw = np.asarray(debug.get("raw", []))
    filt = np.asarray(debug.get("filtered", []))
    paths = []
    if len(t) and len(raw) == len(t):
        t = t - t[0]
        fig, ax = plt.subplots(2, 1, figsize=(8, 5), sharex=True)
        ax[0].plot(t, (raw - raw.mean()) * 1000.0, lw=0.8)
        ax[0].set_ylabel("ROI mean - mean (mK or mlevel)")
        ax[0].set_title("Fig. 7 (a) ROI signal")
        if len(filt) == len(t):
            ax[1].plot(t, filt * 1000.0, lw=0.8, color="C3")
        ax[1].set_title("Fig. 7 (b) after CWT scale selection and inverse CWT")
        ax[1].set_xlabel("time (s)")
        fig.tight_layout()
        paths.append(out / "fig7_signal.png")
        fig.savefig(paths[-1], dpi=100)
        plt.close(fig)
    sc = np.asarray(debug.get("scalogram", []))
    if sc.ndim == 2 and sc.size and len(t) == sc.shape[1]:
        f = np.asarray(debug["scalogram_freqs_hz"]) * 60.0
        fig, ax = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
        for a, key, title in ((ax[0], "scalogram", "Fig. 8 (a) |CWT|, Mexican hat"),
                              (ax[1], "scalogram_selected", "Fig. 8 (b) scales of 40-180 bpm kept")):
            a.pcolormesh(t, f, np.asarray(debug[key]), shading="auto")
            a.set_ylabel("rate (1/min)")
            a.set_yscale("log")
            a.set_title(title)
        ax[1].set_xlabel("time (s)")
        fig.tight_layout()
        paths.append(out / "fig8_scalogram.png")
        fig.savefig(paths[-1], dpi=100)
        plt.close(fig)
    spec = np.asarray(debug.get("spectrum", []))
    if spec.size:
        f = np.asarray(debug["spectrum_freqs_hz"]) * 60.0
        keep = f <= 240
        fig, ax = plt.subplots(figsize=(8, 4))
        ax.plot(f[keep], spec[keep], lw=0.8)
        bpm = float(debug.get("bpm", np.nan))
        if np.isfinite(bpm):
            ax.axvline(bpm, color="C3", ls="--", label=f"{bpm:.1f} bpm")
            ax.legend()
        ax.set_xlabel("rate (1/min)")
        ax.set_ylabel("power")
        ax.set_title("Fig. 9 spectrum of the filtered signal")
        fig.tight_layout()
        paths.append(out / "fig9_spectrum.png")
        fig.savefig(paths[-1], dpi=100)
        plt.close(fig)
    return paths
