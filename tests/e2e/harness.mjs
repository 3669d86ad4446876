// The launch helpers of the end-to-end tests, shared by the test files: a static server
// for www/ on 127.0.0.1 (an ephemeral port), Debian's Chromium through playwright-core,
// pages that record console errors, page errors and requests leaving the origin, and the
// page's one test hook (window.__babbleTestHook, www/js/testhook.js).
import assert from 'node:assert/strict';
import { createServer } from 'node:http';
import { readFile, mkdir } from 'node:fs/promises';
import { extname, join, normalize, resolve, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const here = dirname(fileURLToPath(import.meta.url));
export const root = resolve(here, '../..');
const www = join(root, 'www');
export const shots = join(here, 'screenshots');
const MIME = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.css': 'text/css', '.wasm': 'application/wasm', '.png': 'image/png', '.json': 'application/json' };

/** Starts the server and the browser: `{ origin, browser, close() }`. */
export async function launch() {
  await mkdir(shots, { recursive: true });
  const server = createServer(async (req, res) => {
    const path = normalize(decodeURIComponent(new URL(req.url, 'http://x').pathname)).replace(/^(\.\.[/\\])+/, '');
    const file = join(www, path.endsWith('/') ? `${path}index.html` : path);
    try {
      const body = await readFile(file);
      res.writeHead(200, { 'content-type': MIME[extname(file)] || 'application/octet-stream', 'cache-control': 'no-store' });
      res.end(body);
    } catch {
      res.writeHead(404);
      res.end('not found');
    }
  });
  await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
  const origin = `http://127.0.0.1:${server.address().port}`;
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--allow-file-access-from-files'],
  });
  return {
    origin,
    browser,
    async close() {
      await browser.close();
      server.close();
    },
  };
}

/** The page's test hook snapshot. */
export const probe = (page) => page.evaluate(() => window.__babbleTestHook.snapshot());

/** Waits until `predicate(snapshot, arg)` holds in the page (the predicate is sent as source and runs there). */
export function until(page, predicate, arg = null, timeout = 60000) {
  const expression = `(() => { const h = window.__babbleTestHook; return !!h && !!(${predicate})(h.snapshot(), ${JSON.stringify(arg)}); })()`;
  return page.waitForFunction(expression, null, { timeout });
}

/**
 * Opens `path` on the server (or `url`), after `init` (a function run in the page before its
 * scripts, e.g. a spy); records console errors, page errors and foreign requests; waits
 * until the page is ready.
 */
export async function open(env, path, { viewport = { width: 1280, height: 1000 }, url, init } = {}) {
  const context = await env.browser.newContext({ viewport });
  if (init) await context.addInitScript(init);
  const page = await context.newPage();
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('request', (r) => {
    const u = r.url();
    const own = url ? u.startsWith('file:') : u.startsWith(env.origin);
    if (!own && !u.startsWith('data:') && !u.startsWith('blob:')) problems.push(`foreign request: ${u}`);
  });
  await page.goto(url || `${env.origin}${path}`);
  await until(page, (s) => s.ready !== 'starting', null, 20000);
  assert.equal((await probe(page)).ready, 'ready', `the page did not start: ${await page.textContent('#bar-error')}`);
  return { page, context, problems };
}

/** Opens a page, runs `body`, always saves a screenshot, then fails on any recorded problem. */
export async function withPage(env, name, path, opts, body) {
  const t = await open(env, path, opts);
  try {
    await body(t);
  } finally {
    await t.page.screenshot({ path: join(shots, `${name}.png`), fullPage: true }).catch(() => {});
    await t.context.close();
  }
  assert.deepEqual(t.problems, [], 'console errors, page errors or foreign requests');
}

/** Waits until the runner has done everything the page asked and the page shows it. */
export const settle = (page) => until(page, (s) => s.idle);
