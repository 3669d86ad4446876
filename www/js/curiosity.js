// "Does curiosity help?": a curious and a random agent side by side on the same seed — the
// same environment, parameters and seed, only the strategy differs (SAGG-RIAC and
// SAGG-RANDOM, or ACTUATOR-RIAC and ACTUATOR-RANDOM) — each in a runner of its own
// (js/runner.js), with both views, both learning curves and the share of each one's goals
// that fall where something can be reached. When the pair reaches the run length, its seed
// counts; the next seeds then run in the background (js/worker.js, two at a time), and the
// paired difference of the final errors over the seeds done so far is shown with its 95 %
// interval (js/stats.js), as the study judges a claim (docs/curiosity.md).
import { $, fillTable } from './dom.js';
import { state, strategyInfo, EVAL_EVERY } from './state.js';
import { makeWorker } from './wasm.js';
import { drawView, viewData } from './draw.js';
import { drawCurves } from './curves.js';
import { meanInterval, plural, verdict, fmtInterval } from './stats.js';

/** The pairs: [curious, random]. */
export const CURIOSITY_PAIRS = {
  goals: ['sagg-riac', 'sagg-random'],
  motor: ['actuator-riac', 'actuator-random'],
};
/** Seeds the view runs at most (the live one and the background ones): the protocol's 20. */
export const CURIOSITY_SEEDS = 20;

const cur = {
  open: false,
  playing: false,
  /** @type {null | {env: string, config: Record<string, any>, seed: number, until: number, speed: number, pair: string}} */
  job: null,
  /** @type {{strategy: string, canvas: string, runner: Worker | null, layers: Record<string, any>, snap: any, curve: {updates: number[], errors: number[]}, idle: boolean, dirty: boolean, failed: string | null}[]} */
  agents: [],
  /** @type {Map<number, Record<string, number>>} seed → final error by strategy */
  finals: new Map(),
  /** @type {Worker[]} the background pool */
  pool: [],
  queue: [], // background runs {seed, strategy}
  background: 'idle', // 'idle' | 'running' | 'done' | 'cancelled'
  loop: false,
};

function newAgent(strategy, canvas) {
  return { strategy, canvas, runner: null, layers: {}, snap: null, curve: { updates: [], errors: [] }, idle: false, dirty: false, failed: null };
}

function stopAll() {
  for (const a of cur.agents) if (a.runner) a.runner.terminate();
  cur.agents = [];
  for (const w of cur.pool) w.terminate();
  cur.pool = [];
  cur.queue = [];
  if (cur.background === 'running') cur.background = 'cancelled';
}

/**
 * Opens the view on a new pair: `job` holds the environment, the configuration (flat, without
 * the strategy), the first seed, the run length, the speed and the pair.
 */
export function startCuriosity(job) {
  stopAll();
  cur.job = job;
  cur.finals = new Map();
  cur.background = 'idle';
  cur.open = true;
  $('curiosity').hidden = false;
  const [curious, random] = CURIOSITY_PAIRS[job.pair];
  cur.agents = [newAgent(curious, 'cur-view-a'), newAgent(random, 'cur-view-b')];
  $('cur-pair').value = job.pair;
  startLive(job.seed);
  setCuriosityPlaying(true);
  if (!cur.loop) {
    cur.loop = true;
    requestAnimationFrame(tick);
  }
  showCuriosity();
}

/** The live pair on `seed`. */
function startLive(seed) {
  const job = cur.job;
  cur.seed = seed;
  for (const a of cur.agents) {
    if (a.runner) a.runner.terminate();
    Object.assign(a, newAgent(a.strategy, a.canvas));
    const w = makeWorker('runner');
    a.runner = w;
    w.onmessage = (event) => { if (a.runner === w) onAgentMessage(a, event.data); };
    w.onerror = (event) => {
      event.preventDefault();
      if (a.runner === w) a.failed = event.message || 'the worker failed';
      showCuriosity();
    };
    // updates = the run length: the core plans α over it (planned_updates = updates), as in the background runs and `babble compare`
    w.postMessage({ type: 'start', module: state.wasm.module, env: job.env, config: Object.assign({}, job.config, { strategy: a.strategy }), seed, evalEvery: EVAL_EVERY, updates: job.until, stopAt: job.until, seq: 1 });
    w.postMessage({ type: 'view' });
    if (cur.playing) w.postMessage({ type: 'play', seq: 2 });
  }
}

function onAgentMessage(a, m) {
  if (m.type === 'failed') {
    a.failed = m.message;
    showCuriosity();
    return;
  }
  if (m.type !== 'view') return;
  a.runner.postMessage({ type: 'view' });
  for (const k of ['density', 'joints', 'interest', 'ellipses', 'reachable', 'bounds', 'sensoryBounds', 'axes', 'testGoals']) {
    if (m[k] !== undefined) a.layers[k] = m[k];
  }
  for (const [updates, error] of m.evals) {
    a.curve.updates.push(updates);
    a.curve.errors.push(error);
  }
  a.snap = m.snap;
  a.idle = m.idle;
  a.dirty = true;
  if (cur.agents.every((x) => x.snap && x.snap.updates >= cur.job.until && x.idle)) liveDone();
}

/** The error at the run length (the last evaluation up to it). */
function finalError(curve, until) {
  let e = null;
  for (let i = 0; i < curve.updates.length; i++) if (curve.updates[i] <= until) e = curve.errors[i];
  return e;
}

/** The live pair reached the run length: its seed counts, and the next seeds run in the background. */
function liveDone() {
  if (cur.finals.has(cur.seed)) return;
  const f = {};
  for (const a of cur.agents) f[a.strategy] = finalError(a.curve, cur.job.until);
  cur.finals.set(cur.seed, f);
  cur.playing = false;
  if (cur.background === 'idle') startBackground();
  showCuriosity();
}

/** The pool: the next seeds of the pair, two runs at a time. */
function startBackground() {
  const job = cur.job;
  cur.background = 'running';
  cur.queue = [];
  for (let k = 1; k < CURIOSITY_SEEDS; k++) for (const a of cur.agents) cur.queue.push({ seed: job.seed + k, strategy: a.strategy });
  const n = Math.max(1, Math.min(2, globalThis.navigator?.hardwareConcurrency || 2));
  for (let i = 0; i < n; i++) {
    const w = makeWorker('worker');
    w.onmessage = (event) => onPool(w, event.data);
    w.onerror = (event) => {
      event.preventDefault();
      cur.background = 'error';
      showCuriosity();
    };
    w.postMessage({ type: 'init', module: state.wasm.module });
    cur.pool.push(w);
  }
}

function nextPoolRun(w) {
  const r = cur.queue.shift();
  if (!r) {
    w.busy = null;
    if (cur.pool.every((x) => !x.busy)) {
      for (const x of cur.pool) x.terminate();
      cur.pool = [];
      cur.background = 'done';
      showCuriosity();
    }
    return;
  }
  w.busy = r;
  const job = cur.job;
  w.postMessage({ type: 'run', id: 0, env: job.env, config: job.config, strategy: r.strategy, seed: r.seed, updates: job.until, every: EVAL_EVERY });
}

function onPool(w, m) {
  if (!cur.pool.includes(w)) return;
  if (m.type === 'ready') nextPoolRun(w);
  else if (m.type === 'done') {
    const r = w.busy;
    const f = cur.finals.get(r.seed) || {};
    f[r.strategy] = m.curve.mean_error[m.curve.mean_error.length - 1];
    cur.finals.set(r.seed, f);
    nextPoolRun(w);
    showCuriosity();
  } else if (m.type === 'error') {
    cur.background = 'error';
    $('cur-status').textContent = `background seeds: ${m.message}`;
  }
}

/** Play or pause the live pair. */
export function setCuriosityPlaying(on) {
  if (on && cur.agents.some((a) => a.snap && a.snap.updates >= cur.job.until)) return;
  cur.playing = on;
  for (const a of cur.agents) if (a.runner) a.runner.postMessage({ type: on ? 'play' : 'pause', seq: 3 });
  $('cur-play').textContent = on ? 'Pause' : 'Play';
}

/** Watch the next seed live (its result counts once, whoever computes it). */
function nextSeed() {
  startLive(cur.seed + 1);
  setCuriosityPlaying(true);
  showCuriosity();
}

function tick() {
  if (!cur.open) {
    cur.loop = false;
    return;
  }
  if (cur.playing) for (const a of cur.agents) if (a.runner && !a.failed) a.runner.postMessage({ type: 'budget', n: cur.job.speed });
  let drew = false;
  for (const a of cur.agents) {
    if (!a.dirty || !a.snap || !a.layers.bounds) continue;
    a.dirty = false;
    drew = true;
    drawView($(a.canvas), viewData(a.snap, a.layers, strategyInfo(a.strategy)));
    showAgent(a);
  }
  if (drew) drawCuriosityCurves();
  requestAnimationFrame(tick);
}

function pct(v) {
  return v === null || v === undefined ? '–' : `${Math.round(100 * v)} %`;
}

/** One agent's caption: its strategy, updates, error and the reachable share of its goals. */
function showAgent(a) {
  const i = a.canvas.endsWith('a') ? 'a' : 'b';
  const s = a.snap;
  const info = strategyInfo(a.strategy);
  $(`cur-label-${i}`).textContent = info.label;
  const parts = [`${plural(s.updates, 'update')}`, `error ${s.error === null ? '–' : s.error.toFixed(3)}`];
  if (s.goal_reach) parts.push(`goals reachable: ${pct(s.goal_reach.share)} · uniform: ${pct(s.goal_reach.uniform)}`);
  if (a.failed) parts.push(`stopped: ${a.failed}`);
  $(`cur-stats-${i}`).textContent = parts.join(' · ');
}

function drawCuriosityCurves() {
  const series = cur.agents.map((a) => {
    const info = strategyInfo(a.strategy);
    return { strategy: a.strategy, label: `${info.label}, seed ${cur.seed}`, color: info.colour, x: a.curve.updates, y: a.curve.errors };
  });
  drawCurves($('cur-curve'), series, { xmax: cur.job ? cur.job.until : 100 });
}

/** The paired differences over the seeds done, and the status line. */
export function showCuriosity() {
  if (!cur.job) return;
  const [curious, random] = cur.agents.map((a) => a.strategy);
  const done = [...cur.finals.entries()].filter(([, f]) => f[curious] != null && f[random] != null).sort((x, y) => x[0] - y[0]);
  const d = meanInterval(done.map(([, f]) => f[curious] - f[random]));
  const base = meanInterval(done.map(([, f]) => f[random]));
  const rows = [];
  if (d.n) {
    const rel = (100 * d.mean) / base.mean;
    rows.push([`${strategyInfo(curious).label} − ${strategyInfo(random).label}, final error at update ${cur.job.until}, seed by seed`,
      `${fmtInterval(d, 4, true)} (${rel > 0 ? '+' : ''}${rel.toFixed(0)} % of ${strategyInfo(random).label}'s ${base.mean.toFixed(4)}; ${plural(d.n, 'seed')})`, verdict(d)]);
    const better = done.filter(([, f]) => f[curious] < f[random]).length;
    rows.push(['seeds where the curious agent ends lower', `${better} of ${done.length}`, '']);
  }
  fillTable($('cur-table'), d.n ? `The same seeds, ${plural(d.n, 'seed')} so far (mean ± 95 % interval)` : 'The paired difference comes when the pair reaches the run length', rows, true);
  const bg = cur.background === 'running'
    ? `seeds ${cur.job.seed + 1}–${cur.job.seed + CURIOSITY_SEEDS - 1} in the background: ${done.length} of ${CURIOSITY_SEEDS} done`
    : cur.background === 'done' ? `${plural(done.length, 'seed')} done` : cur.background === 'cancelled' ? 'background seeds cancelled' : '';
  $('cur-status').textContent = [`seed ${cur.seed} live`, bg].filter(Boolean).join(' · ');
  $('cur-cancel').disabled = cur.background !== 'running';
}

/** Closes the view and stops its workers. */
export function closeCuriosity() {
  stopAll();
  cur.open = false;
  cur.job = null;
  $('curiosity').hidden = true;
}

/** What the tests read. */
export function curiosityProbe() {
  const [curious, random] = cur.agents.map((a) => a.strategy);
  const done = [...cur.finals.values()].filter((f) => f[curious] != null && f[random] != null);
  return {
    open: cur.open,
    seed: cur.seed ?? null,
    until: cur.job ? cur.job.until : null,
    agents: cur.agents.map((a) => ({ strategy: a.strategy, updates: a.snap ? a.snap.updates : 0, error: a.snap ? a.snap.error : null, goalReach: a.snap ? a.snap.goal_reach : null, curve: a.curve.updates.length, failed: a.failed })),
    seedsDone: done.length,
    background: cur.background,
  };
}

/** Wires the view's controls; `current` gives the page's settings for a new pair. */
export function installCuriosity(current) {
  $('cur-play').addEventListener('click', () => setCuriosityPlaying(!cur.playing));
  $('cur-next').addEventListener('click', nextSeed);
  $('cur-cancel').addEventListener('click', () => {
    for (const w of cur.pool) w.terminate();
    cur.pool = [];
    cur.queue = [];
    cur.background = 'cancelled';
    showCuriosity();
  });
  $('cur-close').addEventListener('click', closeCuriosity);
  $('cur-pair').addEventListener('change', () => startCuriosity(Object.assign(current(), { pair: $('cur-pair').value })));
  addEventListener('resize', () => { for (const a of cur.agents) a.dirty = true; });
}

/** Every canvas of the view drawn again (projector mode). */
export function redrawCuriosity() {
  for (const a of cur.agents) a.dirty = true;
  if (cur.job) drawCuriosityCurves();
}
