// The run in progress: its Lab lives in a worker (js/runner.js), started here with the
// settings (Reset rebuilds it from the form), sent commands (play, pause, step, the run
// length) and heard (the views it sends are kept in state.run for js/render.js to draw; a
// failure stops the run with its message).
import { makeWorker } from './wasm.js';
import { state, freshRun, commonFields, strategyInfo, strategyExplanation, defaultsFor, EVAL_EVERY, envView } from './state.js';
import { fillParamInputs, markParamInputs } from './params.js';
import { $, showError } from './dom.js';
import { audioOnView, audioOnArticulation, audioOnReset } from './audio.js';
import { presetOf } from './presets.js';
import { drawCompare } from './compare.js';
import { embedInfo } from './export.js';
import { startPlayground, takePlaygroundView } from './playground.js';
import { paramsFromForm, labConfig, tryLab, readSeed, readSpeed, readUntil, writeUrl, showEnvTabs, showPresets } from './form.js';
import { showFig2, drawCurve, render } from './render.js';

/**
 * Rebuilds the run from the controls (Reset).
 * @returns {boolean} false when a value is refused (its message is shown)
 */
export function reset() {
  const { params, errors } = paramsFromForm();
  if (Object.keys(errors).length) {
    markParamInputs(commonFields(), errors);
    return false;
  }
  const seed = readSeed();
  const speed = readSpeed();
  const until = readUntil();
  if (seed === null || speed === null || until === undefined) return false;
  const settings = Object.assign({}, state.settings, { strategy: $('strategy').value, seed, speed, until, params });
  // The preset holds while the settings are still its own.
  settings.preset = presetOf(settings.preset, settings, defaultsFor(settings.env));
  const lab = tryLab(settings);
  if (!lab) return false;
  lab.free();
  state.settings = settings;
  showError('bar-error', '');
  writeUrl();
  startRun(labConfig(settings));
  return true;
}

/** Sends a command to the runner; `idle` is set again by the first view that has seen it. */
function command(message) {
  const run = state.run;
  if (!run.runner) return;
  run.seq++;
  run.idle = false;
  run.runner.postMessage(Object.assign({ seq: run.seq }, message));
}

function stopRunner() {
  if (state.run.runner) state.run.runner.terminate();
  state.run.runner = null;
}

/**
 * Starts a new run of the settings' environment and seed in a new worker (the previous one
 * is terminated).
 * @param {object} config  the flat configuration object of `new Lab`
 */
export function startRun(config) {
  stopRunner();
  const settings = state.settings;
  const run = freshRun(settings.env);
  state.run = run;
  audioOnReset();
  document.body.dataset.env = settings.env; // the stylesheet shows each environment's explanation
  // … and what its view has (the core's EnvView): the area function, sound, Fig. 2's toggle.
  const view = envView(settings.env);
  document.body.toggleAttribute('data-area-function', view.area_function);
  document.body.toggleAttribute('data-audible', view.audible);
  document.body.toggleAttribute('data-fig2', view.fig2);
  $('view-caption').textContent = envView(settings.env).caption || '';
  $('strategy').title = strategyExplanation(strategyInfo(settings.strategy));
  drawCurve(true);
  drawCompare(); // the committed comparison of this environment
  $('fig2-grid').replaceChildren(); // the previous run's panels
  $('shares-panel').hidden = true; // until a modular run on the playground sends its first goals
  showFig2(); // the toggle waits for the runner
  const worker = makeWorker('runner');
  run.runner = worker;
  worker.onmessage = (event) => { if (run.runner === worker) onRunnerMessage(event.data); };
  worker.onerror = (event) => {
    event.preventDefault();
    if (run.runner === worker) runFailed(`the worker failed: ${event.message || 'unknown error'}`);
  };
  worker.onmessageerror = () => { if (run.runner === worker) runFailed('the worker sent a message the page cannot read'); };
  run.seq++;
  worker.postMessage({ type: 'start', module: state.wasm.module, env: settings.env, config, seed: settings.seed, evalEvery: EVAL_EVERY, stopAt: settings.until || 0, seq: run.seq });
  showPresets();
  worker.postMessage({ type: 'view' });
  if (state.view.playing) command({ type: 'play' });
}

function runFailed(message) {
  if (state.status === 'starting') state.status = 'error';
  state.run.failed = true;
  setPlaying(false);
  showError('bar-error', `The run stopped: ${message}`);
}

function onRunnerMessage(m) {
  if (m.type === 'view') onView(m);
  else if (m.type === 'started') {
    const run = state.run;
    run.config = m.config;
    Object.assign(run.fig2, { available: m.fig2, every: m.fig2Every, max: m.fig2Max });
    startPlayground(run.playground, m.scene);
    showFig2();
  }
  else if (m.type === 'articulation') audioOnArticulation(m);
  else if (m.type === 'failed') runFailed(m.message);
}

/** Keeps what a view brings, asks for the next one, updates the stats; drawing waits for the next frame. */
function onView(v) {
  const run = state.run;
  run.runner.postMessage({ type: 'view' });
  const c = run.layers;
  for (const k of ['density', 'joints', 'area', 'interest', 'ellipses', 'reachable', 'bounds', 'sensoryBounds', 'axes', 'testGoals']) {
    if (v[k] !== undefined) c[k] = v[k];
  }
  if (v.fig2) {
    run.fig2.panels.push(...v.fig2);
    showFig2();
  }
  for (const [updates, error] of v.evals) {
    run.curve.updates.push(updates);
    run.curve.errors.push(error);
    run.nextEval = (Math.floor(updates / EVAL_EVERY) + 1) * EVAL_EVERY;
  }
  takePlaygroundView(run.playground, v);
  if (v.choices && !(run.playground && run.playground.scene)) {
    // ADAPTIVE-RIAC's choices of M and S per update (the rows from `from` on replace the page's).
    if (!run.choices) run.choices = { names: v.choices.names, counts: [] };
    run.choices.counts.length = Math.min(run.choices.counts.length, v.choices.from);
    run.choices.counts.push(...v.choices.counts);
  }
  run.snap = v.snap;
  run.stats = v.stats;
  audioOnView(v);
  run.dirty = true;
  run.idle = v.idle && v.seq === run.seq;
  const snap = v.snap;
  $('s-iteration').textContent = String(snap.iteration);
  $('s-updates').textContent = String(snap.updates);
  if (state.settings.embed) $('embed-info').textContent = embedInfo(snap);
  $('s-competence').textContent = fmt(snap.competence);
  $('s-coverage').textContent = `${(100 * snap.coverage).toFixed(1)} %`;
  // The goal strategies only: the motor strategies choose no goal (goal_reach is null).
  const reach = goalReachText(snap.goal_reach);
  $('s-goals-row').hidden = reach === null;
  $('s-goals').textContent = reach === null ? '–' : reach;
  $('s-error').textContent = fmt(snap.error);
  // The run length: the runner stops there; the page shows it paused.
  if (state.view.playing && state.settings.until && snap.updates >= state.settings.until && v.idle) setPlaying(false);
  const first = state.status === 'starting';
  if (!state.view.playing || first) render();
  if (first) state.status = 'ready'; // the lab has shown its first view
}

/** Play (true) or pause (false). */
export function setPlaying(on) {
  const until = state.settings.until;
  if (on && until && state.run.snap && state.run.snap.updates >= until) {
    // Play at the run's end goes on: the run length is dropped.
    setUntil(null);
  }
  const wasPlaying = state.view.playing;
  state.view.playing = on;
  // Pausing drops the runner's pending iterations and brings the throttled layers up to date.
  if (on !== wasPlaying) command({ type: on ? 'play' : 'pause' });
  $('play').textContent = on ? 'Pause' : 'Play';
  $('play').setAttribute('aria-pressed', on ? 'true' : 'false');
  state.view.perf = null; // a new measurement window starts with the next frame
}

/** Sets the run length of the run in progress (null: never stop) and writes it in the URL. */
export function setUntil(until) {
  state.settings.until = until;
  $('until').value = until ? String(until) : '';
  state.settings.preset = presetOf(state.settings.preset, state.settings, defaultsFor(state.settings.env));
  command({ type: 'stopAt', updates: until || 0 });
  writeUrl();
  showPresets();
}

/**
 * The goals' reachable share beside its uniform baseline, `79 % · uniform: 61 %` ('–' before
 * the first goal); null when the strategy chooses no goal.
 * @param {{share: number | null, uniform: number} | null} r
 */
function goalReachText(r) {
  if (!r) return null;
  const pct = (v) => (v === null || v === undefined ? '–' : `${Math.round(100 * v)} %`);
  return `${pct(r.share)} · uniform: ${pct(r.uniform)}`;
}

function fmt(v, digits = 3) {
  return v === null || v === undefined ? '–' : Number(v).toFixed(digits);
}

/** Step (button, →): exactly one frame's iterations, then the result is shown. */
export function stepOnce() {
  setPlaying(false);
  command({ type: 'step', n: state.settings.speed });
}

export function setEnv(env) {
  // A field left at the environment's default takes the new one's (nn on the playground, gmm elsewhere).
  const [from, to] = [defaultsFor(state.settings.env), defaultsFor(env)];
  for (const f of commonFields()) if (state.settings.params[f.key] === from[f.key]) state.settings.params[f.key] = to[f.key];
  fillParamInputs(commonFields(), state.settings.params);
  state.settings.env = env;
  state.settings.preset = null;
  showEnvTabs(env);
  reset();
}
