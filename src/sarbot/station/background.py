"""The map's background: a top-down picture of the site and where its edges lie in the map frame.

A real operator has a drone or aerial photo of the site (north up); ``sarbot run`` has the
simulator's own top-down render of the site it made (:meth:`sarbot.sim.world.Simulator.render_map`,
as the drone would have seen it at the start: people included). The page draws it under the robot,
its track, the waypoints and the victims; nothing of it comes from outside (crisis sites have no
internet) and the robot never sees it.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

_TYPES = {b"\x89PNG\r\n\x1a\n": "image/png", b"\xff\xd8\xff": "image/jpeg"}


@dataclass(frozen=True)
class SiteBackground:
    """A picture (``data``: PNG or JPEG bytes, north up) covering ``bounds`` (west, south, east, north:
    metres in the map frame, ENU at the datum); ``source`` says what it is, for the page."""

    data: bytes
    media_type: str
    bounds: tuple[float, float, float, float]
    width_px: int
    height_px: int
    source: str

    @property
    def version(self) -> str:
        """Changes with the picture (the page's URL carries it, so a browser never shows an old one)."""
        return hashlib.sha256(self.data).hexdigest()[:12]

    @property
    def metres_per_px(self) -> tuple[float, float]:
        w, s, e, n = self.bounds
        return (e - w) / self.width_px, (n - s) / self.height_px

    def as_json(self) -> dict:
        """For the page's ``hello``: the URL, and the bounds as Leaflet's [[south, west], [north, east]]."""
        w, s, e, n = self.bounds
        return {"url": f"api/background?v={self.version}", "bounds": [[s, w], [n, e]], "width_px": self.width_px,
                "height_px": self.height_px, "source": self.source}


def parse_bounds(text: str, flag: str = "--background-bounds") -> tuple[float, float, float, float]:
    """``WEST,SOUTH,EAST,NORTH`` (metres, map frame) as four floats; ValueError naming ``flag``."""
    parts = [p.strip() for p in str(text).split(",")]
    try:
        vals = tuple(float(p) for p in parts)
    except ValueError:
        vals = ()
    if len(vals) != 4:
        raise ValueError(f"{flag} must be WEST,SOUTH,EAST,NORTH in metres (map frame), e.g. -25,-25,25,25; got {text!r}")
    return check_bounds(vals, flag)


def check_bounds(bounds, flag: str = "--background-bounds") -> tuple[float, float, float, float]:
    w, s, e, n = (float(v) for v in bounds)
    if not all(np.isfinite([w, s, e, n])) or not (w < e and s < n):
        raise ValueError(f"{flag} must have west < east and south < north (finite metres), got {w:g},{s:g},{e:g},{n:g}")
    return w, s, e, n


def from_bytes(data: bytes, bounds, source: str, what: str = "the background") -> SiteBackground:
    """A background from the bytes of a PNG or JPEG file; ValueError (naming ``what``) if they are not one."""
    media = next((t for magic, t in _TYPES.items() if data.startswith(magic)), None)
    img = cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_UNCHANGED) if media else None
    if img is None:
        raise ValueError(f"{what} is not a PNG or JPEG picture")
    return SiteBackground(data, media, check_bounds(bounds), int(img.shape[1]), int(img.shape[0]), source)


def from_image(img_bgr: np.ndarray, bounds, source: str) -> SiteBackground:
    """A background from a picture (BGR uint8, north up), kept as PNG."""
    ok, png = cv2.imencode(".png", img_bgr)
    if not ok:
        raise ValueError("the background picture could not be encoded as PNG")
    return from_bytes(png.tobytes(), bounds, source)


def load_background(path, bounds, flag: str = "--background", bounds_flag: str = "--background-bounds") -> SiteBackground:
    """The picture in the file at ``path`` over ``bounds``; ValueError naming the flag when the file is
    missing or no picture, or the bounds are wrong."""
    bounds = check_bounds(bounds, bounds_flag)
    p = Path(path)
    if not p.is_file():
        raise ValueError(f"{flag}: no file {p}")
    return from_bytes(p.read_bytes(), bounds, f"{p.name} (given to the station)", what=f"{flag} {p}")


def aspect_warning(bg: SiteBackground, bounds_flag: str = "--background-bounds") -> str | None:
    """A line to warn with when the picture's pixels would not be square on the map (more than 5 %
    apart: wrong bounds, or a picture that is not north up and top-down), else None."""
    mx, my = bg.metres_per_px
    if abs(mx / my - 1.0) > 0.05:
        return (f"the background's pixels would be {mx:.3f} m wide and {my:.3f} m high on the map: check {bounds_flag} "
                f"(a {bg.width_px}x{bg.height_px} picture)")
    return None


def station_background(path: str | None, bounds: str | None, st) -> SiteBackground | None:
    """The map's background from ``--background`` and ``--background-bounds`` (text), else from the
    config's ``station.background`` and ``station.background_bounds`` (``st``: its station section);
    None when neither gives one. A missing half, a file that is no picture or wrong bounds raise
    ValueError naming the flag (or the config key)."""
    if bounds is not None and path is None and st.background is None:
        raise ValueError("--background-bounds needs --background FILE.png (the picture it places)")
    if path is not None and bounds is None and st.background_bounds is None:
        raise ValueError("--background needs --background-bounds WEST,SOUTH,EAST,NORTH (metres, map frame)")
    if path is None and st.background is None:
        return None
    flag = "--background" if path is not None else "station.background"
    bflag = "--background-bounds" if bounds is not None else "station.background_bounds"
    b = parse_bounds(bounds, bflag) if bounds is not None else st.background_bounds
    return load_background(path or st.background, b, flag=flag, bounds_flag=bflag)
