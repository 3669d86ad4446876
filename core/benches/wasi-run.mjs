// Runs a wasm32-wasip1 benchmark under Node: `node --no-warnings core/benches/wasi-run.mjs FILE.wasm [ARGS…]`
// (docs/benchmarks.md, "f32 lanes for the E-step's log-densities").
import { readFile } from 'node:fs/promises';
import { WASI } from 'node:wasi';
const [file, ...args] = process.argv.slice(2);
const wasi = new WASI({ version: 'preview1', args: [file, ...args], env: {} });
const { instance } = await WebAssembly.instantiate(await readFile(file), wasi.getImportObject());
wasi.start(instance);
