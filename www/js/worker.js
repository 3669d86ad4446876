// "Compare strategies": runs the four strategies of Table I over several seeds
// off the main thread. A classic worker: served, it imports the wasm glue;
// in the single-file build the glue is prepended to this source.
// Message in: { module (WebAssembly.Module), env, config, strategies, seeds: [..],
//               updates, every }. Messages out: { type: 'progress', done, total,
//               strategy, seed, updates, error } after each evaluation,
//               { type: 'result', runs: [{strategy, seed, updates: [..], errors: [..]}] },
//               { type: 'error', message }. Cancelling = the page terminates the worker.
/* global wasm_bindgen, importScripts */
if (typeof wasm_bindgen === 'undefined') importScripts('../pkg/babble_web.js');

self.onmessage = async (event) => {
  const job = event.data;
  try {
    await wasm_bindgen({ module_or_path: job.module });
    const { Lab } = wasm_bindgen;
    const evals = Math.ceil(job.updates / job.every);
    const total = job.strategies.length * job.seeds.length * evals;
    let done = 0;
    const runs = [];
    for (const strategy of job.strategies) {
      for (const seed of job.seeds) {
        const config = Object.assign({}, job.config, { strategy, planned_updates: job.updates });
        const lab = new Lab(job.env, config, seed);
        const smStep = lab.config().sm_step;
        const run = { strategy, seed, updates: [], errors: [] };
        let t = performance.now();
        for (let k = 1; k <= evals; k++) {
          const target = Math.min(job.updates, k * job.every);
          lab.step(target * smStep - lab.snapshot().iteration);
          const error = lab.evaluate();
          run.updates.push(target);
          run.errors.push(error);
          done++;
          const now = performance.now();
          if (now - t > 50 || done === total) {
            self.postMessage({ type: 'progress', done, total, strategy, seed, updates: target, error });
            t = now;
          }
        }
        lab.free();
        runs.push(run);
      }
    }
    self.postMessage({ type: 'result', runs });
  } catch (e) {
    self.postMessage({ type: 'error', message: String(e && e.message ? e.message : e) });
  }
};
