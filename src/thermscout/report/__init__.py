"""The scan report: a self-contained ``report.html`` built from the event store."""

from thermscout.report.html import build_report, write_report

__all__ = ["build_report", "write_report"]
