// Drawing primitives on a 2D context, the same for every plot of the page: the canvas fitted
// to devicePixelRatio, RGBA layers blitted with one putImageData each and drawn through a
// view's affine map, the text size and the projector mode, labels (recorded for the tests),
// legends, and the marks: paths, discs, hollow squares, crosses, labelled points, outlines,
// an axis frame's ticks and titles. What to draw where, environment by environment, is
// js/draw.js's (the main view) and each panel's own module.
import { heatColour } from './layers.js';
import { SvgContext } from './svg.js';


/** Sizes the canvas's backing store to its CSS box × devicePixelRatio; returns { ctx, w, h } in CSS pixels. */
export function fitCanvas(canvas) {
  const dpr = Math.max(1, Math.min(4, globalThis.devicePixelRatio || 1));
  const rect = canvas.getBoundingClientRect();
  const w = Math.max(50, Math.round(rect.width));
  const h = Math.max(50, Math.round(rect.height));
  const bw = Math.round(w * dpr);
  const bh = Math.round(h * dpr);
  if (canvas.width !== bw || canvas.height !== bh) {
    canvas.width = bw;
    canvas.height = bh;
  }
  const ctx = canvas.getContext('2d');
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  return { ctx, w, h, dpr };
}

/**
 * A vector plot a canvas shows, drawn again as an SVG document at the canvas's CSS size:
 * `draw(svg, w, h)` draws it on an SvgContext (js/svg.js) of w × h CSS px.
 */
export function plotSvg(canvas, title, draw) {
  const rect = canvas.getBoundingClientRect();
  const w = Math.max(50, Math.round(rect.width));
  const h = Math.max(50, Math.round(rect.height));
  const svg = new SvgContext(w, h);
  draw(svg, w, h);
  return svg.toString(title);
}

const layerCanvases = new Map();

/** An offscreen canvas holding one RGBA layer (one putImageData). */
export function rgbaLayer(key, rgba, width, height) {
  let c = layerCanvases.get(key);
  if (!c) {
    c = document.createElement('canvas');
    layerCanvases.set(key, c);
  }
  if (c.width !== width || c.height !== height) {
    c.width = width;
    c.height = height;
  }
  if (rgba.length === width * height * 4) {
    c.getContext('2d').putImageData(new ImageData(rgba, width, height), 0, 0);
  }
  return c;
}

export function apply(m, s0, s1) {
  return [m[0] * s0 + m[2] * s1 + m[4], m[1] * s0 + m[3] * s1 + m[5]];
}

/** Draws a raster layer whose pixel (i, j) covers s0 ∈ cell i (left→right), s1 ∈ cell j (top = high). */
export function drawRaster(ctx, g, layer, bounds) {
  const [lo0, hi0, lo1, hi1] = bounds;
  const pw = (hi0 - lo0) / layer.width;
  const ph = (hi1 - lo1) / layer.height;
  const m = g.m;
  // pixel (u, v) → s = (lo0 + u pw, hi1 - v ph) → screen
  const a = m[0] * pw, b = m[1] * pw, c = -m[2] * ph, d = -m[3] * ph;
  const [e, f] = apply(m, lo0, hi1);
  ctx.save();
  ctx.beginPath();
  ctx.rect(g.box.x, g.box.y, g.box.w, g.box.h);
  ctx.clip();
  ctx.transform(a, b, c, d, e, f);
  ctx.drawImage(layer, 0, 0);
  ctx.restore();
}

// ---- text, legends and the projector mode ------------------------------------------

/** Projector mode (?projector=1), read by the plots that scale their text and marks with it. */
export let projectorMode = false;

/** Projector mode: the plots' text, marks and legends scale with the plot (?projector=1). */
export function setProjector(on) {
  projectorMode = Boolean(on);
}

export const clampTo = (v, lo, hi) => Math.max(lo, Math.min(hi, v));

/** The text size (CSS px) on a line plot of w × h: 12 px, or in projector mode 3.6 % of its width, at most 8 % of its height (14–36 px). */
export function curveTextPx(w, h) {
  return projectorMode ? clampTo(Math.min(w * 0.036, h * 0.08), 14, 36) : 12;
}

/** The text each canvas last drew, for the tests: {text, px, color, bg, x0, y0, x1, y1, role}. */
const textDrawn = new WeakMap();

/** @param {HTMLCanvasElement} canvas */
export function plotTexts(canvas) {
  return textDrawn.get(canvas) || [];
}

/**
 * Draws one label and records it (`rec`): `o` = {px, weight, color, bg (what lies behind it),
 * align, baseline, rotate, halo (a stroke of bg around it, px), role}.
 */
export function label(ctx, rec, text, x, y, o) {
  ctx.save();
  ctx.font = `${o.weight ? `${o.weight} ` : ''}${o.px}px system-ui, sans-serif`;
  ctx.textAlign = o.align || 'left';
  ctx.textBaseline = o.baseline || 'alphabetic';
  const tw = ctx.measureText(text).width;
  ctx.translate(x, y);
  if (o.rotate) ctx.rotate(o.rotate);
  if (o.halo) {
    ctx.lineWidth = o.halo;
    ctx.lineJoin = 'round';
    ctx.strokeStyle = o.bg;
    ctx.strokeText(text, 0, 0);
  }
  ctx.fillStyle = o.color;
  ctx.fillText(text, 0, 0);
  ctx.restore();
  if (!rec) return;
  const ax = { left: 0, start: 0, center: -tw / 2, right: -tw, end: -tw }[o.align || 'left'];
  const ay = { top: 0, hanging: 0, middle: -o.px / 2, alphabetic: -0.8 * o.px, bottom: -o.px }[o.baseline || 'alphabetic'];
  let box = [ax, ay, ax + tw, ay + o.px];
  if (o.rotate) box = [ay, -(ax + tw), ay + o.px, -ax]; // −90°: (x, y) → (y, −x)
  rec.push({ text, px: o.px, color: o.color, bg: o.bg, x0: x + box[0], y0: y + box[1], x1: x + box[2], y1: y + box[3], role: o.role || 'text' });
}

/** A line plot's text size `{px, u}` on w × h, and its `draw(ctx, rec, text, x, y, o)` (for js/playground.js). */
export const plotLabel = {
  size(w, h) {
    const px = curveTextPx(w, h);
    return { px, u: px / 12 };
  },
  draw: label,
};

/** A fresh record of the text a canvas draws (read by the tests through plotTexts). */
export function recordTexts(canvas) {
  const rec = [];
  textDrawn.set(canvas, rec);
  return rec;
}

/** Lays legend items out in rows of at most `maxWidth`; each item gets its x and row. */
export function legendLayout(ctx, items, maxWidth, px, u) {
  ctx.save();
  ctx.font = `${px}px system-ui, sans-serif`;
  const rows = [];
  let row = [];
  let x = 0;
  for (const it of items) {
    const mark = it.kind === 'bar' ? 44 * u : it.kind === 'line' || it.kind === 'dash' ? 20 * u : 14 * u;
    const width = mark + 6 * u + ctx.measureText(it.label).width;
    if (row.length && x + width > maxWidth) {
      rows.push(row);
      row = [];
      x = 0;
    }
    row.push(Object.assign({}, it, { x, mark, width }));
    x += width + 16 * u;
  }
  if (row.length) rows.push(row);
  ctx.restore();
  return rows;
}

/** Draws a legend's rows from (x, y) on a background `bg` (outside the data). */
export function drawLegend(ctx, rec, rows, x, y, px, u, fg, bg) {
  const lineH = px + 8 * u;
  rows.forEach((row, r) => {
    const cy = y + r * lineH + lineH / 2;
    for (const it of row) {
      const mx = x + it.x;
      ctx.save();
      if (it.kind === 'bar') {
        const grad = ctx.createLinearGradient(mx, 0, mx + it.mark, 0);
        for (let k = 0; k <= 4; k++) grad.addColorStop(k / 4, `rgb(${heatColour(k / 4).join(',')})`);
        ctx.fillStyle = grad;
        ctx.fillRect(mx, cy - 5 * u, it.mark, 10 * u);
      } else if (it.kind === 'line' || it.kind === 'dash') {
        ctx.strokeStyle = it.color;
        ctx.lineWidth = 2.5 * u;
        ctx.setLineDash(it.kind === 'dash' ? [5 * u, 3 * u] : []);
        ctx.beginPath();
        ctx.moveTo(mx, cy);
        ctx.lineTo(mx + it.mark, cy);
        ctx.stroke();
      } else if (it.kind === 'ring') {
        ctx.strokeStyle = it.color;
        ctx.lineWidth = 2 * u;
        ctx.beginPath();
        ctx.arc(mx + 7 * u, cy, 5 * u, 0, 2 * Math.PI);
        ctx.stroke();
      } else if (it.kind === 'square') {
        ctx.strokeStyle = it.color;
        ctx.lineWidth = 2 * u;
        ctx.strokeRect(mx + 2 * u, cy - 5 * u, 10 * u, 10 * u);
      } else {
        ctx.fillStyle = it.color;
        ctx.fillRect(mx + 1 * u, cy - 6 * u, 12 * u, 12 * u);
      }
      ctx.restore();
      label(ctx, rec, it.label, mx + it.mark + 6 * u, cy, { px, color: fg, bg, baseline: 'middle', role: 'legend' });
    }
  });
  return rows.length * lineH;
}

// ---- marks ----------------------------------------------------------------------

export function cross(ctx, x, y, r, color, u) {
  ctx.save();
  ctx.strokeStyle = '#000';
  ctx.lineWidth = 4 * u;
  ctx.beginPath();
  ctx.moveTo(x - r, y); ctx.lineTo(x + r, y); ctx.moveTo(x, y - r); ctx.lineTo(x, y + r);
  ctx.stroke();
  ctx.strokeStyle = color;
  ctx.lineWidth = 2 * u;
  ctx.stroke();
  ctx.restore();
}

/** Strokes a mask's outline (js/layers.js, cell corners) over `bounds` with the view's map. */
export function strokeOutline(ctx, g, lines, w, h, bounds) {
  const [lo0, hi0, lo1, hi1] = bounds;
  const pw = (hi0 - lo0) / w;
  const ph = (hi1 - lo1) / h;
  ctx.beginPath();
  for (const [u0, v0, u1, v1] of lines) {
    const [x0, y0] = apply(g.m, lo0 + u0 * pw, hi1 - v0 * ph);
    const [x1, y1] = apply(g.m, lo0 + u1 * pw, hi1 - v1 * ph);
    ctx.moveTo(x0, y0);
    ctx.lineTo(x1, y1);
  }
  ctx.stroke();
}

/** Begins a path through the points `[x, y]` (CSS px): the caller strokes it. */
export function tracePath(ctx, points) {
  ctx.beginPath();
  points.forEach(([x, y], i) => {
    if (i === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
  });
}

/** A filled disc of radius r at (x, y), in the context's fill style. */
export function fillDisc(ctx, x, y, r) {
  ctx.beginPath();
  ctx.arc(x, y, r, 0, 2 * Math.PI);
  ctx.fill();
}

/** The points of a flat array (x0, y0, x1, y1, …) in S, through the view's map `m`, in CSS px. */
export function mapPoints(m, flat) {
  const points = [];
  for (let i = 0; i < flat.length; i += 2) points.push(apply(m, flat[i], flat[i + 1]));
  return points;
}

/**
 * Hollow squares of half-side r at the points of a flat array in S, stroked once per pass
 * `[colour, width]` (a dark halo first, so that they stand out on what lies below).
 */
export function strokeSquares(ctx, m, flat, r, passes) {
  for (const [colour, width] of passes) {
    ctx.strokeStyle = colour;
    ctx.lineWidth = width;
    for (let i = 0; i + 1 < flat.length; i += 2) {
      const [x, y] = apply(m, flat[i], flat[i + 1]);
      ctx.strokeRect(x - r, y - r, 2 * r, 2 * r);
    }
  }
}

/**
 * Points with their labels above them (a chart's named points): `points` [x, y, text] in
 * CSS px, discs of radius r in `colour`, each label `dy` above its point with the label
 * options `o` (those of label; recorded in `rec` as data).
 */
export function labelledPoints(ctx, rec, points, colour, r, dy, o) {
  for (const [x, y, text] of points) {
    ctx.fillStyle = colour;
    fillDisc(ctx, x, y, r);
    label(ctx, rec, text, x, y - dy, Object.assign({ color: colour, align: 'center', baseline: 'middle', role: 'data' }, o));
  }
}

/**
 * An axis frame's ticks and titles around `box`: `xTicks` [x, text] below it, `yTicks`
 * [y, text] on its left, the titles under the tick labels and rotated on the left, in the
 * text options `t`. Returns the y where the x title ends.
 */
export function drawTicks(ctx, rec, box, xTicks, yTicks, titles, t, u) {
  const { px } = t;
  const below = box.y + box.h + 6 * u;
  const xlabel = below + px + 4 * u;
  for (const [x, text] of xTicks) {
    ctx.fillRect(x, box.y + box.h, 1, 4 * u);
    label(ctx, rec, text, x, below, Object.assign({ align: 'center', baseline: 'top' }, t));
  }
  label(ctx, rec, titles[0], box.x + box.w / 2, xlabel, Object.assign({ align: 'center', baseline: 'top' }, t));
  for (const [y, text] of yTicks) {
    ctx.fillRect(box.x - 4 * u, y, 4 * u, 1);
    label(ctx, rec, text, box.x - 6 * u, y, Object.assign({ align: 'right', baseline: 'middle' }, t));
  }
  label(ctx, rec, titles[1], 1.05 * px, box.y + box.h / 2, Object.assign({ align: 'center', baseline: 'middle', rotate: -Math.PI / 2 }, t));
  return xlabel + px;
}
