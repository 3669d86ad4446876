// The page's state: one object, in four parts. `wasm` is what the core says once
// loaded (its tables of strategies and fields, read, never retyped here); `settings`
// the run the URL holds; `run` the run in progress; `view` the clock and its
// measurements; `compare` the strategy comparison. The UI code changes this object
// and reads it back; the end-to-end tests read it through js/testhook.js only.
import { PB_VOWELS } from './draw.js';
import { babbleGlue } from './wasm.js';

/**
 * @typedef {wasm_bindgen.Lab} Lab  One run in the core (the wasm handle; free it).
 * @typedef {typeof wasm_bindgen.Lab} LabClass  The class, with its static tables.
 * @typedef {{key: string, path: string, kind: 'count' | 'real' | 'choice', symbol: string, help: string, common: boolean, default: number | string, options: string[]}} FieldInfo
 *   One row of `Lab.fields()`: `key` is the flat key of a config object and of the URL.
 * @typedef {{name: string, label: string, colour: string, goal: boolean, active: boolean, modular: boolean}} StrategyInfo
 *   One row of `Lab.strategies()` or `Lab.modularStrategies()`: `label` the paper's name, `colour`
 *   the one every figure uses, `goal` for goal babbling (SAGG, MODULAR), `active` for an interest
 *   model (RIAC), `modular` for a module of S chosen before each goal (not in the paper).
 * @typedef {{env: string, strategy: string, iteration: number, eval_every: number, updates: number,
 *   planned_updates: number, sm_step: number, goal: number[] | null, reached: number[] | null,
 *   competence: number | null, coverage: number, error: number | null, error_updates: number | null,
 *   goal_reach: {share: number | null, uniform: number} | null, module: number | null}} Snapshot
 *   What `lab.snapshot()` returns: `goal_reach` the share of the goals in a reachable cell and the
 *   share uniform goals in the goal box would give (null for the motor strategies); `module` the
 *   last goal's module (a modular strategy; the order of the playground's scene, js/playground.js).
 * @typedef {{env: string, strategy: string, seed: number, speed: number, until: number | null, preset: string | null,
 *   params: Record<string, number>, embed: boolean, projector: boolean}} Settings
 *   The run the URL holds: `params` has every common field and the other fields the URL gave;
 *   `until` the run length in updates (null: never stops); `preset` the paper's figure the
 *   settings are (js/presets.js), null once they differ from it; `projector` the projector mode
 *   (larger plot text, marks and legends).
 * @typedef {{stepMs: number, busyMs: number}} RunnerStats  The runner's cumulative timings, ms.
 * @typedef {{reached: string, reachable: string, test_goals: string}} EnvLegend  The legend's labels of a view.
 * @typedef {{arm_segments: boolean, vowel_chart: boolean, reachable_area: boolean, mixture_ellipses: boolean,
 *   area_function: boolean, audible: boolean, fig2: boolean, objects: boolean, module_curves: boolean, legend: EnvLegend, caption: string, precomputed: boolean}} EnvView
 *   What the page draws for an environment (the core's `babble::env::EnvView`, documented there): the
 *   page reads it instead of naming environments.
 * @typedef {{name: string, label: string, runner: string, experiment: number | null, view: EnvView}} EnvInfo
 *   One row of `Lab.envs()` (the rows of the core's `AnyEnv::ALL` that Algorithm 1 explores, `runner: 'loop'`).
 * @typedef {{rgba: Uint8ClampedArray, w: number, h: number, bounds: Float64Array}} Fig2Layer
 *   One RGBA layer of a Fig. 2 panel: w × h cells over `bounds` [lo₀, hi₀, lo₁, hi₁], row 0 at the top.
 * @typedef {{from: number, to: number, interest: Fig2Layer, density: Fig2Layer}} Fig2Panel
 *   Fig. 2 at update `to`: the interest heatmap (over the sensory bounds) and the reached-point
 *   density (over the display bounds), for the window of updates `from`–`to`.
 */

/** The view of no environment (before the first run): nothing of an environment's own is drawn. */
const NO_VIEW = Object.freeze({
  arm_segments: false, vowel_chart: false, reachable_area: false, mixture_ellipses: false,
  area_function: false, audible: false, fig2: false, objects: false, module_curves: false,
  legend: Object.freeze({ reached: 'reached points', reachable: 'reachable area', test_goals: 'test goals' }),
  caption: '', precomputed: false,
});

/**
 * What the page draws for the environment `name` (its EnvView, from Lab.envs()); the view of no
 * environment for a name the core does not list ('' before the first run).
 * @param {string} name
 * @returns {EnvView}
 */
export function envView(name) {
  const e = state.wasm.envs.find((x) => x.name === name);
  return e ? e.view : NO_VIEW;
}

/**
 * How the scenes of model babbling show the modules, objects and classes of environment `env`
 * and model babbling's own choices (`random`, `s`): the core's looks ({name, label, colour,
 * group}, `BabblingLab.envs()[i].scene.looks` and `BabblingLab.choiceLooks()`), by name.
 * @param {string} env
 * @returns {Map<string, {name: string, label: string, colour: string, group: string | null}>}
 */
export function looksOf(env) {
  const B = babbleGlue().BabblingLab;
  const row = B.envs().find((e) => e.name === env);
  return new Map((row ? row.scene.looks : []).concat(B.choiceLooks()).map((l) => [l.name, l]));
}

/**
 * The environment `name` as a sentence names it: its label from Lab.envs(), in lower case
 * ("the vocal tract"); the name itself for one the core does not list.
 * @param {string} name
 */
export function envLabel(name) {
  const e = state.wasm.envs.find((x) => x.name === name);
  return e ? e.label.toLowerCase() : name;
}

/** Updates between two evaluations of the learning curve: the core's (Lab.paperSchedule(), set by setWasm). */
export let EVAL_EVERY = 0;
/** The paper's run length in updates: the core's (Lab.paperSchedule(), set by setWasm). */
export let PAPER_UPDATES = 0;

/** A run before its first view: what `startRun` resets. */
export function freshRun(env) {
  return {
    env, // the environment of the run started
    /** @type {Worker | null} the worker owning the running Lab (js/runner.js) */
    runner: null,
    seq: 0, // the last command sent to the runner
    idle: false, // the runner has done all it was asked and the page shows it
    failed: false,
    /** @type {object | null} the configuration in use (nested), as the runner's Lab reports it */
    config: null,
    /** @type {Snapshot | null} the snapshot of the last view received */
    snap: null,
    /** @type {RunnerStats} */
    stats: { stepMs: 0, busyMs: 0 },
    curve: { /** @type {number[]} */ updates: [], /** @type {number[]} */ errors: [] },
    // The playground (js/playground.js): its scene (Lab.scene), each controllable module's
    // errors at the curve's evaluations, the goals per module and update (Lab.moduleChoices),
    // the goals of each module's interest window and where the toy was carried.
    playground: {
      /** @type {null | {modules: {name: string, dims: number[], controllable: boolean}[], headline: string, toy_start: number[], toy_radius: number, distractor_still: number[]}} */
      scene: null,
      /** @type {null | {names: string[], headline: string, errors: number[][]}} */
      curves: null,
      /** @type {null | {names: string[], counts: number[][]}} */
      choices: null,
      /** @type {Float64Array | null} [x, y, k, …] */
      goals: null,
      /** @type {number[]} [x, y, …] */
      carried: [],
    },
    nextEval: EVAL_EVERY, // the updates of the next evaluation (the curve's x range)
    /** @type {Record<string, any>} the layers of the last views received (each view updates some) */
    layers: {},
    fig2: {
      available: false, // the runner captures Fig. 2 panels for this run (the arm, goals in S)
      every: 100, // updates per panel, as the runner says
      max: 0, // panels per run at most, as the runner says
      /** @type {Fig2Panel[]} the panels captured so far, in order */
      panels: [],
    },
    dirty: false, // a view arrived since the last drawing
  };
}

export const state = {
  /** 'starting', then 'ready' once the first view is shown, or 'error'. */
  status: 'starting',
  wasm: {
    /** @type {LabClass | null} */
    Lab: null,
    /** @type {WebAssembly.Module | null} the compiled module, sent to the workers */
    module: null,
    /** @type {EnvInfo[]} the environments (Lab.envs(): the paper's two, the first the default, then the playground) */
    envs: [],
    /** the strategy of the paper's configuration (Lab.defaultConfig()) */
    defaultStrategy: '',
    /** @type {StrategyInfo[]} Table I, in its order */
    strategies: [],
    /** @type {FieldInfo[]} every configuration field (numbers and named choices) */
    fields: [],
    /** @type {{name: string, help: string, fields: Record<string, any>}[]} the core's named configurations (Lab.presets()) */
    presets: [],
    /** @type {Record<string, number>} the paper's value of each field */
    defaults: {},
    /** @type {Record<string, Record<string, any>>} the fields whose default an environment changes (Lab.envDefaults: nn on the playground) */
    envDefaults: {},
    /** @type {StrategyInfo[]} the modular strategies (Lab.modularStrategies(), not in Table I) */
    modular: [],
    adaptive: [],
  },
  /** @type {Settings | null} */
  settings: null,
  run: freshRun(''), // no run yet: the first one starts once the core's tables are read
  view: {
    playing: false,
    fig2Open: false, // the Fig. 2 strip is shown (when the run has it)
    curveKey: '', // what the learning curve shows, to redraw it only when it changes
    /** @type {null | {t0: number, iters0: number, frames: number, views: number, drawMs: number, stepMs0: number}} */
    perf: null, // the current one-second measurement window
    totals: { frames: 0, views: 0 }, // animation frames while playing, and those that drew a new view
    // the last full second's measurements: the runner's iterations/s, frames/s, frames/s that drew a
    // new view, the runner's stepping ms per frame, ms per frame that drew
    measured: { ips: 0, fps: 0, vps: 0, stepMs: 0, drawMs: 0 },
  },
  compare: {
    /** @type {Worker[]} the pool running the comparison (js/compare.js) */
    workers: [],
    /** 'idle' | 'running' | 'done' | 'cancelled' | 'error' */
    status: 'idle',
    /** @type {null | {env: string, config: object, strategies: string[], seeds: number[], updates: number, every: number, plan: string | null}} */
    job: null,
    /** @type {{id: number, strategy: string, seed: number, state: 'queued' | 'running' | 'done', at: number, ms: number, firstAt: number, firstMs: number,
     *   points: {updates: number[], errors: number[]}, curve: null | {updates: number[], mean_error: number[], coverage: number[]}}[]}
     *   the runs, interleaved seed by seed; `at` the updates of the run's last evaluation, `ms` the time spent on it then, `firstAt` and `firstMs` the same at its first evaluation */
    runs: [],
    /** @type {number[][]} the groups of runs (ids) a worker takes at a time, in the order handed out */
    groups: [],
    next: 0, // the next group to hand out
    /** @type {Map<Worker, number[]>} the group each worker runs */
    assigned: new Map(),
    t0: 0, // performance.now() at the start
    // ms from the start to: the first point drawn, a curve for every strategy, a band for every
    // strategy (two seeds or more at an evaluated update), the first finished run, the end
    firstPointMs: null,
    allStrategiesMs: null,
    bandsMs: null,
    firstDoneMs: null,
    doneMs: null,
    memory: 0, // the largest wasm memory of a worker (bytes), as the workers report it
    drawn: 0, // strategies drawn with a band (streamed, or the core's summary once all their runs are done)
    drawnRunning: 0, // runs in progress drawn (dashed)
    /** @type {null | {job: object, runs: object[], series: object[]}} */
    result: null,
    /** @type {any} the committed comparison of the environment shown (docs/compare-ENV.json) */
    precomputed: null,
  },
};

/**
 * Reads the core's tables once the wasm is initialised.
 * @param {LabClass} Lab
 * @param {WebAssembly.Module} module
 */
export function setWasm(Lab, module) {
  const w = state.wasm;
  w.Lab = Lab;
  w.module = module;
  w.envs = Lab.envs();
  w.defaultStrategy = Lab.defaultConfig().strategy;
  w.strategies = Lab.strategies();
  w.modular = Lab.modularStrategies();
  w.adaptive = Lab.adaptiveStrategies();
  w.fields = Lab.fields();
  w.presets = Lab.presets();
  ({ every: EVAL_EVERY, updates: PAPER_UPDATES } = Lab.paperSchedule());
  w.defaults = Object.fromEntries(w.fields.map((f) => [f.key, f.default]));
  w.envDefaults = Object.fromEntries(w.envs.map((e) => [e.name, Lab.envDefaults(e.name)]));
  PB_VOWELS.splice(0, PB_VOWELS.length, ...Lab.referenceVowels());
}

/**
 * The default of each field on the environment `env`: the paper's, but where the environment
 * has its own (the core's rule, as `babble run`'s: the sensorimotor model nn on the playground).
 * @param {string} env
 * @returns {Record<string, any>}
 */
export function defaultsFor(env) {
  return Object.assign({}, state.wasm.defaults, state.wasm.envDefaults[env] || {});
}

/** The fields the Advanced fold shows (the paper's parameters), in the core's order. */
export function commonFields() {
  return state.wasm.fields.filter((f) => f.common);
}

/**
 * A strategy in one line, from its row of Table I (what it chooses, and how).
 * @param {StrategyInfo} s
 */
export function strategyExplanation(s) {
  if (state.wasm.adaptive.some((a) => a.name === s.name)) {
    return `${s.label}: chooses its choice space as it runs (not in the paper); at each step motor babbling (a command) or goal babbling (a goal), by the competence progress of each.`;
  }
  if (s.modular) {
    const pick = s.active ? 'by its competence progress (the one whose competence changes fastest)' : 'at random';
    return `${s.label}: goal babbling by modules (not in the paper); chooses an object ${pick} — the hand, the toy or a distractor on the playground —, then a goal for it.`;
  }
  const how = s.active ? 'curious: where its competence has progressed fastest (the interest model)' : 'at random: uniformly';
  return s.goal
    ? `${s.label}: goal babbling; chooses goals (hand positions, sounds) ${how}, then a motor command to reach them.`
    : `${s.label}: motor babbling; chooses motor commands ${how}, and learns what they do.`;
}

/**
 * A strategy's row of Table I (its label and colour).
 * @param {string} name
 * @returns {StrategyInfo}
 */
export function strategyInfo(name) {
  return [...state.wasm.strategies, ...state.wasm.modular, ...state.wasm.adaptive].find((s) => s.name === name) || { name, label: name, colour: '#888888', goal: false, active: false, modular: false };
}
