"""``report.html``: one self-contained page per scan session, built from the event store.

Every picture (thumbnails, alarm snapshots, plots) is inlined as a base64 data URI, so the page
can be mailed or opened offline. Clips are linked (they sit beside the database).
"""

from __future__ import annotations

import base64
import html
import os
from pathlib import Path
from typing import Any

from thermscout.store import EventStore
from thermscout.report.plots import counts_plot, rates_plot

_CSS = """
body{font-family:system-ui,sans-serif;margin:1.5em;color:#222;max-width:1250px}
h1{font-size:1.4em}h2{font-size:1.15em;margin-top:1.6em;border-bottom:1px solid #ccc}
table{border-collapse:collapse;font-size:.88em}td,th{border:1px solid #ccc;padding:3px 7px;text-align:left;vertical-align:top}
th{background:#f2f2f2}.alive{background:#d5f5e3}.no-vital-signs{background:#fadbd8}.undetermined{background:#fcf3cf}
.kv td:first-child{font-weight:600}img.thumb{height:90px;image-rendering:pixelated}img.snap{height:64px}.small{color:#666;font-size:.85em}
"""


def _img(png: bytes | None, *, cls: str = "", alt: str = "") -> str:
    if not png:
        return "<span class='small'>none</span>"
    data = base64.b64encode(png).decode("ascii")
    mime = "image/jpeg" if png[:2] == b"\xff\xd8" else "image/png"
    return f"<img class='{cls}' alt='{html.escape(alt)}' src='data:{mime};base64,{data}'>"


def _fmt(v: Any, digits: int = 1, unit: str = "") -> str:
    if v is None:
        return "—"
    if isinstance(v, float):
        return f"{v:.{digits}f}{unit}"
    return html.escape(f"{v}{unit}")


def _box_txt(box: list[float] | None) -> str:
    return "—" if box is None else "[" + ", ".join(f"{b:.0f}" for b in box) + "]"


def build_report(store: EventStore, session_id: int, out_dir: str | Path, *, min_confidence: float = 0.5) -> str:
    """The HTML text of the report of ``session_id``."""
    out_dir = Path(out_dir)
    s = store.session(session_id)
    victims = store.victims(session_id)
    alarms = store.alarms(session_id)
    counts = store.counts(session_id)
    by_verdict: dict[str, int] = {}
    for v in victims:
        by_verdict[v["verdict"]] = by_verdict.get(v["verdict"], 0) + 1
    e = html.escape
    parts = [
        "<!doctype html><html><head><meta charset='utf-8'>",
        f"<title>thermscout scan report — session {session_id}</title><style>{_CSS}</style></head><body>",
        f"<h1>thermscout scan report — session {session_id}</h1>",
        "<h2>Summary</h2><table class='kv'>",
    ]
    summary = [
        ("source", s["source"]),
        ("started (UTC)", s["started_at"]),
        ("ended (UTC)", s["ended_at"] or "not ended (scan still running or interrupted)"),
        ("status", s["status"]),
        ("frames processed", s["frames"]),
        ("frames skipped (unreadable)", s["skipped_frames"]),
        ("recording time", f"{s['duration_s']:.1f} s at {s['fps']:.1f} fps" if s["fps"] else f"{s['duration_s']:.1f} s"),
        ("detection mode", s["mode"]),
        ("victims", ", ".join(f"{n} {k}" for k, n in sorted(by_verdict.items())) or "none"),
        ("alarms", f"{len(alarms)} ({sum(1 for a in alarms if a['acked_at'])} acknowledged)"),
    ]
    parts += [f"<tr><td>{e(k)}</td><td>{_fmt(v)}</td></tr>" for k, v in summary]
    parts.append("</table>")

    parts.append("<h2>Victims</h2>")
    if not victims:
        parts.append("<p>No victim was confirmed (no track met the k-of-n alarm rule).</p>")
    else:
        parts.append(
            "<table><tr><th>id</th><th>thumbnail</th><th>first seen (s)</th><th>last seen (s)</th>"
            "<th>verdict</th><th>confidence</th><th>heart rate (bpm)</th><th>breathing (/min)</th>"
            "<th>peak skin (°C)</th><th>box [x, y, w, h]</th><th>evidence</th></tr>"
        )
        for v in victims:
            box_txt = _box_txt(v["box"])
            ev = v["evidence"] or {}
            thumb = _img(store.thumbnail(session_id, v["victim_id"]), cls="thumb", alt=f"victim {v['victim_id']}")
            parts.append(
                f"<tr class='{e(v['verdict'])}'><td>{v['victim_id']}</td>"
                f"<td>{thumb}</td>"
                f"<td>{_fmt(v['first_seen_s'])}</td><td>{_fmt(v['last_seen_s'])}</td>"
                f"<td>{e(v['verdict'])}</td><td>{_fmt(v['confidence'], 2)}</td><td>{_fmt(v['bpm'])}</td>"
                f"<td>{_fmt(v['breaths_per_min'])}</td><td>{_fmt(v['peak_skin_c'])}</td><td>{box_txt}</td>"
                f"<td class='small'>{e(str(ev.get('reason', '')))}<br>good signal {_fmt(ev.get('good_signal_s'))} s"
                f" of {_fmt(ev.get('observed_s'))} s seen</td></tr>"
            )
        parts.append("</table>")

        parts.append("<h2>Heart-rate trends</h2>")
        for v in victims:
            ms = store.measurements(session_id, v["victim_id"])
            png = rates_plot(ms, min_confidence=min_confidence, title=f"victim {v['victim_id']} ({v['verdict']})")
            parts.append(_img(png, alt=f"rates of victim {v['victim_id']}"))

    parts.append("<h2>Detections over time</h2>")
    parts.append(_img(counts_plot(counts), alt="detections over time") if counts else "<p>No frames.</p>")

    parts.append("<h2>Alarms</h2>")
    if not alarms:
        parts.append("<p>No alarm was raised.</p>")
    else:
        parts.append(
            "<table><tr><th>id</th><th>kind</th><th>victim</th><th>t (s)</th><th>frame</th><th>box</th>"
            "<th>max / mean (°C)</th><th>heart rate</th><th>breathing</th><th>verdict</th>"
            "<th>raised (UTC)</th><th>acknowledged</th><th>snapshot</th><th>clip</th></tr>"
        )
        for a in alarms:
            box_txt = _box_txt(a["box"])
            snap = None
            if a["snapshot"] and (out_dir / a["snapshot"]).is_file():
                snap = (out_dir / a["snapshot"]).read_bytes()
            snap_html = _img(snap, cls="snap", alt=f"alarm {a['id']}")
            clip = a["clip"]
            if clip and (out_dir / clip).is_file():
                clip_txt = f"<a href='{e(clip)}'>{e(os.path.basename(clip))}</a>"
            else:
                clip_txt = "<span class='small'>not written</span>"
            parts.append(
                f"<tr><td>{a['id']}</td><td>{e(a['kind'])}</td><td>{a['victim_id']}</td><td>{_fmt(a['t_s'], 2)}</td>"
                f"<td>{a['frame']}</td><td>{box_txt}</td><td>{_fmt(a['temp_max_c'])} / {_fmt(a['temp_mean_c'])}</td>"
                f"<td>{_fmt(a['bpm'])}</td><td>{_fmt(a['breaths_per_min'])}</td><td>{_fmt(a['verdict'])}</td>"
                f"<td class='small'>{e(a['raised_at'])}</td><td class='small'>{_fmt(a['acked_at'])}</td>"
                f"<td>{snap_html}</td><td>{clip_txt}</td></tr>"
            )
        parts.append("</table>")
    parts.append(
        "<p class='small'>Verdicts: <b>alive</b> — pulse or breathing measured with confidence; "
        "<b>no-vital-signs</b> — a person-shaped warm body watched with good signal long enough "
        "without either; <b>undetermined</b> — not enough signal yet.</p></body></html>"
    )
    return "".join(parts)


def write_report(store: EventStore, session_id: int, out_dir: str | Path, **kw: Any) -> Path:
    """Write ``out_dir/report.html`` atomically (temporary file + rename)."""
    out_dir = Path(out_dir)
    text = build_report(store, session_id, out_dir, **kw)
    path = out_dir / "report.html"
    tmp = path.with_suffix(".html.tmp")
    tmp.write_text(text, encoding="utf-8")
    os.replace(tmp, path)
    return path
