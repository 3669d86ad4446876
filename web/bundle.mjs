// Writes the single self-contained page: `node web/bundle.mjs www dist/babble.html`.
// Inlines style.css, the wasm glue (classic script), the wasm itself (base64),
// the workers' sources (js/worker.js, the comparison, js/runner.js, the
// running agent, and js/tooluse-runner.js, the tool-use scene's run: each
// becomes a Blob worker with the glue prepended, see makeWorker in
// js/wasm.js) and the page's ES modules, joined in dependency order with their
// `import` lines dropped and `export` keywords stripped (the modules are
// written for that: named imports of unique top-level names, one module per
// file, no default exports). Opens from file://.
// Its content security policy is index.html's with hashes in place of 'self' (below).
import { readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { createHash } from 'node:crypto';
import { join, dirname } from 'node:path';

const [www, out] = process.argv.slice(2);
if (!www || !out) {
  console.error('usage: node web/bundle.mjs <www dir> <out.html>');
  process.exit(2);
}
const read = (p) => readFileSync(join(www, p), 'utf8');

// The modules in dependency order, starting from js/main.js.
function collect(path, seen, order) {
  if (seen.has(path)) return;
  seen.add(path);
  const src = read(path);
  for (const m of src.matchAll(/^import\s+\{[^}]*\}\s+from\s+'(\.\/[^']+)';\s*$/gm)) {
    collect(join(dirname(path), m[1]), seen, order);
  }
  if (/^import\s/m.test(src.replace(/^import\s+\{[^}]*\}\s+from\s+'\.\/[^']+';\s*$/gm, ''))) {
    throw new Error(`${path}: only "import { … } from './x.js';" lines can be bundled`);
  }
  if (/^export\s+default/m.test(src)) throw new Error(`${path}: no default exports`);
  order.push(path);
}
const order = [];
collect('js/main.js', new Set(), order);
const modules = order
  .map((p) => `// ---- ${p}\n` + read(p)
    .replace(/^import\s+\{[^}]*\}\s+from\s+'[^']+';\s*$/gm, '')
    .replace(/^export\s+(?=(async\s+)?function|const|let|class)/gm, ''))
  .join('\n');

const safe = (s, what) => {
  if (/<\/script/i.test(s)) throw new Error(`${what} contains "</script": cannot inline`);
  return s;
};
const glue = safe(read('pkg/babble_web.js'), 'the glue');
const workers = ['worker', 'runner', 'tooluse-runner'].map((name) => [name, safe(read(`js/${name}.js`), `js/${name}.js`)]);
const wasm = readFileSync(join(www, 'pkg/babble_web_bg.wasm')).toString('base64');
const css = read('style.css');
// The committed comparisons (www/data/, copied from docs/ by `make wasm`), minified: JSON
// script elements, data the page parses (js/compare.js), never run.
const data = readdirSync(join(www, 'data')).map((f) => /^compare-(.+)\.json$/.exec(f)).filter(Boolean).map((m) => m[1]).sort().map((env) => [env, safe(JSON.stringify(JSON.parse(read(`data/compare-${env}.json`))), `data/compare-${env}.json`)]);

let html = read('index.html');
const replace = (from, to) => {
  if (!html.includes(from)) throw new Error(`index.html has no ${from}`);
  html = html.replace(from, () => to);
};
replace('<link rel="stylesheet" href="style.css">', `<style>\n${css}</style>`);
replace('<script src="pkg/babble_web.js"></script>',
  `<script id="glue-src">\n${glue}\n</script>\n` +
  `<script>globalThis.BABBLE_WASM_B64 = "${wasm}";</script>\n` +
  workers.map(([name, src]) => `<script type="text/plain" id="${name}-src">\n${src}\n</script>`).join('\n') + '\n' +
  data.map(([env, json]) => `<script type="application/json" id="data-compare-${env}">${json}</script>`).join('\n'));
replace('<script type="module" src="js/main.js"></script>', `<script type="module">\n${safe(modules, 'the modules')}\n</script>`);

// The content security policy of index.html, with hashes instead of 'self': the inline
// scripts that run (the glue, the base64 wasm, the modules; the workers' sources are
// type="text/plain" data) and the inline style by their SHA-256; the workers are Blob URLs
// (worker-src blob:; a Blob worker inherits this policy, so its WebAssembly needs the
// 'wasm-unsafe-eval' of script-src); nothing is fetched (connect-src 'none').
const sha = (text) => `'sha256-${createHash('sha256').update(text, 'utf8').digest('base64')}'`;
const scripts = [...html.matchAll(/<script(?![^>]*type="(?:text\/plain|application\/json)")[^>]*>([\s\S]*?)<\/script>/g)].map((m) => sha(m[1]));
const styles = [...html.matchAll(/<style>([\s\S]*?)<\/style>/g)].map((m) => sha(m[1]));
const meta = /<meta http-equiv="Content-Security-Policy" content="([^"]*)">/;
const policy = meta.exec(html);
if (!policy) throw new Error('index.html has no Content-Security-Policy meta tag');
const directives = new Map(policy[1].split(';').map((d) => d.trim()).filter(Boolean).map((d) => {
  const [name, ...values] = d.split(/\s+/);
  return [name, values];
}));
const hashed = (name, values) => {
  if (!directives.has(name)) throw new Error(`the policy has no ${name}`);
  directives.set(name, values);
};
hashed('script-src', [...scripts, "'wasm-unsafe-eval'"]);
hashed('style-src', styles);
hashed('worker-src', ['blob:']);
hashed('img-src', ['data:', 'blob:']);
hashed('connect-src', ["'none'"]);
const single = [...directives].map(([name, values]) => `${name} ${values.join(' ')}`).join('; ');
html = html.replace(meta, () => `<meta http-equiv="Content-Security-Policy" content="${single}">`);
writeFileSync(out, html);
console.log(`${out}: ${(html.length / 1024).toFixed(0)} KiB (wasm ${(wasm.length * 0.75 / 1024).toFixed(0)} KiB, modules ${order.join(', ')})`);
