// What the end-to-end tests share: a static server on 127.0.0.1 (an ephemeral port) and
// Debian's Chromium through playwright-core.
import { createServer } from 'node:http';
import { readFile } from 'node:fs/promises';
import { extname, join, normalize, resolve, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const here = dirname(fileURLToPath(import.meta.url));
export const root = resolve(here, '../..');
export const www = join(root, 'www');
export const dist = join(root, 'dist');
export const shots = join(here, 'screenshots');
export const MIME = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.css': 'text/css', '.wasm': 'application/wasm', '.png': 'image/png', '.json': 'application/json' };

/**
 * Serves the folder `dir` on 127.0.0.1; every response carries `headers` (for example a
 * content security policy). Resolves to { origin, close }.
 * @param {string} dir
 * @param {Record<string, string>} [headers]
 */
export async function serve(dir, headers = {}) {
  const server = createServer(async (req, res) => {
    const path = normalize(decodeURIComponent(new URL(req.url, 'http://x').pathname)).replace(/^(\.\.[/\\])+/, '');
    const file = join(dir, path.endsWith('/') ? `${path}index.html` : path);
    try {
      const body = await readFile(file);
      res.writeHead(200, { 'content-type': MIME[extname(file)] || 'application/octet-stream', 'cache-control': 'no-store', ...headers });
      res.end(body);
    } catch {
      res.writeHead(404);
      res.end('not found');
    }
  });
  await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
  return { origin: `http://127.0.0.1:${server.address().port}`, close: () => server.close() };
}

/** Headless Chromium (`CHROMIUM`, default /usr/bin/chromium). */
export function launch() {
  return chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--allow-file-access-from-files'],
  });
}

/**
 * Waits until `check()` (async) resolves to a truthy value, polled every 50 ms. The tests wait
 * this way, reading the page with `page.evaluate` (run through the DevTools protocol), because
 * `page.waitForFunction` evaluates its predicate with `eval`, which the page's content security
 * policy refuses.
 * @param {() => Promise<any>} check
 * @param {number} [timeout] ms
 * @param {string} [what] for the timeout's message
 */
export async function waitFor(check, timeout = 30000, what = String(check)) {
  const end = Date.now() + timeout;
  for (;;) {
    if (await check()) return;
    if (Date.now() > end) throw new Error(`timed out after ${timeout} ms waiting for ${what.slice(0, 200)}`);
    await new Promise((ok) => setTimeout(ok, 50));
  }
}
