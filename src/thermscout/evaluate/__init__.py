"""Accuracy measures: person detection (``detection``) and heart rate (``heartrate``)."""
