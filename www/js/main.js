// The page: owns the clock (requestAnimationFrame) and draws. The running agent's Lab
// lives in a worker (js/runner.js): each animation frame asks it for `speed` more
// iterations and draws the latest view it sent, so that the page keeps its frame rate
// whatever an update costs. The page keeps its own wasm instance for what it computes
// itself: validating the parameters as they are typed, the defaults, mean ± std, seeds.
import { loadBabble, makeWorker } from './wasm.js';
import { readUrlState, writeUrlState, PARAM_FIELDS, STRATEGIES } from './state.js';
import { drawView, drawAreaFunction, drawCurves, STRATEGY_COLORS, STRATEGY_LABELS } from './draw.js';

const $ = (id) => document.getElementById(id);
const EVAL_EVERY = 10; // updates between two evaluations of the learning curve
const MAX_AREA_CM2 = 10; // the widest section the area-function view shows at full width

const app = {
  Lab: null,
  module: null,
  defaults: null,
  runner: null, // the worker that owns the running Lab (js/runner.js)
  seq: 0, // the last command sent to the runner
  runConfig: null, // the configuration in use, as the runner's Lab reports it
  snap: null, // the snapshot of the last view received
  state: null,
  playing: false,
  curve: { updates: [], errors: [] },
  compare: null, // { runs, summary } after a comparison
  worker: null,
  cache: {}, // the layers of the last views received (each view updates some)
  dirty: false, // a view arrived since the last drawing
  perf: null,
  totals: { frames: 0, views: 0 }, // animation frames while playing, and those that drew a new view
  nextEval: EVAL_EVERY,
  failed: false,
};

function showError(id, message) {
  const el = $(id);
  if (el) el.textContent = message || '';
}

function errorMessage(e) {
  return String(e && e.message ? e.message : e);
}

/** The field named in a core error ("invalid `k_sm`: …"), if any. */
function fieldOf(message) {
  const m = /`([a-z_0-9]+)`/.exec(message);
  return m ? m[1] : null;
}

function configFromForm() {
  const params = {};
  const errors = {};
  for (const f of PARAM_FIELDS) {
    const input = $(`p-${f}`);
    const raw = input.value.trim();
    if (raw === '' || !Number.isFinite(Number(raw))) errors[f] = 'enter a number';
    else params[f] = Number(raw);
  }
  return { params, errors };
}

function markFields(errors) {
  for (const f of PARAM_FIELDS) {
    const input = $(`p-${f}`);
    const msg = errors[f] || '';
    showError(`e-${f}`, msg);
    input.setAttribute('aria-invalid', msg ? 'true' : 'false');
    if (msg) input.setAttribute('aria-describedby', `e-${f}`); else input.removeAttribute('aria-describedby');
  }
}

/** Tries the configuration in the core (the core validates); returns a Lab (to free) or shows the messages. */
function tryLab(state) {
  const config = Object.assign({}, state.params, { strategy: state.strategy });
  try {
    const lab = new app.Lab(state.env, config, state.seed);
    markFields({});
    showError('e-config', '');
    return lab;
  } catch (e) {
    const message = errorMessage(e);
    const field = fieldOf(message);
    if (field && PARAM_FIELDS.includes(field)) markFields({ [field]: message });
    else showError('e-config', message);
    if (field === 'seed') showError('bar-error', message);
    return null;
  }
}

function readSeed() {
  const raw = $('seed').value.trim();
  if (!/^\d+$/.test(raw) || Number(raw) > Number.MAX_SAFE_INTEGER) {
    showError('bar-error', 'Seed: enter a whole number ≥ 0.');
    $('seed').setAttribute('aria-invalid', 'true');
    return null;
  }
  $('seed').setAttribute('aria-invalid', 'false');
  showError('bar-error', '');
  return Number(raw);
}

function readSpeed() {
  const v = Math.round(Number($('speed').value));
  if (!(v >= 1 && v <= 5000)) {
    showError('bar-error', 'Speed: between 1 and 5000 iterations per frame.');
    $('speed').setAttribute('aria-invalid', 'true');
    return null;
  }
  $('speed').setAttribute('aria-invalid', 'false');
  return v;
}

/** Rebuilds the run from the controls (Reset). Returns false when a value is refused. */
function reset() {
  const { params, errors } = configFromForm();
  if (Object.keys(errors).length) {
    markFields(errors);
    return false;
  }
  const seed = readSeed();
  const speed = readSpeed();
  if (seed === null || speed === null) return false;
  const state = Object.assign({}, app.state, { strategy: $('strategy').value, seed, speed, params });
  const lab = tryLab(state);
  if (!lab) return false;
  lab.free();
  app.state = state;
  showError('bar-error', '');
  writeUrlState(app.state, app.defaults);
  startRun(Object.assign({}, state.params, { strategy: state.strategy }));
  return true;
}

// ---- the running agent, in a worker ---------------------------------------------

/** Sends a command to the runner; `idle` is set again by the first view that has seen it. */
function command(message) {
  if (!app.runner) return;
  app.seq++;
  document.body.dataset.idle = '0';
  app.runner.postMessage(Object.assign({ seq: app.seq }, message));
}

function stopRunner() {
  if (app.runner) app.runner.terminate();
  app.runner = null;
}

/** Starts a new run in a new worker (the previous one is terminated). */
function startRun(config) {
  stopRunner();
  const state = app.state;
  app.curve = { updates: [], errors: [] };
  app.cache = {};
  app.snap = null;
  app.runConfig = null;
  app.dirty = false;
  app.nextEval = EVAL_EVERY;
  app.failed = false;
  document.body.dataset.env = state.env;
  document.body.dataset.iteration = '0';
  document.body.dataset.updates = '0';
  document.body.dataset.idle = '0';
  $('view-caption').textContent = state.env === 'arm'
    ? 'Hand positions reached (white density), interest distribution over goals (heat map, Fig. 2), current goal (green cross) and arm.'
    : 'Vowel chart: formants reached (white), reachable area (blue-grey outline, estimated from 100,000 random articulations), the mixture’s Gaussians projected on S at 1 σ (yellow, Fig. 5), Peterson & Barney vowels (blue).';
  drawCurve(true);
  const worker = makeWorker('runner');
  app.runner = worker;
  worker.onmessage = (event) => { if (app.runner === worker) onRunnerMessage(event.data); };
  worker.onerror = (event) => {
    event.preventDefault();
    if (app.runner === worker) runFailed(`the worker failed: ${event.message || 'unknown error'}`);
  };
  worker.onmessageerror = () => { if (app.runner === worker) runFailed('the worker sent a message the page cannot read'); };
  app.seq++;
  worker.postMessage({ type: 'start', module: app.module, env: state.env, config, seed: state.seed, evalEvery: EVAL_EVERY, seq: app.seq });
  worker.postMessage({ type: 'view' });
  if (app.playing) command({ type: 'play' });
}

function runFailed(message) {
  if (!document.body.dataset.ready) document.body.dataset.ready = 'error';
  app.failed = true;
  setPlaying(false);
  showError('bar-error', `The run stopped: ${message}`);
}

function onRunnerMessage(m) {
  if (m.type === 'view') onView(m);
  else if (m.type === 'started') app.runConfig = m.config;
  else if (m.type === 'failed') runFailed(m.message);
}

/** Keeps what a view brings, asks for the next one, updates the stats; drawing waits for the next frame. */
function onView(v) {
  app.runner.postMessage({ type: 'view' });
  const c = app.cache;
  for (const k of ['density', 'joints', 'area', 'interest', 'ellipses', 'reachable', 'bounds', 'sensoryBounds', 'axes']) {
    if (v[k] !== undefined) c[k] = v[k];
  }
  for (const [updates, error] of v.evals) {
    app.curve.updates.push(updates);
    app.curve.errors.push(error);
    app.nextEval = (Math.floor(updates / EVAL_EVERY) + 1) * EVAL_EVERY;
  }
  app.snap = v.snap;
  app.workerStats = v.stats;
  app.dirty = true;
  const snap = v.snap;
  $('s-iteration').textContent = String(snap.iteration);
  $('s-updates').textContent = String(snap.updates);
  $('s-competence').textContent = fmt(snap.competence);
  $('s-coverage').textContent = `${(100 * snap.coverage).toFixed(1)} %`;
  $('s-coverage').dataset.value = String(snap.coverage);
  $('s-error').textContent = fmt(snap.error);
  document.body.dataset.iteration = String(snap.iteration);
  document.body.dataset.updates = String(snap.updates);
  document.body.dataset.runnerStepMs = String(v.stats.stepMs); // cumulative, for the speed test
  document.body.dataset.runnerBusyMs = String(v.stats.busyMs);
  document.body.dataset.idle = v.idle && v.seq === app.seq ? '1' : '0';
  if (!app.playing || !document.body.dataset.ready) render();
  if (!document.body.dataset.ready) document.body.dataset.ready = '1'; // the lab has shown its first view
}

function setPlaying(on) {
  const wasPlaying = app.playing;
  app.playing = on;
  // Pausing drops the runner's pending iterations and brings the throttled layers up to date.
  if (on !== wasPlaying) command({ type: on ? 'play' : 'pause' });
  $('play').textContent = on ? 'Pause' : 'Play';
  $('play').setAttribute('aria-pressed', on ? 'true' : 'false');
  app.perf = null; // a new measurement window starts with the next frame
}

function fmt(v, digits = 3) {
  return v === null || v === undefined ? '–' : Number(v).toFixed(digits);
}

/** Step (button, →): exactly one frame's iterations, then the result is shown. */
function stepOnce() {
  setPlaying(false);
  command({ type: 'step', n: app.state.speed });
}

function drawCurve(force) {
  const strategy = app.snap ? app.snap.strategy : app.state.strategy;
  const key = `${app.curve.updates.length}/${strategy}/${app.nextEval}`;
  if (!force && key === app.cache.curveKey) return;
  app.cache.curveKey = key;
  drawCurves($('curve'), [{ label: STRATEGY_LABELS[strategy], color: STRATEGY_COLORS[strategy], x: app.curve.updates, y: app.curve.errors }], { xmax: app.nextEval });
}

/** Draws the last view received (nothing before the run's first view). */
function render() {
  app.dirty = false;
  const snap = app.snap;
  const c = app.cache;
  if (!snap || !c.bounds) return;
  const sagg = snap.strategy.startsWith('sagg');
  drawView($('view'), {
    env: snap.env,
    bounds: c.bounds,
    sensoryBounds: c.sensoryBounds,
    axes: c.axes,
    density: c.density,
    interest: snap.updates > 0 ? c.interest : null,
    reachable: snap.env === 'vocal' ? c.reachable : null,
    ellipses: snap.env === 'vocal' ? c.ellipses : null,
    joints: snap.env === 'arm' ? c.joints : null,
    // S((x, y)) of the last iteration: the goal (SAGG) or the forward prediction (ACTUATOR-RIAC);
    // nothing during the bootstrap (competence null) or for ACTUATOR-RANDOM, which predicts nothing.
    goal: snap.goal && snap.competence !== null && snap.strategy !== 'actuator-random' ? snap.goal : null,
    goalLabel: sagg ? 'current goal' : 'prediction of s',
    reached: snap.reached,
  });
  if (snap.env === 'vocal') drawAreaFunction($('side'), c.area, MAX_AREA_CM2);
  drawCurve(false);
}

/**
 * The clock. While playing, each frame asks the runner for `speed` more iterations; a
 * frame draws when a new view arrived since the previous one (redrawing an unchanged view
 * would only take CPU time from the runner). The runner never blocks this thread, so the
 * page keeps its frame rate whatever an update costs; new views arrive at most once per
 * chunk of iterations, about once per update when the runner is the bottleneck.
 * Measured per second while playing: it/s (the runner's iterations), fps (this thread's
 * animation frames), vps (frames that drew a new view), ms per frame drawing.
 */
function frame(now) {
  if (app.playing && app.runner && !app.failed) {
    app.runner.postMessage({ type: 'budget', n: app.state.speed });
    const fresh = app.dirty;
    const t0 = performance.now();
    if (fresh) render();
    const t1 = performance.now();
    const t = app.totals;
    t.frames++;
    if (fresh) t.views++;
    document.body.dataset.frames = String(t.frames);
    document.body.dataset.views = String(t.views);
    const it = app.snap ? app.snap.iteration : 0;
    const stats = app.workerStats || { stepMs: 0, busyMs: 0 };
    if (!app.perf) app.perf = { t0: now, iters0: it, frames: 0, views: 0, drawMs: 0, stepMs0: stats.stepMs };
    const p = app.perf;
    p.drawMs += t1 - t0;
    p.frames++;
    if (fresh) p.views++;
    const dt = now - p.t0;
    if (dt >= 1000) {
      const ips = ((it - p.iters0) * 1000) / dt;
      const fps = (p.frames * 1000) / dt;
      document.body.dataset.stepMs = String((stats.stepMs - p.stepMs0) / p.frames); // the runner's stepping time per frame
      document.body.dataset.drawMs = String(p.views ? p.drawMs / p.views : 0); // per frame that drew
      document.body.dataset.vps = String((p.views * 1000) / dt);
      $('s-ips').textContent = `${Math.round(ips).toLocaleString('en')} it/s · ${Math.round(fps)} fps`;
      document.body.dataset.ips = String(ips);
      document.body.dataset.fps = String(fps);
      app.perf = { t0: now, iters0: it, frames: 0, views: 0, drawMs: 0, stepMs0: stats.stepMs };
    }
  } else if (app.dirty) {
    render();
  }
  requestAnimationFrame(frame);
}

function setEnv(env) {
  app.state.env = env;
  for (const b of document.querySelectorAll('.tabs button')) b.setAttribute('aria-pressed', b.dataset.env === env ? 'true' : 'false');
  reset();
}

// ---- comparison in a worker ------------------------------------------------

/** The comparison's series from the core's summary (mean ± sd per evaluation point). */
function compareSummary(summary) {
  return summary.map((s) => ({
    strategy: s.strategy,
    label: STRATEGY_LABELS[s.strategy],
    color: STRATEGY_COLORS[s.strategy],
    x: s.updates,
    y: s.error_mean,
    sd: s.error_std,
  }));
}

function stopWorker() {
  if (app.worker) app.worker.terminate();
  app.worker = null;
  $('compare').disabled = false;
  $('cancel').disabled = true;
}

function startCompare() {
  showError('e-compare', '');
  const seeds = Math.round(Number($('c-seeds').value));
  const updates = Math.round(Number($('c-updates').value));
  const every = Math.round(Number($('c-every').value));
  if (!(seeds >= 1 && seeds <= 20)) return showError('e-compare', 'Seeds: between 1 and 20.');
  if (!(updates >= 1 && updates <= 2000)) return showError('e-compare', 'Updates: between 1 and 2000.');
  if (!(every >= 1 && every <= updates)) return showError('e-compare', 'Evaluate every: between 1 and the number of updates.');
  const { params, errors } = configFromForm();
  if (Object.keys(errors).length) return markFields(errors);
  stopWorker();
  const seed0 = app.state.seed;
  const job = {
    module: app.module,
    env: app.state.env,
    config: params,
    strategies: STRATEGIES,
    seeds: Array.from({ length: seeds }, (_, i) => seed0 + i),
    updates,
    every,
  };
  const worker = makeWorker('worker');
  app.worker = worker;
  $('compare').disabled = true;
  $('cancel').disabled = false;
  $('c-progress').value = 0;
  $('c-status').textContent = 'starting…';
  document.body.dataset.compare = 'running';
  const partial = [];
  worker.onmessage = (event) => {
    const m = event.data;
    if (m.type === 'progress') {
      $('c-progress').value = m.done / m.total;
      $('c-status').textContent = `${m.done} / ${m.total} updates (${STRATEGY_LABELS[m.strategy]}, seed ${m.seed}, ${m.updates} updates)`;
      partial.push(m);
    } else if (m.type === 'result') {
      stopWorker();
      const series = compareSummary(m.summary);
      app.compare = { job: { env: job.env, config: params, seeds: job.seeds, updates, every }, runs: m.runs, series };
      drawCurves($('compare-plot'), series, { xmax: updates });
      $('c-progress').value = 1;
      $('c-status').textContent = `done: ${job.strategies.length} strategies × ${seeds} seeds`;
      document.body.dataset.compare = 'done';
      document.body.dataset.compareCurves = String(series.length);
    } else if (m.type === 'error') {
      stopWorker();
      showError('e-compare', m.message);
      document.body.dataset.compare = 'error';
    }
  };
  worker.onerror = (e) => {
    stopWorker();
    showError('e-compare', `The worker failed: ${e.message}`);
    document.body.dataset.compare = 'error';
  };
  worker.postMessage(job);
}

function cancelCompare() {
  stopWorker();
  $('c-status').textContent = 'cancelled';
  document.body.dataset.compare = 'cancelled';
}

// ---- export ------------------------------------------------------------------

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

function baseName() {
  const s = app.state;
  return `babble-${s.env}-${s.strategy}-seed${s.seed}`;
}

function results() {
  return {
    paper: 'Moulin-Frier & Oudeyer, ICDL-Epirob 2013',
    env: app.state.env,
    strategy: app.state.strategy,
    seed: app.state.seed,
    config: app.runConfig,
    snapshot: app.snap,
    learning_curve: app.curve.updates.map((u, i) => ({ updates: u, control_error: app.curve.errors[i] })),
    comparison: app.compare ? { job: app.compare.job, runs: app.compare.runs } : null,
    url: location.href,
  };
}

function exportCsv() {
  const rows = ['kind,env,strategy,seed,updates,control_error'];
  for (let i = 0; i < app.curve.updates.length; i++) {
    rows.push(`run,${app.state.env},${app.state.strategy},${app.state.seed},${app.curve.updates[i]},${app.curve.errors[i]}`);
  }
  if (app.compare) {
    for (const r of app.compare.runs) {
      for (let i = 0; i < r.updates.length; i++) rows.push(`compare,${app.compare.job.env},${r.strategy},${r.seed},${r.updates[i]},${r.errors[i]}`);
    }
  }
  download(`${baseName()}.csv`, new Blob([rows.join('\n') + '\n'], { type: 'text/csv' }));
}

// ---- start -------------------------------------------------------------------

function wire() {
  $('play').addEventListener('click', () => setPlaying(!app.playing));
  $('step').addEventListener('click', stepOnce);
  $('reset').addEventListener('click', () => { reset(); });
  $('strategy').addEventListener('change', () => reset());
  $('seed').addEventListener('change', () => reset());
  $('speed').addEventListener('change', () => {
    const v = readSpeed();
    if (v !== null) { app.state.speed = v; writeUrlState(app.state, app.defaults); }
  });
  for (const b of document.querySelectorAll('.tabs button')) b.addEventListener('click', () => setEnv(b.dataset.env));
  $('params').addEventListener('submit', (e) => { e.preventDefault(); reset(); });
  for (const f of PARAM_FIELDS) {
    $(`p-${f}`).addEventListener('input', () => {
      // Validate as the user types: the core says what is wrong with which field.
      const { params, errors } = configFromForm();
      if (Object.keys(errors).length) return markFields(errors);
      const lab = tryLab(Object.assign({}, app.state, { params }));
      if (lab) lab.free();
    });
  }
  $('params-default').addEventListener('click', () => {
    for (const f of PARAM_FIELDS) $(`p-${f}`).value = app.defaults[f];
    reset();
  });
  $('compare').addEventListener('click', startCompare);
  $('cancel').addEventListener('click', cancelCompare);
  $('export-png').addEventListener('click', () => $('view').toBlob((b) => download(`${baseName()}.png`, b), 'image/png'));
  $('export-csv').addEventListener('click', exportCsv);
  $('export-json').addEventListener('click', () => download(`${baseName()}.json`, new Blob([JSON.stringify(results(), null, 2)], { type: 'application/json' })));
  $('copy-link').addEventListener('click', async () => {
    const url = writeUrlState(app.state, app.defaults);
    try {
      await navigator.clipboard.writeText(new URL(url, location.href).href);
      $('export-status').textContent = 'link copied';
    } catch (_) {
      $('export-status').textContent = `link: ${location.href}`;
    }
  });
  document.addEventListener('keydown', (e) => {
    const t = e.target;
    if (t && (t.tagName === 'INPUT' || t.tagName === 'SELECT' || t.tagName === 'TEXTAREA')) return;
    if (e.code === 'Space' && !(t && t.tagName === 'BUTTON')) {
      e.preventDefault();
      setPlaying(!app.playing);
    } else if (e.code === 'ArrowRight') {
      e.preventDefault();
      stepOnce();
    }
  });
  let resizeTimer = 0;
  addEventListener('resize', () => {
    clearTimeout(resizeTimer);
    resizeTimer = setTimeout(() => {
      render();
      drawCurve(true);
      if (app.compare) drawCurves($('compare-plot'), app.compare.series, { xmax: app.compare.job.updates });
    }, 50);
  });
}

async function main() {
  const { Lab, module } = await loadBabble();
  app.Lab = Lab;
  app.module = module;
  app.defaults = Object.fromEntries(Lab.fields().map((f) => [f.key, f.default]));
  const url = readUrlState(location.search);
  if (url.embed) document.body.classList.add('embed');
  const params = {};
  for (const f of PARAM_FIELDS) params[f] = url.params[f] !== undefined ? url.params[f] : app.defaults[f];
  app.state = {
    env: url.env || 'arm',
    strategy: url.strategy || 'sagg-riac',
    seed: url.seed !== null ? url.seed : Lab.randomSeed(),
    speed: url.speed || 400,
    params,
    embed: url.embed,
  };
  $('strategy').value = app.state.strategy;
  $('seed').value = String(app.state.seed);
  $('speed').value = String(app.state.speed);
  for (const f of PARAM_FIELDS) $(`p-${f}`).value = String(params[f]);
  $('eval-every').textContent = String(EVAL_EVERY);
  for (const b of document.querySelectorAll('.tabs button')) b.setAttribute('aria-pressed', b.dataset.env === app.state.env ? 'true' : 'false');
  wire();
  if (!reset()) {
    // A link with a refused parameter: show the messages, start from the paper's values.
    $('advanced').open = true;
  }
  if (!app.runner) {
    // Keep the refused values and their messages in the form; run the paper's values meanwhile.
    for (const f of PARAM_FIELDS) app.state.params[f] = app.defaults[f];
    startRun({ strategy: app.state.strategy });
  }
  drawCurves($('compare-plot'), [], { xmax: 100 });
  requestAnimationFrame(frame);
  setPlaying(url.play || url.embed);
  // document.body.dataset.ready is set when the runner's first view has been drawn.
}

main().catch((e) => {
  document.body.dataset.ready = 'error';
  showError('bar-error', `The lab could not start: ${errorMessage(e)}`);
  console.error(e);
});
