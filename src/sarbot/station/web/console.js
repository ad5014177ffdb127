/* The operator console: live state over the WebSocket /ws, commands back on it (checked by the station). */
"use strict";
(function () {
  const token = new URLSearchParams(location.search).get("token") || "";
  const tq = token ? "token=" + encodeURIComponent(token) : "";
  const withTok = (u) => (tq ? u + (u.includes("?") ? "&" : "?") + tq : u);
  const $ = (id) => document.getElementById(id);
  const esc = (s) => String(s).replace(/[&<>"']/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;", "'": "&#39;" }[c]));
  const fmt = (x, n) => (x === null || x === undefined ? "–" : Number(x).toFixed(n));

  let hello = null, state = null, ws = null, connected = false, lastMsgAt = 0, rtt = null, nextId = 1;
  const pending = {}; // command id -> callback(reply)
  // what a test (or the browser's console) may look at: the latest state, the link, the map
  const exposed = { get state() { return state; }, get connected() { return connected; }, get rtt() { return rtt; } };
  window.sarbotConsole = exposed;

  // ---------------------------------------------------------------- the link
  function connect() {
    const url = (location.protocol === "https:" ? "wss://" : "ws://") + location.host + "/ws" + (tq ? "?" + tq : "");
    ws = new WebSocket(url);
    ws.onopen = () => { connected = true; lastMsgAt = performance.now(); showLink(); };
    ws.onmessage = (ev) => { lastMsgAt = performance.now(); onMessage(JSON.parse(ev.data)); };
    ws.onclose = () => { connected = false; rtt = null; showLink(); setTimeout(connect, 1000); };
    ws.onerror = () => {};
  }
  function send(obj, cb) {
    if (!ws || ws.readyState !== 1) { if (cb) cb({ type: "refused", reason: "no link to the station" }); return false; }
    obj.id = nextId++;
    if (cb) pending[obj.id] = cb;
    ws.send(JSON.stringify(obj));
    return true;
  }
  function post(obj) { // the same command over HTTP: the e-stop goes out even when the WebSocket is down
    return fetch(withTok("api/command"), { method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(obj) })
      .catch(() => null);
  }
  function onMessage(m) {
    if (m.type === "hello") { hello = m; onHello(); }
    else if (m.type === "state") { state = m; states.push(wallMs()); render(); }
    else if (m.type === "pong") {
      const now = performance.now();
      rtt = now - m.t;
      offsets.push({ rtt, offset: m.server_ns / 1e6 - (performance.timeOrigin + (m.t + now) / 2) });
      if (offsets.length > 20) offsets.shift();
    }
    if ((m.type === "ack" || m.type === "refused") && m.id && pending[m.id]) { pending[m.id](m); delete pending[m.id]; }
  }
  setInterval(() => send({ type: "ping", t: performance.now() }), 1000);

  function chip(el, cls, text) { el.className = "chip " + cls; el.textContent = text; }
  function showLink() {
    const banner = $("banner"), now = performance.now();
    const silent = (now - lastMsgAt) / 1000;
    let msg = "", warn = false;
    if (!connected) { chip($("link"), "bad", "station: DISCONNECTED"); msg = "Link to the station lost — reconnecting… (what is shown is old)"; }
    else if (silent > 1.5) { chip($("link"), "bad", `station: no data for ${silent.toFixed(0)} s`); msg = `No data from the station for ${silent.toFixed(0)} s`; }
    else chip($("link"), "ok", "station: connected" + (rtt !== null ? ` · ${rtt.toFixed(0)} ms` : ""));
    const heard = state && state.link ? state.link.robot_heard_s_ago : null;
    if (!connected) chip($("robotlink"), "bad", "robot: unknown (no link to the station)");
    else if (!state || heard === null) { chip($("robotlink"), "bad", "robot: not heard yet"); if (!msg && connected) { msg = "The robot has not been heard yet"; warn = true; } }
    else if (heard > 2) { chip($("robotlink"), "bad", `robot: silent for ${heard.toFixed(0)} s`); if (!msg) msg = `No data from the robot for ${heard.toFixed(0)} s — link to the robot lost?`; }
    else chip($("robotlink"), "ok", `robot: heard ${heard.toFixed(1)} s ago`);
    banner.hidden = !msg;
    banner.textContent = msg;
    banner.className = "banner" + (warn ? " warn" : "");
  }
  setInterval(showLink, 250);

  // ---------------------------------------------------------------- geodesy (display only; the station converts for the robot)
  function toGeo(east, north) {
    const a = 6378137.0, e2 = 6.69437999014e-3, d = Math.PI / 180;
    const lat0 = hello.datum.lat_deg * d, s = Math.sin(lat0), w = 1 - e2 * s * s;
    const N = a / Math.sqrt(w), M = a * (1 - e2) / Math.pow(w, 1.5);
    return [hello.datum.lat_deg + north / M / d, hello.datum.lon_deg + east / (N * Math.cos(lat0)) / d];
  }
  const geoText = (lat, lon) => `${Math.abs(lat).toFixed(6)}° ${lat >= 0 ? "N" : "S"}, ${Math.abs(lon).toFixed(6)}° ${lon >= 0 ? "E" : "W"}`;

  // ---------------------------------------------------------------- the map (map frame in metres: lat = north, lng = east)
  const map = L.map("map", { crs: L.CRS.Simple, minZoom: -4, maxZoom: 6, zoomSnap: 0.25, attributionControl: false });
  map.setView([0, 0], 2);
  exposed.map = map;
  exposed.point = (east, north) => { const p = map.latLngToContainerPoint([north, east]); return [p.x, p.y]; };
  L.control.scale({ imperial: false, maxWidth: 160, position: "bottomleft" }).addTo(map);
  let gridLayer = null, gridStamp = null; // the obstacles seen, an image over the map frame (made with the first grid)
  // the site's top-down picture (a drone photo; the simulator's own render in sarbot run) in a pane of its own, under everything
  map.createPane("site").style.zIndex = 150;
  let siteLayer = null;
  exposed.background = () => siteLayer && { url: siteLayer._url, bounds: siteLayer.getBounds().toBBoxString(),
    loaded: !!(siteLayer.getElement() && siteLayer.getElement().complete && siteLayer.getElement().naturalWidth),
    shown: map.hasLayer(siteLayer) };
  const trackLine = L.polyline([], { color: "#4a90d9", weight: 3, opacity: 0.9, interactive: false }).addTo(map);
  const pathLine = L.polyline([], { color: "#1f9d3a", weight: 3, dashArray: "7 5", interactive: false }).addTo(map);
  const routeLine = L.polyline([], { color: "#ff8c00", weight: 2, dashArray: "2 6", interactive: false }).addTo(map);
  const wpLayer = L.layerGroup().addTo(map);
  const victimLayer = L.layerGroup().addTo(map);
  const robotIcon = (yaw) => L.divIcon({ className: "robicon", iconSize: [30, 30], iconAnchor: [15, 15],
    html: `<svg width="30" height="30" viewBox="-15 -15 30 30"><g transform="rotate(${(-yaw * 180 / Math.PI).toFixed(1)})">` +
      `<circle r="11" fill="#1f5fa8" fill-opacity="0.25" stroke="#1f5fa8"/><path d="M13,0 L-7,-8 L-3,0 L-7,8 Z" fill="#1f5fa8" stroke="#fff" stroke-width="1.5"/></g></svg>` });
  let robotMarker = null;
  let userMoved = false; // the operator moved the map: it no longer follows the robot (until "fit")
  exposed.follow = (on) => { userMoved = !on; };
  map.getContainer().addEventListener("mousedown", () => { userMoved = true; });
  map.getContainer().addEventListener("wheel", () => { userMoved = true; }, { passive: true });
  const FitControl = L.Control.extend({
    onAdd() {
      const b = L.DomUtil.create("button", "");
      b.textContent = "fit"; b.title = "show everything (and follow again)";
      L.DomEvent.on(b, "click", (e) => { L.DomEvent.stop(e); userMoved = false; fit(true); });
      return b;
    },
  });
  new FitControl({ position: "topright" }).addTo(map);

  map.on("mousemove", (e) => {
    if (!hello) return;
    const [lat, lon] = toGeo(e.latlng.lng, e.latlng.lat);
    $("cursor").textContent = `E ${e.latlng.lng.toFixed(1)} m, N ${e.latlng.lat.toFixed(1)} m · ${geoText(lat, lon)}`;
  });
  map.on("click", (e) => {
    startEditing();
    draft.push({ east_m: +e.latlng.lng.toFixed(2), north_m: +e.latlng.lat.toFixed(2) });
    drawWaypoints();
  });

  let fitted = false;
  function fit(force) { // follow: everything in view, zoomed in as far as that allows (at least 16 m across)
    if (!state || (userMoved && !force)) return;
    const pts = [];
    state.track.forEach((p) => pts.push([p[1], p[0]]));
    draft.forEach((w) => pts.push([w.north_m, w.east_m]));
    state.victims.forEach((v) => pts.push([v.north_m, v.east_m]));
    if (state.pose) pts.push([state.pose.y_m, state.pose.x_m]);
    if (!pts.length && siteLayer) { map.fitBounds(siteLayer.getBounds(), { animate: false }); return; }
    if (!pts.length) return;
    let b = L.latLngBounds(pts);
    const c = b.getCenter(), half = 8;
    b = b.extend([c.lat - half, c.lng - half]).extend([c.lat + half, c.lng + half]).pad(0.1);
    const view = map.getBounds(), span = (x) => Math.max(x.getNorth() - x.getSouth(), x.getEast() - x.getWest());
    if (force || !fitted || !view.contains(b) || span(b) < 0.5 * span(view)) {
      map.fitBounds(b, { animate: false, maxZoom: 5 });
      fitted = true;
    }
  }

  // ---------------------------------------------------------------- waypoints (a draft the operator edits, then sends)
  let draft = [], editing = false, draftKey = "";
  exposed.draft = () => draft.map((w) => [w.east_m, w.north_m]);
  function startEditing() { if (!editing) { editing = true; $("wpmsg").textContent = ""; } }
  function robotWaypoints() { return state ? state.waypoints.map((w) => ({ east_m: w.east_m, north_m: w.north_m })) : []; }
  function syncDraft() {
    if (editing || !state) return;
    const key = JSON.stringify(state.waypoints);
    if (key !== draftKey) { draftKey = key; draft = robotWaypoints(); drawWaypoints(); }
    else updateWaypointClasses();
  }
  function wpClass(i) {
    if (editing || !state || !state.mission) return editing ? "draft" : "";
    const m = state.mission;
    if (m.done || i < m.waypoint_index) return "reached";
    return i === m.waypoint_index ? "current" : "";
  }
  function drawWaypoints() {
    wpLayer.clearLayers();
    draft.forEach((w, i) => {
      const mk = L.marker([w.north_m, w.east_m], { draggable: true, title: `waypoint ${i + 1}`,
        icon: L.divIcon({ className: "wpicon " + wpClass(i), html: String(i + 1), iconSize: [22, 22], iconAnchor: [11, 11] }) });
      mk.on("dragstart", startEditing);
      mk.on("dragend", () => { const p = mk.getLatLng(); draft[i] = { east_m: +p.lng.toFixed(2), north_m: +p.lat.toFixed(2) }; drawWaypoints(); });
      mk.addTo(wpLayer);
    });
    routeLine.setLatLngs(draft.map((w) => [w.north_m, w.east_m]));
    const ol = $("wplist");
    ol.innerHTML = draft.map((w, i) => {
      const [lat, lon] = hello ? toGeo(w.east_m, w.north_m) : [0, 0];
      return `<li class="${wpClass(i)}" data-i="${i}">E ${fmt(w.east_m, 1)} N ${fmt(w.north_m, 1)} m · ${hello ? geoText(lat, lon) : ""} ` +
        `<button data-act="up" title="earlier">↑</button><button data-act="down" title="later">↓</button>` +
        `<button data-act="del" title="delete">✕</button></li>`;
    }).join("") || `<li class="muted" style="list-style:none">no waypoints — click the map to add some</li>`;
    $("wpstate").textContent = editing ? "(edited, not sent yet)" : state && state.mission
      ? `(robot's list; ${state.mission.done ? "all reached" : "target " + Math.min(state.mission.waypoint_index + 1, state.mission.waypoints_total) + " of " + state.mission.waypoints_total})` : "";
  }
  function updateWaypointClasses() {
    const items = $("wplist").querySelectorAll("li[data-i]");
    items.forEach((li) => { li.className = wpClass(+li.dataset.i); });
    let i = 0;
    wpLayer.eachLayer((mk) => { const el = mk.getElement && mk.getElement(); if (el) el.className = el.className.replace(/\b(current|reached|draft)\b/g, "").trim() + " " + wpClass(i); i++; });
    if (!editing) drawWaypointsTitle();
  }
  function drawWaypointsTitle() {
    if (state && state.mission) $("wpstate").textContent = `(robot's list; ${state.mission.done ? "all reached" : "target " + Math.min(state.mission.waypoint_index + 1, state.mission.waypoints_total) + " of " + state.mission.waypoints_total})`;
  }
  $("wplist").addEventListener("click", (e) => {
    const b = e.target.closest("button"); if (!b) return;
    const i = +b.closest("li").dataset.i; startEditing();
    if (b.dataset.act === "del") draft.splice(i, 1);
    else if (b.dataset.act === "up" && i > 0) [draft[i - 1], draft[i]] = [draft[i], draft[i - 1]];
    else if (b.dataset.act === "down" && i < draft.length - 1) [draft[i + 1], draft[i]] = [draft[i], draft[i + 1]];
    drawWaypoints();
  });
  $("wp-send").addEventListener("click", () => {
    const msg = $("wpmsg");
    msg.className = "small"; msg.textContent = "sending…";
    send({ type: "waypoints", waypoints: draft.map((w) => ({ east_m: w.east_m, north_m: w.north_m })) }, (r) => {
      if (r.type === "ack") { msg.className = "small ok"; msg.textContent = `sent ${r.waypoints} waypoints`; editing = false; draftKey = ""; syncDraft(); }
      else { msg.className = "small bad"; msg.textContent = "refused: " + r.reason; }
    });
  });
  $("wp-reset").addEventListener("click", () => { editing = false; draftKey = ""; $("wpmsg").textContent = ""; syncDraft(); });
  $("wp-clear").addEventListener("click", () => { startEditing(); draft = []; drawWaypoints(); });

  // ---------------------------------------------------------------- victims
  let victimsVersion = -1;
  const colour = (kind) => (hello && hello.colours[kind]) || "#888";
  function renderVictims() {
    if (state.victims_version === victimsVersion) return;
    victimsVersion = state.victims_version;
    const vs = state.victims.slice();
    const rank = (v) => (v.decision === null ? 0 : v.decision === "confirmed" ? 1 : 2);
    vs.sort((a, b) => rank(a) - rank(b) || b.victim_id - a.victim_id);
    const n = (d) => state.victims.filter((v) => v.decision === d).length;
    $("vcount").textContent = state.victims.length ? `(${state.victims.length}: ${n(null)} to check, ${n("confirmed")} confirmed, ${n("dismissed")} dismissed)` : "";
    $("victims").innerHTML = vs.map((v) => {
      const tag = v.decision === "confirmed" ? `<span class="tag confirmed">confirmed</span>` : v.decision === "dismissed"
        ? `<span class="tag dismissed">dismissed</span>` : `<span class="tag open">to check</span>`;
      const img = v.has_snapshot ? `<img src="${esc(withTok(v.snapshot))}" alt="snapshot of victim ${v.victim_id}">` : `<div class="noimg">no snapshot</div>`;
      const acts = v.decision === null
        ? `<button class="good" data-act="confirmed">Confirm</button><button data-act="dismissed">Dismiss</button>`
        : `<button data-act="undo">Undo ${v.decision === "confirmed" ? "confirm" : "dismiss"}</button>`;
      return `<div class="victim ${v.decision || ""}" data-id="${v.victim_id}" style="border-left-color:${colour(v.kind)}">${img}<div class="facts">` +
        `<b>#${v.victim_id} ${esc(v.kind)}</b> ${tag}<br>first seen ${esc(v.first_seen)} · ${v.sightings} sightings` +
        `${v.received ? ` · updated ${esc(v.received.slice(11, 19))} UTC` : ""}<br>` +
        `${geoText(v.lat_deg, v.lon_deg)}${v.position_sigma_m !== null ? ` (±${fmt(v.position_sigma_m, 1)} m)` : ""}<br>` +
        `E ${fmt(v.east_m, 1)} N ${fmt(v.north_m, 1)} m · confidence ${fmt(v.confidence, 2)}` +
        `<div class="acts">${acts}</div></div></div>`;
    }).join("") || `<div class="muted">no victim reported yet</div>`;
    victimLayer.clearLayers();
    state.victims.forEach((v) => {
      const cls = "vicon " + (v.decision || "");
      L.marker([v.north_m, v.east_m], { title: `victim ${v.victim_id}`, icon: L.divIcon({ className: cls, iconSize: [16, 16], iconAnchor: [8, 8],
        html: `<div style="width:100%;height:100%;background:${colour(v.kind)}"></div>` }) })
        .bindTooltip(`#${v.victim_id} ${v.kind}${v.decision ? " · " + v.decision : ""}`, { permanent: v.decision === "confirmed", direction: "right", offset: [8, 0] })
        .on("click", () => { const el = document.querySelector(`.victim[data-id="${v.victim_id}"]`); if (el) el.scrollIntoView({ block: "nearest" }); })
        .addTo(victimLayer);
    });
  }
  $("victims").addEventListener("click", (e) => {
    const card = e.target.closest(".victim"); if (!card) return;
    const id = +card.dataset.id, b = e.target.closest("button");
    if (b) { send({ type: "decision", victim_id: id, decision: b.dataset.act === "undo" ? null : b.dataset.act }); return; }
    const v = state.victims.find((x) => x.victim_id === id);
    if (v) { userMoved = true; map.panTo([v.north_m, v.east_m]); }
  });

  // ---------------------------------------------------------------- camera
  // Each frame is fetched as soon as the station has it (?after= the one drawn: the station answers with
  // the next). What the page measures (window.sarbotStats): the frames it draws per second over the last
  // 5 s, and each frame's latency from the station receiving it off the bus (X-Frame-Received-Ns, the
  // station's wall clock) to the page having it decoded and painted (the page's clock, put on the
  // station's by the ping: offset from the round trip with the least delay of the last 20), and the
  // part of it the frame spent at the station (X-Station-Ns: when it was sent; the station holds a frame
  // until the detector's boxes for it came, up to 1 s). The robot's stamps (its own, simulated clock)
  // are not compared with any wall clock.
  let camStamp = null, camOverlay = false, camUrl = null, camAbort = null;
  const drawn = [], latencies = [], states = [], offsets = [];
  const wallMs = () => performance.timeOrigin + performance.now();
  const offsetMs = () => { // station's clock minus the page's (ms): 0 until the first pong
    if (!offsets.length) return 0;
    return offsets.reduce((a, b) => (b.rtt < a.rtt ? b : a)).offset;
  };
  const median = (xs) => { if (!xs.length) return null; const v = xs.slice().sort((a, b) => a - b), k = v.length >> 1; return v.length % 2 ? v[k] : (v[k - 1] + v[k]) / 2; };
  function recent(times, span_ms) { const t = wallMs(); while (times.length && t - times[0] > span_ms) times.shift(); return times; }
  function rate(times) { // per second over the last 5 s (0 with none; from the span between the first and last)
    recent(times, 5000);
    if (times.length < 2) return times.length ? 0.2 : 0;
    return (times.length - 1) / ((times[times.length - 1] - times[0]) / 1000);
  }
  function stats() {
    const lat = latencies.map((l) => l.ms);
    return {
      camera_fps: rate(drawn), frames_drawn: framesDrawn, state_hz: rate(states),
      latency_ms: lat.length ? { last: lat[lat.length - 1], median: median(lat), max: Math.max(...lat), n: lat.length,
        median_at_station: median(latencies.map((l) => l.held)), median_delivery: median(latencies.map((l) => l.delivery)) } : null,
      station_camera_fps: state && state.camera ? state.camera.fps : null,
      clock_offset_ms: offsets.length ? offsetMs() : null, rtt_ms: rtt,
      measures: "camera_fps: frames the page drew per second over the last 5 s; latency_ms: from the station " +
        "receiving each frame off the bus (its wall clock) to the page having drawn it (the page's clock on the " +
        "station's, by the ping), over the last 50 frames; of it median_at_station: until the station sent it (it " +
        "waits for the detector's boxes of the frame), median_delivery: from then to drawn; station_camera_fps: " +
        "frames the station gets from the robot per second (its last 30); state_hz: live states received per second",
    };
  }
  let framesDrawn = 0;
  window.sarbotStats = stats;
  exposed.stats = stats;
  function camLoop() {
    const overlay = $("overlay").checked;
    const after = camStamp !== null && overlay === camOverlay ? `&after=${camStamp}` : "";
    camAbort = new AbortController();
    let again = 0;
    fetch(withTok(`api/camera.jpg?overlay=${overlay ? 1 : 0}${after}`), { cache: "no-store", signal: camAbort.signal }).then((r) => {
      if (!r.ok) throw new Error("HTTP " + r.status);
      const stamp = +r.headers.get("X-Frame-Stamp-Ns"), rec = r.headers.get("X-Frame-Received-Ns"), sent = +r.headers.get("X-Station-Ns");
      if (stamp === camStamp && overlay === camOverlay) return null; // no newer frame came meanwhile
      camStamp = stamp; camOverlay = overlay;
      return r.blob().then((b) => ({ b, rec: rec ? +rec / 1e6 : null, sent: sent / 1e6 }));
    }).then((got) => {
      if (!got) return null;
      const u = URL.createObjectURL(got.b), im = $("cam");
      im.src = u;
      return im.decode().then(() => new Promise((done) => requestAnimationFrame(() => {
        const t = wallMs();
        $("camnone").hidden = true;
        if (camUrl) URL.revokeObjectURL(camUrl);
        camUrl = u;
        drawn.push(t); framesDrawn++;
        if (got.rec !== null) {
          const t_st = t + offsetMs(); // the page's time on the station's clock
          latencies.push({ ms: t_st - got.rec, held: got.sent - got.rec, delivery: t_st - got.sent });
          if (latencies.length > 50) latencies.shift();
        }
        done();
      })));
    }).catch(() => { again = 500; }).finally(() => setTimeout(camLoop, again));
  }
  $("overlay").addEventListener("change", () => { if (camAbort) camAbort.abort(); });
  camLoop();
  function renderCamera() {
    const c = state.camera;
    if (!c) { $("caminfo").textContent = "no image yet"; return; }
    const stale = c.age_s > 2 ? " (OLD)" : "", st = stats();
    const lat = st.latency_ms ? `${st.latency_ms.median.toFixed(0)} ms station → page` : "– ms";
    $("caminfo").textContent = `${c.width}×${c.height} · station gets ${c.fps === null ? "–" : fmt(c.fps, 1)} fps, page draws ${fmt(st.camera_fps, 1)} fps · ` +
      `${lat} · ${fmt(c.age_s, 1)} s old${stale} · ${state.detections.length} detection${state.detections.length === 1 ? "" : "s"}`;
  }

  // ---------------------------------------------------------------- control: mode, e-stop, fusion
  document.querySelectorAll("button.seg").forEach((b) => b.addEventListener("click", () => send({ type: "mode", mode: b.dataset.mode })));
  function estop(engaged) {
    const cmd = { type: "estop", engaged };
    send(Object.assign({}, cmd));
    post(cmd); // and over HTTP: it must get through
    $("estop").classList.toggle("latched", engaged);
  }
  $("estop").addEventListener("click", () => estop(!$("estop").classList.contains("latched")));
  document.addEventListener("keydown", (e) => { if (e.key === "Escape") { e.preventDefault(); estop(true); } });
  $("lam").addEventListener("input", () => { $("lamval").textContent = (+$("lam").value).toFixed(2); fusionTouched = true; });
  let fusionTouched = false;
  const usesLam = () => hello && hello.limits.lambda_strategies.includes($("strategy").value);
  $("strategy").addEventListener("change", () => { fusionTouched = true; $("lam").disabled = !usesLam(); });
  $("fusion-apply").addEventListener("click", () => {
    send({ type: "fusion", strategy: $("strategy").value, lam: usesLam() ? +$("lam").value : null }, (r) => {
      $("fusioninfo").textContent = r.type === "ack" ? `sent: ${r.strategy}, λ ${fmt(r.lam, 2)}` : "refused: " + r.reason;
    });
    fusionTouched = false;
  });
  function renderControl() {
    const mode = state.mission ? state.mission.mode : state.control.mode;
    document.querySelectorAll("button.seg").forEach((b) => b.classList.toggle("on", b.dataset.mode === mode));
    const latched = state.control.estop;
    const b = $("estop");
    b.classList.toggle("latched", latched);
    b.textContent = latched ? "E-STOP LATCHED · click to release" : "E-STOP";
    const f = state.fused;
    if (f) {
      if (!fusionTouched && document.activeElement !== $("strategy") && document.activeElement !== $("lam")) {
        $("strategy").value = f.strategy;
        $("lam").disabled = !usesLam();
        if (f.lam !== null) { $("lam").value = f.lam; $("lamval").textContent = fmt(f.lam, 2); }
      }
      if (!$("fusioninfo").textContent.startsWith("refused"))
        $("fusioninfo").textContent = `robot runs: ${f.strategy}${f.lam !== null ? ", λ " + fmt(f.lam, 2) : ""} · v ${fmt(f.v_mps, 2)} m/s, α ${fmt(f.alpha_rad, 2)} rad`;
    }
    const m = state.mission;
    $("mission").textContent = m ? `${m.mode} · ${m.done ? "mission done" : `waypoint ${Math.min(m.waypoint_index + 1, m.waypoints_total)}/${m.waypoints_total}`}` +
      `${m.status && !m.status.startsWith("to waypoint") ? " · " + m.status : ""}${m.estop ? " · E-STOP" : ""}${m.restored ? " (last known)" : ""}` : "no mission state yet";
    $("mission").className = "chip" + (m && m.estop ? " bad" : "");
    // what the base does (wheel odometry), then what control asks of the motors (not the same: caps, e-stop, slip)
    const mo = state.motors, base = state.base;
    const held = state.control.estop || (m && m.estop);
    let sp = base ? `base ${fmt(base.v_mps, 2)} m/s, ${fmt(base.yaw_rate_radps, 2)} rad/s (odometry${base.age_s > 2 ? ", OLD" : ""})`
      : "base speed unknown (no odometry)";
    if (held) sp += " · motors held by the e-stop";
    else if (mo) sp += ` · control asks ${fmt(mo.v_mps, 2)} m/s${mo.reason ? " (" + mo.reason + ")" : ""}`;
    $("speed").textContent = sp;
    $("speed").className = "chip" + (held ? " bad" : "");
    $("speed").hidden = !mo && !base;
    $("refusals").innerHTML = state.refusals.length ? state.refusals.slice().reverse().map((r) =>
      `<div>${new Date(r[0] / 1e6).toLocaleTimeString()} · ${esc(r[1])}</div>`).join("") : "none";
  }

  // ---------------------------------------------------------------- joystick: on-screen pad, keyboard, Gamepad API
  const stick = { x: 0, y: 0, src: "" }, keys = new Set();
  let dragging = false, wasActive = false;
  const pad = $("stick");
  function padPoint(e) {
    const r = pad.getBoundingClientRect(), cx = r.width / 2, rad = r.width / 2 - 12;
    let x = (e.clientX - r.left - cx) / rad, y = -(e.clientY - r.top - cx) / rad;
    const n = Math.hypot(x, y); if (n > 1) { x /= n; y /= n; }
    return [x, y];
  }
  pad.addEventListener("pointerdown", (e) => { dragging = true; pad.setPointerCapture(e.pointerId); [stick.x, stick.y] = padPoint(e); });
  pad.addEventListener("pointermove", (e) => { if (dragging) [stick.x, stick.y] = padPoint(e); });
  const release = () => { dragging = false; stick.x = stick.y = 0; };
  pad.addEventListener("pointerup", release);
  pad.addEventListener("pointercancel", release);
  const KEYS = { ArrowUp: [0, 1], w: [0, 1], W: [0, 1], ArrowDown: [0, -1], s: [0, -1], S: [0, -1], ArrowLeft: [-1, 0], a: [-1, 0], A: [-1, 0], ArrowRight: [1, 0], d: [1, 0], D: [1, 0] };
  document.addEventListener("keydown", (e) => {
    if (e.target.tagName === "INPUT" || e.target.tagName === "SELECT") return;
    if (KEYS[e.key]) { keys.add(e.key); e.preventDefault(); }
  });
  document.addEventListener("keyup", (e) => keys.delete(e.key));
  window.addEventListener("blur", () => keys.clear());
  function currentStick() {
    if (dragging) return [stick.x, stick.y, "pad"];
    const gps = navigator.getGamepads ? Array.from(navigator.getGamepads()).filter(Boolean) : [];
    $("padinfo").textContent = gps.length ? `gamepad: ${gps[0].id.slice(0, 40)}` : "no gamepad";
    if (gps.length) {
      const gx = gps[0].axes[0] || 0, gy = -(gps[0].axes[1] || 0);
      if (Math.hypot(gx, gy) > 0.15) return [gx, gy, "gamepad"];
    }
    if (keys.size) {
      let x = 0, y = 0;
      keys.forEach((k) => { x += KEYS[k][0]; y += KEYS[k][1]; });
      const n = Math.hypot(x, y);
      if (n > 0) return [0.7 * x / n, 0.7 * y / n, "keyboard"];
    }
    return [0, 0, ""];
  }
  function drawPad(x, y) {
    const g = pad.getContext("2d"), c = pad.width / 2, rad = c - 12;
    g.clearRect(0, 0, pad.width, pad.height);
    g.strokeStyle = "#8b97a2"; g.beginPath(); g.arc(c, c, rad, 0, 7); g.moveTo(c - rad, c); g.lineTo(c + rad, c); g.moveTo(c, c - rad); g.lineTo(c, c + rad); g.stroke();
    g.fillStyle = "#5f6b76"; g.font = "10px sans-serif"; g.fillText("forward", c - 18, 10);
    g.fillStyle = x || y ? "#1f5fa8" : "#9aa5ae"; g.beginPath(); g.arc(c + x * rad, c - y * rad, 12, 0, 7); g.fill();
  }
  setInterval(() => {
    const [x, y, src] = currentStick(), n = Math.min(1, Math.hypot(x, y));
    drawPad(x, y);
    const active = n > 0.05;
    if (!hello) return;
    const lim = hello.limits;
    if (active) {
      const v = +(n * lim.v_max_mps).toFixed(3);
      let a = Math.atan2(-x, y); a = Math.max(-lim.alpha_max_rad, Math.min(lim.alpha_max_rad, a));
      send({ type: "joystick", v_mps: v, alpha_rad: +a.toFixed(3) });
      $("stickinfo").textContent = `${src}: v ${v.toFixed(2)} m/s · α ${a >= 0 ? "+" : ""}${a.toFixed(2)} rad (${Math.abs(a) < 0.05 ? "ahead" : a > 0 ? "left" : "right"})`;
    } else if (wasActive) {
      send({ type: "joystick", v_mps: 0, alpha_rad: 0 });
      $("stickinfo").textContent = "stick released (sent a stop)";
    }
    wasActive = active;
  }, 100);

  // ---------------------------------------------------------------- behaviour weights over time (uPlot)
  const WCOL = { obey_joystick: "#8e44ad", avoid_obstacles: "#e0502a", go_to_goal: "#1f9d3a" };
  const WH = 120, AXIS = { stroke: "#5f6b76", font: "10px system-ui, sans-serif", grid: { stroke: "#dde2e7", width: 1 },
    ticks: { stroke: "#dde2e7", width: 1, size: 3 } };
  let chart = null, chartKey = null;
  exposed.weightsChart = () => chart;
  // the last 20..120 s, in steps of 10 s, ending at the newest point (as much history as there is)
  const spanOf = (min, max) => Math.max(20, Math.min(120, Math.ceil((max - min) / 10) * 10));
  function makeChart() {
    const el = $("weights");
    chart = new uPlot({
      width: el.clientWidth, height: WH, padding: [6, 16, 0, 0], // room for the top and "now" labels
      legend: { show: false }, cursor: { show: false }, // a live chart: no hover, no zoom; #wlegend has the current weights
      scales: { x: { time: false, range: (u, min, max) => (max === null ? [-20, 0] : [max - spanOf(min, max), max]) },
        y: { range: [0, 1] } },
      axes: [
        // the robot's clock can be anything (the epoch, the simulation's start): ticks are counted back from the newest point
        { ...AXIS, size: 22, splits: (u, i, min, max) => { const st = max - min > 60 ? 20 : 10, s = [];
            for (let v = max; v >= min - 1e-6; v -= st) s.unshift(v); return s; },
          values: (u, splits) => splits.map((v) => (v === u.scales.x.max ? "now" : `−${Math.round(u.scales.x.max - v)} s`)) },
        { ...AXIS, size: 28, splits: () => [0, 0.5, 1], values: (u, splits) => splits.map((v) => v.toFixed(1)) },
      ],
      series: [{}, ...hello.behaviours.map((b) => ({ label: b.replace(/_/g, " "), stroke: WCOL[b] || "#333", width: 2,
        points: { show: false } }))],
    }, [[], ...hello.behaviours.map(() => [])], el);
    // the chart follows its container's width (uPlot only sizes itself when asked)
    new ResizeObserver(() => { if (chart && el.clientWidth !== chart.width) chart.setSize({ width: el.clientWidth, height: WH }); }).observe(el);
  }
  function renderWeights() {
    if (!chart) makeChart();
    const ws_ = state.weights, n = ws_.length;
    $("wnone").hidden = n > 0;
    // the station sends the whole history each time: hand it to uPlot only when it changed
    const key = n ? `${n} ${ws_[0][0]} ${ws_[n - 1][0]}` : "";
    if (key !== chartKey) {
      chartKey = key;
      chart.setData([ws_.map((p) => p[0]), ...hello.behaviours.map((b, k) => ws_.map((p) => p[k + 1]))]);
    }
    const cur = state.fused ? state.fused.weights : {};
    $("wlegend").innerHTML = hello.behaviours.map((b) => `<span><i class="sw" style="border-color:${WCOL[b]};background:${WCOL[b]}"></i>${b.replace(/_/g, " ")} ${fmt(cur[b], 2)}</span>`).join(" ");
  }

  // ---------------------------------------------------------------- the whole page
  function onHello() {
    $("robot").textContent = hello.robot;
    document.title = `sarbot station · ${hello.robot}`;
    $("strategy").innerHTML = hello.limits.strategies.map((s) => `<option>${esc(s)}</option>`).join("");
    $("legend").innerHTML = "Boxes: " + Object.entries(hello.colours).map(([k, c]) => `<span><i class="sw" style="border-color:${c}"></i>${esc(k)}</span>`).join(" ");
    $("exp-csv").href = withTok("api/victims.csv");
    $("exp-geojson").href = withTok("api/victims.geojson");
    const bg = hello.background;
    if (bg && (!siteLayer || siteLayer._url !== withTok(bg.url))) {
      if (siteLayer) siteLayer.remove();
      siteLayer = L.imageOverlay(withTok(bg.url), bg.bounds, { pane: "site", interactive: false, className: "sitebg", opacity: 0.7 });
      if ($("sitebg").checked) siteLayer.addTo(map);
      const [[s, w], [n, e]] = bg.bounds;
      $("bginfo").textContent = `under the map: ${bg.source}, ${(e - w).toFixed(0)}×${(n - s).toFixed(0)} m`;
    } else if (!bg) $("bginfo").textContent = "no picture of the site under the map (the station was given none)";
    $("sitebg").disabled = !bg;
  }
  $("sitebg").addEventListener("change", () => { if (siteLayer) { if ($("sitebg").checked) siteLayer.addTo(map); else siteLayer.remove(); } });
  function render() {
    if (!hello) return;
    renderControl();
    renderCamera();
    renderWeights();
    trackLine.setLatLngs(state.track.map((p) => [p[1], p[0]]));
    pathLine.setLatLngs(state.path.map((p) => [p[1], p[0]]));
    if (state.pose) {
      const ll = [state.pose.y_m, state.pose.x_m];
      if (!robotMarker) robotMarker = L.marker(ll, { icon: robotIcon(state.pose.yaw_rad), interactive: false, zIndexOffset: 1000 }).addTo(map);
      else { robotMarker.setLatLng(ll); robotMarker.setIcon(robotIcon(state.pose.yaw_rad)); }
    }
    if (state.grid && state.grid.stamp_ns !== gridStamp) {
      gridStamp = state.grid.stamp_ns;
      const url = withTok(`api/grid.png?s=${gridStamp}`), bounds = L.latLngBounds(state.grid.bounds);
      if (!gridLayer) { gridLayer = L.imageOverlay(url, bounds, { opacity: 0.85, interactive: false }).addTo(map); gridLayer.bringToBack(); }
      else { gridLayer.setBounds(bounds); gridLayer.setUrl(url); }
    }
    syncDraft();
    renderVictims();
    fit(false);
    showLink();
  }
  connect();
})();
