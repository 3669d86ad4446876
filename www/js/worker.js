// "Compare strategies": one worker of a pool (js/compare.js) that runs a group of the
// comparison's runs at a time, as the page hands them out (one seed's runs of every
// strategy, js/compare.js says why), advancing them in turn — one sensorimotor update of
// each — and streaming each run's learning curve point by point, so that the page draws the
// bands while the runs go. A classic worker: served, it imports the wasm glue; in the
// single-file build the glue is prepended to this source.
// Messages in: { type: 'init', module (WebAssembly.Module) }, then
//   { type: 'group', env, config (flat), updates, every, runs: [{ id, strategy, seed }] } per group
//   (the comparison), or { type: 'run', id, env, config, strategy, seed, updates, every }, a
//   group of one run ("Does curiosity help?", js/curiosity.js).
// Messages out: { type: 'ready' } once the module is instantiated;
//   { type: 'point', id, updates, error, ms } for each evaluation of a run (ms: the time spent
//   on that run so far, its updates and evaluations only); { type: 'done', id, curve:
//   {updates, mean_error, coverage}, ms, memory } at a run's end (memory: the bytes of this
//   worker's wasm memory then, which never shrinks: the peak of its groups so far);
//   { type: 'error', id, message }. Cancelling = the page terminates the workers.
/* global wasm_bindgen, importScripts */
if (typeof wasm_bindgen === 'undefined') importScripts('../pkg/babble_web.js');

/**
 * @typedef {{type: 'group', env: string, config: Record<string, number | string>,
 *   updates: number, every: number, runs: {id: number, strategy: string, seed: number}[]}} GroupJob
 */

/** @type {Promise<any> | null} the module's exports once instantiated */
let ready = null;
/** @type {WebAssembly.Memory | null} */
let memory = null;

/** @param {GroupJob} job */
function runGroup(job) {
  const { Lab } = wasm_bindgen;
  /** @type {{id: number, lab: wasm_bindgen.Lab, sent: number, ms: number}[]} */
  const live = [];
  try {
    for (const r of job.runs) {
      const config = Object.assign({}, job.config, { strategy: r.strategy });
      // The run's length: the core plans α over it (planned_updates = updates).
      live.push({ id: r.id, lab: new Lab(job.env, config, r.seed, job.every, job.updates), sent: 0, ms: 0 });
    }
    while (live.length) {
      for (let k = 0; k < live.length; k++) {
        const run = live[k];
        const t0 = performance.now();
        const fresh = run.lab.runUpdate() > 0 ? run.lab.curve(run.sent) : null;
        run.ms += performance.now() - t0;
        if (fresh) {
          for (let i = 0; i < fresh.updates.length; i++) {
            self.postMessage({ type: 'point', id: run.id, updates: fresh.updates[i], error: fresh.mean_error[i], ms: run.ms });
          }
          run.sent += fresh.updates.length;
        }
        if (run.lab.isFinished()) {
          self.postMessage({ type: 'done', id: run.id, curve: run.lab.curve(), ms: run.ms, memory: memory ? memory.buffer.byteLength : null });
          run.lab.free();
          live.splice(k--, 1);
        }
      }
    }
  } finally {
    for (const run of live) run.lab.free();
  }
}

self.onmessage = async (event) => {
  const m = event.data;
  try {
    if (m.type === 'init') {
      ready = wasm_bindgen({ module_or_path: m.module });
      const exports = await ready;
      memory = exports && exports.memory ? exports.memory : null;
      self.postMessage({ type: 'ready' });
    } else if (m.type === 'group') {
      await ready;
      runGroup(m);
    } else if (m.type === 'run') {
      await ready;
      runGroup({ type: 'group', env: m.env, config: m.config, updates: m.updates, every: m.every, runs: [{ id: m.id, strategy: m.strategy, seed: m.seed }] });
    }
  } catch (e) {
    self.postMessage({ type: 'error', id: m.runs && m.runs.length ? m.runs[0].id : m.id, message: String(e && e.message ? e.message : e) });
  }
};
