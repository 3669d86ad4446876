// The panel of model babbling (not in the paper of babble): one run of the authors' model
// babbling (Forestier et al., JMLR 2022) on any environment of the core's table that model
// babbling explores (BabblingLab.envs(): the tool-use environment, docs/tool-use.md; the vocal
// tract that can close, docs/vocal-development.md), run in a worker of its own
// (js/tooluse-runner.js, a BabblingLab), opened by a lecture preset (its `babbling` options).
// Every environment gets the record's plots — the episodes per module per window (stacked,
// drawShares of js/playground.js), each module's interest and each object's exploration — drawn
// with the core's looks (labels, colours, groups); what else the panel shows is the
// environment's scene (the core's SceneView, set as attributes of the section that the
// stylesheet reads): the replayed movement (`arm_tools`, js/movement.js), the classes of
// production per window (`timeline`), their sound and "its day" (`audible`), the caregiver's
// vowels and the attempts at them (`vowel_chart`, js/voice.js), the caregiver's control; a
// menu per option of the environment's row (the tool-use environment's distractors). Every
// number is the core's.
import { $, showError, fillTable } from './dom.js';
import { state, looksOf } from './state.js';
import { makeWorker, babbleGlue } from './wasm.js';
import { drawCurves } from './curves.js';
import { drawShares } from './playground.js';
import { drawMovement } from './movement.js';
import { drawVowelChart } from './voice.js';
import { audioContext, playSamples, AUDIO_F0, AUDIO_RATE } from './audio.js';

/** Time steps of the movement shown per animation frame, and frames the last step is held. */
const MB_STEPS_PER_FRAME = 2;
const MB_HOLD_FRAMES = 12;
/** The plots are redrawn at most this often while the run goes (ms). */
const MB_PLOTS_EVERY_MS = 250;
/** Seconds of each production played, the pause between two of "its day", the productions per class. */
const MB_SECONDS = 0.5;
const MB_GAP_S = 0.2;
const MB_DAY_PER_CLASS = 3;
/** The scene's flags the section carries as data attributes (the stylesheet shows their parts). */
const MB_FLAGS = ['arm_tools', 'timeline', 'audible', 'vowel_chart', 'caregiver'];

const mb = {
  open: false,
  playing: false,
  /** @type {Worker | null} */
  runner: null,
  /** @type {null | {env: string, condition: string, iterations: number, seed: number, distractors?: string, imitation?: boolean}} */
  options: null,
  /** the environment's row of BabblingLab.envs() */
  row: null,
  /** @type {Map<string, {name: string, label: string, colour: string, group: string | null}>} */
  looks: new Map(),
  scene: null, // BabblingLab.scene()
  view: null, // the last view received
  record: null,
  attempts: null,
  /** the movement drawn and the next one: {frames: Float64Array, episode} */
  shown: null,
  next: null,
  step: 0,
  hold: 0,
  plotsAt: 0,
  plotsDirty: false,
  failed: null,
  loop: false,
  nextId: 1,
  /** a sound asked of the runner: id → what to do with its samples */
  asked: new Map(),
  /** the day being played: [{class, at}] and the next index */
  day: null,
  dayAt: 0,
  listenWhenDone: false,
  played: [], // {at, class} of every production started, for the tests
  drawn: { frames: 0, timeline: 0, modules: 0, chart: 0 },
};

const mbColour = (name) => (mb.looks.get(name) || {}).colour || '#9a9a9a';
const mbLabel = (name) => (mb.looks.get(name) || {}).label || name;
/** The group `name` is drawn under (one band, one legend entry, no exploration curve), or null. */
const mbGroup = (name) => (mb.looks.get(name) || {}).group || null;
const mbFlags = () => (mb.row ? mb.row.scene : {});

/**
 * The record's choices for the stacked plot, each group of the looks as one band (the tool-use
 * environment's 8 still objects): `{names, counts}`, `counts[w][k]` the episodes of window w that
 * chose group k (the last: random motor babbling).
 */
export function mbGroupChoices(record) {
  const names = [];
  const groups = [];
  const of = record.modules.map((n) => {
    const g = mbGroup(n) || n;
    if (!names.includes(g)) names.push(g);
    if (g !== n && !groups.includes(g)) groups.push(g);
    return g;
  });
  // The groups before random motor babbling, which stays last.
  const order = names.filter((n) => !groups.includes(n) && n !== 'random').concat(groups, names.filter((n) => n === 'random'));
  const counts = record.choices.map((row) => {
    const out = order.map(() => 0);
    row.forEach((c, k) => { out[order.indexOf(of[k])] += c; });
    return out;
  });
  return { names: order, counts };
}

/** Each window's shares of the groups (null for a window without episodes). */
export function mbWindowShares(choices) {
  return choices.counts.map((r) => {
    const sum = r.reduce((a, b) => a + b, 0);
    return sum ? r.map((c) => c / sum) : null;
  });
}

function mbStopRunner() {
  if (mb.runner) mb.runner.terminate();
  mb.runner = null;
  mb.asked.clear();
  mb.day = null;
}

/** The section shows the parts of the environment's scene (its flags as data attributes), its prose (data-env) and a menu per option of its row. */
function mbShowScene(row) {
  const el = $('babbling');
  el.dataset.env = row.name;
  for (const f of MB_FLAGS) el.toggleAttribute(`data-${f.replace('_', '-')}`, Boolean(row.scene[f]));
  $('mb-title').textContent = row.label;
  $('mb-options').replaceChildren(...row.options.map((o) => {
    const menu = document.createElement('select');
    menu.id = `mb-${o.key}`;
    menu.title = o.help;
    menu.replaceChildren(...o.names.map((n) => new Option(n, n)));
    menu.addEventListener('change', mbRestart);
    const label = document.createElement('label');
    label.append(`${o.label} `, menu);
    return label;
  }));
}

/**
 * Opens the panel on a new run of the preset `p` (its `babbling` options {env, condition,
 * iterations, and the environment's options and imitation where it has them}, its `note`, shown
 * above the plots) from `seed`, and scrolls to it; `listen`: play its day once the run is done
 * (?play=1, where the environment is audible).
 * @param {import('./presets.js').Preset} p
 * @param {number} seed
 * @param {boolean} [listen]
 */
export function openBabbling(p, seed, listen = false) {
  const options = Object.assign({ seed }, p.babbling);
  const row = babbleGlue().BabblingLab.envs().find((e) => e.name === options.env);
  if (!row) {
    showError('mb-error', `No environment of model babbling is called ${options.env}.`);
    return;
  }
  Object.assign(mb, { open: true, row, looks: looksOf(row.name), listenWhenDone: listen });
  mbShowScene(row);
  $('babbling').hidden = false;
  $('mb-note').textContent = p.note;
  mbFillControls(options);
  mbStartRun(options);
  if (!mb.loop) {
    mb.loop = true;
    requestAnimationFrame(mbFrame);
  }
  $('babbling').scrollIntoView({ block: 'start' });
}

/** Closes the panel and stops its run. */
export function closeBabbling() {
  if (!mb.open) return;
  mbStopRunner();
  mb.open = false;
  mb.playing = false;
  $('babbling').hidden = true;
}

function mbFillControls(o) {
  $('mb-condition').value = o.condition;
  for (const opt of mb.row.options) $(`mb-${opt.key}`).value = o[opt.key] !== undefined ? o[opt.key] : opt.default;
  if (o.imitation !== undefined) $('mb-imitation').checked = o.imitation;
  $('mb-iterations').value = String(o.iterations);
  $('mb-seed').value = String(o.seed);
}

/** The controls' options (the environment's own where its scene has them), or null (and the message shown) when one is refused. */
function mbReadControls() {
  const iterations = $('mb-iterations').value.trim();
  const seed = $('mb-seed').value.trim();
  const max = Number($('mb-iterations').max) || 200000;
  if (!/^\d+$/.test(iterations) || !(Number(iterations) >= 1 && Number(iterations) <= max)) {
    showError('mb-error', `Iterations: a whole number between 1 and ${max.toLocaleString('en')}.`);
    return null;
  }
  if (!/^\d+$/.test(seed) || Number(seed) > Number.MAX_SAFE_INTEGER) {
    showError('mb-error', 'Seed: a whole number ≥ 0.');
    return null;
  }
  const o = { env: mb.row.name, condition: $('mb-condition').value, iterations: Number(iterations), seed: Number(seed) };
  for (const opt of mb.row.options) o[opt.key] = $(`mb-${opt.key}`).value;
  if (mbFlags().caregiver) o.imitation = $('mb-imitation').checked;
  return o;
}

function mbStartRun(options) {
  mbStopRunner();
  showError('mb-error', '');
  $('mb-said').textContent = '';
  Object.assign(mb, { options, scene: null, view: null, record: null, attempts: null, shown: null, next: null, step: 0, hold: 0, failed: null, plotsDirty: true });
  const w = makeWorker('tooluse-runner');
  mb.runner = w;
  w.onmessage = (event) => { if (mb.runner === w) mbOnMessage(event.data); };
  w.onerror = (event) => {
    event.preventDefault();
    if (mb.runner === w) mbFailed(event.message || 'the worker failed');
  };
  w.postMessage({ type: 'start', module: state.wasm.module, options });
  w.postMessage({ type: 'view' });
  mbSetPlaying(true);
}

function mbFailed(message) {
  mb.failed = message;
  mbSetPlaying(false);
  showError('mb-error', `The run stopped: ${message}`);
}

function mbOnView(m) {
  mb.runner.postMessage({ type: 'view' });
  mb.view = m;
  mb.record = m.record;
  if (m.attempts) mb.attempts = m.attempts;
  if (m.movement && m.movement.length) mb.next = { frames: m.movement, episode: m.episode };
  mb.plotsDirty = true;
  if (m.done && mb.playing) mbSetPlaying(false);
  if (m.done && mb.listenWhenDone) {
    mb.listenWhenDone = false;
    mbListenDay();
  }
  mbShowStatus();
}

function mbOnMessage(m) {
  if (m.type === 'started') {
    mb.scene = m.scene;
  } else if (m.type === 'failed') {
    if (m.id !== undefined) {
      mb.asked.delete(m.id);
      $('mb-said').textContent = `no sound: ${m.message}`;
    } else mbFailed(m.message);
  } else if (m.type === 'view') {
    mbOnView(m);
  } else if (m.type === 'sound') {
    const then = mb.asked.get(m.id);
    mb.asked.delete(m.id);
    if (then) then(m.samples, m.class);
  } else if (m.type === 'day') {
    mb.day = m.picks;
    mb.dayAt = 0;
    mbNextOfDay();
  }
}

/** Play (true) or pause (false) the run. */
function mbSetPlaying(on) {
  if (on && mb.view && mb.view.done) on = false;
  mb.playing = on;
  if (mb.runner) mb.runner.postMessage({ type: on ? 'play' : 'pause' });
  $('mb-play').textContent = on ? 'Pause' : 'Play';
  $('mb-play').setAttribute('aria-pressed', on ? 'true' : 'false');
}

function mbShowStatus() {
  const v = mb.view;
  if (!v) return;
  const parts = [`${v.executed.toLocaleString('en')} of ${v.iterations.toLocaleString('en')} iterations`, `${v.episodes.toLocaleString('en')} episodes`];
  const err = v.record.imitation_error;
  if (err && err.length) parts.push(`imitation error ${err[err.length - 1].toFixed(3)}`);
  if (v.ips) parts.push(`${Math.round(v.ips).toLocaleString('en')} it/s`);
  if (v.done) parts.push('done');
  $('mb-status').textContent = parts.join(' · ');
  const e = v.episode;
  const points = mb.scene ? mb.scene.points : 1;
  $('mb-episode').textContent = !e ? '' : e.module === null
    ? 'The last episode: random motor babbling (one command), drawn here.'
    : `The last episode: a goal for ${mbLabel(e.name)} (its crosses: where the goal puts it at the ${points} observed steps; the large one, at the last), ${e.commands} commands; the last one is drawn here.`;
}

/** Asks the runner for production `at`'s sound and plays it; `onEnd` runs when it has finished. */
function mbPlay(at, onEnd) {
  if (!mb.runner) return;
  try {
    audioContext();
  } catch (e) {
    $('mb-said').textContent = `no sound: ${e.message}`;
    return;
  }
  const id = mb.nextId++;
  mb.asked.set(id, (samples, cls) => {
    playSamples(samples, onEnd);
    const classes = mb.scene && mb.scene.classes ? mb.scene.classes : [];
    mb.played.push({ at, class: cls });
    $('mb-said').textContent = `Playing production ${at.toLocaleString('en')} (${classes[cls] || 'its class unknown'}).`;
  });
  mb.runner.postMessage({ type: 'sound', id, at, f0: AUDIO_F0, seconds: MB_SECONDS, rate: AUDIO_RATE });
}

/** "Listen to its day": a few productions of each class, in developmental order. */
function mbListenDay() {
  if (!mb.runner || !mb.view || !mb.view.executed) {
    $('mb-said').textContent = 'Nothing produced yet: play the run first.';
    return;
  }
  try {
    audioContext();
  } catch (e) {
    $('mb-said').textContent = `no sound: ${e.message}`;
    return;
  }
  mb.runner.postMessage({ type: 'day', id: mb.nextId++, per: MB_DAY_PER_CLASS });
}

function mbNextOfDay() {
  if (!mb.day || mb.dayAt >= mb.day.length) {
    mb.day = null;
    return;
  }
  const { at } = mb.day[mb.dayAt++];
  mbPlay(at, () => setTimeout(mbNextOfDay, MB_GAP_S * 1000));
}

/** The clock: the movement animated (where the scene replays one), the plots redrawn when the record changed. */
function mbFrame(now) {
  if (!mb.open) {
    mb.loop = false;
    return;
  }
  if (mbFlags().arm_tools) {
    mbAdvance();
    if (mb.shown && mb.scene) {
      drawMovement($('mb-scene'), mb.scene, mb.shown.frames, mb.step, mb.shown.episode, { colour: mbColour, group: mbGroup });
      mb.drawn.frames++;
    }
  }
  if (mb.plotsDirty && mb.record && (now - mb.plotsAt > MB_PLOTS_EVERY_MS || !mb.playing)) {
    mb.plotsAt = now;
    mb.plotsDirty = false;
    mbDrawPlots();
  }
  requestAnimationFrame(mbFrame);
}

/** The animation's step: the movement shown goes on; at its end (held a moment) the newest one starts, or it starts again. */
function mbAdvance() {
  if (!mb.shown) {
    if (!mb.next) return;
    mb.shown = mb.next;
    mb.next = null;
    mb.step = 0;
    return;
  }
  const steps = mb.scene ? mb.scene.steps : 50;
  if (mb.step < steps - 1) {
    mb.step = Math.min(steps - 1, mb.step + MB_STEPS_PER_FRAME);
  } else if (++mb.hold > MB_HOLD_FRAMES) {
    mb.hold = 0;
    mb.step = 0;
    if (mb.next) {
      mb.shown = mb.next;
      mb.next = null;
    }
  }
}

/** Each module's interest (the grouped ones last, one legend entry per group) and each object's exploration (but the grouped ones'). */
function mbDrawProgress(r, x, xmax, xlabel) {
  const learning = r.modules.slice(0, -1).map((name, k) => [name, k]);
  const ordered = learning.filter(([n]) => !mbGroup(n)).concat(learning.filter(([n]) => mbGroup(n)));
  const shown = new Set();
  const interests = ordered.map(([name, k]) => {
    const g = mbGroup(name);
    const text = !g ? mbLabel(name) : shown.has(g) ? '' : mbLabel(g);
    if (g) shown.add(g);
    return { label: text, color: mbColour(g || name), x, y: r.interests.map((row) => row[k]) };
  });
  drawCurves($('mb-interest'), interests, { xmax, xlabel, ylabel: 'interest |p̄|' });
  const moving = r.objects.map((name, k) => [name, k]).filter(([name]) => !mbGroup(name));
  drawCurves($('mb-coverage'), moving.map(([name, k]) => ({ label: mbLabel(name), color: mbColour(name), x, y: r.coverage.map((row) => row[k]) })), { xmax, xlabel, ylabel: 'exploration (share of cells)' });
  const last = r.coverage[r.coverage.length - 1] || [];
  const pct = (v) => `${(100 * v).toFixed(v < 0.01 ? 3 : 2)} %`;
  fillTable($('mb-table'), `Exploration at ${r.executed.toLocaleString('en')} iterations: the share of the cells of its grid that each object's last position has reached`,
    moving.map(([name, k]) => [mbLabel(name), pct(last[k] || 0)]), true);
}

/** The record's plots, and the scene's timeline and chart where it has them. */
function mbDrawPlots() {
  const r = mb.record;
  const sc = mb.scene;
  if (!r || !sc) return;
  // The x axes in thousands of iterations (short tick labels).
  const every = sc.record_every;
  const windows = Math.ceil(sc.iterations / every);
  const xlabel = 'iterations (thousands of executed commands)';
  const opts = { colour: mbColour, label: mbLabel, xper: every / 1000, xlabel, uniform: false };
  drawShares($('mb-shares'), mbGroupChoices(r), windows, opts);
  mb.drawn.modules++;
  if (mbFlags().timeline && r.stages) {
    drawShares($('mb-timeline'), { names: r.stages.names, counts: r.stages.shares }, windows, opts);
    mb.drawn.timeline++;
  }
  if (mbFlags().vowel_chart) {
    drawVowelChart($('mb-chart'), sc.caregiver || [], mb.attempts || [], mbColour('imitation'));
    mb.drawn.chart++;
  }
  mbDrawProgress(r, r.checkpoints.map((c) => c / 1000), sc.iterations / 1000, xlabel);
}

/** A click on the timeline plays the production made at that moment. */
function mbOnTimelineClick(event) {
  if (!mbFlags().audible || !mb.view || !mb.view.executed) return;
  const rect = event.currentTarget.getBoundingClientRect();
  const per = mb.scene ? mb.scene.record_every : 1000;
  const total = Math.max(mb.view.iterations, mb.view.executed);
  // The plot's box: drawShares leaves 62 px on the left and 14 on the right.
  const f = (event.clientX - rect.left - 62) / Math.max(1, rect.width - 76);
  mbPlay(Math.max(0, Math.min(mb.view.executed - 1, Math.round(f * Math.ceil(total / per) * per))));
}

/** A new run with the controls' options (none when one is refused). */
function mbRestart() {
  const o = mb.row && mbReadControls();
  if (o) mbStartRun(o);
}

/** Wires the panel's controls (the menus from the core's names). */
export function installBabbling() {
  const B = babbleGlue().BabblingLab;
  $('mb-condition').replaceChildren(...B.conditions().map((n) => new Option(n, n)));
  $('mb-iterations').max = String(B.maxIterations());
  $('mb-play').addEventListener('click', () => mbSetPlaying(!mb.playing));
  $('mb-close').addEventListener('click', closeBabbling);
  $('mb-listen').addEventListener('click', mbListenDay);
  $('mb-reset').addEventListener('click', mbRestart);
  for (const id of ['mb-condition', 'mb-imitation', 'mb-iterations', 'mb-seed']) $(id).addEventListener('change', mbRestart);
  $('mb-timeline').addEventListener('click', mbOnTimelineClick);
}

/** Every plot of the panel drawn again (a new size or projector mode). */
export function redrawBabbling() {
  if (mb.open) mb.plotsDirty = true;
}

/** What the tests read: the run's counts, the shares as drawn, the interests and exploration, the classes, the sounds played. */
export function babblingProbe() {
  const r = mb.record;
  const grouped = r ? mbGroupChoices(r) : null;
  return {
    open: mb.open,
    env: mb.row ? mb.row.name : null,
    playing: mb.playing,
    failed: mb.failed,
    options: mb.options ? Object.assign({}, mb.options) : null,
    executed: mb.view ? mb.view.executed : 0,
    episodes: mb.view ? mb.view.episodes : 0,
    done: mb.view ? mb.view.done : false,
    ips: mb.view ? mb.view.ips : null,
    modules: r ? r.modules.slice() : [],
    objects: r ? r.objects.slice() : [],
    groups: grouped ? grouped.names : [],
    windowShares: grouped ? mbWindowShares(grouped) : [],
    interests: r ? r.interests.map((row) => row.slice()) : [],
    coverage: r && r.coverage.length ? r.coverage[r.coverage.length - 1].slice() : [],
    checkpoints: r ? r.checkpoints.slice() : [],
    classes: r && r.stages ? r.stages.names.slice() : [],
    shares: r && r.stages ? r.stages.shares.map((row) => row.slice()) : [],
    imitationError: r && r.imitation_error ? r.imitation_error.slice() : [],
    attempts: mb.attempts ? mb.attempts.length : 0,
    played: mb.played.map((p) => Object.assign({}, p)),
    drawn: Object.assign({}, mb.drawn),
    movementSteps: mb.shown && mb.scene ? mb.shown.frames.length / mb.scene.stride : 0,
  };
}
