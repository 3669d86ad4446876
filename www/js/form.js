// The lab's form: reads and checks the controls (seed, speed, run length, the parameters),
// tries settings in the core (the core validates: its message goes next to its field), writes
// the link, builds the controls from the core's tables (the strategies, the environment tabs,
// the Advanced fold) and shows which environment and which preset the settings are.
import { state, commonFields, strategyExplanation, defaultsFor } from './state.js';
import { writeUrlState } from './url.js';
import { buildParamInputs, readParamInputs, markParamInputs } from './params.js';
import { $, showError, errorMessage } from './dom.js';
import { presetNamed } from './presets.js';

/**
 * @typedef {import('./state.js').Lab} Lab
 * @typedef {import('./state.js').Settings} Settings
 */

/** The environment tabs (each names its environment in data-env), made from Lab.envs(). */
export function envTabs() {
  return /** @type {HTMLButtonElement[]} */ ([...document.querySelectorAll('.tabs button[data-env]')]);
}

/** The environments, as the tabs name them. */
export function envNames() {
  return envTabs().map((b) => b.dataset.env);
}

/** The field named in a core error ("invalid `k_sm`: …"), if any. */
function fieldOf(message) {
  const m = /`([a-z_0-9]+)`/.exec(message);
  return m ? m[1] : null;
}

/**
 * The parameters of a run: the form's common fields over the other fields the settings hold.
 * @returns {{params: Record<string, number>, errors: Record<string, string>}}
 */
export function paramsFromForm() {
  const { params, errors } = readParamInputs(commonFields());
  return { params: Object.assign({}, state.settings.params, params), errors };
}

/** The flat configuration object of `new Lab` for these settings. */
export function labConfig(settings) {
  return Object.assign({}, settings.params, { strategy: settings.strategy });
}

/**
 * Tries the settings in the core (the core validates); returns a Lab (to free) or shows the messages.
 * @param {Settings} settings
 * @returns {Lab | null}
 */
export function tryLab(settings) {
  const fields = commonFields();
  try {
    const lab = new state.wasm.Lab(settings.env, labConfig(settings), settings.seed);
    markParamInputs(fields, {});
    showError('e-config', '');
    return lab;
  } catch (e) {
    const message = errorMessage(e);
    const field = fieldOf(message);
    if (field && fields.some((f) => f.key === field)) markParamInputs(fields, { [field]: message });
    else showError('e-config', message);
    if (field === 'seed') showError('bar-error', message);
    return null;
  }
}

export function readSeed() {
  const raw = $('seed').value.trim();
  if (!/^\d+$/.test(raw) || Number(raw) > Number.MAX_SAFE_INTEGER) {
    showError('bar-error', 'Seed: enter a whole number ≥ 0.');
    $('seed').setAttribute('aria-invalid', 'true');
    return null;
  }
  $('seed').setAttribute('aria-invalid', 'false');
  showError('bar-error', '');
  return Number(raw);
}

export function readSpeed() {
  const v = Math.round(Number($('speed').value));
  if (!(v >= 1 && v <= 5000)) {
    showError('bar-error', 'Speed: between 1 and 5000 iterations per frame.');
    $('speed').setAttribute('aria-invalid', 'true');
    return null;
  }
  $('speed').setAttribute('aria-invalid', 'false');
  return v;
}

/** The run length ("Stop at … updates"): null when empty (never), undefined when refused. */
export function readUntil() {
  const raw = $('until').value.trim();
  if (raw === '') {
    $('until').setAttribute('aria-invalid', 'false');
    return null;
  }
  if (!/^\d+$/.test(raw) || !(Number(raw) >= 1 && Number(raw) <= 100000)) {
    showError('bar-error', 'Stop at: a whole number of updates between 1 and 100000, or empty (never).');
    $('until').setAttribute('aria-invalid', 'true');
    return undefined;
  }
  $('until').setAttribute('aria-invalid', 'false');
  return Number(raw);
}

export function writeUrl() {
  return writeUrlState(state.settings, state.wasm.fields, defaultsFor(state.settings.env));
}

export function showEnvTabs(env) {
  for (const b of envTabs()) b.setAttribute('aria-pressed', b.dataset.env === env ? 'true' : 'false');
}

/** The preset buttons (pressed: the preset the settings are) and the preset's note. */
export function showPresets() {
  const key = state.settings ? state.settings.preset : null;
  if (presetNamed(key) && presetNamed(key).curiosity) $('cur-setting').value = key;
  for (const b of /** @type {HTMLButtonElement[]} */ ([...document.querySelectorAll('button[data-preset]')])) {
    b.setAttribute('aria-pressed', b.dataset.preset === key ? 'true' : 'false');
  }
  const p = presetNamed(key);
  $('preset-note').textContent = p ? p.note : '';
}

/**
 * Whose default a field's is, from its help ("[paper: 28]"): the paper's, or babble's (the
 * interest model, the choice box scale).
 * @param {import('./state.js').FieldInfo} f
 */
function originNote(f) {
  const span = document.createElement('span');
  span.className = 'field-origin';
  const m = /\[paper: ([^;\]]+)/.exec(f.help);
  if (f.key === 'sm_model') span.textContent = `default ${f.default}: the paper's; nn on the playground (babble's, as babble run: the mixture does not learn it)`;
  else if (f.key === 'interest_model') span.textContent = `default ${f.default}: babble's (Section IV + 20 % uniform goals + the reach gate); the preset paper is Section IV as written`;
  else if (f.key === 'choice_scale') span.textContent = 'default 1: the paper\'s box (the scale is a study factor of babble\'s; for the motor strategies it widens the motor box, see above)';
  else if (m && m[1].trim() === String(f.default)) span.textContent = `default ${f.default}: the paper's`;
  else if (m) span.textContent = `default ${f.default}: babble's (the paper: ${m[1].trim()})`;
  return span;
}

/** The controls the core's tables make: the strategies' options (each with its one-line explanation) and the Advanced fold's rows. */
export function buildControls() {
  const select = $('strategy');
  const option = (s) => {
    const o = new Option(s.label, s.name);
    o.title = strategyExplanation(s);
    return o;
  };
  // Table I, then the modular strategies (not in the paper: docs/modules.md) in a group of their own.
  const modular = document.createElement('optgroup');
  modular.label = 'by modules (the playground)';
  modular.append(...state.wasm.modular.map(option));
  // ADAPTIVE-RIAC (not in the paper: docs/adaptive.md) chooses its choice space, M or S, as it runs.
  const adaptive = document.createElement('optgroup');
  adaptive.label = 'choosing its choice space';
  adaptive.append(...state.wasm.adaptive.map(option));
  select.replaceChildren(...state.wasm.strategies.map(option), modular, adaptive);
  // The environment tabs, from the core's list, before the tabs bar's other buttons.
  document.querySelector('.tabs').prepend(...state.wasm.envs.map((e) => {
    const b = document.createElement('button');
    Object.assign(b, { type: 'button', id: `tab-${e.name}`, textContent: e.label });
    b.dataset.env = e.name;
    b.setAttribute('aria-pressed', 'false');
    return b;
  }));

  buildParamInputs($('param-grid'), commonFields());
  for (const f of commonFields()) $(`h-${f.key}`).after(originNote(f));
}
