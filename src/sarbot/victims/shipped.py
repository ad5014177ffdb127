"""The models shipped in ``victims/models`` (see its README) and OpenCV's stock upper-body cascade.

Each shipped second look belongs to the shipped model whose windows or boxes it was trained on:
each verifier to the shipped cascade it follows, the box head and the network verifier to the shipped network.
"""

from __future__ import annotations

from pathlib import Path

import cv2

MODEL_DIR = Path(__file__).with_name("models")


def _shipped(name: str, what: str, remedy: str, beside: str | None = None) -> Path:
    """A model file shipped in ``victims/models`` (with a ``beside`` suffix file next to it), or a
    FileNotFoundError naming it and the ``remedy``."""
    p = MODEL_DIR / name
    if not p.is_file() or (beside and not p.with_suffix(beside).is_file()):
        extra = f" (or its {beside})" if beside else ""
        raise FileNotFoundError(f"the shipped {what} {p}{extra} is missing; {remedy}")
    return p


def default_network() -> Path:
    """The shipped centre-point network (ONNX, with its .json beside it)."""
    return _shipped("victims_cnn.onnx", "network", "train one with 'sarbot victims train-cnn' or leave network out of victims.stages",
                    beside=".json")


def is_shipped_network(path: str | Path) -> bool:
    """Whether ``path`` is the shipped network (its second looks are shipped too)."""
    return Path(path).resolve() == default_network().resolve()


def default_box_head() -> Path:
    """The shipped second stage at the shipped network's boxes (ONNX, with its .json beside it)."""
    return _shipped("victims_cnn_box_head.onnx", "box head",
                    "train one with 'sarbot victims train-box-head' or leave box_head out of victims.stages", beside=".json")


def default_network_verifier() -> Path:
    """The shipped second look at the shipped network's boxes."""
    return _shipped("victims_cnn_verifier.xml", "network verifier",
                    "train one with 'sarbot victims train-verifier --network' or leave network_verifier out of victims.stages")


def default_verifier() -> Path:
    """The shipped verifier (trained on the shipped cascade's windows)."""
    return _shipped("lying_verifier.xml", "verifier",
                    "train one with 'sarbot victims train-verifier' or set victims.lying_cascade.verifier: null")


def default_lying_cascade() -> Path:
    """The shipped head-left lying-body cascade."""
    return _shipped("lying_head_left.xml", "cascade", "train one with 'sarbot victims train'")


def default_person_cascade() -> Path:
    """The shipped cascade for fallen people of any pose (real photos and simulated people)."""
    return _shipped("person_cascade.xml", "person cascade",
                    "train one with 'sarbot victims train' or leave person_cascade out of victims.stages")


def default_person_verifier() -> Path:
    """The shipped verifier of the shipped person cascade's windows."""
    return _shipped("person_verifier.xml", "person verifier",
                    "train one with 'sarbot victims train-verifier --person' or set victims.person_cascade.verifier: null")


def stock_upper_body_path() -> Path:
    """OpenCV's stock upper-body cascade (shipped in the cv2 package's data directory)."""
    p = Path(cv2.data.haarcascades) / "haarcascade_upperbody.xml"
    if not p.is_file():
        raise FileNotFoundError(f"OpenCV's stock cascade {p} is missing")
    return p
