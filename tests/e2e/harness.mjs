// The end-to-end tests' shared harness: serves www/ on 127.0.0.1 (an ephemeral port),
// launches Debian's Chromium through playwright-core, and opens pages that record every
// console error, page error and request that leaves the origin. Each test file calls
// `before(startHarness)` and `after(stopHarness)` (node --test runs each file in its own process).
import assert from 'node:assert/strict';
import { createServer } from 'node:http';
import { readFile, mkdir, stat } from 'node:fs/promises';
import { extname, join, normalize, resolve, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const here = dirname(fileURLToPath(import.meta.url));
/** The repository's root, and the folder of the screenshots (git-ignored). */
export const root = resolve(here, '../..');
const www = join(root, 'www');
export const shots = join(here, 'screenshots');
const MIME = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.css': 'text/css', '.wasm': 'application/wasm', '.png': 'image/png', '.json': 'application/json' };

let server;
let origin;
let browser;

/** Serves www/ and launches the browser. */
export async function startHarness() {
  await mkdir(shots, { recursive: true });
  await stat(join(www, 'pkg/babble_web_bg.wasm')).catch(() => {
    throw new Error('www/pkg is missing: run `make wasm` (or `make test-e2e`) first');
  });
  server = createServer(async (req, res) => {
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
  origin = `http://127.0.0.1:${server.address().port}`;
  browser = await chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--allow-file-access-from-files'],
  });
}

/** Closes the browser and the server. */
export async function stopHarness() {
  await browser?.close();
  server?.close();
}

/**
 * What the page shows, as plain values, read through its one test hook
 * (`window.__babbleTestHook.snapshot()`, www/js/testhook.js): ready, env, iteration, updates,
 * coverage, idle, frames, views, drawMs, runnerStepMs, runnerBusyMs, fig2Panels, compare, compareCurves.
 */
export const probe = (page) => page.evaluate(() => window.__babbleTestHook.snapshot());

/** Waits until `predicate(snapshot, arg)` holds in the page (the predicate is sent as source and runs there). */
export function until(page, predicate, arg = null, timeout = 60000) {
  const expression = `(() => { const h = window.__babbleTestHook; return !!h && !!(${predicate})(h.snapshot(), ${JSON.stringify(arg)}); })()`;
  return page.waitForFunction(expression, null, { timeout });
}

/** A page that records console errors, page errors and foreign requests. */
export async function open(path, { viewport = { width: 1280, height: 1000 }, dpr = 1, url } = {}) {
  const context = await browser.newContext({ viewport, deviceScaleFactor: dpr, acceptDownloads: true });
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
