// Loading the wasm module, served (fetch) or inlined (the single-file build sets
// globalThis.BABBLE_WASM_B64). The glue (`pkg/babble_web.js`, wasm-bindgen's
// no-modules target) is a classic script that defines globalThis.wasm_bindgen.

function base64Bytes(b64) {
  const bin = atob(b64);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  return bytes;
}

async function compileBytes(bytes) {
  try {
    return await WebAssembly.compile(bytes);
  } catch (e) {
    throw new Error(`this browser cannot compile the lab's WebAssembly (it needs WebAssembly SIMD: Chrome or Edge 91+, Firefox 89+, Safari 16.4+): ${e.message}`);
  }
}

async function compileWasm() {
  if (globalThis.BABBLE_WASM_B64) return compileBytes(base64Bytes(globalThis.BABBLE_WASM_B64));
  const url = new URL('pkg/babble_web_bg.wasm', document.baseURI);
  const response = await fetch(url);
  if (!response.ok) throw new Error(`cannot load ${url}: HTTP ${response.status}`);
  return compileBytes(await response.arrayBuffer());
}

/**
 * The glue's namespace (its classes: Lab, BabblingLab), or undefined before the glue is loaded.
 * The no-modules glue declares `let wasm_bindgen` at the top level of a classic script: visible
 * to modules as a global binding, not as a property of globalThis.
 */
export function babbleGlue() {
  return typeof wasm_bindgen !== 'undefined' ? wasm_bindgen : globalThis.wasm_bindgen; // eslint-disable-line no-undef
}

/**
 * Loads the module once; returns { Lab, module } (module: a WebAssembly.Module, for the workers).
 * @returns {Promise<{Lab: typeof wasm_bindgen.Lab, module: WebAssembly.Module}>}
 */
export async function loadBabble() {
  const wb = babbleGlue();
  if (!wb) throw new Error('the wasm glue (pkg/babble_web.js) is missing: run `make serve` or `make dist`');
  const module = await compileWasm();
  await wb({ module_or_path: module });
  return { Lab: wb.Lab, module };
}

const workerUrls = new Map();

/**
 * A worker running js/NAME.js (`worker`: the comparison; `runner`: the running agent;
 * `tooluse-runner`: the tool-use scene's run):
 * from its file when served, from the inlined sources (#NAME-src after the glue) in the
 * single-file build (one Blob URL per source, made once and reused).
 * @param {'worker' | 'runner' | 'tooluse-runner'} name
 * @returns {Worker}
 */
export function makeWorker(name = 'worker') {
  const inlined = document.getElementById(`${name}-src`);
  if (inlined) {
    if (!workerUrls.has(name)) {
      const glue = document.getElementById('glue-src').textContent;
      workerUrls.set(name, URL.createObjectURL(new Blob([glue, '\n', inlined.textContent], { type: 'text/javascript' })));
    }
    return new Worker(workerUrls.get(name));
  }
  return new Worker(new URL(`js/${name}.js`, document.baseURI));
}
