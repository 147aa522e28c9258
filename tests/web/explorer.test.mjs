// The explorer page in a real browser, used as a person would: it loads with
// no console errors, plays ATS against naive for 300 steps with every plot,
// the log and the planner view updating, shows the same numbers as the native
// CLI, draws at most a few figures per main-thread task while playing (its
// long tasks are measured and reported, not asserted: on a loaded machine the
// compositor's stalls are not the page's; docs/PERFORMANCE.md), is played by
// keyboard alone at a phone width, and a shared URL reproduces its run.
// Screenshots at desktop and phone widths go to build/web-screens/.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startBrowser, newPage, openExplorer as open, waitForStatus, scoreboard, nativeReturn, shot } from './support.mjs';

let env;
before(async () => { env = await startBrowser(); });
after(async () => { await env?.close(); });

const openExplorer = (query, options) => open(env, query, options);

test('playing ATS against naive for 300 steps updates every view and matches the native CLI', async (t) => {
  const { page, errors, close } = await openExplorer('?scenario=paper-recommendation&task=1217&policy=ats-posterior&policy=naive:T=50,teacher=2&seed=1&steps=300');
  // Playwright installs its selector engine in the page on the first locator
  // call, itself a long task: let that happen before counting.
  await page.locator('[data-role=play]').waitFor();
  await page.waitForTimeout(100);
  const before = await page.evaluate(() => window.__longTasks.length);
  await page.locator('[data-role=play]').click();
  await waitForStatus(page, /^Done/, { timeout: 120000 });
  await page.waitForTimeout(250);  // the last frame
  // Read before the screenshot, whose own layout and paint would count as a long task.
  const longTasks = await page.evaluate((n) => window.__longTasks.slice(n), before);
  await page.screenshot({ path: shot('explorer-desktop.png'), fullPage: true });
  const board = await scoreboard(page);
  assert.deepEqual(board.map((b) => b.policy), ['ats-posterior', 'naive:T=50,teacher=2', 'oracle']);
  for (const b of board) {
    assert.equal(b.t, 300, `${b.policy} reached step 300`);
    const native = nativeReturn({ policy: b.policy, steps: 300 });
    assert.ok(Math.abs(b.ret - native) < 0.0005 + 1e-9, `${b.policy}: page ${b.ret}, native ${native}`);
  }
  assert.ok(board[0].ret > board[1].ret, 'ATS earns more than naive on this task');
  assert.ok(await page.$$eval('[data-role=log] li', (l) => l.length) >= 100, 'the log lists the steps');
  assert.match(await page.$eval('[data-role=log] li', (l) => l.textContent), /^(pull .*: got |ask .*: .* > )/);
  assert.ok(await page.$$eval('[data-role=insight] tbody tr', (r) => r.length) >= 2, 'the planner view shows the root actions');
  assert.match(await page.locator('[data-role=insight-summary]').textContent(), /At step 300, ats-posterior .*simulations/);
  for (const key of ['reward', 'regret', 'best', 'entropy', 'items', 'teachers']) {
    assert.equal(await page.$$eval(`[data-plot=${key}] canvas`, (c) => c.length), 1, key);
    assert.match(await page.locator(`[data-plot=${key}] [data-role=summary]`).textContent(), /t = 300/, `${key} has a text summary`);
    await page.locator(`[data-plot=${key}] details.hx-table summary`).click();   // built when opened (a toggle event)
    await page.waitForFunction((k) => document.querySelectorAll(`[data-plot=${k}] [data-role=table] tbody tr`).length >= 10, key, { timeout: 5000 });
  }
  // Regret is the oracle's return minus the policy's.
  const regret = await page.locator('[data-plot=regret] [data-role=summary]').textContent();
  const shown = Number(regret.match(/ats-posterior (-?[0-9.]+)/)[1]);
  assert.ok(Math.abs(shown - (board[2].ret - board[0].ret)) < 0.0015, `regret ${shown} = oracle ${board[2].ret} - ats ${board[0].ret}`);
  // Counted, not timed: every drawing task while playing ran at most DRAW_CHUNK figures.
  const { work, timings } = await page.evaluate(() => ({ work: window.__hublab.probe.work, timings: window.__hublab.probe.timings }));
  assert.ok(work.tasksWhilePlaying >= 10, `the figures were redrawn while playing (${work.tasksWhilePlaying} tasks)`);
  assert.ok(work.mostStepsPerTask <= work.drawChunk, `at most ${work.drawChunk} drawing steps per task while playing (${work.mostStepsPerTask})`);
  t.diagnostic(`main thread while playing: longest drawing task ${timings.draw.toFixed(1)} ms, progress handler ${timings.progress.toFixed(1)} ms; ` +
    `long tasks ${JSON.stringify(longTasks.map((d) => Math.round(d)))} ms`);
  assert.deepEqual(errors, []);
  await close();
});

test('keyboard only at a phone width: Space plays, the data cursor reads a plot; a shared URL reproduces the run', async () => {
  const query = '?scenario=paper-recommendation&task=3191&policy=myopic&seed=7&steps=40';
  const first = await openExplorer(query, { viewport: { width: 390, height: 844 } });
  const { page } = first;
  await page.keyboard.press('Space');
  await waitForStatus(page, /^Done/);
  await page.waitForTimeout(250);
  const board = await scoreboard(page);
  assert.equal(board[0].t, 40);
  // Tab to the reward plot, then arrows move the cursor, whose readout is the legend.
  await page.locator('[data-plot=reward] [data-role=plot]').focus();
  await page.keyboard.press('Home');
  for (let i = 0; i < 10; i++) await page.keyboard.press('ArrowRight');
  await page.waitForTimeout(150);
  assert.equal(await page.locator('[data-role=scrub-value]').textContent(), 't = 10');
  const legend = await page.$$eval('[data-plot=reward] .u-legend .u-series', (rows) => rows.map((r) => r.textContent));
  const at10 = nativeReturn({ task: '3191', policy: 'myopic', seed: 7, steps: 40, upTo: 10 });
  assert.ok(legend.some((l) => l.includes('myopic') && Math.abs(Number(l.split(/\s+/).pop().replace(/[^0-9.-]/g, '')) - at10) < 0.01), `legend ${legend} shows ${at10}`);
  await page.keyboard.press('End');
  await page.screenshot({ path: shot('explorer-phone.png'), fullPage: true });
  const width = await page.evaluate(() => document.documentElement.scrollWidth);
  assert.ok(width <= 390, `no horizontal scrolling at a phone width (${width} px)`);
  const url = page.url();
  assert.match(url, /seed=7/);
  const again = await openExplorer(new URL(url).search, { viewport: { width: 390, height: 844 } });
  await again.page.locator('[data-role=play]').click();
  await waitForStatus(again.page, /^Done/);
  await again.page.waitForTimeout(250);
  assert.deepEqual((await scoreboard(again.page)).map((b) => b.text), board.map((b) => b.text));
  assert.deepEqual(first.errors.concat(again.errors), []);
  await first.close();
  await again.close();
});

test('scrubbing back through a finished run shows that step everywhere, planner view included', async () => {
  const { page, errors, close } = await openExplorer('?scenario=paper-recommendation&task=1217&policies=ats-posterior&seed=2&steps=60');
  await page.locator('[data-role=play]').click();
  await waitForStatus(page, /^Done/);
  const scrub = page.locator('[data-role=scrub]');
  await scrub.focus();
  await scrub.evaluate((el) => { el.value = '25'; el.dispatchEvent(new Event('input', { bubbles: true })); });
  await page.waitForFunction(() => /At step 25,/.test(document.querySelector('[data-role=insight-summary]').textContent));
  const board = await scoreboard(page);
  assert.equal(board[0].t, 25);
  const native = nativeReturn({ policy: 'ats-posterior', seed: 2, steps: 60, upTo: 25 });
  assert.ok(Math.abs(board[0].ret - native) < 0.0005 + 1e-9, `at t = 25: page ${board[0].ret}, native ${native}`);
  assert.equal(await page.$eval('[data-role=log] li.hx-current', (li) => li.value), 25);
  await page.locator('[data-role=live]').click();
  assert.equal((await scoreboard(page))[0].t, 60);
  assert.deepEqual(errors, []);
  await close();
});

test('a bad policy option in the URL shows the field error', async () => {
  const { page, close } = await newPage(env.browser);
  await page.goto(`${env.base}/index.html?scenario=fruit&policy=naive:T=-5`);
  await page.waitForFunction(() => document.querySelector('[data-role=status]').classList.contains('hx-error'), null, { timeout: 30000 });
  assert.match(await page.locator('[data-role=status]').textContent(), /^policy naive\.T: must lie in \[0, 100000000\]/);
  await close();
});

test('URL values out of range are clamped and said so', async () => {
  const { page, errors, close } = await openExplorer('?scenario=fruit&policies=myopic&steps=999999&seed=-3&speed=warp');
  const notice = await page.locator('[data-role=notice]').textContent();
  assert.match(notice, /steps: must be <= 100000; using 100000/);
  assert.match(notice, /seed: must be >= 0; using 0/);
  assert.match(notice, /speed: must be one of 10, 50, 200, max; using max/);
  assert.equal(await page.locator('[data-role=steps]').inputValue(), '100000');
  assert.match(page.url(), /steps=100000/);
  assert.deepEqual(errors, []);
  await close();
});
