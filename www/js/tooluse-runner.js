// The tool-use scene's run (js/tooluse.js): owns one ToolUseLab (the authors' model babbling
// on the Arm-Tool-Toy environment, docs/tool-use.md) off the main thread. A classic worker:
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
// Messages in: { type: 'start', module, options }, { type: 'play' | 'pause' }, { type: 'step', n }
// (n episodes), { type: 'view' }.
// Out: { type: 'started', scene }, { type: 'view', executed, episodes, iterations, done, playing,
// episode, movement? (Float64Array, transferred), record, ips (executed commands per second of
// stepping over the run so far), stepMs }, { type: 'failed', message }.
/* global wasm_bindgen, importScripts */
if (typeof wasm_bindgen === 'undefined') importScripts('../pkg/babble_web.js');

const SLICE_MS = 40; // stepping time per slice while playing

const tu = {
  /** @type {wasm_bindgen.ToolUseLab | null} */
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
    tu.lab = new wasm_bindgen.ToolUseLab(m.options);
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
