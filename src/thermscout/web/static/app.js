// thermscout operator console: live false-colour view, readouts, victims, alarms, figures 7-9.
// Plain JavaScript, no build step, nothing loaded from elsewhere.
"use strict";

const $ = (id) => document.getElementById(id);
const params = new URLSearchParams(location.search);
const TOKEN = params.get("token") || sessionStorage.getItem("thermscout-token") || "";
if (TOKEN) sessionStorage.setItem("thermscout-token", TOKEN);

function withToken(url) {
  if (!TOKEN) return url;
  return url + (url.includes("?") ? "&" : "?") + "token=" + encodeURIComponent(TOKEN);
}
async function api(path, options = {}) {
  const headers = Object.assign({}, options.headers || {});
  if (TOKEN) headers["Authorization"] = "Bearer " + TOKEN;
  const r = await fetch(path, Object.assign({}, options, { headers }));
  if (!r.ok) throw new Error(path + ": HTTP " + r.status);
  return r;
}
const fmt = (v, digits = 1, unit = "") => (v === null || v === undefined || Number.isNaN(v)) ? "–" : v.toFixed(digits) + unit;

// ---- state --------------------------------------------------------------------------------
const S = {
  ws: null, retryMs: 500, session: -1, palette: "iron", rgb: {},
  header: null, bitmap: null, w: 0, h: 0,
  probe: null, cursor: null, box: null, drag: null,
  victims: [], selected: null, alarms: new Map(),
  drawn: 0, fpsCount: 0, fpsT0: performance.now(), latencyMs: null,
};
window.consoleStats = { framesDrawn: 0, lastSeq: 0, latencyMs: null, fps: 0, connected: false, messages: 0, latencies: [] };

// ---- palettes and colour bar ----------------------------------------------------------------
async function loadPalettes() {
  const data = await (await api("/api/palettes")).json();
  S.rgb = data.rgb;
  const sel = $("palette");
  sel.innerHTML = "";
  for (const name of data.palettes) {
    const o = document.createElement("option");
    o.value = o.textContent = name;
    sel.appendChild(o);
  }
  sel.value = S.palette = data.default;
}
$("palette").addEventListener("change", (e) => {
  S.palette = e.target.value;
  send({ type: "palette", palette: S.palette });
  drawColorbar();
});

function drawColorbar() {
  const c = $("colorbar"), g = c.getContext("2d");
  const lut = S.rgb[S.palette];
  g.clearRect(0, 0, c.width, c.height);
  if (!lut) return;
  const top = 8, bottom = c.height - 8, barW = 16;
  for (let y = top; y <= bottom; y++) {
    const level = Math.round(255 * (bottom - y) / (bottom - top));
    const [r, gg, b] = lut[level];
    g.fillStyle = `rgb(${r},${gg},${b})`;
    g.fillRect(0, y, barW, 1);
  }
  const span = S.header && S.header.span_c;
  g.fillStyle = "#e6e9ee";
  g.font = "12px system-ui, sans-serif";
  g.textBaseline = "middle";
  if (!span) { g.fillText(S.header ? "AGC" : "", barW + 4, top + 6); return; }
  const n = 6;
  for (let i = 0; i < n; i++) {
    const f = i / (n - 1), y = top + f * (bottom - top);
    g.fillRect(barW, Math.round(y), 4, 1);
    g.fillText((span[1] - f * (span[1] - span[0])).toFixed(1) + " °C", barW + 6, y);
  }
}

// ---- WebSocket ------------------------------------------------------------------------------
function send(msg) { if (S.ws && S.ws.readyState === 1) S.ws.send(JSON.stringify(msg)); }

function connect() {
  const proto = location.protocol === "https:" ? "wss:" : "ws:";
  const ws = new WebSocket(withToken(`${proto}//${location.host}/ws`));
  ws.binaryType = "arraybuffer";
  S.ws = ws;
  ws.onopen = () => {
    S.retryMs = 500;
    setPill("conn", "connected", "ok");
    window.consoleStats.connected = true;
    send({ type: "palette", palette: S.palette });
    if (S.cursor) send({ type: "probe", x: S.cursor[0], y: S.cursor[1] });
    if (S.box) send({ type: "box", xywh: S.box });
    if (S.selected !== null) send({ type: "select", id: S.selected });
  };
  ws.onclose = () => {
    window.consoleStats.connected = false;
    setPill("conn", "reconnecting…", "off");
    setTimeout(connect, S.retryMs);             // a page left open survives a station restart
    S.retryMs = Math.min(5000, S.retryMs * 2);
  };
  ws.onmessage = (ev) => {
    window.consoleStats.messages++;
    if (typeof ev.data === "string") onEvent(JSON.parse(ev.data));
    else onFrame(ev.data);
  };
}

async function onFrame(buf) {
  const n = new DataView(buf).getUint32(0, false);
  const header = JSON.parse(new TextDecoder().decode(new Uint8Array(buf, 4, n)));
  let bitmap;
  try {
    bitmap = await createImageBitmap(new Blob([new Uint8Array(buf, 4 + n)], { type: "image/jpeg" }));
  } catch (e) { send({ type: "got" }); return; }
  if (S.bitmap) S.bitmap.close();
  S.bitmap = bitmap;
  const sizeChanged = header.w !== S.w || header.h !== S.h;
  S.header = header; S.w = header.w; S.h = header.h;
  if (sizeChanged) fitStage();
  if (header.probe) showProbe(header.probe);
  drawFrame();
  if (sizeChanged || !S.colorbarSpan || String(header.span_c) !== S.colorbarSpan) {
    S.colorbarSpan = String(header.span_c);
    drawColorbar();
  }
  send({ type: "got", seq: header.seq });   // one credit back: the server may send the next frame
  S.latencyMs = Date.now() - header.t_pub_ms;
  S.drawn++; S.fpsCount++;
  const st = window.consoleStats;
  st.framesDrawn = S.drawn; st.lastSeq = header.seq; st.latencyMs = S.latencyMs;
  st.latencies.push(S.latencyMs);
  if (st.latencies.length > 1000) st.latencies.shift();
  $("nosignal").hidden = true;
  $("dropped").textContent = header.dropped;
  $("fps-in").textContent = header.fps_in.toFixed(1);
  $("mode").textContent = header.mode || "view only";
  $("frame-readout").textContent = `#${header.index}  t = ${header.t_s.toFixed(2)} s  ${header.w}×${header.h}`;
  const hot = header.hot;
  $("hot-readout").textContent = hot ? `${hot.temp_c !== undefined ? fmt(hot.temp_c, 2, " °C") : "level " + hot.level} at (${hot.x}, ${hot.y})` : "–";
  if (S.victims.length) renderVictims();
}

setInterval(() => {
  const now = performance.now(), fps = 1000 * S.fpsCount / (now - S.fpsT0);
  S.fpsCount = 0; S.fpsT0 = now;
  window.consoleStats.fps = fps;
  $("fps").textContent = fps.toFixed(1);
  $("latency").textContent = S.latencyMs === null ? "–" : Math.max(0, S.latencyMs).toFixed(0);
}, 1000);

function onEvent(m) {
  switch (m.type) {
    case "hello":
      if (m.boot !== S.boot || m.session !== S.session) { S.boot = m.boot; newSession(m.session); }
      setSource(m.status, m.detail);
      break;
    case "session": newSession(m.session); break;
    case "status": setSource(m.status, m.detail); break;
    case "probe": showProbe(m); break;
    case "victims": S.victims = m.victims; renderVictims(); break;
    case "alarm": addAlarm(m.alarm, true); break;
    case "ack": markAcked(m.id, m.acked_at); break;
    case "vitals": drawFigures(m.id, m.data); break;
    case "error": console.warn("console:", m.detail); break;
  }
}

function newSession(session) {
  S.session = session;
  S.victims = []; S.alarms.clear(); S.header = null;
  $("banners").innerHTML = ""; $("alarm-log").innerHTML = "";
  renderVictims(); renderAlarmLog();
  $("nosignal").hidden = false;
  loadAlarms();
}

function setPill(id, text, cls) { const p = $(id); p.textContent = text; p.className = "pill " + (cls || ""); }
function setSource(status, detail) {
  const text = { running: "live", ended: "source ended", waiting: "waiting for source" }[status] || status;
  setPill("source", detail ? `${text}: ${detail}` : text, status === "running" ? "ok" : "warn");
  if (status !== "running") $("nosignal").textContent = detail || text;
}

// ---- live view and overlays --------------------------------------------------------------
const VERDICT_COLOURS = { alive: "#2ee879", "no-vital-signs": "#ff5a5a", undetermined: "#ffd54a", tentative: "#9aa7b8" };

function drawFrame() {
  const c = $("video"), g = c.getContext("2d");
  const dpr = window.devicePixelRatio || 1;
  const cw = Math.round(c.clientWidth * dpr), ch = Math.round(c.clientHeight * dpr);
  if (c.width !== cw || c.height !== ch) { c.width = cw; c.height = ch; }
  g.imageSmoothingEnabled = true;
  if (S.bitmap) g.drawImage(S.bitmap, 0, 0, cw, ch); else { g.fillStyle = "#000"; g.fillRect(0, 0, cw, ch); }
  if (!S.header) return;
  const sx = cw / S.w, sy = ch / S.h;
  g.lineWidth = 2 * dpr;
  g.font = `${12 * dpr}px system-ui, sans-serif`;
  g.textBaseline = "bottom";
  for (const b of S.header.boxes) {
    const [x, y, w, h] = b.xywh, col = VERDICT_COLOURS[b.verdict] || "#fff";
    g.strokeStyle = col;
    g.setLineDash(b.id < 0 ? [6 * dpr, 4 * dpr] : []);
    g.strokeRect(x * sx, y * sy, w * sx, h * sy);
    const label = (b.id >= 0 ? `#${b.id} ` : "") + b.verdict + (b.bpm ? ` ${b.bpm.toFixed(0)} bpm` : "");
    const tw = g.measureText(label).width + 6 * dpr;
    g.fillStyle = "rgba(0,0,0,.65)";
    g.fillRect(x * sx, y * sy - 16 * dpr, tw, 16 * dpr);
    g.fillStyle = col;
    g.fillText(label, x * sx + 3 * dpr, y * sy - 2 * dpr);
  }
  g.setLineDash([]);
  const hot = S.header.hot;
  if (hot) {
    const hx = (hot.x + 0.5) * sx, hy = (hot.y + 0.5) * sy, r = 7 * dpr;
    g.strokeStyle = "#00e5ff";
    g.beginPath(); g.arc(hx, hy, r, 0, 2 * Math.PI);
    g.moveTo(hx - 2 * r, hy); g.lineTo(hx - r, hy); g.moveTo(hx + r, hy); g.lineTo(hx + 2 * r, hy);
    g.moveTo(hx, hy - 2 * r); g.lineTo(hx, hy - r); g.moveTo(hx, hy + r); g.lineTo(hx, hy + 2 * r);
    g.stroke();
  }
  const box = S.drag ? dragBox() : S.box;
  if (box) {
    g.strokeStyle = "#ffffff";
    g.setLineDash([5 * dpr, 3 * dpr]);
    g.strokeRect(box[0] * sx, box[1] * sy, box[2] * sx, box[3] * sy);
    g.setLineDash([]);
  }
}

function fitStage() {
  // The view keeps the source's aspect ratio: 640 px wide, at most 560 px high.
  let w = 640, h = Math.round(640 * S.h / S.w);
  if (h > 560) { h = 560; w = Math.round(560 * S.w / S.h); }
  const v = $("video"), bar = $("colorbar");
  v.style.width = w + "px"; v.style.height = h + "px";
  bar.style.height = h + "px"; bar.height = h;
}

function pixelAt(ev) {
  const c = $("video"), r = c.getBoundingClientRect();
  if (!S.w) return null;
  const x = Math.floor((ev.clientX - r.left) / r.width * S.w);
  const y = Math.floor((ev.clientY - r.top) / r.height * S.h);
  return [Math.min(S.w - 1, Math.max(0, x)), Math.min(S.h - 1, Math.max(0, y))];
}
function dragBox() {
  const [x0, y0] = S.drag.start, [x1, y1] = S.drag.end;
  return [Math.min(x0, x1), Math.min(y0, y1), Math.abs(x1 - x0) + 1, Math.abs(y1 - y0) + 1];
}
const video = $("video");
video.addEventListener("mousemove", (ev) => {
  const p = pixelAt(ev);
  if (!p) return;
  if (S.drag) { S.drag.end = p; drawFrame(); }
  if (!S.cursor || p[0] !== S.cursor[0] || p[1] !== S.cursor[1]) {
    S.cursor = p;
    send({ type: "probe", x: p[0], y: p[1] });
  }
});
video.addEventListener("mouseleave", () => { S.cursor = null; send({ type: "probe", x: null, y: null }); showProbe({}); });
video.addEventListener("mousedown", (ev) => {
  if (ev.button !== 0) return;
  const p = pixelAt(ev);
  if (p) S.drag = { start: p, end: p };
});
window.addEventListener("mouseup", () => {
  if (!S.drag) return;
  const b = dragBox();
  S.drag = null;
  if (b[2] >= 2 && b[3] >= 2) { S.box = b; send({ type: "box", xywh: b }); }
  drawFrame();
});
video.addEventListener("contextmenu", (ev) => { ev.preventDefault(); clearBox(); });
$("clear-box").addEventListener("click", clearBox);
function clearBox() { S.box = null; send({ type: "box", xywh: null }); $("box-readout").textContent = "drag on the image"; drawFrame(); }

function showProbe(p) {
  const el = $("cursor-readout");
  if (p.x === undefined || !S.cursor) {
    el.textContent = "–"; el.dataset.x = el.dataset.y = el.dataset.tempC = "";
  } else {
    const value = p.temp_c !== undefined ? p.temp_c.toFixed(2) + " °C" : "level " + p.level;
    el.textContent = `(${p.x}, ${p.y})  ${value}`;
    el.dataset.x = p.x; el.dataset.y = p.y; el.dataset.tempC = p.temp_c !== undefined ? p.temp_c : "";
  }
  if (p.box) {
    const u = p.box.units === "C" ? " °C" : "";
    const d = p.box.units === "C" ? 2 : 0;
    $("box-readout").textContent = `min ${p.box.min.toFixed(d)} · mean ${p.box.mean.toFixed(d === 0 ? 1 : 2)} · max ${p.box.max.toFixed(d)}${u}  [${p.box.xywh.join(", ")}]`;
  }
}
window.addEventListener("resize", drawFrame);

// ---- victims ------------------------------------------------------------------------------
let thumbStamp = 0;
setInterval(() => { thumbStamp++; }, 2000);

function renderVictims() {
  const tbody = document.querySelector("#victims tbody");
  const nowT = S.header ? S.header.t_s : null;
  $("no-victims").hidden = S.victims.length > 0;
  $("victim-count").textContent = S.victims.length ? `(${S.victims.length})` : "";
  const rows = new Map([...tbody.children].map((tr) => [tr.dataset.id, tr]));
  const seen = new Set();
  for (const v of S.victims) {
    const id = String(v.id);
    seen.add(id);
    let tr = rows.get(id);
    if (!tr) {
      tr = document.createElement("tr");
      tr.dataset.id = id;
      tr.innerHTML = `<td><img alt=""></td><td class="vid"></td><td><span class="verdict"></span></td>
        <td class="bpm"></td><td class="breath"></td><td class="conf"></td><td class="seen"></td>
        <td><canvas class="trend" width="120" height="28"></canvas></td>`;
      tr.addEventListener("click", () => selectVictim(v.id));
      tbody.appendChild(tr);
    }
    tr.classList.toggle("selected", S.selected === v.id);
    tr.querySelector(".vid").textContent = "#" + v.id;
    const badge = tr.querySelector(".verdict");
    badge.textContent = v.verdict; badge.className = "verdict " + v.verdict;
    tr.querySelector(".bpm").textContent = fmt(v.bpm, 0, " bpm");
    tr.querySelector(".breath").textContent = fmt(v.breaths_per_min, 0, " /min");
    tr.querySelector(".conf").textContent = v.confidence === null || v.confidence === undefined ? "–" : Math.round(100 * v.confidence) + " %";
    const ago = nowT !== null && v.last_seen_s !== undefined ? Math.max(0, nowT - v.last_seen_s) : null;
    tr.querySelector(".seen").textContent = v.visible ? "now" : (ago === null ? fmt(v.last_seen_s, 1, " s") : fmt(ago, 0, " s ago"));
    const img = tr.querySelector("img");
    if (v.has_thumb && img.dataset.stamp !== String(thumbStamp)) {
      img.dataset.stamp = String(thumbStamp);
      img.src = withToken(`/api/victims/${v.id}/thumb.jpg?palette=${S.palette}&s=${thumbStamp}`);
    }
    drawTrend(tr.querySelector(".trend"), v.trend || []);
  }
  for (const [id, tr] of rows) if (!seen.has(id)) tr.remove();
}

function drawTrend(c, pts) {
  const g = c.getContext("2d");
  g.clearRect(0, 0, c.width, c.height);
  if (pts.length < 2) { g.fillStyle = "#8b95a3"; g.font = "10px system-ui"; g.fillText(pts.length ? pts[0][1].toFixed(0) + " bpm" : "no rate yet", 2, 18); return; }
  const ts = pts.map((p) => p[0]), bs = pts.map((p) => p[1]);
  const t0 = Math.min(...ts), t1 = Math.max(...ts), b0 = Math.min(...bs) - 3, b1 = Math.max(...bs) + 3;
  g.strokeStyle = "#ff7a90"; g.lineWidth = 1.5; g.beginPath();
  pts.forEach(([t, b], i) => {
    const x = (t - t0) / Math.max(1e-6, t1 - t0) * (c.width - 2) + 1;
    const y = c.height - 2 - (b - b0) / (b1 - b0) * (c.height - 4);
    i ? g.lineTo(x, y) : g.moveTo(x, y);
  });
  g.stroke();
}

function selectVictim(id) {
  S.selected = S.selected === id ? null : id;
  send({ type: "select", id: S.selected });
  $("figures").hidden = S.selected === null;
  $("figures-title").textContent = `Vital signs of victim #${S.selected}`;
  $("figures-note").textContent = "collecting…";
  renderVictims();
}

// ---- alarms and clips ---------------------------------------------------------------------
async function loadAlarms() {
  try {
    const list = await (await api("/api/alarms")).json();
    for (const a of list) addAlarm(a, false);
  } catch (e) { console.warn(e); }
}

function alarmText(a) {
  const what = a.kind === "alive" ? "LIVING VICTIM" : "PERSON";
  const rate = a.bpm ? `, ${a.bpm.toFixed(0)} bpm` : "";
  const temp = a.temp_max_c !== null && a.temp_max_c !== undefined ? `, ${a.temp_max_c.toFixed(1)} °C` : "";
  return `Alarm ${a.id}: ${what} — victim #${a.victim_id} at t = ${a.t_s.toFixed(1)} s${temp}${rate}`;
}

function addAlarm(a, fresh) {
  const known = S.alarms.get(a.id);
  S.alarms.set(a.id, Object.assign(known || {}, a));
  if (!a.acked_at && !document.querySelector(`#banners [data-id="${a.id}"]`)) {
    const div = document.createElement("div");
    div.className = "banner"; div.dataset.id = a.id;
    div.innerHTML = `<span class="what"></span><button type="button" class="ack">Acknowledge</button>`;
    div.querySelector(".what").textContent = alarmText(a);
    div.querySelector(".ack").addEventListener("click", () => ackAlarm(a.id));
    $("banners").prepend(div);
  }
  renderAlarmLog();
}

async function ackAlarm(id) {
  try {
    const r = await (await api(`/api/alarms/${id}/ack`, { method: "POST" })).json();
    markAcked(id, r.acked_at);
  } catch (e) { console.warn("acknowledge failed", e); }
}

function markAcked(id, ackedAt) {
  const a = S.alarms.get(id);
  if (a) a.acked_at = ackedAt || a.acked_at || "acknowledged";
  const b = document.querySelector(`#banners [data-id="${id}"]`);
  if (b) b.remove();
  renderAlarmLog();
}

function renderAlarmLog() {
  const ul = $("alarm-log");
  ul.innerHTML = "";
  const list = [...S.alarms.values()].sort((a, b) => b.id - a.id);
  $("no-alarms").hidden = list.length > 0;
  for (const a of list) {
    const li = document.createElement("li");
    li.dataset.id = a.id;
    li.className = a.acked_at ? "acked" : "unacked";
    li.innerHTML = `<span class="what"></span><span class="dim state"></span><button type="button" class="play">clip</button>`;
    li.querySelector(".what").textContent = alarmText(a);
    li.querySelector(".state").textContent = a.acked_at ? "acknowledged" : "open";
    li.querySelector(".play").addEventListener("click", () => playClip(a));
    ul.appendChild(li);
  }
}

const P = { frames: [], fps: 10, i: 0, timer: null };
async function playClip(alarm) {
  let a = alarm;
  try { a = (await (await api("/api/alarms")).json()).find((x) => x.id === alarm.id) || alarm; } catch (e) { /* keep */ }
  $("player").hidden = false;
  $("player-title").textContent = `Alarm ${a.id} — victim #${a.victim_id}`;
  stopClip();
  P.frames = [];
  $("player").dataset.frames = "0";
  // The clip file appears once the recording after the alarm is complete; until then the
  // snapshot taken when the alarm was raised is shown.
  for (const [url, note] of [[a.clip_url, ""], [a.snapshot_url, " (snapshot; the clip is not complete yet)"]]) {
    if (!url) continue;
    try {
      const buf = await (await api(url.replace(/^\/clips\//, "/api/clips/"))).arrayBuffer();
      await loadClip(buf);
      $("player-title").textContent += note;
      return;
    } catch (e) { /* try the next */ }
  }
  $("clip-pos").textContent = "no clip yet";
}
async function loadClip(buf) {
  const n = new DataView(buf).getUint32(0, false);
  const head = JSON.parse(new TextDecoder().decode(new Uint8Array(buf, 4, n)));
  let off = 4 + n;
  const frames = [];
  for (const size of head.sizes) {
    frames.push(await createImageBitmap(new Blob([new Uint8Array(buf, off, size)], { type: "image/jpeg" })));
    off += size;
  }
  P.frames = frames; P.fps = head.fps; P.i = 0;
  const c = $("clip-canvas"); c.width = head.w; c.height = head.h;
  $("clip-seek").max = String(P.frames.length - 1);
  $("player").dataset.frames = String(P.frames.length);
  startClip();
}
function showClipFrame() {
  if (!P.frames.length) return;
  $("clip-canvas").getContext("2d").drawImage(P.frames[P.i], 0, 0);
  $("clip-seek").value = String(P.i);
  $("clip-pos").textContent = `${P.i + 1} / ${P.frames.length}`;
  $("player").dataset.shown = String(P.i + 1);
}
function startClip() {
  stopClip();
  $("clip-play").textContent = "pause";
  showClipFrame();
  P.timer = setInterval(() => { P.i = (P.i + 1) % P.frames.length; showClipFrame(); }, 1000 / P.fps);
}
function stopClip() { if (P.timer) clearInterval(P.timer); P.timer = null; $("clip-play").textContent = "play"; }
$("clip-play").addEventListener("click", () => (P.timer ? stopClip() : startClip()));
$("clip-seek").addEventListener("input", (e) => { stopClip(); P.i = Number(e.target.value); showClipFrame(); });
$("clip-close").addEventListener("click", () => { stopClip(); $("player").hidden = true; });

// ---- figures 7-9 (paper 000) ---------------------------------------------------------------
function drawFigures(id, d) {
  if (id !== S.selected) return;
  if (!d) { $("figures-note").textContent = "no vital-sign data for this victim yet"; return; }
  const ready = d.raw && d.raw.length > 1;
  $("figures-note").textContent = (ready ? `${d.raw.length} samples` : "collecting samples…") +
    (d.fps ? `, ${d.fps.toFixed(1)} fps` : "") + (d.bpm ? `, heart rate ${d.bpm.toFixed(0)} bpm` : "") +
    `  (frame t = ${fmt(d.frame_t_s, 1, " s")})`;
  $("figures").dataset.samples = ready ? String(d.raw.length) : "0";
  const t = d.t_s && d.t_s.length ? d.t_s : null;
  const x0 = t ? t[0] : 0, x1 = t ? t[t.length - 1] : 1;
  const series = [];
  if (ready) series.push({ y: normalise(d.raw), colour: "#8b95a3", label: "raw ROI mean" });
  if (d.filtered && d.filtered.length > 1) series.push({ y: normalise(d.filtered), colour: "#ff7a90", label: "filtered" });
  plot($("fig7"), series, { x0, x1, xlabel: "time (s)" });
  drawScalogram($("fig8"), d.scalogram, d.scalogram_freqs_hz, [x0, x1], d.band_hz);
  const spec = d.spectrum, freqs = d.spectrum_freqs_hz;
  $("figures").dataset.spectrum = spec ? String(spec.length) : "0";
  if (spec && freqs && spec.length > 1) {
    plot($("fig9"), [{ y: spec, colour: "#ffd54a", label: "power", x: freqs }],
      { x0: freqs[0], x1: freqs[freqs.length - 1], xlabel: "frequency (Hz)", marker: d.bpm ? d.bpm / 60 : null });
  } else plot($("fig9"), [], { x0: 0, x1: 1, xlabel: "frequency (Hz)" });
}
function normalise(a) {
  const v = a.filter((x) => x !== null);
  const mean = v.reduce((s, x) => s + x, 0) / Math.max(1, v.length);
  const sd = Math.sqrt(v.reduce((s, x) => s + (x - mean) ** 2, 0) / Math.max(1, v.length)) || 1;
  return a.map((x) => x === null ? null : (x - mean) / sd);
}
function plot(c, series, o) {
  const g = c.getContext("2d"), W = c.width, H = c.height, L = 34, B = 22;
  g.fillStyle = "#0d1014"; g.fillRect(0, 0, W, H);
  g.strokeStyle = "#2c333d"; g.strokeRect(L, 4, W - L - 4, H - B - 4);
  g.fillStyle = "#8b95a3"; g.font = "10px system-ui";
  if (o.xlabel) {
    g.fillText(fmt(o.x0, 1), L, H - 6); g.fillText(fmt(o.x1, 1), W - 28, H - 6);
    g.fillText(o.xlabel, W / 2 - 30, H - 6);
  }
  let lo = Infinity, hi = -Infinity;
  for (const s of series) for (const v of s.y) if (v !== null) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
  if (!(hi > lo)) { hi = lo + 1; }
  const px = (x) => L + (x - o.x0) / Math.max(1e-9, o.x1 - o.x0) * (W - L - 6);
  const py = (v) => 6 + (hi - v) / (hi - lo) * (H - B - 10);
  for (const s of series) {
    g.strokeStyle = s.colour; g.lineWidth = 1.3; g.beginPath();
    let started = false;
    s.y.forEach((v, i) => {
      if (v === null) return;
      const x = s.x ? s.x[i] : o.x0 + (o.x1 - o.x0) * i / Math.max(1, s.y.length - 1);
      started ? g.lineTo(px(x), py(v)) : g.moveTo(px(x), py(v));
      started = true;
    });
    g.stroke();
  }
  if (o.marker) {
    g.strokeStyle = "#2ee879"; g.setLineDash([4, 3]); g.beginPath();
    g.moveTo(px(o.marker), 4); g.lineTo(px(o.marker), H - B); g.stroke(); g.setLineDash([]);
    g.fillStyle = "#2ee879"; g.fillText(`${(o.marker * 60).toFixed(0)} bpm`, px(o.marker) + 3, 14);
  }
  let lx = L + 6;
  for (const s of series) { g.fillStyle = s.colour; g.fillText(s.label, lx, 16); lx += g.measureText(s.label).width + 12; }
}
function drawScalogram(c, scal, freqs, span, band) {
  const g = c.getContext("2d"), W = c.width, H = c.height, L = 34, B = 22;
  g.fillStyle = "#0d1014"; g.fillRect(0, 0, W, H);
  g.fillStyle = "#8b95a3"; g.font = "10px system-ui";
  if (!scal || !scal.jpeg) { g.fillText("no scalogram yet", L + 10, H / 2); return; }
  const img = new Image();
  img.onload = () => {
    const top = 4, h = H - B - 4;
    g.imageSmoothingEnabled = false;
    g.drawImage(img, L, top, W - L - 4, h);
    g.fillStyle = "#8b95a3";
    g.fillText(fmt(span[0], 1), L, H - 6);
    g.fillText(fmt(span[1], 1) + " s", W - 40, H - 6);
    g.fillText("time (s)", W / 2 - 20, H - 6);
    if (freqs && freqs.length > 1) {   // rows: highest frequency first
      const fHi = freqs[0], fLo = freqs[freqs.length - 1];
      const yOf = (f) => top + (fHi - f) / (fHi - fLo) * h;
      g.fillText(fmt(fHi, 1), 2, top + 8); g.fillText(fmt(fLo, 1), 2, top + h); g.fillText("Hz", 2, top + h / 2);
      if (band) {
        g.strokeStyle = "#ffffff"; g.setLineDash([4, 3]); g.beginPath();
        for (const f of band) { g.moveTo(L, yOf(f)); g.lineTo(W - 4, yOf(f)); }
        g.stroke(); g.setLineDash([]);
      }
    }
  };
  img.src = scal.jpeg;
}

// ---- start ---------------------------------------------------------------------------------
(async function start() {
  try { await loadPalettes(); } catch (e) { console.warn(e); }
  drawColorbar();
  connect();
})();
