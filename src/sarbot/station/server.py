"""The station's web server (FastAPI on uvicorn): the operator console, its live WebSocket and its API.

Every request needs the token (``?token=…``, ``Authorization: Bearer …``, or the cookie the page
sets once it was opened with the token): without it, or with a wrong one, HTTP 401 and no page; the
WebSocket's handshake is refused with 401 too. The server binds to 127.0.0.1 unless told otherwise.
Every asset is served from the package (``station/web``, the vendored libraries in ``web/vendor``):
nothing is fetched from outside.

Routes:

- ``/`` the console (``web/index.html``), ``/static/…`` its scripts, styles and vendored libraries;
- ``/ws`` the live WebSocket: a ``hello`` first (robot, limits, datum, colours, the background), then
  a ``state`` about every ``push_s`` (pose, track, path, waypoints, mission state, the base's speed
  from wheel odometry, control's command to the motors, fused weights and their history, the
  station's switches, camera and detections, obstacle grid, victims, the robot link); the page sends commands (:mod:`sarbot.station.commands`) and is answered ``ack`` or
  ``refused`` with the reason (and ``pong`` to a ``ping``);
- ``/api/state`` the same state as JSON, ``/api/command`` (POST) one command;
- ``/api/background`` the site's top-down picture under the map (when the station was given one,
  :mod:`sarbot.station.background`; its bounds in the map frame are in the ``hello``);
- ``/api/camera.jpg`` the latest left image with the victim boxes (``boxes=0``: without) and the
  obstacle overlay (``overlay=1``); ``after=STAMP``: as soon as there is another frame than that one
  (at most 2 s); its headers: the frame's stamp (robot's clock) and when the station received it
  (its wall clock, ns: the page measures the camera's latency from it); ``/api/grid.png`` the
  obstacles seen (map frame);
- ``/api/victims`` every stored report with the operator's decision, ``/api/victims.csv``,
  ``/api/victims.geojson``, ``/api/victims/{id}/snapshot.jpg``, ``/api/victims/{id}/decision`` (POST).
"""

from __future__ import annotations

import asyncio
import csv
import hmac
import io
import json
import math
import threading
import time
from datetime import datetime, timezone
from importlib import resources

import cv2
import numpy as np
import uvicorn
from uvicorn.config import WS_PROTOCOLS
from fastapi import FastAPI, HTTPException, Request, WebSocket
from fastapi.responses import HTMLResponse, JSONResponse, Response
from fastapi.staticfiles import StaticFiles

from sarbot import msgs
from sarbot.station import commands as cmds
from sarbot.station.background import SiteBackground
from sarbot.station.bridge import BEHAVIOURS, StationBridge, base_speed, log

COOKIE = "sarbot_token"
# each detection kind's colour (RGB), on the camera image, the map and the victim list
KIND_COLOURS = {"head-left": (230, 30, 30), "head-right": (245, 200, 0), "other-pose": (220, 0, 220),
                "upper-body": (0, 140, 255), "standing": (0, 180, 90)}
_OTHER_COLOUR = (255, 255, 255)
# the shorter name on a box's tag when the full one would lie on another's
SHORT_KINDS = {"head-left": "head L", "head-right": "head R", "other-pose": "pose", "upper-body": "body", "standing": "stand"}
CAMERA_WAIT_S = 2.0  # /api/camera.jpg?after=: how long it waits for a newer frame
DRAW_WIDTH_PX = 640  # the camera image is drawn at least this wide for the page: its box labels stay legible at 320×240


def _web_dir():
    return resources.files("sarbot.station") / "web"


def _f(x, nd: int = 3):
    """A float for JSON (rounded; None when not finite)."""
    if x is None:
        return None
    x = float(x)
    return round(x, nd) if math.isfinite(x) else None


def _time_text(ns: int | None) -> str:
    """A stamp as text: UTC time for a wall-clock stamp, else seconds of mission time."""
    if ns is None:
        return ""
    if ns > 10**18:  # after 2001: a wall clock
        return datetime.fromtimestamp(ns / 1e9, tz=timezone.utc).isoformat(timespec="seconds")
    return f"t+{ns / 1e9:.1f} s"


def victims_json(bridge: StationBridge) -> list[dict]:
    """Every stored victim report of the robot with the operator's decision (no snapshot bytes)."""
    decided = bridge.store.decisions(bridge.robot)
    received = bridge.store.received(bridge.robot)
    out = []
    for r in bridge.store.reports(bridge.robot):
        d, when = decided.get(r.victim_id, (None, None))
        out.append({"victim_id": r.victim_id, "kind": r.kind, "east_m": r.east_m, "north_m": r.north_m,
                    "lat_deg": r.lat_deg, "lon_deg": r.lon_deg, "confidence": r.confidence,
                    "first_seen_ns": r.first_seen_ns, "last_seen_ns": r.last_seen_ns, "sightings": r.sightings,
                    "position_sigma_m": r.position_sigma_m, "first_seen": _time_text(r.first_seen_ns),
                    "received": _time_text(received.get(r.victim_id)), "decision": d, "decided_ns": when,
                    "decided": _time_text(when), "has_snapshot": bool(r.snapshot),
                    "snapshot": f"/api/victims/{r.victim_id}/snapshot.jpg?v={r.last_seen_ns}"})
    return out


class _Cache:
    """What several page loads share: the victims' JSON by version, the JPEG of a frame, the grid's PNG."""

    def __init__(self):
        self.lock = threading.Lock()
        self.victims: tuple[int, list[dict]] = (-1, [])
        self.camera: dict[tuple, tuple[bytes, int]] = {}
        self.grid: tuple[int, bytes] | None = None


def _victims_cached(bridge: StationBridge, cache: _Cache) -> list[dict]:
    v = bridge.victims_version
    with cache.lock:
        if cache.victims[0] == v:
            return cache.victims[1]
    out = victims_json(bridge)
    with cache.lock:
        cache.victims = (v, out)
    return out


def _camera_choice(bridge: StationBridge):
    """The frame to show and its detections: the newest frame the detector has answered for (boxes
    match the image), unless the newest frame is more than 1 s newer (then it, without boxes)."""
    snap = bridge.snapshot()
    latest = snap["latest"].get("camera/stereo")
    if latest is None:
        return None, None, snap
    dets = snap["latest"].get("victims/detections")
    if dets is not None:
        frames = bridge.recent_of("camera/stereo")
        f = frames.get(dets.stamp_ns)
        if f is not None and latest.stamp_ns - f.stamp_ns <= msgs.NS_PER_S:
            return f, dets, snap
    return latest, None, snap


def state_json(bridge: StationBridge, cache: _Cache) -> dict:
    """What the console draws, as plain JSON."""
    frame, dets, snap = _camera_choice(bridge)
    latest, rec, now = snap["latest"], snap["received_ns"], time.time_ns()
    pose, mission, path = latest.get("localization/pose"), latest.get("mission/state"), latest.get("navigation/path")
    waypoints, motors, fused = latest.get("operator/waypoints"), latest.get("control/motors"), latest.get("control/fused")
    grid = latest.get("navigation/grid")
    track = snap["track"]
    step = max(1, math.ceil(len(track) / 800))
    track = track[::step] + ([track[-1]] if track and (len(track) - 1) % step else [])
    wps = []
    if waypoints is not None:
        for w in waypoints.waypoints:
            e, n, _ = bridge.frame.to_enu(w.lat_deg, w.lon_deg)
            wps.append({"lat_deg": w.lat_deg, "lon_deg": w.lon_deg, "east_m": _f(e), "north_m": _f(n)})
    times = snap["frame_times"]
    fps = (len(times) - 1) / ((times[-1] - times[0]) / 1e9) if len(times) > 2 and times[-1] > times[0] else None
    weights = snap["weights"]
    wstep = max(1, math.ceil(len(weights) / 300))
    heard = snap["heard_ns"]
    speed = base_speed(snap["odometry"])
    camera = None
    if frame is not None:
        got = bridge.recent_of("camera/stereo")
        camera = {"stamp_ns": frame.stamp_ns, "width": frame.camera.width, "height": frame.camera.height,
                  "age_s": _f((now - rec["camera/stereo"]) / 1e9 + ((latest["camera/stereo"].stamp_ns - frame.stamp_ns) / 1e9
                                                                   if frame.stamp_ns in got else 0.0), 2),
                  "fps": _f(fps, 1)}
    return {
        "type": "state",
        "robot": bridge.robot,
        "server_ns": now,
        "robot_clock_s": None if snap["robot_clock_ns"] is None else _f(snap["robot_clock_ns"] / 1e9, 2),
        "link": {"robot_heard_s_ago": None if heard is None else _f((now - heard) / 1e9, 2)},
        "pose": None if pose is None else {"x_m": _f(pose.x_m), "y_m": _f(pose.y_m), "yaw_rad": _f(pose.yaw_rad, 4)},
        "track": [[_f(x, 2), _f(y, 2)] for x, y in track],
        "path": [] if path is None else [[_f(x, 2), _f(y, 2)] for x, y in path.points_m.tolist()],
        "waypoints": wps,
        "mission": None if mission is None else {
            "mode": mission.mode, "waypoint_index": mission.waypoint_index, "waypoints_total": mission.waypoints_total,
            "done": mission.done, "estop": mission.estop, "status": mission.status,
            "restored": "mission/state" not in rec},
        "base": None if speed is None else {"v_mps": _f(speed[0]), "yaw_rate_radps": _f(speed[1]), "source": "wheel odometry",
                                            "age_s": _f((now - rec["sensors/odometry"]) / 1e9, 2)},
        "motors": None if motors is None else {"v_mps": _f(motors.v_mps), "alpha_rad": _f(motors.alpha_rad),
                                               "reason": motors.reason},
        "fused": None if fused is None else {"strategy": fused.strategy, "lam": _f(fused.lam), "v_mps": _f(fused.v_mps),
                                             "alpha_rad": _f(fused.alpha_rad),
                                             "weights": {b: _f(fused.weights.get(b, 0.0)) for b in BEHAVIOURS}},
        "weights": [[_f(t, 2), *[_f(w[b]) for b in BEHAVIOURS]] for t, w in weights[::wstep]],
        "control": snap["control"],
        "camera": camera,
        "detections": [] if dets is None else [{"kind": d.kind, "x": d.x, "y": d.y, "w": d.w, "h": d.h, "score": _f(d.score)}
                                               for d in dets.detections],
        "grid": None if grid is None else {
            "stamp_ns": grid.stamp_ns,
            "bounds": [[grid.origin_m[1], grid.origin_m[0]],
                       [grid.origin_m[1] + grid.cells.shape[0] * grid.resolution_m,
                        grid.origin_m[0] + grid.cells.shape[1] * grid.resolution_m]],
            "occupied": int(np.count_nonzero(grid.cells))},
        "victims_version": bridge.victims_version,
        "victims": _victims_cached(bridge, cache),
        "refusals": [[t, r] for t, r in snap["refusals"][-5:]],
    }


def draw_factor(width_px: int) -> int:
    """How many times larger the camera image is drawn for the page (a whole number, so boxes stay on
    pixels): at least :data:`DRAW_WIDTH_PX` wide, at most 4 times."""
    return max(1, min(4, math.ceil(DRAW_WIDTH_PX / max(1, width_px))))


def _overlap(a: tuple[int, int, int, int], b: tuple[int, int, int, int]) -> int:
    """The area two rectangles (x, y, w, h) share (px²)."""
    dx = min(a[0] + a[2], b[0] + b[2]) - max(a[0], b[0])
    dy = min(a[1] + a[3], b[1] + b[3]) - max(a[1], b[1])
    return max(0, dx) * max(0, dy)


def place_labels(boxes: list[tuple[int, int, int, int]], sizes: list[tuple[int, int]], width: int, height: int,
                 taken: list[tuple[int, int, int, int]] | None = None) -> list[tuple[int, int, int, int]]:
    """Where each box's label goes (x, y, w, h; px), the boxes (x, y, w, h) in the order given (the most
    confident first): above the box, else below, else inside its top or bottom, left- or right-aligned,
    always inside the image, on no label placed before (``taken`` too) and on as little of the boxes
    as can be. A label that can go nowhere free takes the place where it covers the least."""
    placed = list(taken or [])
    out = []
    for (bx, by, bw, bh), (lw, lh) in zip(boxes, sizes):
        best = None
        for pref, (x, y) in enumerate([(bx, by - lh), (bx, by + bh), (bx + bw - lw, by - lh), (bx + bw - lw, by + bh),
                                       (bx, by), (bx, by + bh - lh)]):
            r = (min(max(0, x), max(0, width - lw)), min(max(0, y), max(0, height - lh)), lw, lh)
            cost = (1000 * sum(_overlap(r, p) for p in placed) + sum(_overlap(r, b) for b in boxes), pref)
            if best is None or cost < best[0]:
                best = (cost, r)
        placed.append(best[1])
        out.append(best[1])
    return out


def _draw_boxes(img: np.ndarray, dets: list[tuple[str, int, int, int, int, float]]) -> None:
    """Each detection (kind, x, y, w, h in px of ``img``, score) as a box in its kind's colour with its
    kind on a filled tag (:func:`place_labels`; the short name where the full one would cover another)."""
    h, w = img.shape[:2]
    scale, thick = max(0.45, w / 900), max(2, round(w / 250))
    ink_thick = 2 if scale >= 0.6 else 1
    dets = sorted(dets, key=lambda d: -d[5])
    boxes = [tuple(int(v) for v in d[1:5]) for d in dets]

    def sizes(names):
        out = []
        for n in names:
            (tw, th), base = cv2.getTextSize(n, cv2.FONT_HERSHEY_SIMPLEX, scale, ink_thick)
            out.append((tw + 6, th + base + 4))
        return out

    def clash(ps):
        return sum(_overlap(p, q) for i, p in enumerate(ps) for q in ps[i + 1:])

    names = [d[0] for d in dets]
    places = place_labels(boxes, sizes(names), w, h)
    for i in range(len(dets)):  # a label on another: the short name, if the labels then clash less
        if clash(places) and names[i] in SHORT_KINDS:
            short = names[:i] + [SHORT_KINDS[names[i]]] + names[i + 1:]
            alt = place_labels(boxes, sizes(short), w, h)
            if clash(alt) < clash(places):
                names, places = short, alt
    for (kind, *_), (bx, by, bw, bh) in zip(dets, boxes):
        r, g, b = KIND_COLOURS.get(kind, _OTHER_COLOUR)
        cv2.rectangle(img, (bx, by), (bx + bw, by + bh), (b, g, r), thick)
    for (kind, *_), name, (lx, ly, lw, lh) in zip(dets, names, places):  # the tags over every box
        r, g, b = KIND_COLOURS.get(kind, _OTHER_COLOUR)
        cv2.rectangle(img, (lx, ly), (lx + lw - 1, ly + lh - 1), (b, g, r), -1)
        ink = (0, 0, 0) if (0.299 * r + 0.587 * g + 0.114 * b) > 140 else (255, 255, 255)
        (_, th), _ = cv2.getTextSize(name, cv2.FONT_HERSHEY_SIMPLEX, scale, ink_thick)
        cv2.putText(img, name, (lx + 3, ly + 2 + th), cv2.FONT_HERSHEY_SIMPLEX, scale, ink, ink_thick, cv2.LINE_AA)


def render_camera(bridge: StationBridge, cache: _Cache, boxes: bool = True, overlay: bool = False) -> tuple[bytes, int] | None:
    """The JPEG of the frame to show (boxes in their kind's colour, obstacles tinted red; drawn
    :func:`draw_factor` times the camera's size) and its stamp."""
    frame, dets, _ = _camera_choice(bridge)
    if frame is None:
        return None
    key = (frame.stamp_ns, dets is not None and boxes, overlay)
    with cache.lock:
        if key in cache.camera:
            return cache.camera[key]
    img = frame.left
    img = cv2.cvtColor(img, cv2.COLOR_GRAY2BGR) if img.ndim == 2 else img.copy()
    h, w = img.shape[:2]
    if overlay:
        travs = bridge.recent_of("perception/traversability")
        trav = travs.get(frame.stamp_ns) or (travs[max(travs)] if travs else None)
        if trav is not None and trav.obstacle_image is not None:
            ob = trav.obstacle_image
            if ob.shape != (h, w):
                ob = cv2.resize(ob, (w, h), interpolation=cv2.INTER_NEAREST)
            red = np.zeros_like(img)
            red[:] = (0, 0, 255)
            mask = ob == 255
            img[mask] = (0.55 * img[mask] + 0.45 * red[mask]).astype(np.uint8)
            unk = ob == 128
            img[unk] = (0.7 * img[unk]).astype(np.uint8)
    k = draw_factor(w)
    if k > 1:
        img = cv2.resize(img, (w * k, h * k), interpolation=cv2.INTER_LINEAR)
    if boxes and dets is not None:
        _draw_boxes(img, [(d.kind, d.x * k, d.y * k, d.w * k, d.h * k, d.score) for d in dets.detections])
    ok, jpg = cv2.imencode(".jpg", img, [cv2.IMWRITE_JPEG_QUALITY, 80])
    out = (jpg.tobytes(), frame.stamp_ns)
    with cache.lock:
        if len(cache.camera) > 8:
            cache.camera.clear()
        cache.camera[key] = out
    return out


def render_grid(bridge: StationBridge, cache: _Cache) -> bytes | None:
    """The obstacles seen as a PNG (north up; occupied dark, the rest transparent)."""
    grid = bridge.snapshot()["latest"].get("navigation/grid")
    if grid is None:
        return None
    with cache.lock:
        if cache.grid is not None and cache.grid[0] == grid.stamp_ns:
            return cache.grid[1]
    occ = np.flipud(grid.cells > 0)
    rgba = np.zeros(occ.shape + (4,), np.uint8)
    rgba[occ] = (40, 40, 60, 230)  # BGRA
    ok, png = cv2.imencode(".png", rgba)
    with cache.lock:
        cache.grid = (grid.stamp_ns, png.tobytes())
    return png.tobytes()


def victims_csv(bridge: StationBridge) -> str:
    """Every victim report with the operator's decision, one CSV row each."""
    cols = ["robot", "victim_id", "kind", "lat_deg", "lon_deg", "east_m", "north_m", "position_sigma_m", "confidence",
            "sightings", "first_seen", "first_seen_ns", "last_seen_ns", "decision", "decided"]
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(cols)
    for v in victims_json(bridge):
        v = {**v, "robot": bridge.robot, "decision": v["decision"] or "", "position_sigma_m": "" if v["position_sigma_m"] is None
             else v["position_sigma_m"]}
        w.writerow([v[c] for c in cols])
    return buf.getvalue()


def victims_geojson(bridge: StationBridge) -> dict:
    """Every victim report as a GeoJSON FeatureCollection of points (lon, lat; RFC 7946)."""
    feats = []
    for v in victims_json(bridge):
        props = {k: v[k] for k in ("victim_id", "kind", "confidence", "sightings", "first_seen", "first_seen_ns",
                                   "last_seen_ns", "east_m", "north_m", "position_sigma_m", "decision", "decided")}
        props["robot"] = bridge.robot
        feats.append({"type": "Feature", "id": v["victim_id"],
                      "geometry": {"type": "Point", "coordinates": [v["lon_deg"], v["lat_deg"]]}, "properties": props})
    return {"type": "FeatureCollection", "features": feats}


def _given_token(params, headers, cookies) -> str:
    return (params.get("token") or headers.get("authorization", "").removeprefix("Bearer ").strip()
            or cookies.get(COOKIE, ""))


def _ident(obj) -> int | str | None:
    """A command's ``id`` (echoed in the reply): an integer (not true/false) or a short text, else None."""
    ident = obj.get("id") if isinstance(obj, dict) else None
    if isinstance(ident, bool) or not isinstance(ident, (int, str)):
        return None
    if isinstance(ident, str):
        return ident[:64]
    return ident if -2**53 <= ident <= 2**53 else None  # what the page's numbers hold exactly


def make_app(bridge: StationBridge, token: str, push_s: float = 0.25, background: SiteBackground | None = None) -> FastAPI:
    """The station's ASGI app over ``bridge``; every route checks ``token``; ``background``: the
    picture under the map (none: the map has no background)."""
    if not token:
        raise ValueError("the station needs a non-empty token")
    app = FastAPI(title="sarbot station", docs_url=None, redoc_url=None, openapi_url=None)
    cache = _Cache()
    web = _web_dir()

    def valid(given: str) -> bool:
        return hmac.compare_digest(given.encode(), token.encode())

    @app.middleware("http")
    async def check_token(request: Request, call_next):
        if not valid(_given_token(request.query_params, request.headers, request.cookies)):
            return JSONResponse({"error": "a valid token is needed (?token=...)"}, status_code=401)
        return await call_next(request)

    def command(obj, source: str) -> dict:
        """Check and carry out one command: the reply for the page (``ack`` or ``refused``)."""
        kind = obj.get("type") if isinstance(obj, dict) else None
        kind = kind if isinstance(kind, str) and kind in cmds.TYPES else None  # echoed only when it is one
        ident = _ident(obj)
        try:
            cmd = cmds.parse_command(obj, bridge.limits, bridge.frame)
            result = bridge.execute(cmd)
        except cmds.CommandError as err:
            bridge.refuse(str(err), source)
            return {"type": "refused", "id": ident, "command": kind, "reason": str(err)}
        except Exception as err:  # noqa: BLE001 - a command must never take the station down
            reason = f"{kind}: could not be carried out: {cmds._short(str(err), 200)}"
            bridge.refuse(reason, source)
            return {"type": "refused", "id": ident, "command": kind, "reason": reason}
        if isinstance(cmd, cmds.Ping):
            return {"type": "pong", "id": ident, "t": cmd.t, "server_ns": time.time_ns()}
        return {"type": "ack", "id": ident, "command": kind, **result}

    @app.get("/", response_class=HTMLResponse)
    def page(request: Request) -> Response:
        html = (web / "index.html").read_text(encoding="utf-8")
        resp = HTMLResponse(html, headers={"Cache-Control": "no-store"})
        if request.query_params.get("token"):
            resp.set_cookie(COOKIE, token, httponly=True, samesite="strict")
        return resp

    app.mount("/static", StaticFiles(directory=str(web)), name="static")

    @app.get("/api/state")
    def state() -> dict:
        return state_json(bridge, cache)

    @app.post("/api/command")
    async def post_command(request: Request) -> JSONResponse:
        try:
            obj = json.loads(await request.body())
        except (ValueError, RecursionError):  # RecursionError: arrays nested thousands deep
            reason = "the body must be one JSON command object with a type"
            bridge.refuse(reason, "api")
            return JSONResponse({"type": "refused", "command": None, "reason": reason}, status_code=400)
        reply = await asyncio.to_thread(command, obj, "api")
        return JSONResponse(reply, status_code=400 if reply["type"] == "refused" else 200)

    @app.post("/api/victims/{victim_id}/decision")
    async def decide(victim_id: int, request: Request) -> JSONResponse:
        try:
            body = json.loads(await request.body() or b"{}")
        except (ValueError, RecursionError):
            body = None
        obj = {"type": "decision", "victim_id": victim_id, "decision": body.get("decision") if isinstance(body, dict) else body}
        reply = await asyncio.to_thread(command, obj, "api")
        return JSONResponse(reply, status_code=400 if reply["type"] == "refused" else 200)

    @app.get("/api/background")
    def background_image() -> Response:
        if background is None:
            raise HTTPException(404, "the station was given no background picture")
        # the URL carries the picture's version: the browser may keep it
        return Response(background.data, media_type=background.media_type, headers={"Cache-Control": "private, max-age=86400"})

    @app.get("/api/camera.jpg")
    async def camera(boxes: int = 1, overlay: int = 0, after: int | None = None) -> Response:
        # after=STAMP: wait (up to CAMERA_WAIT_S) for another frame than that one, so the page draws
        # each frame as soon as the station has it, not on the state's beat
        end = time.monotonic() + CAMERA_WAIT_S
        seq, got = None, None
        while True:
            if bridge.camera_seq != seq:
                seq = bridge.camera_seq
                got = await asyncio.to_thread(render_camera, bridge, cache, bool(boxes), bool(overlay))
                if got is not None and got[1] != after:
                    break
            if after is None or time.monotonic() > end:
                break
            await asyncio.sleep(0.02)
        if got is None:
            raise HTTPException(404, "no camera image yet")
        received = bridge.frame_received_ns(got[1])
        return Response(got[0], media_type="image/jpeg", headers={
            "Cache-Control": "no-store", "X-Frame-Stamp-Ns": str(got[1]),
            "X-Frame-Received-Ns": "" if received is None else str(received), "X-Station-Ns": str(time.time_ns())})

    @app.get("/api/grid.png")
    def grid_png() -> Response:
        png = render_grid(bridge, cache)
        if png is None:
            raise HTTPException(404, "no obstacle grid yet")
        return Response(png, media_type="image/png", headers={"Cache-Control": "no-store"})

    @app.get("/api/victims")
    def victims() -> list[dict]:
        return victims_json(bridge)

    @app.get("/api/victims.csv")
    def victims_csv_route() -> Response:
        return Response(victims_csv(bridge), media_type="text/csv; charset=utf-8",
                        headers={"Content-Disposition": f'attachment; filename="victims-{bridge.robot}.csv"'})

    @app.get("/api/victims.geojson")
    def victims_geojson_route() -> Response:
        return Response(json.dumps(victims_geojson(bridge), indent=1), media_type="application/geo+json",
                        headers={"Content-Disposition": f'attachment; filename="victims-{bridge.robot}.geojson"'})

    @app.get("/api/victims/{victim_id}/snapshot.jpg")
    def snapshot(victim_id: int) -> Response:
        jpg = bridge.store.snapshot(bridge.robot, victim_id)
        if not jpg:
            raise HTTPException(404, f"no snapshot of victim {victim_id}")
        return Response(jpg, media_type="image/jpeg")

    @app.websocket("/ws")
    async def live(ws: WebSocket) -> None:
        if not valid(_given_token(ws.query_params, ws.headers, ws.cookies)):
            try:
                await ws.send_denial_response(JSONResponse({"error": "a valid token is needed (?token=...)"}, status_code=401))
            except RuntimeError:  # a server without the denial extension: refuse the handshake
                await ws.close(code=1008)
            return
        await ws.accept()
        lock = asyncio.Lock()

        async def send(obj: dict) -> None:
            async with lock:
                await ws.send_text(json.dumps(obj, allow_nan=False))

        await send({"type": "hello", "robot": bridge.robot, "limits": bridge.limits.as_json(),
                    "datum": {"lat_deg": bridge.frame.lat0_deg, "lon_deg": bridge.frame.lon0_deg},
                    "colours": {k: "#%02x%02x%02x" % c for k, c in KIND_COLOURS.items()},
                    "behaviours": list(BEHAVIOURS), "push_s": push_s,
                    "background": None if background is None else background.as_json()})

        async def push() -> None:
            warned = False
            while True:
                try:
                    await send(await asyncio.to_thread(state_json, bridge, cache))
                except (ValueError, TypeError) as err:  # one bad value must not end the live state
                    if not warned:
                        log.warning("station: a state could not be sent to the page: %s", err)
                        warned = True
                except Exception:  # noqa: BLE001 - the page went away
                    return
                await asyncio.sleep(push_s)

        pusher = asyncio.create_task(push())
        last_id = None  # the page numbers its commands 1, 2, 3, ...: an id again or lower is a replayed frame
        try:
            while True:
                msg = await ws.receive()
                if msg["type"] == "websocket.disconnect":
                    break
                text = msg.get("text")
                if text is None or len(text) > 65536:
                    reason = "a command must be one JSON text message of at most 64 KiB"
                    bridge.refuse(reason, "console")
                    await send({"type": "refused", "id": None, "command": None, "reason": reason})
                    continue
                try:
                    obj = json.loads(text)
                except (ValueError, RecursionError):  # RecursionError: arrays nested thousands deep
                    reason = "a command must be JSON: " + repr(text[:60])[1:-1]
                    bridge.refuse(reason, "console")
                    await send({"type": "refused", "id": None, "command": None, "reason": reason})
                    continue
                ident = _ident(obj)
                if isinstance(ident, int):
                    if last_id is not None and ident <= last_id:
                        reason = (f"command id {ident} again or out of order (the last was {last_id}): a replayed "
                                  f"frame is not carried out; ids must increase on a connection")
                        bridge.refuse(reason, "console")
                        await send({"type": "refused", "id": ident, "command": None, "reason": reason})
                        continue
                    last_id = ident
                await send(await asyncio.to_thread(command, obj, "console"))
        except Exception:  # noqa: BLE001 - the page went away mid-send
            pass
        finally:
            pusher.cancel()

    return app


class StationServer:
    """uvicorn serving :func:`make_app` in a background thread on ``host``:``port`` (``port`` 0: any free one)."""

    def __init__(self, bridge: StationBridge, token: str, host: str = "127.0.0.1", port: int = 8080,
                 background: SiteBackground | None = None):
        self.config = uvicorn.Config(make_app(bridge, token, background=background), host=host, port=port, log_level="warning", access_log=False,
                                     ws="websockets-sansio" if "websockets-sansio" in WS_PROTOCOLS else "auto")
        self.server = uvicorn.Server(self.config)
        self.token = token
        self._thread = threading.Thread(target=self.server.run, name="station-http", daemon=True)

    def start(self, timeout_s: float = 10.0) -> "StationServer":
        self._thread.start()
        end = time.monotonic() + timeout_s
        while not self.server.started:
            if time.monotonic() > end or not self._thread.is_alive():
                raise RuntimeError(f"the station's web server did not start on {self.config.host}:{self.config.port}")
            time.sleep(0.02)
        return self

    @property
    def port(self) -> int:
        return self.server.servers[0].sockets[0].getsockname()[1]

    @property
    def url(self) -> str:
        return f"http://{self.config.host}:{self.port}/?token={self.token}"

    def stop(self) -> None:
        self.server.should_exit = True
        self._thread.join(timeout=10)
