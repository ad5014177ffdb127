"""A real dataset made fit for training (``sarbot victims prepare``): augmented copies undone, a split by video.

Roboflow exports hold several augmented copies of each frame (named ``NAME_jpg.rf.HASH.jpg``: the
copies of one frame share ``NAME`` before ``.rf.``); some copies are turned by 90° or 180° (a robot's
camera never is), some mirrored, grey, tilted or sheared. :func:`prepare` keeps one upright copy of
each frame, or, when none is upright, turns one back (its boxes with it).

Which way up a copy is (:func:`orient_frame`) is found from the images, not by hand. Each copy is
shrunk to 32 × 32 grey (contrast-normalised) and turned each of the four ways; a turn that makes
it match (normalised cross-correlation ≥ :data:`NEAR`, mirrored or not) an upright image of the
same source (``valid``: the frames of the same videos that were not augmented) is its way up
(``reference``). A copy without such a near-duplicate whose people standing or sitting all have
boxes :data:`TALL` times taller than wide is upright (``boxes``: a half turn is rare, and the boxes cannot tell it).
The others take the turn that makes them match one of the frame's copies whose way up is known
(``copies``; a quarter turn when those people's boxes are all wider than tall); a frame with none
known takes the best match with the reference (``unsure``).

Frames of one video are near-duplicates; names carry a video family and frame number
(``frame_1008``, ``rgb_0074``, ``not-fallen12``). :func:`segments` orders each family's frames
(the training frames and the validation set's together) by number and starts a new video where
no frame of the :data:`BRIDGE` before looks like one of the :data:`BRIDGE` after (correlation <
:data:`SAME_VIDEO`, mirrored or not, numbers at most :data:`BRIDGE_GAP` apart: a fall moves fast, and some videos show every fifth frame
zoomed in, so neighbours alone would cut a video into pieces) or the numbers jump by more than
:data:`MAX_GAP`. Whole videos can be held out of training
(``holdout``: number ranges per family); the validation frames whose video has no training
frame make the held-out-by-video validation subset. Other whole videos can be split off
(``split_off``) into a training-side validation set of their own (``train-val``).
"""

from __future__ import annotations

import json
import os
import re
import shutil
import tempfile
from collections import Counter, defaultdict
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np


NEAR = 0.8  # a copy this correlated with an upright image (turned, mirrored or not) is a near-duplicate of it
SAME_VIDEO = 0.8  # neighbouring frames at least this correlated belong to one video
MAX_GAP = 100  # frame numbers further apart start a new video
BRIDGE = 3  # frames on each side of a place a video may end there that are compared across it
BRIDGE_GAP = 10  # ... if their numbers are at most this far apart
LINKED = 0.6  # copies of one frame this correlated (one turned) are taken as turned versions of each other
PRIOR_UPRIGHT = 0.3  # a copy is more often upright than turned, and seldom upside down (Roboflow's turns)
TALL = 1.5  # boxes of people standing or sitting this many times taller than wide: an upright image (on
# fall_action_valid, upright: 165/165 standing boxes, 86 % of the sitting ones; a sitting person turned
# by a quarter turn can still be 1.3 times taller than wide)
THUMB = 32
NAME_RE = re.compile(r"^(?P<family>.*?[^\d])(?P<number>\d+)(?:[_.](?:jpe?g|png|bmp))?$", re.IGNORECASE)
HOLDOUT_FORMAT = "FAMILY:FIRST-LAST[,FAMILY:FIRST-LAST...] (e.g. frame:1000-1499; families as the names start: frame, rgb, not-fallen)"


def base_name(name: str) -> str:
    """The frame a file is a copy of: its name before ``.rf.`` (Roboflow's), else its stem."""
    return name.split(".rf.")[0] if ".rf." in name else Path(name).stem


def frame_key(base: str) -> tuple[str, int] | None:
    """(video family, frame number) of a frame's name (``frame_1008_jpg`` → ``("frame", 1008)``), or None."""
    m = NAME_RE.match(base)
    if not m:
        return None
    return m.group("family").rstrip("_-. ") or m.group("family"), int(m.group("number"))


def thumb(img: np.ndarray) -> np.ndarray:
    """A 32 × 32 grey float32 picture of an image (BGR or grey)."""
    g = cv2.cvtColor(img, cv2.COLOR_BGR2GRAY) if img.ndim == 3 else img
    return cv2.resize(g, (THUMB, THUMB), interpolation=cv2.INTER_AREA).astype(np.float32)


def _unit(a: np.ndarray) -> np.ndarray:
    v = a.reshape(len(a), -1).astype(np.float64)
    v = v - v.mean(1, keepdims=True)
    return v / (np.linalg.norm(v, axis=1, keepdims=True) + 1e-9)


def similarity(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Correlation (n, m) of thumbnails ``a`` (n, 32, 32) with ``b`` (m, 32, 32), mirrored or not (the better)."""
    ua = _unit(a)
    return np.maximum(ua @ _unit(b).T, ua @ _unit(b[:, :, ::-1]).T)


def turned(t: np.ndarray, k: int) -> np.ndarray:
    """Thumbnail(s) (..., 32, 32) turned k quarter turns counter-clockwise (``np.rot90``)."""
    return np.rot90(t, k, axes=(-2, -1))


@dataclass(frozen=True)
class Orientation:
    """A copy's way up: ``k`` quarter turns counter-clockwise make it upright; ``score`` its best
    correlation with an upright reference (turned so); ``how``: reference, boxes, copies or unsure."""

    k: int
    score: float
    how: str


class Reference:
    """Upright images of the same source as thumbnails, normalised once (as they are and mirrored)."""

    def __init__(self, thumbs: np.ndarray):
        self.unit, self.mirrored = _unit(thumbs), _unit(thumbs[:, :, ::-1])

    def best(self, thumbs: np.ndarray) -> np.ndarray:
        """Each thumbnail's best correlation with any reference image, mirrored or not."""
        u = _unit(thumbs)
        return np.maximum((u @ self.unit.T).max(1), (u @ self.mirrored.T).max(1))


def _box_evidence(aspects: list[float], k: int) -> float:
    """How well upright people's boxes (height / width in the copy) fit a turn by ``k``: +1 each when
    :data:`TALL` times taller than wide after it, +0.4 when taller, −0.4 when wider, −1 when that much wider (mean)."""
    if not aspects:
        return 0.0
    out = []
    for a in aspects:
        a = a if k % 2 == 0 else 1.0 / a
        out.append(1.0 if a >= TALL else 0.4 if a >= 1.0 else -1.0 if a <= 1.0 / TALL else -0.4)
    return float(np.mean(out))


def orient_frame(thumbs: np.ndarray, reference: Reference | None, aspects: list[list[float]]) -> list[Orientation]:
    """The way up of each copy of one frame (see the module doc). ``thumbs`` (n, 32, 32) of the copies,
    ``reference`` upright images of the same source or None, ``aspects[i]``: height / width of the
    boxes of copy i's people standing or sitting."""
    n = len(thumbs)
    s = np.zeros((n, 4))
    if reference is not None:
        for k in range(4):
            s[:, k] = reference.best(turned(thumbs, k))
    near = s.max(1) >= NEAR
    ev = np.zeros((n, 4))  # each copy's own evidence for each turn
    for i in range(n):
        for k in range(4):
            ev[i, k] = (4.0 if near[i] and k == int(s[i].argmax()) else 0.0) + _box_evidence(aspects[i], k) \
                + {0: PRIOR_UPRIGHT, 2: -PRIOR_UPRIGHT}.get(k, 0.0)
    # relative turns: turned(copy i, rel[i, j]) looks like copy j
    sim = np.stack([similarity(turned(thumbs, k), thumbs) for k in range(4)])  # (4, n, n)
    rel, rsim = sim.argmax(0), sim.max(0)
    linked = rsim >= LINKED
    hub = int(np.argmax(linked.sum(1)))
    group = [i for i in range(n) if linked[i, hub]]
    k_hub = max(range(4), key=lambda k0: sum(ev[i, (rel[i, hub] + k0) % 4] for i in group))
    out = []
    for i in range(n):
        k = int((rel[i, hub] + k_hub) % 4) if i in group else int(ev[i].argmax())
        how = "reference" if near[i] else "boxes" if aspects[i] else \
            "copies" if i in group and any(near[j] or aspects[j] for j in group) else "unsure"
        out.append(Orientation(k, float(s[i, k]), how))
    return out


def turn_labels(rows: list[tuple[int, float, float, float, float]], k: int) -> list[tuple[int, float, float, float, float]]:
    """YOLO rows (class, cx, cy, w, h) of an image turned k quarter turns counter-clockwise."""
    out = []
    for c, cx, cy, w, h in rows:
        for _ in range(k % 4):
            cx, cy, w, h = cy, 1.0 - cx, h, w
        out.append((c, cx, cy, w, h))
    return out


def _read_rows(path: Path) -> list[tuple[int, float, float, float, float]]:
    if not path.exists():
        return []
    rows = []
    for line in path.read_text(encoding="utf-8-sig").splitlines():
        p = line.split()
        if len(p) == 5:
            rows.append((int(p[0]), *map(float, p[1:])))
    return rows


def _write_rows(path: Path, rows) -> None:
    path.write_text("".join(f"{c} {cx:.6f} {cy:.6f} {w:.6f} {h:.6f}\n" for c, cx, cy, w, h in rows))


def _grey(img: np.ndarray) -> bool:
    """Whether a colour image is grey (channels alike)."""
    small = cv2.resize(img, (64, 64), interpolation=cv2.INTER_AREA).astype(np.int16)
    return float(np.abs(small[..., 0] - small[..., 1]).mean() + np.abs(small[..., 1] - small[..., 2]).mean()) < 3.0


def parse_holdout(text: str | None, flag: str = "--holdout") -> dict[str, list[tuple[int, int]]]:
    """``FAMILY:FIRST-LAST,...`` (:data:`HOLDOUT_FORMAT`) as ranges per family."""
    out: dict[str, list[tuple[int, int]]] = defaultdict(list)
    if not text:
        return out
    for item in text.split(","):
        m = re.fullmatch(r"\s*([^:\s]+)\s*:\s*(\d+)\s*(?:-\s*(\d+))?\s*", item)
        if not m:
            raise ValueError(f"{flag}: {item.strip()!r}; expected {HOLDOUT_FORMAT}")
        lo, hi = int(m.group(2)), int(m.group(3) or m.group(2))
        if hi < lo:
            raise ValueError(f"{flag}: {item.strip()!r} ends before it starts; expected {HOLDOUT_FORMAT}")
        out[m.group(1)].append((lo, hi))
    return out


@dataclass
class Frame:
    """One frame: its name, video family and number, and where it comes from (``train`` or ``valid``)."""

    base: str
    split: str
    key: tuple[str, int] | None
    thumb: np.ndarray  # upright
    video: str = ""


def segments(frames: list[Frame]) -> list[dict]:
    """Group frames into videos (see the module doc), setting each frame's ``video``; one dict per video:
    family, first and last number, frames from training and from validation."""
    fam = defaultdict(list)
    for f in frames:
        fam[f.key[0] if f.key else f"({f.base})"].append(f)
    out = []
    for family, fs in sorted(fam.items()):
        fs.sort(key=lambda f: f.key[1] if f.key else 0)
        th = np.stack([f.thumb for f in fs])
        start = 0
        for i in range(1, len(fs) + 1):
            new = i == len(fs) or fs[i].key is None or fs[i - 1].key is None \
                or fs[i].key[1] - fs[i - 1].key[1] > MAX_GAP or not _bridged(fs, th, i)
            if new:
                part = fs[start:i]
                lo, hi = (part[0].key[1], part[-1].key[1]) if part[0].key else (None, None)
                name = f"{family}:{lo}-{hi}" if lo is not None else family
                for f in part:
                    f.video = name
                out.append({"video": name, "family": family, "first": lo, "last": hi,
                            "train": sum(f.split == "train" for f in part), "valid": sum(f.split == "valid" for f in part)})
                start = i
    return out


def _bridged(fs: list[Frame], th: np.ndarray, i: int) -> bool:
    """Whether a frame of the :data:`BRIDGE` before position ``i`` looks like one of the :data:`BRIDGE` from it
    on (correlation ≥ :data:`SAME_VIDEO`; numbers at most :data:`BRIDGE_GAP` apart, or :data:`MAX_GAP` for the
    two neighbours): one video across ``i``."""
    lo, hi = max(0, i - BRIDGE), min(len(fs), i + BRIDGE)
    sim = similarity(th[lo:i], th[i:hi])
    gaps = np.array([[fs[b].key[1] - fs[a].key[1] for b in range(i, hi)] for a in range(lo, i)])
    reach = np.full(gaps.shape, BRIDGE_GAP)
    reach[-1, 0] = MAX_GAP  # the two neighbours themselves
    return bool(np.any((sim >= SAME_VIDEO) & (gaps <= reach)))


def prepare(dataset: Path, out: Path, valid: Path | None = None, upright_classes: set[int] = frozenset(),
            drop_rotated: bool = False, holdout: dict[str, list[tuple[int, int]]] | None = None,
            overwrite: bool = False, log=None, split_off: dict[str, list[tuple[int, int]]] | None = None) -> dict:
    """Write ``out``/``train`` (one upright copy per frame of ``dataset``, YOLO), with ``valid`` also
    ``out``/``valid-shared`` and ``out``/``valid-heldout`` (its frames whose video has / has no
    frame in ``out``/``train``), and ``out``/``split.json`` (the videos, which frames went where,
    how each frame's way up was found). ``upright_classes``: class ids of people standing or sitting
    (their boxes are taller than wide in an upright image: a clue). Frames of ``holdout`` videos are
    left out of training; the training frames of ``split_off`` videos (same form; not held out) go to
    ``out``/``train-val`` instead of ``train``, a set of whole videos for choosing thresholds on. The
    whole of ``out`` is written under a temporary name beside it, then renamed. Returns the summary."""
    from sarbot.victims.data import check_yolo_dataset

    layout = check_yolo_dataset(dataset, headers=False)
    vlayout = check_yolo_dataset(valid, headers=False) if valid is not None else None
    holdout, split_off = holdout or {}, split_off or {}
    ref = ref_names = None
    if vlayout is not None:
        ref_names = [p for p in vlayout.images]
        ref = np.stack([thumb(_read(p)) for p in ref_names])
    refs = Reference(ref) if ref is not None else None
    groups = defaultdict(list)
    for p in layout.images:
        groups[base_name(p.name)].append(p)
    families = {k[0] for k in map(frame_key, groups) if k}
    for flag, ranges in (("--holdout", holdout), ("--split-off", split_off)):
        unknown = [f for f in ranges if f not in families]
        if unknown:
            raise ValueError(f"{flag}: no video family {unknown[0]!r} in {dataset}; its families: "
                             f"{', '.join(sorted(families)) or '(none: no names with frame numbers)'}")
    out = Path(out)
    if out.exists() and not overwrite:
        raise ValueError(f"--out {out}: already exists; expected a new folder, or --overwrite to replace it")
    if log:
        print(f"{len(layout.images)} images, {len(groups)} frames in {dataset}", file=log, flush=True)
    chosen, hows, stats = {}, Counter(), Counter()
    for no, (base, paths) in enumerate(sorted(groups.items()), 1):
        imgs = [_read(p) for p in paths]
        rows = [_read_rows(dataset / "labels" / f"{p.stem}.txt") for p in paths]
        aspects = [[h / w for c, _, _, w, h in r if c in upright_classes and w > 0] for r in rows]
        ors = orient_frame(np.stack([thumb(i) for i in imgs]), refs, aspects)
        for o in ors:
            hows[o.how] += 1
        upright = [i for i, o in enumerate(ors) if o.k == 0]
        if upright:
            i = max(upright, key=lambda q: (not _grey(imgs[q]), ors[q].score))
            stats["upright"] += 1
        elif drop_rotated:
            stats["dropped_no_upright_copy"] += 1
            continue
        else:
            i = max(range(len(paths)), key=lambda q: (not _grey(imgs[q]), ors[q].score))
            stats["turned_back"] += 1
        chosen[base] = (paths[i], ors[i], rows[i], thumb(np.rot90(imgs[i], ors[i].k)))  # the image is read again to write it
        if log and no % 200 == 0:
            print(f"prepare {no}/{len(groups)} frames", file=log, flush=True)
    frames = [Frame(b, "train", frame_key(b), c[3]) for b, c in chosen.items()]
    vframes = []
    if vlayout is not None:
        vframes = [Frame(base_name(p.name), "valid", frame_key(base_name(p.name)), ref[i]) for i, p in enumerate(ref_names)]
    videos = segments(frames + vframes)
    def touching(ranges):
        return {v["video"] for v in videos if v["first"] is not None and any(
            lo <= v["last"] and v["first"] <= hi for lo, hi in ranges.get(v["family"], []))}

    held = touching(holdout)
    apart = touching(split_off) - held
    train_videos = {f.video for f in frames if f.video not in held and f.video not in apart}
    for v in videos:
        v["held_out"] = v["video"] in held
        v["split_off"] = v["video"] in apart
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.", suffix=".tmp", dir=out.parent))
    try:
        names = (dataset / "classes.txt").read_text() if (dataset / "classes.txt").exists() else ""
        tr = _yolo_dir(tmp / "train", names)
        tv = _yolo_dir(tmp / "train-val", names) if split_off else None
        n_train = 0
        for f in frames:
            if f.video in held:
                stats["train_frames_held_out"] += 1
                continue
            to = tv if f.video in apart else tr
            path, o, rows, _ = chosen[f.base]
            if o.k == 0:
                shutil.copyfile(path, to / "images" / path.name)
            else:
                ok, data = cv2.imencode(path.suffix.lower() if path.suffix.lower() in (".png", ".jpg", ".jpeg") else ".png",
                                        np.ascontiguousarray(np.rot90(_read(path), o.k)), [cv2.IMWRITE_JPEG_QUALITY, 95])
                (to / "images" / path.name).write_bytes(data.tobytes())
            _write_rows(to / "labels" / f"{path.stem}.txt", turn_labels(rows, o.k))
            if to is tv:
                stats["train_val_frames"] += 1
            else:
                n_train += 1
        shared, heldout = [], []
        if vlayout is not None:
            vnames = (valid / "classes.txt").read_text() if (valid / "classes.txt").exists() else names
            dirs = {"valid-shared": _yolo_dir(tmp / "valid-shared", vnames), "valid-heldout": _yolo_dir(tmp / "valid-heldout", vnames)}
            for f, p in zip(vframes, ref_names, strict=True):
                which = "valid-shared" if f.video in train_videos else "valid-heldout"
                (shared if which == "valid-shared" else heldout).append(p.name)
                shutil.copyfile(p, dirs[which] / "images" / p.name)
                lab = valid / "labels" / f"{p.stem}.txt"
                if lab.exists():
                    shutil.copyfile(lab, dirs[which] / "labels" / lab.name)
                else:
                    (dirs[which] / "labels" / f"{p.stem}.txt").write_text("")
        summary = {"dataset": str(dataset), "valid": str(valid) if valid else None, "images": len(layout.images),
                   "frames": len(groups), "train_frames": n_train, **{k: int(v) for k, v in stats.items()},
                   "way_up_found_by": dict(hows), "videos": len(videos), "held_out_videos": sorted(held),
                   "split_off_videos": sorted(apart),
                   "valid_shared": len(shared), "valid_heldout": len(heldout)}
        split = {**summary, "rules": {"near": NEAR, "same_video": SAME_VIDEO, "max_gap": MAX_GAP},
                 "video_list": videos,
                 "frames_by_video": {v["video"]: sorted(f.base for f in frames + vframes if f.video == v["video"]) for v in videos},
                 "turned_back": sorted(f"{chosen[b][0].name} k={chosen[b][1].k}" for b in chosen if chosen[b][1].k),
                 "valid_heldout_images": sorted(heldout), "valid_shared_images": sorted(shared)}
        (tmp / "split.json").write_text(json.dumps(split, indent=1))
        os.chmod(tmp, 0o755)
        if out.exists():
            old = Path(tempfile.mkdtemp(prefix=f".{out.name}.", suffix=".old", dir=out.parent))
            os.replace(out, old / out.name)
            os.replace(tmp, out)
            shutil.rmtree(old, ignore_errors=True)
        else:
            os.replace(tmp, out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return summary


def _yolo_dir(d: Path, classes: str) -> Path:
    (d / "images").mkdir(parents=True)
    (d / "labels").mkdir()
    if classes:
        (d / "classes.txt").write_text(classes if classes.endswith("\n") else classes + "\n")
    return d


def _read(p: Path) -> np.ndarray:
    from sarbot.victims.checks import read_image

    return read_image(p, "image")
