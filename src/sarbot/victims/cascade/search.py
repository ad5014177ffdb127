"""Running an OpenCV cascade over an image: the window sizes, the pyramid, the rows and regions searched.

:class:`CascadeSearch` wraps one ``cv2.CascadeClassifier`` and returns its raw (unmerged)
windows (x, y, w, h) in full-image pixels, origin top-left. A ground prior (rows per window
size, :class:`sarbot.victims.detect.priors.GroundPrior`) and a search gate (where the network
sees a victim, :class:`~sarbot.victims.detect.priors.SearchGate`) restrict where it looks.
"""

from __future__ import annotations

import math
from pathlib import Path

import cv2
import numpy as np

CASCADE_EXPECTED = "an OpenCV cascade XML (as 'sarbot victims train' or opencv_traincascade write it)"


def load_cascade(path: str | Path, stages: int | None = None) -> cv2.CascadeClassifier:
    """An OpenCV cascade from its XML; with ``stages`` only its first that many stages (the
    cascade is read, cut and handed to OpenCV from memory). ValueError if it cannot be loaded
    (one line: "cannot load cascade PATH: what is wrong; expected ..."), also for a file OpenCV
    itself chokes on (its ``cv2.error`` / ``SystemError``)."""
    from sarbot.victims.checks import first_line, input_file, quiet_opencv

    p = Path(path)
    name = f"cannot load cascade {p}"
    try:
        input_file(p, "cascade", expected=CASCADE_EXPECTED, missing=ValueError)
    except ValueError as err:
        raise ValueError(f"{name}: {str(err).split(': ', 1)[1]}") from None
    if stages is None:
        with quiet_opencv():
            try:
                c = cv2.CascadeClassifier(str(p))
            except (cv2.error, SystemError) as err:  # OpenCV's parser on a truncated, random or foreign file
                cause = err.__cause__ or err.__context__ or err
                raise ValueError(f"{name}: not an OpenCV cascade (truncated, corrupt or another kind of file: "
                                 f"{first_line(cause)}); expected {CASCADE_EXPECTED}") from None
        if c.empty():
            raise ValueError(f"{name}: not an OpenCV cascade (OpenCV found no cascade in it); expected {CASCADE_EXPECTED}")
        return c
    from sarbot.victims.cascade.xml import cascade_to_xml, read_cascade

    full = read_cascade(p)
    if not 1 <= stages <= len(full.stages):
        raise ValueError(f"{name}: stages must be 1..{len(full.stages)} (the stages it has), got {stages}")
    with quiet_opencv():
        try:
            fs = cv2.FileStorage(cascade_to_xml(full.truncated(stages).compact()), cv2.FILE_STORAGE_READ | cv2.FILE_STORAGE_MEMORY)
            c = cv2.CascadeClassifier()
            ok = c.read(fs.getFirstTopLevelNode()) and not c.empty()
        except (cv2.error, SystemError) as err:
            raise ValueError(f"{name}: OpenCV cannot read its first {stages} stages ({first_line(err)}); "
                             f"expected {CASCADE_EXPECTED}") from None
    if not ok:
        raise ValueError(f"{name}: OpenCV cannot read its first {stages} stages; expected {CASCADE_EXPECTED}")
    return c


def scale_windows(window: tuple[int, int], scale_factor: float, limit: tuple[float, float]) -> list[tuple[int, int]]:
    """The window sizes (w, h) px ``detectMultiScale`` tries (its own rounding), up to ``limit`` (w, h)."""
    out, factor = [], 1.0
    while True:
        w, h = round(window[0] * factor), round(window[1] * factor)
        if w > limit[0] or h > limit[1]:
            return out
        out.append((w, h))
        factor *= scale_factor


class CascadeSearch:
    """One cascade's multi-scale search.

    ``scale_factor`` (> 1) between window sizes; ``octave_pyramid``: each octave on the image
    halved once more (see :meth:`levels`); no window narrower than ``min_width_px`` (full-image
    px) is tried; the image is first shrunk by ``downscale`` (≥ 1). With ``follow_prior`` (the
    lying-body cascade) each window size is searched only on a ground prior's strips of rows and
    a gate's regions; otherwise (the upper body) only from the prior's top row down.
    """

    def __init__(self, classifier: cv2.CascadeClassifier, scale_factor: float, octave_pyramid: bool, min_width_px: float,
                 downscale: float = 1.0, follow_prior: bool = True):
        if scale_factor <= 1.0:
            raise ValueError(f"scale_factor must be > 1, got {scale_factor}")
        self.classifier = classifier
        self.scale_factor = scale_factor
        self.octave_pyramid = octave_pyramid
        self.min_width_px = min_width_px
        self.downscale = downscale
        self.follow_prior = follow_prior

    @property
    def window(self) -> tuple[int, int]:
        """The cascade's window (w, h) px."""
        return tuple(self.classifier.getOriginalWindowSize())

    def levels(self, base: np.ndarray, scale: float):
        """The search pyramid: (level image, its scale in full-image px per level px, window sizes on it).

        ``detectMultiScale`` steps 2 px on its scaled image up to a scale factor of 2 but 1 px
        beyond (for large windows, 4 times the windows at the same relative step); with
        ``octave_pyramid`` each octave is searched on the image halved once more, keeping the
        2-px step, so every size is sampled alike (the small windows cost the most anyway).
        """
        win = self.window
        H, W = base.shape
        limit = (W, H)
        if not self.octave_pyramid:
            yield base, scale, [wh for wh in scale_windows(win, self.scale_factor, limit) if wh[0] * scale >= self.min_width_px]
            return
        img, s = base, scale
        while img.shape[0] >= win[1] and img.shape[1] >= win[0]:
            top = (min(2 * win[0] - 1, limit[0] * scale / s), min(2 * win[1] - 1, limit[1] * scale / s))
            sizes = [wh for wh in scale_windows(win, self.scale_factor, top) if wh[0] * s >= self.min_width_px]
            if sizes:
                yield img, s, sizes
            img, s = cv2.resize(img, (img.shape[1] // 2, img.shape[0] // 2), interpolation=cv2.INTER_AREA), s * 2

    def _one_size(self, crop: np.ndarray, w: int, h: int) -> np.ndarray:
        return np.asarray(self.classifier.detectMultiScale(crop, scaleFactor=self.scale_factor, minNeighbors=0,
                                                           minSize=(w, h), maxSize=(w, h)), np.float64).reshape(-1, 4)

    def windows(self, grey: np.ndarray, prior=None, mirror: bool = False, gate=None) -> np.ndarray:
        """Raw windows (n, 4: x, y, w, h) int64 in full-image px on a grey uint8 image.

        ``mirror``: search the left-right mirrored image (boxes mapped back). With a ground
        ``prior`` (and ``follow_prior``) each window size is searched only on its strips of rows
        (one ``detectMultiScale`` call per size and strip); with a ``gate`` (of the unmirrored
        image) only in the gate's regions within them. Windows inconsistent with the prior are dropped.
        """
        c = self.classifier
        H, W = grey.shape
        img = np.ascontiguousarray(grey[:, ::-1]) if mirror else grey
        scale = self.downscale
        parts = []
        if gate is not None and self.follow_prior:
            g = gate.mirrored() if mirror else gate
            by_rows = prior is not None and prior.rise_m == 0
            for level, s, sizes in self.levels(img, scale):
                for w, h in sizes:
                    fw, fh = int(round(w * s)), int(round(h * s))
                    for strip in (prior.strips_for_window(fw, fh) if by_rows else [(0, H)]):
                        for x0, y0, x1, y1 in g.regions(fw, fh, strip, W):
                            lx0, ly0 = int(x0 // s), int(y0 // s)
                            crop = level[ly0:int(math.ceil(y1 / s)), lx0:int(math.ceil(x1 / s))]
                            if crop.shape[0] < h or crop.shape[1] < w:
                                continue
                            parts.append((self._one_size(crop, w, h) + [lx0, ly0, 0, 0]) * s)
        elif prior is not None and self.follow_prior and prior.rise_m == 0:
            for level, s, sizes in self.levels(img, scale):
                for w, h in sizes:
                    fw, fh = int(round(w * s)), int(round(h * s))
                    for y0, y1 in prior.strips_for_window(fw, fh):
                        ly0, ly1 = int(y0 // s), int(math.ceil(y1 / s))
                        crop = level[ly0:ly1]
                        if crop.shape[0] <= h or crop.shape[1] <= w:
                            continue
                        parts.append((self._one_size(crop, w, h) + [0, ly0, 0, 0]) * s)
        else:
            win = self.window
            top = prior.top_row(win[1] / win[0]) if prior is not None else 0
            sub = img[top:]
            size = (int(round(sub.shape[1] / scale)), int(round(sub.shape[0] / scale)))
            if scale != 1.0 and min(size) >= 1:
                sub = cv2.resize(sub, size, interpolation=cv2.INTER_AREA)
            levels = self.levels(np.ascontiguousarray(sub), scale) if min(size) >= 1 else ()  # an image shrunk to nothing
            for level, s, sizes in levels:
                if not sizes:
                    continue
                r = np.asarray(c.detectMultiScale(level, scaleFactor=self.scale_factor, minNeighbors=0, minSize=sizes[0],
                                                  maxSize=sizes[-1]), np.float64).reshape(-1, 4)
                parts.append(r * s + [0, top, 0, 0])
        r = np.round(np.concatenate(parts)).astype(np.int64) if parts else np.zeros((0, 4), np.int64)
        if mirror and len(r):
            r[:, 0] = W - r[:, 0] - r[:, 2]
        return r if prior is None else r[prior.keep(r)]
