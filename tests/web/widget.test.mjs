// The widget and the iframe, on the mock course page (web/examples/course-page.html):
// a widget starts only when scrolled into view, two widgets run independently
// on one shared module (and match the native CLI), the iframe works and sizes
// itself through its height message, a widget playing pauses off screen and in a
// hidden tab, and autoplay yields to
// prefers-reduced-motion. Screenshots of the course page at desktop and phone widths.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startBrowser, newPage, waitForStatus, scoreboard, nativeReturn, shot } from './support.mjs';

let env;
before(async () => { env = await startBrowser(); });
after(async () => { await env?.close(); });

const started = (page, id) => page.evaluate((sel) => document.querySelector(sel).querySelector('.hx') !== null, `#${id}`);

test('widgets start when scrolled into view and run independently on one shared module', async () => {
  const { page, errors, close } = await newPage(env.browser);
  await page.goto(`${env.base}/examples/course-page.html`);
  await waitForStatus(page, /Press Play/, { prefix: '#widget-a' });
  assert.equal(await started(page, 'widget-a'), true, 'the first widget, in view, started');
  assert.equal(await started(page, 'widget-b'), false, 'the second, far below, has not');
  assert.match(await page.locator('#widget-b').textContent(), /loads when scrolled into view/);
  await page.locator('#widget-a [data-role=play]').click();
  await waitForStatus(page, /^Done/, { prefix: '#widget-a', timeout: 120000 });
  await page.locator('#widget-b').scrollIntoViewIfNeeded();
  await waitForStatus(page, /Press Play/, { prefix: '#widget-b' });
  // b is fresh while a is done: separate sessions.
  assert.equal((await scoreboard(page, '#widget-b'))[0].t, 0);
  await page.locator('#widget-b [data-role=play]').click();
  await page.locator('#widget-a [data-role=reset]').click();
  await waitForStatus(page, /Press Play/, { prefix: '#widget-a' });
  await waitForStatus(page, /^Done/, { prefix: '#widget-b' });
  const a = await scoreboard(page, '#widget-a'), b = await scoreboard(page, '#widget-b');
  assert.equal(a[0].t, 0, 'resetting a did not touch b');
  assert.deepEqual(b.map((r) => r.policy), ['myopic', 'random-arms', 'oracle']);
  for (const r of b) {
    const native = nativeReturn({ scenario: 'fruit', task: '', policy: r.policy, seed: 11, steps: 150 });
    assert.ok(Math.abs(r.ret - native) < 0.0005 + 1e-9, `${r.policy}: widget ${r.ret}, native ${native}`);
  }
  // Hidden parts are gone, the asked-for plots are there.
  assert.equal(await page.locator('#widget-b [data-part=editor]').isVisible(), false);
  assert.deepEqual(await page.$$eval('#widget-b [data-plot]:not([hidden])', (f) => f.map((e) => e.dataset.plot)), ['reward', 'best', 'items']);
  assert.equal(await page.evaluate(() => document.querySelector('#widget-a').view.client === document.querySelector('#widget-b').view.client), true,
    'both widgets talk to one client, one worker, one module');
  await page.locator('#widget-b').screenshot({ path: shot('widget.png') });
  assert.deepEqual(errors, []);
  await close();
});

test('a widget playing pauses off screen and in a hidden tab, and plays on when seen again', async () => {
  const { page, errors, close } = await newPage(env.browser);
  await page.goto(`${env.base}/examples/course-page.html`);
  await waitForStatus(page, /Press Play/, { prefix: '#widget-a' });
  await page.locator('#widget-a [data-role=speed]').selectOption('10');
  await page.locator('#widget-a [data-role=play]').click();
  await page.waitForFunction(() => Number(document.querySelector('#widget-a [data-role=scoreboard] tbody tr td').textContent) >= 3);
  const t = async () => (await scoreboard(page, '#widget-a'))[0].t;
  // Scrolled away: paused, and it stays where it was.
  await page.evaluate(() => window.scrollTo(0, document.body.scrollHeight));
  await waitForStatus(page, /while out of view/, { prefix: '#widget-a' });
  await page.waitForTimeout(300);   // a step the worker posted before it heard the pause may still arrive
  const at = await t();
  await page.waitForTimeout(800);
  assert.equal(await t(), at, `no step while off screen (t ${at} then ${await t()})`);
  // Back in view: it plays on.
  await page.locator('#widget-a').scrollIntoViewIfNeeded();
  await waitForStatus(page, /^Playing/, { prefix: '#widget-a' });
  await page.waitForFunction((before) => Number(document.querySelector('#widget-a [data-role=scoreboard] tbody tr td').textContent) > before, at);
  // A hidden tab (the browser says so by document.visibilityState): paused too, and on again when shown.
  const setHidden = (hidden) => page.evaluate((h) => {
    Object.defineProperty(document, 'visibilityState', { configurable: true, get: () => (h ? 'hidden' : 'visible') });
    document.dispatchEvent(new Event('visibilitychange'));
  }, hidden);
  await setHidden(true);
  await waitForStatus(page, /while out of view/, { prefix: '#widget-a' });
  await setHidden(false);
  await waitForStatus(page, /^Playing/, { prefix: '#widget-a' });
  assert.deepEqual(errors, []);
  await close();
});

test('the iframe runs the explorer and reports its height to the page', async () => {
  const { page, errors, close } = await newPage(env.browser);
  await page.goto(`${env.base}/examples/course-page.html`);
  await page.evaluate(() => { window.__frameMessages = []; addEventListener('message', (e) => window.__frameMessages.push(e.data)); });
  await page.locator('#frame').scrollIntoViewIfNeeded();
  await page.waitForFunction(() => document.getElementById('frame').contentDocument?.querySelector('[data-role=status]'));
  const inner = page.frames().find((f) => f.url().includes('embed.html'));
  await waitForStatus(inner, /Press Play/);
  await inner.locator('[data-role=play]').click();
  await waitForStatus(inner, /^Done/);
  await page.waitForTimeout(300);
  const height = await page.$eval('#frame', (f) => parseFloat(f.style.height));
  const content = await inner.evaluate(() => document.getElementById('embed').getBoundingClientRect().height);
  assert.ok(Math.abs(height - (content + 16)) <= 2, `the frame is as tall as its content: ${height} vs ${content} + padding`);
  // The same height in Canvas's LTI resize message, beside each hublab:height.
  const messages = await page.evaluate(() => window.__frameMessages);
  const ours = messages.filter((m) => m?.type === 'hublab:height').map((m) => m.height);
  const canvas = messages.filter((m) => typeof m === 'string').map((m) => JSON.parse(m)).filter((m) => m.subject === 'lti.frameResize').map((m) => m.height);
  assert.ok(ours.length > 0);
  assert.deepEqual(canvas, ours);
  const board = await scoreboard(inner);
  const native = nativeReturn({ scenario: 'fruit', task: '', policy: 'ats-posterior', seed: 5, steps: 100 });
  assert.ok(Math.abs(board[0].ret - native) < 0.0005 + 1e-9, `iframe ${board[0].ret}, native ${native}`);
  await page.locator('#frame').screenshot({ path: shot('widget-iframe.png') });
  assert.deepEqual(errors, []);
  await close();
});

test('autoplay plays when shown, and never under prefers-reduced-motion', async () => {
  for (const reducedMotion of ['no-preference', 'reduce']) {
    const { page, errors, close } = await newPage(env.browser, { reducedMotion });
    await page.goto(`${env.base}/embed.html?scenario=fruit&policies=myopic&steps=60&autoplay=1`);
    if (reducedMotion === 'reduce') {
      await waitForStatus(page, /Press Play/);
      await page.waitForTimeout(500);
      assert.equal((await scoreboard(page))[0].t, 0, 'no autoplay under reduced motion');
    } else {
      await waitForStatus(page, /^Done/);
    }
    assert.deepEqual(errors, []);
    await close();
  }
});

test('the course page at a phone width', async () => {
  const { page, errors, close } = await newPage(env.browser, { viewport: { width: 390, height: 844 } });
  await page.goto(`${env.base}/examples/course-page.html`);
  await waitForStatus(page, /Press Play/, { prefix: '#widget-a' });
  await page.locator('#widget-a [data-role=play]').click();
  await waitForStatus(page, /^Done/, { prefix: '#widget-a', timeout: 120000 });
  await page.waitForTimeout(200);
  await page.screenshot({ path: shot('widget-phone.png') });
  const width = await page.evaluate(() => document.documentElement.scrollWidth);
  assert.ok(width <= 390, `no horizontal scrolling at a phone width (${width} px)`);
  assert.deepEqual(errors, []);
  await close();
});

test('a widget taken off the page leaves nothing behind: no window listeners, no running view', async () => {
  const { page, errors, close } = await newPage(env.browser);
  // Every listener added to the window, and whether it is still there (removed, or its signal aborted).
  await page.addInitScript(() => {
    const live = new Set();
    window.__windowListeners = live;
    const add = window.addEventListener.bind(window), remove = window.removeEventListener.bind(window);
    window.addEventListener = (type, fn, options) => {
      const entry = { type, fn };
      live.add(entry);
      options?.signal?.addEventListener('abort', () => live.delete(entry));
      return add(type, fn, options);
    };
    window.removeEventListener = (type, fn, options) => {
      for (const e of live) if (e.type === type && e.fn === fn) live.delete(e);
      return remove(type, fn, options);
    };
  });
  await page.goto(`${env.base}/examples/course-page.html`);
  await waitForStatus(page, /Press Play/, { prefix: '#widget-a' });
  const printListeners = () => page.evaluate(() => [...window.__windowListeners].filter((e) => e.type.endsWith('print')).length);
  assert.equal(await printListeners(), 2, 'the started widget listens for printing (beforeprint, afterprint)');
  await page.evaluate(() => document.querySelector('#widget-a').remove());
  assert.equal(await printListeners(), 0, 'its listeners went with it');
  assert.equal(await page.evaluate(() => document.querySelector('#widget-a')), null);
  assert.deepEqual(errors, []);
  await close();
});
