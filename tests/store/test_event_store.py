"""Event store on a real SQLite file: sessions, alarms, acks, victims, series, durability."""

import json
import signal
import sqlite3
import subprocess
import sys
import threading
import time

import pytest

from thermscout.store import ALARM_KEYS, EventStore, StoreError


def alarm(store, sid, victim=1, **kw):
    args = dict(victim_id=victim, kind="person", t_s=1.5, frame=45, box=[10, 20, 30, 40],
                temp_max_c=35.2, temp_mean_c=31.0)
    args.update(kw)
    return store.add_alarm(sid, **args)


def test_alarm_roundtrip_and_ack(tmp_path):
    with EventStore(tmp_path / "events.sqlite") as st:
        sid = st.start_session(source="demo", fps=30.0, mode="auto")
        a = alarm(st, sid, media=lambda i: (f"clips/alarm_{i:04d}.avi", f"clips/alarm_{i:04d}.jpg"))
        assert tuple(a) == ALARM_KEYS
        assert a["box"] == [10.0, 20.0, 30.0, 40.0] and a["acked_at"] is None
        assert a["clip"] == f"clips/alarm_{a['id']:04d}.avi"
        assert st.ack_alarm(a["id"]) is True
        assert st.ack_alarm(a["id"]) is False  # already acknowledged
        assert st.ack_alarm(9999) is False
        got = st.alarms(sid)
        assert len(got) == 1 and got[0]["acked_at"] is not None
        assert st.alarms(sid, unacked=True) == []
    # the table the issue names, with its acked_at column, readable with plain sqlite3
    db = sqlite3.connect(tmp_path / "events.sqlite")
    cols = [r[1] for r in db.execute("PRAGMA table_info(alarms)")]
    assert "acked_at" in cols and "victim_id" in cols
    assert db.execute("PRAGMA journal_mode").fetchone()[0] == "wal"
    db.close()


def test_second_session_on_same_file_keeps_the_first(tmp_path):
    path = tmp_path / "events.sqlite"
    with EventStore(path) as st:
        s1 = st.start_session(source="a")
        alarm(st, s1)
        st.end_session(s1, frames=10)
    with EventStore(path) as st:
        s2 = st.start_session(source="b")
        alarm(st, s2, victim=1)
        alarm(st, s2, victim=2)
        assert s2 == s1 + 1
        assert [len(st.alarms(s)) for s in (s1, s2)] == [1, 2]
        assert [s["status"] for s in st.sessions()] == ["complete", "running"]
        assert st.integrity_check() == "ok"


def test_victims_verdicts_and_series(tmp_path):
    with EventStore(tmp_path / "e.sqlite", flush_every_s=3600) as st:
        sid = st.start_session()
        v = {"id": 3, "verdict": "undetermined", "bpm": None, "breaths_per_min": None, "confidence": 0.0,
             "first_seen_s": 1.0, "last_seen_s": 2.0, "box": [1, 2, 3, 4], "peak_skin_c": 34.0,
             "evidence": {"reason": "x"}}
        st.upsert_victim(sid, v, thumb_png=b"\x89PNG fake")
        st.upsert_victim(sid, {**v, "verdict": "alive", "bpm": 71.5, "last_seen_s": 9.0})
        got = st.victims(sid)
        assert len(got) == 1
        assert got[0]["verdict"] == "alive" and got[0]["bpm"] == 71.5 and got[0]["first_seen_s"] == 1.0
        assert got[0]["evidence"] == {"reason": "x"}
        assert st.thumbnail(sid, 3) == b"\x89PNG fake"  # kept when not given again
        st.add_verdict(sid, victim_id=3, t_s=9.0, frame=270, verdict="alive", previous="undetermined",
                       confidence=0.9, evidence={"reason": "pulse"})
        assert st.verdicts(sid)[0]["evidence"]["reason"] == "pulse"
        for i in range(5):
            st.add_measurement(sid, victim_id=3, t_s=float(i), frame=i * 30, bpm=70.0 + i, bpm_confidence=0.8,
                               breaths_per_min=None, breath_confidence=0.0, peak_skin_c=34.0, n_samples=100,
                               verdict="alive")
        # buffered: not yet in the file ...
        raw = sqlite3.connect(tmp_path / "e.sqlite")
        assert raw.execute("SELECT COUNT(*) FROM measurements").fetchone()[0] == 0
        st.flush()
        assert raw.execute("SELECT COUNT(*) FROM measurements").fetchone()[0] == 5
        raw.close()
        assert [m["bpm"] for m in st.measurements(sid, 3)] == [70.0, 71.0, 72.0, 73.0, 74.0]


def test_ack_from_another_thread_while_writing(tmp_path):
    with EventStore(tmp_path / "e.sqlite") as st:
        sid = st.start_session()
        ids = [alarm(st, sid, victim=i)["id"] for i in range(20)]
        acked = []

        def acker():
            for i in ids:
                acked.append(st.ack_alarm(i))

        th = threading.Thread(target=acker)
        th.start()
        for i in range(20, 60):
            alarm(st, sid, victim=i)
        th.join()
        assert acked == [True] * 20
        assert len(st.alarms(sid)) == 60 and len(st.alarms(sid, unacked=True)) == 40


def test_not_a_database(tmp_path):
    bad = tmp_path / "events.sqlite"
    bad.write_bytes(b"this is not sqlite" * 100)
    with pytest.raises(StoreError, match="not a usable event database"):
        EventStore(bad)


def test_a_closed_store_says_so(tmp_path):
    st = EventStore(tmp_path / "e.sqlite")
    sid = st.start_session()
    st.close()
    st.close()  # idempotent
    with pytest.raises(StoreError, match="closed"):
        st.alarms(sid)
    with pytest.raises(StoreError, match="closed"):
        st.ack_alarm(1)


def test_a_failed_statement_is_a_store_error_and_rolls_back(tmp_path):
    with EventStore(tmp_path / "e.sqlite") as st:
        with pytest.raises(StoreError, match="FOREIGN KEY"):
            alarm(st, 999)  # no session 999
        sid = st.start_session()
        assert alarm(st, sid)["id"] == 1 and len(st.alarms()) == 1


def test_unknown_session_fields(tmp_path):
    with EventStore(tmp_path / "e.sqlite") as st:
        sid = st.start_session()
        with pytest.raises(StoreError, match="unknown session fields"):
            st.update_session(sid, colour="red")
        with pytest.raises(StoreError, match="no session"):
            st.session(sid + 5)


WRITER = """
import sys, time
from thermscout.store import EventStore
st = EventStore(sys.argv[1])
sid = st.start_session(source="kill test")
i = 0
while True:
    a = st.add_alarm(sid, victim_id=i, kind="person", t_s=i / 30, frame=i, box=[i, i, 10, 10])
    st.add_measurement(sid, victim_id=i, t_s=i / 30, frame=i, bpm=70.0, bpm_confidence=0.9,
                       breaths_per_min=None, breath_confidence=0.0, peak_skin_c=34.0, n_samples=1,
                       verdict="alive")
    print("ALARM", a["id"], flush=True)
    i += 1
"""


def test_kill_9_loses_no_reported_alarm(tmp_path):
    db = tmp_path / "events.sqlite"
    reported = []
    with subprocess.Popen([sys.executable, "-c", WRITER, str(db)], stdout=subprocess.PIPE, text=True) as proc:
        deadline = time.monotonic() + 30
        while len(reported) < 200 and time.monotonic() < deadline:
            line = proc.stdout.readline()
            if line.startswith("ALARM"):
                reported.append(int(line.split()[1]))
        proc.send_signal(signal.SIGKILL)
        # whatever reached the pipe before the kill was reported too
        rest = proc.stdout.read()
        reported += [int(x.split()[1]) for x in rest.splitlines() if x.startswith("ALARM")]
    assert len(reported) >= 200
    raw = sqlite3.connect(db)
    assert raw.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
    stored = {r[0] for r in raw.execute("SELECT id FROM alarms")}
    raw.close()
    assert set(reported) <= stored
    json.dumps(reported)  # ids are plain ints


def test_upsert_victims_writes_all_in_one_transaction(tmp_path):
    def victim(i, **kw):
        return {"id": i, "verdict": "undetermined", "bpm": None, "breaths_per_min": None, "confidence": 0.0,
                "first_seen_s": 1.0, "last_seen_s": 2.0, "box": [1, 2, 3, 4], "peak_skin_c": 34.0,
                "evidence": {"reason": "x"}, **kw}

    with EventStore(tmp_path / "a.sqlite") as a, EventStore(tmp_path / "b.sqlite") as b:
        sa, sb = a.start_session(), b.start_session()
        rows = [(victim(1), b"png1"), (victim(2, verdict="alive", bpm=80.0), None)]
        for v, thumb in rows:
            a.upsert_victim(sa, v, thumb_png=thumb)
        statements = []
        b._db.set_trace_callback(statements.append)
        b.upsert_victims(sb, rows)
        b._db.set_trace_callback(None)
        assert sum(s.strip().upper() == "COMMIT" for s in statements) == 1
        strip = lambda vs: [{k: x for k, x in v.items() if k != "session_id"} for v in vs]  # noqa: E731
        assert strip(b.victims(sb)) == strip(a.victims(sa))
        assert b.thumbnail(sb, 1) == b"png1" and b.thumbnail(sb, 2) is None
        b.upsert_victims(sb, [(victim(1, last_seen_s=9.0), None)])  # no thumbnail given: the old one stays
        assert b.thumbnail(sb, 1) == b"png1" and b.victims(sb)[0]["last_seen_s"] == 9.0
