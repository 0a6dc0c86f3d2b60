"""Result types of a scan: per-frame results, victim views, alarms and the closing summary."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from thermscout.types import Detections, Frame


def _r(v: float | None, digits: int = 2) -> float | None:
    return None if v is None else round(float(v), digits)


@dataclass(frozen=True)
class Victim:
    """One confirmed victim as the scan sees it now (a snapshot, safe to keep)."""

    id: int
    verdict: str
    confidence: float
    bpm: float | None
    bpm_confidence: float
    breaths_per_min: float | None
    breath_confidence: float
    first_seen_s: float
    last_seen_s: float
    first_frame: int
    last_frame: int
    box_xywh: tuple[float, float, float, float]
    peak_skin_c: float | None
    visible: bool
    evidence: dict[str, Any] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        """The victims.json entry."""
        return {
            "id": self.id,
            "verdict": self.verdict,
            "bpm": _r(self.bpm, 1),
            "breaths_per_min": _r(self.breaths_per_min, 1),
            "confidence": _r(self.confidence, 3),
            "first_seen_s": _r(self.first_seen_s, 3),
            "last_seen_s": _r(self.last_seen_s, 3),
            "box": [round(float(v), 1) for v in self.box_xywh],
            "peak_skin_c": _r(self.peak_skin_c, 2),
            "bpm_confidence": _r(self.bpm_confidence, 3),
            "breath_confidence": _r(self.breath_confidence, 3),
            "first_frame": self.first_frame,
            "last_frame": self.last_frame,
            "visible": self.visible,
            "evidence": dict(self.evidence),
        }


@dataclass(frozen=True)
class Alarm:
    """One committed alarm row (see ``thermscout.store.ALARM_KEYS``)."""

    row: dict[str, Any]

    @property
    def id(self) -> int:
        return int(self.row["id"])

    @property
    def kind(self) -> str:
        return str(self.row["kind"])

    @property
    def victim_id(self) -> int:
        return int(self.row["victim_id"])

    def to_dict(self) -> dict[str, Any]:
        return dict(self.row)


@dataclass(frozen=True, eq=False)
class FrameResult:
    frame: Frame
    detections: Detections  # ids = victim ids, -1 while a track is tentative
    victims: list[Victim]  # confirmed victims in view (matched now or coasting)
    new_alarms: list[Alarm]
    events: list[dict[str, Any]]
    mode: str


@dataclass(frozen=True)
class Summary:
    session_id: int
    status: str
    frames: int
    skipped_frames: int
    duration_s: float
    victims: list[dict[str, Any]]
    alarms: int
    out_dir: Path
    report: Path | None
    victims_json: Path

    def table(self) -> str:
        """A plain-text table of the victims, for the end of a CLI run."""
        head = f"{'id':>3}  {'verdict':<15} {'bpm':>6} {'br/min':>6} {'conf':>5} {'seen (s)':>15} {'peak °C':>7}"
        lines = [head, "-" * len(head)]
        for v in self.victims:
            seen = f"{v['first_seen_s']:.1f}-{v['last_seen_s']:.1f}"
            bpm = "-" if v["bpm"] is None else f"{v['bpm']:.1f}"
            br = "-" if v["breaths_per_min"] is None else f"{v['breaths_per_min']:.1f}"
            peak = "-" if v["peak_skin_c"] is None else f"{v['peak_skin_c']:.1f}"
            lines.append(
                f"{v['id']:>3}  {v['verdict']:<15} {bpm:>6} {br:>6} {v['confidence']:>5.2f} {seen:>15} {peak:>7}"
            )
        if not self.victims:
            lines.append("(no victim confirmed)")
        lines.append(
            f"session {self.session_id} {self.status}: {self.frames} frames"
            f" ({self.skipped_frames} skipped), {self.duration_s:.1f} s, {self.alarms} alarms"
        )
        return "\n".join(lines)
