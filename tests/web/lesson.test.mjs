// The lesson (web/src/lesson.html) as a student and an instructor use it:
// every part is linkable and has two or three questions, every widget on it
// opens and plays to the end (the first one's returns equal the native CLI's),
// a link to a part starts that part's widget, each part links to the full
// explorer with the same experiment, axe reports nothing, and the printed
// lesson keeps the text, questions and links without the widgets.
// Screenshots at desktop and phone widths and in print.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { startBrowser, newPage, waitForStatus, scoreboard, nativeReturn, root, shot } from './support.mjs';

const AXE = path.join(root, 'web/node_modules/axe-core/axe.min.js');
const PARTS = ['figure-1', 'naive', 'noisy-expert', 'costly', 'hidden', 'planner'];
let env;
before(async () => { env = await startBrowser(); });
after(async () => { await env?.close(); });

test('every part of the lesson has its questions, and every widget on it opens and plays', async () => {
  const { page, errors, close } = await newPage(env.browser);
  await page.goto(`${env.base}/lesson.html`);
  assert.deepEqual(await page.$$eval('section.part', (s) => s.map((e) => e.id)), PARTS);
  assert.deepEqual(await page.$$eval('.toc a', (a) => a.map((e) => e.getAttribute('href'))), PARTS.map((p) => `#${p}`));
  for (const id of PARTS) {
    const part = page.locator(`#${id}`);
    const questions = await part.locator('.questions li').count();
    assert.ok(questions >= 2 && questions <= 3, `${id}: ${questions} questions`);
    await part.locator('hub-explorer').scrollIntoViewIfNeeded();
    await waitForStatus(page, /Press Play/, { prefix: `#${id}`, timeout: 60000 });
    await part.locator('[data-role=play]').click();
    await waitForStatus(page, /^Done/, { prefix: `#${id}`, timeout: 120000 });
    const board = await scoreboard(page, `#${id}`);
    assert.ok(board.length >= 2 && board.every((r) => r.t > 0), `${id}: every policy ran`);
    // The full-explorer link reproduces the widget's experiment.
    const href = await part.locator('.open-link a').getAttribute('href');
    const q = new URL(href).searchParams;
    assert.equal(q.get('policies'), await part.locator('hub-explorer').getAttribute('policies').then((p) => p.split(';').map((s) => s.trim()).join(';')));
  }
  const first = await scoreboard(page, '#figure-1');
  for (const r of first) {
    const native = nativeReturn({ scenario: 'fruit', task: '', policy: r.policy, seed: 11, steps: 150 });
    assert.ok(Math.abs(r.ret - native) < 0.0005 + 1e-9, `${r.policy}: lesson ${r.ret}, native ${native}`);
  }
  await page.locator('#hidden').scrollIntoViewIfNeeded();
  await page.locator('#hidden').screenshot({ path: shot('lesson-hidden.png') });
  assert.deepEqual(errors, []);
  await close();
});

test('a link to a part opens there and starts that widget; the full-explorer link opens the same run', async () => {
  const { page, errors, close } = await newPage(env.browser);
  await page.goto(`${env.base}/lesson.html#costly`);
  await waitForStatus(page, /Press Play/, { prefix: '#costly', timeout: 60000 });
  assert.equal(await page.evaluate(() => document.querySelector('#figure-1 hub-explorer .hx') === null), true, 'part 1, off screen, has not loaded');
  const href = await page.locator('#costly .open-link a').getAttribute('href');
  await page.goto(href);
  await waitForStatus(page, /Press Play/);
  assert.deepEqual((await scoreboard(page)).map((r) => r.policy), ['ats-posterior', 'myopic', 'oracle']);
  assert.equal(await page.locator('[data-role=scenario]').inputValue(), 'covid-vaccine');
  assert.deepEqual(errors, []);
  await close();
});

test('the lesson at desktop and phone widths: no axe violations, no sideways scrolling; in print: text, questions, links', async () => {
  for (const viewport of [{ width: 1280, height: 900 }, { width: 390, height: 844 }]) {
    const { page, errors, close } = await newPage(env.browser, { viewport });
    await page.goto(`${env.base}/lesson.html`);
    await page.screenshot({ path: shot(`lesson-${viewport.width}.png`) });
    await page.locator('#figure-1 hub-explorer').scrollIntoViewIfNeeded();
    await waitForStatus(page, /Press Play/, { prefix: '#figure-1', timeout: 60000 });
    await page.screenshot({ path: shot(`lesson-${viewport.width}-part1.png`) });
    assert.ok(await page.evaluate(() => document.documentElement.scrollWidth) <= viewport.width, 'no horizontal scrolling');
    await page.addScriptTag({ path: AXE });
    const result = await page.evaluate(() => window.axe.run(document, { resultTypes: ['violations'] }));
    assert.deepEqual(result.violations.flatMap((v) => v.nodes.map((n) => `${v.id}: ${n.target.join(' ')}`)), []);
    if (viewport.width === 1280) {
      await page.emulateMedia({ media: 'print' });
      assert.equal(await page.locator('hub-explorer').first().isVisible(), false, 'no widgets on paper');
      assert.equal(await page.locator('#hidden .questions').isVisible(), true);
      assert.match(await page.locator('#hidden .open-link a').evaluate((a) => getComputedStyle(a, '::after').content), /index\.html\?/);
      await page.screenshot({ path: shot('lesson-print.png'), fullPage: true });
    }
    assert.deepEqual(errors, []);
    await close();
  }
});
