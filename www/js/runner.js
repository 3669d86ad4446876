// The running agent: owns the page's Lab off the main thread, so that the page
// draws at its own frame rate whatever a sensorimotor + interest update costs.
// A classic worker: served, it imports the wasm glue; in the single-file build
// the glue is prepended to this source. One worker per run: the page terminates
// it and starts a new one on reset.
//
// Pacing. Each animation frame the page sends { type: 'budget', n } (n = the
// "speed", iterations per frame); the worker adds n to its pending iterations,
// capped at BUDGET_FRAMES · n so that a worker slower than the demand never
// builds up lag, and runs them in chunks of at most n iterations that never
// cross an update (a chunk holds at most one update), yielding to its event
// loop between chunks so that messages are answered promptly. Throughput is
// then min(n · frame rate, what the worker can do). 'pause' drops the pending
// iterations; 'step' adds exactly n.
//
// Learning curve: the Lab's core session evaluates the run itself, right after
// each scheduled update (update 1, every `evalEvery`, the last planned one),
// with the evaluator seed of `babble run`; after each chunk the worker only
// forwards the new points of the curve. Whatever the chunking, the curve is the
// command line's, number for number.
//
// Views. The page asks for a view ({ type: 'view' }) when it has received the
// previous one: at most one is in flight. A view is sent as soon as one is
// wanted and something changed: the snapshot, the reached-point density, the
// joints and the area function; the interest heatmap and the ellipses when the
// updates changed, at most every MODEL_EVERY_MS while playing (always when
// paused or stepped); the static layers once per run. Typed arrays are
// transferred.
//
// Fig. 2 panels. On the arm, when the choice space is S (goal babbling: the
// interest heatmap exists), the worker captures the core's Fig. 2 panel (the goals
// chosen in the window of FIG2_EVERY updates just ended, Lab.fig2Rgba) and the
// reached-point density each time the run reaches a multiple of FIG2_EVERY
// updates (chunks end at every update, so it is checked after each chunk that
// ends one), FIG2_MAX_PANELS at most per run, and sends them with the next view.
// Capturing only reads the Lab: the run is the same with or without it.
//
// The playground. Its scene (Lab.scene) comes with 'started'; each evaluation brings the
// controllable modules' errors too (Lab.moduleCurves); each view the goals per module of the
// updates since the last one (Lab.moduleChoices: the row of the update in progress again),
// the toy's new carried positions (Lab.carried) and, with the model layers, the goals of each
// module's interest window (Lab.moduleGoals).
//
// Run length. While playing, the run stops at `stopAt` updates (0: never): the
// iterations past it are dropped and the worker pauses itself; Step goes on past it.
//
// Messages in: { type: 'start', module, env, config, seed, evalEvery, updates? (the run length), stopAt, seq },
// { type: 'play' | 'pause', seq }, { type: 'budget', n }, { type: 'step', n, seq },
// { type: 'stopAt', updates, seq }, { type: 'view' }, { type: 'infer', id, s: [s0, s1] } (the articulation
// the agent would use for s). Out: { type: 'articulation', id, result: {m, s} | null, error? },
// { type: 'started', seq, config, fig2 (the run captures
// Fig. 2 panels), fig2Every, fig2Max, scene (the playground's, or null) },
// { type: 'view', seq, idle, snap, evals: [[updates, error, module errors | null], …], stats, density?,
// carried? (new [x, y, …]), choices? ({names, from, counts}), moduleGoals? ([x, y, k, …]),
// joints?, area?, motor? (the last articulation), interest? ({values, w, h}: the heat map's values, Lab.interestHeatmap), ellipses?, reachable?, bounds?, sensoryBounds?, axes?,
// fig2?: [{ from, to, interest: {rgba, w, h, bounds}, density: {rgba, w, h, bounds} }, …] },
// { type: 'failed', message, starting }. `seq` is the last command seen, so
// that the page knows when a view reflects all its commands (`idle`: paused
// and nothing pending).
/* global wasm_bindgen, importScripts */
if (typeof wasm_bindgen === 'undefined') importScripts('../pkg/babble_web.js');

const BUDGET_FRAMES = 3; // the pending iterations are capped at this many frames' worth
const MODEL_EVERY_MS = 250; // the interest heatmap and ellipses refresh at most 4 times per second while playing
let FIG2_EVERY = 0; // updates per Fig. 2 panel: the core's (Lab.fig2Every(), the paper's windows), read at the start
const FIG2_MAX_PANELS = 50; // Fig. 2 panels captured per run at most (about 200 KB each)

const run = {
  /** @type {wasm_bindgen.Lab | null} */
  lab: null,
  smStep: 1,
  curveSent: 0,
  iteration: 0,
  playing: false,
  pending: 0,
  chunk: 1,
  stopAt: 0, // the run length in updates while playing (0: never)
  failed: false,
  seq: 0,
  // views
  viewWanted: false,
  force: true, // send a view even if nothing changed (a command was seen)
  layers: true, // refresh the throttled model layers in the next view
  statics: true, // send the static layers in the next view
  sentIteration: -1,
  sentUpdates: -1,
  modelAt: 0,
  evals: [],
  // the playground
  playground: false,
  carriedSent: 0, // carried positions sent
  choicesFrom: 0, // the first update row of Lab.moduleChoices to send next
  // Fig. 2 panels
  fig2: false, // this run captures them (the arm, choice space S)
  fig2Last: 0, // the updates of the last capture
  fig2Count: 0,
  /** @type {object[]} captured, not yet sent */
  fig2Pending: [],
  // cumulative timings, ms
  stepMs: 0,
  busyMs: 0,
  scheduled: false,
};

function errorMessage(e) {
  return String(e && e.message ? e.message : e);
}

const tick = new MessageChannel();
tick.port1.onmessage = () => {
  run.scheduled = false;
  work();
};

function schedule() {
  if (!run.scheduled && run.lab && !run.failed && run.pending > 0) {
    run.scheduled = true;
    tick.port2.postMessage(null);
  }
}

function fail(e) {
  run.failed = true;
  run.pending = 0;
  run.force = true;
  run.layers = true;
  self.postMessage({ type: 'failed', message: errorMessage(e), starting: false });
}

/** Queues the curve's new evaluations for the next view. */
function collectEvaluations() {
  const c = run.lab.curve(run.curveSent);
  const m = run.playground ? run.lab.moduleCurves(run.curveSent) : null;
  for (let i = 0; i < c.updates.length; i++) run.evals.push([c.updates[i], c.mean_error[i], m ? m.mean_error.map((e) => e[i]) : null]);
  run.curveSent += c.updates.length;
}

/** One chunk of the pending iterations: at most `chunk`, never past the next update. */
function work() {
  if (!run.lab || run.failed || run.pending <= 0) return;
  const toUpdate = run.smStep - (run.iteration % run.smStep);
  const n = Math.min(run.pending, run.chunk, toUpdate, run.playing && run.stopAt > 0 ? run.stopAt * run.smStep - run.iteration : Infinity);
  if (n <= 0) {
    // At the run length: the worker pauses itself (the view says so: idle).
    run.playing = false;
    run.pending = 0;
    run.force = true;
    run.layers = true;
    sendView();
    return;
  }
  const t0 = performance.now();
  try {
    const evaluations = run.lab.step(n);
    run.iteration += n;
    run.pending -= n;
    run.stepMs += performance.now() - t0;
    if (evaluations > 0) collectEvaluations();
    if (run.fig2 && run.iteration % run.smStep === 0) captureFig2();
  } catch (e) {
    fail(e);
  }
  run.busyMs += performance.now() - t0;
  sendView();
  schedule();
}

/** After a chunk that ended an update: one Fig. 2 panel if the run is at a new multiple of FIG2_EVERY updates. */
function captureFig2() {
  if (run.fig2Count >= FIG2_MAX_PANELS) return;
  const lab = run.lab;
  const updates = lab.snapshot().updates;
  if (updates === 0 || updates % FIG2_EVERY !== 0 || updates <= run.fig2Last) return;
  // The core's Fig. 2 panel: the goals chosen in the window that this update ends.
  const interest = lab.fig2Rgba();
  const span = lab.fig2Span();
  if (!interest.length || span[1] !== updates) return;
  run.fig2Last = updates;
  run.fig2Count++;
  run.fig2Pending.push({
    from: span[0],
    to: span[1],
    interest: { rgba: interest, w: lab.interestWidth(), h: lab.interestHeight(), bounds: lab.sensoryBounds() },
    density: { rgba: lab.densityRgba(), w: lab.densityWidth(), h: lab.densityHeight(), bounds: lab.displayBounds() },
  });
}

/** A typed array's buffer if it can be transferred (it owns a whole buffer, not a view into wasm memory). */
function transferable(a, list) {
  if (a && a.buffer && a.byteLength > 0 && a.byteOffset === 0 && a.buffer.byteLength === a.byteLength) list.push(a.buffer);
  return a;
}

/** Sends a view if one is wanted and there is something new. */
function sendView() {
  if (!run.viewWanted || !run.lab) return;
  if (!run.force && run.iteration === run.sentIteration && !run.evals.length && !run.fig2Pending.length) return;
  const t0 = performance.now();
  try {
    const lab = run.lab;
    const snap = lab.snapshot();
    const transfer = [];
    const view = {
      type: 'view',
      seq: run.seq,
      idle: !run.playing && run.pending === 0,
      snap,
      evals: run.evals,
      stats: { stepMs: run.stepMs, busyMs: run.busyMs },
    };
    if (run.force || snap.iteration !== run.sentIteration) {
      view.density = { rgba: transferable(lab.densityRgba(), transfer), w: lab.densityWidth(), h: lab.densityHeight() };
      view.joints = transferable(lab.joints(), transfer);
      view.area = transferable(lab.areaFunction(), transfer);
      view.motor = transferable(lab.motor(), transfer);
      if (run.playground) {
        view.carried = transferable(lab.carried(run.carriedSent), transfer);
        run.carriedSent += view.carried.length / 2;
      }
      // The goals per module (the playground) or the choices of M and S (ADAPTIVE-RIAC); null otherwise.
      const choices = lab.moduleChoices(run.choicesFrom);
      if (choices) {
        view.choices = choices;
        run.choicesFrom = Math.max(choices.from, choices.from + choices.counts.length - 1);
      }
    }
    const now = performance.now();
    if (run.layers || (snap.updates !== run.sentUpdates && (!run.playing || now - run.modelAt > MODEL_EVERY_MS))) {
      run.modelAt = now;
      run.sentUpdates = snap.updates;
      const interest = lab.interestHeatmap();
      view.interest = interest.length ? { values: transferable(interest, transfer), w: lab.interestWidth(), h: lab.interestHeight() } : null;
      view.ellipses = transferable(lab.ellipses(), transfer);
      if (run.playground) view.moduleGoals = transferable(lab.moduleGoals(), transfer);
    }
    if (run.statics) {
      const r = lab.reachableRgba();
      view.reachable = r.length ? { rgba: transferable(r, transfer), w: lab.reachableWidth(), h: lab.reachableWidth() } : null;
      view.bounds = lab.displayBounds();
      view.sensoryBounds = lab.sensoryBounds();
      view.axes = lab.sensoryAxes();
      view.testGoals = lab.testGoals();
      run.statics = false;
    }
    if (run.fig2Pending.length) {
      view.fig2 = run.fig2Pending;
      for (const p of view.fig2) {
        transferable(p.interest.rgba, transfer);
        transferable(p.density.rgba, transfer);
      }
      run.fig2Pending = [];
    }
    run.evals = [];
    run.force = false;
    run.layers = false;
    run.viewWanted = false;
    run.sentIteration = snap.iteration;
    self.postMessage(view, transfer);
  } catch (e) {
    if (!run.failed) fail(e);
  }
  run.busyMs += performance.now() - t0;
}

/**
 * Makes the run's Lab from the 'start' message; false (and a 'failed' message) if the core refuses it.
 * @param {{module: WebAssembly.Module, env: string, config: object, seed: number, evalEvery: number, updates?: number, seq: number}} m
 * @returns {Promise<boolean>}
 */
async function start(m) {
  try {
    await wasm_bindgen({ module_or_path: m.module });
    // m.updates (optional): the run's length, α planned over it (the core's rule); else planned_updates.
    run.lab = new wasm_bindgen.Lab(m.env, m.config, m.seed, m.evalEvery, m.updates);
    const config = run.lab.config();
    run.smStep = config.sensorimotor.sm_step;
    run.stopAt = m.stopAt || 0;
    run.seq = m.seq;
    // Fig. 2 shows goals: the interest heatmap is empty when the choice space is not S.
    // Only where the environment's view has it (the core's EnvView, Lab.envs()).
    const view = wasm_bindgen.Lab.envs().find((e) => e.name === m.env).view;
    run.fig2 = view.fig2 && run.lab.fig2Rgba().length > 0;
    FIG2_EVERY = wasm_bindgen.Lab.fig2Every();
    const scene = run.lab.scene();
    run.playground = scene !== null;
    self.postMessage({ type: 'started', seq: m.seq, config, fig2: run.fig2, fig2Every: FIG2_EVERY, fig2Max: FIG2_MAX_PANELS, scene });
    return true;
  } catch (e) {
    run.failed = true;
    self.postMessage({ type: 'failed', message: errorMessage(e), starting: true });
    return false;
  }
}

function handle(m) {
  if (m.seq !== undefined) {
    run.seq = m.seq;
    run.force = true;
  }
  switch (m.type) {
    case 'view':
      run.viewWanted = true;
      break;
    case 'infer':
      // The articulation the agent would use for the sensory point m.s (null: no model yet).
      try {
        self.postMessage({ type: 'articulation', id: m.id, result: run.lab.inferMotor(Float64Array.from(m.s)) });
      } catch (e) {
        self.postMessage({ type: 'articulation', id: m.id, error: errorMessage(e) });
      }
      break;
    case 'play':
      run.playing = true;
      break;
    case 'pause':
      run.playing = false;
      run.pending = 0;
      run.layers = true; // bring the throttled layers up to date
      break;
    case 'budget':
      if (run.playing && !run.failed && m.n >= 1) {
        run.chunk = m.n;
        run.pending = Math.min(run.pending + m.n, BUDGET_FRAMES * m.n);
      }
      break;
    case 'stopAt':
      run.stopAt = m.updates >= 1 ? m.updates : 0;
      break;
    case 'step':
      // As the page's Step did: try again even after a failure.
      if (m.n >= 1) {
        run.failed = false;
        run.chunk = m.n;
        run.pending += m.n;
      }
      break;
    default:
      break;
  }
  sendView();
  schedule();
}

let ready = null;
self.onmessage = (event) => {
  const m = event.data;
  if (m.type === 'start') {
    if (!ready) ready = start(m);
    return;
  }
  if (ready) ready.then((ok) => { if (ok) handle(m); });
};
