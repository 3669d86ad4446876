// What the page draws of the running agent, and when: the clock (requestAnimationFrame) and
// its meter (it/s, fps), the main view and the vocal tract's area function, the learning
// curve, the shares panel, the Fig. 2 strip, the projector mode, and every plot drawn again
// on a new size or mode. It draws what js/run.js keeps in state.run; it computes nothing.
import { state, strategyInfo, envView } from './state.js';
import { $ } from './dom.js';
import { setProjector } from './canvas.js';
import { drawView, drawAreaFunction, viewData } from './draw.js';
import { drawCurves } from './curves.js';
import { syncFig2Strip } from './fig2.js';
import { drawCompare } from './compare.js';
import { redrawCuriosity } from './curiosity.js';
import { playgroundOverlay, playgroundSeries, drawShares, PLANE_AXES } from './playground.js';
import { redrawBabbling } from './babbling.js';
import { writeUrl } from './form.js';

const MAX_AREA_CM2 = 10; // the widest section the area-function view shows at full width


/**
 * The Fig. 2 toggle and strip: the toggle is enabled when the run captures panels (the arm,
 * goal babbling), the strip shown when the toggle is pressed; the panels are drawn while the
 * strip is shown (the new ones and those whose size changed).
 */
export function showFig2() {
  const run = state.run;
  const f = run.fig2;
  const toggle = $('fig2-toggle');
  toggle.disabled = !f.available;
  toggle.title = f.available
    ? `The reached points and the interest over goals every ${f.every} updates (the paper's Fig. 2)`
    : envView(run.env).fig2 ? 'Fig. 2 shows goals: for a goal-babbling strategy (SAGG) only' : `Fig. 2: on the ${fig2Envs()} only`;
  const open = f.available && state.view.fig2Open;
  toggle.setAttribute('aria-pressed', open ? 'true' : 'false');
  $('fig2').hidden = !open;
  if (!open) return;
  $('fig2-every').textContent = String(f.every);
  const n = f.panels.length;
  $('fig2-note').textContent = n === 0
    ? `The first panel comes at update ${f.every}.`
    : n >= f.max ? `The run keeps its first ${f.max} panels (updates 0–${f.max * f.every}).` : '';
  syncFig2Strip($('fig2-grid'), run.env, f.panels);
}

/** The environments Fig. 2 applies to, as a sentence names them (`arm`: the paper's Experiment 1). */
function fig2Envs() {
  return state.wasm.envs.filter((e) => e.view.fig2).map((e) => e.name).join(' and ');
}

export function toggleFig2() {
  state.view.fig2Open = !state.view.fig2Open;
  showFig2();
}

/** Draws the learning curve when it changed (or always, `force`). */
export function drawCurve(force) {
  const run = state.run;
  const info = strategyInfo(run.snap ? run.snap.strategy : state.settings.strategy);
  const key = `${run.curve.updates.length}/${info.name}/${run.nextEval}/${run.env}`;
  if (!force && key === state.view.curveKey) return;
  state.view.curveKey = key;
  const series = envView(run.env).module_curves
    ? playgroundSeries(run.curve, run.playground.curves, info)
    : [{ label: info.label, color: info.colour, x: run.curve.updates, y: run.curve.errors }];
  drawCurves($('curve'), series, { xmax: run.nextEval });
}

/** Draws the last view received (nothing before the run's first view). */
export function render() {
  const run = state.run;
  run.dirty = false;
  const snap = run.snap;
  const c = run.layers;
  if (!snap || !c.bounds) return;
  const info = strategyInfo(snap.strategy);
  const view = envView(snap.env);
  const pg = view.objects ? run.playground : null;
  const d = viewData(snap, c, info, pg ? playgroundOverlay(snap, pg, info) : null);
  if (pg) d.axes = PLANE_AXES;
  drawView($('view'), d);
  if (view.area_function) drawAreaFunction($('side'), c.area, MAX_AREA_CM2);
  // The goals per module of the playground, or ADAPTIVE-RIAC's choices of M and S.
  const choices = pg ? pg.choices : run.choices;
  $('shares-panel').hidden = !choices;
  if (choices) drawShares($('shares'), choices, run.nextEval);
  drawCurve(false);
}

/**
 * The clock. While playing, each frame asks the runner for `speed` more iterations; a
 * frame draws when a new view arrived since the previous one (redrawing an unchanged view
 * would only take CPU time from the runner). The runner never blocks this thread, so the
 * page keeps its frame rate whatever an update costs; new views arrive at most once per
 * chunk of iterations, about once per update when the runner is the bottleneck.
 * Measured per second while playing (state.view.measured): it/s (the runner's iterations),
 * fps (this thread's animation frames), vps (frames that drew a new view), ms per frame drawing.
 * @param {DOMHighResTimeStamp} now
 */
export function frame(now) {
  const { run, view } = state;
  if (view.playing && run.runner && !run.failed) {
    run.runner.postMessage({ type: 'budget', n: state.settings.speed });
    const fresh = run.dirty;
    const t0 = performance.now();
    if (fresh) render();
    const t1 = performance.now();
    const t = view.totals;
    t.frames++;
    if (fresh) t.views++;
    const it = run.snap ? run.snap.iteration : 0;
    const stats = run.stats;
    if (!view.perf) view.perf = { t0: now, iters0: it, frames: 0, views: 0, drawMs: 0, stepMs0: stats.stepMs };
    const p = view.perf;
    p.drawMs += t1 - t0;
    p.frames++;
    if (fresh) p.views++;
    const dt = now - p.t0;
    if (dt >= 1000) {
      const m = view.measured;
      m.ips = ((it - p.iters0) * 1000) / dt;
      m.fps = (p.frames * 1000) / dt;
      m.vps = (p.views * 1000) / dt;
      m.stepMs = (stats.stepMs - p.stepMs0) / p.frames; // the runner's stepping time per frame
      m.drawMs = p.views ? p.drawMs / p.views : 0; // per frame that drew
      $('s-ips').textContent = `${Math.round(m.ips).toLocaleString('en')} it/s · ${Math.round(m.fps)} fps`;
      view.perf = { t0: now, iters0: it, frames: 0, views: 0, drawMs: 0, stepMs0: stats.stepMs };
    }
  } else if (run.dirty) {
    render();
  }
  requestAnimationFrame(frame);
}

/** Projector mode: the page a rem larger and the plots' text, marks and legends scaled (js/canvas.js). */
export function showProjector() {
  const on = Boolean(state.settings && state.settings.projector);
  // The page a rem larger, but for an embedded frame, whose bar stays small (its plot scales).
  document.documentElement.classList.toggle('projector', on && !state.settings.embed);
  setProjector(on);
  $('projector').setAttribute('aria-pressed', on ? 'true' : 'false');
}

export function toggleProjector() {
  state.settings.projector = !state.settings.projector;
  showProjector();
  writeUrl();
  redrawAll();
}

/** Every plot drawn again (a new size or a new mode). */
export function redrawAll() {
  redrawCuriosity();
  redrawBabbling();
  render();
  drawCurve(true);
  showFig2(); // the panels whose size changed
  drawCompare();
}
