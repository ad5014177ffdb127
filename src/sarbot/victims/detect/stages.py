"""The detector's stages: each a small object built from its config section (models loaded in
``__init__``), whose :meth:`Stage.run` takes the :class:`Frame` and returns the detections it adds.

Stages by name (:data:`STAGES`, the names ``victims.stages`` lists):

- ``network``: the centre-point network (:mod:`sarbot.victims.learned.cnn`) looks first; its
  boxes, and its victim heat as the lying cascade's search gate (``frame.gate``);
- ``network_verifier``: a second look (boosted trees on HOG + colour) at the network's victim boxes;
- ``lying_cascade``: the chapter's lying-body cascade, head-left and (on the mirror) head-right,
  stereo-guided and gated, with its verifier; one box per body;
- ``person_cascade``: a second cascade, for fallen people of any pose seen nearer and from higher
  (real photos), with its own verifier; its boxes are ``other-pose``;
- ``box_head``: the network's second stage (:mod:`sarbot.victims.learned.roi`) at the network's
  and the cascades' victim boxes: keeps the victims and places their boxes;
- ``upper_body``: OpenCV's stock upper-body cascade (independent of the others: it runs in the
  detector's second thread from the start of the chain).

A second look (``network_verifier``, ``box_head``) rewrites the detections the stages it looks
after put in ``frame.found``, and tells the network (:meth:`Network.looked_after_by`) from which
heat to hand it candidates.
"""

from __future__ import annotations

from concurrent.futures import Future
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import cv2
import numpy as np

from sarbot.msgs import Detection
from sarbot.victims import shipped
from sarbot.victims.cascade.search import CascadeSearch, load_cascade
from sarbot.victims.detect.merge import clip_boxes, disparity_checked, merge_same_kind, one_per_body
from sarbot.victims.detect.priors import GroundPrior, Priors, SearchGate


def run_now(fn, *args, **kwargs) -> Future:
    """``fn(*args, **kwargs)`` run at once, as a done future (the detector without a second thread)."""
    done = Future()
    done.set_result(fn(*args, **kwargs))
    return done


def _own_or_shipped(own, network, default):
    """A second look's model: its own file, else the shipped one (``default()``) only after the shipped
    network (a second look belongs to the network it was trained on), else None."""
    return own or (default() if network is not None and network.shipped else None)


@dataclass
class Frame:
    """One image going down the chain. ``image``: BGR or grey uint8 (H, W[, 3]); ``priors``: the
    stereo-guided search priors; ``gate``: the network's search gate (set by ``network``);
    ``found``: per stage name, in chain order, the detections it added; ``submit``: runs a call in
    the detector's second thread (a future)."""

    image: np.ndarray
    priors: Priors = Priors()
    gate: SearchGate | None = None
    found: dict[str, list[Detection]] = field(default_factory=dict)
    submit: object = run_now

    @cached_property
    def bgr(self) -> np.ndarray:
        return self.image if self.image.ndim == 3 else cv2.cvtColor(self.image, cv2.COLOR_GRAY2BGR)

    @cached_property
    def grey(self) -> np.ndarray:
        return cv2.cvtColor(self.image, cv2.COLOR_BGR2GRAY) if self.image.ndim == 3 else self.image


class Stage:
    """A detector stage. ``name``: its key in ``victims.stages``; ``prior``: the search prior it
    uses (``lying``, ``upper`` or None); ``independent``: it needs nothing earlier stages found (it
    may run in the second thread from the start)."""

    name = ""
    prior: str | None = None
    independent = False
    looks_after_network = False  # a second look at the network's boxes (needs ``candidate_threshold``, ``places_boxes``)

    @classmethod
    def from_config(cls, cfg, network: "Network | None", tracking: bool) -> "Stage | None":
        """The stage a ``VictimsConfig`` describes (``network``: the chain's network stage, if any;
        ``tracking``: for the tracker's detector); None when it is left out for want of a model."""
        raise NotImplementedError

    def run(self, frame: Frame) -> list[Detection]:
        raise NotImplementedError


class Network(Stage):
    """The centre-point network's boxes, kept from peak heat :attr:`threshold` (0–1), and with a
    ``gate`` heat the lying cascade's search gate. ``cfg``: a ``VictimsNetworkConfig``; ``tracking``:
    the tracker's threshold (``track_threshold``)."""

    name = "network"
    prior = "lying"

    def __init__(self, cfg, tracking: bool = False):
        from sarbot.victims.learned.cnn import CnnDetector

        self.path = cfg.model or shipped.default_network()
        self.model = CnnDetector(self.path)
        given = cfg.track_threshold if tracking else cfg.threshold
        key = "track_threshold" if tracking else "threshold"
        own = self.model.meta.get(key, 0.3)
        if given is None and (isinstance(own, bool) or not isinstance(own, (int, float)) or not 0 < own < 1):
            raise ValueError(f"{Path(self.path).with_suffix('.json')}: {key} {own!r}; expected a number in (0, 1)")
        self.threshold = float(given if given is not None else own)
        self.model.threshold = self.threshold
        self.gate = cfg.gate
        self.candidate_threshold = self.threshold  # victim boxes from this heat on (lower for a second look)
        self.second_look: Stage | None = None

    @classmethod
    def from_config(cls, cfg, network, tracking):
        return cls(cfg.network, tracking=tracking)

    @property
    def shipped(self) -> bool:
        """Whether this is the shipped network (whose shipped second looks fit it)."""
        return shipped.is_shipped_network(self.path)

    def looked_after_by(self, stage: Stage) -> None:
        """A later ``stage`` takes a second look at the victim boxes from its ``candidate_threshold``
        on (and, if it ``places_boxes``, checks their disparity itself)."""
        self.second_look = stage
        self.candidate_threshold = min(self.threshold, stage.candidate_threshold)

    def run(self, frame: Frame) -> list[Detection]:
        image = frame.image
        dets, heat = self.model.detect_with_heat(frame.bgr, self.candidate_threshold)
        frame.gate = SearchGate.from_heat(heat, (image.shape[1], image.shape[0]), self.gate) if self.gate else None
        if self.second_look is None:
            return disparity_checked(dets, frame.priors.lying)
        if not self.second_look.places_boxes:
            dets = disparity_checked(dets, frame.priors.lying)
        return [d for d in dets if d.kind != "standing" or d.score >= self.threshold]  # standing people need no second look

    def candidates(self, image: np.ndarray, prior: GroundPrior | None, threshold: float) -> list[Detection]:
        """The victim boxes (standing people aside) on a BGR ``image`` from heat ``threshold`` on,
        unverified, lying ones disparity-checked with ``prior``: what a network verifier is trained on."""
        return [d for d in disparity_checked(self.model.detect(image, threshold), prior) if d.kind != "standing"]


class NetworkVerifier(Stage):
    """A second look at the network's victim boxes (a ``Verifier`` of target ``network``): those from
    its candidate heat on are kept where it scores them ``threshold`` or more. ``cfg``: a
    ``VictimsNetworkVerifierConfig``; ``model``: the verifier file (resolved by the builder)."""

    name = "network_verifier"
    looks_after_network = True
    places_boxes = False

    @classmethod
    def from_config(cls, cfg, network, tracking):
        """Without a model of its own, the shipped verifier, only after the shipped network."""
        model = _own_or_shipped(cfg.network_verifier.model, network, shipped.default_network_verifier)
        return cls(cfg.network_verifier, model) if model else None

    def __init__(self, cfg, model):
        from sarbot.victims.learned.verify import Verifier

        self.model = Verifier.load(model)
        if self.model.target != "network":
            raise ValueError(f"{model} verifies {self.model.target} windows, not the network's boxes; "
                             "train one with 'sarbot victims train-verifier --network'")
        self.threshold = self.model.threshold if cfg.threshold is None else cfg.threshold
        self.candidate_threshold = self.model.candidate_threshold

    def run(self, frame: Frame) -> list[Detection]:
        dets = frame.found["network"]
        victims = [d for d in dets if d.kind != "standing" and d.score >= self.candidate_threshold]
        kept = [d for d in dets if d.kind == "standing"]
        if victims:
            score = self.model.scores(frame.bgr, np.array([d.box for d in victims], np.float64),
                                      np.array([d.kind == "head-right" for d in victims]), np.array([d.score for d in victims], np.float64))
            kept += [d for d, sc in zip(victims, score) if sc >= self.threshold]
        frame.found["network"] = sorted(kept, key=lambda d: -d.score)
        return []


class LyingCascade(Stage):
    """The lying-body cascade (head-left; head-right on the mirrored image, by a classifier of its
    own so the two searches can run at once), merged, checked against the lying prior's disparity,
    gated by ``frame.gate``, verified, one box per body.

    ``cfg``: a ``VictimsLyingCascadeConfig``; ``search``: a ``VictimsSearchConfig``; ``verifier``:
    the verifier file or None (resolved by the builder); ``verify_threshold``: overrides the
    verifier's (None: the model's)."""

    name = "lying_cascade"
    prior = "lying"
    mirror = True  # head-right bodies are found on the mirrored image
    kind: str | None = None  # None: head-left, or head-right from the mirror

    @classmethod
    def from_config(cls, cfg, network, tracking):
        """From its section of ``cfg`` (the stage's name). Without a model of its own, the verifier is
        the shipped one only for the shipped cascade; with the network first it keeps windows from
        ``threshold_with_network``."""
        lc = getattr(cfg, cls.name)
        v = lc.verifier
        if v is None:
            return cls(lc, cfg.search)
        model = v.model or (cls.shipped_verifier() if lc.model is None else None)
        threshold = v.threshold_with_network if network is not None and v.threshold_with_network is not None else v.threshold
        return cls(lc, cfg.search, model, threshold)

    shipped_model = staticmethod(shipped.default_lying_cascade)  # () -> Path: the cascade a null model means
    shipped_verifier = staticmethod(shipped.default_verifier)  # () -> Path: its verifier

    def __init__(self, cfg, search, verifier=None, verify_threshold: float | None = None):
        self.verifier = None
        stages, self.min_neighbors = cfg.stages, cfg.min_neighbors
        if verifier:
            from sarbot.victims.learned.verify import Verifier

            self.verifier = Verifier.load(verifier)
            if self.verifier.target != "cascade":
                raise ValueError(f"{verifier} verifies the network's boxes, not cascade windows; name it as network_verifier")
            stages = self.verifier.cascade_stages if stages is None else stages
            if self.min_neighbors is None:
                self.min_neighbors = self.verifier.min_neighbors
        if self.min_neighbors is None:
            self.min_neighbors = 3
        self.path = cfg.model or self.shipped_model()
        self.stages = stages
        self.verify_threshold = verify_threshold
        self.box_aspect = cfg.box_aspect
        try:
            loaded = [load_cascade(self.path, stages) for _ in range(2 if self.mirror else 1)]
        except ValueError as err:
            if self.verifier is None or cfg.stages is not None or "stages must be" not in str(err):
                raise
            raise ValueError(f"{err} (the verifier {verifier} was trained on the first {stages} stages of its cascade; "
                             "name a verifier trained on this cascade, or --no-verify)") from None
        self.left, *right = (CascadeSearch(c, search.scale_factor, search.octave_pyramid, search.min_width_px) for c in loaded)
        self.right = right[0] if right else None

    @property
    def window(self) -> tuple[int, int]:
        return self.left.window

    def windows(self, grey: np.ndarray, prior: GroundPrior | None = None, gate: SearchGate | None = None,
                submit=run_now) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Merged windows of both orientations on a grey image: boxes (n, 4: x, y, w, h px, the
        window's shape), neighbour counts (n,) and ``mirrored`` (n,) bool (True = head-right); with
        ``prior`` only those whose disparity fits a body; with ``gate`` only where the network sees a victim.
        Without :attr:`mirror` only the image itself is searched (every ``mirrored`` False)."""
        right = submit(self.right.windows, grey, prior, mirror=True, gate=gate) if self.mirror else None
        left = self.left.windows(grey, prior, gate=gate)
        searched = [(False, left)] + ([(True, right.result())] if right is not None else [])
        out = []
        for mirrored, raw in searched:
            boxes, score = merge_same_kind(raw, self.min_neighbors)
            if prior is not None:
                ok = prior.disparity_agrees(boxes)
                boxes, score = boxes[ok], score[ok]
            out.append((boxes.reshape(-1, 4), np.asarray(score, np.float64).ravel(), np.full(len(boxes), mirrored)))
        return tuple(np.concatenate(v) for v in zip(*out))

    def body_box(self, b) -> tuple[int, int, int, int]:
        """The body's box from a merged window: training grew each body box to the window's aspect
        around its centre, so the body is the window's width and ``width / box_aspect`` high."""
        x, y, w, h = (int(v) for v in b)
        bh = min(h, max(1, int(round(w / self.box_aspect))))
        return x, y + (h - bh) // 2, w, bh

    def run(self, frame: Frame) -> list[Detection]:
        grey = frame.grey
        boxes, score, mirrored = self.windows(grey, frame.priors.lying, frame.gate, frame.submit)
        placed, ok = None, None
        if self.verifier is not None and len(boxes):
            score, placed = self.verifier.assess(frame.bgr, boxes, mirrored, score)
            ok = score >= (self.verifier.threshold if self.verify_threshold is None else self.verify_threshold)
        if placed is not None:  # the verifier's box regression places the body
            body = clip_boxes(placed, grey.shape)
        else:
            body = np.array([self.body_box(b) for b in boxes], np.float64).reshape(-1, 4)
        if ok is not None:
            body, score, mirrored = body[ok], score[ok], mirrored[ok]
        lying = [Detection(self.kind or ("head-right" if m else "head-left"), *(int(round(v)) for v in b), float(sc))
                 for b, sc, m in zip(body, score, mirrored)]
        return one_per_body(lying, window_aspect=self.window[1] / self.window[0])


class PersonCascade(LyingCascade):
    """A second Viola–Jones cascade, for fallen people of any pose seen nearer and from higher than
    the robot's low view (trained on real photos and simulated people; its positives mirrored, so
    the image is searched once), with its own verifier; every detection is ``other-pose`` (the head's
    side is not known). ``cfg``: a ``VictimsPersonCascadeConfig``; otherwise as :class:`LyingCascade`."""

    name = "person_cascade"
    mirror = False
    kind = "other-pose"

    shipped_model = staticmethod(shipped.default_person_cascade)
    shipped_verifier = staticmethod(shipped.default_person_verifier)


class BoxHead(Stage):
    """The network's second stage at the network's victim boxes (from its candidate heat on) and the
    cascades': the victims it keeps, with the boxes it places (disparity-checked), replace
    both; standing people stay the network's. ``cfg``: a ``VictimsBoxHeadConfig``; ``model``: the
    head file (resolved by the builder)."""

    name = "box_head"
    looks_after_network = True
    places_boxes = True

    @classmethod
    def from_config(cls, cfg, network, tracking):
        """Without a model of its own, the shipped head, only after the shipped network."""
        model = _own_or_shipped(cfg.box_head.model, network, shipped.default_box_head)
        return cls(cfg.box_head, model) if model else None

    def __init__(self, cfg, model):
        from sarbot.victims.learned.roi import RoiHead

        self.model = RoiHead(model, cfg.threshold, passes=cfg.passes)
        self.candidate_threshold = self.model.candidate_threshold

    def run(self, frame: Frame) -> list[Detection]:
        net = frame.found["network"]
        standing = [d for d in net if d.kind == "standing"]
        cands = [d for d in net if d.kind != "standing" and d.score >= self.candidate_threshold]
        cascades = [n for n in CASCADE_STAGES if n in frame.found]
        victims = self.model.refine(frame.bgr, cands + [d for n in cascades for d in frame.found[n]])
        frame.found["network"] = sorted(standing + disparity_checked(victims, frame.priors.lying), key=lambda d: -d.score)
        for n in cascades:
            frame.found[n] = []
        return []


class UpperBody(Stage):
    """OpenCV's stock upper-body cascade on the image shrunk by ``downscale``, from the upper prior's
    top row down; same-kind neighbours merged. ``cfg``: a ``VictimsUpperBodyConfig``; ``search``: a
    ``VictimsSearchConfig``."""

    name = "upper_body"
    prior = "upper"
    independent = True

    @classmethod
    def from_config(cls, cfg, network, tracking):
        return cls(cfg.upper_body, cfg.search)

    def __init__(self, cfg, search):
        self.min_neighbors = cfg.min_neighbors
        self.search = CascadeSearch(load_cascade(shipped.stock_upper_body_path()), search.scale_factor, search.octave_pyramid,
                                    search.min_width_px, downscale=cfg.downscale, follow_prior=False)

    @property
    def window(self) -> tuple[int, int]:
        return self.search.window

    def run(self, frame: Frame) -> list[Detection]:
        boxes, score = merge_same_kind(self.search.windows(frame.grey, frame.priors.upper), self.min_neighbors)
        return [Detection("upper-body", *map(int, b), float(s)) for b, s in zip(boxes, score)]


STAGES: dict[str, type[Stage]] = {s.name: s for s in (Network, NetworkVerifier, LyingCascade, PersonCascade, BoxHead, UpperBody)}
CASCADE_STAGES = (LyingCascade.name, PersonCascade.name)  # whose boxes the box head looks at
