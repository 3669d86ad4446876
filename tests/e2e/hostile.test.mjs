// The page under hostile links and under a strict content security policy, in Debian's
// Chromium through playwright-core (the server and the browser: tests/e2e/harness.mjs).
//
// 1. Generated links (?env=…&strategy=…&k_sm=… with out-of-range, non-numeric, huge, repeated,
//    unknown and HTML/script-bearing values): the page loads, runs with the rest, lists every
//    refused parameter, and no value of the link becomes an element, a script, an event
//    handler or an attribute.
// 2. dist/ served with the policy as a header (and index.html's meta tag), and the single file
//    dist/babble.html (its meta tag, hashes in place of 'self') from file://: run, compare and
//    export with no `securitypolicyviolation` event, no console error and no request leaving
//    the origin; a script injected on purpose is blocked (the policy is really in force).
// Run: `make test-e2e`.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdir, readFile, stat } from 'node:fs/promises';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { www, dist, shots, serve, launch, waitFor } from './harness.mjs';

let browser;
let served; // www/, as `make serve` serves it (the policy as the meta tag only)
let distServed; // dist/, with the policy as a header too

/** The policy of index.html's meta tag. */
async function metaPolicy(file) {
  const m = /<meta http-equiv="Content-Security-Policy" content="([^"]*)">/.exec(await readFile(file, 'utf8'));
  assert.ok(m, `${file} carries no Content-Security-Policy meta tag`);
  return m[1];
}

before(async () => {
  await mkdir(shots, { recursive: true });
  await stat(join(dist, 'babble.html')).catch(() => { throw new Error('dist/ is missing: run `make dist` (or `make test-e2e`)'); });
  served = await serve(www);
  distServed = await serve(dist, { 'content-security-policy': await metaPolicy(join(dist, 'index.html')) });
  browser = await launch();
});

after(async () => {
  await browser?.close();
  served?.close();
  distServed?.close();
});

const probe = (page) => page.evaluate(() => window.__babbleTestHook.snapshot());

/** Waits until `predicate(snapshot)` holds (run here on the page's snapshot; see harness.waitFor). */
function until(page, predicate, timeout = 60000) {
  return waitFor(() => probe(page).then(predicate), timeout, String(predicate));
}

/**
 * A page recording console errors, page errors, dialogs, requests that leave `own` (a
 * predicate on URLs) and the `securitypolicyviolation` events of the document.
 */
async function recordingPage(own) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 1000 }, acceptDownloads: true });
  const page = await context.newPage();
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('dialog', (d) => { problems.push(`dialog: ${d.message()}`); d.dismiss().catch(() => {}); });
  const requests = [];
  page.on('request', (r) => {
    requests.push(r.url());
    const u = r.url();
    if (!own(u) && !u.startsWith('data:') && !u.startsWith('blob:')) problems.push(`foreign request: ${u}`);
  });
  page.on('worker', (w) => w.on('console', (m) => { if (m.type() === 'error') problems.push(`worker console: ${m.text()}`); }));
  await page.addInitScript(() => {
    window.__violations = [];
    document.addEventListener('securitypolicyviolation', (e) => window.__violations.push(`${e.effectiveDirective} ${e.blockedURI} ${e.sample}`));
  });
  return { context, page, problems, requests };
}

// ---- 1. hostile links -------------------------------------------------------------

const MARK = 'pwned'; // every markup payload carries it, so that it can be traced in the DOM
const MARKUP = [
  `<script>window.__${MARK}=1</script>`,
  `"><img src=x onerror="window.__${MARK}=1">`,
  `'><svg onload=window.__${MARK}=1>`,
  `javascript:window.__${MARK}=1`,
  `</textarea><iframe srcdoc="<script>parent.__${MARK}=1</script>">`,
  `{{constructor.constructor('window.__${MARK}=1')()}}`,
  '${window.__' + MARK + '=1}',
  `%3Cscript%3Ewindow.__${MARK}%3D1%3C%2Fscript%3E`,
  `${'x'.repeat(5000)}<b>${MARK}</b>`,
  `\u0000<math><mi xlink:href="javascript:${MARK}">`,
];
// Values no key takes (numbers out of every range, or not numbers as a person writes them).
const NUMBERS = ['-1', 'NaN', '1e400', '0x10', '-0.5', '1.5e9', '9007199254740993', ' 7', '1,5', '١٢', 'Infinity'];
const KEYS = ['env', 'strategy', 'seed', 'speed', 'k_sm', 'sm_step', 'alpha_start', 'interest_model', 'embed'];

/** The hostile links: [query, keys that must be refused, key=value pairs the run must keep]. */
function hostileLinks() {
  const links = [];
  const q = (pairs) => pairs.map(([k, v]) => `${encodeURIComponent(k)}=${encodeURIComponent(v)}`).join('&');
  MARKUP.forEach((v, i) => {
    const key = KEYS[i % KEYS.length];
    links.push([q([['seed', '3'], [key, v]]), [key], []]);
    // A bad value next to a good one: the good one is kept.
    const other = key === 'k_sm' ? 'im_step' : 'k_sm';
    const good = other === 'k_sm' ? '10' : '8';
    links.push([q([[other, good], [key, v], ['seed', '4']]), [key], [`${other}=${good}`]]);
    // The payload as a key.
    links.push([q([[v, '1'], ['seed', '5']]), [v.slice(0, 40)], []]);
  });
  for (const key of KEYS) {
    for (const v of NUMBERS) {
      if (key === 'embed' && !['-1', 'NaN'].includes(v)) continue;
      links.push([q([['seed', '6'], [key, v], ['k_i', '6']]), [key], key === 'seed' ? ['k_i=6'] : ['k_i=6', 'seed=6']]);
    }
  }
  // Values the page reads but the core refuses, alone or together.
  for (const [key, v] of [['k_sm', '0'], ['k_sm', '401'], ['sm_step', '0'], ['alpha_start', '2'], ['alpha_end', '0'],
    ['sm_step', '100000000'], ['im_step', '10000000'], ['interest_uniform_mix', '1.5'], ['choice_scale', '0'], ['planned_updates', '0']]) {
    links.push([q([[key, v], ['k_i', '6'], ['seed', '7']]), [key], ['k_i=6', 'seed=7']]);
  }
  links.push([q([['k_sm', '50'], ['sm_step', '40'], ['seed', '7']]), ['k_sm'], ['sm_step=40']]);
  // Repeated keys: refused, whatever the values.
  for (const [key, a, b] of [['env', 'arm', 'vocal'], ['k_sm', '10', '12'], ['seed', '1', '2'], ['strategy', 'sagg-riac', MARKUP[0]], ['k_sm', '10', MARKUP[1]]]) {
    links.push([q([[key, a], [key, b], ['k_i', '6']]), [key], ['k_i=6']]);
  }
  // The presets' keys: a preset the page does not have, a run length out of range, play not 1 or 0.
  for (const [key, v] of [['preset', 'fig3'], ['preset', 'FIG1'], ['preset', MARKUP[0]], ['updates', '0'], ['updates', '1.5'],
    ['updates', '100001'], ['updates', '-3'], ['updates', MARKUP[1]], ['play', '2'], ['play', 'yes']]) {
    links.push([q([[key, v], ['k_i', '6'], ['seed', '8']]), [key], ['k_i=6', 'seed=8']]);
  }
  links.push([q([['preset', 'fig3'], ['updates', '300'], ['seed', '8']]), ['preset'], ['updates=300', 'seed=8']]);
  // Unknown keys: a typo is refused, not silently ignored.
  for (const key of ['k_smm', 'K_SM', 'seeds', 'envv', '__proto__', 'constructor']) {
    links.push([q([[key, '5'], ['k_i', '6']]), [key], ['k_i=6']]);
  }
  return links;
}

/** What the page shows that came from the link and should not be there. */
function injected(page, mark) {
  return page.evaluate((mark) => {
    const bad = [];
    if (window[`__${mark}`] !== undefined || parent[`__${mark}`] !== undefined) bad.push('an injected script ran');
    const scripts = document.querySelectorAll('script');
    if (scripts.length !== 2) bad.push(`${scripts.length} script elements (the page has 2)`);
    for (const tag of ['img', 'svg', 'iframe', 'object', 'embed', 'textarea', 'b', 'math', 'base', 'frame']) {
      if (document.getElementsByTagName(tag).length) bad.push(`a <${tag}> element`);
    }
    for (const el of document.querySelectorAll('*')) {
      for (const a of el.attributes) {
        if (/^on/i.test(a.name)) bad.push(`<${el.tagName.toLowerCase()} ${a.name}>`);
        if (a.value.includes(mark) || a.value.includes('javascript:')) bad.push(`<${el.tagName.toLowerCase()} ${a.name}> carries a value of the link`);
      }
    }
    // Text from the link only in the refusals and the fields' messages.
    const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      if (n.textContent.includes(mark) && !n.parentElement.closest('#url-refused, .field-error')) {
        bad.push(`link text in <${n.parentElement.tagName.toLowerCase()}>`);
      }
    }
    return bad;
  }, mark);
}

test('hostile links: the page loads, runs with the rest, shows each refused parameter, and injects nothing', async () => {
  const links = hostileLinks();
  assert.ok(links.length >= 100, `${links.length} links`);
  const t = await recordingPage((u) => u.startsWith(served.origin));
  const failures = [];
  try {
    for (const [query, refusedKeys, kept] of links) {
      const before = t.problems.length;
      await t.page.goto(`${served.origin}/?${query}`);
      await until(t.page, (s) => s.ready !== 'starting', 20000);
      const s = await probe(t.page);
      const where = `?${query.slice(0, 120)}`;
      if (s.ready !== 'ready') { failures.push(`${where}: the page did not start: ${await t.page.textContent('#bar-error')}`); continue; }
      await t.page.click('#step');
      await until(t.page, (s) => s.iteration > 0 && s.idle, 20000).catch(() => failures.push(`${where}: the run does not step`));
      const notice = (await t.page.textContent('#url-refused').catch(() => null)) || '';
      for (const key of refusedKeys) {
        if (!notice.includes(`${key} = `)) failures.push(`${where}: the refusal of ${JSON.stringify(key.slice(0, 40))} is not shown (${notice.slice(0, 200)})`);
      }
      const search = await t.page.evaluate(() => location.search);
      for (const pair of kept) {
        if (!search.includes(pair)) failures.push(`${where}: ${pair} was not kept (the page runs ${search})`);
      }
      for (const b of await injected(t.page, MARK)) failures.push(`${where}: ${b}`);
      const violations = await t.page.evaluate(() => window.__violations);
      for (const v of violations) failures.push(`${where}: CSP violation ${v}`);
      for (const p of t.problems.slice(before)) failures.push(`${where}: ${p}`);
    }
    await t.page.screenshot({ path: join(shots, 'hostile-link.png'), fullPage: true }).catch(() => {});
  } finally {
    await t.context.close();
  }
  console.log(`hostile links tried: ${links.length}`);
  assert.deepEqual(failures, [], `${failures.length} problems over ${links.length} links`);
});

test('a refused parameter is named next to its field and the others keep their values', async () => {
  const t = await recordingPage((u) => u.startsWith(served.origin));
  try {
    await t.page.goto(`${served.origin}/?env=vocal&seed=9&k_sm=abc&sm_step=300&alpha_start=2&strategy=%3Cscript%3E`);
    await until(t.page, (s) => s.ready === 'ready', 20000);
    const notice = await t.page.textContent('#url-refused');
    for (const key of ['k_sm', 'alpha_start', 'strategy']) assert.match(notice, new RegExp(`${key} = `));
    assert.doesNotMatch(notice, /sm_step = /);
    assert.ok(await t.page.isVisible('#url-refused'));
    assert.match(await t.page.textContent('#e-k_sm'), /k_sm/);
    assert.match(await t.page.textContent('#e-alpha_start'), /alpha_start/);
    assert.equal(await t.page.inputValue('#p-sm_step'), '300');
    assert.equal(await t.page.inputValue('#p-k_sm'), '28', 'a refused field shows the value in use');
    assert.equal((await probe(t.page)).env, 'vocal');
    assert.equal(await t.page.inputValue('#seed'), '9');
    // A link with nothing refused shows no notice.
    await t.page.goto(`${served.origin}/?env=arm&seed=9&k_sm=10`);
    await until(t.page, (s) => s.ready === 'ready', 20000);
    assert.equal(await t.page.$('#url-refused'), null);
  } finally {
    await t.context.close();
  }
  assert.deepEqual(t.problems, []);
});

test('the Lab through the page\'s own wasm glue: bad arguments throw Errors naming them, and the run goes on', async () => {
  const t = await recordingPage((u) => u.startsWith(served.origin));
  try {
    await t.page.goto(`${served.origin}/?env=arm&seed=1`);
    await until(t.page, (s) => s.ready === 'ready', 20000);
    const result = await t.page.evaluate(() => {
      const { Lab } = wasm_bindgen; // eslint-disable-line no-undef
      const bad = [undefined, null, true, '', '7', 'abc', NaN, Infinity, -1, -0.5, 0.5, 2 ** 53, 2 ** 64, 5n, Symbol('s'), () => 1, [], [7], {}, { length: 1e10 }, new Number(7)];
      const failures = [];
      let tried = 0;
      const refused = (label, field, call) => {
        tried++;
        try {
          call();
          failures.push(`${label}: accepted`);
        } catch (e) {
          if (!(e instanceof Error)) failures.push(`${label}: threw a non-Error ${String(e)}`);
          else if (!e.message.includes(`\`${field}`)) failures.push(`${label}: ${e.message.slice(0, 200)}`);
        }
      };
      const show = (v) => (typeof v === 'symbol' ? 'Symbol' : typeof v === 'bigint' ? `${v}n` : typeof v === 'function' ? 'function' : JSON.stringify(v) ?? String(v));
      for (const v of bad) {
        if (typeof v !== 'string') refused(`env ${show(v)}`, 'env', () => new Lab(v, undefined, 1));
        refused(`seed ${show(v)}`, 'seed', () => new Lab('arm', undefined, v));
        if (v !== undefined && v !== null) refused(`evalEvery ${show(v)}`, 'evalEvery', () => new Lab('arm', undefined, 1, v));
        if (v !== undefined && v !== null && (typeof v !== 'object' || Array.isArray(v) || v instanceof Number)) refused(`config ${show(v)}`, 'config', () => new Lab('arm', v, 1));
      }
      const lab = new Lab('arm', { sm_step: 20, k_sm: 4, k_i: 3, im_step: 3 }, 2);
      lab.step(10);
      for (const v of [...bad, 1e6 + 1, 2 ** 32 - 1]) refused(`step(${show(v)})`, 'n', () => lab.step(v));
      for (const v of bad) if (v !== undefined && v !== null) refused(`curve(${show(v)})`, 'from', () => lab.curve(v));
      // The sound's arguments (www/js/audio.js, the runner's inference).
      const rest = new Float64Array(7);
      for (const v of bad) {
        refused(`vocalSound(m = ${show(v)})`, 'm', () => Lab.vocalSound(v, 120, 0.5, 16000));
        refused(`vocalSound(f0 = ${show(v)})`, 'f0', () => Lab.vocalSound(rest, v, 0.5, 16000));
        if (v !== 0.5) refused(`vocalSound(seconds = ${show(v)})`, 'seconds', () => Lab.vocalSound(rest, 120, v, 16000));
        refused(`vocalSound(sampleRate = ${show(v)})`, 'sampleRate', () => Lab.vocalSound(rest, 120, 0.5, v));
        refused(`inferMotor(${show(v)})`, 's', () => lab.inferMotor(v));
      }
      const iteration = lab.snapshot().iteration;
      lab.step(5);
      const after = lab.snapshot().iteration;
      // A freed Lab, and a method called on something that is not a Lab: Errors, not crashes.
      lab.free();
      let freed = null;
      try { lab.step(1); } catch (e) { freed = e instanceof Error; }
      let foreign = null;
      try { Lab.prototype.snapshot.call({}); } catch (e) { foreign = e instanceof Error; }
      const again = new Lab('arm', undefined, 3);
      again.step(3);
      return { failures, tried, iteration, after, freed, foreign, restarted: again.snapshot().iteration };
    });
    console.log(`bad inputs through the glue: ${result.tried}`);
    assert.deepEqual(result.failures, []);
    assert.ok(result.tried >= 100, `${result.tried}`);
    assert.equal(result.iteration, 10, 'a refused step ran iterations');
    assert.equal(result.after, 15);
    assert.deepEqual([result.freed, result.foreign, result.restarted], [true, true, 3]);
  } finally {
    await t.context.close();
  }
  assert.deepEqual(t.problems, []);
});

// ---- 2. the content security policy -----------------------------------------------

/** Plays, compares and exports under the policy; then checks that an injected script is blocked. */
async function exercise(t, name) {
  const { page } = t;
  await until(page, (s) => s.ready !== 'starting', 20000);
  assert.equal((await probe(page)).ready, 'ready', await page.textContent('#bar-error'));
  await page.click('#play');
  await until(page, (s) => s.iteration >= 400 * 3);
  await page.click('#play');
  await until(page, (s) => s.idle);
  await page.fill('#c-seeds', '1');
  await page.fill('#c-updates', '6');
  await page.fill('#c-every', '3');
  await page.click('#compare');
  await until(page, (s) => ['done', 'error'].includes(s.compare), 120000);
  assert.equal((await probe(page)).compare, 'done', await page.textContent('#e-compare'));
  for (const id of ['#export-png', '#export-csv', '#export-json']) {
    const [d] = await Promise.all([page.waitForEvent('download'), page.click(id)]);
    assert.ok((await readFile(await d.path())).length > 0, `${id} saved nothing`);
  }
  await page.screenshot({ path: join(shots, `${name}.png`), fullPage: true }).catch(() => {});
  assert.deepEqual(await page.evaluate(() => window.__violations), [], 'violations of the policy');
  assert.deepEqual(t.problems, [], 'console errors, page errors or foreign requests');
  // The policy is in force: an inline script and an inline style added now are refused.
  const ran = await page.evaluate(async () => {
    const s = document.createElement('script');
    s.textContent = 'window.__injected = 1';
    document.body.append(s);
    const st = document.createElement('style');
    st.textContent = 'body { background: rgb(1, 2, 3) }';
    document.head.append(st);
    await new Promise((ok) => setTimeout(ok, 100));
    return { script: window.__injected === 1, style: getComputedStyle(document.body).backgroundColor === 'rgb(1, 2, 3)' };
  });
  assert.deepEqual(ran, { script: false, style: false }, 'an injected inline script or style ran: the policy is not in force');
  const v = await page.evaluate(() => window.__violations);
  assert.ok(v.some((x) => x.startsWith('script-src')) && v.some((x) => x.startsWith('style-src')), `no violation reported for the injected script and style: ${v}`);
}

test('dist/ served with the policy as a header: run, compare and export with no violation and no request leaving the origin', async () => {
  const t = await recordingPage((u) => u.startsWith(distServed.origin));
  try {
    const response = await t.page.goto(`${distServed.origin}/?env=arm&seed=3&speed=400&sm_step=40&k_sm=6&k_i=4&im_step=4`);
    assert.match(response.headers()['content-security-policy'] || '', /default-src 'none'/);
    await exercise(t, 'csp-dist');
    assert.ok(t.requests.every((u) => u.startsWith(distServed.origin) || u.startsWith('blob:') || u.startsWith('data:')), t.requests.join('\n'));
    assert.ok(t.requests.some((u) => u.endsWith('.wasm')), 'the wasm was fetched from the origin');
  } finally {
    await t.context.close();
  }
});

test('dist/babble.html from file:// under its hashed policy: run, compare and export with no violation and no request', async () => {
  const file = join(dist, 'babble.html');
  const policy = await metaPolicy(file);
  assert.doesNotMatch(policy, /'self'|'unsafe-inline'|'unsafe-eval'/, 'the single file names no origin and allows no inline code by default');
  assert.match(policy, /script-src 'sha256-[^']+' 'sha256-[^']+' 'sha256-[^']+' 'wasm-unsafe-eval'/);
  const href = pathToFileURL(file).href;
  const t = await recordingPage((u) => u.startsWith(href));
  try {
    await t.page.goto(`${href}?env=vocal&seed=6&speed=400&sm_step=40&k_sm=6&k_i=4&im_step=4`);
    await exercise(t, 'csp-single-file');
    assert.ok(t.requests.every((u) => u.startsWith(href) || u.startsWith('blob:') || u.startsWith('data:')), t.requests.join('\n'));
  } finally {
    await t.context.close();
  }
});
