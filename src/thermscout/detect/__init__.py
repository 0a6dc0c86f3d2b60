"""Person detection from a still or moving thermal camera (paper 001).

Stages, one module each: ``static`` (§3.1, eq. 1–5), ``difference`` (§3.2.1, eq. 6), ``flow``
(§3.2.2, dense LK without pyramids), ``motion`` (camera shift, compensation, still/moving mode),
``fusion`` (§3.3, eq. 7–8, scores), ``detector`` (``Detector``), ``alarm`` (``KOfN``), ``scale``
(``GroundView``: how large a person looks from the camera's pose, a scale prior).
"""

from thermscout.detect.alarm import KOfN
from thermscout.detect.detector import MODES, Detector
from thermscout.detect.errors import DetectError
from thermscout.detect.scale import GroundView

__all__ = ["MODES", "DetectError", "Detector", "GroundView", "KOfN"]
