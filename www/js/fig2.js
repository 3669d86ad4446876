// The "Fig. 2" strip of the arm: one small canvas per window of 100 updates captured by
// the runner (js/runner.js), the reached-point density over the interest heatmap, as the
// paper's Fig. 2. The panels belong to the run (state.run.fig2); this module only keeps
// the strip's figures in step with them and draws a panel when it is new or its size changed.
import { drawFig2Panel } from './draw.js';

/** @typedef {import('./state.js').Fig2Panel} Fig2Panel */

/** @type {Fig2Panel[] | null} the run's panels the strip shows (its array: one per run) */
let fig2StripOf = null;

/**
 * The strip's figures, one per panel, each drawn when it is new or its size changed; another
 * run's figures (before a reset) are dropped first. Call it only while the strip is visible: a
 * hidden canvas has no size to draw at.
 * @param {HTMLElement} grid  the strip's container
 * @param {string} env
 * @param {Fig2Panel[]} panels
 */
export function syncFig2Strip(grid, env, panels) {
  if (fig2StripOf !== panels) {
    // Another run's panels (a reset): start the strip again.
    grid.replaceChildren();
    fig2StripOf = panels;
  }
  for (let i = grid.children.length; i < panels.length; i++) {
    const p = panels[i];
    const label = `updates ${p.from}–${p.to}`;
    const figure = document.createElement('figure');
    figure.className = 'fig2-panel';
    const canvas = document.createElement('canvas');
    canvas.setAttribute('role', 'img');
    canvas.setAttribute('aria-label', `${label}: hand positions reached (white) and interest distribution over goals (heat map)`);
    const caption = document.createElement('figcaption');
    caption.textContent = label;
    figure.append(canvas, caption);
    grid.append(figure);
  }
  for (let i = 0; i < panels.length; i++) {
    const canvas = /** @type {HTMLCanvasElement} */ (grid.children[i].firstElementChild);
    const size = `${Math.round(canvas.getBoundingClientRect().width)}@${globalThis.devicePixelRatio || 1}`;
    if (canvas.dataset.drawn === size) continue;
    drawFig2Panel(canvas, env, panels[i]);
    canvas.dataset.drawn = size;
  }
}
