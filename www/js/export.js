// Export: the results (CSV, JSON), the plots (PNG, and SVG for the vector plots), a link to
// the run and an embed snippet for course material. Every file is named after the run: the
// environment, the strategy, the seed and the updates shown.
import { $ } from './dom.js';
import { state, strategyInfo, envView, envLabel } from './state.js';
import { curvesSvg } from './curves.js';
import { sharesSvg } from './playground.js';
import { SvgContext } from './svg.js';

/** The environments as a slide names them. */

/** The embed snippet's frame, CSS px (16:9, the size of a slide's half). */
export const EMBED_SIZE = { width: 800, height: 450 };

function download(name, blob) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
  $('export-status').textContent = `saved ${name}`;
}

/** `babble-vocal-sagg-riac-seed7-120updates`: the run's environment, strategy, seed and updates shown. */
export function baseName() {
  const s = state.settings;
  const updates = state.run.snap ? state.run.snap.updates : 0;
  return `babble-${s.env}-${s.strategy}-seed${s.seed}-${updates}updates`;
}

/** The JSON export: the run (configuration, snapshot, learning curve) and the last comparison. */
function results() {
  const { settings, run, compare } = state;
  return {
    paper: 'Moulin-Frier & Oudeyer, ICDL-Epirob 2013',
    env: settings.env,
    strategy: settings.strategy,
    seed: settings.seed,
    config: run.config,
    snapshot: run.snap,
    learning_curve: run.curve.updates.map((u, i) => ({ updates: u, control_error: run.curve.errors[i] })),
    // The playground: each controllable module's errors at the curve's evaluations, the goals per module and update.
    playground: run.playground.scene ? { module_curves: run.playground.curves, module_choices: run.playground.choices } : undefined,
    comparison: compare.result ? { job: compare.result.job, runs: compare.result.runs } : null,
    url: location.href,
  };
}

function exportCsv() {
  const { settings, run, compare } = state;
  const rows = ['kind,env,strategy,seed,updates,control_error'];
  for (let i = 0; i < run.curve.updates.length; i++) {
    rows.push(`run,${settings.env},${settings.strategy},${settings.seed},${run.curve.updates[i]},${run.curve.errors[i]}`);
  }
  if (compare.result) {
    for (const r of compare.result.runs) {
      for (let i = 0; i < r.updates.length; i++) rows.push(`compare,${compare.result.job.env},${r.strategy},${r.seed},${r.updates[i]},${r.errors[i]}`);
    }
  }
  download(`${baseName()}.csv`, new Blob([rows.join('\n') + '\n'], { type: 'text/csv' }));
}

/** Text for an HTML attribute value. */
function attr(s) {
  return String(s).replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;').replace(/>/g, '&gt;');
}

/**
 * The `<iframe>` snippet of the current run: `?embed=1&…` (the run's link), a 16:9 frame, a
 * title for screen readers and lazy loading.
 * @param {string} href  the run's absolute URL
 */
export function embedSnippet(href) {
  const u = new URL(href);
  u.searchParams.delete('embed');
  u.searchParams.delete('play');
  const q = new URLSearchParams([['embed', '1'], ...u.searchParams]);
  u.search = q.toString();
  const s = state.settings;
  const title = `babble: ${strategyInfo(s.strategy).label} exploring the ${envLabel(s.env)} (Moulin-Frier & Oudeyer 2013), seed ${s.seed}`;
  return `<iframe src="${attr(u.href)}" width="${EMBED_SIZE.width}" height="${EMBED_SIZE.height}" title="${attr(title)}" loading="lazy"></iframe>`;
}

/** The embed view's line: the strategy and the updates (what a slide needs). */
export function embedInfo(snap) {
  if (!snap) return '';
  return `${strategyInfo(snap.strategy).label} · ${envLabel(snap.env)} · ${snap.updates} ${snap.updates === 1 ? 'update' : 'updates'}`;
}

/**
 * The plots, each exportable as PNG; the vector ones (`svg`) as SVG too.
 * @type {{key: string, label: string, canvas?: string, svg: boolean}[]}
 */
export const PLOTS = [
  { key: 'view', label: 'the view', canvas: 'view', svg: false },
  { key: 'side', label: 'the area function (vocal tract)', canvas: 'side', svg: false },
  { key: 'curve', label: 'the learning curve', canvas: 'curve', svg: true },
  { key: 'shares', label: 'the goals per module (playground)', canvas: 'shares', svg: true },
  { key: 'compare', label: 'the comparison', canvas: 'compare-plot', svg: true },
  { key: 'precomputed', label: 'the precomputed comparison', canvas: 'compare-pre', svg: true },
  { key: 'fig2', label: 'the Fig. 2 strip (arm)', svg: true },
];

/** A plot's file name (without extension), after the run it shows; null when it shows none yet. */
function plotName(key) {
  const c = state.compare;
  if (key === 'compare') {
    const j = c.job;
    return j ? `babble-${j.env}-compare-seeds${j.seeds[0]}-${j.seeds[j.seeds.length - 1]}-${j.updates}updates` : null;
  }
  if (key === 'precomputed') {
    const d = c.precomputed;
    return d ? `babble-${d.env}-compare-precomputed-seeds${d.seeds[0]}-${d.seeds[d.seeds.length - 1]}-${d.updates}updates` : null;
  }
  if (key === 'side' && !envView(state.settings.env).area_function) return null;
  if (key === 'shares' && !state.run.playground.choices) return null;
  return `${baseName()}-${key}`;
}

/** The Fig. 2 strip's panels as drawn (canvas and caption), [] while the strip is hidden. */
function fig2Panels() {
  const grid = $('fig2-grid');
  if ($('fig2').hidden) return [];
  return [...grid.querySelectorAll('.fig2-panel')].map((f) => ({ canvas: f.querySelector('canvas'), caption: f.querySelector('figcaption').textContent }))
    .filter((p) => p.canvas.width > 0 && p.canvas.dataset.drawn);
}

const FIG2_COLUMNS = 6;
const FIG2_CAPTION = 22; // CSS px under each panel

/** The Fig. 2 strip as one picture: `svg` an SvgContext (the panels as images), else a canvas. */
function fig2Strip(svg) {
  const panels = fig2Panels();
  if (!panels.length) return null;
  const size = Math.round(panels[0].canvas.getBoundingClientRect().width);
  const cols = Math.min(FIG2_COLUMNS, panels.length);
  const rows = Math.ceil(panels.length / cols);
  const gap = 8;
  const w = cols * size + (cols - 1) * gap;
  const h = rows * (size + FIG2_CAPTION) + (rows - 1) * gap;
  const dpr = panels[0].canvas.width / size;
  let ctx;
  let canvas = null;
  if (svg) {
    ctx = new SvgContext(w, h);
  } else {
    canvas = document.createElement('canvas');
    canvas.width = Math.round(w * dpr);
    canvas.height = Math.round(h * dpr);
    ctx = canvas.getContext('2d');
    ctx.scale(dpr, dpr);
  }
  ctx.fillStyle = '#fff';
  ctx.fillRect(0, 0, w, h);
  panels.forEach((p, i) => {
    const x = (i % cols) * (size + gap);
    const y = Math.floor(i / cols) * (size + FIG2_CAPTION + gap);
    if (svg) ctx.parts.push(`<image x="${x}" y="${y}" width="${size}" height="${size}" href="${p.canvas.toDataURL('image/png')}"/>`);
    else ctx.drawImage(p.canvas, x, y, size, size);
    ctx.fillStyle = '#222';
    ctx.font = '13px system-ui, sans-serif';
    ctx.textAlign = 'center';
    ctx.textBaseline = 'top';
    ctx.fillText(p.caption, x + size / 2, y + size + 4);
  });
  return svg ? ctx : canvas;
}

/** Exports the plot chosen as PNG (`svg` false) or SVG. */
function exportPlot(key, svg) {
  const plot = PLOTS.find((p) => p.key === key) || PLOTS[0];
  const name = plotName(plot.key);
  if (!name) {
    $('export-status').textContent = `${plot.label}: nothing drawn yet`;
    return;
  }
  const title = `${plot.label}: ${name}`;
  if (plot.key === 'fig2') {
    const strip = fig2Strip(svg);
    if (!strip) {
      $('export-status').textContent = 'the Fig. 2 strip: open it (Fig. 2, on the arm with a SAGG strategy) and wait for its first panel';
      return;
    }
    if (svg) download(`${name}.svg`, new Blob([strip.toString(title)], { type: 'image/svg+xml' }));
    else strip.toBlob((b) => download(`${name}.png`, b), 'image/png');
    return;
  }
  const canvas = $(plot.canvas);
  if (svg) {
    const text = plot.svg ? (plot.key === 'shares' ? sharesSvg : curvesSvg)(canvas, title) : null;
    if (!text) {
      $('export-status').textContent = `${plot.label}: no SVG (a raster plot: use PNG)`;
      return;
    }
    download(`${name}.svg`, new Blob([text], { type: 'image/svg+xml' }));
  } else {
    canvas.toBlob((b) => download(`${name}.png`, b), 'image/png');
  }
}

/** The SVG button is for the vector plots only. */
function showPlotChoice() {
  const plot = PLOTS.find((p) => p.key === $('export-plot').value) || PLOTS[0];
  $('export-svg').disabled = !plot.svg;
  $('export-svg').title = plot.svg ? `${plot.label} as SVG (vector)` : `${plot.label} is a raster plot: PNG only`;
}

async function copy(text, what) {
  const shown = $('embed-code');
  shown.textContent = text;
  shown.hidden = false; // what was copied, to read or to select by hand
  try {
    await navigator.clipboard.writeText(text);
    $('export-status').textContent = `${what} copied`;
  } catch (_) {
    getSelection().selectAllChildren(shown);
    $('export-status').textContent = `${what}: select and copy it below`;
  }
}

/**
 * Wires the export panel.
 * @param {() => string} writeUrl  writes the settings into the URL and returns it
 */
export function installExport(writeUrl) {
  $('export-plot').replaceChildren(...PLOTS.map((p) => new Option(p.label, p.key)));
  $('export-plot').addEventListener('change', showPlotChoice);
  showPlotChoice();
  $('export-png').addEventListener('click', () => exportPlot($('export-plot').value, false));
  $('export-svg').addEventListener('click', () => exportPlot($('export-plot').value, true));
  $('export-csv').addEventListener('click', exportCsv);
  $('export-json').addEventListener('click', () => download(`${baseName()}.json`, new Blob([JSON.stringify(results(), null, 2)], { type: 'application/json' })));
  $('copy-link').addEventListener('click', () => copy(new URL(writeUrl(), location.href).href, 'link'));
  $('copy-embed').addEventListener('click', () => copy(embedSnippet(new URL(writeUrl(), location.href).href), 'embed code'));
}
