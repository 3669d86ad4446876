// The end-to-end tests' shared harness: a static server on 127.0.0.1 (an ephemeral port,
// optional response headers such as a content security policy), Debian's Chromium through
// playwright-core, and pages that record every console error, page error and request that
// leaves the origin. Test files on www/ call `before(startHarness)` and `after(stopHarness)`
// (node --test runs each file in its own process); tests/e2e/hostile.test.mjs builds its own
// servers and browser from `serve` and `launch`.
//
// Every wait polls with `page.evaluate` (run through the DevTools protocol): the page carries a
// content security policy (index.html's meta tag) that refuses `eval`, which
// `page.waitForFunction` needs for its predicate.
import assert from 'node:assert/strict';
import { createServer } from 'node:http';
import { readFile, mkdir, stat } from 'node:fs/promises';
import { extname, join, normalize, resolve, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const here = dirname(fileURLToPath(import.meta.url));
/** The repository's root, the page's folders and the folder of the screenshots (git-ignored). */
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
 * Waits until `check()` (async) resolves to a truthy value, polled every 50 ms (see the top of
 * this file for why not `page.waitForFunction`).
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

let server;
let origin;
let browser;

/** Serves www/ and launches the browser. */
export async function startHarness() {
  await mkdir(shots, { recursive: true });
  await stat(join(www, 'pkg/babble_web_bg.wasm')).catch(() => {
    throw new Error('www/pkg is missing: run `make wasm` (or `make test-e2e`) first');
  });
  server = await serve(www);
  origin = server.origin;
  browser = await launch();
}

/** Closes the browser and the server. */
export async function stopHarness() {
  await browser?.close();
  server?.close();
}

/**
 * What the page shows, as plain values, read through its one test hook
 * (`window.__babbleTestHook.snapshot()`, www/js/testhook.js): ready, env, iteration, updates,
 * coverage, goalReach, goalReachShown, idle, frames, views, drawMs, runnerStepMs, runnerBusyMs, fig2Panels, compare, compareCurves,
 * the settings, soundsPlayed and audioContext.
 */
export const probe = (page) => page.evaluate(() => window.__babbleTestHook.snapshot());

/**
 * Waits until `predicate(snapshot, arg)` holds for the page's snapshot (the predicate runs here,
 * in node, on the snapshot read every 50 ms; so it sees only its two arguments).
 */
export function until(page, predicate, arg = null, timeout = 60000) {
  return waitFor(() => probe(page).then((s) => predicate(s, arg)), timeout, String(predicate));
}

/**
 * A page that records console errors, page errors and foreign requests; `init` (a function)
 * runs in the page before its scripts (a spy on a browser API, for example).
 */
export async function open(path, { viewport = { width: 1280, height: 1000 }, dpr = 1, url, init } = {}) {
  const context = await browser.newContext({ viewport, deviceScaleFactor: dpr, acceptDownloads: true });
  if (init) await context.addInitScript(init);
  const page = await context.newPage();
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('request', (r) => {
    const u = r.url();
    const own = url ? u.startsWith('file:') : u.startsWith(origin);
    if (!own && !u.startsWith('data:') && !u.startsWith('blob:')) problems.push(`foreign request: ${u}`);
  });
  await page.goto(url || `${origin}${path}`);
  await until(page, (s) => s.ready !== 'starting', null, 20000);
  assert.equal((await probe(page)).ready, 'ready', `the page did not start: ${await page.textContent('#bar-error')}`);
  return { page, context, problems };
}

/** Opens a page, runs `body`, always saves a screenshot, then fails on any recorded problem. */
export async function withPage(name, path, opts, body) {
  const t = await open(path, opts);
  try {
    await body(t);
  } finally {
    await t.page.screenshot({ path: join(shots, `${name}.png`), fullPage: true }).catch(() => {});
    await t.context.close();
  }
  assert.deepEqual(t.problems, [], 'console errors, page errors or foreign requests');
}

/** Pixel statistics of a canvas: distinct colours, share of non-background pixels, and counts near given colours. */
export async function pixelStats(page, selector, colours = {}) {
  return page.evaluate(([sel, cols]) => {
    const c = document.querySelector(sel);
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    const bg = [d[0], d[1], d[2]];
    const distinct = new Set();
    let differing = 0;
    let neutral = 0; // light, colourless pixels: the reached-point density
    let warm = 0; // red-orange-yellow pixels: the interest heatmap
    const near = Object.fromEntries(Object.keys(cols).map((k) => [k, 0]));
    const hex = (h) => [1, 3, 5].map((i) => parseInt(h.slice(i, i + 2), 16));
    const targets = Object.entries(cols).map(([k, h]) => [k, hex(h)]);
    for (let i = 0; i < d.length; i += 4) {
      distinct.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
      if (d[i] > 120 && d[i + 2] < 80 && d[i] - d[i + 2] > 80) warm++;
      if (d[i] > 110 && Math.max(d[i], d[i + 1], d[i + 2]) - Math.min(d[i], d[i + 1], d[i + 2]) < 12) neutral++;
      if (Math.abs(d[i] - bg[0]) + Math.abs(d[i + 1] - bg[1]) + Math.abs(d[i + 2] - bg[2]) > 30) differing++;
      for (const [k, t] of targets) {
        if (Math.abs(d[i] - t[0]) + Math.abs(d[i + 1] - t[1]) + Math.abs(d[i + 2] - t[2]) < 40) near[k]++;
      }
    }
    return { neutral, warm, distinct: distinct.size, differing: differing / (d.length / 4), near, width: c.width, height: c.height };
  }, [selector, colours]);
}

/** Waits until the runner has done everything the page asked (paused, nothing pending) and the page shows it. */
export const settle = (page) => until(page, (s) => s.idle);

/** The iteration of the view shown. */
export const iterationOf = async (page) => (await probe(page)).iteration;
