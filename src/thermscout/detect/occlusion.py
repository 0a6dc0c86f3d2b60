"""Keeping people apart while one passes in front of another.

Two warm people who overlap in the image make one blob, however far apart they stand. In a
stream, the frames before the overlap saw them apart: a person seen on their own for
``MIN_AGE`` frames is remembered with their box and velocity, and a blob that swallows the
predicted boxes of two or more remembered people is cut back into those boxes (clipped to the
blob) instead of being reported as one wide person; what the cut leaves outside those boxes and
shaped like a person (someone who joined the group unseen, or stands farther away above another's
head) is kept as a blob of its own; so is such a person joining the blob of one remembered walker
(``_newcomers``). A remembered person seen only in part while another
remembered person covers the rest of their box (a walker passing in front of someone seated) is
reported with their remembered box, and so is someone who stands still and is cut from a merge
with only part of their box in view, or whose edge the walker's blob takes a little more each
frame (``_held``). A blob that fits the seated person's box but shows the walker's head above it
is still the two of them (``_passing``), and the walker in it keeps to the side of the blob they
walk towards (``_leading``). A blob that reaches well below the feet of someone who stood still
holds someone nearer passing in front: it is reported down to those feet (``_standing``), and so
is a walker's whose trail shows them whole (the still camera's ground heights). Someone half
in view at the frame's left or right edge (a victim lying there) into whose blob another person
comes in at that edge is cut from the newcomer (``_entered``): their last clean box is held,
carried by the camera's motion, and the newcomer reaches down behind them. This
is the merge handling of classical
blob trackers (e.g. W4, Haritaoglu et al. 2000) in its simplest form: constant velocity for at
most ``MAX_MERGED_S`` (a walker's box kept within the blob's sides, ``_within``), after which a
merge that has not ended is taken as it is.

The same memory knows each box's speed: from a still camera, a box much wider than tall that
moves faster than a person can crawl (``_quadruped``) is an animal or a vehicle, and scores
under the operating point.

The tracker of ``thermscout.track`` runs on these detections; this stage only stops a merged
blob from replacing the people in it.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from statistics import median
from typing import TYPE_CHECKING

import cv2
import numpy as np

from thermscout.boxes import inside_fraction, intersection, intersection_matrix, iou, iou_matrix, overlap_box
from thermscout.detect.confirm import OPERATING_SCORE
from thermscout.detect.fusion import Blob, clip

if TYPE_CHECKING:
    from thermscout.detect.heights import HeightModel

# Frames a person must be seen on their own before a merge is cut back into them.
MIN_AGE = 5
# A remembered box counts as inside a blob when this fraction of it lies in the blob's box.
INSIDE_FRAC = 0.6
# ... of the part of it left in view by the other blobs, for someone who stands still (at least
# this fraction of the box counted).
SEEN_FLOOR = 0.5
# A remembered box this much inside a larger one is part of that person (a hand, a fragment).
NESTED_FRAC = 0.85
# ... unless it walks on its own: faster than this many of its widths per second, and as fast
# relative to that person (a far walker crossing behind a near one, mostly hidden by them).
PART_SPEED = 0.5
# A blob that already fits one remembered box this well is that person, not a merge.
SAME_IOU = 0.7
# ... unless this fraction of another's box lies in the blob outside that person's box.
SHOWS_FRAC = 0.25
# ... or the blob reaches this fraction of a walker's box beyond someone who stands still.
PASS_SHOWS = 0.1
# A remembered person is matched to this frame's detection of IoU at least this.
MATCH_IOU = 0.3
# Velocity: the box edges' displacement over at most this many frames of clean matches (a
# walker's box widens and narrows with each stride: frame-to-frame shifts swing by its width),
# their mean when the two edges' shifts agree within this ratio.
VELOCITY_FRAMES = 12
EDGES_AGREE = 0.3
MAX_MISSES = 3
# ... but one who stood still is hidden, not gone (a seated person behind passers-by): this long.
HIDDEN_STILL_S = 1.0
# A matched box whose area changes by more than this factor keeps the remembered size.
SIZE_JUMP = 0.8
# ... and follows a size that stays changed at this rate per frame (a wrong size does not stick).
SIZE_FOLLOW = 0.2
MAX_MERGED_S = 3.0
# A person whose box centre moved under STILL_FRAC of its width over the trail stands still; their
# box is not followed to a width or height RESHAPE times (or 1/RESHAPE) the trail's at once.
STILL_FRAC = 0.15
RESHAPE = 1.5
# A detection this much inside a remembered person's box, and under SIZE_JUMP of it, is a part
# of them; it stands for the whole box while another detection covers this fraction of it.
PART_INSIDE = 0.8
COVER_FRAC = 0.5
# ... unless a detection fits that box this well (the person is in view whole).
WHOLE_IOU = 0.5
# ... when the person was matched at about their remembered size this many of the last frames.
SETTLED_FRAMES = 8
# Someone who stands still, matched to a box this much inside theirs, keeps their box while a
# remembered walker's detection covers COVER_FRAC of what the new box lost (``_held``).
HOLD_INSIDE = 0.9
# Two boxes sharing this much of their columns and under this much of their rows are stacked.
STACKED_X_FRAC = 0.5
STACKED_Y_FRAC = 0.3
# ... unless both are at least this many times taller than wide (whole people, not a head).
UPRIGHT = 1.8
# A blob reaching this share of the height of someone who stood still below their feet holds
# someone nearer in front of them (``_standing``).
BELOW_FRAC = 0.2
# A walker's predicted box sticking out of their merge by this share of its width is moved in.
WITHIN_FRAC = 0.10
# ... and on to the side of a merge they walk towards, when it reaches this share of their
# width beyond the people standing still in it (``_leading``).
LEAD_FRAC = 0.25
# What a cut leaves outside the remembered people's boxes is a blob of its own when shaped like
# a person: at least this fraction of the smallest part's pixels (an arm or a stride is less),
# upright but no sliver (width between LEFTOVER_MIN_ASPECT × its height and its height), and
# filling this much of its box.
LEFTOVER_FRAC = 0.25
LEFTOVER_MIN_ASPECT = 0.3
LEFTOVER_FILL = 0.4
# From a still camera, a box ANIMAL_ASPECT times wider than tall over its trail, moving faster
# than ANIMAL_SPEED of its lengths a second, is an animal or a vehicle (a search dog trots 1-2
# lengths/s; a person lying that wide crawls under 0.5): scored at most ANIMAL_CAP.
ANIMAL_SPEED = 1.0
ANIMAL_ASPECT = 1.25
ANIMAL_CAP = 0.45
ANIMAL_FRAMES = 6  # of clean matches in the trail, for the speed
# ... but not a blob whose outline rises this much of its height in its middle third above both
# outer thirds: a head between shoulders (a walker seen only above a wall).
HEAD_RISE = 0.2
# A newcomer below a walker's box under this share of a person's height at its feet' row (a
# still camera's ``HeightModel``) is the legs of someone whose upper body lies in that box.
NEWCOMER_TALL = 0.75
# A blob this many times one remembered walker's box, with such a leftover beside, above or below
# them, is the walker and someone no one remembered.
JOIN_AREA = 2.0
# Someone coming in at the frame's edge into the blob of a person held there is at least this
# share of that person's box height tall (``_entered``).
ENTER_TALL = 0.5
# ... and is only told while the view turns towards that edge under this many px a frame.
REVEAL_PX = 0.2
# ... and showed first as a piece under this share of the held person's width.
ENTER_SLIVER = 0.25
# ... and lies within this share of their width of the edge when first told.
ENTER_GAP = 0.5


@dataclass
class _Person:
    box: np.ndarray  # x, y, w, h (float)
    vel: np.ndarray  # dx, dy per frame
    age: int = 1
    misses: int = 0
    merged: int = 0  # consecutive frames spent inside a merge
    trail: list = field(default_factory=list)  # (frame, box as plain floats) of the last clean matches
    animal: bool = False  # seen trotting past (``MergeKeeper._quadruped``)
    still: bool | None = None  # ``_stood_still`` over the trail as it is (None: not yet asked)
    edge: np.ndarray | None = None  # the box held at the frame's edge (``MergeKeeper._entered``)
    entry: float | None = None  # width of what first showed beside them at that edge (ditto)

    def predicted(self, frames: int = 1) -> np.ndarray:
        """The box ``frames`` on at the velocity; where it is for someone who stood still (the
        drift of their box's edges over the trail is no walk, and over a merge of seconds it
        would carry them off)."""
        b = self.box.copy()
        if _stood_still(self):
            return b
        b[:2] += frames * self.vel
        return b


class MergeKeeper:
    """Cuts blobs that swallow two or more recently separate people (module docstring)."""

    def __init__(self, fps: float) -> None:
        self.fps = fps
        self.max_merged = max(1, int(round(MAX_MERGED_S * fps)))
        self.max_hidden = max(MAX_MISSES, int(round(HIDDEN_STILL_S * fps)))
        self._people: list[_Person] = []
        self._shape = (0, 0)
        self._t = 0
        self.walkers: list[np.ndarray] = []
        self._pan: dict[int, tuple[float, float]] = {}  # frame -> the camera's summed shift

    def reset(self) -> None:
        self._people = []
        self.walkers = []
        self._pan = {}

    def apply(self, blobs: list[Blob], shape: tuple[int, int], *, still: bool = False,
              heights: HeightModel | None = None, gap: int = 0,
              shift: tuple[float, float] | None = None) -> list[Blob]:
        """``blobs`` of a frame of ``shape`` (H, W) with merges cut back into the people they
        swallowed; updates the memory.  ``still``: the camera stands still, so a box's motion is
        its own (``_quadruped``).  ``heights``: the still camera's person heights, which cut a
        blob the memory leaves whole into a far and a near person (``heights.py``); with it,
        ``walkers`` holds the boxes of the people seen walking alone this frame.  ``gap``: frames
        the camera repeated its last image before this one (an FFC), over which everyone walked
        on at their velocity (``_Person.predicted``).  ``shift``: the camera's motion since the
        last frame (px; a scene point at p is now at p + shift), which carries a box held at the
        frame's edge (``_entered``)."""
        self._shape = shape
        last = self._pan.get(self._t, (0.0, 0.0))
        self._t += 1 + gap
        if shift is not None and not np.isfinite(shift).all():
            shift = None
        sx, sy = shift if shift is not None else (0.0, 0.0)
        self._pan[self._t] = (last[0] + sx, last[1] + sy)
        while len(self._pan) > self.max_merged + 2:
            del self._pan[next(iter(self._pan))]
        preds = [p.predicted(1 + gap) for p in self._people]
        owner = self._owners(blobs, preds)
        members = _members(owner)
        out: list[Blob] = []
        cut_from: list[int | None] = []  # person index behind each output blob, when cut
        left: set[int] = set()  # output blobs a cut left over
        held: set[int] = set()  # people held at the frame's edge (``_entered``) ...
        looked: set[int] = set()  # ... and those it looked at
        for j, b in enumerate(blobs):
            inside = members.get(j, [])
            entered = self._entered(b, shift, held, looked, held_only=bool(inside))
            if entered is not None:
                i, part, extra = entered
                preds[i] = self._people[i].edge  # (kept as the memory's box while held)
                held.add(i)
                out.append(part)
                cut_from.append(i)
                for e in extra:
                    left.add(len(out))
                    out.append(e)
                    cut_from.append(None)
                continue
            joined = self._newcomers(b, inside[0], preds[inside[0]], heights) if len(inside) == 1 else None
            if joined:
                out.append(joined[0])
                cut_from.append(inside[0])
                for e in joined[1]:
                    left.add(len(out))
                    out.append(e)
                    cut_from.append(None)
                continue
            kept = self._standing(b, inside[0], preds, shape, heights) if len(inside) == 1 else None
            if kept is not None:  # (what it leaves below is a passer-by's part: not reported)
                out.append(kept)
                cut_from.append(inside[0])
                continue
            if len(inside) < 2:
                pieces = (heights.cut(b, shape) if heights is not None else None) or [b]
                out.extend(pieces)
                cut_from.extend([None] * len(pieces))
                continue
            for i in inside:  # (a walker in a merge lies within its blob)
                if not _stood_still(self._people[i]):
                    preds[i] = _within(preds[i], b.box_xywh)
                    others = [j for j in inside if j != i]
                    if all(_stood_still(self._people[j]) for j in others):
                        preds[i] = _leading(preds[i], self._people[i].vel, b.box_xywh, [preds[j] for j in others])
            parts = [(i, clip(b, preds[i])) for i in inside]
            parts = [(i, p) for i, p in parts if p is not None]
            if len(parts) < 2:
                out.append(b)
                cut_from.append(None)
                continue
            for i, p in parts:
                q = preds[i]
                if _stood_still(self._people[i]) and p.box_xywh[2] * p.box_xywh[3] < SIZE_JUMP * q[2] * q[3]:
                    p = _widen(p, q, shape[1], shape[0])  # the rest hidden by someone in front
                out.append(p)
                cut_from.append(i)
            for p in _leftover(b, [q for _, q in parts]):  # someone no one remembered
                left.add(len(out))
                out.append(p)
                cut_from.append(None)
        for i, p in enumerate(self._people):
            if i not in held:
                p.edge = None
            if i not in looked:
                p.entry = None
        self._complete(out, cut_from, preds)
        seen = self._remember(out, cut_from, preds, left)
        # People walking on their own this frame (``walkers``, what ``heights`` learns from): no
        # cut, no merge, a full trail.
        self.walkers = [] if heights is None else [
            np.asarray(out[k].box_xywh, dtype=np.float64) for k, p in seen.items()
            if cut_from[k] is None and k not in left and out[k].score >= OPERATING_SCORE
            and not p.merged and not p.animal and len(p.trail) >= SETTLED_FRAMES
            and float(np.hypot(*p.vel)) >= self._walking(p)]
        if still:
            for k, p in seen.items():
                # (an animal stays one, also half out of view on its way out)
                p.animal = p.animal or (self._quadruped(p) and not _head_and_shoulders(out[k].mask))
                if p.animal:
                    out[k] = replace(out[k], score=min(out[k].score, ANIMAL_CAP))
        return out

    def _complete(self, out: list[Blob], cut_from: list[int | None], preds: list[np.ndarray]) -> None:
        """A remembered person seen only in part while someone else covers the rest of their box
        (a walker passing in front of a seated person) is reported with their remembered box,
        and the memory carried on as in a merge (``out`` and ``cut_from`` updated in place)."""
        h, w = self._shape
        boxes = [np.asarray(b.box_xywh, dtype=np.float64) for b in out]
        done = {i for i in cut_from if i is not None}
        for i, p in enumerate(self._people):
            if i in done or not self._ready(p):
                continue
            q = preds[i]
            area = q[2] * q[3]
            if any(iou(b, q) >= WHOLE_IOU and b[2] * b[3] >= SIZE_JUMP * area for b in boxes):
                continue  # seen (near) whole
            part = [k for k, b in enumerate(boxes) if cut_from[k] is None and out[k].score >= OPERATING_SCORE
                    and b[2] * b[3] < SIZE_JUMP * area and intersection(b, q) >= PART_INSIDE * b[2] * b[3]]
            if not part:
                continue
            k = max(part, key=lambda j: intersection(boxes[j], q))
            rest = area - intersection(boxes[k], q)  # (of the box, not seen in the part)
            if not any(j != k and out[j].score >= OPERATING_SCORE and self._known(j, i, boxes[j], cut_from, preds)
                       and intersection(b, q) - intersection(b, overlap_box(boxes[k], q)) >= COVER_FRAC * rest
                       for j, b in enumerate(boxes)):
                continue  # no one known in front of the rest: the person changed, not hidden
            if not self._settled(p):
                continue
            out[k] = _widen(out[k], q, w, h)
            cut_from[k] = i
            boxes[k] = np.asarray(out[k].box_xywh, dtype=np.float64)
            done.add(i)

    def _owners(self, blobs: list[Blob], preds: list[np.ndarray]) -> list[int | None]:
        """For each remembered person: the blob that swallowed them (None: not in a merge)."""
        owner: list[int | None] = [None] * len(preds)
        ready = [i for i, p in enumerate(self._people) if self._ready(p)]
        if not ready or not blobs:
            return owner
        boxes = np.array([b.box_xywh for b in blobs], dtype=np.float64)
        a = np.array([preds[i] for i in ready], dtype=np.float64)
        inside = inside_fraction(a, boxes)
        still = [row for row, i in enumerate(ready) if _stood_still(self._people[i])]
        if still and len(boxes) > 1:
            # Someone who stands still, partly hidden behind another blob (a walker in front):
            # the fraction of the box that blob leaves in view; the blob in front (one that is
            # another remembered person) does not swallow them.
            inter = intersection_matrix(a[still], boxes)
            area = a[still, 2] * a[still, 3]
            seen = area[:, None] - (inter.sum(axis=1, keepdims=True) - inter)
            frac = inter / np.maximum(seen, SEEN_FLOOR * area[:, None])
            fits = iou_matrix(a, boxes) >= SAME_IOU
            fitted = fits.sum(axis=0)  # remembered people each blob is
            for k, row in enumerate(still):
                inside[row] = np.where(fitted > fits[row], inside[row], frac[k])
        last = inside.shape[1] - 1 - np.argmax(inside[:, ::-1], axis=1)  # the last of equals, as a loop keeps
        for row, i in enumerate(ready):
            if inside[row, last[row]] >= INSIDE_FRAC:
                owner[i] = int(last[row])
        for j, ids in _members(owner).items():
            bb = boxes[j]
            if len(ids) < 2:
                continue
            # a box mostly inside a larger one is a part of that person (a hand, a glow-cut
            # fragment), not a second person
            ids.sort(key=lambda i: -preds[i][2] * preds[i][3])
            kept: list[int] = []
            for i in ids:
                if not any(self._part_of(i, k, preds) for k in kept):
                    kept.append(i)
                else:
                    owner[i] = None
            # a blob that is one of them is that person, not a merge (unless another of them
            # shows beside that person: a head above the shoulders of someone walking past)
            if len(kept) < 2 or (self._is_one(bb, [preds[i] for i in kept]) and not self._passing(kept, bb, preds)):
                for i in kept:
                    owner[i] = None
        return owner

    def _ready(self, p: _Person) -> bool:
        """Can ``p`` be cut from a merge: seen for MIN_AGE frames, not merged for longer than
        MAX_MERGED_S, clear of the frame's edges?"""
        return not (p.age < MIN_AGE or p.merged >= self.max_merged or self._at_edge(p.box))

    def _passing(self, ids: list[int], blob: np.ndarray, preds: list[np.ndarray]) -> bool:
        """Is one of remembered people ``ids`` standing still and another walking (over a trail
        of SETTLED_FRAMES), with the blob's box reaching PASS_SHOWS of the walker's box beyond the
        still one's: a walker passing in front of someone seated, their head above the seated
        head, in a blob that can fit the seated person's box alone?"""
        still = [i for i in ids if _stood_still(self._people[i])]
        area = blob[2] * blob[3]
        for i in ids:
            p = self._people[i]
            if i in still or len(p.trail) < SETTLED_FRAMES or float(np.hypot(*p.vel)) < self._walking(p):
                continue
            if any(area - intersection(blob, preds[k]) >= PASS_SHOWS * preds[i][2] * preds[i][3] for k in still):
                return True
        return False

    def _newcomers(self, blob: Blob, i: int, q: np.ndarray,
                   heights: HeightModel | None = None) -> tuple[Blob, list[Blob]] | None:
        """The part of ``blob`` in walker ``i``'s predicted box ``q`` and the upright people
        beside, above or below it whom no one remembered (a near person come out from behind
        others, under a far walker's feet), when the blob is JOIN_AREA times that box; else None.
        Only for an upright person who walked (PART_SPEED) over a trail of SETTLED_FRAMES: what
        joins someone standing still is a passer-by's limb as often as a person."""
        p = self._people[i]
        if (blob.box_xywh[2] * blob.box_xywh[3] < JOIN_AREA * q[2] * q[3] or q[3] < UPRIGHT * q[2]
                or len(p.trail) < SETTLED_FRAMES or float(np.hypot(*p.vel)) < self._walking(p)):
            return None
        part = clip(blob, q)
        if part is None:
            return None
        extra = [_stood_up(blob, e, part.box_xywh, heights) for e in _leftover(blob, [part])
                 if _apart(e.box_xywh, part.box_xywh) and e.box_xywh[3] >= UPRIGHT * e.box_xywh[2]]
        return (part, extra) if extra else None

    def _entered(self, blob: Blob, shift: tuple[float, float] | None, held: set[int],
                 looked: set[int], *, held_only: bool = False) -> tuple[int, Blob, list[Blob]] | None:
        """(person, their part, the newcomers) when ``blob`` touches the frame's left or right
        edge and holds the last clean box of someone remembered at that edge (SETTLED_FRAMES
        clean matches, the last under MAX_MERGED_S ago, and matched the frame before) and,
        outside it, someone shaped like a person who came in at the same edge (a sliver there
        first, within ENTER_GAP of it when cut) and lies apart from them, above or beside (a
        rescuer walking in over a victim lying half in view).  Else None.

        People at the edge take no part in the other cuts (``_ready``: half in view, they are
        often seen in pieces), and a newcomer entering there was never seen on their own.  The
        box is held (``_Person.edge``) while the newcomer stays in the blob, carried by the
        camera's ``shift`` and kept against the edge it touches (the rest of the person lies
        beyond it).  ``held_only``: the blob holds people the other cuts take, so only a box
        held already (whose newcomer may have come clear of the edge and be one of them).
        ``looked`` gathers the people whose box lay in an edge blob (``_Person.entry`` is kept
        only for them)."""
        fw = self._shape[1]
        side = _side(blob.box_xywh, fw)
        if not side:
            return None
        # A view turning towards that edge shows more of whoever is there: no one is told to
        # come in then.
        revealing = shift is not None and -side * shift[0] > REVEAL_PX
        for i, p in enumerate(self._people):
            first = p.edge is None
            if i in held or p.age < MIN_AGE or p.merged >= self.max_merged or not p.trail:
                continue
            # The trail's last box, not the memory's (a blob growing at the edge drags that one);
            # matched the frame before (a stale box may be a fragment of whoever is there now).
            t_last, last = p.trail[-1]
            if first and (held_only or p.misses or len(p.trail) < SETTLED_FRAMES
                          or self._t - t_last > self.max_merged):
                continue
            if not first:
                r = _carried(p.edge, shift, fw)
            else:  # (the camera's motion since that box was seen)
                now, then = self._pan[self._t], self._pan.get(t_last, self._pan[self._t])
                r = _carried(_rows_kept(p.trail), (now[0] - then[0], now[1] - then[1]), fw)
            if _side(r, fw) != side:
                continue
            if intersection(r, blob.box_xywh) < INSIDE_FRAC * r[2] * r[3]:
                continue
            part = clip(blob, r)
            if part is None:
                continue
            looked.add(i)
            pieces = [e for e in _leftover(blob, [part], min_px=0, shaped=False)
                      if _apart(e.box_xywh, part.box_xywh)]
            if first:
                # Someone walking in shows first as a sliver at the edge (ENTER_SLIVER of the
                # held box's width); someone there who sits or stands up rises at their width.
                near = [e.box_xywh[2] for e in pieces if _near_edge(e.box_xywh, side, fw)]
                p.entry = (max(near) if p.entry is None else p.entry) if near else None
                if revealing or p.entry is None or p.entry > ENTER_SLIVER * r[2]:
                    continue
            # Only part of the newcomer is in view: no share of the part's pixels asked; shaped
            # like a person and at the edge when first cut, later as tall, in any pose.
            extra = [e for e in pieces if e.box_xywh[3] >= ENTER_TALL * r[3]
                     and (not first or (_near_edge(e.box_xywh, side, fw) and _person_shaped(e)))]
            if extra:
                p.edge = r
                return i, part, [_behind(blob, e, part.box_xywh) for e in extra]
        return None

    def _standing(self, blob: Blob, i: int, preds: list[np.ndarray], shape: tuple[int, int],
                  heights: HeightModel | None = None) -> Blob | None:
        """The part of ``blob`` down to the feet of person ``i`` (predicted boxes ``preds``) when
        the blob reaches ``BELOW_FRAC`` of their height below those feet; else None.

        Someone who stood still at their size does not reach lower all at once (their feet stay
        on the ground; they stand up, raise an arm or fall sideways): what does is someone nearer
        passing in front.  Nor does a walker whose trail shows them whole (as tall as a person
        standing at the trail's feet row, ``heights``): over flat ground their feet keep that
        row, drifting at the box's velocity as they come nearer.  For a walker the blob is left
        whole when ``heights.cut`` finds a far and a near person in it (the near one whole
        below), or when the box of someone remembered but not kept apart (``_ready``: just come
        in at the frame's edge, say) covers COVER_FRAC of what lies below: the blob holds them."""
        p, q = self._people[i], preds[i]
        x, y, w, h = blob.box_xywh
        walker = not _stood_still(p)
        if not walker:
            if not self._settled(p):
                return None
            feet, tall = q[1] + q[3], q[3]
        else:
            if heights is None or len(p.trail) < SETTLED_FRAMES:
                return None
            tall = median([b[3] for _, b in p.trail])
            bottom = median([b[1] + b[3] for _, b in p.trail])
            if not heights.whole(bottom, tall):
                return None
            feet = bottom + p.vel[1] * (self._t - median([f for f, _ in p.trail]))
        if y + h - feet < BELOW_FRAC * tall or feet >= shape[0] - 1:
            return None
        if walker:
            below = (x, feet, w, y + h - feet)
            if heights.cut(blob, shape) is not None or any(
                    k != i and not self._ready(o) and intersection(preds[k], below) >= COVER_FRAC * w * below[3]
                    for k, o in enumerate(self._people)):
                return None
        return clip(blob, (x, y, w, feet - y))

    def _quadruped(self, p: _Person) -> bool:
        """Is ``p`` ANIMAL_ASPECT times wider than tall over its trail (of ANIMAL_FRAMES at least)
        and faster than ANIMAL_SPEED of its length a second: an animal trotting past (a person
        that wide lies or crawls, far slower)?"""
        if len(p.trail) < ANIMAL_FRAMES:
            return False
        w = median([b[2] for _, b in p.trail])
        h = median([b[3] for _, b in p.trail])
        return w >= ANIMAL_ASPECT * h and float(np.hypot(*p.vel)) * self.fps >= ANIMAL_SPEED * w

    def _part_of(self, i: int, k: int, preds: list[np.ndarray]) -> bool:
        """Is remembered box ``i`` a part of the larger ``k`` (a hand, a fragment, a head cut from
        its legs): NESTED_FRAC inside it or stacked on it, and moving with it (or the same box)?"""
        a, b = preds[i], preds[k]
        if intersection(a, b) < NESTED_FRAC * max(a[2] * a[3], 1e-9) and not _stacked(a, b):
            return False
        return self._moves_with(i, k) or iou(a, b) >= SAME_IOU

    def _moves_with(self, i: int, k: int) -> bool:
        """Does remembered person ``i`` move with ``k``?  Not when ``i`` walked over a full trail
        (by PART_SPEED of its widths per second) and their velocities differ by as much."""
        a, b = self._people[i], self._people[k]
        if len(a.trail) < VELOCITY_FRAMES or _stood_still(a):
            return True
        fast = self._walking(a)
        return float(np.hypot(*a.vel)) < fast or float(np.hypot(*(a.vel - b.vel))) < fast

    def _walking(self, p: _Person) -> float:
        """The speed (px/frame) from which ``p`` walks on their own: PART_SPEED of their width a
        second."""
        return PART_SPEED * max(p.box[2], 1.0) / self.fps

    @staticmethod
    def _is_one(blob: np.ndarray, boxes: list[np.ndarray]) -> bool:
        """Is ``blob`` (box) the person of one of ``boxes``: fitting it at ``SAME_IOU``, with no
        other's box showing by ``SHOWS_FRAC`` of its area in the blob outside it?"""
        fit = [iou(b, blob) for b in boxes]
        best = boxes[int(np.argmax(fit))]
        if max(fit) < SAME_IOU:
            return False
        return all(intersection(b, blob) - intersection(b, overlap_box(best, blob)) < SHOWS_FRAC * b[2] * b[3]
                   for b in boxes if b is not best)

    def _velocity(self, p: _Person, box: np.ndarray, step: np.ndarray) -> np.ndarray:
        """Per frame over the trail, per axis: the mean shift of the box's two edges when they
        moved alike (within EDGES_AGREE of each other), else the smaller shift when they moved
        the same way, else 0 — a box that shrinks on one side as someone passes in front has not
        moved.  The edges' shared ``step`` until the trail spans two frames."""
        p.trail.append((self._t, box.tolist()))  # (read value by value: plain floats are cheaper)
        del p.trail[:-VELOCITY_FRAMES]
        p.still = None
        (t0, b0), (t1, b1) = p.trail[0], p.trail[-1]
        if t1 - t0 < 2:
            return step
        out = np.zeros(2)
        for k in (0, 1):
            lo, hi = b1[k] - b0[k], (b1[k] + b1[k + 2]) - (b0[k] + b0[k + 2])
            if lo * hi > 0:
                small, big = sorted((abs(lo), abs(hi)))
                out[k] = (0.5 * (lo + hi) if small >= EDGES_AGREE * big else np.sign(lo) * small) / (t1 - t0)
        return out

    def _known(self, j: int, i: int, box: np.ndarray, cut_from: list[int | None], preds: list[np.ndarray],
               *, moving: bool = False) -> bool:
        """Is detection ``j`` a remembered person other than ``i``, seen for MIN_AGE frames (and,
        ``moving``, not standing still)?"""
        if cut_from[j] is not None:
            return cut_from[j] != i and not (moving and _stood_still(self._people[cut_from[j]]))
        return any(r != i and p.age >= MIN_AGE and not (moving and _stood_still(p)) and iou(preds[r], box) >= MATCH_IOU
                   for r, p in enumerate(self._people))

    @staticmethod
    def _reshaped(p: _Person, nb: np.ndarray) -> bool:
        """Would ``nb`` give a person who stood still over the trail another shape (a width or a
        height RESHAPE × that of the trail, or 1/RESHAPE)?  A seated person's box does not change
        shape from one frame to the next; a blob that does took in a passer-by's part, or lost
        its own behind them."""
        if not _stood_still(p):
            return False
        for k in (2, 3):
            r = nb[k] / max(median([b[k] for _, b in p.trail]), 1e-9)
            if r < 1.0 / RESHAPE or r > RESHAPE:
                return True
        return False

    @staticmethod
    def _settled(p: _Person) -> bool:
        """Has the person been seen at their remembered size for a while (not a merge's box)?"""
        area = p.box[2] * p.box[3]
        return len(p.trail) >= SETTLED_FRAMES and all(
            SIZE_JUMP * area < b[2] * b[3] < area / SIZE_JUMP for _, b in p.trail)

    def _held(self, i: int, k: int, boxes: list[np.ndarray], out: list[Blob], cut_from: list[int | None],
              preds: list[np.ndarray]) -> bool:
        """Does person ``i``, who stood still, keep their box against the smaller ``boxes[k]``
        matched to them: a box HOLD_INSIDE inside theirs, the part of theirs it lost covered by
        COVER_FRAC by a remembered walker's detection (someone walking in front, whose blob takes
        the edge a little more each frame: followed, the box would shrink under the walker for
        good).  Not for a piece beside them no one remembered (a blob of two split in two).  For
        at most MAX_MERGED_S, as a merge."""
        p = self._people[i]
        nb = boxes[k]
        if not _stood_still(p) or p.merged >= self.max_merged:
            return False
        seen = intersection(nb, p.box)
        lost = p.box[2] * p.box[3] - seen
        if lost <= 0.0 or seen < HOLD_INSIDE * nb[2] * nb[3]:
            return False
        part = overlap_box(nb, p.box)
        return any(j != k and out[j].score >= OPERATING_SCORE
                   and intersection(b, p.box) - intersection(b, part) >= COVER_FRAC * lost
                   and self._known(j, i, b, cut_from, preds, moving=True) for j, b in enumerate(boxes))

    def _took_in_neighbour(self, i: int, old: np.ndarray, new: np.ndarray, preds: list[np.ndarray]) -> bool:
        """Did a box that jumped in size grow into another remembered person's box?"""
        return any(intersection(new, q) > intersection(old, q) + 1.0
                   for j, q in enumerate(preds) if j != i)

    def _at_edge(self, box: np.ndarray) -> bool:
        """Touches the frame's left or right edge: someone walking in or out, half in view, is
        often seen in pieces.  (Someone near whose feet the bottom edge cuts off is seen whole
        above it.)"""
        return _side(box, self._shape[1]) != 0

    def _remember(self, out: list[Blob], cut_from: list[int | None], preds: list[np.ndarray],
                  left: set[int]) -> dict[int, _Person]:
        """Match the remembered people to this frame's blobs and update them; returns the person
        each matched blob (index in ``out``) continues.  A person matched
        to what a cut left over (``left``) is still in that merge: a piece of one person
        remembered apart would otherwise be seen "on their own" every frame and keep the cut
        going for good."""
        boxes = [np.asarray(b.box_xywh, dtype=np.float64) for b in out]
        # Only detections (score ≥ 0.5) are people: a low-score speck remembered for MIN_AGE
        # frames would cut the next person over it into specks (and the memory would depend on
        # the detector's min_score).
        taken = {k for k, b in enumerate(out) if b.score < OPERATING_SCORE}
        matched: dict[int, int] = {}
        for k, i in enumerate(cut_from):
            if i is not None and k not in taken:
                matched[i] = k
                taken.add(k)
        pairs = sorted(_pairs(preds, boxes, matched, taken), reverse=True)
        for v, i, k in pairs:
            if v < MATCH_IOU:
                break
            if i in matched or k in taken:
                continue
            matched[i] = k
            taken.add(k)
        people: list[_Person] = []
        for i, p in enumerate(self._people):
            k = matched.get(i)
            if k is None:  # (``merged`` kept: a merge taken as it is does not start again)
                p.box = preds[i]
                p.misses += 1
                if p.misses <= (self.max_hidden if _stood_still(p) else MAX_MISSES):
                    people.append(p)
                continue
            if cut_from[k] == i:  # inside a merge: carried on as predicted
                p.box, p.merged = preds[i], p.merged + 1
            elif self._held(i, k, boxes, out, cut_from, preds):  # partly hidden by someone in front
                out[k] = _widen(out[k], p.box, self._shape[1], self._shape[0])
                p.merged += 1
            else:
                nb = boxes[k]
                step = _step(p.box, nb)
                ratio = nb[2] * nb[3] / max(p.box[2] * p.box[3], 1e-9)
                merging = False
                if SIZE_JUMP < ratio < 1.0 / SIZE_JUMP and not self._reshaped(p, nb):
                    p.box = nb
                    p.vel = self._velocity(p, nb, step)
                elif self._took_in_neighbour(i, p.box, nb, preds):  # the start of a merge
                    p.box = np.concatenate([p.box[:2] + step, p.box[2:]])
                    merging = True
                else:  # a jump in size took in (or lost) a neighbour: follow it only slowly
                    size = p.box[2:] + SIZE_FOLLOW * (nb[2:] - p.box[2:])
                    p.box = np.concatenate([p.box[:2] + step, size])
                # A merge's frames count towards MAX_MERGED_S whether it was cut or not: two
                # pieces of one person, cut back out of the whole every other frame, would
                # otherwise be kept apart for good.
                p.merged = p.merged + 1 if merging or k in left else 0
                p.age += 1
            p.misses = 0
            people.append(p)
        for k, b in enumerate(boxes):
            if k not in taken:
                people.append(_Person(b, np.zeros(2)))
        old, self._people = self._people, people
        return {k: old[i] for i, k in matched.items()}


def _stood_still(p: _Person) -> bool:
    """Did the person's box centre move under STILL_FRAC of its width over a full trail?  (Asked
    a dozen times a frame per person: kept until the trail changes.)"""
    if p.still is None:
        p.still = len(p.trail) >= VELOCITY_FRAMES and _trail_still(p.trail)
    return p.still


def _trail_still(trail: list) -> bool:
    cx = [b[0] + 0.5 * b[2] for _, b in trail]
    cy = [b[1] + 0.5 * b[3] for _, b in trail]
    return max(max(cx) - min(cx), max(cy) - min(cy)) <= STILL_FRAC * median([b[2] for _, b in trail])


def _members(owner: list[int | None]) -> dict[int, list[int]]:
    """Blob index -> the people (in order) whose owner it is."""
    out: dict[int, list[int]] = {}
    for i, o in enumerate(owner):
        if o is not None:
            out.setdefault(o, []).append(i)
    return out


def _pairs(preds: list[np.ndarray], boxes: list[np.ndarray], matched: dict[int, int],
           taken: set[int]) -> list[tuple[float, int, int]]:
    """(IoU, person, box) of every free person and free box with IoU ≥ ``MATCH_IOU`` (tens of
    people × tens of candidates a frame: one array pass, not a loop)."""
    if not preds or not boxes:
        return []
    v = iou_matrix(np.array(preds), np.array(boxes))
    if matched:
        v[list(matched)] = -1.0
    if taken:
        v[:, list(taken)] = -1.0
    ii, kk = np.nonzero(v >= MATCH_IOU)
    return [(float(v[i, k]), int(i), int(k)) for i, k in zip(ii, kk)]


def _step(old: np.ndarray, new: np.ndarray) -> np.ndarray:
    """How far a box moved: per axis, the smaller shift of its two edges when both move the same
    way, else 0 (a box that grows on one side, by touching a neighbour, has not moved)."""
    out = np.zeros(2)
    for k in (0, 1):  # (plain floats: two numbers, where NumPy's per-call cost is most of it)
        lo = new[k] - old[k]
        hi = (new[k] + new[k + 2]) - (old[k] + old[k + 2])
        if lo * hi > 0:
            out[k] = lo if abs(lo) < abs(hi) else hi
    return out


def _stacked(a: np.ndarray, b: np.ndarray) -> bool:
    """Is one box above the other, in the same columns (head and legs of one person cut apart)?
    Not when both are as upright as a whole person (a far one standing above a near one's head)."""
    ox, oy = _shared(a, b)
    if min(a[3] / max(a[2], 1e-9), b[3] / max(b[2], 1e-9)) >= UPRIGHT:
        return False
    return ox >= STACKED_X_FRAC * min(a[2], b[2]) and oy < STACKED_Y_FRAC * min(a[3], b[3])


def _stood_up(blob: Blob, e: Blob, part: tuple[int, int, int, int], heights: HeightModel | None) -> Blob:
    """Piece ``e`` of ``blob``, below ``part``: under NEWCOMER_TALL of a person's height at its
    bottom row (``heights``) it is the legs of someone whose upper body lies in the part's box,
    and it becomes the blob's pixels in its columns up to that height."""
    x, y, w, h = e.box_xywh
    if heights is None or y < part[1] + part[3]:
        return e
    t = heights.height(y + h)
    if t is None or h >= NEWCOMER_TALL * t:
        return e
    top = max(blob.box_xywh[1], y + h - int(round(t)))
    return clip(blob, (x, top, w, y + h - top)) or e


def _head_and_shoulders(mask: np.ndarray) -> bool:
    """Does the outline of ``mask`` rise in its middle third by HEAD_RISE of its height above both
    outer thirds (a head between shoulders; an animal's head and rump are at its ends)?"""
    h, w = mask.shape
    if w < 3:
        return False
    top = np.where(mask.any(axis=0), np.argmax(mask, axis=0), h)
    a, b = w // 3, w - w // 3
    return min(int(top[:a].min()), int(top[b:].min())) - int(top[a:b].min()) >= HEAD_RISE * h


def _shared(a, b) -> tuple[float, float]:
    """The columns and the rows (counts, negative when apart) two boxes share."""
    return (min(a[0] + a[2], b[0] + b[2]) - max(a[0], b[0]),
            min(a[1] + a[3], b[1] + b[3]) - max(a[1], b[1]))


def _apart(a, b) -> bool:
    """Do boxes ``a`` and ``b`` share under STACKED_Y_FRAC of the shorter one's rows, or of the
    narrower one's columns?"""
    ox, oy = _shared(a, b)
    return oy < STACKED_Y_FRAC * min(a[3], b[3]) or ox < STACKED_Y_FRAC * min(a[2], b[2])


def _leftover(blob: Blob, parts: list[Blob], *, min_px: float | None = None,
              shaped: bool = True) -> list[Blob]:
    """The pieces of a cut ``blob`` outside every part's box shaped like someone else (a newcomer
    who walked into the merge, a farther person standing above another's head), as blobs; of at
    least ``min_px`` pixels (default LEFTOVER_FRAC of the smallest part's).  ``shaped=False``:
    every piece of at least ``min_px`` pixels, whatever its shape."""
    x, y, w, h = blob.box_xywh
    m = blob.mask.astype(np.uint8)
    for p in parts:
        px, py, pw, ph = p.box_xywh
        m[py - y:py - y + ph, px - x:px - x + pw] = 0
    if not m.any():
        return []
    if min_px is None:
        min_px = LEFTOVER_FRAC * min(int(np.count_nonzero(p.mask)) for p in parts)
    n, lab, stats, _ = cv2.connectedComponentsWithStats(m, connectivity=8)
    out = []
    for k in range(1, n):
        bx, by, bw, bh = (int(v) for v in stats[k, :4])
        area = int(stats[k, cv2.CC_STAT_AREA])
        if area >= min_px and (not shaped or _shaped(bw, bh, area)):
            out.append(Blob((x + bx, y + by, bw, bh), lab[by:by + bh, bx:bx + bw] == k, blob.score, blob.motion_frac))
    return out


def _shaped(w: int, h: int, area: int) -> bool:
    """Is a piece of ``area`` pixels in a w × h box shaped like a person: upright but no sliver,
    filling LEFTOVER_FILL of its box?"""
    return LEFTOVER_MIN_ASPECT * h <= w <= h and area >= LEFTOVER_FILL * w * h


def _person_shaped(e: Blob) -> bool:
    return _shaped(e.box_xywh[2], e.box_xywh[3], int(np.count_nonzero(e.mask)))


def _behind(blob: Blob, e: Blob, part: tuple[int, int, int, int]) -> Blob:
    """Piece ``e`` of ``blob``, above ``part``: someone standing behind the person of the part,
    whose lower body that person hides; it reaches down, in its own columns, to the blob's
    lowest pixel within the part's rows."""
    x, y, w, h = e.box_xywh
    if y + h > part[1] + 1:
        return e
    bx, by = blob.box_xywh[:2]
    cols = blob.mask[:, x - bx:x - bx + w]
    rows = np.flatnonzero(cols.any(axis=1))
    bottom = min(by + int(rows[-1]) + 1, part[1] + part[3]) if rows.size else y + h
    if bottom <= y + h:
        return e
    return clip(blob, (x, y, w, bottom - y)) or e


def _rows_kept(trail: list) -> np.ndarray:
    """The trail's last box with its top and bottom rows the trail's medians: the first pixels
    of someone coming in can join the last clean views of a person lying at the edge, whose rows
    keep (its columns change as the camera pans)."""
    x, _, w, _ = trail[-1][1]
    top = median([b[1] for _, b in trail])
    bottom = median([b[1] + b[3] for _, b in trail])
    return np.array([x, top, w, max(bottom - top, 1.0)])


def _side(box, fw: int) -> int:
    """-1 if ``box`` touches the frame's left edge, 1 its right edge (of a frame ``fw`` wide),
    else 0."""
    return -1 if box[0] <= 1 else 1 if box[0] + box[2] >= fw - 1 else 0


def _near_edge(box, side: int, fw: int) -> bool:
    """Does ``box`` lie within ENTER_GAP of its width of the frame's left (``side`` -1) or right
    (1) edge: someone just come in there (their head and shoulders often clear of it first)?"""
    gap = box[0] if side < 0 else fw - (box[0] + box[2])
    return gap <= ENTER_GAP * box[2] + 1


def _carried(box: np.ndarray, shift: tuple[float, float] | None, fw: int) -> np.ndarray:
    """``box`` moved by the camera's ``shift``, kept against the left or right frame edge it
    touched (the person goes on beyond it) and clipped to the frame."""
    b = np.asarray(box, dtype=np.float64).copy()
    if shift is None:
        return b
    x0, x1 = b[0], b[0] + b[2]
    dx, dy = shift
    nx0, nx1 = (0.0 if x0 <= 1 else x0 + dx), (float(fw) if x1 >= fw - 1 else x1 + dx)
    nx0, nx1 = max(nx0, 0.0), min(nx1, float(fw))
    b[0], b[2], b[1] = nx0, max(nx1 - nx0, 1.0), b[1] + dy
    return b


def _within(q: np.ndarray, box: tuple[int, int, int, int]) -> np.ndarray:
    """Predicted box ``q`` moved sideways into a merged blob's ``box`` when it sticks out by
    WITHIN_FRAC of its width: the speed of someone walking in a merge for seconds drifts, and
    the blob's side edges are theirs where they are the outermost in it.  (Not up or down: a
    blob's top and bottom are often someone else's head or a hidden pair of legs.)"""
    x, w = box[0], box[2]
    if q[2] > w:
        return q
    nx = min(max(q[0], x), x + w - q[2])
    if abs(nx - q[0]) < WITHIN_FRAC * q[2]:
        return q
    out = q.copy()
    out[0] = nx
    return out


def _leading(q: np.ndarray, vel: np.ndarray, box: tuple[int, int, int, int], others: list[np.ndarray]) -> np.ndarray:
    """Predicted box ``q`` of a walker in a merge with people who stand still (their boxes
    ``others``) moved on to the blob's side they walk towards, when the blob
    reaches LEAD_FRAC of their width beyond every other's box there, and WITHIN_FRAC beyond
    theirs: that side of the blob is theirs, and a speed that fell short (learnt while they
    closed in on the others) would leave them behind it."""
    if vel[0] == 0.0:
        return q
    sign = 1.0 if vel[0] > 0 else -1.0

    def edge(b) -> float:  # the side walked towards, larger the further along it
        return b[0] + b[2] if sign > 0 else -b[0]

    far = edge(box)
    if far - edge(q) < WITHIN_FRAC * q[2] or any(far - edge(o) < LEAD_FRAC * q[2] for o in others):
        return q
    moved = q.copy()
    moved[0] += sign * (far - edge(q))
    return moved


def _widen(blob: Blob, box: np.ndarray, w: int, h: int) -> Blob:
    """``blob`` reported with ``box`` (clipped to the frame, joined with its own box); its mask
    keeps the pixels it has."""
    x, y, bw, bh = blob.box_xywh
    x0, y0 = max(0, min(int(round(box[0])), x)), max(0, min(int(round(box[1])), y))
    x1 = min(w, max(int(round(box[0] + box[2])), x + bw))
    y1 = min(h, max(int(round(box[1] + box[3])), y + bh))
    m = np.zeros((y1 - y0, x1 - x0), bool)
    m[y - y0:y - y0 + bh, x - x0:x - x0 + bw] = blob.mask
    return Blob((x0, y0, x1 - x0, y1 - y0), m, blob.score, blob.motion_frac)
