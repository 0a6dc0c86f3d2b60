"""Read and write cascades in OpenCV's XML format (``cv2.CascadeClassifier`` loads them).

Layout as ``opencv_traincascade`` writes it: ``<cascade type_id="opencv-cascade-classifier">``
with stageType BOOST, featureType HAAR, height, width, stageParams, featureParams, stageNum,
stages (each: maxWeakCount, stageThreshold, weakClassifiers with ``internalNodes`` =
"left right featureIdx threshold" and ``leafValues`` = "left right") and features (rects
"x y w h weight", tilted). Floats are written with 9 significant digits, which round-trips float32.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from thermscout.cascade.errors import CascadeError, SourceError
from thermscout.cascade.features import HaarFeatures
from thermscout.cascade.model import Cascade, Stage


def _f(v: float) -> str:
    return format(float(np.float32(v)), ".9g")


def _sub(parent: ET.Element, tag: str, text: str | None = None) -> ET.Element:
    el = ET.SubElement(parent, tag)
    if text is not None:
        el.text = text
    return el


def to_xml(cascade: Cascade, *, comment: str | None = None) -> str:
    root = ET.Element("opencv_storage")
    if comment:
        root.append(ET.Comment(f" {comment} "))
    c = ET.SubElement(root, "cascade", {"type_id": "opencv-cascade-classifier"})
    _sub(c, "stageType", "BOOST")
    _sub(c, "featureType", "HAAR")
    _sub(c, "height", str(cascade.height))
    _sub(c, "width", str(cascade.width))
    p = cascade.params
    sp = _sub(c, "stageParams")
    _sub(sp, "boostType", str(p.get("boostType", "GAB")))
    _sub(sp, "minHitRate", _f(p.get("minHitRate", 0.995)))
    _sub(sp, "maxFalseAlarm", _f(p.get("maxFalseAlarm", 0.5)))
    _sub(sp, "weightTrimRate", _f(p.get("weightTrimRate", 0.95)))
    _sub(sp, "maxDepth", str(p.get("maxDepth", 1)))
    _sub(sp, "maxWeakCount", str(max(len(s) for s in cascade.stages)))
    fp = _sub(c, "featureParams")
    _sub(fp, "maxCatCount", "0")
    _sub(fp, "featSize", "1")
    _sub(fp, "mode", str(p.get("mode", "BASIC")))
    _sub(c, "stageNum", str(len(cascade.stages)))
    stages = _sub(c, "stages")
    for i, s in enumerate(cascade.stages):
        stages.append(ET.Comment(f" stage {i} "))
        st = _sub(stages, "_")
        _sub(st, "maxWeakCount", str(len(s)))
        _sub(st, "stageThreshold", _f(s.stage_threshold))
        wcs = _sub(st, "weakClassifiers")
        for k in range(len(s)):
            wc = _sub(wcs, "_")
            _sub(wc, "internalNodes", f"0 -1 {int(s.feature[k])} {_f(s.threshold[k])}")
            _sub(wc, "leafValues", f"{_f(s.left[k])} {_f(s.right[k])}")
    feats = _sub(c, "features")
    for f in range(len(cascade.features)):
        fe = _sub(feats, "_")
        rects = _sub(fe, "rects")
        for r in range(3):
            wt = float(cascade.features.weights[f, r])
            if wt == 0.0:
                continue
            x, y, w, h = (int(v) for v in cascade.features.rects[f, r])
            _sub(rects, "_", f"{x} {y} {w} {h} {_f(wt)}")
        _sub(fe, "tilted", "0")
    ET.indent(root, space="  ")
    return '<?xml version="1.0"?>\n' + ET.tostring(root, encoding="unicode") + "\n"


def write_cascade(cascade: Cascade, path: str | Path, *, comment: str | None = None) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(to_xml(cascade, comment=comment), encoding="utf-8")
    return path


def _nums(el: ET.Element | None, what: str) -> list[float]:
    if el is None or el.text is None:
        raise CascadeError(f"cascade XML lacks {what}")
    return [float(t) for t in el.text.split()]


def read_cascade(path: str | Path) -> Cascade:
    """Load a BOOST/HAAR stump cascade written by thermscout or ``opencv_traincascade``."""
    path = Path(path)
    try:
        tree = ET.parse(path)
    except OSError as err:
        raise SourceError(f"cannot read cascade {path}: {err}") from err
    except ET.ParseError as err:
        raise CascadeError(f"{path} is not valid XML: {err}") from err
    c = tree.getroot().find("cascade")
    if c is None:
        raise CascadeError(f"{path} has no <cascade> (old-format cascades are not supported)")
    for tag, want in (("stageType", "BOOST"), ("featureType", "HAAR")):
        got = (c.findtext(tag) or "").strip()
        if got != want:
            raise CascadeError(f"{path}: {tag} must be {want}, got {got or 'nothing'}")
    width, height = int(c.findtext("width") or 0), int(c.findtext("height") or 0)
    stages = []
    for st in c.find("stages") or []:
        if st.tag != "_":
            continue
        feat, thr, left, right = [], [], [], []
        for wc in st.find("weakClassifiers") or []:
            nodes = _nums(wc.find("internalNodes"), "internalNodes")
            leaves = _nums(wc.find("leafValues"), "leafValues")
            if len(nodes) != 4 or len(leaves) != 2:
                raise CascadeError(f"{path}: only depth-1 stumps are supported")
            feat.append(int(nodes[2]))
            thr.append(nodes[3])
            left.append(leaves[0])
            right.append(leaves[1])
        stages.append(
            Stage(
                np.array(feat, dtype=np.int64),
                np.array(thr, dtype=np.float32),
                np.array(left, dtype=np.float32),
                np.array(right, dtype=np.float32),
                float(np.float32(float(st.findtext("stageThreshold") or "nan"))),
            )
        )
    rects = np.zeros((0, 3, 4), dtype=np.int32)
    weights = np.zeros((0, 3), dtype=np.float32)
    rl, wl = [], []
    for fe in c.find("features") or []:
        if (fe.findtext("tilted") or "0").strip() not in ("0", ""):
            raise CascadeError(f"{path}: tilted features are not supported")
        r = np.zeros((3, 4), dtype=np.int32)
        w = np.zeros(3, dtype=np.float32)
        for i, re_ in enumerate(fe.find("rects") or []):
            vals = _nums(re_, "rect")
            r[i] = vals[:4]
            w[i] = vals[4]
        rl.append(r)
        wl.append(w)
    if rl:
        rects, weights = np.stack(rl), np.stack(wl)
    if not stages or width < 3 or height < 3:
        raise CascadeError(f"{path}: cascade has no stages or no window size")
    n_feat = len(rects)
    if any(len(s) and int(s.feature.max()) >= n_feat for s in stages):
        raise CascadeError(f"{path}: a stump refers to a feature that is not listed")
    params = {}
    sp = c.find("stageParams")
    if sp is not None:
        for el in sp:
            params[el.tag] = el.text.strip() if el.text else ""
    return Cascade(width, height, HaarFeatures(rects, weights), tuple(stages), params)
