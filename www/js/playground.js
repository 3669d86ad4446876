// The playground (docs/modules.md: the arm, a toy it can carry, a ball that random-walks and
// a still one): what its view draws over the arm's (the objects, the goals coloured by module,
// where the toy was carried), its learning curves (the toy's, the headline, and the hand's) and
// the share of the goals each module received, update by update, as a stacked plot. Only
// display mapping happens here: the numbers are the core's (Lab.scene, Lab.moduleChoices,
// Lab.moduleGoals, Lab.carried, Lab.moduleCurves).
import { fitCanvas, plotSvg, plotLabel, legendLayout, drawLegend, recordTexts } from './canvas.js';

/** One colour per module (Okabe & Ito's palette), in the order of Lab.scene().modules. */
export const MODULE_COLOURS = { hand: '#56b4e9', toy: '#e69f00', 'distractor-1': '#f0e442', 'distractor-2': '#009e73', m: '#56b4e9', s: '#d55e00' };
/** Where the toy was carried (a paler orange than its goals). */
const CARRIED_COLOUR = '#ffcf8a';
/** The modules as a legend names them. */
const MODULE_LABELS = { hand: 'hand', toy: 'toy', 'distractor-1': 'distractor 1 (random walk)', 'distractor-2': 'distractor 2 (still)' };

/** The modules as the shares plot's legend names them (its overall share follows). */
const SHORT_LABELS = { hand: 'hand', toy: 'toy', 'distractor-1': 'distractor 1 (walks)', 'distractor-2': 'distractor 2 (still)', m: 'X = M (motor babbling)', s: 'X = S (goal babbling)' };

/** A module's colour (grey for a name the table does not know). */
export function moduleColour(name) {
  return MODULE_COLOURS[name] || '#9a9a9a';
}

/** A module's label. */
export function moduleLabel(name) {
  return MODULE_LABELS[name] || name;
}

/**
 * What the playground adds to the arm's view (drawView's `overlay`): legend items and a
 * drawing function over the view's map `at(s0, s1) → [x, y]` (CSS px) with the unit `u` and the
 * display bounds `bounds` [lo₀, hi₀, lo₁, hi₁].
 * `snap` the last snapshot (its `reached` is all of S: hand, toy, distractor 1, distractor 2),
 * `pg` the run's playground state (js/state.js), `info` the strategy's row.
 */
export function playgroundOverlay(snap, pg, info) {
  const scene = pg.scene;
  if (!scene) return null;
  const mods = scene.modules;
  const items = [];
  if (info.modular) for (const m of mods) items.push({ kind: 'swatch', color: moduleColour(m.name), label: `${moduleLabel(m.name)}: goals` });
  else if (info.goal) items.push({ kind: 'line', color: '#3cff8f', label: 'current goal: one cross per object' });
  items.push({ kind: 'ring', color: '#ffffff', label: 'the balls now' });
  items.push({ kind: 'dash', color: moduleColour('toy'), label: 'toy’s start' });
  const carried = pg.carried.length / 2;
  items.push({ kind: 'swatch', color: CARRIED_COLOUR, label: `toy carried to (${carried.toLocaleString('en')} times)` });
  const draw = (ctx, at, u, bounds) => {
    // The goals of each module's window and the toy's carried positions: thousands of dots,
    // drawn into a layer of their own only when they or the view's geometry change.
    drawDots(ctx, at, info.modular ? pg.goals : null, pg.carried, mods, bounds);
    // The toy's start: a dashed ring (the hand carries it when it passes within toy_radius).
    const [tx, ty] = at(scene.toy_start[0], scene.toy_start[1]);
    const [rx] = at(scene.toy_start[0] + scene.toy_radius, scene.toy_start[1]);
    ctx.save();
    ctx.strokeStyle = moduleColour('toy');
    ctx.lineWidth = 1.5 * u;
    ctx.setLineDash([3 * u, 2 * u]);
    ctx.beginPath();
    ctx.arc(tx, ty, Math.max(6 * u, Math.abs(rx - tx)), 0, 2 * Math.PI);
    ctx.stroke();
    ctx.restore();
    // The balls where they are now (the last observed s: toy, distractor 1, distractor 2).
    const s = snap.reached;
    for (const m of mods) {
      if (m.name === 'hand') continue;
      const p = s ? [s[m.dims[0]], s[m.dims[1]]] : m.name === 'toy' ? scene.toy_start : m.name === 'distractor-2' ? scene.distractor_still : null;
      if (!p) continue;
      const [x, y] = at(p[0], p[1]);
      pgRing(ctx, x, y, 6 * u, moduleColour(m.name), u);
    }
    // The current goal: a cross on the chosen module (modular), or on each object (a goal in all of S).
    const g = snap.goal && snap.competence !== null ? snap.goal : null;
    if (g && info.modular && snap.module !== null && snap.module !== undefined) {
      const m = mods[snap.module];
      const [x, y] = at(g[m.dims[0]], g[m.dims[1]]);
      pgCross(ctx, x, y, 8 * u, moduleColour(m.name), u);
    } else if (g && info.goal) {
      for (const m of mods) {
        const [x, y] = at(g[m.dims[0]], g[m.dims[1]]);
        pgCross(ctx, x, y, 6 * u, '#3cff8f', u);
      }
    }
  };
  return { items, draw };
}

/** Cells per side of the dots' layer (as the reached-point density's). */
const DOT_CELLS = 200;
/** The dots' layer: a DOT_CELLS² RGBA canvas over the view's display bounds, and what it shows. */
const dots = { canvas: null, goals: null, carried: -1, bounds: '' };

const rgbOf = (hex) => [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16));

/**
 * Draws the goals by module and the carried positions on `ctx`: one cell each of a raster layer
 * over `bounds` (rebuilt when they change), blitted as the density layer is, so that thousands
 * of dots cost one small drawImage per frame.
 */
function drawDots(ctx, at, goals, carried, mods, bounds) {
  const n = DOT_CELLS;
  const [lo0, hi0, lo1, hi1] = bounds;
  if (!dots.canvas) {
    dots.canvas = document.createElement('canvas');
    dots.canvas.width = n;
    dots.canvas.height = n;
  }
  const bkey = Array.from(bounds).join(' ');
  if (goals !== dots.goals || carried.length !== dots.carried || bkey !== dots.bounds) {
    Object.assign(dots, { goals, carried: carried.length, bounds: bkey });
    const px = new Uint8ClampedArray(n * n * 4);
    const put = (x, y, rgb, alpha, size) => {
      const i = Math.floor(((x - lo0) / (hi0 - lo0)) * n);
      const j = Math.floor(((hi1 - y) / (hi1 - lo1)) * n);
      for (let dj = 0; dj < size; dj++) {
        for (let di = 0; di < size; di++) {
          const a = i + di;
          const b = j + dj;
          if (a < 0 || a >= n || b < 0 || b >= n) continue;
          const o = 4 * (b * n + a);
          px[o] = rgb[0]; px[o + 1] = rgb[1]; px[o + 2] = rgb[2]; px[o + 3] = alpha;
        }
      }
    };
    if (goals) {
      const colours = mods.map((m) => rgbOf(moduleColour(m.name)));
      for (let i = 0; i + 2 < goals.length; i += 3) put(goals[i], goals[i + 1], colours[goals[i + 2]], 150, 1);
    }
    const c = rgbOf(CARRIED_COLOUR);
    for (let i = 0; i + 1 < carried.length; i += 2) put(carried[i], carried[i + 1], c, 255, 2);
    dots.canvas.getContext('2d').putImageData(new ImageData(px, n, n), 0, 0);
  }
  // Cell (u, v) covers s0 ∈ [lo0 + u·w, …), s1 ∈ (hi1 − (v + 1)·h, hi1 − v·h]: the view's map on it.
  const [ex, ey] = at(lo0, hi1);
  const [ax, ay] = at(lo0 + (hi0 - lo0) / n, hi1);
  const [cx, cy] = at(lo0, hi1 - (hi1 - lo1) / n);
  ctx.save();
  ctx.imageSmoothingEnabled = false;
  ctx.transform(ax - ex, ay - ey, cx - ex, cy - ey, ex, ey);
  ctx.drawImage(dots.canvas, 0, 0);
  ctx.restore();
}

function pgRing(ctx, x, y, r, colour, u) {
  ctx.save();
  ctx.lineWidth = 4.5 * u;
  ctx.strokeStyle = '#000';
  ctx.beginPath();
  ctx.arc(x, y, r, 0, 2 * Math.PI);
  ctx.stroke();
  ctx.lineWidth = 2.5 * u;
  ctx.strokeStyle = colour;
  ctx.stroke();
  ctx.restore();
}

function pgCross(ctx, x, y, r, colour, u) {
  ctx.save();
  ctx.beginPath();
  ctx.moveTo(x - r, y); ctx.lineTo(x + r, y); ctx.moveTo(x, y - r); ctx.lineTo(x, y + r);
  ctx.strokeStyle = '#000';
  ctx.lineWidth = 4 * u;
  ctx.stroke();
  ctx.strokeStyle = colour;
  ctx.lineWidth = 2 * u;
  ctx.stroke();
  ctx.restore();
}

/**
 * The playground's learning curves for drawCurves: the toy's (the headline, the run's curve) in
 * the strategy's colour, the hand's in the hand's colour.
 * @param {{updates: number[], errors: number[]}} curve  the run's (the toy's) curve
 * @param {{names: string[], headline: string, errors: number[][]} | null} curves  per module
 * @param {{label: string, colour: string}} info
 */
export function playgroundSeries(curve, curves, info) {
  const series = [{ label: `${info.label}: toy (headline)`, color: info.colour, x: curve.updates, y: curve.errors }];
  if (curves) {
    curves.names.forEach((name, k) => {
      if (name !== curves.headline) series.push({ label: `${name}`, color: moduleColour(name), x: curve.updates.slice(0, curves.errors[k].length), y: curves.errors[k] });
    });
  }
  return series;
}

/** What the shares plot last drew on each canvas, for its SVG export. */
const sharesDrawn = new WeakMap();

/**
 * The share of the goals each module received per update, stacked (Lab.moduleChoices):
 * `choices` {names, counts: counts[u][k]}, the goals of module k chosen with u updates done;
 * `xmax` the updates the x axis reaches at least. `opts` (the panel of model babbling's, js/babbling.js):
 * `colour(name)` and `label(name)` for the bands, `xper` the x units per row of `counts`
 * (default 1), `xlabel`, and `uniform: false` to leave out the dashed uniform shares.
 * @param {HTMLCanvasElement} canvas
 * @param {{colour?: (name: string) => string, label?: (name: string) => string, xper?: number, xlabel?: string, uniform?: boolean}} [opts]
 */
export function drawShares(canvas, choices, xmax, opts = {}) {
  const { ctx, w, h } = fitCanvas(canvas);
  sharesDrawn.set(canvas, { choices, xmax, opts });
  const rec = recordTexts(canvas);
  return drawSharesOn(ctx, w, h, choices, xmax, rec, opts);
}

/** The shares plot a canvas shows, as an SVG document (null if it has drawn none). */
export function sharesSvg(canvas, title) {
  const drawn = sharesDrawn.get(canvas);
  if (!drawn) return null;
  return plotSvg(canvas, title, (svg, w, h) => drawSharesOn(svg, w, h, drawn.choices, drawn.xmax, null, drawn.opts));
}

/** The modules' overall shares so far, [0, 1] each (null before the first goal). */
export function overallShares(choices) {
  if (!choices || !choices.counts.length) return null;
  const tot = choices.names.map((_, k) => choices.counts.reduce((a, r) => a + r[k], 0));
  const all = tot.reduce((a, b) => a + b, 0);
  return all ? tot.map((t) => t / all) : null;
}

function drawSharesOn(ctx, w, h, choices, xmax, rec, opts = {}) {
  const { px, u } = plotLabel.size(w, h);
  const colourOf = opts.colour || moduleColour;
  const labelOf = opts.label || ((n) => SHORT_LABELS[n] || n);
  const per = opts.xper || 1;
  const uniform = opts.uniform !== false;
  ctx.fillStyle = '#fff';
  ctx.fillRect(0, 0, w, h);
  const names = choices ? choices.names : [];
  const overall = overallShares(choices);
  const items = names.map((n, k) => ({ kind: 'swatch', color: colourOf(n), label: overall ? `${labelOf(n)} ${Math.round(100 * overall[k])} %` : labelOf(n) }));
  if (uniform) items.push({ kind: 'dash', color: '#333333', label: 'uniform' });
  const rows = legendLayout(ctx, items, w - 70 * u, px, u);
  const legendH = rows.length * (px + 8 * u);
  const box = { x: 62 * u, y: 8 * u + legendH, w: 0, h: 0 };
  box.w = w - box.x - 14 * u;
  box.h = h - box.y - (14 * u + 2 * px);
  const counts = choices ? choices.counts : [];
  const n = counts.length;
  const top = Math.max(xmax || 1, n);
  const X = (v) => box.x + (v / top) * box.w;
  const Y = (v) => box.y + box.h - v * box.h;
  const t = { px, color: '#333333', bg: '#ffffff', role: 'axis' };
  // The stack: module k's band between the cumulative shares of modules < k and ≤ k, per update.
  const rowsShares = counts.map((r) => {
    const sum = r.reduce((a, b) => a + b, 0);
    return sum ? r.map((c) => c / sum) : null;
  });
  for (let k = names.length - 1; k >= 0; k--) {
    ctx.fillStyle = colourOf(names[k]);
    ctx.beginPath();
    let started = false;
    const upper = [];
    for (let i = 0; i < n; i++) {
      const s = rowsShares[i];
      if (!s) continue;
      let below = 0;
      for (let j = 0; j < k; j++) below += s[j];
      const above = below + s[k];
      upper.push([i, above]);
      if (!started) { ctx.moveTo(X(i), Y(below)); started = true; } else ctx.lineTo(X(i), Y(below));
      ctx.lineTo(X(i + 1), Y(below));
    }
    for (let j = upper.length - 1; j >= 0; j--) {
      const [i, above] = upper[j];
      ctx.lineTo(X(i + 1), Y(above));
      ctx.lineTo(X(i), Y(above));
    }
    if (started) {
      ctx.closePath();
      ctx.fill();
    }
  }
  // The uniform shares (1/K, 2/K, …): where the bands' edges lie if every module is chosen alike.
  ctx.strokeStyle = '#333333';
  ctx.lineWidth = 1.5 * u;
  ctx.setLineDash([5 * u, 3 * u]);
  for (let k = 1; uniform && k < names.length; k++) {
    ctx.beginPath();
    ctx.moveTo(box.x, Y(k / names.length));
    ctx.lineTo(box.x + box.w, Y(k / names.length));
    ctx.stroke();
  }
  ctx.setLineDash([]);
  for (const v of [0, 0.25, 0.5, 0.75, 1]) plotLabel.draw(ctx, rec, `${Math.round(100 * v)} %`, box.x - 6 * u, Y(v), Object.assign({ align: 'right', baseline: 'middle' }, t));
  const step = niceStep(top * per);
  for (let v = 0; v <= top * per + 1e-9; v += step) plotLabel.draw(ctx, rec, per === 1 ? String(v) : v.toLocaleString('en'), X(v / per), box.y + box.h + 4 * u, Object.assign({ align: 'center', baseline: 'top' }, t));
  plotLabel.draw(ctx, rec, opts.xlabel || 'updates of the sensorimotor model', box.x + box.w / 2, box.y + box.h + 8 * u + px, Object.assign({ align: 'center', baseline: 'top' }, t));
  plotLabel.draw(ctx, rec, 'share of the goals', 1.05 * px, box.y + box.h / 2, Object.assign({ align: 'center', baseline: 'middle', rotate: -Math.PI / 2 }, t));
  ctx.strokeStyle = '#555';
  ctx.lineWidth = 1;
  ctx.strokeRect(box.x + 0.5, box.y + 0.5, box.w, box.h);
  if (rows.length) drawLegend(ctx, rec, rows, box.x, 4 * u, px, u, '#222222', '#ffffff');
  return box;
}

/** A 1-2-5 step giving at most about 6 ticks up to `max`. */
function niceStep(max) {
  const raw = max / 6;
  const p = 10 ** Math.floor(Math.log10(raw));
  for (const k of [1, 2, 5, 10]) if (k * p >= raw) return Math.max(1, k * p);
  return 10 * p;
}

/**
 * Sets up the run's playground state from the runner's 'started' message (its scene, or null).
 * @param {any} pg  the run's playground state (js/state.js)
 * @param {any} scene  Lab.scene()
 */
export function startPlayground(pg, scene) {
  pg.scene = scene;
  if (!scene) return;
  const names = scene.modules.filter((m) => m.controllable).map((m) => m.name);
  pg.curves = { names, headline: scene.headline, errors: names.map(() => []) };
}

/**
 * Keeps what a runner's view brings for the playground: the modules' errors of its evaluations,
 * the goals per module and update (the rows from `from` on replace the page's), the goals of
 * the modules' windows and the toy's new carried positions.
 * @param {any} pg  the run's playground state (js/state.js)
 * @param {any} v  the view
 */
export function takePlaygroundView(pg, v) {
  if (!pg.scene) return;
  for (const e of v.evals) {
    if (e[2] && pg.curves) e[2].forEach((err, k) => pg.curves.errors[k].push(err));
  }
  if (v.choices) {
    if (!pg.choices) pg.choices = { names: v.choices.names, counts: [] };
    pg.choices.counts.length = Math.min(pg.choices.counts.length, v.choices.from);
    pg.choices.counts.push(...v.choices.counts);
  }
  if (v.moduleGoals !== undefined) pg.goals = v.moduleGoals;
  if (v.carried) for (let i = 0; i < v.carried.length; i++) pg.carried.push(v.carried[i]);
}

/** The playground's display axes: the plane all its objects share (in arm lengths). */
export const PLANE_AXES = [
  { label: 'x', unit: '', center: 0, scale: 1 },
  { label: 'y', unit: '', center: 0, scale: 1 },
];
