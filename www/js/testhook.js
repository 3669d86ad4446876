// The one door of the end-to-end tests (tests/e2e/) into the page: a read-only summary
// of the page's state, computed when asked. The page itself never reads it.

import { audioProbe } from './audio.js';
import { plotTexts } from './canvas.js';
import { shownGeometry } from './draw.js';
import { curiosityProbe } from './curiosity.js';
import { overallShares } from './playground.js';
import { babblingProbe } from './babbling.js';

/** @typedef {typeof import('./state.js').state} PageState */

/** The numbers column's goal row as the reader sees it ("goals reachable: 79 % · uniform: 61 %"), null when hidden. */
function goalReachShown() {
  const row = document.getElementById('s-goals-row');
  if (!row || row.hidden || row.getClientRects().length === 0) return null;
  return [...row.children].map((e) => e.textContent.trim()).join(' ');
}

/**
 * The playground's state, as plain values (null elsewhere): the modules, the module curves, the
 * goals per module and update (`choices`: rows), their overall `shares`, the goals of the modules'
 * windows per module (`goalsPerModule`) and the carried positions counted.
 */
function playgroundProbe(pg) {
  if (!pg || !pg.scene) return null;
  const goalsPerModule = pg.scene.modules.map(() => 0);
  if (pg.goals) for (let i = 2; i < pg.goals.length; i += 3) goalsPerModule[pg.goals[i]]++;
  return {
    modules: pg.scene.modules.map((m) => m.name),
    curves: pg.curves ? JSON.parse(JSON.stringify(pg.curves)) : null,
    choices: pg.choices ? pg.choices.counts.map((r) => r.slice()) : null,
    shares: overallShares(pg.choices),
    goalsPerModule,
    carried: pg.carried.length / 2,
  };
}

/**
 * Installs `window.__babbleTestHook`: `snapshot()` returns plain values —
 * `ready` ('starting' | 'ready' once the first view is shown | 'error'), the `env` of the
 * run started, the `iteration`, `updates` and `coverage` of the view shown (0 before the
 * first), `goalReach` (`{share, uniform}` of the view shown: the share of the goals in a
 * reachable cell and what uniform goals in the goal box would give; null before the first view
 * and for the motor strategies) and `goalReachShown` (the numbers column's text for it, null
 * while the row is hidden), `idle` (the runner has done all the page asked and the page
 * shows it), the clock's
 * `frames` and `views` (animation frames while playing, and those that drew a new view),
 * `drawMs` (ms per frame that drew, over the last second), the runner's cumulative
 * `runnerStepMs` and `runnerBusyMs`, `fig2Panels` (the Fig. 2 panels captured in the run),
 * `fig2Open` (the Fig. 2 strip is shown), the comparison's `compare` status,
 * `compareCurves` (the series of the finished comparison), `compareDrawn` and `compareDrawnRunning`
 * (strategies drawn with bands, runs in progress drawn), `compareRunsDone`, `compareRunOrder` (the
 * runs handed out, in order), `compareWorkers`, `compareMs` (ms to the first point, to a curve of every
 * strategy, to a band of every strategy, to the first finished run, to the end), `compareMemory`
 * (the largest wasm memory of a worker, bytes, as reported at a run's end) and `precomputed` (the committed
 * comparison drawn: env, seeds, updates), the settings: `strategy`, `seed`, `speed`, `until`
 * (the run length, null: never), `preset` (the paper's figure the settings are, or null),
 * `playing`, the run's learning `curve` ({updates, errors}), `playground` (its modules, module curves,
 * goals per module and update, shares; null elsewhere), `choices` (ADAPTIVE-RIAC's choices of M and S
 * off the playground: names, rows, overall shares; null otherwise), `babbling` (the panel of model babbling: its
 * environment, its run's counts, the shares per window as drawn, the interests, the exploration, the
 * classes, the sounds played, the frames and plots drawn), and the sound's `soundsPlayed` (sounds started) and `audioContext` (null
 * until a gesture asks for sound).
 * @param {PageState} state
 */
export function installTestHook(state) {
  globalThis.__babbleTestHook = Object.freeze({
    snapshot() {
      const { run, view, compare, settings } = state;
      const snap = run.snap;
      return {
        ready: state.status,
        env: run.env,
        iteration: snap ? snap.iteration : 0,
        updates: snap ? snap.updates : 0,
        coverage: snap ? snap.coverage : 0,
        goalReach: snap && snap.goal_reach ? { share: snap.goal_reach.share, uniform: snap.goal_reach.uniform } : null,
        goalReachShown: goalReachShown(),
        idle: run.idle,
        frames: view.totals.frames,
        views: view.totals.views,
        drawMs: view.measured.drawMs,
        runnerStepMs: run.stats.stepMs,
        runnerBusyMs: run.stats.busyMs,
        fig2Panels: run.fig2.panels.length,
        fig2Open: view.fig2Open && run.fig2.available,
        compare: compare.status,
        compareCurves: compare.result ? compare.result.series.length : 0,
        compareDrawn: compare.drawn,
        compareDrawnRunning: compare.drawnRunning,
        compareRunsDone: compare.runs.filter((r) => r.state === 'done').length,
        compareRunOrder: compare.runs.filter((r) => r.state !== 'queued').map((r) => `${r.strategy}/${r.seed}`),
        compareWorkers: compare.workers.length,
        compareMs: { firstPoint: compare.firstPointMs, allStrategies: compare.allStrategiesMs, bands: compare.bandsMs, firstDone: compare.firstDoneMs, done: compare.doneMs },
        compareMemory: compare.memory,
        precomputed: compare.precomputed ? { env: compare.precomputed.env, seeds: compare.precomputed.seeds.length, updates: compare.precomputed.updates } : null,
        strategy: settings ? settings.strategy : null,
        seed: settings ? settings.seed : null,
        speed: settings ? settings.speed : null,
        until: settings ? settings.until : null,
        preset: settings ? settings.preset : null,
        playing: view.playing,
        projector: settings ? settings.projector : false,
        curiosity: curiosityProbe(),
        curve: { updates: run.curve.updates.slice(), errors: run.curve.errors.slice() },
        playground: playgroundProbe(run.playground),
        choices: run.choices ? { names: run.choices.names.slice(), rows: run.choices.counts.length, shares: overallShares(run.choices) } : null,
        babbling: babblingProbe(),
        soundsPlayed: audioProbe().played,
        audioContext: audioProbe().context,
      };
    },
    /** Where the Peterson & Barney vowel `name` ('i', 'ɑ', …) is on the main view, CSS px from its corner (null before the first view). */
    vowelPixel(name) {
      return audioProbe().vowelPixel(name);
    },
    /**
     * The text a canvas last drew ({text, px, color, bg, x0, y0, x1, y1, role}: CSS px, `bg` what
     * lies behind it, `role` axis, legend or data), its CSS size and, for the main view, the data
     * box and the legend's state ('below' the axes or 'collapsed').
     */
    plot(id) {
      const c = document.getElementById(id);
      if (!c) return null;
      const g = shownGeometry(c);
      return {
        width: c.clientWidth,
        height: c.clientHeight,
        texts: plotTexts(c).map((t) => Object.assign({}, t)),
        box: g ? Object.assign({}, g.box) : null,
        legend: g ? g.legend : null,
      };
    },
    /** Where (F1, F2) in Hz is on the vocal view, CSS px from its corner (null before the first view). */
    hzPixel(f1, f2) {
      return audioProbe().hzPixel(f1, f2);
    },
    /** Where the evaluation's test goals are on the vocal view, CSS px (null before the first view). */
    testGoalPixels() {
      return audioProbe().testGoalPixels();
    },
  });
}
