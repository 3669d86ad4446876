// "Compare strategies" (Fig. 4) in class time: the runs are interleaved (each seed across
// the four strategies in turn) and handed out in groups to a small pool of workers
// (js/worker.js, four), each group one seed's runs of every strategy, which its worker
// advances in turn, one sensorimotor update of each, streaming every run's learning curve
// point by point. The plot draws, strategy by strategy, the mean ± sd band of the streamed
// points over the seeds that have reached each evaluated update (where two seeds or more
// have; once all the strategy's runs are done, the core's summary, Lab.summarise) and the
// runs in progress as dashed lines, with an estimate of the time left from the speed
// measured so far, strategy by strategy. Below it, the final errors with their 95 %
// intervals and the paired differences seed by seed (js/stats.js), so that a class sees when
// a difference is noise. Beside it, the committed comparison of the same environment
// (docs/compare-*.json, 10 seeds × 500 updates with the default parameters), drawn at once.
//
// Why a group is a seed (every strategy) and not a strategy (its seeds): the strategies
// differ by an order of magnitude in cost (per update on the vocal tract, ACTUATOR-RIAC takes
// about ten times ACTUATOR-RANDOM's time, SAGG-RIAC three to four times), so a worker per
// strategy would leave ACTUATOR-RIAC's seeds in one worker, one after another, and the
// comparison would end long after the others; a worker per seed
// carries the same work as every other, and in each, the four strategies reach every
// update together, so that the bands of all four grow side by side and appear once two
// workers have passed update 1. With fewer than two seeds there is no band to draw and
// every run is a group of its own (the four strategies in four workers). Memory: a worker
// holds the Labs of its group only (four), so at most 16 Labs live at once, whatever the
// plan (the paper's: 10 groups of 4 runs, handed out as workers free up, about 35 MiB of wasm
// memory a worker, where 40 Labs at once would take about 340 MiB; docs/page.md); a worker's
// wasm memory is its peak over its groups (compare.memory, the largest reported).
import { $, showError, fillTable } from './dom.js';
import { state, strategyInfo, envView, envLabel, EVAL_EVERY, PAPER_UPDATES } from './state.js';
import { makeWorker } from './wasm.js';
import { drawCurves } from './curves.js';
import { meanInterval, pairedDifference, summaryInterval, plural, verdict, fmtInterval } from './stats.js';

/** The comparison's plans: a quick one for a lecture, and the paper's (its run the core's). */
export function plans() {
  return [
    { key: 'quick', seeds: 3, updates: 200, every: EVAL_EVERY, label: 'quick: 3 seeds × 200 updates' },
    { key: 'paper', seeds: 10, updates: PAPER_UPDATES, every: EVAL_EVERY, label: `the paper’s: 10 seeds × ${PAPER_UPDATES} updates` },
  ];
}

/** The pairs a lecture asks about, as a − b on the same seed. */
const PAIRS = [
  ['sagg-riac', 'sagg-random', 'curious − random goals'],
  ['actuator-riac', 'actuator-random', 'curious − random motor commands'],
  ['sagg-random', 'actuator-random', 'goal − motor babbling'],
];

/** Workers in the pool: four (sharing the cores), fewer for fewer groups. */
function poolSize(groups) {
  return Math.max(1, Math.min(4, groups));
}

/** "1 min 05 s", "38 s". */
export function fmtSeconds(s) {
  const t = Math.max(0, Math.round(s));
  return t >= 60 ? `${Math.floor(t / 60)} min ${String(t % 60).padStart(2, '0')} s` : `${t} s`;
}

let drawPending = false;
function scheduleDraw() {
  if (drawPending) return;
  drawPending = true;
  requestAnimationFrame(() => {
    drawPending = false;
    drawCompare();
    showCompareStatus();
  });
}

function stopWorkers() {
  const c = state.compare;
  for (const w of c.workers) w.terminate();
  c.workers = [];
  c.assigned = new Map();
  $('compare').disabled = false;
  $('cancel').disabled = true;
}

function failed(message) {
  stopWorkers();
  showError('e-compare', message);
  state.compare.status = 'error';
}

/**
 * Starts a comparison: every strategy of `job.strategies` over `job.seeds`.
 * @param {{env: string, config: Record<string, any>, strategies: string[], seeds: number[],
 *   updates: number, every: number, plan: string | null}} job
 */
export function startCompare(job) {
  stopWorkers();
  showError('e-compare', '');
  const c = state.compare;
  c.job = job;
  // The core's plan: the runs seed by seed across the strategies (every strategy has a curve
  // early), a group one seed's runs (every run alone for one seed).
  const plan = state.wasm.Lab.comparePlan(job.strategies, job.seeds);
  c.runs = plan.runs.map((r, id) => ({
    id, strategy: r.strategy, seed: r.seed, state: 'queued', at: 0, ms: 0, firstAt: 0, firstMs: 0,
    points: { updates: [], errors: [] }, curve: null,
  }));
  c.groups = plan.groups;
  c.next = 0;
  c.t0 = performance.now();
  c.firstPointMs = null;
  c.allStrategiesMs = null;
  c.bandsMs = null;
  c.firstDoneMs = null;
  c.doneMs = null;
  c.memory = 0;
  c.result = null;
  c.status = 'running';
  const n = poolSize(c.groups.length);
  for (let i = 0; i < n; i++) {
    const w = makeWorker('worker');
    w.onmessage = (event) => onWorker(w, event.data);
    w.onerror = (event) => {
      event.preventDefault();
      if (c.workers.includes(w)) failed(`The worker failed: ${event.message || 'unknown error'}`);
    };
    w.postMessage({ type: 'init', module: state.wasm.module });
    c.workers.push(w);
  }
  $('compare').disabled = true;
  $('cancel').disabled = false;
  $('c-progress').value = 0;
  scheduleDraw();
}

/** Hands the next queued group to the worker `w`. */
function dispatch(w) {
  const c = state.compare;
  if (c.next >= c.groups.length) return;
  const ids = c.groups[c.next++];
  c.assigned.set(w, ids);
  for (const id of ids) c.runs[id].state = 'running';
  const job = c.job;
  w.postMessage({
    type: 'group', env: job.env, config: job.config, updates: job.updates, every: job.every,
    runs: ids.map((id) => ({ id, strategy: c.runs[id].strategy, seed: c.runs[id].seed })),
  });
}

/** Every strategy has a band: two of its runs or more have their first point. */
function everyBand() {
  const c = state.compare;
  return c.job.strategies.every((s) => c.runs.filter((x) => x.strategy === s && x.points.updates.length).length >= 2);
}

function onWorker(w, m) {
  const c = state.compare;
  if (!c.workers.includes(w)) return;
  const now = performance.now() - c.t0;
  if (m.type === 'ready') {
    dispatch(w);
  } else if (m.type === 'point') {
    const r = c.runs[m.id];
    r.points.updates.push(m.updates);
    r.points.errors.push(m.error);
    if (r.points.updates.length === 1) [r.firstAt, r.firstMs] = [m.updates, m.ms];
    r.at = m.updates;
    r.ms = m.ms;
    if (c.firstPointMs === null) c.firstPointMs = now;
    if (c.allStrategiesMs === null && c.job.strategies.every((s) => c.runs.some((x) => x.strategy === s && x.points.updates.length))) c.allStrategiesMs = now;
    if (c.bandsMs === null && everyBand()) c.bandsMs = now;
    scheduleDraw();
  } else if (m.type === 'done') {
    const r = c.runs[m.id];
    r.curve = m.curve;
    r.ms = m.ms;
    r.at = c.job.updates;
    r.state = 'done';
    if (typeof m.memory === 'number') c.memory = Math.max(c.memory, m.memory);
    if (c.firstDoneMs === null) c.firstDoneMs = now;
    if (c.runs.every((x) => x.state === 'done')) finish(now);
    else if ((c.assigned.get(w) || []).every((id) => c.runs[id].state === 'done')) dispatch(w);
    scheduleDraw();
  } else if (m.type === 'error') {
    failed(m.message);
  }
}

/** Every run is done: the result (runs in Table I order, then by seed) and its summary. */
function finish(now) {
  const c = state.compare;
  c.doneMs = now;
  stopWorkers();
  const order = c.job.strategies;
  const runs = c.runs.slice().sort((a, b) => order.indexOf(a.strategy) - order.indexOf(b.strategy) || a.seed - b.seed)
    .map((r) => ({ strategy: r.strategy, seed: r.seed, curve: r.curve, updates: r.curve.updates, errors: r.curve.mean_error }));
  c.result = { job: { env: c.job.env, config: c.job.config, seeds: c.job.seeds, updates: c.job.updates, every: c.job.every, plan: c.job.plan }, runs, series: [] };
  c.status = 'done';
  $('c-progress').value = 1;
  showCompareStatus();
}

/**
 * The band of one strategy's runs from their streamed points: at each evaluated update that
 * two seeds or more have reached, the mean and the sample standard deviation (n − 1) over
 * those seeds — the core's definition (eval::mean_std, which Lab.summarise uses), summed in
 * the same order (the runs by seed), so that the band does not jump when the strategy's runs
 * are done and it becomes their summary. Null before two seeds have a point.
 * @param {{points: {updates: number[], errors: number[]}}[]} runs
 * @returns {null | {x: number[], y: number[], sd: number[], n: number[]}}
 */
export function streamedBand(runs) {
  const x = [], y = [], sd = [], n = [];
  for (let i = 0; ; i++) {
    const at = runs.filter((r) => r.points.errors.length > i);
    if (at.length < 2) break;
    const m = meanInterval(at.map((r) => r.points.errors[i]));
    x.push(at[0].points.updates[i]);
    y.push(m.mean);
    sd.push(m.sd);
    n.push(m.n);
  }
  return x.length ? { x, y, sd, n } : null;
}

/**
 * The series drawn: by strategy, the core's summary of its runs once all are done, else the
 * band of its streamed points; and the runs in progress, dashed.
 */
function liveSeries() {
  const c = state.compare;
  const complete = c.job.strategies.filter((s) => c.runs.every((r) => r.strategy !== s || r.state === 'done'));
  const done = c.runs.filter((r) => complete.includes(r.strategy));
  const summary = done.length ? state.wasm.Lab.summarise(done.map((r) => ({ strategy: r.strategy, curve: r.curve }))) : [];
  const series = [];
  for (const strategy of c.job.strategies) {
    const info = strategyInfo(strategy);
    const s = summary.find((x) => x.strategy === strategy);
    if (s) {
      series.push({ strategy, label: `${info.label} (${plural(s.runs, 'seed')})`, color: info.colour, x: s.updates, y: s.error_mean, sd: s.error_std });
      continue;
    }
    const band = streamedBand(c.runs.filter((r) => r.strategy === strategy));
    if (!band) continue;
    const [most, least] = [band.n[0], band.n[band.n.length - 1]];
    const seeds = most === least ? plural(most, 'seed') : `${least}–${most} seeds`;
    series.push({ strategy, label: `${info.label} (${seeds}, to update ${band.x[band.x.length - 1]})`, color: info.colour, x: band.x, y: band.y, sd: band.sd });
  }
  for (const r of c.runs) {
    if (r.state !== 'running' || !r.points.updates.length) continue;
    const info = strategyInfo(r.strategy);
    const labelled = series.some((s) => s.strategy === r.strategy);
    series.push({ strategy: r.strategy, label: labelled ? '' : `${info.label} (running)`, color: info.colour, x: r.points.updates, y: r.points.errors, dash: true });
  }
  return series;
}

/** Redraws both comparison plots (the live one and the committed one) and their tables. */
export function drawCompare() {
  const c = state.compare;
  if (c.job) {
    const series = liveSeries();
    if (c.result) c.result.series = series.filter((s) => !s.dash);
    c.drawn = series.filter((s) => !s.dash).length;
    c.drawnRunning = series.filter((s) => s.dash).length;
    drawCurves($('compare-plot'), series, { xmax: c.job.updates });
    showLiveTable();
  } else {
    drawCurves($('compare-plot'), [], { xmax: 100 });
  }
  drawPrecomputed();
}

/**
 * ms per update of each strategy, measured on its runs so far from their first point on
 * (the first point, at update 1, carries the Lab's set-up and a whole evaluation for one
 * update: its time per update would overstate the rest several times; from there on, an
 * evaluation every `every` updates is in the measure, as in the updates left).
 */
function measuredSpeed() {
  const c = state.compare;
  /** @type {Record<string, number[]>} */
  const per = {};
  for (const r of c.runs) if (r.at > r.firstAt) (per[r.strategy] ||= []).push((r.ms - r.firstMs) / (r.at - r.firstAt));
  return Object.fromEntries(Object.entries(per).map(([k, v]) => [k, v.reduce((a, b) => a + b, 0) / v.length]));
}

/**
 * The time left (ms) at the measured speed, as the pool will spend it: each worker's load is
 * the updates left of its group's runs, each at its strategy's ms per update; the queued
 * groups go, in order, to the worker that frees up first (as dispatch does); the comparison
 * ends with the most loaded worker. NaN while no strategy is measured; the strategies not
 * measured yet count for nothing and are named.
 * @param {Record<string, number>} speed
 */
function timeLeft(speed) {
  const c = state.compare;
  const unmeasured = new Set();
  const cost = (ids, from) => ids.reduce((a, id) => {
    const r = c.runs[id];
    if (r.state === 'done') return a;
    const ms = speed[r.strategy];
    if (ms === undefined) {
      unmeasured.add(strategyInfo(r.strategy).label);
      return a;
    }
    return a + (c.job.updates - (from ? r.at : 0)) * ms;
  }, 0);
  const loads = c.workers.map((w) => (c.assigned.has(w) ? cost(c.assigned.get(w), true) : 0));
  for (const ids of c.groups.slice(c.next)) {
    const k = loads.indexOf(Math.min(...loads));
    loads[k] += cost(ids, false);
  }
  return { ms: Object.keys(speed).length && loads.length ? Math.max(...loads) : NaN, unmeasured };
}

/** The status line: runs done, time elapsed, the estimate of the time left. */
function showCompareStatus() {
  const c = state.compare;
  if (!c.job) return;
  const elapsed = ((c.doneMs ?? performance.now() - c.t0)) / 1000;
  const total = c.runs.length;
  const done = c.runs.filter((r) => r.state === 'done').length;
  const work = c.runs.reduce((a, r) => a + r.at, 0) / (total * c.job.updates);
  const plan = plans().find((p) => p.key === c.job.plan);
  const what = `${plan ? plan.label : `${plural(c.job.seeds.length, 'seed')} × ${plural(c.job.updates, 'update')}`}`;
  if (c.status === 'done') {
    $('c-status').textContent = `done: ${c.job.strategies.length} strategies × ${plural(c.job.seeds.length, 'seed')} (${what}) in ${fmtSeconds(elapsed)}`;
    return;
  }
  if (c.status !== 'running') return;
  $('c-progress').value = work;
  const { ms, unmeasured } = timeLeft(measuredSpeed());
  let estimate = 'measuring the speed…';
  if (Number.isFinite(ms)) {
    estimate = `about ${fmtSeconds(ms / 1000)} left at the measured speed`;
    if (unmeasured.size) estimate += ` (${[...unmeasured].join(', ')} not measured yet)`;
  }
  $('c-status').textContent = `${what}: ${done} of ${plural(total, 'run')} done, ${fmtSeconds(elapsed)}; ${estimate}`;
}

/** The final errors with their intervals and the paired differences of the runs done. */
function showLiveTable() {
  const c = state.compare;
  const final = new Map(); // strategy → Map(seed → final error)
  for (const r of c.runs) {
    if (r.state !== 'done') continue;
    if (!final.has(r.strategy)) final.set(r.strategy, new Map());
    final.get(r.strategy).set(r.seed, r.curve.mean_error[r.curve.mean_error.length - 1]);
  }
  const rows = [];
  for (const s of c.job.strategies) {
    if (!final.has(s)) continue;
    const r = meanInterval([...final.get(s).values()]);
    rows.push([strategyInfo(s).label, `${fmtInterval(r)} (${plural(r.n, 'seed')})`, '']);
  }
  for (const [a, b, what] of PAIRS) {
    if (!final.has(a) || !final.has(b)) continue;
    const d = pairedDifference(final.get(a), final.get(b));
    if (!d.n) continue;
    rows.push([`${strategyInfo(a).label} − ${strategyInfo(b).label} (${what}), seed by seed`, `${fmtInterval(d, 4, true)} (${plural(d.n, 'seed')})`, verdict(d)]);
  }
  fillTable($('c-table'), `Final error at update ${c.job.updates}, mean ± 95 % interval`, rows);
}

/** Cancels the comparison in progress. */
export function cancelCompare() {
  stopWorkers();
  $('c-status').textContent = 'cancelled';
  state.compare.status = 'cancelled';
}

// ---- the committed comparisons ---------------------------------------------------

/** @type {Map<string, Promise<any>>} */
const committed = new Map();

/**
 * The committed comparison of `env` (docs/compare-ENV.json): inlined in the single file
 * (a JSON script element, #data-compare-ENV), fetched from data/ when served.
 * @param {string} env
 */
export function precomputedComparison(env) {
  if (!committed.has(env)) {
    committed.set(env, (async () => {
      const el = document.getElementById(`data-compare-${env}`);
      if (el) return JSON.parse(el.textContent);
      const r = await fetch(new URL(`data/compare-${env}.json`, document.baseURI));
      if (!r.ok) throw new Error(`data/compare-${env}.json: HTTP ${r.status}`);
      return r.json();
    })());
  }
  return committed.get(env);
}

let shownEnv = null;
/** Draws the committed comparison of the current environment (fetched once, drawn at once). */
function drawPrecomputed() {
  const env = state.settings ? state.settings.env : null;
  if (!env) return;
  const data = state.compare.precomputed;
  if (data && data.env === env) {
    const series = data.summary.map((s) => {
      const info = strategyInfo(s.strategy);
      return { strategy: s.strategy, label: info.label, color: info.colour, x: s.updates, y: s.error_mean, sd: s.error_std };
    });
    drawCurves($('compare-pre'), series, { xmax: data.updates });
    const n = data.seeds.length;
    $('compare-pre-title').textContent = `precomputed (${plural(n, 'seed')} × ${plural(data.updates, 'update')})`;
    fillTable($('c-pre-table'), `Final error at update ${data.updates}, mean ± 95 % interval (${plural(n, 'seed')})`,
      data.summary.map((s) => {
        const k = s.error_mean.length - 1;
        return [strategyInfo(s.strategy).label, fmtInterval(summaryInterval(s.error_mean[k], s.error_std[k], s.runs)), ''];
      }));
    return;
  }
  if (shownEnv === env) return;
  shownEnv = env;
  drawCurves($('compare-pre'), [], { xmax: PAPER_UPDATES });
  if (!envView(env).precomputed) {
    // Nothing to fetch (the environments with a committed comparison, docs/compare-ENV.json,
    // say so in their view; web/bundle.mjs inlines those).
    $('compare-pre-title').textContent = `precomputed: none for the ${envLabel(env)}`;
    fillTable($('c-pre-table'), '', []);
    return;
  }
  precomputedComparison(env).then((d) => {
    state.compare.precomputed = d;
    if (state.settings.env === env) drawPrecomputed();
  }, (e) => {
    $('compare-pre-title').textContent = `precomputed: not available (${e.message})`;
  });
}
