// The vocal-development scene (docs/vocal-development.md; not in the paper of babble: what its
// last sentence says its authors did next): model babbling on the vocal tract that can be silent
// and can close, with a caregiver whose vowels are one more module, run in a worker
// (js/tooluse-runner.js with a BabblingLab). It shows the run's timeline — the share of each class
// of production (silent, unarticulated, articulated) per window, and the goals per module with
// imitation among them — where a click plays what the agent produced at that moment, a "listen
// to its day" control that plays a few productions of each class in order, and the vowel chart
// with the caregiver's vowels and what the agent says for each now. Every number is the core's.
import { $, showError } from './dom.js';
import { state, looksOf } from './state.js';
import { makeWorker, babbleGlue } from './wasm.js';
import { fitCanvas } from './canvas.js';
import { drawShares } from './playground.js';
import { audioContext, playSamples, AUDIO_F0, AUDIO_RATE } from './audio.js';

/** The looks (label, colour) of the classes and the modules, by name: the core's (`looksOf`). */
let VD_LOOKS = new Map();
/** Seconds of each production played, the pause between two in "its day", the productions per class. */
const VD_SECONDS = 0.5;
const VD_GAP_S = 0.2;
const VD_DAY_PER_CLASS = 3;
const VD_PLOTS_EVERY_MS = 250;
/** The vowel chart's box (Hz): F2 from 2600 down to 600 left to right, F1 from 200 down to 900. */
const VD_F2 = [2600, 600];
const VD_F1 = [200, 900];

const vd = {
  open: false,
  playing: false,
  /** @type {Worker | null} */
  runner: null,
  options: null,
  scene: null,
  view: null,
  record: null,
  attempts: null,
  failed: null,
  plotsAt: 0,
  plotsDirty: false,
  loop: false,
  nextId: 1,
  /** a sound asked of the runner: id → what to do with its samples */
  asked: new Map(),
  /** the day being played: [{class, at}] and the next index */
  day: null,
  dayAt: 0,
  listenWhenDone: false,
  played: [], // {at, class} of every production started, for the tests
  drawn: { timeline: 0, modules: 0, chart: 0 },
};

const vdColour = (name) => (VD_LOOKS.get(name) || {}).colour || '#9a9a9a';
const vdLabel = (name) => (VD_LOOKS.get(name) || {}).label || name;

function vdStopRunner() {
  if (vd.runner) vd.runner.terminate();
  vd.runner = null;
  vd.asked.clear();
  vd.day = null;
}

/** Opens the scene with a preset's run (`p.vocaldev`) from `seed`; `listen`: play its day once it is done (?play=1). */
export function openVocalDev(p, seed, listen = false) {
  const options = Object.assign({ seed }, p.vocaldev);
  VD_LOOKS = looksOf(options.env);
  vd.open = true;
  $('vocaldev').hidden = false;
  $('vd-note').textContent = p.note;
  vdFillControls(options);
  vd.listenWhenDone = listen;
  vdStartRun(options);
  if (!vd.loop) {
    vd.loop = true;
    requestAnimationFrame(vdFrame);
  }
  $('vocaldev').scrollIntoView({ block: 'start' });
}

/** Closes the scene and stops its run. */
export function closeVocalDev() {
  vd.open = false;
  vdStopRunner();
  const el = $('vocaldev');
  if (el) el.hidden = true;
}

function vdFillControls(o) {
  $('vd-condition').value = o.condition;
  $('vd-imitation').checked = o.imitation;
  $('vd-iterations').value = String(o.iterations);
  $('vd-seed').value = String(o.seed);
}

/** The controls' options, or null (and the message shown) when one is refused. */
function vdReadControls() {
  const iterations = $('vd-iterations').value.trim();
  const seed = $('vd-seed').value.trim();
  if (!/^\d+$/.test(iterations) || !(Number(iterations) >= 1 && Number(iterations) <= 200000)) {
    showError('vd-error', 'Iterations: a whole number between 1 and 200,000.');
    return null;
  }
  if (!/^\d+$/.test(seed) || Number(seed) > Number.MAX_SAFE_INTEGER) {
    showError('vd-error', 'Seed: a whole number ≥ 0.');
    return null;
  }
  return { env: vd.options.env, condition: $('vd-condition').value, imitation: $('vd-imitation').checked, iterations: Number(iterations), seed: Number(seed) };
}

function vdStartRun(options) {
  vdStopRunner();
  showError('vd-error', '');
  Object.assign(vd, { options, scene: null, view: null, record: null, attempts: null, failed: null, plotsDirty: true });
  const w = makeWorker('tooluse-runner');
  vd.runner = w;
  w.onmessage = (event) => { if (vd.runner === w) vdOnMessage(event.data); };
  w.onerror = (event) => {
    event.preventDefault();
    if (vd.runner === w) vdFailed(event.message || 'the worker failed');
  };
  w.postMessage({ type: 'start', module: state.wasm.module, options });
  w.postMessage({ type: 'view' });
  vdSetPlaying(true);
}

function vdFailed(message) {
  vd.failed = message;
  vdSetPlaying(false);
  showError('vd-error', `The run stopped: ${message}`);
}

function vdOnMessage(m) {
  if (m.type === 'started') {
    vd.scene = m.scene;
  } else if (m.type === 'failed') {
    if (m.id !== undefined) {
      vd.asked.delete(m.id);
      $('vd-said').textContent = `no sound: ${m.message}`;
    } else vdFailed(m.message);
  } else if (m.type === 'view') {
    vd.runner.postMessage({ type: 'view' });
    vd.view = m;
    vd.record = m.record;
    if (m.attempts) vd.attempts = m.attempts;
    vd.plotsDirty = true;
    if (m.done && vd.playing) vdSetPlaying(false);
    if (m.done && vd.listenWhenDone) {
      vd.listenWhenDone = false;
      vdListenDay();
    }
    vdShowStatus();
  } else if (m.type === 'sound') {
    const then = vd.asked.get(m.id);
    vd.asked.delete(m.id);
    if (then) then(m.samples, m.class);
  } else if (m.type === 'day') {
    vd.day = m.picks;
    vd.dayAt = 0;
    vdNextOfDay();
  }
}

function vdSetPlaying(on) {
  if (on && vd.view && vd.view.done) on = false;
  vd.playing = on;
  if (vd.runner) vd.runner.postMessage({ type: on ? 'play' : 'pause' });
  $('vd-play').textContent = on ? 'Pause' : 'Play';
  $('vd-play').setAttribute('aria-pressed', on ? 'true' : 'false');
}

function vdShowStatus() {
  const v = vd.view;
  if (!v) return;
  const parts = [`${v.executed.toLocaleString('en')} of ${v.iterations.toLocaleString('en')} iterations`];
  const err = v.record.imitation_error;
  if (err && err.length) parts.push(`imitation error ${err[err.length - 1].toFixed(3)}`);
  if (v.ips) parts.push(`${Math.round(v.ips).toLocaleString('en')} it/s`);
  if (v.done) parts.push('done');
  $('vd-status').textContent = parts.join(' · ');
}

/** Asks the runner for production `at`'s sound and plays it; `onEnd` runs when it has finished. */
function vdPlay(at, onEnd) {
  if (!vd.runner) return;
  try {
    audioContext();
  } catch (e) {
    $('vd-said').textContent = `no sound: ${e.message}`;
    return;
  }
  const id = vd.nextId++;
  vd.asked.set(id, (samples, cls) => {
    playSamples(samples, onEnd);
    const classes = vd.scene ? vd.scene.classes : [];
    vd.played.push({ at, class: cls });
    $('vd-said').textContent = `Playing production ${at.toLocaleString('en')} (${classes[cls] || 'its class unknown'}).`;
  });
  vd.runner.postMessage({ type: 'sound', id, at, f0: AUDIO_F0, seconds: VD_SECONDS, rate: AUDIO_RATE });
}

/** "Listen to its day": a few productions of each class, in developmental order. */
function vdListenDay() {
  if (!vd.runner || !vd.view || !vd.view.executed) {
    $('vd-said').textContent = 'Nothing produced yet: play the run first.';
    return;
  }
  try {
    audioContext();
  } catch (e) {
    $('vd-said').textContent = `no sound: ${e.message}`;
    return;
  }
  vd.runner.postMessage({ type: 'day', id: vd.nextId++, per: VD_DAY_PER_CLASS });
}

function vdNextOfDay() {
  if (!vd.day || vd.dayAt >= vd.day.length) {
    vd.day = null;
    return;
  }
  const { at } = vd.day[vd.dayAt++];
  vdPlay(at, () => setTimeout(vdNextOfDay, VD_GAP_S * 1000));
}

function vdFrame(now) {
  if (!vd.open) {
    vd.loop = false;
    return;
  }
  if (vd.plotsDirty && vd.record && (now - vd.plotsAt > VD_PLOTS_EVERY_MS || !vd.playing)) {
    vd.plotsAt = now;
    vd.plotsDirty = false;
    vdDrawPlots();
  }
  requestAnimationFrame(vdFrame);
}

function vdDrawPlots() {
  const r = vd.record;
  const per = vd.scene ? vd.scene.record_every : 1000;
  const total = vd.view ? vd.view.iterations / per : r.checkpoints.length;
  const opts = { colour: vdColour, label: vdLabel, xper: per, xlabel: 'iterations (executed commands)', uniform: false };
  if (r.stages) {
    drawShares($('vd-timeline'), { names: r.stages.names, counts: r.stages.shares }, total, opts);
    vd.drawn.timeline++;
  }
  drawShares($('vd-modules'), { names: r.modules, counts: r.choices }, total, Object.assign({}, opts, { uniform: true }));
  vd.drawn.modules++;
  vdDrawChart($('vd-chart'));
}

/** The vowel chart: F2 left to right (high to low), F1 top to bottom; the caregiver's vowels and what the agent says for each. */
function vdDrawChart(canvas) {
  const { ctx, w, h } = fitCanvas(canvas);
  ctx.fillStyle = '#fff';
  ctx.fillRect(0, 0, w, h);
  const m = 36;
  const X = (f2) => m + ((f2 - VD_F2[0]) / (VD_F2[1] - VD_F2[0])) * (w - 2 * m);
  const Y = (f1) => m / 2 + ((f1 - VD_F1[0]) / (VD_F1[1] - VD_F1[0])) * (h - 1.5 * m);
  ctx.strokeStyle = '#555';
  ctx.strokeRect(m, m / 2, w - 2 * m, h - 1.5 * m);
  ctx.fillStyle = '#333';
  ctx.font = '12px sans-serif';
  ctx.textAlign = 'center';
  ctx.fillText('F2 (Hz)', w / 2, h - 6);
  for (const f2 of [2500, 2000, 1500, 1000]) ctx.fillText(String(f2), X(f2), h - m + 14);
  ctx.textAlign = 'right';
  for (const f1 of [300, 500, 700, 900]) ctx.fillText(String(f1), m - 4, Y(f1) + 4);
  const vowels = vd.scene ? vd.scene.caregiver : [];
  (vd.attempts || []).forEach((a, i) => {
    const v = vowels[i];
    if (!v) return;
    ctx.strokeStyle = vdColour('imitation');
    ctx.fillStyle = vdColour('imitation');
    for (const p of a.reached_hz) {
      if (!p) continue;
      ctx.beginPath();
      ctx.moveTo(X(v.f2), Y(v.f1));
      ctx.lineTo(X(p[1]), Y(p[0]));
      ctx.stroke();
      ctx.beginPath();
      ctx.arc(X(p[1]), Y(p[0]), 3, 0, 2 * Math.PI);
      ctx.fill();
    }
  });
  ctx.textAlign = 'left';
  for (const v of vowels) {
    ctx.strokeStyle = '#111';
    ctx.beginPath();
    ctx.arc(X(v.f2), Y(v.f1), 6, 0, 2 * Math.PI);
    ctx.stroke();
    ctx.fillStyle = '#111';
    ctx.fillText(v.ipa, X(v.f2) + 8, Y(v.f1) - 6);
  }
  vd.drawn.chart++;
}

/** The controls' listeners (once). */
export function installVocalDev() {
  const conditions = babbleGlue().BabblingLab.conditions();
  $('vd-condition').replaceChildren(...conditions.map((c) => new Option(c, c)));
  $('vd-play').addEventListener('click', () => vdSetPlaying(!vd.playing));
  $('vd-close').addEventListener('click', closeVocalDev);
  $('vd-listen').addEventListener('click', vdListenDay);
  const restart = () => {
    const o = vdReadControls();
    if (o) vdStartRun(o);
  };
  $('vd-reset').addEventListener('click', restart);
  for (const id of ['vd-condition', 'vd-imitation', 'vd-iterations', 'vd-seed']) $(id).addEventListener('change', restart);
  $('vd-timeline').addEventListener('click', (event) => {
    if (!vd.view || !vd.view.executed) return;
    const rect = event.currentTarget.getBoundingClientRect();
    const per = vd.scene ? vd.scene.record_every : 1000;
    const total = Math.max(vd.view.iterations, vd.view.executed);
    // The plot's box: drawShares leaves 62 px on the left and 14 on the right.
    const f = (event.clientX - rect.left - 62) / Math.max(1, rect.width - 76);
    const at = Math.max(0, Math.min(vd.view.executed - 1, Math.round(f * Math.ceil(total / per) * per)));
    vdPlay(at);
  });
}

/** Every plot drawn again (a new size). */
export function redrawVocalDev() {
  if (vd.open) vd.plotsDirty = true;
}

/** What the tests read. */
export function vocalDevProbe() {
  const r = vd.record;
  return {
    open: vd.open,
    playing: vd.playing,
    failed: vd.failed,
    options: vd.options ? Object.assign({}, vd.options) : null,
    executed: vd.view ? vd.view.executed : 0,
    done: vd.view ? vd.view.done : false,
    classes: r && r.stages ? r.stages.names.slice() : [],
    shares: r && r.stages ? r.stages.shares.map((row) => row.slice()) : [],
    modules: r ? r.modules.slice() : [],
    imitationError: r && r.imitation_error ? r.imitation_error.slice() : [],
    attempts: vd.attempts ? vd.attempts.length : 0,
    played: vd.played.map((p) => Object.assign({}, p)),
    drawn: Object.assign({}, vd.drawn),
  };
}
