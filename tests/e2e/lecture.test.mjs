// The lab in a lecture: Fig. 4 in class time (the comparison streams, a quick plan, the
// committed comparison at once), the small things a class trips on, the embed snippet, the
// exports, the projector mode and the "does curiosity help?" view. Served from www/ as the
// other suites (tests/e2e/harness.mjs); every test fails on a console error, a page error or
// a request that leaves the origin.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile, writeFile, mkdtemp } from 'node:fs/promises';
import { join } from 'node:path';
import { tmpdir } from 'node:os';
import { startHarness, stopHarness, shots, probe, until, waitFor, withPage, pixelStats, settle, serve } from './harness.mjs';

before(startHarness);
after(stopHarness);

/** The four strategies of Table I with their colours (the core's table). */
const strategiesOf = (page) => page.evaluate(() => wasm_bindgen.Lab.strategies()); // eslint-disable-line no-undef

test('Fig. 4 in class time: ?preset=fig4 starts the quick comparison, interleaved, streaming, its bands before the first run ends, with its estimate and intervals, beside the precomputed one', async () => {
  await withPage('lecture-fig4', '/?preset=fig4&seed=0', { viewport: { width: 1280, height: 800 } }, async (t) => {
    const { page } = t;
    const clicked = Date.now();
    // The link alone starts it (no &play=1): the quick plan, labelled as such.
    await until(page, (s) => s.compare === 'running', null, 5000);
    assert.equal(await page.inputValue('#c-plan'), 'quick');
    assert.deepEqual([await page.inputValue('#c-seeds'), await page.inputValue('#c-updates')], ['3', '200']);
    // The committed comparison is drawn at once, named for what it is.
    await until(page, (s) => s.precomputed !== null, null, 3000);
    const pre = (await probe(page)).precomputed;
    assert.deepEqual(pre, { env: 'vocal', seeds: 10, updates: 500 });
    assert.equal(await page.textContent('#compare-pre-title'), 'precomputed (10 seeds × 500 updates)');
    const strategies = await strategiesOf(page);
    const colours = Object.fromEntries(strategies.map((x) => [x.name, x.colour]));
    const preStats = await pixelStats(page, '#compare-pre', colours);
    for (const [k, n] of Object.entries(preStats.near)) assert.ok(n > 30, `precomputed: curve ${k} not drawn (${n} pixels)`);
    assert.equal(await page.$$eval('#c-pre-table tr', (r) => r.length), 4);
    // The first points within 10 s of the click, every strategy under way early (interleaved).
    await until(page, (s) => s.compareDrawnRunning + s.compareDrawn > 0, null, 10000);
    const firstShown = Date.now() - clicked;
    await until(page, (s) => s.compareRunOrder.length >= 4, null, 60000);
    const order = (await probe(page)).compareRunOrder.slice(0, 4);
    assert.deepEqual(order, strategies.map((x) => `${x.name}/0`), 'the runs are not interleaved seed by seed');
    // The bands of every strategy from the streamed points, before the first run is done (a
    // worker advances one seed's runs of the four strategies in turn): labelled with their seeds
    // and how far they go.
    await until(page, (s) => s.compareDrawn === 4 || s.compareRunsDone > 0 || s.compare !== 'running', null, 120000);
    const banded = await probe(page);
    const legends = (await page.evaluate(() => window.__babbleTestHook.plot('compare-plot'))).texts.filter((x) => x.role === 'legend').map((x) => x.text);
    assert.equal(banded.compareDrawn, 4, `not every strategy had a band when a run finished: ${JSON.stringify(banded.compareMs)}`);
    assert.equal(banded.compareRunsDone, 0, 'the bands came after a run finished');
    assert.equal(legends.filter((x) => /\((\d+–)?\d+ seeds, to update \d+\)$/.test(x)).length, 4, legends.join('\n'));
    const firstBands = banded.compareMs;
    // An estimate from the measured speed of every strategy while it runs.
    await waitFor(async () => /left at the measured speed$/.test(await page.textContent('#c-status')), 30000, 'the time estimate');
    const estimate = await page.textContent('#c-status');
    assert.match(estimate, /^quick: 3 seeds × 200 updates: \d+ of 12 runs done/);
    // The bands a third of the way (the picture of the streamed bands).
    await waitFor(() => page.evaluate(() => document.querySelector('#c-progress').value >= 0.3), 240000, 'a third of the work');
    await page.locator('#compare-plot').screenshot({ path: join(shots, 'lecture-fig4-bands.png') });
    await until(page, (s) => s.compare === 'done' || s.compare === 'error', null, 240000);
    const end = await probe(page);
    assert.equal(end.compare, 'done', await page.textContent('#e-compare'));
    assert.equal(end.compareCurves, 4);
    assert.match(await page.textContent('#c-status'), /^done: 4 strategies × 3 seeds \(quick: 3 seeds × 200 updates\) in /);
    // The intervals: four strategies, three paired differences, each with its verdict.
    const rows = await page.$$eval('#c-table tr', (r) => r.map((x) => x.textContent));
    assert.equal(rows.length, 7, rows.join('\n'));
    assert.ok(rows.slice(4).every((r) => /seed by seed.*\(3 seeds\)(lower|higher|the interval includes 0)/.test(r)), rows.join('\n'));
    const live = await pixelStats(page, '#compare-plot', colours);
    for (const [k, n] of Object.entries(live.near)) assert.ok(n > 30, `live: curve ${k} not drawn (${n} pixels)`);
    // Once done, the core's summary of the three seeds of every strategy.
    const done = (await page.evaluate(() => window.__babbleTestHook.plot('compare-plot'))).texts.filter((x) => x.role === 'legend').map((x) => x.text);
    assert.equal(done.filter((x) => / \(3 seeds\)$/.test(x)).length, 4, done.join('\n'));
    assert.ok(end.compareMs.bands < end.compareMs.firstDone, JSON.stringify(end.compareMs));
    const ms = (v) => (v === null ? 'null' : v.toFixed(0));
    console.log(`fig4 quick: first point shown ${firstShown} ms after the click; page clock (ms): first point ${ms(firstBands.firstPoint)}, every strategy ${ms(firstBands.allStrategies)}, a band of every strategy ${ms(firstBands.bands)}, first run done ${ms(end.compareMs.firstDone)}, done ${ms(end.compareMs.done)}; the largest worker's wasm memory ${(end.compareMemory / 2 ** 20).toFixed(1)} MiB; ${end.compareWorkers} workers at the end; the status line early: "${estimate}"`);
    await page.locator('#compare-panel').screenshot({ path: join(shots, 'lecture-fig4-panel.png') });
  });
});

test('the small things: a hover line per strategy, Say and the chart give F1, F2, the nearest vowel and "out of reach", a 10-digit seed fits, "1 seed"', async () => {
  await withPage('lecture-small', '/?env=vocal&strategy=sagg-riac&seed=4294967295&speed=400&sm_step=40&k_sm=6&k_i=4&im_step=4', { viewport: { width: 1280, height: 800 } }, async (t) => {
    const { page } = t;
    // One line on hover for each strategy, the menu's own for the strategy chosen.
    const titles = await page.$$eval('#strategy > option', (os) => os.map((o) => [o.textContent, o.title]));
    assert.equal(titles.length, 4);
    // The modular strategies, in their group, have theirs too.
    const modular = await page.$$eval('#strategy optgroup option', (os) => os.map((o) => [o.textContent, o.title]));
    assert.deepEqual(modular.map((x) => x[0]), ['MODULAR-RANDOM', 'MODULAR-RIAC', 'ADAPTIVE-RIAC']);
    for (const [label, title] of modular.slice(0, 2)) assert.match(title, new RegExp(`^${label}: goal babbling by modules \\(not in the paper\\); chooses an object .+\\.$`));
    assert.match(modular[2][1], /^ADAPTIVE-RIAC: chooses its choice space as it runs \(not in the paper\); .+ motor babbling .+ goal babbling .+\.$/);
    for (const [label, title] of titles) assert.match(title, new RegExp(`^${label}: (goal|motor) babbling; chooses .+\\.$`));
    assert.equal(new Set(titles.map((x) => x[1])).size, 4, 'two strategies share an explanation');
    assert.equal(await page.getAttribute('#strategy', 'title'), titles.find((x) => x[0] === 'SAGG-RIAC')[1]);
    await page.selectOption('#strategy', 'actuator-random');
    assert.equal(await page.getAttribute('#strategy', 'title'), titles.find((x) => x[0] === 'ACTUATOR-RANDOM')[1]);
    await page.selectOption('#strategy', 'sagg-riac');
    // The 10-digit seed is shown whole.
    const fit = await page.evaluate(() => {
      const input = document.getElementById('seed');
      const st = getComputedStyle(input);
      const ctx = document.createElement('canvas').getContext('2d');
      ctx.font = `${st.fontWeight} ${st.fontSize} ${st.fontFamily}`;
      const inner = input.clientWidth - parseFloat(st.paddingLeft) - parseFloat(st.paddingRight);
      return { text: ctx.measureText(input.value).width, inner, value: input.value, scroll: input.scrollWidth, client: input.clientWidth };
    });
    assert.equal(fit.value, '4294967295');
    assert.ok(fit.text <= fit.inner, `the seed box shows ${fit.inner.toFixed(0)} px of a ${fit.text.toFixed(0)} px seed`);
    assert.ok(fit.scroll <= fit.client, `the seed scrolls in its box (${fit.scroll} > ${fit.client})`);
    // Say: the current articulation's formants and its nearest vowel.
    await page.click('#step');
    await page.click('#step');
    await settle(page);
    await page.click('#speak');
    assert.match(await page.textContent('#say-status'), /^the current articulation: F1 \d+ Hz, F2 \d+ Hz, nearest vowel \/[^/]+\/$/);
    // A click outside the reachable area says so (F1 797 Hz, F2 2377 Hz: open and front; nearest /æ/
    // in the normalised space the error is measured in).
    await page.click('#play');
    await until(page, (s) => s.updates >= 3);
    await page.click('#play');
    await settle(page);
    const far = await page.evaluate(() => window.__babbleTestHook.hzPixel(797, 2377));
    await page.click('#view', { position: far });
    await waitFor(async () => /the agent says/.test(await page.textContent('#say-status')), 10000, 'the answer');
    assert.match(await page.textContent('#say-status'), /^F1 79\d Hz, F2 23\d\d Hz, nearest vowel \/æ\/, out of reach: the agent says F1 \d+ Hz, F2 \d+ Hz, nearest vowel \/[^/]+\/$/);
    // … and a point inside it does not (/ɛ/'s neighbourhood, F1 530 Hz, F2 1700 Hz).
    const near = await page.evaluate(() => window.__babbleTestHook.hzPixel(530, 1700));
    await page.click('#view', { position: near });
    await waitFor(async () => /^F1 5\d\d Hz.*the agent says/.test(await page.textContent('#say-status')), 10000, 'the answer');
    assert.doesNotMatch(await page.textContent('#say-status'), /out of reach/);
    // Plurals: one seed is "1 seed".
    await page.fill('#c-seeds', '1');
    await page.fill('#c-updates', '3');
    await page.fill('#c-every', '1');
    await page.click('#compare');
    await until(page, (s) => s.compare === 'done' || s.compare === 'error', null, 60000);
    const status = await page.textContent('#c-status');
    assert.match(status, /× 1 seed \(1 seed × 3 updates\)/);
    const table = await page.textContent('#c-table');
    assert.match(table, /\(1 seed\)/);
    assert.doesNotMatch(`${status} ${table}`, /\b1 (seeds|updates|runs)\b/);
  });
});

test('Copy embed code: the snippet, pasted into a plain HTML page on another origin, plays under the content security policy and shows the strategy and the updates', async () => {
  await withPage('lecture-embed-copy', '/?env=vocal&strategy=sagg-random&seed=12&speed=400&sm_step=40&k_sm=6&k_i=4&im_step=4', {}, async (t) => {
    const { page, context } = t;
    const origin = new URL(page.url()).origin;
    await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin });
    await page.click('#copy-embed');
    await waitFor(async () => /embed code copied/.test(await page.textContent('#export-status')), 5000, 'the copy');
    const snippet = await page.evaluate(() => navigator.clipboard.readText());
    assert.equal(await page.textContent('#embed-code'), snippet);
    const m = /^<iframe src="([^"]+)" width="800" height="450" title="([^"]+)" loading="lazy"><\/iframe>$/.exec(snippet);
    assert.ok(m, `the snippet is ${snippet}`);
    const src = new URL(m[1].replace(/&amp;/g, '&'));
    assert.equal(src.origin, origin);
    assert.equal(src.searchParams.get('embed'), '1');
    assert.deepEqual(['env', 'strategy', 'seed', 'sm_step'].map((k) => src.searchParams.get(k)), ['vocal', 'sagg-random', '12', '40']);
    assert.equal(m[2], 'babble: SAGG-RANDOM exploring the vocal tract (Moulin-Frier &amp; Oudeyer 2013), seed 12');
    // A course page: plain HTML, the snippet pasted as it is, served from another origin.
    const dir = await mkdtemp(join(tmpdir(), 'babble-course-'));
    await writeFile(join(dir, 'index.html'), `<!doctype html>\n<html lang="en"><head><meta charset="utf-8"><link rel="icon" href="data:,"><title>Lecture 3: curiosity</title></head>\n<body><h1>Lecture 3: curiosity-driven exploration</h1>\n<p>Press Pause, then Play.</p>\n${snippet}\n</body></html>\n`);
    const course = await serve(dir);
    try {
      const host = await context.newPage();
      const problems = [];
      host.on('console', (msg) => { if (msg.type() === 'error') problems.push(msg.text()); });
      host.on('pageerror', (e) => problems.push(e.message));
      host.on('response', (r) => { if (r.status() >= 400) problems.push(`HTTP ${r.status()}: ${r.url()}`); });
      await host.goto(`${course.origin}/`);
      let frame = null;
      await waitFor(async () => {
        frame = host.frames().find((f) => f.url().includes('embed=1')) || null;
        return frame && frame.evaluate(() => !!window.__babbleTestHook && window.__babbleTestHook.snapshot().updates >= 2).catch(() => false);
      }, 60000, 'the embedded lab to play');
      const s = await frame.evaluate(() => window.__babbleTestHook.snapshot());
      assert.equal(s.ready, 'ready');
      assert.equal(s.playing, true, 'the embedded lab does not play');
      assert.match(await frame.textContent('#embed-info'), /^SAGG-RANDOM · vocal tract · \d+ updates$/);
      assert.ok(await frame.isVisible('#embed-info'), 'the strategy and updates are not shown');
      const box = await host.locator('iframe').boundingBox();
      assert.deepEqual([Math.round(box.width), Math.round(box.height)], [804, 454]); // 800 × 450 and the default 2 px border
      await host.screenshot({ path: join(shots, 'lecture-embed-course.png') });
      assert.deepEqual(problems, [], 'console errors in the course page or the frame (a policy violation is one)');
      await host.close();
    } finally {
      course.close();
    }
  });
});

/** Clicks `button` and returns the download's suggested name and bytes. */
async function downloaded(page, button) {
  const [d] = await Promise.all([page.waitForEvent('download'), page.click(button)]);
  return { name: d.suggestedFilename(), bytes: await readFile(await d.path()) };
}

test('every plot exports as PNG, the vector ones as SVG too, named after the run', async () => {
  await withPage('lecture-export', '/?env=arm&strategy=sagg-riac&seed=21&speed=400&sm_step=40&k_sm=6&k_i=4&im_step=4', { viewport: { width: 1280, height: 900 } }, async (t) => {
    const { page } = t;
    await page.click('#fig2-toggle');
    await page.click('#play');
    await until(page, (s) => s.fig2Panels >= 2, null, 120000);
    await page.click('#play');
    await settle(page);
    await page.fill('#c-seeds', '1');
    await page.fill('#c-updates', '4');
    await page.fill('#c-every', '2');
    await page.click('#compare');
    await until(page, (s) => s.compare === 'done' && s.precomputed !== null, null, 60000);
    const updates = (await probe(page)).updates;
    const run = `babble-arm-sagg-riac-seed21-${updates}updates`;
    const png = [0x89, 0x50, 0x4e, 0x47];
    const plots = await page.$$eval('#export-plot option', (os) => os.map((o) => o.value));
    assert.deepEqual(plots, ['view', 'side', 'curve', 'shares', 'compare', 'precomputed', 'fig2']);
    const names = {
      view: `${run}-view`, curve: `${run}-curve`, fig2: `${run}-fig2`,
      compare: 'babble-arm-compare-seeds21-21-4updates', precomputed: 'babble-arm-compare-precomputed-seeds0-9-500updates',
    };
    for (const [key, name] of Object.entries(names)) {
      await page.selectOption('#export-plot', key);
      const p = await downloaded(page, '#export-png');
      assert.equal(p.name, `${name}.png`);
      assert.deepEqual([...p.bytes.subarray(0, 4)], png, `${key}: not a PNG`);
      const vector = key !== 'view';
      assert.equal(await page.isDisabled('#export-svg'), !vector, `${key}: the SVG button`);
      if (!vector) continue;
      const svg = await downloaded(page, '#export-svg');
      assert.equal(svg.name, `${name}.svg`);
      const text = svg.bytes.toString('utf8');
      assert.match(text, /^<\?xml version="1.0" encoding="UTF-8"\?>\n<svg xmlns="http:\/\/www.w3.org\/2000\/svg" width="\d+" height="\d+"/);
      assert.match(text, /<\/svg>\n$/);
      if (key === 'fig2') {
        assert.ok((text.match(/<image [^>]*href="data:image\/png;base64,/g) || []).length >= 2, 'fig2: the panels are missing');
        assert.match(text, /updates 0–100/);
      } else {
        assert.match(text, /control error/);
        assert.ok((text.match(/<path /g) || []).length > 10, `${key}: too few paths`);
        assert.ok((text.match(/<text /g) || []).length > 5, `${key}: too few labels`);
      }
      // The SVG opens as an image in the browser, at the plot's size.
      const size = await page.evaluate((src) => new Promise((ok) => {
        const img = new Image();
        img.onload = () => ok([img.naturalWidth, img.naturalHeight]);
        img.onerror = () => ok(null);
        img.src = URL.createObjectURL(new Blob([src], { type: 'image/svg+xml' }));
      }), text);
      assert.ok(size && size[0] > 100 && size[1] > 50, `${key}: the SVG does not load as an image (${size})`);
    }
    // The arm has no area function: nothing to export, and the page says so.
    await page.selectOption('#export-plot', 'side');
    await page.click('#export-png');
    assert.match(await page.textContent('#export-status'), /nothing drawn yet/);
  });
});

/** WCAG 2 contrast ratio of two '#rrggbb' colours. */
function contrast(a, b) {
  const lum = (hex) => {
    const [r, g, bl] = [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16) / 255).map((v) => (v <= 0.03928 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4));
    return 0.2126 * r + 0.7152 * g + 0.0722 * bl;
  };
  const [x, y] = [lum(a), lum(b)];
  return (Math.max(x, y) + 0.05) / (Math.min(x, y) + 0.05);
}

/** The canvas pixel at CSS (x, y) as '#rrggbb'. */
const pixelAt = (frame, id, x, y) => frame.evaluate(([i, px, py]) => {
  const c = document.getElementById(i);
  const k = c.width / c.clientWidth;
  const d = c.getContext('2d').getImageData(Math.round(px * k), Math.round(py * k), 1, 1).data;
  return `#${[d[0], d[1], d[2]].map((v) => v.toString(16).padStart(2, '0')).join('')}`;
}, [id, x, y]);

/**
 * Checks a plot's text: at least `minPx`, within the canvas, contrast ≥ 4.5:1 against what lies
 * behind it (checked on the canvas beside each axis and legend label), and for the main view
 * the legend out of the data box. Returns the plot's record.
 */
async function checkPlot(frame, id, minPx, what) {
  const p = await frame.evaluate((i) => window.__babbleTestHook.plot(i), id);
  assert.ok(p && p.texts.length >= 6, `${what} ${id}: ${p ? p.texts.length : 0} texts`);
  for (const t of p.texts) {
    assert.ok(t.px >= minPx, `${what} ${id}: "${t.text}" is ${t.px.toFixed(1)} px (< ${minPx})`);
    assert.ok(t.x0 >= -1 && t.y0 >= -1 && t.x1 <= p.width + 1 && t.y1 <= p.height + 1, `${what} ${id}: "${t.text}" runs off the ${p.width} × ${p.height} plot (${[t.x0, t.y0, t.x1, t.y1].map(Math.round)})`);
    const ratio = contrast(t.color, t.bg);
    assert.ok(ratio >= 4.5, `${what} ${id}: "${t.text}" has a contrast of ${ratio.toFixed(2)}:1`);
    if (t.role !== 'data') {
      const behind = await pixelAt(frame, id, t.x0 - Math.max(2, 0.15 * t.px), (t.y0 + t.y1) / 2);
      assert.equal(behind, t.bg, `${what} ${id}: "${t.text}" is not on its background`);
    }
    if (p.box && t.role === 'legend') {
      const inside = t.x1 > p.box.x && t.x0 < p.box.x + p.box.w && t.y1 > p.box.y && t.y0 < p.box.y + p.box.h;
      assert.ok(!inside, `${what} ${id}: the legend "${t.text}" covers the data`);
    }
  }
  return p;
}

test('projector mode: 24 px plot text at 1920 × 1080, legends out of the data, contrast 4.5:1, brighter test goals and a solid reachable outline; the same in 800 × 450 and 400 × 300 frames', async () => {
  await withPage('lecture-projector', '/?preset=fig5&seed=3&projector=1', { viewport: { width: 1920, height: 1080 } }, async (t) => {
    const { page } = t;
    assert.equal((await probe(page)).projector, true);
    assert.equal(await page.getAttribute('#projector', 'aria-pressed'), 'true');
    await page.click('#play');
    await until(page, (s) => s.updates >= 20, null, 120000);
    await page.click('#play');
    await settle(page);
    const view = await checkPlot(page, 'view', 24, '1920 × 1080');
    assert.equal(view.legend, 'below');
    assert.ok(view.texts.some((x) => x.role === 'legend' && /recent goals/.test(x.text)), 'the heat map has no legend');
    await checkPlot(page, 'curve', 24, '1920 × 1080');
    const side = await page.evaluate(() => window.__babbleTestHook.plot('side'));
    assert.deepEqual(side.texts.map((x) => x.text), ['lips', 'glottis']);
    assert.ok(side.texts.every((x) => x.px >= 24), `the area function's labels: ${side.texts.map((x) => x.px)}`);
    await until(page, (s) => s.precomputed !== null, null, 5000);
    await checkPlot(page, 'compare-pre', 24, '1920 × 1080');
    // The captions read from the back of the room too.
    const captions = await page.$$eval('figcaption', (els) => els.filter((e) => e.getClientRects().length).map((e) => parseFloat(getComputedStyle(e).fontSize)));
    assert.ok(captions.length >= 2 && captions.every((px) => px >= 24), `captions: ${captions}`);
    // Brighter test goals, and the reachable area's outline a solid line.
    const s = await pixelStats(page, '#view', { goals: '#f0b8ff', outline: '#96b4e6' });
    assert.ok(s.near.goals > 300, `the test goals are not drawn bright (${s.near.goals} pixels)`);
    assert.ok(s.near.outline > 2000, `the reachable outline is not a solid line (${s.near.outline} pixels)`);
    await page.locator('.stage').screenshot({ path: join(shots, 'lecture-projector-stage.png') });
    // Off again: the plot text is back to 12 px.
    await page.click('#projector');
    assert.equal((await probe(page)).projector, false);
    const small = await page.evaluate(() => window.__babbleTestHook.plot('view'));
    assert.ok(small.texts.filter((x) => x.role !== 'data').every((x) => x.px === 12));
    // Without projector mode at 1280 × 800 too, Fig. 5's legend leaves /i/ and the data alone.
    await page.setViewportSize({ width: 1280, height: 800 });
    await page.waitForTimeout(200);
    await checkPlot(page, 'view', 12, '1280 × 800');
    // In course material: 800 × 450 and 400 × 300 frames, projector mode, embedded.
    const origin = new URL(page.url()).origin;
    const dir = await mkdtemp(join(tmpdir(), 'babble-frames-'));
    const src = `${origin}/?embed=1&projector=1&preset=fig5&seed=3&speed=2000`;
    await writeFile(join(dir, 'index.html'), `<!doctype html><html lang="en"><head><meta charset="utf-8"><link rel="icon" href="data:,"><title>frames</title></head><body>
<iframe id="big" src="${src}" width="800" height="450" title="big"></iframe>
<iframe id="small" src="${src}" width="400" height="300" title="small"></iframe></body></html>`);
    const course = await serve(dir);
    try {
      const host = await t.context.newPage();
      await host.setViewportSize({ width: 1280, height: 800 });
      await host.goto(`${course.origin}/`);
      for (const [name, legend] of [['big', 'right'], ['small', 'collapsed']]) {
        const frame = await (await host.$(`#${name}`)).contentFrame();
        await waitFor(() => frame.evaluate(() => !!window.__babbleTestHook && window.__babbleTestHook.snapshot().updates >= 3).catch(() => false), 60000, `the ${name} frame`);
        await frame.click('#play'); // pause: the checks read the text and the pixels of one drawing
        await waitFor(() => frame.evaluate(() => window.__babbleTestHook.snapshot().idle), 30000, `the ${name} frame to pause`);
        await frame.waitForTimeout(100);
        const p = await checkPlot(frame, 'view', 14, `${name} frame`);
        assert.equal(p.legend, legend, `${name} frame: the legend is ${p.legend}`);
        assert.match(await frame.textContent('#embed-info'), /^SAGG-RIAC · vocal tract · \d+ updates$/);
        const scroll = await frame.evaluate(() => [document.documentElement.scrollWidth, document.documentElement.scrollHeight, innerWidth, innerHeight]);
        assert.ok(scroll[0] <= scroll[2] + 1 && scroll[1] <= scroll[3] + 1, `${name} frame scrolls: ${scroll}`);
      }
      await host.screenshot({ path: join(shots, 'lecture-projector-frames.png') });
      await host.close();
    } finally {
      course.close();
    }
  });
});

test('"Does curiosity help?": a curious and a random agent side by side on the same seed, both views and curves, their reachable goals, the paired difference over the seeds so far; the study in three sentences; whose defaults are whose', async () => {
  const small = '&env=vocal&seed=5&updates=20&speed=400&sm_step=40&k_sm=6&k_i=4&im_step=4';
  await withPage('lecture-curiosity', `/?curiosity=goals${small}`, { viewport: { width: 1280, height: 900 } }, async (t) => {
    const { page } = t;
    await until(page, (s) => s.curiosity.open && s.curiosity.agents.every((a) => a.updates >= 2), null, 60000);
    let c = (await probe(page)).curiosity;
    assert.deepEqual(c.agents.map((a) => a.strategy), ['sagg-riac', 'sagg-random']);
    assert.equal(c.seed, 5);
    assert.equal((await probe(page)).playing, false, 'the main run plays beside the pair');
    // Both views drawn, each with its caption: strategy, updates, error, reachable goals.
    for (const id of ['cur-view-a', 'cur-view-b']) {
      const s = await pixelStats(page, `#${id}`, {});
      assert.ok(s.differing > 0.2, `${id} is not drawn`);
    }
    assert.equal(await page.textContent('#cur-label-a'), 'SAGG-RIAC');
    assert.equal(await page.textContent('#cur-label-b'), 'SAGG-RANDOM');
    // The pair at the run length: its seed counts; the next seeds run in the background.
    await until(page, (s) => s.curiosity.seedsDone >= 3, null, 180000);
    c = (await probe(page)).curiosity;
    assert.ok(c.agents.every((a) => a.updates === 20 && a.curve >= 3), JSON.stringify(c.agents));
    for (const i of ['a', 'b']) assert.match(await page.textContent(`#cur-stats-${i}`), /^20 updates · error \d\.\d{3} · goals reachable: \d+ % · uniform: 6\d %$/);
    const strategies = await strategiesOf(page);
    const colours = Object.fromEntries(strategies.filter((x) => x.goal).map((x) => [x.name, x.colour]));
    const curve = await pixelStats(page, '#cur-curve', colours);
    for (const [k, n] of Object.entries(curve.near)) assert.ok(n > 20, `the learning curve of ${k} is not drawn (${n} pixels)`);
    const rows = await page.$$eval('#cur-table tr', (r) => r.map((x) => x.textContent));
    assert.match(rows[0], /^SAGG-RIAC − SAGG-RANDOM, final error at update 20, seed by seed[+−-]?\d\.\d{4} ± \d\.\d{4} \([+−-]?\d+ % of SAGG-RANDOM's \d\.\d{4}; \d+ seeds\)(lower|higher|the interval includes 0)/);
    assert.match(rows[1], /^seeds where the curious agent ends lower\d+ of \d+$/);
    assert.match(await page.textContent('#cur-status'), /^seed 5 live · (seeds 6–24 in the background: \d+ of 20 done|20 seeds done)$/);
    // What the study found, its numbers.
    const findings = await page.$$eval('.findings p', (ps) => ps.map((p) => p.textContent));
    assert.equal(findings.length, 3);
    for (const n of ['13 %', '18 %', '74 %', '82 %', '55 %', '61 %']) assert.ok(findings[0].includes(n), `the first sentence lacks ${n}`);
    assert.match(findings[1], /ACTUATOR-RIAC is only not worse than ACTUATOR-RANDOM/);
    assert.match(findings[1], /×4/);
    assert.match(findings[2], /reach gate/);
    // Next seed: the live pair moves on, the seeds done stay.
    const done = c.seedsDone;
    await page.click('#cur-next');
    await until(page, (s) => s.curiosity.seed === 6, null, 10000);
    assert.ok((await probe(page)).curiosity.seedsDone >= done);
    await page.click('#cur-close');
    assert.equal(await page.isVisible('#curiosity'), false);
    // The Advanced fold says whose defaults are whose, and what the box scale does to each.
    await page.click('#advanced summary');
    const note = await page.textContent('#defaults-note');
    assert.match(note, /The paper's \(Section IV\): K/);
    assert.match(note, /babble's: the interest model/);
    assert.match(note, /the preset paper \(the button Section IV as written\) is Section IV as written/);
    assert.match(note, /For the motor strategies \(ACTUATOR\), X is the motor space/);
    const origin = (key) => page.$eval(`#h-${key} + .field-origin`, (e) => e.textContent);
    assert.equal(await origin('k_i'), "default 12: the paper's");
    assert.match(await origin('interest_model'), /^default gmm-progress: babble's/);
    assert.match(await origin('choice_scale'), /^default 1: the paper's box/);
    await page.click('#params-paper');
    // The core's preset paper: the same model, without the uniform goals and the gate (in the link).
    assert.equal(await page.inputValue('#p-interest_model'), 'gmm-progress');
    const url = new URL(page.url());
    assert.equal(url.searchParams.get('interest_uniform_mix'), '0');
    assert.equal(url.searchParams.get('reach_cells'), '0');
  });
});

test('the curiosity presets: the paper\'s box on the vocal tract and on the arm, and a box ×4 for goal babbling, readable in projector mode at 1920 × 1080', async () => {
  await withPage('lecture-curiosity-presets', '/?preset=help&seed=2&projector=1', { viewport: { width: 1920, height: 1080 } }, async (t) => {
    const { page } = t;
    await until(page, (s) => s.curiosity.open && s.curiosity.agents.every((a) => a.updates >= 3), null, 120000);
    let s = await probe(page);
    assert.deepEqual([s.preset, s.env, s.curiosity.until], ['help', 'vocal', 500]);
    assert.match(await page.textContent('#preset-note'), /^Does curiosity help\? .+\. Look at .+\.$/);
    await page.click('#cur-play');
    await until(page, (x) => x.curiosity.agents.every((a) => a.updates > 0), null, 5000);
    await page.waitForTimeout(400);
    for (const id of ['cur-view-a', 'cur-view-b']) await checkPlot(page, id, 24, 'projector');
    await checkPlot(page, 'cur-curve', 24, 'projector');
    await page.locator('#curiosity').screenshot({ path: join(shots, 'lecture-curiosity-projector.png') });
    await page.selectOption('#cur-setting', 'help-x4');
    await until(page, (x) => x.preset === 'help-x4' && x.curiosity.agents.every((a) => a.goalReach && a.goalReach.share !== null), null, 120000);
    s = await probe(page);
    assert.equal(await page.inputValue('#p-choice_scale'), '4');
    for (const a of s.curiosity.agents) assert.ok(a.goalReach.uniform < 0.06, `${a.strategy}: the ×4 box is ${a.goalReach.uniform} reachable`);
    await page.selectOption('#cur-setting', 'help-arm');
    await until(page, (x) => x.preset === 'help-arm' && x.env === 'arm' && x.curiosity.agents.every((a) => a.updates >= 1), null, 120000);
    assert.equal(await page.inputValue('#p-choice_scale'), '1');
    await page.click('#cur-close');
  });
});
