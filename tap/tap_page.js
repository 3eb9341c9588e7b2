// helio-tap's page: the latest frame of each scene, kept current by server-sent events from
// /events (a "state" event on every connection, then "frame", "status" and "clock" events;
// their JSON is written by tap/tap_feed_json.cpp). No libraries and nothing loaded from
// elsewhere: the server's Content-Security-Policy allows this origin only.
'use strict';

const MAX_POINTS = 600;   // the server keeps as many; one per frame
const MIN_SPAN_MS = 20000; // the plot shows at least this much time

const live = {
  instance: null,
  endpoint: '',
  limits: null,
  quietAfterS: 30,
  keptBytes: 0,
  status: null,        // the tap's last status
  reachable: null,     // the event stream: true open, false broken, null not tried yet
  clockOffset: 0,      // the tap's clock minus this browser's, ms
  scenes: new Map(),   // prefix -> {prefix, frames (oldest first), fig, img, cap, shown, loading}
  points: [],          // timing points, oldest first
  viewer: null,        // {prefix, id}: id null follows the latest frame
  actualSize: false,   // the viewer shows image pixels 1:1 instead of fitting the window
};

const $ = (id) => document.getElementById(id);
const serverNow = () => Date.now() + live.clockOffset;
function syncClock(nowMs) { if (nowMs) live.clockOffset = nowMs - Date.now(); }

// ---- formatting

function fmtAge(ms) {
  const s = Math.max(0, ms) / 1000;
  if (s < 10) return s.toFixed(1) + ' s';
  if (s < 120) return Math.round(s) + ' s';
  const m = s / 60;
  if (m < 120) return Math.round(m) + ' min';
  const h = m / 60;
  return h < 48 ? h.toFixed(1) + ' h' : (h / 24).toFixed(1) + ' d';
}
const fmtMs = (v) => (v == null ? '-' : (v < 10 ? v.toFixed(2) : v.toFixed(1)) + ' ms');
const fmtTime = (t) => (t == null ? '-' : String(Number(Number(t).toPrecision(6))));
function fmtBytes(n) {
  if (n < 1024) return n + ' B';
  if (n < 1048576) return (n / 1024).toFixed(1) + ' KiB';
  return (n / 1048576).toFixed(1) + ' MiB';
}
const clockText = (ms) => new Date(ms - live.clockOffset).toLocaleTimeString();
const sceneName = (f) => f.prefix + (f.field ? ' (' + f.field + ')' : '');
const frameAge = (f) => serverNow() - f.received_ms;

// ---- scenes and their cards

function sceneFor(prefix) {
  let s = live.scenes.get(prefix);
  if (s) return s;
  const fig = document.createElement('figure');
  fig.className = 'scene';
  fig.dataset.prefix = prefix;
  const img = document.createElement('img');
  img.alt = 'latest frame of ' + prefix;
  const cap = document.createElement('figcaption');
  fig.append(img, cap);
  fig.addEventListener('click', () => openViewer(prefix));
  s = { prefix, frames: [], fig, img, cap, shown: null, loading: null };
  live.scenes.set(prefix, s);
  placeCards();
  return s;
}

function dropScene(prefix) {
  const s = live.scenes.get(prefix);
  if (!s) return;
  s.fig.remove();
  live.scenes.delete(prefix);
}

// Cards in scene order (the index in the simulation's [[render.scene]] list), then by prefix.
function placeCards() {
  const grid = $('grid');
  const order = [...live.scenes.values()].sort((a, b) => {
    const ka = a.frames.length ? a.frames[a.frames.length - 1].scene : 1e9;
    const kb = b.frames.length ? b.frames[b.frames.length - 1].scene : 1e9;
    return ka - kb || (a.prefix < b.prefix ? -1 : a.prefix > b.prefix ? 1 : 0);
  });
  order.forEach((s) => grid.appendChild(s.fig));
  $('empty').hidden = live.scenes.size > 0;
}

// Loads the newest frame off-screen and swaps it in once decoded, so a card never flickers;
// frames that arrive meanwhile are skipped, the newest wins.
function showLatest(scene) {
  const want = scene.frames[scene.frames.length - 1];
  if (!want || scene.loading || (scene.shown && scene.shown.id === want.id)) return;
  scene.loading = want;
  const probe = new Image();
  probe.alt = scene.img.alt;
  probe.onload = () => {
    probe.className = 'loaded';
    scene.fig.replaceChild(probe, scene.img);
    scene.img = probe;
    scene.shown = want;
    scene.loading = null;
    scene.fig.dataset.cycle = String(want.cycle);
    scene.fig.dataset.frame = String(want.id);
    renderCaption(scene);
    showLatest(scene);
  };
  probe.onerror = () => {  // no longer kept: a newer one may be
    scene.loading = null;
    scene.frames = scene.frames.filter((f) => f.id !== want.id);
    showLatest(scene);
  };
  probe.src = want.url;
}

function renderCaption(scene) {
  const f = scene.shown;
  scene.cap.replaceChildren();
  if (!f) {
    scene.cap.textContent = scene.prefix + ': loading';
    return;
  }
  const line = (cls, text) => {
    const d = document.createElement('div');
    d.className = cls;
    d.textContent = text;
    scene.cap.appendChild(d);
    return d;
  };
  line('name', sceneName(f));
  line('meta', 'cycle ' + f.cycle + '  \u00b7  t = ' + fmtTime(f.time) + '  \u00b7  ' + f.width + '\u00d7' + f.height);
  line('meta age', 'received ' + fmtAge(frameAge(f)) + ' ago');
  line('meta', 'composite ' + fmtMs(f.composite_ms) + '  \u00b7  encode ' + fmtMs(f.encode_ms) + '  \u00b7  ' +
    fmtBytes(f.png_bytes));
  if (f.missing_ranks.length) line('warn', 'incomplete: missing sim ranks ' + f.missing_ranks.join(', '));
  scene.fig.classList.toggle('incomplete', f.missing_ranks.length > 0);
}

// ---- status line

function renderStatus() {
  const s = live.status;
  let link = 'waiting';
  let text = 'Connecting to helio-tap\u2026';
  // Only a stream that failed says so: before it first opens (the page has just loaded, with
  // the state of /state.js) the tap's own status stands, as a screenshot taken then should show.
  if (live.reachable === false && live.instance) {
    link = 'unreachable';
    text = 'helio-tap is not answering (stopped, or the tunnel closed); retrying. The frames shown are the last received.';
  } else if (s && s.link === 'waiting') {
    text = 'Waiting for the compositor at ' + live.endpoint;
  } else if (s && s.link === 'disconnected') {
    link = 'disconnected';
    text = 'Compositor stopped: disconnected at ' + clockText(s.link_since_ms) + ' (' +
      fmtAge(serverNow() - s.link_since_ms) + ' ago). Showing the last frames; the page resumes when it is back.';
  } else if (s) {
    const since = s.last_frame_ms || s.link_since_ms;
    const quiet = s.quiet || serverNow() - since > live.quietAfterS * 1000;
    link = quiet ? 'quiet' : 'connected';
    text = (quiet ? 'Connected, but no frame for ' + fmtAge(serverNow() - since) : 'Live') + ': ' + live.endpoint;
  }
  const node = $('status');
  node.dataset.link = link;
  node.textContent = text;
  document.body.classList.toggle('stale', link === 'disconnected' || link === 'unreachable');
  if (s) {
    $('counts').textContent = s.frames + ' frames received  \u00b7  ' + s.lost + ' lost  \u00b7  ' + s.incomplete +
      ' incomplete  \u00b7  ' + fmtBytes(live.keptBytes) + ' kept';
  }
  if (live.limits) {
    const l = live.limits;
    $('limits').textContent = 'helio-tap keeps the last ' + l.frames_per_scene + ' frames of each scene in memory (at most ' +
      l.max_scenes + ' scenes and ' + fmtBytes(l.max_bytes) + ' of PNG in all); click a scene to step back through them.';
  }
}

// ---- the timing plot: composite and encode ms per frame over time, lost and incomplete marks

function niceCeil(v) {
  const p = Math.pow(10, Math.floor(Math.log10(v)));
  for (const m of [1, 2, 5, 10]) if (m * p >= v) return m * p;
  return 10 * p;
}

function drawPlot() {
  const c = $('plot');
  const dpr = window.devicePixelRatio || 1;
  const w = c.clientWidth;
  const h = c.clientHeight;
  if (!w || !h) return;
  if (c.width !== Math.round(w * dpr) || c.height !== Math.round(h * dpr)) {
    c.width = Math.round(w * dpr);
    c.height = Math.round(h * dpr);
  }
  const g = c.getContext('2d');
  g.setTransform(dpr, 0, 0, dpr, 0, 0);
  g.clearRect(0, 0, w, h);
  const css = getComputedStyle(document.documentElement);
  const color = (name) => css.getPropertyValue(name).trim();
  g.font = '11px system-ui, sans-serif';
  const L = 52, R = 12, T = 10, B = 24;
  const pw = w - L - R, ph = h - T - B;
  const pts = live.points;
  g.fillStyle = color('--dim');
  if (!pts.length) {
    g.fillText('composite and encode times appear with the first frame', L, T + ph / 2);
    return;
  }
  const t1 = Math.max(pts[pts.length - 1].received_ms, serverNow());
  const t0 = Math.min(pts[0].received_ms, t1 - MIN_SPAN_MS);
  const x = (t) => L + ((t - t0) / (t1 - t0)) * pw;
  let ymax = 0;
  for (const p of pts) ymax = Math.max(ymax, p.composite_ms || 0, p.encode_ms || 0);
  ymax = niceCeil(Math.max(ymax, 0.1));
  const y = (v) => T + ph - (Math.min(v, ymax) / ymax) * ph;

  // Grid and labels.
  g.strokeStyle = color('--line');
  g.lineWidth = 1;
  g.textAlign = 'right';
  g.textBaseline = 'middle';
  for (const f of [0, 0.5, 1]) {
    const yy = Math.round(y(f * ymax)) + 0.5;
    g.beginPath();
    g.moveTo(L, yy);
    g.lineTo(L + pw, yy);
    g.stroke();
    g.fillText(String(Number((f * ymax).toPrecision(3))) + ' ms', L - 6, yy);
  }
  g.textBaseline = 'top';
  for (let i = 0; i <= 4; ++i) {
    const t = t0 + ((t1 - t0) * i) / 4;
    g.textAlign = i === 0 ? 'left' : i === 4 ? 'right' : 'center';
    g.fillText(i === 4 ? 'now' : '-' + fmtAge(t1 - t), x(t), T + ph + 8);
  }

  // Lost frames: red bars from the bottom (taller for more); incomplete ones: purple ticks on top.
  for (const p of pts) {
    const xx = Math.round(x(p.received_ms));
    if (p.lost > 0) {
      g.fillStyle = color('--lost');
      const bh = Math.max(6, Math.min(1, p.lost / 10) * ph * 0.4);
      g.fillRect(xx - 1, T + ph - bh, 3, bh);
    }
    if (p.missing_ranks > 0) {
      g.fillStyle = color('--incomplete');
      g.fillRect(xx - 1, T, 3, 8);
    }
  }
  // Lines join frames that came in one stretch; a pause (the compositor stopped, or a long
  // render interval) breaks them, so no line pretends to know what happened meanwhile.
  const gaps = [];
  for (let i = 1; i < pts.length; ++i) gaps.push(pts[i].received_ms - pts[i - 1].received_ms);
  const typical = gaps.length ? gaps.slice().sort((a, b) => a - b)[Math.floor(gaps.length / 2)] : 0;
  const joinWithin = Math.max(2000, 3 * typical);
  for (const [key, name] of [['encode_ms', '--encode'], ['composite_ms', '--composite']]) {  // composite on top
    g.strokeStyle = color(name);
    g.fillStyle = color(name);
    g.lineWidth = 1.5;
    g.beginPath();
    pts.forEach((p, i) => {
      const joined = i > 0 && p.received_ms - pts[i - 1].received_ms <= joinWithin;
      if (joined) g.lineTo(x(p.received_ms), y(p[key] || 0));
      else g.moveTo(x(p.received_ms), y(p[key] || 0));
    });
    g.stroke();
    for (const p of pts) g.fillRect(x(p.received_ms) - 1.5, y(p[key] || 0) - 1.5, 3, 3);
  }
}

// ---- full-size viewer with the kept history of one scene

function viewerFrames() {
  const s = live.viewer && live.scenes.get(live.viewer.prefix);
  return s ? s.frames : [];
}

function viewerIndex(frames) {
  if (live.viewer.id == null) return frames.length - 1;
  const i = frames.findIndex((f) => f.id === live.viewer.id);
  return i >= 0 ? i : 0;  // dropped from memory meanwhile: the oldest kept
}

// Fits the image to the viewer (enlarged ones with crisp pixels), or shows it 1:1.
function fitViewer() {
  const img = $('v-img');
  if (!img.naturalWidth) return;
  const stage = img.parentElement;
  const scale = live.actualSize ? 1 : Math.min((stage.clientWidth - 16) / img.naturalWidth,
    (stage.clientHeight - 16) / img.naturalHeight);
  img.style.width = Math.max(1, Math.floor(img.naturalWidth * scale)) + 'px';
  img.style.height = Math.max(1, Math.floor(img.naturalHeight * scale)) + 'px';
  img.style.imageRendering = scale > 1 ? 'pixelated' : 'auto';
  $('v-scale').textContent = live.actualSize ? 'fit' : '1:1';
}

function openViewer(prefix) {
  live.viewer = { prefix, id: null };
  $('viewer').hidden = false;
  renderViewer();
  fitViewer();  // the same image as last time loads no more, but the window may have changed
}

function closeViewer() {
  live.viewer = null;
  $('viewer').hidden = true;
}

function step(delta) {
  if (!live.viewer) return;
  const frames = viewerFrames();
  if (!frames.length) return;
  const i = Math.max(0, Math.min(frames.length - 1, viewerIndex(frames) + delta));
  live.viewer.id = i === frames.length - 1 ? null : frames[i].id;
  renderViewer();
}

function renderViewer() {
  if (!live.viewer) return;
  const frames = viewerFrames();
  const box = $('viewer');
  if (!frames.length) {
    $('v-title').textContent = live.viewer.prefix;
    $('v-position').textContent = 'no frames kept';
    return;
  }
  const i = viewerIndex(frames);
  const f = frames[i];
  const img = $('v-img');
  if (img.dataset.frame !== String(f.id)) {
    img.dataset.frame = String(f.id);
    img.onload = fitViewer;
    img.onerror = () => { $('v-info').textContent = 'Frame ' + f.id + ' is no longer kept in helio-tap\u2019s memory.'; };
    img.src = f.url;
  }
  img.alt = sceneName(f) + ', cycle ' + f.cycle;
  box.dataset.cycle = String(f.cycle);
  box.dataset.frame = String(f.id);
  $('v-title').textContent = sceneName(f);
  $('v-position').textContent = 'frame ' + (i + 1) + ' of ' + frames.length + ' kept  \u00b7  ' +
    (live.viewer.id == null ? 'following the latest' : 'stepped back');
  $('v-older').disabled = i === 0;
  $('v-newer').disabled = i === frames.length - 1;
  $('v-latest').disabled = live.viewer.id == null;
  $('v-info').textContent = 'cycle ' + f.cycle + '  \u00b7  t = ' + fmtTime(f.time) + '  \u00b7  ' + f.width + '\u00d7' +
    f.height + '  \u00b7  received ' + clockText(f.received_ms) + ' (' + fmtAge(frameAge(f)) + ' ago)  \u00b7  composite ' +
    fmtMs(f.composite_ms) + ', encode ' + fmtMs(f.encode_ms) + '  \u00b7  ' + fmtBytes(f.png_bytes) + ' PNG, ' +
    fmtBytes(f.bytes) + ' received by the compositor' +
    (f.missing_ranks.length ? '  \u00b7  missing sim ranks ' + f.missing_ranks.join(', ') : '');
}

// ---- events from helio-tap

function applyState(s) {
  const sameTap = live.instance === s.instance;
  live.instance = s.instance;
  live.endpoint = s.endpoint;
  live.limits = s.limits;
  live.quietAfterS = s.quiet_after_s;
  live.keptBytes = s.kept_bytes;
  live.status = s.status;
  syncClock(s.status.now_ms);
  const present = new Set();
  for (const sc of s.scenes) {
    present.add(sc.prefix);
    sceneFor(sc.prefix).frames = sc.frames;
  }
  // The same tap's list is complete; a restarted tap's is not, so the old cards stay.
  if (sameTap) for (const prefix of [...live.scenes.keys()]) if (!present.has(prefix)) dropScene(prefix);
  live.points = s.points.slice(-MAX_POINTS);
  placeCards();
  for (const scene of live.scenes.values()) showLatest(scene);
  renderAll();
}

function applyFrame(e) {
  const f = e.frame;
  syncClock(e.status.now_ms);
  live.status = e.status;
  live.keptBytes = e.kept_bytes;
  const isNew = !live.scenes.has(f.prefix);
  const scene = sceneFor(f.prefix);
  if (scene.frames.some((k) => k.url === f.url)) return;  // already in the state this stream began with
  // In cycle order within a session, as the tap keeps them: writers finish out of order.
  let at = scene.frames.length;
  while (at > 0 && scene.frames[at - 1].session === f.session && scene.frames[at - 1].cycle > f.cycle) --at;
  scene.frames.splice(at, 0, f);
  const kept = new Set(e.kept);
  scene.frames = scene.frames.filter((k) => kept.has(k.id));
  if (isNew) placeCards();
  live.points.push(e.point);
  if (live.points.length > MAX_POINTS) live.points.splice(0, live.points.length - MAX_POINTS);
  showLatest(scene);
  renderStatus();
  drawPlot();
  if (live.viewer && live.viewer.prefix === f.prefix) renderViewer();
}

function applyStatus(s) {
  syncClock(s.now_ms);
  live.status = s;
  renderStatus();
}

function renderAll() {
  for (const scene of live.scenes.values()) renderCaption(scene);
  renderStatus();
  drawPlot();
  renderViewer();
}

function connect() {
  const es = new EventSource('/events');
  const on = (name, fn) => es.addEventListener(name, (ev) => fn(JSON.parse(ev.data)));
  on('state', applyState);
  on('frame', applyFrame);
  on('status', applyStatus);
  on('clock', (c) => syncClock(c.now_ms));
  es.onopen = () => { live.reachable = true; renderStatus(); };
  es.onerror = () => {
    live.reachable = false;
    renderStatus();
    // The browser retries a broken stream by itself, but gives up on a refused one (503).
    if (es.readyState === EventSource.CLOSED) setTimeout(connect, 5000);
  };
}

window.addEventListener('DOMContentLoaded', () => {
  $('v-older').addEventListener('click', () => step(-1));
  $('v-newer').addEventListener('click', () => step(1));
  $('v-latest').addEventListener('click', () => { if (live.viewer) { live.viewer.id = null; renderViewer(); } });
  $('v-close').addEventListener('click', closeViewer);
  $('v-scale').addEventListener('click', () => { live.actualSize = !live.actualSize; fitViewer(); });
  document.addEventListener('keydown', (ev) => {
    if (!live.viewer) return;
    if (ev.key === 'Escape') closeViewer();
    else if (ev.key === 'ArrowLeft') step(-1);
    else if (ev.key === 'ArrowRight') step(1);
    else if (ev.key === 'End') { live.viewer.id = null; renderViewer(); }
  });
  window.addEventListener('resize', () => { drawPlot(); fitViewer(); });
  setInterval(renderAll, 1000);  // ages, the quiet notice and the plot's time axis move on
  // The frames there are now come with the page (/state.js, loaded before this script), so
  // their images are part of its load; the event stream opens only once the page has loaded:
  // a stream opened earlier keeps the page loading for as long as it is open, and a headless
  // screenshot (chromium --headless --screenshot URL) would wait for ever and show nothing.
  if (window.HELIO_STATE) applyState(window.HELIO_STATE);
  renderAll();
});

window.addEventListener('load', () => connect());
