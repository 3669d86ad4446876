// Sound: the vocal tract's voice through WebAudio. The samples come from the core's
// source–filter synthesizer (Lab.vocalSound, the same as `babble say`), computed in this
// page's wasm instance; nothing is fetched. Three ways to hear the agent:
// - the speaker button (and the key `s`) plays the current articulation (the last motor
//   command of the run, the rest position before the first);
// - clicking the vowel chart plays what the agent would say for that point: the runner's
//   Lab infers the articulation from its sensorimotor model (Lab.inferMotor: the model's
//   inverse, whichever model learns — E[m | s] for the mixture, the inverse the evaluation
//   measures for nn, wnn and lwlr; null, "no sensorimotor model yet", before the first update);
//   a click near a Peterson & Barney vowel takes the vowel's own formants, one near a test
//   goal of the evaluation (a hollow square) the goal;
// - "listen to the babbling" plays one short sound per update of a running vocal tract,
//   the articulation the update ended with, dropping updates while a sound still plays.
// Silent until the user acts: the AudioContext is made (or resumed) inside the first
// click or key press that asks for a sound (the browsers' autoplay rules).
import { $ } from './dom.js';
import { PB_VOWELS, viewGeometry, shownGeometry } from './draw.js';
import { envView } from './state.js';

export const AUDIO_RATE = 16000; // Hz, the core's default (AudioBuffer resamples to the output)
export const AUDIO_F0 = 120; // Hz
export const SAY_SECONDS = 0.5; // the speaker button and the chart
export const BABBLE_SECONDS = 0.15; // one babble per update
const VOWEL_SNAP_PX = 14; // a click this close to a vowel takes the vowel's formants
const TEST_GOAL_SNAP_PX = 8; // … this close to a test goal, the goal

const audio = {
  /** @type {AudioContext | null} */
  ctx: null,
  /** @type {any} the page's state (js/state.js) */
  state: null,
  /** @type {(message: object) => void} sends a message to the runner */
  send: () => {},
  /** @type {Float64Array | null} the current articulation, from the last view */
  motor: null,
  listen: false,
  babbling: false, // a babble is playing
  lastUpdates: -1,
  nextId: 1,
  /** @type {Map<number, {label: string}>} inferences asked of the runner */
  pending: new Map(),
  played: 0, // sounds started
};

/** The AudioContext, made or resumed inside a user gesture (shared with js/babbling.js). */
export function audioContext() {
  if (!audio.ctx) {
    const Ctx = globalThis.AudioContext || globalThis.webkitAudioContext;
    if (!Ctx) throw new Error('this browser has no Web Audio');
    audio.ctx = new Ctx();
  }
  if (audio.ctx.state === 'suspended') audio.ctx.resume();
  return audio.ctx;
}

function showSaid(text) {
  const el = $('say-status');
  if (el) el.textContent = text;
}

/**
 * Plays the articulation `m` for `seconds`; `onEnd` runs when it has finished.
 * @returns {boolean} false if the core refused it (its message is shown)
 */
function playArticulation(m, seconds, onEnd) {
  const { Lab } = audio.state.wasm;
  let samples;
  try {
    samples = Lab.vocalSound(Float64Array.from(m), AUDIO_F0, seconds, AUDIO_RATE);
  } catch (e) {
    showSaid(`no sound: ${e && e.message ? e.message : e}`);
    return false;
  }
  playSamples(samples, onEnd);
  audio.played++;
  return true;
}

/** Plays `samples` (a Float32Array at AUDIO_RATE); `onEnd` runs when they have finished (shared with js/babbling.js). */
export function playSamples(samples, onEnd) {
  const ctx = audioContext();
  const buffer = ctx.createBuffer(1, samples.length, AUDIO_RATE);
  buffer.copyToChannel(samples, 0);
  const source = ctx.createBufferSource();
  source.buffer = buffer;
  source.connect(ctx.destination);
  if (onEnd) source.onended = onEnd;
  source.start();
}

function audioIsVocal() {
  const run = audio.state.run;
  return run && envView(run.env).audible;
}

/**
 * Whether the sensory point s lies in the reachable area (the Fig. 1 estimate the chart
 * outlines, `Lab.reachableRgba`: a cell is reachable when drawn); a point within one cell of
 * the area counts as inside. null before the layer has come.
 * @param {ArrayLike<number>} s
 * @returns {boolean | null}
 */
export function reachableAt(s) {
  const c = audio.state.run.layers;
  const r = c.reachable;
  if (!r || !c.bounds) return null;
  const [lo0, hi0, lo1, hi1] = c.bounds;
  const u = Math.floor(((s[0] - lo0) / (hi0 - lo0)) * r.w);
  const v = Math.floor(((hi1 - s[1]) / (hi1 - lo1)) * r.h);
  for (let dv = -1; dv <= 1; dv++) {
    for (let du = -1; du <= 1; du++) {
      const x = u + du;
      const y = v + dv;
      if (x >= 0 && y >= 0 && x < r.w && y < r.h && r.rgba[(y * r.w + x) * 4 + 3] > 0) return true;
    }
  }
  return false;
}

/**
 * A sensory point as a phonetician reads it: "F1 797 Hz, F2 2377 Hz, nearest vowel /i/",
 * with ", out of reach" when it lies outside the reachable area.
 * @param {ArrayLike<number>} s  normalised (s₀, s₁)
 * @param {boolean} [reach]  say "out of reach" when it is
 */
export function describeSound(s, reach = true) {
  const ax = audio.state.run.layers.axes;
  if (!ax) return '';
  const hz = (i) => Math.round(ax[i].center + ax[i].scale * s[i]);
  let nearest = null;
  for (const [v, f1, f2] of PB_VOWELS) {
    // distance in the normalised sensory space (the one the control error is measured in)
    const d = Math.hypot((f1 - ax[0].center) / ax[0].scale - s[0], (f2 - ax[1].center) / ax[1].scale - s[1]);
    if (!nearest || d < nearest.d) nearest = { v, d };
  }
  const out = reach && reachableAt(s) === false ? ', out of reach' : '';
  // The core's names and units of the axes (Lab.sensoryAxes): F1 797 Hz, F2 2377 Hz.
  const at = [0, 1].map((i) => `${ax[i].label} ${hz(i)} ${ax[i].unit}`.trim()).join(', ');
  return `${at}, nearest vowel /${nearest.v}/${out}`;
}

/** The speaker button and `s`: the current articulation. */
function speakCurrent() {
  if (!audioIsVocal()) return;
  const m = audio.motor || new Float64Array(7);
  const snap = audio.state.run.snap;
  const s = audio.motor && snap && snap.reached ? snap.reached : null;
  if (playArticulation(m, SAY_SECONDS)) {
    showSaid(s ? `the current articulation: ${describeSound(s, false)}` : 'the rest position (no articulation yet)');
  }
}

/** The sensory point (s₀, s₁) under a click on the main view, snapped to a vowel nearby. */
function chartPointAt(event) {
  const run = audio.state.run;
  const c = run.layers;
  if (!c.bounds || !c.axes) return null;
  const canvas = $('view');
  const rect = canvas.getBoundingClientRect();
  const g = shownGeometry(canvas) || viewGeometry(run.env, c.bounds, Math.max(50, Math.round(rect.width)), Math.max(50, Math.round(rect.height)), c.axes);
  const x = event.clientX - rect.left;
  const y = event.clientY - rect.top;
  // X = a s0 + c s1 + e, Y = b s0 + d s1 + f
  const [a, b, cc, d, e, f] = g.m;
  const det = a * d - b * cc;
  const s0 = (d * (x - e) - cc * (y - f)) / det;
  const s1 = (a * (y - f) - b * (x - e)) / det;
  const ax = c.axes;
  let best = null;
  for (const [v, f1, f2] of PB_VOWELS) {
    const p = [(f1 - ax[0].center) / ax[0].scale, (f2 - ax[1].center) / ax[1].scale];
    const px = a * p[0] + cc * p[1] + e;
    const py = b * p[0] + d * p[1] + f;
    const dist = Math.hypot(px - x, py - y);
    if (dist <= VOWEL_SNAP_PX && (!best || dist < best.dist)) best = { dist, s: p, label: `/${v}/` };
  }
  if (best) return best;
  const goals = c.testGoals || [];
  for (let i = 0; i + 1 < goals.length; i += 2) {
    const p = [goals[i], goals[i + 1]];
    const dist = Math.hypot(a * p[0] + cc * p[1] + e - x, b * p[0] + d * p[1] + f - y);
    if (dist <= TEST_GOAL_SNAP_PX && (!best || dist < best.dist)) {
      best = { dist, s: p, label: `test goal ${i / 2 + 1} (${describeSound(p)})` };
    }
  }
  if (best) return best;
  return { s: [s0, s1], label: describeSound([s0, s1]) };
}

function onChartClick(event) {
  if (!audioIsVocal()) return;
  const p = chartPointAt(event);
  if (!p) return;
  audioContext(); // inside the gesture: the answer comes back asynchronously
  const id = audio.nextId++;
  audio.pending.set(id, { label: p.label });
  audio.send({ type: 'infer', id, s: p.s });
  showSaid(`${p.label}: asking the agent…`);
}

/** The runner's answer to an inference: play the articulation the agent would use. */
export function audioOnArticulation(message) {
  const asked = audio.pending.get(message.id);
  if (!asked) return;
  audio.pending.delete(message.id);
  if (message.error) return showSaid(`${asked.label}: ${message.error}`);
  if (!message.result) return showSaid(`${asked.label}: the agent has no sensorimotor model yet (it comes with the first update)`);
  const { m, s } = message.result;
  if (playArticulation(m, SAY_SECONDS)) showSaid(`${asked.label}: the agent says ${describeSound(s, false)}`);
}

/** Each view: keep the current articulation; while listening, one babble per new update. */
export function audioOnView(v) {
  if (v.motor) audio.motor = v.motor;
  const vocal = v.snap && envView(v.snap.env).audible;
  for (const id of ['speak', 'listen']) {
    const el = $(id);
    if (el) el.disabled = !vocal;
  }
  if (!vocal || !v.snap) return;
  const updates = v.snap.updates;
  if (audio.listen && updates > audio.lastUpdates && audio.lastUpdates >= 0 && !audio.babbling && audio.motor) {
    audio.babbling = playArticulation(audio.motor, BABBLE_SECONDS, () => { audio.babbling = false; });
  }
  audio.lastUpdates = updates;
}

/** A new run: no articulation yet, no pending inference. */
export function audioOnReset() {
  audio.motor = null;
  audio.lastUpdates = -1;
  audio.pending.clear();
}

/** What the end-to-end tests read: sounds started, and where a vowel is on the chart (CSS px in #view). */
/** Where the sensory point (s₀, s₁) is on the vocal view, CSS px from its corner (null before the first view). */
function chartPixel(s0, s1) {
  const run = audio.state.run;
  const c = run.layers;
  if (!c.bounds || !c.axes) return null;
  const rect = $('view').getBoundingClientRect();
  const g = shownGeometry($('view')) || viewGeometry(run.env, c.bounds, Math.max(50, Math.round(rect.width)), Math.max(50, Math.round(rect.height)), c.axes);
  return { x: g.m[0] * s0 + g.m[2] * s1 + g.m[4], y: g.m[1] * s0 + g.m[3] * s1 + g.m[5] };
}

export function audioProbe() {
  return {
    played: audio.played,
    context: audio.ctx ? audio.ctx.state : null,
    vowelPixel(name) {
      const c = audio.state.run.layers;
      const v = PB_VOWELS.find((p) => p[0] === name);
      if (!v || !c.axes) return null;
      return chartPixel((v[1] - c.axes[0].center) / c.axes[0].scale, (v[2] - c.axes[1].center) / c.axes[1].scale);
    },
    /** Where (F1, F2) in Hz is on the vocal view, CSS px (null before the first view). */
    hzPixel(f1, f2) {
      const ax = audio.state.run.layers.axes;
      return ax ? chartPixel((f1 - ax[0].center) / ax[0].scale, (f2 - ax[1].center) / ax[1].scale) : null;
    },
    testGoalPixels() {
      const goals = audio.state.run.layers.testGoals || [];
      const out = [];
      for (let i = 0; i + 1 < goals.length; i += 2) out.push(chartPixel(goals[i], goals[i + 1]));
      return out.includes(null) ? null : out;
    },
  };
}

/**
 * Wires the speaker button, the key `s`, the chart and the babbling toggle.
 * @param {any} state  the page's state (js/state.js)
 * @param {(message: object) => void} send  posts a message to the current runner
 */
export function installAudio(state, send) {
  audio.state = state;
  audio.send = send;
  $('speak').addEventListener('click', speakCurrent);
  $('view').addEventListener('click', onChartClick);
  $('listen').addEventListener('change', () => {
    audio.listen = $('listen').checked;
    if (audio.listen) audioContext();
  });
  document.addEventListener('keydown', (e) => {
    const t = /** @type {HTMLElement | null} */ (e.target);
    if (t && (t.tagName === 'INPUT' || t.tagName === 'SELECT' || t.tagName === 'TEXTAREA')) return;
    if (e.key === 's' && !e.ctrlKey && !e.metaKey && !e.altKey) {
      e.preventDefault();
      speakCurrent();
    }
  });
}
