"""OpenCV's cascade XML ("new" format, as ``opencv_traincascade`` wrote it): write and read.

Stumps are written as ``internalNodes = "0 -1 featIdx threshold"`` with
``leafValues = "left right"`` (OpenCV: ``value < threshold`` goes left); features
carry only the rects used, renumbered in order of first use; floats are written
with 9 significant digits so that OpenCV's float32 reads back the same numbers.
Writes are atomic: a temporary file in the same directory, then a rename.
"""

from __future__ import annotations

import os
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from sarbot.victims.cascade.model import Cascade, Stage
from sarbot.victims.cascade.features import FeatureSet


def _f(x) -> str:
    return f"{float(np.float32(x)):.9g}"


def cascade_to_xml(cascade: Cascade) -> str:
    """The cascade as OpenCV cascade XML text (only used features, renumbered)."""
    c = cascade.compact()
    p = c.params
    out = ['<?xml version="1.0"?>', "<opencv_storage>", '<cascade type_id="opencv-cascade-classifier">',
           "  <stageType>BOOST</stageType>", "  <featureType>HAAR</featureType>",
           f"  <height>{c.height}</height>", f"  <width>{c.width}</width>", "  <stageParams>",
           f"    <boostType>{p.get('boost_type', 'GAB')}</boostType>",
           f"    <minHitRate>{_f(p.get('min_hit_rate', 0.995))}</minHitRate>",
           f"    <maxFalseAlarm>{_f(p.get('max_false_alarm', 0.5))}</maxFalseAlarm>",
           f"    <weightTrimRate>{_f(p.get('weight_trim_rate', 1.0))}</weightTrimRate>",
           "    <maxDepth>1</maxDepth>",
           f"    <maxWeakCount>{int(p.get('max_weak_count', max([len(s) for s in c.stages] or [1])))}</maxWeakCount></stageParams>",
           "  <featureParams>", "    <maxCatCount>0</maxCatCount>", "    <featSize>1</featSize>",
           f"    <mode>{c.mode}</mode></featureParams>", f"  <stageNum>{len(c.stages)}</stageNum>", "  <stages>"]
    for i, s in enumerate(c.stages):
        out += [f"    <!-- stage {i} -->", "    <_>", f"      <maxWeakCount>{len(s)}</maxWeakCount>",
                f"      <stageThreshold>{_f(s.stage_threshold)}</stageThreshold>", "      <weakClassifiers>"]
        for f, t, l, r in zip(s.feature, s.threshold, s.left, s.right):
            out += ["        <_>", f"          <internalNodes>0 -1 {int(f)} {_f(t)}</internalNodes>",
                    f"          <leafValues>{_f(l)} {_f(r)}</leafValues></_>"]
        out += ["      </weakClassifiers></_>"]
    out += ["  </stages>", "  <features>"]
    for k in range(len(c.features)):
        out += ["    <_>", "      <rects>"]
        for r in range(3):
            w = c.features.weights[k, r]
            if w == 0:
                continue
            x, y, ww, hh = (int(v) for v in c.features.rects[k, r])
            out.append(f"        <_>{x} {y} {ww} {hh} {_f(w)}</_>")
        out += ["      </rects>", f"      <tilted>{int(bool(c.features.tilted[k]))}</tilted></_>"]
    out += ["  </features>", "</cascade>", "</opencv_storage>", ""]
    return "\n".join(out)


def atomic_write_text(path: str | Path, text: str) -> None:
    """Write ``text`` to ``path`` via a temporary file in the same directory and a rename."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fp:
            fp.write(text)
            fp.flush()
            os.fsync(fp.fileno())
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # as an ordinary new file (mkstemp makes it private)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def write_cascade(cascade: Cascade, path: str | Path) -> None:
    """Write the cascade to ``path`` as OpenCV cascade XML, atomically."""
    atomic_write_text(path, cascade_to_xml(cascade))


class _Bad(Exception):
    """A malformed cascade element (turned into one ValueError naming the file)."""


def _nums(el: ET.Element | None, what: str) -> list[float]:
    if el is None or el.text is None:
        raise _Bad(f"missing <{what}>")
    try:
        vals = [float(v) for v in el.text.split()]
    except ValueError:
        raise _Bad(f"<{what}> holds {el.text.strip()[:40]!r}, not numbers") from None
    if not all(np.isfinite(vals)):
        raise _Bad(f"<{what}> holds a number that is not finite ({el.text.strip()[:40]!r})")
    return vals


def _find(el: ET.Element, tag: str) -> ET.Element:
    found = el.find(tag)
    if found is None:
        raise _Bad(f"missing <{tag}>")
    return found


def _int(el: ET.Element, tag: str) -> int:
    text = (el.findtext(tag) or "").strip()
    try:
        return int(text)
    except ValueError:
        raise _Bad(f"<{tag}> must be a whole number, got {text[:40]!r}") from None


def read_cascade(path: str | Path) -> Cascade:
    """Read an OpenCV new-format HAAR cascade of stumps (as written by :func:`write_cascade` or traincascade);
    ValueError naming the file when it is missing, not XML or not such a cascade."""
    from sarbot.victims.checks import input_file

    path = Path(path)
    input_file(path, "cascade XML", expected="an OpenCV cascade XML", missing=ValueError)
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as err:
        raise ValueError(f"cannot read cascade XML {path}: not XML ({err}); expected an OpenCV cascade XML") from None
    try:
        return _cascade_of(root, path)
    except _Bad as err:
        raise ValueError(f"cascade XML {path}: {err}; expected an OpenCV HAAR cascade of stumps") from None


def _cascade_of(root: ET.Element, path: Path) -> Cascade:
    c = root.find("cascade")
    if c is None:
        raise _Bad("no <cascade> element (old-format cascades are not supported)")
    if (c.findtext("featureType") or "").strip() != "HAAR":
        raise _Bad(f"featureType must be HAAR, got {c.findtext('featureType')!r}")
    width, height = _int(c, "width"), _int(c, "height")
    if not (1 <= width <= 1024 and 1 <= height <= 1024):
        raise _Bad(f"window {width} x {height} px")
    rects, weights, tilted = [], [], []
    for fe in _find(c, "features").findall("_"):
        rs = [_nums(r, "rects/_") for r in _find(fe, "rects").findall("_")]
        if not 2 <= len(rs) <= 3 or any(len(r) != 5 for r in rs):
            raise _Bad(f"a feature has {len(rs)} rects ({[len(r) for r in rs]} numbers), expected 2 or 3 of 5 numbers")
        while len(rs) < 3:
            rs.append([0, 0, 0, 0, 0.0])
        rects.append([r[:4] for r in rs])
        weights.append([r[4] for r in rs])
        tilted.append((fe.findtext("tilted") or "0").strip() not in ("0", ""))
    feats = FeatureSet(np.array(rects, np.int32).reshape(-1, 3, 4), np.array(weights, np.float32).reshape(-1, 3),
                       np.array(tilted, bool))
    stages = []
    for i, st in enumerate(_find(c, "stages").findall("_")):
        fi, th, le, ri = [], [], [], []
        for wc in _find(st, "weakClassifiers").findall("_"):
            nodes = _nums(wc.find("internalNodes"), "internalNodes")
            leaves = _nums(wc.find("leafValues"), "leafValues")
            if len(nodes) != 4 or len(leaves) != 2 or nodes[0] != 0 or nodes[1] != -1:
                raise _Bad(f"stage {i}: only stumps (one node, two leaves) are supported")
            if not 0 <= nodes[2] < len(feats):
                raise _Bad(f"stage {i}: feature {int(nodes[2])} of {len(feats)}")
            fi.append(int(nodes[2]))
            th.append(nodes[3])
            le.append(leaves[0])
            ri.append(leaves[1])
        if not fi:
            raise _Bad(f"stage {i} has no weak classifiers")
        stages.append(Stage(np.array(fi), np.array(th), np.array(le), np.array(ri), _nums(_find(st, "stageThreshold"), "stageThreshold")[0]))
    mode = (c.findtext("featureParams/mode") or "BASIC").strip()
    sp = c.find("stageParams")
    params = {}
    if sp is not None:
        for key, name in (("boostType", "boost_type"), ("minHitRate", "min_hit_rate"), ("maxFalseAlarm", "max_false_alarm")):
            if sp.findtext(key):
                params[name] = sp.findtext(key).strip()
    return Cascade(width, height, feats, stages, mode, params)
