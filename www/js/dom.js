// Small DOM helpers shared by the page's modules.

/**
 * @param {string} id
 * @returns {any} the element (typed loosely: inputs, canvases and selects alike)
 */
export const $ = (id) => document.getElementById(id);

/** Shows `message` in the element `id` (an empty message hides it). */
export function showError(id, message) {
  const el = $(id);
  if (el) el.textContent = message || '';
}

/** The message of a thrown value (the core's errors are `Error`s naming the field). */
export function errorMessage(e) {
  return String(e && e.message ? e.message : e);
}
