"""Tracking and victim positions on exported drives (``sarbot eval tracking``).

Two passes: :func:`observe_drive` runs stereo and the detector once per frame and
keeps each detection as seen from the robot (base_link: forward, left, m) with its
range sigma; :func:`score_drive` places those in the map with one pose source and
runs the tracker, so the pose sources are compared on the same detections:

- ``fused``: the pose filter (wheel odometry predicts, GPS fix and compass correct;
  :class:`sarbot.navigation.localization.PoseFilter`), what the robot knows;
- ``gps``: each frame's GPS fix (the antenna offset taken off along the compass
  heading) and heading alone;
- ``truth``: the simulator's pose.
"""

from __future__ import annotations

import json
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

POSE_SOURCES = ("fused", "gps", "truth")


@dataclass
class DriveObservations:
    """One drive's per-frame detections in base_link and what the truth says was in view."""

    root: Path
    records: list[dict]
    observations: list[list[tuple[float, float, str, float]]]  # per frame: (forward m, left m, kind, sigma m)
    truth: dict = field(default_factory=dict)  # victims.json: datum and people
    seen: dict[int, int] = field(default_factory=dict)  # person -> frames with a usable box
    detected: dict[int, int] = field(default_factory=dict)  # person -> of those, frames with a detection on it (IoU ≥ 0.3)


MAX_MATCH_M = 20.0  # a match radius wider than this finds every victim with any report


def _num(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def _read_json(path: Path, what: str):
    if path.is_dir():
        raise ValueError(f"{path} is a folder, expected {what}")
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as err:
        raise ValueError(f"cannot read {path}: {err.strerror}; expected {what}") from None
    except UnicodeDecodeError:
        raise ValueError(f"{path} is not text; expected {what}") from None
    return text


def read_poses(root: Path, limit: int | None = None, size: tuple[int, int] | None = None,
               people: set | None = None) -> list[dict]:
    """The frame records of an export's poses.jsonl (first ``limit``), each checked, with one line naming the
    file and the line when one is malformed: a JSON object with ``frame`` (increasing), ``image`` (a file
    in the export), finite ``x``, ``y``, ``yaw`` (and GPS, heading, odometry
    where given) and ``boxes`` (person ids of ``people``; boxes x0 < x1, y0 < y1 inside the ``size`` image)."""
    path = root / "poses.jsonl"
    text = _read_json(path, "one JSON object per frame")
    out = []
    last = None
    for no, line in enumerate(text.splitlines(), 1):
        if not line.strip():
            continue
        try:
            rec = json.loads(line)
        except json.JSONDecodeError as e:
            raise ValueError(f"{path} line {no}: not JSON ({e})") from None
        if not isinstance(rec, dict):
            raise ValueError(f"{path} line {no}: expected a JSON object (a frame record), got {type(rec).__name__}")
        missing = [k for k in ("frame", "image", "x", "y", "yaw", "boxes") if k not in rec]
        if missing:
            raise ValueError(f"{path} line {no}: missing {', '.join(missing)}")
        _check_record(rec, path, no, root, size, people)
        if last is not None and rec["frame"] <= last:
            raise ValueError(f"{path} line {no}: frame {rec['frame']} after frame {last}; expected increasing frame numbers")
        last = rec["frame"]
        out.append(rec)
        if limit and len(out) == limit:
            break
    if not out:
        raise ValueError(f"{path} is empty (no frames); expected one JSON object per frame")
    return out


def _check_record(rec: dict, path: Path, no: int, root: Path, size, people) -> None:
    where = f"{path} line {no}"
    f = rec["frame"]
    if isinstance(f, bool) or not isinstance(f, int) or f < 0:
        raise ValueError(f"{where}: frame is {f!r}; expected a whole number >= 0")
    for k in ("x", "y", "yaw", "gps_east_m", "gps_north_m", "heading_rad", "odom_x", "odom_y", "odom_yaw"):
        if k in rec and not _num(rec[k]):
            raise ValueError(f"{where}: {k} is {rec[k]!r}; expected a finite number")
    if "stamp_ns" in rec and (isinstance(rec["stamp_ns"], bool) or not isinstance(rec["stamp_ns"], int)):
        raise ValueError(f"{where}: stamp_ns is {rec['stamp_ns']!r}; expected a whole number of nanoseconds")
    image = rec["image"]
    if not isinstance(image, str) or not image or Path(image).is_absolute() or ".." in Path(image).parts:
        raise ValueError(f"{where}: image is {image!r}; expected a path inside the export (e.g. images/000000.png)")
    boxes = rec["boxes"]
    if not isinstance(boxes, list):
        raise ValueError(f"{where}: boxes is {boxes!r}; expected a list")
    for b in boxes:
        if not isinstance(b, dict) or "box" not in b or "person" not in b or "truncated" not in b:
            raise ValueError(f"{where}: box {b!r}; expected an object with person, box and truncated")
        box = b["box"]
        if not (isinstance(box, list) and len(box) == 4 and all(_num(v) for v in box)):
            raise ValueError(f"{where}: box {box!r}; expected four finite numbers x0, y0, x1, y1 (px)")
        x0, y0, x1, y1 = box
        if not (x0 < x1 and y0 < y1):
            raise ValueError(f"{where}: box {box!r} is empty or inverted; expected x0 < x1 and y0 < y1")
        if size is not None and not (0 <= x0 and 0 <= y0 and x1 <= size[0] and y1 <= size[1]):
            raise ValueError(f"{where}: box {box!r} lies outside the {size[0]}x{size[1]} image")
        if not isinstance(b["truncated"], bool):
            raise ValueError(f"{where}: truncated is {b['truncated']!r}; expected true or false")
        if people is not None and b["person"] not in people:
            raise ValueError(f"{where}: a box of person {b['person']!r}, who is not in {root / 'victims.json'}")


def read_truth(root: Path) -> dict:
    """An export's victims.json, checked: a JSON object with a valid ``datum`` (lat_deg, lon_deg, alt_m) and
    ``people``, a list of objects with an ``id`` and finite ``east_m``, ``north_m``."""
    from sarbot.navigation.geodesy import LocalFrame

    path = root / "victims.json"
    text = _read_json(path, "the export's truth (datum and people)")
    try:
        truth = json.loads(text)
    except json.JSONDecodeError as e:
        raise ValueError(f"{path} is not JSON ({e})") from None
    if not isinstance(truth, dict):
        raise ValueError(f"{path}: expected a JSON object with datum and people, got {type(truth).__name__}")
    datum = truth.get("datum")
    if not isinstance(datum, dict) or not all(_num(datum.get(k)) for k in ("lat_deg", "lon_deg", "alt_m")):
        raise ValueError(f"{path}: datum is {datum!r}; expected an object with finite lat_deg, lon_deg, alt_m")
    try:
        LocalFrame(datum["lat_deg"], datum["lon_deg"], datum["alt_m"])
    except ValueError as err:
        raise ValueError(f"{path}: {err} (datum lat_deg, lon_deg)") from None
    people = truth.get("people")
    if not isinstance(people, list):
        raise ValueError(f"{path}: people is {people!r}; expected a list of people")
    for i, p in enumerate(people, 1):
        if not isinstance(p, dict) or "id" not in p:
            raise ValueError(f"{path}: person {i} of people is {p!r}; expected an object with an id")
        for k in ("east_m", "north_m"):
            if not _num(p.get(k)):
                raise ValueError(f"{path}: person {i} of people (id {p['id']!r}): {k} is {p.get(k)!r}; "
                                 "expected a finite number (m)")
    return truth


def check_drive(root: Path, limit: int | None = None):
    """Everything :func:`observe_drive` reads of one export, checked before any work: the folder, calib.yaml,
    victims.json, poses.jsonl (its first ``limit`` records) and the images they name. Returns
    (camera, records, truth)."""
    from sarbot.perception.camera import StereoCamera

    root = Path(root)
    if not root.is_dir():
        raise ValueError(f"drive {root} is not a directory; expected a 'sarbot sim export-victims' folder")
    cam = StereoCamera.from_yaml(root / "calib.yaml")
    truth = read_truth(root)
    records = read_poses(root, limit, cam.size, {p["id"] for p in truth["people"]})
    for no, rec in enumerate(records, 1):
        for p in (root / rec["image"], root / "right" / Path(rec["image"]).name):
            if not p.is_file():
                raise ValueError(f"{root / 'poses.jsonl'}: frame {rec['frame']}: {p}: no such file")
    return cam, records, truth


def check_options(match_m: float, limit: int | None, names: tuple[str, str] = ("match_m", "limit")) -> None:
    """``ValueError`` naming the option unless ``match_m`` is in (0, :data:`MAX_MATCH_M`] m and ``limit`` is
    None or >= 1."""
    if not 0.0 < match_m <= MAX_MATCH_M:
        raise ValueError(f"{names[0]} is {match_m:g}; expected a match radius more than 0 and at most {MAX_MATCH_M:g} m")
    if limit is not None and (isinstance(limit, bool) or not isinstance(limit, int) or limit < 1):
        raise ValueError(f"{names[1]} is {limit!r}; expected a number of frames >= 1")


def _check_out_dir(out: Path, flag: str = "--out") -> None:
    """``ValueError`` naming ``flag`` unless ``out`` is, or can be made as, a folder this process writes in."""
    import tempfile

    if out.exists() and not out.is_dir():
        raise ValueError(f"{flag} {out} is a file, expected a folder (or a name to create one)")
    anchor = out
    while not anchor.exists() and anchor.parent != anchor:
        anchor = anchor.parent
    if not anchor.is_dir():
        raise ValueError(f"{flag} {out}: {anchor} is a file, expected a folder")
    try:
        Path(tempfile.mkdtemp(prefix=".sarbot-probe-", dir=anchor)).rmdir()
    except OSError as err:
        raise ValueError(f"{flag} {out}: cannot write in {anchor} ({err.strerror}); expected a writable folder") from None


def observe_drive(det, root: Path, full_cfg, limit: int | None = None) -> DriveObservations:
    """Detections of every frame of one drive, in base_link (the slow pass: stereo and detector)."""
    import cv2

    from sarbot.perception.stereo_dataset import imread_quiet
    from sarbot.perception.traversability import TraversabilityEstimator
    from sarbot.victims.data import iou
    from sarbot.victims.track import robot_frame_observations

    cfg = full_cfg.victims
    cam, records, truth = check_drive(root, limit)
    est = TraversabilityEstimator(cam, full_cfg.traversability, full_cfg.stereo)
    out = DriveObservations(root, records, [], truth)
    for rec in out.records:
        left = imread_quiet(root / rec["image"], cv2.IMREAD_COLOR)
        right = imread_quiet(root / "right" / Path(rec["image"]).name, cv2.IMREAD_COLOR)
        if left is None or right is None:
            raise ValueError(f"{root}: frame {rec['frame']} has no readable left or right image")
        res = est.process(left, right)
        dets = det.detect(left, det.priors(res.line, cam, res.disparity) if cfg.stereo.guided else None)
        placed = robot_frame_observations(dets, res.disparity, res.line, cam, full_cfg.sim.camera_x_m, cfg.track)
        obs = [(f, l, d.kind, sigma) for d, f, l, sigma in placed]
        out.observations.append(obs)
        det_boxes = np.array([d.box for d in dets], np.float64).reshape(-1, 4)
        for b in rec["boxes"]:
            x0, y0, x1, y1 = b["box"]
            if not b["truncated"] and x1 - x0 >= cfg.train.min_box_width_px and y1 - y0 >= cfg.train.min_box_height_px:
                out.seen[b["person"]] = out.seen.get(b["person"], 0) + 1
                if len(det_boxes) and iou(det_boxes, [[x0, y0, x1 - x0, y1 - y0]]).max() >= 0.3:
                    out.detected[b["person"]] = out.detected.get(b["person"], 0) + 1
    return out


def robot_poses(records: list[dict], source: str, loc_cfg) -> list[tuple[float, float, float] | None]:
    """The base_link pose (east m, north m, yaw rad; map frame) of each frame from ``source``
    (:data:`POSE_SOURCES`); None where it is not known yet. Frames without odometry (``odom_*``:
    carried, not driven) restart the filter."""
    from sarbot.navigation.localization import PoseFilter, antenna_offset

    if source not in POSE_SOURCES:
        raise ValueError(f"pose source must be one of {', '.join(POSE_SOURCES)}, got {source!r}")
    if source == "truth":
        return [(r["x"], r["y"], r["yaw"]) for r in records]
    out: list = []
    filt = PoseFilter(loc_cfg)
    for r in records:
        if "gps_east_m" not in r or "heading_rad" not in r:
            raise ValueError(f"frame {r['frame']} has no GPS fix and heading (gps_east_m, gps_north_m, heading_rad)")
        e, n, h = r["gps_east_m"], r["gps_north_m"], r["heading_rad"]
        if source == "gps":
            ae, an = antenna_offset(loc_cfg.gps_antenna_m, h)
            out.append((e - ae, n - an, h))
            continue
        odom = (r["odom_x"], r["odom_y"], r["odom_yaw"]) if "odom_x" in r else None
        if odom is None:
            filt.reset()
        out.append(filt.step(odom, (e, n), h))
    return out


def score_drive(obs: DriveObservations, full_cfg, source: str, match_m: float = 2.0) -> dict:
    """Track one drive's observations placed with pose ``source``; compare the reports to the truth."""
    from sarbot.navigation.geodesy import LocalFrame
    from sarbot.victims.track import VictimTracker, robot_to_map

    cfg = full_cfg.victims
    truth = obs.truth
    frame = LocalFrame(truth["datum"]["lat_deg"], truth["datum"]["lon_deg"], truth["datum"]["alt_m"])
    tracker = VictimTracker.from_config(frame, cfg.track)
    poses = robot_poses(obs.records, source, full_cfg.navigation.localization)
    for rec, pose, frame_obs in zip(obs.records, poses, obs.observations):
        placed = [(*robot_to_map(f, l, pose), kind, sigma) for f, l, kind, sigma in frame_obs] if pose is not None else []
        tracker.update(rec["frame"], placed, rec.get("stamp_ns"))
    people = {p["id"]: p for p in truth["people"]}
    present = [pid for pid, c in obs.seen.items() if c >= cfg.track.k and pid in people and people[pid].get("victim", True)]
    reps = tracker.reports
    used: set[int] = set()
    errors, rows, by_kind = [], [], {}
    for pid in present:
        p = people[pid]
        dists = [(math.hypot(r.east_m - p["east_m"], r.north_m - p["north_m"]), i) for i, r in enumerate(reps) if i not in used]
        kk = by_kind.setdefault(p.get("kind", "?"), {"present": 0, "found": 0})
        kk["present"] += 1
        hit = bool(dists) and min(dists)[0] <= match_m
        if hit:
            dmin, i = min(dists)
            used.add(i)
            kk["found"] += 1
            errors.append(dmin)
        rows.append({"person": pid, "kind": p.get("kind", "?"), "frames_usable": obs.seen[pid],
                     "frames_detected": obs.detected.get(pid, 0), "found": hit, "error_m": round(dmin, 3) if hit else None})
    false = dup = responder = unscored = 0
    verdicts = {i: "found" for i in used}
    for i, r in enumerate(reps):
        if i in used:
            continue
        near = min(((math.hypot(r.east_m - p["east_m"], r.north_m - p["north_m"]), p) for p in people.values()),
                   key=lambda t: t[0], default=(1e9, None))
        if near[0] > match_m:
            false += 1
            verdicts[i] = "false"
        elif not near[1].get("victim", True):
            responder += 1
            verdicts[i] = "responder"
        elif near[1]["id"] in present:
            dup += 1  # a second report of a victim
            verdicts[i] = "duplicate"
        else:
            unscored += 1  # a victim never in usable view for k frames (too small, cut by the border)
            verdicts[i] = "victim not present"
    listed = [{"east_m": r.east_m, "north_m": r.north_m, "lat_deg": round(r.lat_deg, 8), "lon_deg": round(r.lon_deg, 8),
               "kind": r.kind, "frames_seen": r.sightings, "first_frame": tracker.track(r.victim_id).hits[0],
               "verdict": verdicts[i]}
              for i, r in enumerate(reps)]
    return {"dataset": obs.root.name, "frames": len(obs.records), "victims_present": len(present), "victims_found": len(used),
            "false_reports": false, "duplicate_reports": dup, "responder_reports": responder,
            "reports_of_victims_not_present": unscored, "reports": len(reps), "victims": rows,
            "victim_reports": listed, "by_kind": by_kind, "_errors": errors,
            "_path": [(p[0], p[1]) for p in poses if p is not None], "_true_path": [(r["x"], r["y"]) for r in obs.records],
            "_people": truth["people"], "_pose": source}


_SUMS = ("victims_present", "victims_found", "false_reports", "duplicate_reports", "responder_reports",
         "reports_of_victims_not_present", "frames", "reports")


def _total(per: list[dict], match_m: float) -> dict:
    tot = {k: sum(d[k] for d in per) for k in _SUMS}
    errs = [e for d in per for e in d["_errors"]]
    by_kind: dict = {}
    for d in per:
        for k, v in d["by_kind"].items():
            b = by_kind.setdefault(k, {"present": 0, "found": 0})
            b["present"] += v["present"]
            b["found"] += v["found"]
    tot["by_kind"] = by_kind
    tot["position_error_m"] = round(float(np.mean(errs)), 3) if errs else None
    tot["found_share"] = round(tot["victims_found"] / tot["victims_present"], 4) if tot["victims_present"] else None
    tot["match_radius_m"] = match_m
    return tot


def track_eval(det, datasets: list[Path], full_cfg, match_m: float = 2.0, limit: int | None = None, log=None,
               poses: tuple[str, ...] = ("fused",), true_pose: bool = False, out_dir: Path | None = None) -> dict:
    """Run detector, stereo positions and the tracker over exported drives; compare reports to the truth.

    A victim (``victim: true`` in victims.json: lying, curled, covered people) is
    *present* when at least ``k`` frames hold a usable box of them (not cut by the
    border, not smaller than the training minimum); *found* when a report lies
    within ``match_m`` of their true position; a report near no person is a
    *false report*; one near a victim already found a *duplicate report*; one near a
    standing responder a *responder report*; one near a victim never in usable view
    for ``k`` frames is counted apart. ``position_error_m`` is the mean distance of
    the matched reports (horizontal, ENU).

    ``poses`` names the pose sources (:data:`POSE_SOURCES`); the first gives the
    top-level figures, each one's totals are under ``by_pose`` (``true_pose`` = only
    ``truth``). Per-dataset rows (``datasets``) are the first source's, with each report
    (``victim_reports``: ENU, lat/lon, verdict). With ``out_dir`` a map of each drive is
    written there (``DRIVE_map.png``: paths, people, reports; the first source's).
    """
    poses = ("truth",) if true_pose else tuple(poses)
    if not poses or any(p not in POSE_SOURCES for p in poses):
        raise ValueError(f"pose sources must be among {', '.join(POSE_SOURCES)}, got {poses!r}")
    check_options(match_m, limit, ("--match-m", "--limit"))
    if out_dir is not None:
        _check_out_dir(Path(out_dir))
    datasets = [Path(d) for d in datasets]
    for root in datasets:  # every drive checked before the first is run
        check_drive(root, limit)
    scored: dict[str, list[dict]] = {p: [] for p in poses}
    maps = []
    for root in datasets:
        obs = observe_drive(det, root, full_cfg, limit)
        for p in poses:
            scored[p].append(score_drive(obs, full_cfg, p, match_m))
        d = scored[poses[0]][-1]
        maps.append((d, root))
        print(f"{root.name}: {d['victims_found']}/{d['victims_present']} found, {d['false_reports']} false reports, "
              f"{d['reports']} reports ({poses[0]} pose)", file=log or sys.stderr)
    if out_dir is not None:  # the maps once every drive was scored: a failed run leaves none
        from sarbot.victims.maps import draw_drive_map

        for d, root in maps:
            draw_drive_map(d, Path(out_dir) / f"{root.name}_map.png", match_m)
    out = _total(scored[poses[0]], match_m)
    out["pose"] = poses[0]
    out["by_pose"] = {p: _total(scored[p], match_m) for p in poses}
    out["datasets"] = [{k: v for k, v in d.items() if not k.startswith("_")} for d in scored[poses[0]]]  # drawn, not listed
    return out
