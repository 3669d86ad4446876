// The line plot of the page (the learning curves, the comparison's bands, the panels'
// curves): drawn on a canvas or, for its SVG export, on an SvgContext (js/svg.js, through
// plotSvg of js/canvas.js), with its 1-2-5 ticks and its legend above the data.
import { fitCanvas, plotSvg, projectorMode, curveTextPx, label, recordTexts, legendLayout, drawLegend, clampTo } from './canvas.js';


function niceMax(v) {
  if (!(v > 0)) return 1;
  const p = 10 ** Math.floor(Math.log10(v));
  for (const k of [1, 1.2, 1.5, 2, 2.5, 3, 4, 5, 6, 8, 10]) if (k * p >= v * (1 - 1e-12)) return k * p;
  return 10 * p;
}

/** A 1-2-5 tick step giving about `n` (6 by default, at least 2) ticks up to `max`. */
function tickStep(max, n = 6) {
  const raw = max / clampTo(Math.floor(n), 2, 6);
  const p = 10 ** Math.floor(Math.log10(raw));
  for (const k of [1, 2, 5, 10]) if (k * p >= raw * (1 - 1e-12)) return k * p;
  return 10 * p;
}

/**
 * Line plot of series { label, color, x: [], y: [], sd?: [] } (sd drawn as a band),
 * x = updates, y = control error. Returns the plot box.
 */
export function drawCurves(canvas, series, opts = {}) {
  const { ctx, w, h } = fitCanvas(canvas);
  plotsDrawn.set(canvas, { series, opts });
  const rec = recordTexts(canvas);
  return drawCurvesOn(ctx, w, h, series, opts, rec);
}

/** What each line plot last drew (its series and options), for its SVG export. */
const plotsDrawn = new WeakMap();

/**
 * The line plot a canvas shows, as an SVG document at its CSS size (null if it has drawn none).
 * @param {HTMLCanvasElement} canvas
 * @param {string} title
 */
export function curvesSvg(canvas, title) {
  const drawn = plotsDrawn.get(canvas);
  if (!drawn) return null;
  return plotSvg(canvas, title, (svg, w, h) => drawCurvesOn(svg, w, h, drawn.series, drawn.opts));
}

/** The line plot on a 2D context (a canvas's or an SvgContext) of w × h CSS px; `rec` records its text. */
function drawCurvesOn(ctx, w, h, series, opts, rec = null) {
  const px = curveTextPx(w, h);
  const u = px / 12;
  ctx.fillStyle = '#fff';
  ctx.fillRect(0, 0, w, h);
  // The legend above the plot box, out of the data, in as many rows as it needs.
  const labelled = series.filter((s) => s.label);
  const items = labelled.map((s) => ({ kind: 'line', color: s.color, label: s.label }));
  const rows = items.length ? legendLayout(ctx, items, w - 70 * u, px, u) : [];
  const legendH = rows.length * (px + 8 * u);
  const box = { x: 62 * u, y: 8 * u + legendH, w: 0, h: 0 };
  box.w = w - box.x - 14 * u;
  box.h = h - box.y - (14 * u + 2 * px);
  let xmax = opts.xmax || 1;
  let ymax = 0;
  for (const s of series) {
    for (let i = 0; i < s.x.length; i++) {
      xmax = Math.max(xmax, s.x[i]);
      ymax = Math.max(ymax, s.y[i] + (s.sd ? s.sd[i] : 0));
    }
  }
  xmax = niceMax(xmax);
  ymax = niceMax(ymax || 1);
  const X = (v) => box.x + (v / xmax) * box.w;
  const Y = (v) => box.y + box.h - (v / ymax) * box.h;
  const t = { px, color: '#333333', bg: '#ffffff', role: 'axis' };
  ctx.strokeStyle = '#d8d8d8';
  ctx.lineWidth = 1;
  const yticks = tickStep(ymax, projectorMode ? box.h / (2.2 * px) : 6);
  for (let v = 0; v <= ymax + 1e-12; v += yticks) {
    ctx.beginPath(); ctx.moveTo(box.x, Y(v) + 0.5); ctx.lineTo(box.x + box.w, Y(v) + 0.5); ctx.stroke();
    label(ctx, rec, String(Number(v.toPrecision(3))), box.x - 6 * u, Y(v), Object.assign({ align: 'right', baseline: 'middle' }, t));
  }
  const xticks = tickStep(xmax, projectorMode ? box.w / (4 * px) : 6);
  for (let v = 0; v <= xmax + 1e-9; v += xticks) {
    label(ctx, rec, String(Number(v.toPrecision(4))), X(v), box.y + box.h + 4 * u, Object.assign({ align: 'center', baseline: 'top' }, t));
  }
  label(ctx, rec, opts.xlabel || 'updates of the sensorimotor model', box.x + box.w / 2, box.y + box.h + 8 * u + px, Object.assign({ align: 'center', baseline: 'top' }, t));
  label(ctx, rec, opts.ylabel || 'control error', 1.05 * px, box.y + box.h / 2, Object.assign({ align: 'center', baseline: 'middle', rotate: -Math.PI / 2 }, t));
  ctx.strokeStyle = '#555';
  ctx.strokeRect(box.x + 0.5, box.y + 0.5, box.w, box.h);
  for (const s of series) {
    if (s.sd && s.x.length) {
      ctx.fillStyle = s.color + '33';
      ctx.beginPath();
      for (let i = 0; i < s.x.length; i++) ctx.lineTo(X(s.x[i]), Y(s.y[i] + s.sd[i]));
      for (let i = s.x.length - 1; i >= 0; i--) ctx.lineTo(X(s.x[i]), Y(Math.max(0, s.y[i] - s.sd[i])));
      ctx.closePath();
      ctx.fill();
    }
    ctx.strokeStyle = s.color;
    ctx.lineWidth = 2 * u;
    ctx.setLineDash(s.dash ? [6 * u, 4 * u] : []);
    ctx.beginPath();
    for (let i = 0; i < s.x.length; i++) {
      if (i === 0) ctx.moveTo(X(s.x[i]), Y(s.y[i])); else ctx.lineTo(X(s.x[i]), Y(s.y[i]));
    }
    ctx.stroke();
    ctx.setLineDash([]);
    if (s.dash) continue; // a run in progress: the line only
    ctx.fillStyle = s.color;
    for (let i = 0; i < s.x.length; i++) {
      ctx.beginPath();
      ctx.arc(X(s.x[i]), Y(s.y[i]), 2.5 * u, 0, 2 * Math.PI);
      ctx.fill();
    }
  }
  if (rows.length) drawLegend(ctx, rec, rows, box.x, 4 * u, px, u, '#222222', '#ffffff');
  return box;
}
