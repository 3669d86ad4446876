// The page state lives in the URL, so that a link reproduces a run.

export const PARAM_FIELDS = ['k_sm', 'sm_step', 'alpha_start', 'alpha_end', 'planned_updates', 'k_i', 'im_step'];
export const STRATEGIES = ['actuator-random', 'actuator-riac', 'sagg-random', 'sagg-riac'];
export const ENVS = ['arm', 'vocal'];

/** Reads { env, strategy, seed, speed, params, embed, play } from the query string (missing → null). */
export function readUrlState(search) {
  const q = new URLSearchParams(search);
  const params = {};
  for (const f of PARAM_FIELDS) {
    if (q.has(f) && q.get(f) !== '') params[f] = Number(q.get(f));
  }
  const env = ENVS.includes(q.get('env')) ? q.get('env') : null;
  const strategy = STRATEGIES.includes(q.get('strategy')) ? q.get('strategy') : null;
  const seed = q.has('seed') && /^\d+$/.test(q.get('seed')) ? Number(q.get('seed')) : null;
  const speed = q.has('speed') && /^\d+$/.test(q.get('speed')) ? Number(q.get('speed')) : null;
  return { env, strategy, seed, speed, params, embed: q.get('embed') === '1', play: q.get('play') === '1' };
}

/** Writes the state into the URL (replaceState: no history entry per change). */
export function writeUrlState(s, defaults) {
  const q = new URLSearchParams();
  q.set('env', s.env);
  q.set('strategy', s.strategy);
  q.set('seed', String(s.seed));
  q.set('speed', String(s.speed));
  for (const f of PARAM_FIELDS) {
    if (s.params[f] !== undefined && s.params[f] !== defaults[f]) q.set(f, String(s.params[f]));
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
