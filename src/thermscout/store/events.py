"""SQLite event store of a scan: sessions, victims, alarms, verdict changes, measurement series.

Durability: WAL journal with ``synchronous=FULL``; every alarm is its own committed transaction
before anyone is told about it, so a process killed at any moment (``kill -9``) leaves a database
that opens, passes ``PRAGMA integrity_check`` and holds every alarm already reported. Measurement
rows are buffered and committed in batches (they are series, losing the last second is fine).
One connection, guarded by a lock, so a console thread may read and acknowledge alarms while
the scan thread writes.
"""

from __future__ import annotations

import contextlib
import json
import logging
import sqlite3
import threading
import time
from collections.abc import Callable, Sequence
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

from thermscout.store.errors import StoreError

log = logging.getLogger("thermscout.store")

SCHEMA_VERSION = 1

_SCHEMA = """
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS sessions (
    id INTEGER PRIMARY KEY AUTOINCREMENT,
    started_at TEXT NOT NULL,
    ended_at TEXT,
    status TEXT NOT NULL DEFAULT 'running',
    source TEXT,
    fps REAL,
    mode TEXT,
    frames INTEGER NOT NULL DEFAULT 0,
    skipped_frames INTEGER NOT NULL DEFAULT 0,
    duration_s REAL NOT NULL DEFAULT 0,
    config TEXT
);
CREATE TABLE IF NOT EXISTS victims (
    session_id INTEGER NOT NULL REFERENCES sessions(id),
    victim_id INTEGER NOT NULL,
    first_seen_s REAL NOT NULL,
    last_seen_s REAL NOT NULL,
    first_frame INTEGER,
    last_frame INTEGER,
    verdict TEXT NOT NULL,
    confidence REAL,
    bpm REAL,
    bpm_confidence REAL,
    breaths_per_min REAL,
    breath_confidence REAL,
    peak_skin_c REAL,
    x REAL, y REAL, w REAL, h REAL,
    evidence TEXT,
    thumb_png BLOB,
    PRIMARY KEY (session_id, victim_id)
);
CREATE TABLE IF NOT EXISTS alarms (
    id INTEGER PRIMARY KEY AUTOINCREMENT,
    session_id INTEGER NOT NULL REFERENCES sessions(id),
    victim_id INTEGER NOT NULL,
    kind TEXT NOT NULL,
    t_s REAL NOT NULL,
    frame INTEGER NOT NULL,
    x REAL, y REAL, w REAL, h REAL,
    temp_max_c REAL,
    temp_mean_c REAL,
    peak_skin_c REAL,
    bpm REAL,
    breaths_per_min REAL,
    verdict TEXT,
    confidence REAL,
    clip TEXT,
    snapshot TEXT,
    raised_at TEXT NOT NULL,
    acked_at TEXT
);
CREATE TABLE IF NOT EXISTS verdicts (
    id INTEGER PRIMARY KEY AUTOINCREMENT,
    session_id INTEGER NOT NULL REFERENCES sessions(id),
    victim_id INTEGER NOT NULL,
    t_s REAL NOT NULL,
    frame INTEGER NOT NULL,
    verdict TEXT NOT NULL,
    previous TEXT,
    confidence REAL,
    evidence TEXT
);
CREATE TABLE IF NOT EXISTS measurements (
    session_id INTEGER NOT NULL REFERENCES sessions(id),
    victim_id INTEGER NOT NULL,
    t_s REAL NOT NULL,
    frame INTEGER NOT NULL,
    bpm REAL,
    bpm_confidence REAL,
    breaths_per_min REAL,
    breath_confidence REAL,
    peak_skin_c REAL,
    n_samples INTEGER,
    verdict TEXT
);
CREATE TABLE IF NOT EXISTS counts (
    session_id INTEGER NOT NULL REFERENCES sessions(id),
    t_s REAL NOT NULL,
    frames INTEGER NOT NULL,
    detections INTEGER NOT NULL,
    victims INTEGER NOT NULL
);
CREATE INDEX IF NOT EXISTS alarms_session ON alarms(session_id);
CREATE INDEX IF NOT EXISTS measurements_victim ON measurements(session_id, victim_id);
"""

ALARM_KEYS = (
    "id", "session_id", "victim_id", "kind", "t_s", "frame", "box", "temp_max_c", "temp_mean_c",
    "peak_skin_c", "bpm", "breaths_per_min", "verdict", "confidence", "clip", "snapshot",
    "raised_at", "acked_at",
)


def utc_now() -> str:
    return datetime.now(timezone.utc).isoformat(timespec="milliseconds")


def _box(row: sqlite3.Row) -> list[float] | None:
    if row["x"] is None:
        return None
    return [float(row["x"]), float(row["y"]), float(row["w"]), float(row["h"])]


def _alarm_dict(row: sqlite3.Row) -> dict[str, Any]:
    d = {k: row[k] for k in row.keys() if k not in ("x", "y", "w", "h")}
    d["box"] = _box(row)
    return {k: d.get(k) for k in ALARM_KEYS}


class EventStore:
    """The database ``path`` (created if missing). Use as a context manager or call close()."""

    def __init__(self, path: str | Path, *, flush_every_s: float = 1.0) -> None:
        self.path = Path(path)
        self.flush_every_s = flush_every_s
        self._lock = threading.RLock()
        self._pending_measurements: list[tuple[Any, ...]] = []
        self._pending_counts: list[tuple[Any, ...]] = []
        self._last_flush = time.monotonic()
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            # isolation_level=None: we issue BEGIN/COMMIT ourselves, one transaction per event.
            self._db = sqlite3.connect(
                str(self.path), isolation_level=None, check_same_thread=False, timeout=10.0
            )
            self._db.row_factory = sqlite3.Row
            mode = self._db.execute("PRAGMA journal_mode=WAL").fetchone()[0]
            if str(mode).lower() != "wal":
                raise StoreError(f"{self.path}: cannot use write-ahead logging (journal_mode={mode})")
            self._db.execute("PRAGMA synchronous=FULL")
            self._db.execute("PRAGMA foreign_keys=ON")
            with self._tx():
                for stmt in _SCHEMA.split(";"):
                    if stmt.strip():
                        self._db.execute(stmt)
                self._db.execute(
                    "INSERT OR IGNORE INTO meta(key, value) VALUES ('schema_version', ?)",
                    (str(SCHEMA_VERSION),),
                )
        except (sqlite3.Error, OSError, StoreError) as err:
            db = getattr(self, "_db", None)
            if db is not None:
                db.close()
                self._db = None  # type: ignore[assignment]
            if isinstance(err, StoreError) and err.__cause__ is not None:
                err = err.__cause__
            if isinstance(err, StoreError):
                raise
            if isinstance(err, sqlite3.DatabaseError):
                raise StoreError(f"{self.path}: not a usable event database ({err})") from err
            raise StoreError(f"{self.path}: cannot open the event database ({err})") from err

    # -- plumbing ------------------------------------------------------------------------------
    class _Tx:
        def __init__(self, store: EventStore) -> None:
            self.store = store

        def __enter__(self) -> sqlite3.Connection:
            self.store._lock.acquire()
            try:
                db = self.store._open_db()
                db.execute("BEGIN IMMEDIATE")
            except sqlite3.Error as err:
                self.store._lock.release()
                raise StoreError(f"{self.store.path}: {err}") from err
            except BaseException:
                self.store._lock.release()
                raise
            return db

        def __exit__(self, exc_type: Any, exc: Any, tb: Any) -> None:
            try:
                db = self.store._db
                try:
                    db.execute("COMMIT" if exc_type is None else "ROLLBACK")
                except sqlite3.Error as err:
                    if exc_type is None:
                        with contextlib.suppress(sqlite3.Error):
                            db.execute("ROLLBACK")
                        raise StoreError(f"{self.store.path}: cannot commit ({err})") from err
                    log.debug("rollback failed: %s", err)
                if isinstance(exc, sqlite3.Error):
                    raise StoreError(f"{self.store.path}: {exc}") from exc
            finally:
                self.store._lock.release()

    def _tx(self) -> EventStore._Tx:
        return EventStore._Tx(self)

    def _open_db(self) -> sqlite3.Connection:
        db = getattr(self, "_db", None)
        if db is None:
            raise StoreError(f"{self.path}: the event store is closed")
        return db

    def _query(self, sql: str, params: Sequence[Any] = ()) -> list[sqlite3.Row]:
        with self._lock:
            try:
                return list(self._open_db().execute(sql, params).fetchall())
            except sqlite3.Error as err:
                raise StoreError(f"{self.path}: {err}") from err

    def close(self) -> None:
        with self._lock:
            if getattr(self, "_db", None) is None:
                return
            try:
                self.flush()
            finally:
                self._db.close()
                self._db = None  # type: ignore[assignment]

    def __enter__(self) -> EventStore:
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    # -- sessions ------------------------------------------------------------------------------
    def start_session(
        self, *, source: str = "", fps: float | None = None, mode: str = "", config: dict[str, Any] | None = None
    ) -> int:
        with self._tx() as db:
            cur = db.execute(
                "INSERT INTO sessions(started_at, source, fps, mode, config) VALUES (?, ?, ?, ?, ?)",
                (utc_now(), source, fps, mode, json.dumps(config or {}, default=str)),
            )
            return int(cur.lastrowid)  # type: ignore[arg-type]

    def interrupt_stale_sessions(self) -> list[int]:
        """Mark every session still ``running`` as ``interrupted`` (call only while no scan writes
        here); ``ended_at`` is its last alarm's time, or left empty when it raised none. Their ids."""
        with self._tx() as db:
            ids = [int(r[0]) for r in db.execute("SELECT id FROM sessions WHERE status = 'running'")]
            for sid in ids:
                last = db.execute("SELECT MAX(raised_at) FROM alarms WHERE session_id = ?", (sid,)).fetchone()[0]
                db.execute("UPDATE sessions SET status = 'interrupted', ended_at = ? WHERE id = ?", (last, sid))
        return ids

    def update_session(self, session_id: int, **fields: Any) -> None:
        allowed = {"frames", "skipped_frames", "duration_s", "mode", "status", "ended_at"}
        bad = set(fields) - allowed
        if bad:
            raise StoreError(f"unknown session fields {sorted(bad)}")
        if not fields:
            return
        cols = ", ".join(f"{k} = ?" for k in fields)
        with self._tx() as db:
            db.execute(f"UPDATE sessions SET {cols} WHERE id = ?", (*fields.values(), session_id))

    def end_session(self, session_id: int, *, status: str = "complete", **fields: Any) -> None:
        self.flush()
        self.update_session(session_id, status=status, ended_at=utc_now(), **fields)

    def sessions(self) -> list[dict[str, Any]]:
        return [dict(r) for r in self._query("SELECT * FROM sessions ORDER BY id")]

    def session(self, session_id: int) -> dict[str, Any]:
        rows = self._query("SELECT * FROM sessions WHERE id = ?", (session_id,))
        if not rows:
            raise StoreError(f"no session {session_id} in {self.path}")
        return dict(rows[0])

    # -- alarms --------------------------------------------------------------------------------
    def add_alarm(
        self,
        session_id: int,
        *,
        victim_id: int,
        kind: str,
        t_s: float,
        frame: int,
        box: Sequence[float] | None,
        temp_max_c: float | None = None,
        temp_mean_c: float | None = None,
        peak_skin_c: float | None = None,
        bpm: float | None = None,
        breaths_per_min: float | None = None,
        verdict: str | None = None,
        confidence: float | None = None,
        clip: str | None = None,
        snapshot: str | None = None,
        media: Callable[[int], tuple[str | None, str | None]] | None = None,
    ) -> dict[str, Any]:
        """Insert one alarm in its own committed transaction; return its row as a dict.

        ``media(alarm_id) -> (clip, snapshot)`` names the alarm's files from its id, inside the
        same transaction."""
        x, y, w, h = (None,) * 4 if box is None else (float(v) for v in box)
        raised_at = utc_now()
        with self._tx() as db:
            cur = db.execute(
                "INSERT INTO alarms(session_id, victim_id, kind, t_s, frame, x, y, w, h, temp_max_c,"
                " temp_mean_c, peak_skin_c, bpm, breaths_per_min, verdict, confidence, clip, snapshot,"
                " raised_at) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                (session_id, victim_id, kind, t_s, frame, x, y, w, h, temp_max_c, temp_mean_c,
                 peak_skin_c, bpm, breaths_per_min, verdict, confidence, clip, snapshot, raised_at),
            )
            alarm_id = int(cur.lastrowid)  # type: ignore[arg-type]
            if media is not None:
                clip, snapshot = media(alarm_id)
                db.execute("UPDATE alarms SET clip = ?, snapshot = ? WHERE id = ?", (clip, snapshot, alarm_id))
            row = db.execute("SELECT * FROM alarms WHERE id = ?", (alarm_id,)).fetchone()
        return _alarm_dict(row)

    def alarms(self, session_id: int | None = None, *, unacked: bool = False) -> list[dict[str, Any]]:
        """Alarms, oldest first (all sessions unless ``session_id``)."""
        where, params = [], []
        if session_id is not None:
            where.append("session_id = ?")
            params.append(session_id)
        if unacked:
            where.append("acked_at IS NULL")
        sql = "SELECT * FROM alarms" + (" WHERE " + " AND ".join(where) if where else "") + " ORDER BY id"
        return [_alarm_dict(r) for r in self._query(sql, params)]

    def ack_alarm(self, alarm_id: int) -> bool:
        """Mark an alarm acknowledged; False if there is no such alarm or it already was."""
        with self._tx() as db:
            cur = db.execute(
                "UPDATE alarms SET acked_at = ? WHERE id = ? AND acked_at IS NULL", (utc_now(), int(alarm_id))
            )
            return cur.rowcount == 1

    # -- victims and verdicts ----------------------------------------------------------------------
    def upsert_victim(self, session_id: int, victim: dict[str, Any], *, thumb_png: bytes | None = None) -> None:
        """Insert or update a victim from its ``Victim.to_dict()``."""
        with self._tx() as db:
            self._write_victim(db, session_id, victim, thumb_png)

    def upsert_victims(
        self, session_id: int, victims: Sequence[tuple[dict[str, Any], bytes | None]]
    ) -> None:
        """:meth:`upsert_victim` for several ``(victim dict, thumb_png or None)`` in one transaction
        (one fsync for the periodic save, however many victims)."""
        if not victims:
            return
        with self._tx() as db:
            for victim, thumb_png in victims:
                self._write_victim(db, session_id, victim, thumb_png)

    @staticmethod
    def _write_victim(
        db: sqlite3.Connection, session_id: int, victim: dict[str, Any], thumb_png: bytes | None
    ) -> None:
        box = victim.get("box") or [None] * 4
        row = (
            session_id, victim["id"], victim["first_seen_s"], victim["last_seen_s"],
            victim.get("first_frame"), victim.get("last_frame"), victim["verdict"],
            victim.get("confidence"), victim.get("bpm"), victim.get("bpm_confidence"),
            victim.get("breaths_per_min"), victim.get("breath_confidence"), victim.get("peak_skin_c"),
            *box, json.dumps(victim.get("evidence") or {}, default=str),
        )
        db.execute(
            "INSERT INTO victims(session_id, victim_id, first_seen_s, last_seen_s, first_frame,"
            " last_frame, verdict, confidence, bpm, bpm_confidence, breaths_per_min,"
            " breath_confidence, peak_skin_c, x, y, w, h, evidence)"
            " VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"
            " ON CONFLICT(session_id, victim_id) DO UPDATE SET last_seen_s = excluded.last_seen_s,"
            " last_frame = excluded.last_frame, verdict = excluded.verdict,"
            " confidence = excluded.confidence, bpm = excluded.bpm,"
            " bpm_confidence = excluded.bpm_confidence, breaths_per_min = excluded.breaths_per_min,"
            " breath_confidence = excluded.breath_confidence, peak_skin_c = excluded.peak_skin_c,"
            " x = excluded.x, y = excluded.y, w = excluded.w, h = excluded.h,"
            " evidence = excluded.evidence",
            row,
        )
        if thumb_png is not None:
            db.execute(
                "UPDATE victims SET thumb_png = ? WHERE session_id = ? AND victim_id = ?",
                (thumb_png, session_id, victim["id"]),
            )

    def victims(self, session_id: int) -> list[dict[str, Any]]:
        out = []
        for r in self._query("SELECT * FROM victims WHERE session_id = ? ORDER BY victim_id", (session_id,)):
            d = {k: r[k] for k in r.keys() if k not in ("x", "y", "w", "h")}
            d["box"] = _box(r)
            d["evidence"] = json.loads(r["evidence"] or "{}")
            out.append(d)
        return out

    def add_verdict(
        self, session_id: int, *, victim_id: int, t_s: float, frame: int, verdict: str,
        previous: str | None, confidence: float | None, evidence: dict[str, Any],
    ) -> None:
        with self._tx() as db:
            db.execute(
                "INSERT INTO verdicts(session_id, victim_id, t_s, frame, verdict, previous, confidence,"
                " evidence) VALUES (?, ?, ?, ?, ?, ?, ?, ?)",
                (session_id, victim_id, t_s, frame, verdict, previous, confidence,
                 json.dumps(evidence, default=str)),
            )

    def verdicts(self, session_id: int) -> list[dict[str, Any]]:
        rows = self._query("SELECT * FROM verdicts WHERE session_id = ? ORDER BY id", (session_id,))
        return [{**dict(r), "evidence": json.loads(r["evidence"] or "{}")} for r in rows]

    # -- series (buffered) ---------------------------------------------------------------------
    def add_measurement(
        self, session_id: int, *, victim_id: int, t_s: float, frame: int, bpm: float | None,
        bpm_confidence: float | None, breaths_per_min: float | None, breath_confidence: float | None,
        peak_skin_c: float | None, n_samples: int | None, verdict: str | None,
    ) -> None:
        with self._lock:
            self._pending_measurements.append(
                (session_id, victim_id, t_s, frame, bpm, bpm_confidence, breaths_per_min,
                 breath_confidence, peak_skin_c, n_samples, verdict)
            )
        self._maybe_flush()

    def add_counts(self, session_id: int, *, t_s: float, frames: int, detections: int, victims: int) -> None:
        with self._lock:
            self._pending_counts.append((session_id, t_s, frames, detections, victims))
        self._maybe_flush()

    def _maybe_flush(self) -> None:
        if time.monotonic() - self._last_flush >= self.flush_every_s:
            self.flush()

    def flush(self) -> None:
        """Commit buffered series rows in one transaction."""
        with self._lock:
            self._last_flush = time.monotonic()
            if not (self._pending_measurements or self._pending_counts):
                return
            with self._tx() as db:
                db.executemany(
                    "INSERT INTO measurements(session_id, victim_id, t_s, frame, bpm, bpm_confidence,"
                    " breaths_per_min, breath_confidence, peak_skin_c, n_samples, verdict)"
                    " VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                    self._pending_measurements,
                )
                db.executemany(
                    "INSERT INTO counts(session_id, t_s, frames, detections, victims) VALUES (?, ?, ?, ?, ?)",
                    self._pending_counts,
                )
            self._pending_measurements.clear()
            self._pending_counts.clear()

    def measurements(self, session_id: int, victim_id: int | None = None) -> list[dict[str, Any]]:
        self.flush()
        if victim_id is None:
            rows = self._query("SELECT * FROM measurements WHERE session_id = ? ORDER BY t_s", (session_id,))
        else:
            rows = self._query(
                "SELECT * FROM measurements WHERE session_id = ? AND victim_id = ? ORDER BY t_s",
                (session_id, victim_id),
            )
        return [dict(r) for r in rows]

    def counts(self, session_id: int) -> list[dict[str, Any]]:
        self.flush()
        rows = self._query("SELECT * FROM counts WHERE session_id = ? ORDER BY t_s", (session_id,))
        return [dict(r) for r in rows]

    def thumbnail(self, session_id: int, victim_id: int) -> bytes | None:
        rows = self._query(
            "SELECT thumb_png FROM victims WHERE session_id = ? AND victim_id = ?", (session_id, victim_id)
        )
        return None if not rows or rows[0][0] is None else bytes(rows[0][0])

    def integrity_check(self) -> str:
        return str(self._query("PRAGMA integrity_check")[0][0])
