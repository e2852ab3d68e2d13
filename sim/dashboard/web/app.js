// LineMaster dashboard page: reads the session's event stream (/api/events,
// one JSON object per event, sim/dashboard/include/dashboard/session.h lists
// them), draws the telemetry with uPlot, and sends what the user asks for as
// POST requests. Nothing here keeps state the robot needs: closing the tab
// changes nothing on the robot.
"use strict";

const WINDOW_S = 20;          // seconds of telemetry on the plots
const LOG_LINES = 400;
const REDRAW_MS = 50;         // at most 20 redraws per second
const STATE_NAMES = ["FOLLOW", "DETECT", "AVOID", "RECOVER", "SEARCH", "IDLE", "CAL", "TUNE"];
const STATE_COLOURS = ["#2f7d32", "#e0a100", "#d0421b", "#7b3fb5", "#1a5fb4", "#8a8f99", "#0a8f8f", "#b5127b"];

// What the page has seen; the browser test reads it (window.lm).
const lm = {
  hello: null, rows: 0, draws: 0, latencies: [], lastRowT: 0, state: null,
  rowTimes: [], drawTimes: [], path: [], pose: null,
};
window.lm = lm;

const $ = (id) => document.getElementById(id);

// ---- plots -----------------------------------------------------------------
const data = { t: [], err: [], u: [], pl: [], pr: [], d: [], s: [] };
let dirty = false, lastDraw = 0;

function makePlot(el, title, series, yRange, extra) {
  const width = el.clientWidth - 10 || 600;
  const opts = Object.assign({
    title, width, height: el.dataset.height ? Number(el.dataset.height) : 170,
    scales: { x: { time: false }, y: yRange ? { range: yRange } : {} },
    axes: [{ label: "firmware time, s" }, { size: 60 }],
    series: [{ label: "t, s" }].concat(series),
    legend: { live: true },
    cursor: { drag: { x: false, y: false } },
  }, extra || {});
  return new uPlot(opts, [[], ...series.map(() => [])], el);
}

const plots = {
  error: makePlot($("plot-error"), "line error and controller output",
    [{ label: "error", stroke: "#1a5fb4", width: 1.5 }, { label: "u (PWM)", stroke: "#d0421b", width: 1 }]),
  pwm: makePlot($("plot-pwm"), "PWM, signed by direction",
    [{ label: "left", stroke: "#2f7d32", width: 1.5 }, { label: "right", stroke: "#7b3fb5", width: 1.5 }], [-260, 260]),
  distance: makePlot($("plot-distance"), "sonar distance, mm",
    [{ label: "distance", stroke: "#0a8f8f", width: 1.5, points: { show: true, size: 3 } }], [0, 1000]),
  state: makePlot($("plot-state"), "state",
    [{ label: "state", stroke: "#444", width: 1.5, paths: uPlot.paths.stepped({ align: 1 }),
       value: (u, v) => (v == null ? "—" : STATE_NAMES[v] || v) }],
    [-0.5, 7.5], { axes: [{ label: "firmware time, s" },
      { splits: () => [0, 1, 2, 3, 4, 5, 6, 7], values: (u, ticks) => ticks.map((v) => STATE_NAMES[v] || ""), size: 84 }] }),
};

window.addEventListener("resize", () => {
  for (const p of Object.values(plots)) p.setSize({ width: p.root.parentNode.clientWidth - 10, height: p.height });
});

function addRow(ev) {
  const t = ev.tm / 1000;
  if (data.t.length && t < data.t[data.t.length - 1]) for (const k in data) data[k].length = 0;  // it reset
  data.t.push(t); data.err.push(ev.err); data.u.push(ev.u); data.pl.push(ev.pl); data.pr.push(ev.pr);
  data.d.push(ev.d); data.s.push(ev.s);
  while (data.t.length && data.t[0] < t - WINDOW_S) for (const k in data) data[k].shift();
  lm.rows++;
  lm.lastRowT = ev.t;
  lm.lastRow = ev;
  lm.rowTimes.push(Date.now());
  setState(ev.st, ev.s);
  dirty = true;
}

function redraw(now) {
  requestAnimationFrame(redraw);
  if (!dirty || now - lastDraw < REDRAW_MS) return;
  lastDraw = now;
  dirty = false;
  plots.error.setData([data.t, data.err, data.u]);
  plots.pwm.setData([data.t, data.pl, data.pr]);
  plots.distance.setData([data.t, data.d]);
  plots.state.setData([data.t, data.s]);
  lm.draws++;
  const wall = Date.now();
  lm.drawTimes.push(wall);
  lm.latencies.push(wall - lm.lastRowT);  // the newest row's arrival at lmsim to its plot
  if (lm.latencies.length > 400) lm.latencies.shift();
  drawTrack();
}
requestAnimationFrame(redraw);

function percentile(values, p) {
  if (!values.length) return NaN;
  const s = [...values].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor(p * s.length))];
}

function perSecond(times) {
  const now = Date.now();
  while (times.length && times[0] < now - 2000) times.shift();
  return times.length / 2;
}

setInterval(() => {
  const rate = perSecond(lm.rowTimes), fps = perSecond(lm.drawTimes);
  const p50 = percentile(lm.latencies, 0.5), p95 = percentile(lm.latencies, 0.95);
  const s = $("stats");
  s.textContent = `${rate.toFixed(0)} rows/s · ${fps.toFixed(0)} redraws/s · row→plot ${isNaN(p50) ? "—" : p50.toFixed(0)}/${isNaN(p95) ? "—" : p95.toFixed(0)} ms`;
  s.dataset.rowsPerS = rate; s.dataset.redrawsPerS = fps; s.dataset.latencyP50Ms = p50; s.dataset.latencyP95Ms = p95;
}, 500);

function setState(name, n) {
  if (name === lm.state) return;
  lm.state = name;
  const el = $("state");
  el.textContent = name;
  el.style.background = STATE_COLOURS[n] || "#3a4357";
}

// ---- the replies log -------------------------------------------------------
function log(text, cls) {
  const el = $("log");
  const atEnd = el.scrollTop + el.clientHeight >= el.scrollHeight - 4;
  const line = document.createElement("div");
  line.textContent = text;
  if (cls) line.className = cls;
  el.appendChild(line);
  while (el.childNodes.length > LOG_LINES) el.removeChild(el.firstChild);
  if (atEnd) el.scrollTop = el.scrollHeight;
}

function logLine(text) {
  const cls = text.startsWith("ERR") ? "err" : text.startsWith("# fault") || text.startsWith("# lost") ? "fault" : "";
  log(text, cls);
}

// ---- parameters ------------------------------------------------------------
const paramRows = new Map();

function showParam(p) {
  let row = paramRows.get(p.name);
  if (!row) {
    row = document.createElement("tr");
    const input = document.createElement("input");
    input.dataset.param = p.name;
    input.addEventListener("input", () => input.classList.add("changed"));
    input.addEventListener("keydown", (e) => {
      if (e.key === "Enter") {
        e.preventDefault();
        send(`set ${p.name} ${input.value.trim()}`);
        input.classList.remove("changed");
        // The firmware answers "OK name=value" (a param event) or refuses: then show what it has.
        const asked = input.value;
        setTimeout(() => { if (input.value === asked && !input.classList.contains("changed")) input.value = input.dataset.value; }, 1500);
      }
      if (e.key === "Escape") { input.value = input.dataset.value; input.classList.remove("changed"); }
    });
    const name = document.createElement("td"), value = document.createElement("td"), range = document.createElement("td");
    name.textContent = p.name;
    value.appendChild(input);
    row.append(name, value, range);
    $("params").tBodies[0].appendChild(row);
    paramRows.set(p.name, row);
  }
  const input = row.querySelector("input");
  input.dataset.value = p.value;
  if (!input.classList.contains("changed")) input.value = p.value;  // not while the user edits it
  if (p.range) row.cells[2].textContent = p.range;
}

// ---- requests --------------------------------------------------------------
async function post(path, body) {
  try {
    const r = await fetch(path, { method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(body || {}) });
    const j = await r.json();
    $("error").textContent = j.ok ? "" : j.error;
    return j;
  } catch (e) {
    $("error").textContent = `lmsim does not answer (${e.message}); is it still running?`;
    return { ok: false };
  }
}

function send(line) { return post("/api/command", { line }); }

for (const b of document.querySelectorAll("button[data-cmd]")) b.addEventListener("click", () => send(b.dataset.cmd));
$("command-form").addEventListener("submit", (e) => {
  e.preventDefault();
  const line = $("command").value.trim();
  if (line) send(line).then((j) => { if (j.ok) $("command").value = ""; });
});
$("place").addEventListener("click", () => { lm.path = []; post("/api/place"); });
$("record").addEventListener("click", async () => {
  const on = !$("record").classList.contains("active");
  const j = await post("/api/record", { on });
  if (j.ok) log(on ? `# recording to ${j.path}` : `# recorded ${j.rows} rows to ${j.path}`, "sent");
});

// ---- the bench board's inputs ----------------------------------------------
function benchIr() {
  $("ir-left-v").textContent = $("ir-left").value;
  $("ir-right-v").textContent = $("ir-right").value;
  post("/api/bench", { ir_mv: [Number($("ir-left").value), Number($("ir-right").value)] });
}
$("ir-left").addEventListener("change", benchIr);
$("ir-right").addEventListener("change", benchIr);
$("ir-left").addEventListener("input", () => { $("ir-left-v").textContent = $("ir-left").value; });
$("ir-right").addEventListener("input", () => { $("ir-right-v").textContent = $("ir-right").value; });
$("distance").addEventListener("change", () => {
  const v = $("distance").value.trim();
  post("/api/bench", { distance_cm: v === "" ? null : Number(v) });
});
$("button-down").addEventListener("change", () => post("/api/bench", { button: $("button-down").checked ? "down" : "up" }));

function showBench(b) {
  if (!b) return;
  if (b.ir_mv) { $("ir-left").value = b.ir_mv[0]; $("ir-right").value = b.ir_mv[1]; $("ir-left-v").textContent = b.ir_mv[0]; $("ir-right-v").textContent = b.ir_mv[1]; }
  if ("distance_cm" in b) $("distance").value = b.distance_cm == null ? "" : b.distance_cm;
  if (b.button) $("button-down").checked = b.button === "down";
}

// ---- the track from above (the twin) ----------------------------------------
let view = null;  // world cm -> canvas px

function fitTrack(scene) {
  const c = $("track");
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (const [x, y] of scene.line) { x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x); y1 = Math.max(y1, y); }
  for (const q of scene.boxes) for (const [x, y] of q) { x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x); y1 = Math.max(y1, y); }
  const pad = 30;
  x0 -= pad; y0 -= pad; x1 += pad; y1 += pad;
  const k = Math.min(c.width / (x1 - x0), c.height / (y1 - y0));
  view = { k, x: (x) => (x - x0) * k, y: (y) => c.height - (y - y0) * k };
  $("track-legend").innerHTML = STATE_NAMES.slice(0, 5).map((n, i) => `<span><i style="background:${STATE_COLOURS[i]}"></i>${n}</span>`).join("");
}

function drawTrack() {
  const scene = lm.hello && lm.hello.scene;
  if (!scene || !view) return;
  const c = $("track"), g = c.getContext("2d");
  g.clearRect(0, 0, c.width, c.height);
  g.lineCap = "round"; g.lineJoin = "round";
  g.strokeStyle = "#111"; g.lineWidth = Math.max(1, scene.line_width_cm * view.k);
  g.beginPath();
  scene.line.forEach(([x, y], i) => (i ? g.lineTo(view.x(x), view.y(y)) : g.moveTo(view.x(x), view.y(y))));
  g.stroke();
  g.fillStyle = "#c98b4a";
  for (const q of scene.boxes) {
    g.beginPath();
    q.forEach(([x, y], i) => (i ? g.lineTo(view.x(x), view.y(y)) : g.moveTo(view.x(x), view.y(y))));
    g.closePath(); g.fill();
  }
  g.lineWidth = 2;
  for (let i = 1; i < lm.path.length; i++) {
    const a = lm.path[i - 1], b = lm.path[i];
    g.strokeStyle = STATE_COLOURS[b.s] || "#888";
    g.beginPath(); g.moveTo(view.x(a.x), view.y(a.y)); g.lineTo(view.x(b.x), view.y(b.y)); g.stroke();
  }
  const p = lm.pose;
  if (!p) return;
  g.fillStyle = p.touch ? "rgba(179,38,30,0.6)" : "rgba(26,95,180,0.45)";
  g.strokeStyle = "#0b3a75"; g.lineWidth = 1.5;
  g.beginPath();
  p.q.forEach(([x, y], i) => (i ? g.lineTo(view.x(x), view.y(y)) : g.moveTo(view.x(x), view.y(y))));
  g.closePath(); g.fill(); g.stroke();
  g.fillStyle = "#e01b24";
  for (const [x, y] of p.ir) { g.beginPath(); g.arc(view.x(x), view.y(y), 2.5, 0, 2 * Math.PI); g.fill(); }
}

function addPose(ev) {
  lm.pose = ev;
  const s = data.s.length ? data.s[data.s.length - 1] : 5;
  const last = lm.path[lm.path.length - 1];
  if (!last || Math.hypot(last.x - ev.x, last.y - ev.y) > 0.5) lm.path.push({ x: ev.x, y: ev.y, s });
  if (lm.path.length > 20000) lm.path.shift();
  dirty = true;
}

// ---- the event stream ------------------------------------------------------
function showStatus(ev) {
  const st = $("status");
  st.textContent = ev.ready ? (ev.condition ? "ready*" : "ready") : "not ready";
  st.title = ev.condition || "the firmware takes commands";
  st.className = "badge " + (ev.ready ? "ok" : "wait");
  if (ev.condition) log(`# dashboard: ${ev.condition}`, "err");
  $("recording").hidden = !ev.recording;
  $("record").classList.toggle("active", !!ev.recording);
  $("record").textContent = ev.recording ? "stop recording" : "record";
  if (ev.recording) $("recording").title = ev.recording;
}

function onHello(h) {
  lm.hello = h;
  $("source").textContent = h.source;
  showStatus(h);
  for (const p of h.params) showParam(p);
  $("place").hidden = h.kind !== "twin";
  $("bench").hidden = h.kind !== "board";
  $("track-panel").hidden = !h.scene;
  if (h.scene) { $("track-name").textContent = h.scene.track; fitTrack(h.scene); }
  showBench(h.bench);
}

const handlers = {
  hello: onHello,
  row: addRow,
  line: (ev) => logLine(ev.text),
  sent: (ev) => log(`> ${ev.text}`, "sent"),
  param: showParam,
  status: showStatus,
  pose: addPose,
  bench: showBench,
};

function connect() {
  const es = new EventSource("/api/events");
  es.onmessage = (m) => {
    const ev = JSON.parse(m.data);
    const h = handlers[ev.k];
    if (h) h(ev);
  };
  es.onerror = () => {
    $("status").textContent = "lmsim not reachable";
    $("status").className = "badge wait";
  };
}
connect();
