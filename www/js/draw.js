// The main view (the arm's plane, the playground, the vowel chart) composed from the
// primitives of js/canvas.js: bulk layers (density, interest heatmap) arrive as RGBA from
// Rust and are blitted; the few vector things (arm, ellipses, axes, labels) are drawn
// directly. Also Fig. 2's panel and the vocal tract's area function. Only display mapping
// happens here, no model numerics; the strategies' labels and colours come with the data.
import { fitCanvas, rgbaLayer, apply, drawRaster, projectorMode, clampTo, label, recordTexts, legendLayout, drawLegend, cross, strokeOutline, tracePath, fillDisc, mapPoints, strokeSquares, labelledPoints, drawTicks } from './canvas.js';
import { heatLayer, reachableMask, maskFill, maskOutline, HEAT_MAX_RATIO, FOCUS_MAX_AREA } from './layers.js';
import { envView } from './state.js';


/** The colour of the evaluation's test goals (hollow squares). */
export const TEST_GOAL_COLOR = '#d08cff';

/**
 * Peterson & Barney (1952), adult male averages, F1/F2 in Hz: the core's reference vowels
 * (Lab.referenceVowels()), filled in once the wasm is loaded (js/state.js, setWasm).
 * @type {[string, number, number][]}
 */
export const PB_VOWELS = [];

/**
 * The display geometry of a view: an affine map from sensory coordinates (s0, s1)
 * to CSS pixels, X = a s0 + c s1 + e, Y = b s0 + d s1 + f, inside a plot box
 * (`pad`: the margins around it, room for the axes by default).
 */
export function viewGeometry(env, bounds, w, h, axes, pad = { l: 54, r: 12, t: 12, b: 40 }) {
  // `env`: the environment's name, its view (the core's EnvView) read from Lab.envs().
  const size = Math.min(w - pad.l - pad.r, h - pad.t - pad.b);
  const box = { x: pad.l + Math.max(0, (w - pad.l - pad.r - size) / 2), y: pad.t, w: size, h: size };
  const [lo0, hi0, lo1, hi1] = bounds;
  if (envView(env).vowel_chart) {
    // Vowel chart: F2 (= s1) horizontal growing leftward, F1 (= s0) vertical growing downward.
    const sx = box.w / (hi1 - lo1);
    const sy = box.h / (hi0 - lo0);
    return { box, axes, m: [0, sy, -sx, 0, box.x + hi1 * sx, box.y - lo0 * sy] };
  }
  // The hand's plane: one scale for both axes (a metric space), the box centred.
  const k = Math.min((w - pad.l - pad.r) / (hi0 - lo0), (h - pad.t - pad.b) / (hi1 - lo1));
  const abox = { w: k * (hi0 - lo0), h: k * (hi1 - lo1) };
  abox.x = pad.l + ((w - pad.l - pad.r) - abox.w) / 2;
  abox.y = pad.t + ((h - pad.t - pad.b) - abox.h) / 2;
  return { box: abox, axes, m: [k, 0, 0, -k, abox.x - lo0 * k, abox.y + hi1 * k] };
}

/** The text size (CSS px) on a view of w × h: 12 px, or in projector mode 2.8 % of its side (14–40 px). */
function viewTextPx(w, h) {
  return projectorMode ? clampTo(Math.min(w, h) * 0.028, 14, 40) : 12;
}

/** The geometry each view last drew with (js/audio.js maps clicks through it). */
const geometries = new WeakMap();

/** @param {HTMLCanvasElement} canvas */
export function shownGeometry(canvas) {
  return geometries.get(canvas) || null;
}

/** An axis's title from the core's sensory axes (Lab.sensoryAxes): `F1 (Hz)`, `hand x`. */
function axisTitle(axis) {
  return axis.unit ? `${axis.label} (${axis.unit})` : axis.label;
}

/** The vowel chart's ticks: F2 every 500 Hz below (1000 on a small projector view), F1 every 100 Hz (200) on the left. */
function vocalTicks(g, bounds, px) {
  const { box, axes: ax } = g;
  const [lo0, hi0, lo1, hi1] = bounds;
  const hz0 = (s) => ax[0].center + ax[0].scale * s;
  const hz1 = (s) => ax[1].center + ax[1].scale * s;
  const xs = [];
  const step2 = projectorMode && box.w < 40 * px ? 1000 : 500;
  for (let f2 = Math.ceil(hz1(lo1) / step2) * step2; f2 <= hz1(hi1); f2 += step2) {
    xs.push([apply(g.m, lo0, (f2 - ax[1].center) / ax[1].scale)[0], String(f2)]);
  }
  const ys = [];
  const step1 = projectorMode && box.h < 20 * px ? 200 : 100;
  for (let f1 = Math.ceil(hz0(lo0) / step1) * step1; f1 <= hz0(hi0); f1 += step1) {
    ys.push([apply(g.m, (f1 - ax[0].center) / ax[0].scale, lo1)[1], String(f1)]);
  }
  return [xs, ys, [`${axisTitle(ax[1])} ←`, `${axisTitle(ax[0])} ↓`]];
}

/** A plane's ticks (the arm's, the playground's): every 0.5 on both axes. */
function planeTicks(g, bounds) {
  const [lo0, hi0, lo1, hi1] = bounds;
  const xs = [];
  for (let v = Math.ceil(lo0 * 2) / 2; v <= hi0 + 1e-9; v += 0.5) xs.push([apply(g.m, v, lo1)[0], v.toFixed(1)]);
  const ys = [];
  for (let v = Math.ceil(lo1 * 2) / 2; v <= hi1 + 1e-9; v += 0.5) ys.push([apply(g.m, lo0, v)[1], v.toFixed(1)]);
  return [xs, ys, [axisTitle(g.axes[0]), axisTitle(g.axes[1])]];
}

/** The view's frame, ticks and axis titles; returns the y where they end. */
function drawAxes(ctx, rec, g, bounds, env, px, u) {
  const { box } = g;
  ctx.save();
  ctx.strokeStyle = '#8a8a8a';
  ctx.lineWidth = 1;
  ctx.strokeRect(box.x + 0.5, box.y + 0.5, box.w - 1, box.h - 1);
  ctx.fillStyle = '#e6e6e6';
  const t = { px, color: '#e6e6e6', bg: '#111111', role: 'axis' };
  const [xs, ys, titles] = envView(env).vowel_chart ? vocalTicks(g, bounds, px) : planeTicks(g, bounds);
  const end = drawTicks(ctx, rec, box, xs, ys, titles, t, u);
  ctx.restore();
  return end;
}

/** The reachable area's fill and outline, made once per layer the runner sent. */
const reachableShapes = new WeakMap();

function reachableShape(r) {
  let shape = reachableShapes.get(r.rgba);
  if (!shape) {
    const mask = reachableMask(r.rgba, r.w, r.h);
    shape = { fill: maskFill(mask, [70, 95, 140], 80), lines: maskOutline(mask, r.w, r.h) };
    reachableShapes.set(r.rgba, shape);
  }
  return shape;
}

/** The interest heat map's layer and its focus outline, made once per heat map the runner sent. */
const heatShapes = new WeakMap();

function heatShape(hm) {
  let shape = heatShapes.get(hm.values);
  if (!shape) {
    const layer = heatLayer(hm.values, hm.w, hm.h);
    shape = Object.assign(layer, { lines: layer.focusArea !== null && layer.focusArea <= FOCUS_MAX_AREA ? maskOutline(layer.focus, hm.w, hm.h) : null });
    heatShapes.set(hm.values, shape);
  }
  return shape;
}

/** The test goals' colour on the projector: brighter. */
const TEST_GOAL_BRIGHT = '#f0b8ff';

/** The reachable area's outline. */
export const REACHABLE_EDGE = '#96b4e6';

/**
 * What drawView draws for a run: its last snapshot `snap`, the layers its runner sent `c`
 * and its strategy's row of Table I `info`.
 */
export function viewData(snap, c, info, overlay = null) {
  const view = envView(snap.env);
  return {
    overlay,
    env: snap.env,
    bounds: c.bounds,
    sensoryBounds: c.sensoryBounds,
    axes: c.axes,
    density: c.density,
    interest: snap.updates > 0 ? c.interest : null,
    // What the environment's view draws (the core's EnvView): the reachable area (on the
    // playground the toy's, where it can be carried), the mixture's ellipses, the arm's segments.
    reachable: view.reachable_area ? c.reachable : null,
    ellipses: view.mixture_ellipses ? c.ellipses : null,
    joints: view.arm_segments ? c.joints : null,
    vowels: view.vowel_chart,
    legend: view.legend,
    // S((x, y)) of the last iteration: the goal (goal babbling) or the forward prediction (an
    // active motor strategy); nothing during the bootstrap (competence null) or for a random
    // motor strategy, which predicts nothing. The playground's goals are its overlay's.
    goal: snap.goal && snap.competence !== null && (info.goal || info.active) && !overlay ? snap.goal : null,
    goalLabel: info.goal ? 'current goal' : 'prediction of s',
    reached: snap.reached,
    testGoals: c.testGoals,
  };
}

/** The legend's items of a view: what it shows, in the order it draws them. */
function viewLegendItems(d, heat, testColour) {
  const items = [{ kind: 'swatch', color: '#ffffff', label: d.legend.reached }];
  if (d.goal) items.push({ kind: 'swatch', color: '#3cff8f', label: d.goalLabel || 'goal' });
  if (d.ellipses && d.ellipses.length) items.push({ kind: 'line', color: '#ffd23f', label: 'mixture, 1 σ' });
  if (d.reachable) items.push({ kind: 'line', color: REACHABLE_EDGE, label: d.legend.reachable });
  if (d.overlay) items.push(...d.overlay.items);
  if (heat && heat.focusArea !== null) {
    items.push({ kind: 'bar', label: `recent goals: 1× to ${HEAT_MAX_RATIO}× uniform` });
    if (heat.lines) items.push({ kind: 'dash', color: '#ffffff', label: `half of them: ${Math.round(100 * heat.focusArea)} % of the chart` });
  }
  if (d.testGoals && d.testGoals.length) items.push({ kind: 'square', color: testColour, label: d.legend.test_goals });
  return items;
}

/**
 * The view's geometry and its legend's place, out of the data: in a column at the right when
 * the canvas is wide enough (an embedded frame), else in rows below the axes, else (a small
 * frame) collapsed. Returns the geometry (with `legend` and `px`) and the legend's rows.
 */
function viewLayout(ctx, d, items, w, h, px, u) {
  const base = { l: 54 * u, r: 12 * u, t: 10 * u, b: 14 * u + 2 * px };
  const column = legendLayout(ctx, items, 0, px, u);
  const colW = Math.max(...column.map((r) => r[0].width)) + 12 * u;
  const side = h - base.t - base.b;
  let rows = column;
  let legend = 'right';
  let g = viewGeometry(d.env, d.bounds, w, h, d.axes, Object.assign({}, base, { r: colW + 6 * u }));
  if (w - base.l - colW - 6 * u < side || column.length * (px + 8 * u) > h - 12 * u) {
    rows = legendLayout(ctx, items, w - 12 * u, px, u);
    const legendH = rows.length * (px + 8 * u);
    g = viewGeometry(d.env, d.bounds, w, h, d.axes, Object.assign({}, base, { b: base.b + legendH + 4 * u }));
    legend = 'below';
    if (Math.min(g.box.w, g.box.h) < 0.6 * Math.min(w, h)) {
      g = viewGeometry(d.env, d.bounds, w, h, d.axes, base);
      legend = 'collapsed';
    }
  }
  g.legend = legend;
  g.px = px;
  return { g, rows };
}

/** The view's raster layers on its black box: the interest heat map, the reachable area, the density. */
function drawViewLayers(ctx, g, d, heat, reach) {
  ctx.fillStyle = '#000';
  ctx.fillRect(g.box.x, g.box.y, g.box.w, g.box.h);
  ctx.imageSmoothingEnabled = true;
  if (heat) drawRaster(ctx, g, rgbaLayer('interest', heat.rgba, d.interest.w, d.interest.h), d.sensoryBounds || d.bounds);
  ctx.imageSmoothingEnabled = false;
  if (reach) drawRaster(ctx, g, rgbaLayer('reachable', reach.fill, d.reachable.w, d.reachable.h), d.bounds);
  if (d.density) drawRaster(ctx, g, rgbaLayer('density', d.density.rgba, d.density.w, d.density.h), d.bounds);
  ctx.imageSmoothingEnabled = true;
}

/** The outlines: the reachable area's, and the region holding half of the recent goals (a dashed white line with a dark halo). */
function drawViewOutlines(ctx, g, d, heat, reach, u) {
  if (reach) {
    ctx.strokeStyle = REACHABLE_EDGE;
    ctx.lineWidth = 1.75 * u;
    ctx.lineCap = 'square';
    strokeOutline(ctx, g, reach.lines, d.reachable.w, d.reachable.h, d.bounds);
  }
  if (heat && heat.lines) {
    const sb = d.sensoryBounds || d.bounds;
    ctx.lineCap = 'butt';
    ctx.strokeStyle = 'rgba(0,0,0,0.7)';
    ctx.lineWidth = 4 * u;
    strokeOutline(ctx, g, heat.lines, d.interest.w, d.interest.h, sb);
    ctx.strokeStyle = '#ffffff';
    ctx.lineWidth = 2 * u;
    ctx.setLineDash([6 * u, 4 * u]);
    strokeOutline(ctx, g, heat.lines, d.interest.w, d.interest.h, sb);
    ctx.setLineDash([]);
  }
}

/** The mixture's Gaussians projected on S at 1 σ (Float64Array, 6 per component: centre, axes, angle). */
function drawEllipses(ctx, m, ellipses, u) {
  ctx.strokeStyle = '#ffd23f';
  ctx.lineWidth = 1.5 * u;
  for (let i = 0; i + 5 < ellipses.length; i += 6) {
    const [cx, cy, a, b, angle] = ellipses.subarray(i, i + 5);
    ctx.save();
    ctx.transform(...m);
    ctx.beginPath();
    ctx.ellipse(cx, cy, Math.max(a, 1e-6), Math.max(b, 1e-6), angle, 0, 2 * Math.PI);
    ctx.restore();
    ctx.stroke();
  }
}

/** Peterson & Barney's vowels on the vowel chart, labelled. */
function drawVowels(ctx, rec, g, axes, px, u) {
  const points = PB_VOWELS.map(([v, f1, f2]) => [...apply(g.m, (f1 - axes[0].center) / axes[0].scale, (f2 - axes[1].center) / axes[1].scale), `/${v}/`]);
  labelledPoints(ctx, rec, points, '#6fd3ff', 3 * u, 12 * u, { px: 1.25 * px, weight: 600, bg: '#000000', halo: 3 * u });
}

/** The arm: its segments (red on a dark halo), the base and the joints (white discs). */
function drawArm(ctx, m, joints, u) {
  const points = mapPoints(m, joints);
  ctx.lineCap = 'round';
  ctx.lineJoin = 'round';
  tracePath(ctx, points);
  ctx.strokeStyle = '#000';
  ctx.lineWidth = 7 * u;
  ctx.stroke();
  ctx.strokeStyle = '#ff5c5c';
  ctx.lineWidth = 4 * u;
  ctx.stroke();
  ctx.fillStyle = '#fff';
  points.forEach(([x, y], i) => fillDisc(ctx, x, y, (i === 0 ? 5 : 2.5) * u));
}

/** The point reached by the last iteration: a white disc ringed in black. */
function drawReached(ctx, m, reached, u) {
  const [x, y] = apply(m, reached[0], reached[1]);
  ctx.fillStyle = '#fff';
  ctx.strokeStyle = '#000';
  ctx.lineWidth = u;
  ctx.beginPath();
  ctx.arc(x, y, 4 * u, 0, 2 * Math.PI);
  ctx.fill();
  ctx.stroke();
}

/** The marks in the data, clipped to the box, in the order they lie on one another. */
function drawViewMarks(ctx, rec, g, d, px, u) {
  const testColour = projectorMode ? TEST_GOAL_BRIGHT : TEST_GOAL_COLOR;
  if (d.ellipses && d.ellipses.length) drawEllipses(ctx, g.m, d.ellipses, u);
  if (d.testGoals && d.testGoals.length) strokeSquares(ctx, g.m, d.testGoals, 3.5 * u, [['#000', 3.5 * u], [testColour, 1.75 * u]]);
  if (d.vowels) drawVowels(ctx, rec, g, d.axes, px, u);
  if (d.overlay) d.overlay.draw(ctx, (s0, s1) => apply(g.m, s0, s1), u, d.bounds);
  if (d.joints && d.joints.length >= 4) drawArm(ctx, g.m, d.joints, u);
  if (d.reached) drawReached(ctx, g.m, d.reached, u);
  if (d.goal) {
    const [x, y] = apply(g.m, d.goal[0], d.goal[1]);
    cross(ctx, x, y, 8 * u, '#3cff8f', u);
  }
}

/**
 * Draws the main view. `d` holds: env, bounds, axes, density {rgba,w,h}, interest {values,w,h}|null
 * (the heat map, Lab.interestHeatmap), reachable {rgba,w,h}|null, ellipses (Float64Array, 6 per
 * component), joints, goal, reached, testGoals (Float64Array, 2 per goal: the evaluation's test set in S).
 * The legend lies below the axes, out of the data; on a view too small for it, it collapses (the
 * caption says the same).
 */
export function drawView(canvas, d) {
  const { ctx, w, h } = fitCanvas(canvas);
  const rec = recordTexts(canvas);
  const px = viewTextPx(w, h);
  const u = px / 12;
  ctx.fillStyle = '#111';
  ctx.fillRect(0, 0, w, h);
  const heat = d.interest ? heatShape(d.interest) : null;
  const reach = d.reachable ? reachableShape(d.reachable) : null;
  const items = viewLegendItems(d, heat, projectorMode ? TEST_GOAL_BRIGHT : TEST_GOAL_COLOR);
  const { g, rows } = viewLayout(ctx, d, items, w, h, px, u);
  geometries.set(canvas, g);
  drawViewLayers(ctx, g, d, heat, reach);
  ctx.save();
  ctx.beginPath();
  ctx.rect(g.box.x, g.box.y, g.box.w, g.box.h);
  ctx.clip();
  drawViewOutlines(ctx, g, d, heat, reach, u);
  drawViewMarks(ctx, rec, g, d, px, u);
  ctx.restore();
  const axesEnd = drawAxes(ctx, rec, g, d.bounds, d.env, px, u);
  if (g.legend === 'below') drawLegend(ctx, rec, rows, 6 * u, axesEnd + 4 * u, px, u, '#f0f0f0', '#111111');
  if (g.legend === 'right') drawLegend(ctx, rec, rows, g.box.x + g.box.w + 12 * u, g.box.y, px, u, '#f0f0f0', '#111111');
  return g;
}

/**
 * One panel of Fig. 2: the reached-point density (white) over the interest heatmap, in the
 * main view's geometry (same orientation and aspect) with thin margins and no axes.
 * @param {HTMLCanvasElement} canvas
 * @param {string} env
 * @param {import('./state.js').Fig2Panel} p
 */
export function drawFig2Panel(canvas, env, p) {
  const { ctx, w, h } = fitCanvas(canvas);
  ctx.fillStyle = '#111';
  ctx.fillRect(0, 0, w, h);
  const g = viewGeometry(env, p.density.bounds, w, h, null, { l: 3, r: 3, t: 3, b: 3 });
  ctx.fillStyle = '#000';
  ctx.fillRect(g.box.x, g.box.y, g.box.w, g.box.h);
  ctx.imageSmoothingEnabled = true;
  drawRaster(ctx, g, rgbaLayer('fig2-interest', p.interest.rgba, p.interest.w, p.interest.h), p.interest.bounds);
  ctx.imageSmoothingEnabled = false;
  drawRaster(ctx, g, rgbaLayer('fig2-density', p.density.rgba, p.density.w, p.density.h), p.density.bounds);
  ctx.imageSmoothingEnabled = true;
  ctx.strokeStyle = '#8a8a8a';
  ctx.lineWidth = 1;
  ctx.strokeRect(g.box.x + 0.5, g.box.y + 0.5, g.box.w - 1, g.box.h - 1);
}

/** The vocal tract's area function as a tube profile, glottis at the bottom, lips at the top. */
export function drawAreaFunction(canvas, areas, maxArea) {
  const { ctx, w, h } = fitCanvas(canvas);
  ctx.fillStyle = '#111';
  ctx.fillRect(0, 0, w, h);
  if (!areas || !areas.length) return;
  const n = areas.length;
  const vertical = h >= w;
  const margin = projectorMode ? clampTo(Math.min(w, h) * 0.11, 14, 28) + 6 : 18; // room for the labels
  const len = (vertical ? h : w) - 2 * margin;
  const across = (vertical ? w : h) - 16;
  const step = len / n;
  ctx.fillStyle = '#e9a6a6';
  ctx.strokeStyle = '#ff5c5c';
  for (let i = 0; i < n; i++) {
    const half = Math.min(1, areas[i] / maxArea) * across / 2;
    if (vertical) ctx.fillRect(w / 2 - half, h - margin - (i + 1) * step, 2 * half, step + 0.5);
    else ctx.fillRect(margin + i * step, h / 2 - half, step + 0.5, 2 * half);
  }
  const rec = recordTexts(canvas);
  const px = projectorMode ? clampTo(Math.min(w, h) * 0.11, 14, 28) : 11;
  const t = { px, color: '#e6e6e6', bg: '#111111', role: 'axis' };
  if (vertical) {
    label(ctx, rec, 'lips', w / 2, 2, Object.assign({ align: 'center', baseline: 'top' }, t));
    label(ctx, rec, 'glottis', w / 2, h - 2, Object.assign({ align: 'center', baseline: 'bottom' }, t));
  } else {
    label(ctx, rec, 'glottis', 2, 2, Object.assign({ baseline: 'top' }, t));
    label(ctx, rec, 'lips', w - 2, 2, Object.assign({ align: 'right', baseline: 'top' }, t));
  }
}
