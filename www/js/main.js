// The page's start: reads the link (js/url.js), builds the controls from the core's tables,
// wires every control to its job and starts the first run and the clock. The jobs live in
// modules of their own, each importing only those below it: js/lecture.js (the presets, the
// curiosity view's job, Compare strategies and its plans) over js/run.js (the run in its
// worker, play/pause/step, Reset) over js/render.js (the clock and what it draws) over
// js/form.js (the controls read, checked and written to the link). The running agent's Lab
// lives in a worker (js/runner.js); the page keeps its own wasm instance for what it computes
// itself: validating the parameters as they are typed, the tables of strategies and fields,
// the seeds. Everything the page knows is in one object, js/state.js.
import { loadBabble } from './wasm.js';
import { state, setWasm, commonFields, defaultsFor, EVAL_EVERY } from './state.js';
import { readUrlState, acceptUrlParams, showRefused } from './url.js';
import { fillParamInputs, markParamInputs } from './params.js';
import { $, showError, errorMessage } from './dom.js';
import { installTestHook } from './testhook.js';
import { installAudio } from './audio.js';
import { PRESETS, presetNamed } from './presets.js';
import { cancelCompare, drawCompare } from './compare.js';
import { installExport } from './export.js';
import { installCuriosity } from './curiosity.js';
import { openBabbling, installBabbling } from './babbling.js';
import { envTabs, envNames, paramsFromForm, tryLab, readSpeed, readUntil, writeUrl, showEnvTabs, buildControls } from './form.js';
import { toggleFig2, frame, showProjector, toggleProjector, redrawAll } from './render.js';
import { reset, startRun, setPlaying, setUntil, stepOnce, setEnv } from './run.js';
import { buildPresets, curiosityJob, openCuriosity, buildPlans, setPlan, startComparison } from './lecture.js';

installTestHook(state);

function wire() {
  $('play').addEventListener('click', () => setPlaying(!state.view.playing));
  $('step').addEventListener('click', stepOnce);
  $('fig2-toggle').addEventListener('click', toggleFig2);
  $('projector').addEventListener('click', toggleProjector);
  $('reset').addEventListener('click', () => { reset(); });
  $('strategy').addEventListener('change', () => reset());
  $('seed').addEventListener('change', () => reset());
  $('speed').addEventListener('change', () => {
    const v = readSpeed();
    if (v !== null) { state.settings.speed = v; writeUrl(); }
  });
  $('until').addEventListener('change', () => {
    const v = readUntil();
    if (v !== undefined) { showError('bar-error', ''); setUntil(v); }
  });
  for (const b of envTabs()) b.addEventListener('click', () => setEnv(b.dataset.env));
  $('params').addEventListener('submit', (e) => { e.preventDefault(); reset(); });
  for (const f of commonFields()) {
    $(`p-${f.key}`).addEventListener('input', () => {
      // Validate as the user types: the core says what is wrong with which field.
      const { params, errors } = paramsFromForm();
      if (Object.keys(errors).length) return markParamInputs(commonFields(), errors);
      const lab = tryLab(Object.assign({}, state.settings, { params }));
      if (lab) lab.free();
    });
  }
  installCuriosity(() => curiosityJob('goals'));
  installBabbling();
  $('params-paper').addEventListener('click', () => {
    // Section IV as written: the defaults, with the fields the core's preset `paper` sets.
    const paper = state.wasm.presets.find((p) => p.name === 'paper');
    state.settings.params = Object.assign(Object.fromEntries(commonFields().map((f) => [f.key, defaultsFor(state.settings.env)[f.key]])), paper.fields);
    fillParamInputs(commonFields(), state.settings.params);
    reset();
  });
  $('params-default').addEventListener('click', () => {
    // The defaults: the common fields in the form, the others (from a link) dropped.
    state.settings.params = Object.fromEntries(commonFields().map((f) => [f.key, defaultsFor(state.settings.env)[f.key]]));
    fillParamInputs(commonFields(), state.settings.params);
    reset();
  });
  installAudio(state, (message) => { if (state.run.runner) state.run.runner.postMessage(message); });
  $('compare').addEventListener('click', startComparison);
  $('cancel').addEventListener('click', cancelCompare);
  installExport(writeUrl);
  document.addEventListener('keydown', (e) => {
    const t = /** @type {HTMLElement | null} */ (e.target);
    if (t && (t.tagName === 'INPUT' || t.tagName === 'SELECT' || t.tagName === 'TEXTAREA')) return;
    if (e.code === 'Space' && !(t && t.tagName === 'BUTTON')) {
      e.preventDefault();
      setPlaying(!state.view.playing);
    } else if (e.code === 'ArrowRight') {
      e.preventDefault();
      stepOnce();
    }
  });
  let resizeTimer = 0;
  addEventListener('resize', () => {
    clearTimeout(resizeTimer);
    resizeTimer = setTimeout(redrawAll, 50);
  });
}

async function main() {
  const { Lab, module } = await loadBabble();
  setWasm(Lab, module);
  buildControls();
  buildPresets();
  buildPlans();
  const { fields, strategies, envs, defaultStrategy } = state.wasm;
  const url = readUrlState(location.search, { envs: envNames(), strategies: [...strategies, ...state.wasm.modular, ...state.wasm.adaptive].map((s) => s.name), fields, presets: PRESETS.map((p) => p.key) });
  if (url.embed) document.body.classList.add('embed');
  // Every common field (the URL's value or the paper's), and the other fields the URL gives;
  // what the page or the core refuses keeps its default, and the run starts with the rest.
  // A preset gives what the URL does not say.
  const preset = presetNamed(url.preset);
  const env = url.env || (preset ? preset.env : envs[0].name);
  const defaults = defaultsFor(env); // the paper's, but the environment's own (nn on the playground)
  const params = Object.assign(Object.fromEntries(commonFields().map((f) => [f.key, defaults[f.key]])), preset ? preset.params : {}, url.params);
  const run = {
    env,
    strategy: url.strategy || (preset ? preset.strategy : defaultStrategy),
    seed: url.seed !== null ? url.seed : Lab.randomSeed(),
  };
  const refusedFields = acceptUrlParams(Lab, run, params, defaults, url.params, url.refused);
  state.settings = Object.assign(run, {
    speed: url.speed || (preset ? preset.speed : 400),
    until: url.until || (preset ? preset.updates : null),
    preset: url.preset,
    params,
    embed: url.embed,
    projector: url.projector,
  });
  showProjector();
  if (preset) {
    state.view.fig2Open = preset.fig2;
    if (preset.compare) setPlan(preset.compare);
  }
  $('strategy').value = state.settings.strategy;
  $('seed').value = String(state.settings.seed);
  $('speed').value = String(state.settings.speed);
  $('until').value = state.settings.until ? String(state.settings.until) : '';
  fillParamInputs(commonFields(), params);
  $('eval-every').textContent = String(EVAL_EVERY);
  showEnvTabs(state.settings.env);
  wire();
  if (!reset()) {
    // A link with a refused parameter: show the messages, start from the paper's values.
    $('advanced').open = true;
  }
  showRefused(url.refused);
  // The link's refused values next to their fields too (the form shows the values in use).
  const fieldMessages = {};
  for (const r of url.refused) {
    if (commonFields().some((f) => f.key === r.key)) fieldMessages[r.key] = refusedFields[r.key] || `invalid \`${r.key}\` in the link: ${r.reason}`;
  }
  if (Object.keys(fieldMessages).length) {
    markParamInputs(commonFields(), fieldMessages);
    $('advanced').open = true;
  }
  if (!state.run.runner) {
    // Keep the refused values and their messages in the form; run the paper's values meanwhile.
    state.settings.params = Object.fromEntries(commonFields().map((f) => [f.key, defaults[f.key]]));
    startRun({ strategy: state.settings.strategy });
  }
  drawCompare();
  requestAnimationFrame(frame);
  // ?play=1 plays the run; a comparison preset (Fig. 4) starts its comparison at once, a
  // curiosity preset opens its view.
  if (preset && preset.curiosity && state.settings.preset) openCuriosity(preset.curiosity);
  else if (preset && preset.babbling && state.settings.preset) openBabbling(preset, state.settings.seed, url.play); // ?play=1: its day, once run
  else if (url.curiosity) openCuriosity(url.curiosity); // ?curiosity=goals: the view with the link's settings
  else if (preset && preset.compare && state.settings.preset) startComparison();
  else setPlaying(url.play || url.embed);
  // state.status becomes 'ready' when the runner's first view has been drawn.
}

main().catch((e) => {
  state.status = 'error';
  showError('bar-error', `The lab could not start: ${errorMessage(e)}`);
  console.error(e);
});
