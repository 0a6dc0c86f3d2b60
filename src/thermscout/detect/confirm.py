"""Confirmation of detections in a stream: seen in ``CONFIRM_FRAMES`` consecutive frames.

One frame's evidence makes short-lived warm fragments: a piece of a person cut off for a frame as
they pass another, what camera-motion compensation leaves while the robot moves (parallax, a warm
edge misaligned by a fraction of a pixel).  A person stays.  So a detection counts (score ≥ 0.5)
only once it continues detections of ``CONFIRM_FRAMES`` consecutive frames, linked by IoU ≥
``LINK_IOU`` after shifting the earlier boxes by the measured camera motion; until then its score
is capped at ``UNCONFIRMED_CAP`` (a ROC sweep still sees it).  This is a tracker's tentative →
confirmed rule in its simplest form, and the paper's reasoning for its alarm (detection in 3
close-in-time frames) applied per detection.  It costs each person's first two frames in view.
"""

from __future__ import annotations

import numpy as np

from thermscout.boxes import areas, intersection_matrix, iou_matrix

CONFIRM_FRAMES = 3
LINK_IOU = 0.3
# From a still camera, also a box this much of whose area lies in the other's (or of the other's
# in it).  (A moving camera leaves compensation residue inside people's boxes.)
NESTED_LINK = 0.8
UNCONFIRMED_CAP = 0.49
OPERATING_SCORE = 0.5
# After the camera repeated its image for a while (an FFC), people moved unseen: an earlier box
# reaches this many of its heights a second farther (a run), and a box this much inside that
# reach, of about its size (SAME_SIZE), continues it.
GAP_SPEED = 2.0
GAP_INSIDE = 0.5
SAME_SIZE = 2.0


class Confirmer:
    """How many consecutive frames each detection continues (``update`` once per frame)."""

    def __init__(self) -> None:
        self.reset()

    def reset(self) -> None:
        self._boxes = np.zeros((0, 4))
        self._runs = np.zeros(0, np.int64)

    def update(self, boxes: np.ndarray, scores: np.ndarray, shift: tuple[float, float] | None,
               *, still: bool = False, gap_s: float = 0.0) -> np.ndarray:
        """Run length (frames, this one included) of each detection of ``boxes`` (N, 4 xywh) with
        a score of at least 0.5, 0 for the others; ``shift``: the camera's (dx, dy) since the last
        frame, by which the last frame's boxes move; ``still``: the camera stands still, and a box
        NESTED_LINK inside the other also continues it; ``gap_s``: the time the camera repeated
        its last image before this frame (``GAP_SPEED``)."""
        runs = np.zeros(len(boxes), np.int64)
        live = np.flatnonzero(scores >= OPERATING_SCORE)
        runs[live] = 1
        if len(live) and len(self._boxes):
            prev = self._boxes.copy()
            if shift is not None:
                prev[:, 0] += shift[0]
                prev[:, 1] += shift[1]
            v = iou_matrix(boxes[live], prev)
            if still:
                # A box that a leg or an arm rejoins (or leaves) jumps in size: the smaller box
                # lying in the larger is the same person going on.
                inter = intersection_matrix(boxes[live], prev)
                small = np.minimum(areas(boxes[live])[:, None], areas(prev)[None, :])
                v = np.where(inter >= NESTED_LINK * np.maximum(small, 1e-9), np.maximum(v, LINK_IOU), v)
            if gap_s > 0:
                v = np.maximum(v, _reached(boxes[live], prev, gap_s))
            best = v.argmax(axis=1)
            linked = v[np.arange(len(live)), best] >= LINK_IOU
            runs[live[linked]] += self._runs[best[linked]]
        self._boxes = np.asarray(boxes, dtype=np.float64)[live].reshape(-1, 4)
        self._runs = runs[live]
        return runs


def _reached(boxes: np.ndarray, prev: np.ndarray, gap_s: float) -> np.ndarray:
    """LINK_IOU where a box of ``boxes`` lies GAP_INSIDE in the reach of one of ``prev`` after
    ``gap_s`` unseen (that box grown by GAP_SPEED × its height × gap_s on every side) and is of
    about its size (area within SAME_SIZE ×), else 0."""
    r = GAP_SPEED * gap_s * prev[:, 3:4]
    grown = np.concatenate([prev[:, :2] - r, prev[:, 2:] + 2 * r], axis=1)
    a, b = areas(boxes)[:, None], areas(prev)[None, :]
    near = intersection_matrix(boxes, grown) >= GAP_INSIDE * a
    alike = (a <= SAME_SIZE * b) & (b <= SAME_SIZE * a)
    return np.where(near & alike, LINK_IOU, 0.0)
