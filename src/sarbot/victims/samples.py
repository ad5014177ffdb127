"""Training samples of the learned second looks (:mod:`sarbot.victims.learned`), collected by running the detector's stages on datasets.

Verifier (:mod:`~sarbot.victims.learned.verify`): HOG + colour features of the lying cascade's merged windows, or of the
network's victim boxes, labelled against the datasets' people (:func:`verifier_samples`, one
dataset per worker process; :func:`collect_verifier_samples` with an NPZ cache). Box head
(:mod:`~sarbot.victims.learned.roi`): full-resolution crops at the network's boxes (:func:`box_head_samples`, cached).
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import numpy as np

from sarbot.victims.checks import load_npz


def verifier_samples(job):
    """One dataset's verifier samples (a worker process: its stages are built here).

    ``job``: (dataset root, config path, cascade XML or None, cascade stages, min neighbours,
    stereo-guided, HOG patch (w, h), context, classes (comma-separated or None), network ONNX or
    None, the heat network boxes start at, whether the cascade is the person cascade). Returns
    (root, features, labels, box targets, counts)."""
    from sarbot.config import load_config
    from sarbot.victims.formats import load_dataset
    from sarbot.victims.detect import VictimDetector
    from sarbot.victims.detect.priors import dataset_priors
    from sarbot.victims.detect.stages import LyingCascade, Network, PersonCascade
    from sarbot.victims.learned.verify import VerifierSpec, candidate_samples

    root, config, cascade, stages, min_neighbors, stereo, patch, context, classes, network, sample_threshold, person = job
    full = load_config(config)
    cfg = full.victims
    if network:  # the network's boxes, unverified
        source = Network(cfg.network.model_copy(update={"model": network}))
    else:
        kind = PersonCascade if person else LyingCascade
        section = getattr(cfg, kind.name)
        lc = section.model_copy(update={"model": cascade or section.model, "stages": stages, "min_neighbors": min_neighbors})
        source = kind(lc, cfg.search)
    ds = load_dataset(root)
    priors = dataset_priors(Path(root), full, VictimDetector([source], cfg.stereo), ds.images) if stereo else None
    t0 = time.perf_counter()
    ids = tuple(ds.class_ids(classes.split(","))) if classes else None
    x, y, t, counts = candidate_samples(source, ds, VerifierSpec(patch, context), priors_fn=priors, classes=ids,
                                        network_threshold=sample_threshold if network else None)
    counts["seconds"] = round(time.perf_counter() - t0, 1)
    return root, x, y, t, counts


def collect_verifier_samples(jobs: list[tuple], cache: Path | None = None, workers: int = 2, log=None) -> dict:
    """Per dataset root: (features, labels, box targets) of :func:`verifier_samples` jobs, in
    ``workers`` processes; with ``cache`` (NPZ) read from it if it holds these jobs' samples
    (ValueError if it holds others), else written there."""
    from concurrent.futures import ProcessPoolExecutor

    log = log or sys.stderr
    key = verifier_cache_key(jobs)
    done = {}
    if cache is not None and cache.exists():
        z = load_npz(cache, ("key", "roots"))
        if str(z["key"]) != key:
            raise ValueError(f"{cache} holds samples of other datasets or settings; remove it or name another --samples file")
        try:
            for i, root in enumerate(z["roots"]):
                done[str(root)] = (z[f"x{i}"], z[f"y{i}"], z[f"t{i}"])
        except KeyError as e:
            raise ValueError(f"{cache}: not a samples file of this command (no {e}); expected an NPZ "
                             "'sarbot victims train-verifier --samples' wrote, or a new file name") from None
        print(f"samples read from {cache}", file=log)
        return done
    with ProcessPoolExecutor(max_workers=max(1, workers)) as pool:
        for i, (root, x, y, t, counts) in enumerate(pool.map(verifier_samples, jobs), 1):
            done[root] = (x, y, t)
            print(f"[{i}/{len(jobs)}] {root}: {counts['bodies']} body, {counts['not_bodies']} not-body windows "
                  f"in {counts['images']} images ({counts['seconds']} s)", file=log, flush=True)
    if cache is not None:
        roots = list(done)
        arrays = {f"{k}{i}": done[r][j] for i, r in enumerate(roots) for j, k in enumerate("xyt")}
        from sarbot.victims.checks import atomic_path

        with atomic_path(cache) as tmp, open(tmp, "wb") as fp:  # a run stopped while writing leaves no half a cache
            np.savez_compressed(fp, key=np.array(key), roots=np.array(roots), **arrays)
    return done


def verifier_cache_key(jobs: list[tuple]) -> str:
    """What :func:`verifier_samples` jobs collect with (config path aside): the key an NPZ cache holds."""
    from sarbot.victims.data import source_key

    return json.dumps([[source_key(j[0])] + list(j[2:]) for j in jobs])


def check_verifier_cache(cache: Path | None, jobs: list[tuple]) -> None:
    """An existing ``--samples`` cache checked to hold these jobs' samples (only its key is read)."""
    if cache is not None and cache.exists() and \
            str(load_npz(cache, ("key", "roots"), read=("key",))["key"]) != verifier_cache_key(jobs):
        raise ValueError(f"{cache} holds samples of other datasets or settings; remove it or name another --samples file")


def box_head_made_of(roots, network_path: Path, sample_threshold: float, jitter: int, background: int, seed: int,
                     every: int) -> dict:
    """What box-head crops are made of (the ``info`` an NPZ cache holds)."""
    from sarbot.victims.learned import roi

    from sarbot.victims.data import source_key

    return {"datasets": [str(Path(d).resolve()) + source_key(d)[len(str(d)):] for d in roots], "network": str(Path(network_path).resolve()),
            "sample_threshold": sample_threshold, "jitter": jitter, "background": background,
            "seed": seed, "every": every, "crop": list(roi.CROP), "context": roi.CONTEXT}


def check_box_head_cache(cache: Path | None, made_of: dict) -> None:
    """An existing box-head cache checked to hold crops ``made_of`` that (only its info is read)."""
    if cache is not None and cache.exists():
        info = str(load_npz(cache, ("x", "cls", "target", "has_box", "info"), read=("info",))["info"])
        try:
            got = json.loads(info)
        except json.JSONDecodeError:
            raise ValueError(f"--samples {cache}: not a samples file of this command (its info is not JSON); "
                             "expected an NPZ this command wrote, or a new file name") from None
        if got != json.loads(json.dumps(made_of, sort_keys=True)):
            raise ValueError(f"{cache} holds crops of {info}, not of {json.dumps(made_of, sort_keys=True)}; "
                             "delete it or name another cache")


def stack(done: dict, roots: list[str]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The samples of ``roots`` (keys of :func:`collect_verifier_samples`' result) in one (x, y, t)."""
    return tuple(np.concatenate([done[r][j] for r in roots]) for j in range(3))


def box_check(v, x: np.ndarray, t: np.ndarray, box_aspect: float) -> dict:
    """Validation windows near a body (finite box targets ``t``): mean body-box IoU of the verifier
    ``v``'s box regression against the box without it (the network's box as it is; a cascade
    window's width and width / ``box_aspect`` high)."""
    from sarbot.victims.data import paired_iou
    from sarbot.victims.learned.verify import apply_box_targets

    near = np.all(np.isfinite(t), 1)
    if not near.any():
        return {"windows": 0}
    win = np.tile([0.0, 0.0, 100.0, 30.0], (int(near.sum()), 1))  # targets are relative: any window will do
    mirrored = np.zeros(len(win), bool)
    truth = apply_box_targets(win, t[near], mirrored)
    if v.target == "network":  # without regression the network's box stays as it is
        out = {"windows": int(near.sum()), "iou_as_is": round(float(np.mean(paired_iou(win, truth))), 4)}
    else:
        fixed_h = np.log(100.0 / box_aspect / 30.0)  # the detector's body box without regression
        fixed = apply_box_targets(win, np.tile([0.0, 0.0, 0.0, fixed_h], (len(win), 1)), mirrored)
        out = {"windows": int(near.sum()), "iou_fixed_aspect": round(float(np.mean(paired_iou(fixed, truth))), 4)}
    if v.boxes is not None:
        reg = apply_box_targets(win, v.boxes.predict(x[near]), mirrored)
        out["iou_regressed"] = round(float(np.mean(paired_iou(reg, truth))), 4)
    return out


def box_head_samples(roots: list[str | Path], network, network_path: Path, cache: Path | None, sample_threshold: float,
                     jitter: int, background: int, seed: int, every: int, log=None):
    """The box head's training crops (:class:`~sarbot.victims.learned.roi.Samples`) at the boxes of ``network`` (a
    ``CnnDetector`` of ``network_path``) from heat ``sample_threshold`` on, ``jitter`` loose copies
    of each person's box and ``background`` random boxes per frame (every ``every``-th frame, seeded);
    with ``cache`` (NPZ) read from it when made of the same, else written there."""
    from sarbot.victims.learned import roi

    log = log or sys.stderr
    made_of = box_head_made_of(roots, network_path, sample_threshold, jitter, background, seed, every)
    if cache and cache.exists():
        s = roi.Samples.load(cache, made_of)
        print(f"read crops from {cache}", file=log, flush=True)
        return s
    from sarbot.victims.data import DatasetSource

    s = roi.collect([d if isinstance(d, DatasetSource) else Path(d) for d in roots], network, sample_threshold, jitter, background, seed, every)
    if cache:
        s.save(cache, made_of)
    return s
