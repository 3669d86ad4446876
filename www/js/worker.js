// "Compare strategies": runs the strategies it is given (the page sends the names
// of Lab.strategies(), Table I) over several seeds off the main thread. A classic
// worker: served, it imports the wasm glue; in the single-file build the glue is
// prepended to this source.
// Message in: { module (WebAssembly.Module), env, config (flat), strategies: [name, …],
//               seeds: [..], updates, every }. Messages out: { type: 'progress', done, total (in updates),
//               strategy, seed, updates, error } after each evaluation,
//               { type: 'result', runs: [{strategy, seed, curve, updates: [..], errors: [..]}],
//                 summary: [{strategy, updates, error_mean, error_std, …}] } (the core's summary),
//               { type: 'error', message }. Cancelling = the page terminates the worker.
/* global wasm_bindgen, importScripts */
if (typeof wasm_bindgen === 'undefined') importScripts('../pkg/babble_web.js');

/**
 * @typedef {{module: WebAssembly.Module, env: string, config: Record<string, number>,
 *   strategies: string[], seeds: number[], updates: number, every: number}} CompareJob
 */

/** @param {MessageEvent<CompareJob>} event */
self.onmessage = async (event) => {
  const job = event.data;
  try {
    await wasm_bindgen({ module_or_path: job.module });
    const { Lab } = wasm_bindgen;
    // Progress in updates; the core session evaluates on its own schedule.
    const total = job.strategies.length * job.seeds.length * job.updates;
    let done = 0;
    const runs = [];
    for (const strategy of job.strategies) {
      for (const seed of job.seeds) {
        const config = Object.assign({}, job.config, { strategy, planned_updates: job.updates });
        /** @type {wasm_bindgen.Lab} */
        const lab = new Lab(job.env, config, seed, job.every);
        let t = performance.now();
        while (!lab.isFinished()) {
          lab.runUpdate();
          done++;
          const now = performance.now();
          if (now - t > 50 || done === total) {
            const s = lab.snapshot();
            self.postMessage({ type: 'progress', done, total, strategy, seed, updates: s.updates, error: s.error });
            t = now;
          }
        }
        const curve = lab.curve();
        lab.free();
        runs.push({ strategy, seed, curve, updates: curve.updates, errors: curve.mean_error });
      }
    }
    self.postMessage({ type: 'result', runs, summary: Lab.summarise(runs) });
  } catch (e) {
    self.postMessage({ type: 'error', message: String(e && e.message ? e.message : e) });
  }
};
