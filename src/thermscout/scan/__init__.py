"""The end-to-end victim search: ``ScanPipeline`` and its result types."""

from thermscout.scan.pipeline import ScanConfig, ScanPipeline
from thermscout.scan.results import Alarm, FrameResult, Summary, Victim

__all__ = ["Alarm", "FrameResult", "ScanConfig", "ScanPipeline", "Summary", "Victim"]
