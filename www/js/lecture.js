// The lab in a lecture: the presets (the paper's figures and the studies' settings, as
// buttons and the curiosity view's Setting menu) applied to the form and started, the
// "does curiosity help?" view opened with the page's settings, and Compare strategies with
// its plans (quick, the paper's, custom).
import { state, commonFields, defaultsFor, PAPER_UPDATES } from './state.js';
import { fillParamInputs, markParamInputs } from './params.js';
import { $, showError } from './dom.js';
import { PRESETS, presetNamed } from './presets.js';
import { plans, startCompare } from './compare.js';
import { startCuriosity, closeCuriosity } from './curiosity.js';
import { openBabbling, closeBabbling } from './babbling.js';
import { paramsFromForm, showEnvTabs } from './form.js';
import { reset, setPlaying } from './run.js';

/**
 * Sets the controls to a preset (environment, strategy, speed, run length, the paper's
 * parameters, the view) and resets the run; `start` plays it (or starts its comparison).
 * @param {import('./presets.js').Preset} p
 * @param {boolean} start
 */
function applyPreset(p, start) {
  setPlaying(false);
  const defaults = defaultsFor(p.env);
  state.settings.params = Object.fromEntries(commonFields().map((f) => [f.key, p.params && f.key in p.params ? p.params[f.key] : defaults[f.key]]));
  fillParamInputs(commonFields(), state.settings.params);
  if (!p.curiosity) closeCuriosity();
  if (!p.babbling) closeBabbling();
  state.settings.env = p.env;
  state.settings.preset = p.key;
  showEnvTabs(p.env);
  $('strategy').value = p.strategy;
  $('speed').value = String(p.speed);
  $('until').value = p.updates ? String(p.updates) : '';
  state.view.fig2Open = p.fig2;
  if (p.compare) setPlan(p.compare);
  if (!reset()) return;
  if (!start) return;
  if (p.curiosity) {
    openCuriosity(p.curiosity);
  } else if (p.babbling) {
    openBabbling(p, state.settings.seed);
  } else if (p.compare) {
    startComparison();
    $('compare-plot').scrollIntoView({ block: 'center' });
  } else {
    setPlaying(true);
  }
}

export function buildPresets() {
  // The curiosity presets in the view's Setting menu (the first also has a button).
  const setting = $('cur-setting');
  setting.replaceChildren(...PRESETS.filter((p) => p.curiosity).map((p) => new Option(p.setting || p.label, p.key)));
  setting.addEventListener('change', () => applyPreset(presetNamed(setting.value), true));
  const button = (p) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.id = `preset-${p.key}`;
    b.dataset.preset = p.key;
    b.textContent = p.label;
    b.title = p.title;
    b.setAttribute('aria-pressed', 'false');
    b.addEventListener('click', () => applyPreset(p, true));
    return b;
  };
  const shown = PRESETS.filter((p) => p.button !== false);
  $('preset-buttons').replaceChildren(...shown.filter((p) => p.place !== 'tabs').map(button));
  $('tabs-presets').replaceChildren(...shown.filter((p) => p.place === 'tabs').map(button));
}

/** The settings the curiosity view runs: the page's environment, parameters, seed and run length. */
export function curiosityJob(pair) {
  const s = state.settings;
  const config = Object.assign({}, s.params);
  return { env: s.env, config, seed: s.seed, until: s.until || PAPER_UPDATES, speed: s.speed, pair };
}

export function openCuriosity(pair) {
  setPlaying(false);
  startCuriosity(curiosityJob(pair));
  $('curiosity').scrollIntoView({ block: 'start' });
}

/** The comparison's plan menu: a plan fills the three inputs; editing them makes it "custom". */
export function buildPlans() {
  const select = $('c-plan');
  select.replaceChildren(...plans().map((p) => new Option(p.label, p.key)), new Option('custom', 'custom'));
  select.addEventListener('change', () => setPlan(select.value));
  for (const id of ['c-seeds', 'c-updates', 'c-every']) $(id).addEventListener('input', () => { select.value = planOfInputs(); });
  select.value = planOfInputs();
}

export function setPlan(key) {
  const p = plans().find((x) => x.key === key);
  if (!p) return;
  $('c-plan').value = key;
  $('c-seeds').value = String(p.seeds);
  $('c-updates').value = String(p.updates);
  $('c-every').value = String(p.every);
}

/** The plan the three inputs are, or 'custom'. */
function planOfInputs() {
  const p = plans().find((x) => String(x.seeds) === $('c-seeds').value && String(x.updates) === $('c-updates').value && String(x.every) === $('c-every').value);
  return p ? p.key : 'custom';
}

/** Compare strategies: every strategy of Table I over several seeds, in workers of their own. */
export function startComparison() {
  showError('e-compare', '');
  const seeds = Math.round(Number($('c-seeds').value));
  const updates = Math.round(Number($('c-updates').value));
  const every = Math.round(Number($('c-every').value));
  if (!(seeds >= 1 && seeds <= 20)) return showError('e-compare', 'Seeds: between 1 and 20.');
  if (!(updates >= 1 && updates <= 2000)) return showError('e-compare', 'Updates: between 1 and 2000.');
  if (!(every >= 1 && every <= updates)) return showError('e-compare', 'Evaluate every: between 1 and the number of updates.');
  const { params, errors } = paramsFromForm();
  if (Object.keys(errors).length) return markParamInputs(commonFields(), errors);
  const seed0 = state.settings.seed;
  const plan = planOfInputs();
  startCompare({
    env: state.settings.env,
    config: params,
    strategies: state.wasm.strategies.map((s) => s.name),
    seeds: Array.from({ length: seeds }, (_, i) => seed0 + i),
    updates,
    every,
    plan: plan === 'custom' ? null : plan,
  });
}
