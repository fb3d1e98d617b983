// The snakebot dashboard: polls /api/state, draws the curves, animates the best gait.
// No library: canvas drawing only, so that the page needs nothing from the internet.
"use strict";

const COLOURS = ["#d1495b", "#00798c", "#edae49", "#30638e", "#66a182", "#8d5b8c",
                 "#e07a5f", "#3d405b"];
const board = {state: null, run: null, gait: null, gaitId: null, started: 0,
               points: 0, frame: -1};

function el(id) { return document.getElementById(id); }

function text(value, digits = 1) {
  return value === null || value === undefined ? "–" : Number(value).toFixed(digits);
}

function cell(row, value, cls) {
  const td = document.createElement("td");
  td.textContent = value;
  if (cls) td.className = cls;
  row.appendChild(td);
}

// -- line charts ---------------------------------------------------------------------

function niceTicks(low, high, count) {
  const span = high - low || 1;
  const step0 = span / count;
  const magnitude = Math.pow(10, Math.floor(Math.log10(step0)));
  const step = [1, 2, 5, 10].map(m => m * magnitude).find(s => s >= step0);
  const ticks = [];
  for (let t = Math.ceil(low / step) * step; t <= high + 1e-9; t += step) ticks.push(t);
  return ticks;
}

// series: [{points: [[x, y], ...], colour, dash}]; x are generations (integer ticks).
function lineChart(canvas, series, yLabel, xLabel = "generation") {
  const ctx = canvas.getContext("2d");
  const w = canvas.width, h = canvas.height, left = 52, right = 10, top = 16, bottom = 28;
  ctx.clearRect(0, 0, w, h);
  const all = series.flatMap(s => s.points).filter(p => p[1] !== null && isFinite(p[1]));
  ctx.fillStyle = "#666";
  ctx.font = "11px system-ui";
  if (all.length === 0) {
    ctx.fillText("no generation yet", left, h / 2);
    return 0;
  }
  let xMax = Math.max(1, ...all.map(p => p[0]));
  let yMin = Math.min(0, ...all.map(p => p[1])), yMax = Math.max(...all.map(p => p[1]));
  if (yMax === yMin) yMax = yMin + 1;
  const X = x => left + (w - left - right) * x / xMax;
  const Y = y => h - bottom - (h - top - bottom) * (y - yMin) / (yMax - yMin);
  ctx.strokeStyle = "#ddd";
  ctx.lineWidth = 1;
  for (const t of niceTicks(yMin, yMax, 4)) {
    ctx.beginPath(); ctx.moveTo(left, Y(t)); ctx.lineTo(w - right, Y(t)); ctx.stroke();
    ctx.fillText(String(Math.round(t * 100) / 100), 4, Y(t) + 4);
  }
  for (const t of niceTicks(0, xMax, 8).filter(t => Number.isInteger(t))) {
    ctx.fillText(String(t), X(t) - 3, h - bottom + 14);
  }
  ctx.fillText(xLabel, w - right - 60, h - 4);
  ctx.fillText(yLabel, left + 4, top - 4);
  let drawn = 0;
  for (const s of series) {
    const pts = s.points.filter(p => p[1] !== null && isFinite(p[1]));
    if (pts.length === 0) continue;
    ctx.strokeStyle = s.colour; ctx.fillStyle = s.colour;
    ctx.setLineDash(s.dash ? [3, 3] : []);
    ctx.lineWidth = s.dash ? 1 : 2;
    ctx.beginPath();
    pts.forEach((p, i) => (i ? ctx.lineTo(X(p[0]), Y(p[1])) : ctx.moveTo(X(p[0]), Y(p[1]))));
    ctx.stroke();
    if (pts.length === 1) ctx.fillRect(X(pts[0][0]) - 2, Y(pts[0][1]) - 2, 4, 4);
    drawn += pts.length;
  }
  ctx.setLineDash([]);
  return drawn;
}

function curve(run, field) {
  return run.curves.generation.map((g, i) => [g, run.curves[field][i]]);
}

function drawCurves(runs) {
  const colour = i => COLOURS[i % COLOURS.length];
  board.points = lineChart(el("fitness"), runs.flatMap((r, i) => [
    {points: curve(r, "best"), colour: colour(i)},
    {points: curve(r, "mean"), colour: colour(i), dash: true}]), "fitness");
  lineChart(el("nodes"), runs.map((r, i) => ({points: curve(r, "mean_nodes"), colour: colour(i)})),
            "nodes");
  lineChart(el("rate"), runs.map((r, i) => ({points: curve(r, "evals_per_s"), colour: colour(i)})),
            "evals/s");
  const legend = el("legend");
  legend.replaceChildren(...runs.map((r, i) => {
    const span = document.createElement("span");
    const swatch = document.createElement("i");
    swatch.style.background = colour(i);
    span.append(swatch, r.name);
    return span;
  }));
  document.body.dataset.points = String(board.points);
}

// -- tables --------------------------------------------------------------------------

function drawRuns(runs) {
  const body = el("runs").tBodies[0];
  body.replaceChildren(...runs.map(r => {
    const row = document.createElement("tr");
    const last = r.generations - 1;
    cell(row, r.name);
    cell(row, r.generations ? String(r.curves.generation[last]) : "–");
    const bests = r.curves.best.filter(v => v !== null);
    cell(row, bests.length ? text(Math.max(...bests)) : "–");
    cell(row, r.generations ? text(r.curves.mean[last]) : "–");
    cell(row, r.generations ? text(r.curves.evals_per_s[last]) : "–");
    cell(row, r.generations ? (r.curves.best_gait[last] || "–") : "–");
    return row;
  }));
}

function drawWorkers(run) {
  const body = el("workers").tBodies[0];
  const w = run && run.workers;
  if (!w) {
    body.replaceChildren();
    el("worker-totals").textContent = run ? "no live worker report (a finished run, or no Zenoh)" : "";
    return;
  }
  const names = [...new Set([...(w.live || []), ...Object.keys(w.per_worker || {})])].sort();
  body.replaceChildren(...names.map(name => {
    const row = document.createElement("tr");
    const live = (w.live || []).includes(name), busy = (w.busy || []).includes(name);
    cell(row, name);
    cell(row, !live ? "gone" : busy ? "busy" : "idle", !live ? "gone" : busy ? "busy" : "idle");
    cell(row, String((w.per_worker || {})[name] || 0));
    return row;
  }));
  el("worker-totals").textContent =
    `${(w.live || []).length} live, ${(w.busy || []).length} busy; ${w.sent} queries sent, ` +
    `${w.lost} lost, ${w.resubmitted} resubmitted, ${w.timeouts} timed out`;
}

function drawCampaigns(campaigns) {
  el("campaign-panel").hidden = campaigns.length === 0;
  const rows = [];
  for (const c of campaigns) {
    for (const [name, k] of Object.entries(c.cases || {})) {
      const row = document.createElement("tr");
      cell(row, c.campaign);
      cell(row, name);
      cell(row, String(k.done) + (k.total ? ` / ${k.total}` : ""));
      cell(row, String(k.successes));
      cell(row, k.done ? `${text(k.successes / k.done, 2)} (${text(k.p_low, 2)} to ${text(k.p_high, 2)})` : "–");
      rows.push(row);
    }
  }
  el("campaigns").tBodies[0].replaceChildren(...rows);
}

// -- a repertoire's map --------------------------------------------------------------

// A colour from low (dark blue) to high (yellow), a viridis-like ramp in five stops.
function ramp(t) {
  const stops = [[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]];
  const x = Math.min(0.999, Math.max(0, t)) * (stops.length - 1);
  const i = Math.floor(x), f = x - i, a = stops[i], b = stops[i + 1];
  return `rgb(${a.map((v, k) => Math.round(v + f * (b[k] - v))).join(",")})`;
}

// The map's first two descriptors binned 20 x 20, each bin the fittest elite in it.
function drawMap(canvas, map) {
  const ctx = canvas.getContext("2d");
  const w = canvas.width, h = canvas.height, left = 48, bottom = 34, top = 10, right = 60;
  ctx.clearRect(0, 0, w, h);
  const [dx, dy] = [map.descriptors[0], map.descriptors[1] || {name: "", low: 0, high: 1}];
  const bins = 20, best = new Map();
  for (const e of map.elites) {
    const fit = e[e.length - 1];
    const ix = Math.min(bins - 1, Math.max(0, Math.floor((e[0] - dx.low) / (dx.high - dx.low) * bins)));
    const y = map.descriptors.length > 1 ? e[1] : 0;
    const iy = Math.min(bins - 1, Math.max(0, Math.floor((y - dy.low) / (dy.high - dy.low) * bins)));
    const key = ix * bins + iy;
    if (!best.has(key) || best.get(key) < fit) best.set(key, fit);
  }
  const values = [...best.values()];
  const lo = Math.min(0, ...values), hi = Math.max(1e-9, ...values);
  const cw = (w - left - right) / bins, ch = (h - top - bottom) / bins;
  ctx.fillStyle = "#f3f3f3";
  ctx.fillRect(left, top, w - left - right, h - top - bottom);
  for (const [key, fit] of best) {
    const ix = Math.floor(key / bins), iy = key % bins;
    ctx.fillStyle = ramp((fit - lo) / (hi - lo));
    ctx.fillRect(left + ix * cw, h - bottom - (iy + 1) * ch, cw, ch);
  }
  ctx.fillStyle = "#333"; ctx.font = "11px system-ui";
  ctx.fillText(`${dx.name} ${dx.low} .. ${dx.high}`, left, h - 12);
  ctx.save(); ctx.translate(12, h - bottom); ctx.rotate(-Math.PI / 2);
  ctx.fillText(`${dy.name} ${dy.low} .. ${dy.high}`, 0, 0); ctx.restore();
  for (let k = 0; k <= 10; k++) {  // the colour scale
    ctx.fillStyle = ramp(k / 10);
    ctx.fillRect(w - right + 14, h - bottom - (k + 1) * (h - top - bottom) / 11, 14,
                 (h - top - bottom) / 11);
  }
  ctx.fillStyle = "#333";
  ctx.fillText(text(hi), w - right + 30, top + 10);
  ctx.fillText(text(lo), w - right + 30, h - bottom);
  canvas.dataset.cells = String(best.size);
  return best.size;
}

function drawMaps(maps) {
  el("map-panel").hidden = maps.length === 0;
  if (!maps.length) return;
  const choice = el("map-choice");
  const names = maps.map(m => m.name);
  if (names.join("\n") !== [...choice.options].map(o => o.value).join("\n")) {
    const keep = choice.value;
    choice.replaceChildren(...names.map(n => new Option(n, n)));
    choice.value = names.includes(keep) ? keep : names[names.length - 1];
  }
  const map = maps.find(m => m.name === choice.value) || maps[0];
  const painted = drawMap(el("map"), map);
  lineChart(el("map-coverage"), [{points: map.batches.map((b, i) => [b, map.coverage[i]]),
                                  colour: COLOURS[1]}], "coverage", "batch");
  const last = map.batches.length - 1;
  el("map-caption").textContent =
    `${map.problem}: ${map.elites.length} elites` + (map.cells ? ` of ${map.cells} cells` : "") +
    (last >= 0 ? `, batch ${map.batches[last]}, QD-score ${text(map.qd_score[last])}` : "");
  document.body.dataset.mapCells = String(painted);
}

// -- the gait ------------------------------------------------------------------------

// The view follows the body: the frames' extent with a margin (obstacles outside are cut).
function bounds(frames, axes) {
  const xs = [], ys = [];
  for (const f of frames) for (const s of f) { xs.push(s[axes[0]]); ys.push(s[axes[1]]); }
  const margin = Math.max(0.3, 0.1 * (Math.max(...xs) - Math.min(...xs)));
  return {x0: Math.min(...xs) - margin, x1: Math.max(...xs) + margin,
          y0: Math.min(...ys) - margin, y1: Math.max(...ys) + margin};
}

function drawView(canvas, gait, index, axes) {
  const ctx = canvas.getContext("2d");
  const w = canvas.width, h = canvas.height, pad = 12;
  ctx.clearRect(0, 0, w, h);
  const frames = gait.frames;
  const side = axes[1] === 2;
  const obstacles = gait.obstacles;
  const b = bounds(frames, axes);
  if (side) { b.y0 = -0.02; b.y1 = Math.max(b.y1, 0.3); }
  const scale = Math.min((w - 2 * pad) / (b.x1 - b.x0 || 1), (h - 2 * pad) / (b.y1 - b.y0 || 1));
  const X = x => pad + (x - b.x0) * scale;
  const Y = y => h - pad - (y - b.y0) * scale;
  if (side) {
    ctx.strokeStyle = "#8a7f6a"; ctx.beginPath(); ctx.moveTo(0, Y(0)); ctx.lineTo(w, Y(0));
    ctx.stroke();
  }
  ctx.fillStyle = "#9aa0a6";
  for (const o of obstacles) {
    ctx.save();
    ctx.translate(X(o.pos[axes[0]]), Y(o.pos[axes[1]]));
    if (!side) ctx.rotate(-o.yaw);
    const hx = o.size[0] * scale;
    const hy = (o.shape === "box" ? o.size[side ? 2 : 1] : o.size[0]) * scale;
    if (o.shape === "box") ctx.fillRect(-hx, -hy, 2 * hx, 2 * hy);
    else { ctx.beginPath(); ctx.arc(0, 0, hx, 0, 2 * Math.PI); ctx.fill(); }
    ctx.restore();
  }
  ctx.strokeStyle = "#c8d6e5"; ctx.lineWidth = 1; ctx.beginPath();  // the centre's track
  frames.forEach((f, i) => {
    const c = [0, 1, 2].map(k => f.reduce((s, seg) => s + seg[k], 0) / f.length);
    i ? ctx.lineTo(X(c[axes[0]]), Y(c[axes[1]])) : ctx.moveTo(X(c[axes[0]]), Y(c[axes[1]]));
  });
  ctx.stroke();
  const body = frames[index];
  ctx.strokeStyle = "#555"; ctx.lineWidth = 2; ctx.beginPath();
  body.forEach((s, i) => (i ? ctx.lineTo(X(s[axes[0]]), Y(s[axes[1]]))
                            : ctx.moveTo(X(s[axes[0]]), Y(s[axes[1]]))));
  ctx.stroke();
  const radius = Math.max(2, gait.radius * scale);
  body.forEach((s, i) => {
    ctx.fillStyle = i === 0 ? "#d1495b" : "#30638e";
    ctx.beginPath(); ctx.arc(X(s[axes[0]]), Y(s[axes[1]]), radius, 0, 2 * Math.PI); ctx.fill();
  });
}

function animate(now) {
  const gait = board.gait;
  if (gait && gait.frames && gait.frames.length) {
    const index = Math.floor((now - board.started) / 1000 / gait.dt) % gait.frames.length;
    if (index !== board.frame) {
      board.frame = index;
      drawView(el("top-view"), gait, index, [0, 1]);
      drawView(el("side-view"), gait, index, [0, 2]);
      document.body.dataset.frame = String(index);
      el("gait-caption").textContent =
        `generation ${gait.generation}, fitness ${text(gait.fitness)}, ${gait.env}, ` +
        `t = ${(index * gait.dt).toFixed(1)} s`;
    }
  }
  requestAnimationFrame(animate);
}

async function loadGait(run) {
  if (!run.best || run.best.id === board.gaitId) return;
  board.gaitId = run.best.id;
  el("formulas").textContent = run.best.formulas
    ? `GenH = ${run.best.formulas[0]}\nGenV = ${run.best.formulas[1]}` : "";
  const reply = await fetch(`/api/gait?run=${encodeURIComponent(run.name)}`);
  const gait = await reply.json();
  if (gait.error) {
    el("gait-caption").textContent = gait.error;
    return;
  }
  board.gait = gait;
  board.started = performance.now();
  board.frame = -1;
  document.body.dataset.frames = String(gait.frames.length);
}

function chooseRun(runs) {
  const choice = el("run-choice");
  const names = runs.map(r => r.name);
  if (names.join("\n") !== [...choice.options].map(o => o.value).join("\n")) {
    const keep = choice.value;
    choice.replaceChildren(...names.map(n => new Option(n, n)));
    choice.value = names.includes(keep) ? keep : (names[names.length - 1] || "");
  }
  return runs.find(r => r.name === choice.value) || null;
}

async function poll() {
  try {
    const reply = await fetch("/api/state");
    const state = await reply.json();
    board.state = state;
    const runs = state.runs;
    drawCurves(runs);
    drawRuns(runs);
    drawCampaigns(state.campaigns);
    drawMaps(state.maps || []);
    const run = chooseRun(runs);
    drawWorkers(run);
    if (run) await loadGait(run);
    el("status").textContent = `${runs.length} run(s), updated ${new Date().toLocaleTimeString()}`;
  } catch (error) {
    el("status").textContent = `cannot reach the dashboard server (${error})`;
  }
  setTimeout(poll, 1000);
}

el("run-choice").addEventListener("change", () => { board.gaitId = null; });
requestAnimationFrame(animate);
poll();
