// The run lives in the URL, so that a link reproduces it:
// ?env=vocal&strategy=sagg-riac&seed=7&speed=400&k_sm=28… (a field only when it differs
// from the paper's value). Any key of the core's table of fields is read. `updates` is the
// run length (the run pauses there), `preset` one of the paper's figures (js/presets.js).

/**
 * @typedef {import('./state.js').Settings} Settings
 * @typedef {import('./state.js').FieldInfo} FieldInfo
 */

/**
 * Reads the query string (missing or unknown → null; a field's value as Number(), so that a
 * value that is not a number reaches the form and its message).
 * @param {string} search  `location.search`
 * @param {{envs: string[], strategies: string[], fields: FieldInfo[], presets: string[]}} known  what the page accepts
 * @returns {{env: string | null, strategy: string | null, seed: number | null, speed: number | null,
 *   until: number | null, preset: string | null, params: Record<string, number>, embed: boolean, play: boolean}}
 */
export function readUrlState(search, known) {
  const q = new URLSearchParams(search);
  /** @type {Record<string, number>} */
  const params = {};
  for (const f of known.fields) {
    if (q.has(f.key) && q.get(f.key) !== '') params[f.key] = f.kind === 'choice' ? q.get(f.key) : Number(q.get(f.key));
  }
  const env = known.envs.includes(q.get('env')) ? q.get('env') : null;
  const strategy = known.strategies.includes(q.get('strategy')) ? q.get('strategy') : null;
  const seed = q.has('seed') && /^\d+$/.test(q.get('seed')) ? Number(q.get('seed')) : null;
  const speed = q.has('speed') && /^\d+$/.test(q.get('speed')) ? Number(q.get('speed')) : null;
  const until = q.has('updates') && /^[1-9]\d*$/.test(q.get('updates')) ? Number(q.get('updates')) : null;
  const preset = known.presets.includes(q.get('preset')) ? q.get('preset') : null;
  return { env, strategy, seed, speed, until, preset, params, embed: q.get('embed') === '1', play: q.get('play') === '1' };
}

/**
 * Writes the settings into the URL (replaceState: no history entry per change).
 * @param {Settings} s
 * @param {FieldInfo[]} fields  the core's fields, in the order the URL lists them
 * @param {Record<string, number>} defaults  the paper's values (left out of the URL)
 * @returns {string} the URL written
 */
export function writeUrlState(s, fields, defaults) {
  const q = new URLSearchParams();
  if (s.preset) q.set('preset', s.preset);
  q.set('env', s.env);
  q.set('strategy', s.strategy);
  q.set('seed', String(s.seed));
  q.set('speed', String(s.speed));
  if (s.until) q.set('updates', String(s.until));
  for (const { key } of fields) {
    if (s.params[key] !== undefined && s.params[key] !== defaults[key]) q.set(key, String(s.params[key]));
  }
  if (s.embed) q.set('embed', '1');
  const url = `${location.pathname}?${q.toString()}${location.hash}`;
  try {
    history.replaceState(null, '', url);
  } catch (_) {
    // file:// pages in some browsers refuse replaceState; the state just is not in the URL then.
  }
  return url;
}
