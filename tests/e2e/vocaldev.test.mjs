// The vocal-development scene in the page (docs/vocal-development.md): the preset "Vocal
// development" opens it with active model babbling and the caregiver, runs in its own worker
// (js/tooluse-runner.js with a BabblingLab; the panel of js/babbling.js), draws the timeline of the classes of production, the
// goals per module and the vowel chart, and plays the run's day from a link (?play=1) through the
// real Web Audio API (a spy on it records every buffer started). Served from www/ as the other
// suites (tests/e2e/harness.mjs); fails on a console error, a page error or a foreign request.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startHarness, stopHarness, probe, until, withPage, pixelStats } from './harness.mjs';

before(startHarness);
after(stopHarness);

/** The spy: records each buffer started (its length and rate). */
function spy() {
  const played = [];
  const start = AudioBufferSourceNode.prototype.start;
  AudioBufferSourceNode.prototype.start = function (...args) {
    played.push({ length: this.buffer.length, rate: this.buffer.sampleRate, peak: Math.max(...this.buffer.getChannelData(0).map(Math.abs)) });
    return start.apply(this, args);
  };
  window.__audioSpy = { played };
}

const started = (page) => page.evaluate(() => window.__audioSpy.played.slice());

test('the vocal-development preset runs, shows each class of production, and its link plays the day: silent, unarticulated, articulated in order', async () => {
  await withPage('vocaldev', '/?preset=vocal-development&seed=2&play=1', { init: spy }, async (t) => {
    const { page } = t;
    let s = await probe(page);
    assert.equal(s.preset, 'vocal-development');
    assert.equal(await page.isVisible('#babbling'), true);
    assert.equal(s.playing, false, 'the page\'s own run stays paused');
    assert.deepEqual(s.babbling.options, { seed: 2, env: 'vocal-development', condition: 'modular-riac', imitation: true, iterations: 100000 });
    // The panel shows what the environment's scene has: the timeline, the vowel chart, the
    // caregiver and the sound; no replayed movement, no distractors.
    assert.equal(s.babbling.env, 'vocal-development');
    for (const id of ['#mb-timeline', '#mb-chart', '#mb-imitation', '#mb-listen']) assert.equal(await page.isVisible(id), true, id);
    for (const id of ['#mb-scene', '#mb-distractors']) assert.equal(await page.isVisible(id), false, id);
    assert.match(await page.innerText('#babbling h2'), /^Vocal development: phonation, closure and a caregiver$/);
    const note = await page.textContent('#mb-note');
    assert.match(note, /did not self-organize/);
    assert.match(note, /0\.012 against 0\.108/);
    await until(page, (x) => x.babbling.done, null, 120000);
    s = await probe(page);
    const vd = s.babbling;
    assert.equal(vd.failed, null);
    assert.ok(vd.executed >= 100000, String(vd.executed));
    assert.deepEqual(vd.classes, ['silent', 'unarticulated', 'articulated']);
    assert.deepEqual(vd.modules, ['formants', 'intensity', 'closure', 'imitation', 'random']);
    // Every window's shares sum to 1; each class appears in the run.
    for (const w of vd.shares) assert.ok(Math.abs(w.reduce((a, b) => a + b, 0) - 1) < 1e-9, JSON.stringify(w));
    for (let c = 0; c < 3; c++) assert.ok(vd.shares.some((w) => w[c] > 0), `${vd.classes[c]} never produced`);
    // The caregiver: nine attempts drawn, and the error on its vowels fell.
    assert.equal(vd.attempts, 9);
    assert.ok(vd.imitationError[vd.imitationError.length - 1] < 0.5 * vd.imitationError[0], JSON.stringify(vd.imitationError.slice(0, 3)));
    // ?play=1: the day plays three productions of each class, in developmental order, each 0.5 s at 16 kHz.
    await until(page, (x) => x.babbling.played.length >= 9, null, 30000);
    const classes = (await probe(page)).babbling.played.slice(0, 9).map((p) => p.class);
    assert.deepEqual(classes, [0, 0, 0, 1, 1, 1, 2, 2, 2]);
    const buffers = await started(page);
    assert.ok(buffers.length >= 9);
    for (const b of buffers.slice(0, 9)) assert.deepEqual([b.length, b.rate], [8000, 16000]);
    // A silent production is all zeros; a voiced one is heard.
    assert.equal(buffers[0].peak, 0);
    assert.ok(buffers[3].peak > 0.5 && buffers[6].peak > 0.5, JSON.stringify(buffers.map((b) => b.peak)));
    // The plots: the classes' bands, the modules' and the chart's vowels.
    const timeline = await pixelStats(page, '#mb-timeline', { silent: '#9a9a9a', unarticulated: '#56b4e9' });
    for (const [k, n] of Object.entries(timeline.near)) assert.ok(n > 100, `timeline: ${k} not drawn (${n} pixels)`);
    const modules = await pixelStats(page, '#mb-shares', { imitation: '#d55e00', closure: '#cc79a7' });
    for (const [k, n] of Object.entries(modules.near)) assert.ok(n > 100, `modules: ${k} not drawn (${n} pixels)`);
    const chart = await pixelStats(page, '#mb-chart', { attempts: '#d55e00' });
    assert.ok(chart.near.attempts > 20, `the attempts are not drawn (${chart.near.attempts})`);
    // A click on the timeline plays the production made then.
    const before = (await probe(page)).babbling.played.length;
    const box = await page.locator('#mb-timeline').boundingBox();
    await page.mouse.click(box.x + box.width * 0.6, box.y + box.height * 0.5);
    await until(page, (x, n) => x.babbling.played.length > n, before, 10000);
    const last = (await probe(page)).babbling.played.at(-1);
    assert.ok(last.at > 30000 && last.at < 90000, JSON.stringify(last));
    assert.match(await page.textContent('#mb-said'), /Playing production/);
  });
});

test('the vocal-development scene refuses bad controls and restarts without the caregiver', async () => {
  await withPage('vocaldev-controls', '/?preset=vocal-development&seed=1', {}, async (t) => {
    const { page } = t;
    await until(page, (x) => x.babbling.executed > 0, null, 20000);
    await page.fill('#mb-iterations', '0');
    await page.dispatchEvent('#mb-iterations', 'change');
    assert.match(await page.textContent('#mb-error'), /Iterations/);
    await page.fill('#mb-iterations', '3000');
    await page.uncheck('#mb-imitation');
    await until(page, (x) => x.babbling.options.imitation === false && x.babbling.done, null, 30000);
    const s = (await probe(page)).babbling;
    assert.equal(await page.textContent('#mb-error'), '');
    assert.deepEqual(s.modules, ['formants', 'intensity', 'closure', 'random']);
    assert.ok(s.executed >= 3000 && s.executed < 3006, String(s.executed));
    await page.click('#mb-close');
    assert.equal(await page.isVisible('#babbling'), false);
  });
});
