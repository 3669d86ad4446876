// The tool-use scene (docs/tool-use.md; not in the paper of babble): the Arm-Tool-Toy
// environment of Forestier, Portelas, Mollard & Oudeyer (JMLR 2022) — an arm with a gripper,
// two sticks it can grasp, a toy each stick can reach, a cat and a dog that wander at random,
// objects out of every reach — explored by the authors' model babbling, run in a worker of its
// own (js/tooluse-runner.js, a BabblingLab). It animates the last movement the agent made, as the
// agent saw it, and plots the record: the share of the episodes each module was chosen for per
// window (stacked, drawShares of js/playground.js), each module's interest and each object's
// exploration over the iterations. Only display tuMapping happens here: the numbers are the core's.
import { $, showError, fillTable } from './dom.js';
import { state, looksOf } from './state.js';
import { makeWorker, babbleGlue } from './wasm.js';
import { fitCanvas, tracePath, fillDisc } from './canvas.js';
import { drawCurves } from './curves.js';
import { drawShares } from './playground.js';

/** The looks (label, colour, group) of the open run's environment and of model babbling's own
 * choices, by name: the core's (`BabblingLab.envs()[i].looks`, `BabblingLab.choiceLooks()`). */
let TU_LOOKS = new Map();
const TU_ARM = '#ff5c5c';
/** Time steps of the movement shown per animation tuFrame, and frames the last step is held. */
const TU_STEPS_PER_FRAME = 2;
const TU_HOLD_FRAMES = 12;
/** The plots are redrawn at most this often while the run goes (ms). */
const TU_PLOTS_EVERY_MS = 250;
/** The scene's box in the environment's coordinates: x from −1.5 to 1.5, y from −1.5 to 1.7. */
const TU_BOX = [-1.5, 1.5, -1.5, 1.7];

const tu = {
  open: false,
  playing: false,
  /** @type {Worker | null} */
  runner: null,
  /** @type {null | {env: string, condition: string, distractors: string, iterations: number, seed: number}} */
  options: null,
  scene: null,
  view: null, // the last view received
  record: null,
  /** the movement drawn and the next one: {frames: Float64Array, episode} */
  shown: null,
  next: null,
  step: 0,
  hold: 0,
  plotsAt: 0,
  plotsDirty: false,
  drawnFrames: 0, // scene frames drawn (for the tests)
  failed: null,
  loop: false,
};

const tuColour = (name) => (TU_LOOKS.get(name) || {}).colour || '#9a9a9a';
const tuLabel = (name) => (TU_LOOKS.get(name) || {}).label || name;
/** The group `name` is drawn under (one band, one legend entry, no exploration curve), or null. */
const tuGroup = (name) => (TU_LOOKS.get(name) || {}).group || null;

/**
 * The record's choices for the stacked plot, each group of the core's looks as one band (the 8
 * still objects): `{names, counts}`, `counts[w][k]` the episodes of window w that chose group k
 * (the last: random motor babbling).
 */
export function tuGroupChoices(record) {
  const names = [];
  const groups = [];
  const of = record.modules.map((n) => {
    const g = tuGroup(n) || n;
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
export function tuWindowShares(choices) {
  return choices.counts.map((r) => {
    const sum = r.reduce((a, b) => a + b, 0);
    return sum ? r.map((c) => c / sum) : null;
  });
}

function tuStopRunner() {
  if (tu.runner) tu.runner.terminate();
  tu.runner = null;
}

/**
 * Opens the scene on a new run of the preset `p` (its `tooluse` options {env, condition, distractors,
 * iterations}, its `note`, shown above the plots) from `seed`, and scrolls to it.
 * @param {import('./presets.js').Preset} p
 * @param {number} seed
 */
export function openToolUse(p, seed) {
  const options = Object.assign({ seed }, p.tooluse);
  TU_LOOKS = looksOf(options.env);
  tu.open = true;
  $('tooluse').hidden = false;
  $('tu-note').textContent = p.note;
  tuFillControls(options);
  tuStartRun(options);
  if (!tu.loop) {
    tu.loop = true;
    requestAnimationFrame(tuFrame);
  }
  $('tooluse').scrollIntoView({ block: 'start' });
}

function tuFillControls(o) {
  $('tu-condition').value = o.condition;
  $('tu-distractors').value = o.distractors;
  $('tu-iterations').value = String(o.iterations);
  $('tu-seed').value = String(o.seed);
}

/** The controls' options, or null (and the message shown) when one is refused. */
function tuReadControls() {
  const iterations = $('tu-iterations').value.trim();
  const seed = $('tu-seed').value.trim();
  const max = Number($('tu-iterations').max) || 200000;
  if (!/^\d+$/.test(iterations) || !(Number(iterations) >= 1 && Number(iterations) <= max)) {
    showError('tu-error', `Iterations: a whole number between 1 and ${max.toLocaleString('en')}.`);
    return null;
  }
  if (!/^\d+$/.test(seed) || Number(seed) > Number.MAX_SAFE_INTEGER) {
    showError('tu-error', 'Seed: a whole number ≥ 0.');
    return null;
  }
  return { env: tu.options.env, condition: $('tu-condition').value, distractors: $('tu-distractors').value, iterations: Number(iterations), seed: Number(seed) };
}

function tuStartRun(options) {
  tuStopRunner();
  showError('tu-error', '');
  Object.assign(tu, { options, scene: null, view: null, record: null, shown: null, next: null, step: 0, hold: 0, failed: null, plotsDirty: true });
  const w = makeWorker('tooluse-runner');
  tu.runner = w;
  w.onmessage = (event) => { if (tu.runner === w) tuOnMessage(event.data); };
  w.onerror = (event) => {
    event.preventDefault();
    if (tu.runner === w) tuFailed(event.message || 'the worker failed');
  };
  w.postMessage({ type: 'start', module: state.wasm.module, options });
  w.postMessage({ type: 'view' });
  tuSetPlaying(true);
}

function tuFailed(message) {
  tu.failed = message;
  tuSetPlaying(false);
  showError('tu-error', `The run stopped: ${message}`);
}

function tuOnMessage(m) {
  if (m.type === 'started') {
    tu.scene = m.scene;
  } else if (m.type === 'failed') {
    tuFailed(m.message);
  } else if (m.type === 'view') {
    tu.runner.postMessage({ type: 'view' });
    tu.view = m;
    tu.record = m.record;
    if (m.movement && m.movement.length) tu.next = { frames: m.movement, episode: m.episode };
    tu.plotsDirty = true;
    if (m.done && tu.playing) tuSetPlaying(false);
    tuShowStatus();
  }
}

/** Play (true) or pause (false) the run. */
function tuSetPlaying(on) {
  if (on && tu.view && tu.view.done) on = false;
  tu.playing = on;
  if (tu.runner) tu.runner.postMessage({ type: on ? 'play' : 'pause' });
  $('tu-play').textContent = on ? 'Pause' : 'Play';
  $('tu-play').setAttribute('aria-pressed', on ? 'true' : 'false');
}

function tuShowStatus() {
  const v = tu.view;
  if (!v) return;
  const parts = [`${v.executed.toLocaleString('en')} of ${v.iterations.toLocaleString('en')} iterations`, `${v.episodes.toLocaleString('en')} episodes`];
  if (v.ips) parts.push(`${Math.round(v.ips).toLocaleString('en')} it/s`);
  if (v.done) parts.push('done');
  $('tu-status').textContent = parts.join(' · ');
  const e = v.episode;
  $('tu-episode').textContent = !e ? '' : e.module === null
    ? `The last episode: random motor babbling (one command), drawn here.`
    : `The last episode: a goal for ${tuLabel(e.name)} (its crosses: where the goal puts it at the 5 observed steps; the large one, at the last), ${e.commands} commands; the last one is drawn here.`;
}

/** The clock: the movement animated, the plots redrawn when the record changed. */
function tuFrame(now) {
  if (!tu.open) {
    tu.loop = false;
    return;
  }
  tuAdvance();
  if (tu.shown && tu.scene) tuDrawScene($('tu-scene'));
  if (tu.plotsDirty && tu.record && (now - tu.plotsAt > TU_PLOTS_EVERY_MS || !tu.playing)) {
    tu.plotsAt = now;
    tu.plotsDirty = false;
    tuDrawPlots();
  }
  requestAnimationFrame(tuFrame);
}

/** The animation's step: the movement shown goes on; at its end (held a moment) the newest one starts, or it starts again. */
function tuAdvance() {
  if (!tu.shown) {
    if (!tu.next) return;
    tu.shown = tu.next;
    tu.next = null;
    tu.step = 0;
    return;
  }
  const steps = tu.scene ? tu.scene.steps : 50;
  if (tu.step < steps - 1) {
    tu.step = Math.min(steps - 1, tu.step + TU_STEPS_PER_FRAME);
  } else if (++tu.hold > TU_HOLD_FRAMES) {
    tu.hold = 0;
    tu.step = 0;
    if (tu.next) {
      tu.shown = tu.next;
      tu.next = null;
    }
  }
}

/** The environment's (x, y) to CSS px on a w × h canvas, the box kept square. */
function tuMapping(w, h) {
  const [x0, x1, y0, y1] = TU_BOX;
  const u = Math.min(w / (x1 - x0), h / (y1 - y0));
  const ox = (w - u * (x1 - x0)) / 2;
  const oy = (h - u * (y1 - y0)) / 2;
  return { at: (x, y) => [ox + (x - x0) * u, oy + (y1 - y) * u], u };
}

/** The hand's path so far in the movement shown, faint. */
function tuDrawHandPath(ctx, at, f, sc, k) {
  const points = [];
  for (let t = 0; t <= tu.step; t++) points.push(at(f[t * sc.stride + sc.joints_at + 4], f[t * sc.stride + sc.joints_at + 5]));
  ctx.strokeStyle = 'rgba(86, 180, 233, 0.45)';
  ctx.lineWidth = 1.5 * k;
  tracePath(ctx, points);
  ctx.stroke();
}

/** The still objects: the unreachable toys hollow, the static objects grey squares (paler when no module explores them). */
function tuDrawStill(ctx, sc, P, k) {
  for (const x of sc.objects) {
    if (!tuGroup(x.name)) continue;
    const [px, py] = P(x.at);
    const r = 6 * k;
    if (x.name.startsWith('static')) {
      ctx.fillStyle = x.module ? '#8a8a8a' : '#4a4a4a';
      ctx.fillRect(px - r, py - r, 2 * r, 2 * r);
    } else {
      ctx.strokeStyle = tuColour(x.name.startsWith('magnet') ? 'toy-1' : 'toy-2');
      ctx.globalAlpha = x.module ? 0.9 : 0.4;
      ctx.lineWidth = 2 * k;
      ctx.beginPath();
      ctx.arc(px, py, r, 0, 2 * Math.PI);
      ctx.stroke();
      ctx.globalAlpha = 1;
    }
  }
}

/** The sticks: a segment from handle to end, the handle a disc. */
function tuDrawSticks(ctx, sc, obj, P, k) {
  for (const [i, name] of [[0, 'stick-1'], [1, 'stick-2']]) {
    const [hx, hy] = P(sc.handles_at + 2 * i);
    ctx.strokeStyle = tuColour(name);
    ctx.lineWidth = 4 * k;
    ctx.lineCap = 'round';
    tracePath(ctx, [[hx, hy], P(obj[name].at)]);
    ctx.stroke();
    ctx.fillStyle = tuColour(name);
    fillDisc(ctx, hx, hy, 4 * k);
  }
}

/** The reachable toys, the cat and the dog (lettered): discs, paler when no module explores them. */
function tuDrawMovers(ctx, obj, P, k) {
  for (const name of ['toy-1', 'toy-2', 'cat', 'dog']) {
    const [px, py] = P(obj[name].at);
    ctx.fillStyle = tuColour(name);
    ctx.globalAlpha = obj[name].module ? 1 : 0.5;
    fillDisc(ctx, px, py, (name.startsWith('toy') ? 7 : 8) * k);
    ctx.globalAlpha = 1;
    if (name === 'cat' || name === 'dog') {
      ctx.fillStyle = '#111';
      ctx.font = `${Math.round(9 * k)}px system-ui, sans-serif`;
      ctx.textAlign = 'center';
      ctx.textBaseline = 'middle';
      ctx.fillText(name === 'cat' ? 'C' : 'D', px, py);
    }
  }
}

/** The arm: the base, three segments, the joints, the gripper (open: fingers apart). */
function tuDrawArm(ctx, at, P, sc, k, open) {
  const [x0, y0] = at(0, 0);
  ctx.fillStyle = '#777';
  ctx.fillRect(x0 - 8 * k, y0, 16 * k, 8 * k);
  const joints = [[x0, y0], P(sc.joints_at), P(sc.joints_at + 2), P(sc.joints_at + 4)];
  ctx.strokeStyle = TU_ARM;
  ctx.lineWidth = 5 * k;
  ctx.lineCap = 'round';
  tracePath(ctx, joints);
  ctx.stroke();
  ctx.fillStyle = '#fff';
  for (const [x, y] of joints.slice(0, 3)) fillDisc(ctx, x, y, 3 * k);
  const [hx, hy] = joints[3];
  const [wx, wy] = joints[2];
  const len = Math.hypot(hx - wx, hy - wy) || 1;
  const [dx, dy] = [(hx - wx) / len, (hy - wy) / len];
  const spread = (open ? 6 : 2) * k;
  ctx.strokeStyle = '#fff';
  ctx.lineWidth = 2.5 * k;
  for (const side of [-1, 1]) {
    const bx = hx - dy * spread * side;
    const by = hy + dx * spread * side;
    tracePath(ctx, [[bx, by], [bx + dx * 8 * k, by + dy * 8 * k]]);
    ctx.stroke();
  }
}

/** The scene at the step shown of the movement shown: the objects, the episode's goal, the arm. */
function tuDrawScene(canvas) {
  const { ctx, w, h } = fitCanvas(canvas);
  const sc = tu.scene;
  const f = tu.shown.frames;
  const { at, u } = tuMapping(w, h);
  const k = Math.max(1, Math.min(w, h) / 400); // line widths grow with the canvas
  const o = tu.step * sc.stride;
  const P = (i) => at(f[o + i], f[o + i + 1]);
  const obj = Object.fromEntries(sc.objects.map((x) => [x.name, x]));
  ctx.fillStyle = '#111';
  ctx.fillRect(0, 0, w, h);
  // The exploration grid's box ([−1.5, 1.5]²), faint.
  const [bx, by] = at(-1.5, 1.5);
  ctx.strokeStyle = '#333';
  ctx.lineWidth = 1;
  ctx.strokeRect(bx, by, 3 * u, 3 * u);
  tuDrawHandPath(ctx, at, f, sc, k);
  tuDrawStill(ctx, sc, P, k);
  tuDrawSticks(ctx, sc, obj, P, k);
  tuDrawMovers(ctx, obj, P, k);
  // The goal of the episode shown: its object's place at the 5 observed steps (crosses).
  tuDrawGoal(ctx, at, k);
  tuDrawArm(ctx, at, P, sc, k, f[o + sc.point_at + 2] > 0);
  tu.drawnFrames++;
}

function tuDrawGoal(ctx, at, k) {
  const e = tu.shown.episode;
  const sc = tu.scene;
  if (!e || e.module === null || !e.goal.length || e.name === 's') return;
  const width = e.goal.length / sc.points;
  const colour = tuColour(e.name);
  for (let p = 0; p < sc.points; p++) {
    const [x, y] = at(e.goal[p * width], e.goal[p * width + 1]);
    const r = (p === sc.points - 1 ? 9 : 5) * k;
    ctx.lineWidth = (p === sc.points - 1 ? 3 : 2) * k;
    for (const [c, extra] of [['#000', 2 * k], [colour, 0]]) {
      ctx.strokeStyle = c;
      ctx.lineWidth = (p === sc.points - 1 ? 3 : 2) * k + extra;
      ctx.beginPath();
      ctx.moveTo(x - r, y - r); ctx.lineTo(x + r, y + r);
      ctx.moveTo(x - r, y + r); ctx.lineTo(x + r, y - r);
      ctx.stroke();
    }
  }
}

/** The stacked shares, the interests and the exploration, from the record. */
function tuDrawPlots() {
  const r = tu.record;
  const sc = tu.scene;
  if (!r || !sc) return;
  // The x axes in thousands of iterations (short tick labels).
  const every = sc.record_every;
  const windows = Math.ceil(sc.iterations / every);
  const xlabel = 'iterations (thousands of executed commands)';
  drawShares($('tu-shares'), tuGroupChoices(r), windows, { colour: tuColour, label: tuLabel, xper: every / 1000, xlabel, uniform: false });
  const x = r.checkpoints.map((c) => c / 1000);
  const xmax = sc.iterations / 1000;
  // The grouped objects last, one legend entry per group (the still objects' interest stays 0:
  // nothing moves them).
  const learning = r.modules.slice(0, -1).map((name, k) => [name, k]);
  const ordered = learning.filter(([n]) => !tuGroup(n)).concat(learning.filter(([n]) => tuGroup(n)));
  const shown = new Set();
  const interests = ordered.map(([name, k]) => {
    const g = tuGroup(name);
    const label = !g ? tuLabel(name) : shown.has(g) ? '' : tuLabel(g);
    if (g) shown.add(g);
    return { label, color: tuColour(g || name), x, y: r.interests.map((row) => row[k]) };
  });
  drawCurves($('tu-interest'), interests, { xmax, xlabel, ylabel: 'interest |p̄|' });
  const moving = r.objects.map((name, k) => [name, k]).filter(([name]) => !tuGroup(name));
  drawCurves($('tu-coverage'), moving.map(([name, k]) => ({ label: tuLabel(name), color: tuColour(name), x, y: r.coverage.map((row) => row[k]) })), { xmax, xlabel, ylabel: 'exploration (share of cells)' });
  const last = r.coverage[r.coverage.length - 1] || [];
  const pct = (v) => `${(100 * v).toFixed(v < 0.01 ? 3 : 2)} %`;
  fillTable($('tu-table'), `Exploration at ${r.executed.toLocaleString('en')} iterations: the share of the cells reached by each object's last position (100 × 100 over [−1.5, 1.5]²; 20³ for the hand with its gripper)`,
    moving.map(([name, k]) => [tuLabel(name), pct(last[k] || 0)]), true);
}

/** Closes the scene and stops its worker. */
export function closeToolUse() {
  if (!tu.open) return;
  tuStopRunner();
  tu.open = false;
  tu.playing = false;
  $('tooluse').hidden = true;
}

/** Wires the scene's controls (the menus from the core's names). */
export function installToolUse() {
  const T = babbleGlue().BabblingLab;
  $('tu-condition').replaceChildren(...T.conditions().map((n) => new Option(n, n)));
  $('tu-distractors').replaceChildren(...T.distractorChoices().map((n) => new Option(n, n)));
  $('tu-iterations').max = String(T.maxIterations());
  $('tu-play').addEventListener('click', () => tuSetPlaying(!tu.playing));
  $('tu-close').addEventListener('click', closeToolUse);
  const restart = () => {
    const o = tuReadControls();
    if (o) tuStartRun(o);
  };
  $('tu-reset').addEventListener('click', restart);
  for (const id of ['tu-condition', 'tu-distractors']) $(id).addEventListener('change', restart);
  for (const id of ['tu-iterations', 'tu-seed']) $(id).addEventListener('change', restart);
}

/** Every plot of the scene drawn again (a new size or projector mode). */
export function redrawToolUse() {
  if (tu.open) tu.plotsDirty = true;
}

/** What the tests read: the run's counts, the shares as drawn, the interests and exploration. */
export function toolUseProbe() {
  const r = tu.record;
  const grouped = r ? tuGroupChoices(r) : null;
  return {
    open: tu.open,
    playing: tu.playing,
    failed: tu.failed,
    options: tu.options ? Object.assign({}, tu.options) : null,
    executed: tu.view ? tu.view.executed : 0,
    episodes: tu.view ? tu.view.episodes : 0,
    done: tu.view ? tu.view.done : false,
    ips: tu.view ? tu.view.ips : null,
    modules: r ? r.modules.slice() : [],
    objects: r ? r.objects.slice() : [],
    groups: grouped ? grouped.names : [],
    windowShares: grouped ? tuWindowShares(grouped) : [],
    interests: r ? r.interests.map((row) => row.slice()) : [],
    coverage: r && r.coverage.length ? r.coverage[r.coverage.length - 1].slice() : [],
    checkpoints: r ? r.checkpoints.slice() : [],
    drawnFrames: tu.drawnFrames,
    movementSteps: tu.shown && tu.scene ? tu.shown.frames.length / tu.scene.stride : 0,
  };
}

