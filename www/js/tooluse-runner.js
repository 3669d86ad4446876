// The run of the panel of model babbling (js/babbling.js) off the main thread: one BabblingLab on
// the environment its options name (the authors' model babbling on the Arm-Tool-Toy environment,
// docs/tool-use.md, or on the vocal tract that can close, docs/vocal-development.md). A classic worker:
// served, it imports the wasm glue; in the single-file build the glue is prepended to this
// source. One worker per run: the page terminates it and starts a new one on reset.
//
// Pacing. While playing, the worker runs episodes in slices of about SLICE_MS (the episodes
// per slice follow the measured time per episode), yielding to its event loop between slices
// so that messages are answered promptly: the run goes as fast as the machine allows.
//
// Views. The page asks for a view ({ type: 'view' }) when it has received the previous one: at
// most one is in flight. A view is sent as soon as one is wanted and something changed: the
// counts, the last episode, its movement (when a new episode ran) and the record.
//
// Messages in: { type: 'start', module, options ({env, …}: BabblingLab's) },
// { type: 'play' | 'pause' }, { type: 'step', n } (n episodes), { type: 'view' }, and
// { type: 'sound', id, at, f0, seconds, rate } and { type: 'day', id, per } (refused where the
// environment has no sound or no classes).
// Out: { type: 'started', scene }, { type: 'view', executed, episodes, iterations, done, playing,
// episode, movement? (Float64Array, transferred), record, attempts (null but on the vocal tract), ips (executed
// commands per second of stepping over the run so far), stepMs }, { type: 'sound', id, at, class,
// samples (Float32Array, transferred) }, { type: 'day', id, picks }, { type: 'failed', message }
// (with the request's id when a sound or a day was refused: the run goes on).
/* global wasm_bindgen, importScripts */
if (typeof wasm_bindgen === 'undefined') importScripts('../pkg/babble_web.js');

const SLICE_MS = 40; // stepping time per slice while playing

const tu = {
  /** @type {wasm_bindgen.BabblingLab | null} */
  lab: null,
  playing: false,
  pending: 0, // episodes asked by 'step'
  perSlice: 1, // episodes per slice, adapted to SLICE_MS
  failed: false,
  viewWanted: false,
  changed: true,
  sentEpisodes: -1,
  stepMs: 0,
  scheduled: false,
};

const tick = new MessageChannel();
tick.port1.onmessage = () => {
  tu.scheduled = false;
  work();
};

function schedule() {
  if (!tu.scheduled && tu.lab && !tu.failed && (tu.playing || tu.pending > 0) && !tu.lab.isDone()) {
    tu.scheduled = true;
    tick.port2.postMessage(null);
  }
}

function errorMessage(e) {
  return String(e && e.message ? e.message : e);
}

function work() {
  const lab = tu.lab;
  if (!lab || tu.failed) return;
  const n = tu.pending > 0 ? tu.pending : tu.playing ? tu.perSlice : 0;
  if (n > 0 && !lab.isDone()) {
    const t0 = performance.now();
    try {
      const ran = lab.step(Math.min(n, 100000));
      if (tu.pending > 0) tu.pending = 0;
      const ms = performance.now() - t0;
      tu.stepMs += ms;
      // The next slice's size: SLICE_MS at the measured time per episode, changing at most 2× per slice.
      if (ran > 0 && tu.playing) tu.perSlice = Math.max(1, Math.min(2 * tu.perSlice, Math.round((ran * SLICE_MS) / Math.max(ms, 0.1))));
      tu.changed = true;
    } catch (e) {
      tu.failed = true;
      tu.playing = false;
      self.postMessage({ type: 'failed', message: errorMessage(e) });
      return;
    }
    if (lab.isDone()) tu.playing = false;
  }
  sendView();
  schedule();
}

function sendView() {
  const lab = tu.lab;
  if (!tu.viewWanted || !lab || !tu.changed) return;
  try {
    const view = {
      type: 'view',
      executed: lab.executed,
      episodes: lab.episodes,
      iterations: lab.iterations,
      done: lab.isDone(),
      playing: tu.playing,
      episode: lab.episode(),
      record: lab.record(),
      attempts: lab.attempts(),
      ips: tu.stepMs > 0 ? (lab.executed * 1000) / tu.stepMs : null,
      stepMs: tu.stepMs,
    };
    const transfer = [];
    if (lab.episodes !== tu.sentEpisodes) {
      view.movement = lab.movement();
      transfer.push(view.movement.buffer);
      tu.sentEpisodes = lab.episodes;
    }
    tu.viewWanted = false;
    tu.changed = false;
    self.postMessage(view, transfer);
  } catch (e) {
    tu.failed = true;
    self.postMessage({ type: 'failed', message: errorMessage(e) });
  }
}

async function start(m) {
  try {
    await wasm_bindgen({ module_or_path: m.module });
    tu.lab = new wasm_bindgen.BabblingLab(m.options);
    self.postMessage({ type: 'started', scene: tu.lab.scene() });
    return true;
  } catch (e) {
    tu.failed = true;
    self.postMessage({ type: 'failed', message: errorMessage(e) });
    return false;
  }
}

function handle(m) {
  switch (m.type) {
    case 'view':
      tu.viewWanted = true;
      break;
    case 'play':
      tu.playing = true;
      tu.changed = true;
      break;
    case 'pause':
      tu.playing = false;
      tu.changed = true;
      break;
    case 'step':
      if (m.n >= 1) tu.pending += m.n;
      tu.changed = true;
      break;
    case 'sound':
    case 'day':
      answer(m);
      return;
    default:
      break;
  }
  sendView();
  schedule();
}

/** The sound of a production, or the productions of its day; a refusal is the request's own. */
function answer(m) {
  const lab = tu.lab;
  try {
    if (m.type === 'sound') {
      const samples = lab.sound(m.at, m.f0, m.seconds, m.rate);
      self.postMessage({ type: 'sound', id: m.id, at: m.at, class: lab.classOf(m.at), samples }, [samples.buffer]);
    } else {
      self.postMessage({ type: 'day', id: m.id, picks: lab.day(m.per) });
    }
  } catch (e) {
    self.postMessage({ type: 'failed', id: m.id, message: errorMessage(e) });
  }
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
