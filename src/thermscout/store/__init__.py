"""Event store (SQLite) and clip recorder of a scan."""

from thermscout.store.clips import ClipRecorder
from thermscout.store.errors import StoreError
from thermscout.store.events import ALARM_KEYS, EventStore

__all__ = ["ALARM_KEYS", "ClipRecorder", "EventStore", "StoreError"]
