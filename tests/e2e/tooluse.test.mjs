// The tool-use scene in the page (docs/tool-use.md): the preset "Curiosity and the noisy TV"
// opens it with active model babbling (modular-riac) and every distractor, runs in its own
// worker (js/tooluse-runner.js), animates the last movement and plots the record. Served from
// www/ as the other suites (tests/e2e/harness.mjs); fails on a console error, a page error or a
// request that leaves the origin.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startHarness, stopHarness, probe, until, withPage, pixelStats } from './harness.mjs';

before(startHarness);
after(stopHarness);

/** The colours of the arm, the toys of stick 1 and stick 2 (the core's looks; www/js/movement.js's arm): the cat and the dog may have walked out of view. */
const COLOURS = { arm: '#ff5c5c', 'toy-1': '#e69f00', 'stick-2': '#cc79a7' };

test('the noisy-TV preset opens the tool-use scene (AMB, both distractors), runs thousands of iterations, animates the arm and plots shares that sum to 1 and finite interests', async () => {
  await withPage('tooluse', '/?preset=noisy-tv&seed=3', {}, async (t) => {
    const { page } = t;
    let s = await probe(page);
    assert.equal(s.preset, 'noisy-tv');
    assert.equal(await page.getAttribute('#preset-noisy-tv', 'aria-pressed'), 'true');
    assert.equal(await page.isVisible('#babbling'), true);
    assert.equal(s.playing, false, 'the page\'s own run stays paused');
    assert.deepEqual(s.babbling.options, { seed: 3, env: 'tool-use', condition: 'modular-riac', distractors: 'both', iterations: 100000 });
    assert.equal(await page.inputValue('#mb-condition'), 'modular-riac');
    // The panel shows what the environment's scene has (the core's SceneView): the replayed
    // movement and the distractors, no timeline, vowel chart, caregiver or sound.
    assert.equal(s.babbling.env, 'tool-use');
    for (const id of ['#mb-scene', '#mb-distractors']) assert.equal(await page.isVisible(id), true, id);
    for (const id of ['#mb-timeline', '#mb-chart', '#mb-imitation', '#mb-listen']) assert.equal(await page.isVisible(id), false, id);
    assert.match(await page.innerText('#babbling h2'), /^Tool use: the Arm-Tool-Toy environment$/);
    assert.equal(await page.inputValue('#mb-distractors'), 'both');
    // The preset's sentences, with the study's figures (docs/tool-use.md).
    const note = await page.textContent('#mb-note');
    assert.match(note, /noisy TV/);
    assert.match(note, /0\.11 of AMB’s goals/);
    assert.doesNotMatch(note, /\{\{/);
    assert.equal(await page.textContent('#preset-note'), note);

    await until(page, (x) => x.babbling.executed >= 3000, null, 40000);
    const a = await probe(page);
    await until(page, (x, before) => x.babbling.executed > before + 200, a.babbling.executed, 10000);
    s = await probe(page);
    const tu = s.babbling;
    assert.equal(tu.playing, true);
    assert.equal(tu.failed, null);
    assert.ok(tu.episodes > 0 && tu.episodes < tu.executed, `${tu.episodes} episodes, ${tu.executed} iterations`);
    console.log(`tool use, AMB, both distractors: ${tu.executed} iterations, ${Math.round(tu.ips)} it/s of stepping in the worker`);
    // 15 modules and random motor babbling; the 8 still objects drawn as one band.
    assert.equal(tu.modules.length, 16);
    assert.deepEqual(tu.groups, ['hand', 'stick-1', 'stick-2', 'toy-1', 'toy-2', 'cat', 'dog', 'still', 'random']);
    // The shares the plot stacks: every window's sum to 1, the first windows all filled.
    assert.ok(tu.windowShares.length >= 3, JSON.stringify(tu.windowShares));
    for (const w of tu.windowShares) {
      assert.ok(w !== null, 'a window without episodes');
      assert.ok(Math.abs(w.reduce((x, y) => x + y, 0) - 1) < 1e-12, JSON.stringify(w));
      assert.ok(w.every((x) => x >= 0 && x <= 1));
    }
    // Random motor babbling: about 10 % of the episodes (the authors' share).
    const random = tu.windowShares.slice(0, -1).map((w) => w[w.length - 1]);
    assert.ok(random.every((x) => x > 0.02 && x < 0.25), JSON.stringify(random));
    // Interests: one row per checkpoint, one value per module, finite and ≥ 0; some module interesting by now.
    assert.equal(tu.interests.length, tu.checkpoints.length);
    for (const row of tu.interests) {
      assert.equal(row.length, 15);
      assert.ok(row.every((v) => Number.isFinite(v) && v >= 0), JSON.stringify(row));
    }
    assert.ok(tu.interests[tu.interests.length - 1].some((v) => v > 0), 'every interest is 0');
    // Exploration: the hand's share of cells grows past the still objects' one cell.
    const hand = tu.objects.indexOf('hand');
    const still = tu.objects.indexOf('static-1');
    assert.ok(tu.coverage.every((v) => v >= 0 && v <= 1));
    assert.ok(tu.coverage[hand] > 0.001, `hand ${tu.coverage[hand]}`);
    assert.equal(tu.coverage[still], 1 / 10000);
    // The scene: animated (frames drawn), a movement of 50 steps; the arm, stick 2 and the toys of stick 1 on the canvas.
    assert.equal(tu.movementSteps, 50);
    const drawn = tu.drawn.frames;
    await until(page, (x, d) => x.babbling.drawn.frames > d + 10, drawn, 10000);
    const scene = await pixelStats(page, '#mb-scene', COLOURS);
    assert.ok(scene.differing > 0.01, `the scene is nearly empty (${scene.differing})`);
    for (const [k, n] of Object.entries(scene.near)) assert.ok(n > 20, `scene: ${k} not drawn (${n} pixels)`);
    // The plots are drawn: the shares' bands, the interests' and the exploration's curves.
    const shares = await pixelStats(page, '#mb-shares', { hand: '#56b4e9', random: '#555555' });
    for (const [k, n] of Object.entries(shares.near)) assert.ok(n > 100, `shares: ${k} not drawn (${n} pixels)`);
    for (const id of ['mb-interest', 'mb-coverage']) {
      const p = await pixelStats(page, `#${id}`);
      assert.ok(p.differing > 0.02, `${id} is nearly empty`);
    }
    const legend = (await page.evaluate(() => window.__babbleTestHook.plot('mb-shares'))).texts.filter((x) => x.role === 'legend').map((x) => x.text);
    assert.ok(legend.some((x) => x.startsWith('cat (walks) ')), legend.join(' | '));
    assert.match(await page.textContent('#mb-status'), /iterations · .* it\/s/);
    // Pause holds the counter; Close stops the run and hides the scene.
    await page.click('#mb-play');
    await until(page, (x) => !x.babbling.playing, null, 5000);
    await new Promise((ok) => setTimeout(ok, 300));
    const paused = (await probe(page)).babbling.executed;
    await new Promise((ok) => setTimeout(ok, 500));
    assert.equal((await probe(page)).babbling.executed, paused);
    await page.click('#mb-close');
    assert.equal(await page.isVisible('#babbling'), false);
  });
});

test('the tool-use scene refuses bad controls with a message and restarts on a new condition', async () => {
  await withPage('tooluse-controls', '/?preset=noisy-tv&seed=1', {}, async (t) => {
    const { page } = t;
    await until(page, (x) => x.babbling.executed > 0, null, 20000);
    await page.fill('#mb-iterations', '0');
    await page.dispatchEvent('#mb-iterations', 'change');
    assert.match(await page.textContent('#mb-error'), /Iterations/);
    await page.fill('#mb-iterations', '2000');
    await page.selectOption('#mb-condition', 'modular-random');
    await until(page, (x) => x.babbling.options.condition === 'modular-random' && x.babbling.done, null, 30000);
    const s = (await probe(page)).babbling;
    assert.equal(await page.textContent('#mb-error'), '');
    assert.ok(s.executed >= 2000 && s.executed < 2005, String(s.executed));
    assert.equal(s.playing, false, 'a finished run stops');
    // Random model babbling: no interest is computed.
    assert.ok(s.interests.every((row) => row.every((v) => v === 0)));
  });
});
