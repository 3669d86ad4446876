// The Advanced fold: one input per common field of the core's table (`Lab.fields()`),
// generated, so that a field added to the core appears here. Each row: the symbol
// (label), the input, the field's help and, when the core refuses the value, its message.
import { $, showError } from './dom.js';

/** @typedef {import('./state.js').FieldInfo} FieldInfo */

/** "K_SM" → K<sub>SM</sub> (a one-letter symbol with a subscript); other symbols as they are. */
function symbolNodes(symbol) {
  const m = /^(\p{L})_(\w+)$/u.exec(symbol);
  if (!m) return [document.createTextNode(symbol)];
  const sub = document.createElement('sub');
  sub.textContent = m[2];
  return [document.createTextNode(m[1]), sub];
}

/**
 * Fills the fold's grid with the fields' rows (label, input, help and error message).
 * @param {HTMLElement} grid
 * @param {FieldInfo[]} fields
 */
export function buildParamInputs(grid, fields) {
  grid.replaceChildren();
  for (const f of fields) {
    const label = document.createElement('label');
    label.htmlFor = `p-${f.key}`;
    label.title = f.help;
    label.append(...symbolNodes(f.symbol));
    let input;
    if (f.kind === 'choice') {
      // A named choice (the interest model): a menu of the core's names.
      input = document.createElement('select');
      for (const name of f.options) {
        const o = document.createElement('option');
        o.value = name;
        o.textContent = name;
        input.append(o);
      }
    } else {
      input = document.createElement('input');
      input.type = 'number';
      input.step = f.kind === 'count' ? '1' : 'any';
      input.inputMode = f.kind === 'count' ? 'numeric' : 'decimal';
    }
    input.id = `p-${f.key}`;
    input.name = f.key;
    input.title = f.help;
    input.setAttribute('aria-describedby', `h-${f.key}`);
    const note = document.createElement('div');
    note.className = 'field-note';
    const help = document.createElement('span');
    help.className = 'field-help';
    help.id = `h-${f.key}`;
    help.textContent = f.help;
    const error = document.createElement('span');
    error.className = 'field-error';
    error.id = `e-${f.key}`;
    error.setAttribute('role', 'alert');
    note.append(help, error);
    grid.append(label, input, note);
  }
}

/**
 * Sets the inputs to `params` (an absent value shows as empty).
 * @param {FieldInfo[]} fields
 * @param {Record<string, number>} params
 */
export function fillParamInputs(fields, params) {
  for (const f of fields) {
    const v = params[f.key];
    $(`p-${f.key}`).value = v === undefined || v === null ? '' : String(v);
  }
}

/**
 * The inputs' values; `errors` names the inputs that hold no number.
 * @param {FieldInfo[]} fields
 * @returns {{params: Record<string, number>, errors: Record<string, string>}}
 */
export function readParamInputs(fields) {
  /** @type {Record<string, number>} */
  const params = {};
  /** @type {Record<string, string>} */
  const errors = {};
  for (const f of fields) {
    const raw = $(`p-${f.key}`).value.trim();
    if (f.kind === 'choice') {
      if (f.options.includes(raw)) params[f.key] = raw;
      else errors[f.key] = `choose one of ${f.options.join(', ')}`;
    } else if (raw === '' || !Number.isFinite(Number(raw))) errors[f.key] = 'enter a number';
    else params[f.key] = Number(raw);
  }
  return { params, errors };
}

/**
 * Shows each field's message (or none) next to its input.
 * @param {FieldInfo[]} fields
 * @param {Record<string, string>} errors  messages by field key
 */
export function markParamInputs(fields, errors) {
  for (const f of fields) {
    const input = $(`p-${f.key}`);
    const msg = errors[f.key] || '';
    showError(`e-${f.key}`, msg);
    input.setAttribute('aria-invalid', msg ? 'true' : 'false');
    input.setAttribute('aria-describedby', msg ? `e-${f.key} h-${f.key}` : `h-${f.key}`);
  }
}
