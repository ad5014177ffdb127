"""The cascade trainer: stages of boosted stumps with hard negatives mined stage by stage.

What ``opencv_traincascade`` did, in NumPy, writing the same XML. For stage k:

1. positives: the positive windows the first k stages still accept;
2. negatives: windows of background images (every pyramid scale, a grid of
   ``mine_step`` px, windows overlapping labelled people excluded) that the first
   k stages accept — hard negatives — at most ``max_per_image`` per image, until
   ``num_neg`` are found; the share of scanned windows accepted is the cascade's
   false-alarm rate so far;
3. boosting (Gentle or Discrete AdaBoost) on ``features_per_stage`` features
   drawn from the mode's set, adding stumps until the false-alarm rate on the
   negatives is ≤ ``max_false_alarm`` with the stage threshold set for a hit rate
   ≥ ``min_hit_rate``, or ``max_weak_count`` stumps;
4. checkpoint: the cascade so far and the state, written atomically, so a
   stopped run resumes at the next stage.

Windows whose grey-level spread fails OpenCV's variance gate (std ≲ 10) are
dropped: the detector never evaluates them.
"""

from __future__ import annotations

import json
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import asdict, dataclass, field
from pathlib import Path

import cv2
import numpy as np

from sarbot.config import VictimsTrainConfig
from sarbot.victims.cascade.boost import (
    BinnedValues,
    BoostState,
    SortedValues,
    boost_round,
    feature_values,
    stage_threshold,
)
from sarbot.victims.cascade.model import (
    Cascade,
    Stage,
    evaluate_windows,
    pyramid_scales,
    scan,
    window_buffers,
)
from sarbot.victims.data import Background, PositiveSpec, backgrounds, positive_windows, read_grey
from sarbot.victims.cascade.features import (
    FeatureSet,
    generate_features,
    inverse_norm,
    norm_factors,
    variance_ok,
)
from sarbot.victims.cascade.integral import integral
from sarbot.victims.cascade.xml import atomic_write_text, read_cascade, write_cascade


class DataExhausted(ValueError):
    """The backgrounds (or positives) cannot supply what a stage needs."""


TrainParams = VictimsTrainConfig  # the trainer's parameters are the config section ``victims.train``


def training_data(datasets, params: TrainParams, classes: list[str] | None = None, mirror_classes: list[str] | None = None,
                  flip: bool = False, negatives: str | Path | None = None,
                  flip_classes: list[str] | None = None) -> tuple[np.ndarray, list[Background], list[str]]:
    """Positive windows (n, height, width) uint8 and backgrounds from YOLO ``datasets`` for a cascade
    of ``params.window``: boxes of ``classes`` (names or numbers; None: all) as they are, of
    ``mirror_classes`` mirrored, with ``flip`` a mirrored copy of each too (of ``flip_classes``' boxes
    as well as them), ``params.jitter`` jittered copies each (boxes smaller than ``params.min_box_*_px``
    or narrower than ``params.min_box_aspect`` left out); backgrounds from the images and
    the ``negatives`` directory. Also a summary line per dataset."""
    rng = np.random.default_rng(params.seed)
    pos, bgs, summary = [], [], []
    for ds in datasets:
        spec = PositiveSpec(tuple(ds.class_ids(classes)), tuple(ds.class_ids(mirror_classes)) if mirror_classes else (),
                            flip=flip, flip_classes=tuple(ds.class_ids(flip_classes)) if flip_classes else (),
                            jitter=params.jitter, min_width=params.min_box_width_px, min_height=params.min_box_height_px,
                            min_aspect=params.min_box_aspect)
        p, st = positive_windows(ds, spec, params.window, rng)
        pos.append(p)
        bgs += backgrounds(ds, None)
        summary.append(f"{ds.root.name}: {st['boxes']} boxes -> {st['windows']} windows ({st['too_small']} too small, "
                       f"{st['too_narrow']} too narrow, {st['truncated']} truncated)")
    if negatives:
        bgs += backgrounds(None, negatives)
    positives = np.concatenate(pos) if pos else np.zeros((0, params.height, params.width), np.uint8)
    return positives, bgs, summary


@dataclass
class StageReport:
    stage: int
    positives: int
    negatives: int
    weak: int
    hit_rate: float
    false_alarm: float
    acceptance: float  # share of scanned background windows the cascade so far accepted
    scanned: int
    seconds: float
    mining_s: float
    features_s: float
    boosting_s: float


@dataclass
class TrainResult:
    cascade: Cascade
    reports: list[StageReport] = field(default_factory=list)
    stopped: str = ""
    resumed_from: int = 0


# ------------------------------------------------------------------ mining
def opencv_classifier(cascade: Cascade) -> cv2.CascadeClassifier:
    """``cv2.CascadeClassifier`` loaded from the cascade's XML in memory."""
    from sarbot.victims.cascade.xml import cascade_to_xml

    fs = cv2.FileStorage(cascade_to_xml(cascade), cv2.FILE_STORAGE_READ | cv2.FILE_STORAGE_MEMORY)
    cc = cv2.CascadeClassifier()
    if not cc.read(fs.getNode("cascade")) or cc.empty():
        raise ValueError("OpenCV could not load the cascade being trained")
    return cc


def accepted_at_scale(cascade: Cascade, img: np.ndarray, step: int, classifier=None) -> tuple[np.ndarray, int]:
    """Origins (x, y) of the windows the cascade accepts in ``img`` at its own scale, and how many were evaluated.

    With ``classifier`` (the same cascade in OpenCV) OpenCV scans (step 2, its own
    order) — the agreement test shows it accepts exactly the windows sarbot's
    evaluator accepts; otherwise sarbot's evaluator scans a ``step`` grid.
    """
    win = (cascade.width, cascade.height)
    n_evaluated = ((img.shape[0] - win[1]) // step + 1) * ((img.shape[1] - win[0]) // step + 1)
    if classifier is not None:
        r = classifier.detectMultiScale(img, scaleFactor=4.0, minNeighbors=0, minSize=win, maxSize=win)
        org = np.asarray(r, np.int64).reshape(-1, 4)[:, :2]
        return org, ((img.shape[0] - win[1]) // 2 + 1) * ((img.shape[1] - win[0]) // 2 + 1)
    res = scan(cascade, img, step)
    return res.accepted(len(cascade.stages)), n_evaluated


def _mine_one(args) -> tuple[list[np.ndarray], int, int]:
    cascade, bg, window, scale_factor, step, limit, seed, use_opencv = args
    cv2.setNumThreads(1)
    rng = np.random.default_rng(seed)
    grey = read_grey(bg.path)
    H, W = grey.shape
    ex = np.array(bg.exclude, np.float64).reshape(-1, 4)
    n_stages = len(cascade.stages)
    classifier = opencv_classifier(cascade) if (use_opencv and n_stages) else None
    cand: list[tuple[np.ndarray, np.ndarray]] = []
    scanned = accepted = 0
    for factor, sz in pyramid_scales((W, H), window, scale_factor):
        img = grey if factor == 1.0 else cv2.resize(grey, sz, interpolation=cv2.INTER_LINEAR)
        if n_stages == 0:  # no stage yet: every window that passes the variance gate; draw a random subset
            k = 4 * limit
            org = np.column_stack([rng.integers(0, sz[0] - window[0] + 1, k), rng.integers(0, sz[1] - window[1] + 1, k)])
            org = scan(cascade, img, origins=org).accepted(0)
            n_eval = len(org)
        else:
            org, n_eval = accepted_at_scale(cascade, img, step, classifier)
        scanned += n_eval
        if len(ex) and len(org):
            bx0, by0 = org[:, 0] * factor, org[:, 1] * factor
            bx1, by1 = bx0 + window[0] * factor, by0 + window[1] * factor
            hit = ((bx0[:, None] < ex[None, :, 2]) & (bx1[:, None] > ex[None, :, 0]) &
                   (by0[:, None] < ex[None, :, 3]) & (by1[:, None] > ex[None, :, 1])).any(1)
            org = org[~hit]
        accepted += len(org)
        if len(org):
            cand.append((img, org))
    pool = [(img, o) for img, org in cand for o in org]
    if len(pool) > limit:
        pick = rng.choice(len(pool), limit, replace=False)
        pool = [pool[i] for i in pick]
    found = [img[y:y + window[1], x:x + window[0]].copy() for img, (x, y) in pool]
    return found, scanned, accepted


def mine_negatives(cascade: Cascade, sources: list[Background], need: int, params: TrainParams,
                   rng: np.random.Generator, stage: int) -> tuple[np.ndarray, float, int]:
    """``need`` background windows the cascade accepts; returns (windows, acceptance, scanned).

    Raises :class:`DataExhausted` when all backgrounds together hold fewer."""
    if not sources:
        raise DataExhausted("no background images: the dataset has none and no --negatives were given")
    order = rng.permutation(len(sources))
    found: list[np.ndarray] = []
    scanned = accepted = 0
    batch = max(4, 2 * params.jobs)
    pool = ProcessPoolExecutor(max_workers=params.jobs) if params.jobs > 1 else None
    try:
        for a in range(0, len(order), batch):
            tasks = [(cascade, sources[i], params.window, params.mine_scale_factor, params.mine_step,
                      params.max_per_image, int(rng.integers(2**31)), params.mine_with_opencv) for i in order[a:a + batch]]
            results = pool.map(_mine_one, tasks) if pool else map(_mine_one, tasks)
            for wins, sc, acc in results:
                found += wins
                scanned += sc
                accepted += acc
            if len(found) >= need:
                break
    finally:
        if pool:
            pool.shutdown()
    acceptance = accepted / max(1, scanned)
    if len(found) < need:
        raise DataExhausted(
            f"only {len(found)} negative windows left at stage {stage} (of {need} needed; the cascade so far accepts "
            f"{acceptance:.2g} of {scanned} background windows); add background images (--negatives DIR), "
            f"raise --max-per-image, or train fewer stages")
    pick = rng.permutation(len(found))[:need]
    return np.array([found[i] for i in pick], np.uint8), acceptance, scanned


# ------------------------------------------------------------------ checkpoints
def _ckpt_dir(out: Path) -> Path:
    return out.with_name(out.name + ".ckpt")


def _save_checkpoint(out: Path, cascade: Cascade, params: TrainParams, reports: list[StageReport]) -> None:
    d = _ckpt_dir(out)
    d.mkdir(parents=True, exist_ok=True)
    write_cascade(cascade, d / "cascade.xml")
    atomic_write_text(d / "state.json", json.dumps({"params": params.model_dump(), "stages_done": len(cascade.stages),
                                                    "reports": [asdict(r) for r in reports]}, indent=1))


def _load_checkpoint(out: Path, params: TrainParams) -> tuple[Cascade, list[StageReport]] | None:
    from sarbot.victims.checks import read_json

    d = _ckpt_dir(out)
    if not (d / "state.json").exists() or not (d / "cascade.xml").exists():
        return None
    remedy = "delete it or train with --restart"
    try:
        cascade = read_cascade(d / "cascade.xml")
        state = read_json(d / "state.json", "checkpoint state")
    except ValueError as err:
        raise ValueError(f"checkpoint {d}: {err}; {remedy}") from None
    if not isinstance(state.get("params"), dict) or not isinstance(state.get("reports", []), list):
        raise ValueError(f"checkpoint {d / 'state.json'}: no params (or reports); expected the state 'sarbot victims train' "  # noqa: TRY004
                         f"wrote; {remedy}")
    saved = dict(state["params"])
    now = params.model_dump()
    # stages already trained stay valid when only these change (the later ones follow the new values)
    free = ("stages", "jobs", "max_per_image", "mine_with_opencv", "min_acceptance", "max_weak_count",
            "features_per_stage", "num_neg", "jitter", "min_box_width_px", "min_box_height_px")  # the last: choosing positives
    differ = sorted(k for k in now if k not in free and saved.get(k) != now[k])
    if differ:
        raise ValueError(f"checkpoint {d} was made with other parameters ({', '.join(f'{k}: {saved.get(k)} -> {now[k]}' for k in differ)}); "
                         f"{remedy}")
    if (cascade.width, cascade.height) != params.window:
        raise ValueError(f"checkpoint {d / 'cascade.xml'}: a {cascade.width} x {cascade.height} cascade, the window is "
                         f"{params.width} x {params.height}; {remedy}")
    try:
        reports = [StageReport(**r) for r in state.get("reports", [])][: len(cascade.stages)]
    except TypeError:
        raise ValueError(f"checkpoint {d / 'state.json'}: malformed stage reports; {remedy}") from None
    cascade.params = params.cascade_params()
    cascade.mode = params.mode
    return cascade, reports


def check_checkpoint(out: str | Path, params: TrainParams) -> None:
    """ValueError naming ``OUT.ckpt/`` when a checkpoint there cannot be resumed with ``params`` (before any work)."""
    _load_checkpoint(Path(out), params)


# ------------------------------------------------------------------ training
def _log(msg: str, stream) -> None:
    if stream is not None:
        stream.write(msg + "\n")
        stream.flush()


def gate_windows(windows: np.ndarray, window: tuple[int, int]) -> np.ndarray:
    """Boolean: windows that pass OpenCV's variance gate (the only ones it evaluates)."""
    s, q = integral(windows)
    return variance_ok(norm_factors(s, q), *window)


def train_stage(positives: np.ndarray, negatives: np.ndarray, features: FeatureSet, params: TrainParams,
                log=None) -> tuple[FeatureSet, Stage, dict]:
    """Boost one stage on fixed samples; returns (the used features, the stage on them, stats)."""
    t0 = time.perf_counter()
    win = np.concatenate([positives, negatives])
    y = np.r_[np.ones(len(positives)), -np.ones(len(negatives))]
    buf, nf = window_buffers(win)
    inv = inverse_norm(nf)
    values = feature_values(buf, inv, features, params.window, params.jobs)
    if params.bins:
        table = BinnedValues.from_values(values, params.bins, jobs=params.jobs, rng=np.random.default_rng(params.seed))
        row = lambda k: feature_values(buf, inv, features.subset([k]), params.window)[0]
    else:
        table, row = SortedValues.from_values(values, params.jobs), None
    del values
    t1 = time.perf_counter()
    state = BoostState.start(y)
    stumps = []
    npos = len(positives)
    fa = hr = 1.0
    thr = 0.0
    while len(stumps) < params.max_weak_count:
        stumps.append(boost_round(state, table, params.boost_type, params.jobs, row))
        thr = stage_threshold(state.score[:npos], params.min_hit_rate)
        cut = float(np.float32(np.float32(thr) - np.float32(1e-5)))
        hr = float(np.mean(state.score[:npos] >= cut))
        fa = float(np.mean(state.score[npos:] >= cut))
        if log is not None and len(stumps) % 10 == 0:
            _log(f"    {len(stumps)} weak: hit {hr:.4f} false alarm {fa:.4f}", log)
        if fa <= params.max_false_alarm:
            break
    used = sorted({s.feature for s in stumps})
    remap = {f: i for i, f in enumerate(used)}
    stage = Stage(np.array([remap[s.feature] for s in stumps]), np.array([s.threshold for s in stumps]),
                  np.array([s.left for s in stumps]), np.array([s.right for s in stumps]), thr)
    t2 = time.perf_counter()
    return features.subset(np.array(used)), stage, {"hit_rate": hr, "false_alarm": fa, "features_s": t1 - t0, "boosting_s": t2 - t1}


def train_cascade(positives: np.ndarray, sources: list[Background], params: TrainParams, out: str | Path | None = None,
                  log="stderr", restart: bool = False, feature_pool: FeatureSet | None = None) -> TrainResult:
    """Train a cascade on positive windows (N, H, W) uint8 and background sources.

    With ``out`` the finished cascade is written there and every stage is
    checkpointed beside it (``OUT.ckpt/``); an existing checkpoint with the same
    parameters is resumed unless ``restart``. Progress goes to ``log`` (a text stream;
    ``"stderr"``: the current ``sys.stderr``; ``None``: nowhere).
    """
    if log == "stderr":
        log = sys.stderr
    if not isinstance(positives, np.ndarray) or positives.dtype != np.uint8 or positives.ndim != 3:
        raise ValueError("positives must be a uint8 stack (N, H, W)")
    if positives.shape[1:] != (params.height, params.width):
        raise ValueError(f"positives are {positives.shape[2]}x{positives.shape[1]}, the window is {params.width}x{params.height}")
    ok = gate_windows(positives, params.window)
    if not ok.all():
        _log(f"dropping {int((~ok).sum())} of {len(ok)} positives too flat for OpenCV's variance gate (std < ~10)", log)
    positives = positives[ok]
    if len(positives) < 10:
        raise DataExhausted(f"only {len(positives)} usable positive windows; label more people or relax the size limits")
    out = Path(out) if out is not None else None
    cascade = Cascade(params.width, params.height, FeatureSet.concat([]), [], params.mode, params.cascade_params())
    reports: list[StageReport] = []
    resumed = 0
    if out is not None:
        if restart and _ckpt_dir(out).exists():
            for p in _ckpt_dir(out).iterdir():
                p.unlink()
        ck = _load_checkpoint(out, params)
        if ck is not None:
            cascade, reports = ck
            resumed = len(cascade.stages)
            _log(f"resuming from checkpoint {_ckpt_dir(out)}: {resumed} stages done", log)
    pool = feature_pool if feature_pool is not None else generate_features(params.width, params.height, params.mode)
    _log(f"training {params.width}x{params.height} {params.mode} ({len(pool)} features, {params.features_per_stage} per stage), "
         f"{params.boost_type}, {len(positives)} positives, {params.num_neg} negatives per stage, {len(sources)} backgrounds", log)
    stopped = ""
    for si in range(len(cascade.stages), params.stages):
        t0 = time.perf_counter()
        rng = np.random.default_rng([params.seed, si])
        depth = evaluate_windows(cascade, positives)
        pos = positives[depth >= si]
        if len(pos) < 10:
            raise DataExhausted(f"only {len(pos)} positives pass the first {si} stages; label more people")
        try:
            neg, acceptance, scanned = mine_negatives(cascade, sources, params.num_neg, params, rng, si)
        except DataExhausted as err:
            if si > 0 and "accepts" in str(err):
                acc = float(str(err).split("accepts ")[1].split(" ")[0])
                if acc < params.min_acceptance:
                    stopped = f"false-alarm rate {acc:.2g} below min_acceptance {params.min_acceptance:g} after {si} stages"
                    _log(stopped, log)
                    break
            raise
        t1 = time.perf_counter()
        if si > 0 and acceptance < params.min_acceptance:
            stopped = f"false-alarm rate {acceptance:.2g} below min_acceptance {params.min_acceptance:g} after {si} stages"
            _log(stopped, log)
            break
        feats = pool.subset(np.sort(rng.choice(len(pool), size=min(params.features_per_stage, len(pool)), replace=False)))
        used, stage, st = train_stage(pos, neg, feats, params, log)
        cascade.add_stage(used, stage)
        cascade = cascade.compact()
        t2 = time.perf_counter()
        rep = StageReport(si, len(pos), len(neg), len(stage), round(st["hit_rate"], 5), round(st["false_alarm"], 5),
                          acceptance, scanned, round(t2 - t0, 2), round(t1 - t0, 2), round(st["features_s"], 2), round(st["boosting_s"], 2))
        reports.append(rep)
        _log(f"stage {si + 1}/{params.stages}: {len(pos)} pos, {len(neg)} neg (cascade so far accepts {acceptance:.3g} "
             f"of {scanned} windows), {len(stage)} weak, hit {st['hit_rate']:.4f}, false alarm {st['false_alarm']:.4f}, "
             f"{t2 - t0:.1f} s (mining {t1 - t0:.1f}, features {st['features_s']:.1f}, boosting {st['boosting_s']:.1f})", log)
        if out is not None:
            _save_checkpoint(out, cascade, params, reports)
    if out is not None:
        write_cascade(cascade, out)
    return TrainResult(cascade, reports, stopped, resumed)
