#!/usr/bin/env node
// The explorer's measured goals (docs/PERFORMANCE.md), in Debian's Chromium through
// playwright-core: first paint, time until Play is offered, and a 1000-step
// ats-posterior episode (with the oracle) from Play to Done with the main
// thread's long tasks while playing (goal: none over 50 ms), three page loads; then the
// time of a reset; then what the explorer and the lesson (with its first widget
// started) transfer, gzipped as a static host would send them (goal: < 400 KB each).
// Needs web/dist (scripts/build-web.sh). Run: node scripts/bench-web.mjs
// The server and browser are the browser tests' (tests/web/support.mjs).
import zlib from 'node:zlib';
import { startBrowser, newPage } from '../tests/web/support.mjs';

const env = await startBrowser();
const browser = env.browser;
for (let i = 0; i < 3; i++) {
  const { page, close } = await newPage(browser);   // collects long tasks (window.__longTasks)
  await page.goto(`${env.base}/index.html?scenario=paper-recommendation&task=1217&policy=ats-posterior&seed=1&steps=1000`);
  await page.waitForFunction(() => document.querySelector('[data-role=status]')?.textContent.includes('Press Play'));
  const paint = await page.evaluate(() => performance.getEntriesByType('paint').map((p) => [p.name, Math.round(p.startTime)]));
  const ready = await page.evaluate(() => Math.round(performance.now()));
  const play = page.locator('[data-role=play]');
  await play.waitFor();
  const before = await page.evaluate(() => window.__longTasks.length);
  const t0 = Date.now();
  await play.click();
  await page.waitForFunction(() => document.querySelector('[data-role=status]').textContent.startsWith('Done'), null, { timeout: 60000 });
  const seconds = (Date.now() - t0) / 1000;
  await page.waitForTimeout(250);   // the last frame
  const timings = await page.evaluate(() => window.__hublab.probe.timings);
  const long = await page.evaluate((n) => window.__longTasks.slice(n).map(Math.round), before);
  console.log(`run ${i + 1}: 1000 steps in ${seconds.toFixed(2)} s; paints ${JSON.stringify(paint)}; ready to play at ${ready} ms; ` +
    `longest message handling ${timings.progress.toFixed(1)} ms, drawing task ${timings.draw.toFixed(1)} ms; long tasks while playing ${JSON.stringify(long)} ms ` +
    `(longest ${long.length ? Math.max(...long) : 0} ms; goal: none over 50 ms)`);
  await close();
}
// Resets: 50 reopenings of the same four episodes, each awaited, timed in the page.
{
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  await page.goto(`${env.base}/index.html?scenario=paper-recommendation&task=1217&policies=ats-posterior;naive;myopic&seed=1&steps=300`);
  await page.waitForFunction(() => document.querySelector('[data-role=status]')?.textContent.includes('Press Play'));
  const ms = await page.evaluate(async () => {
    const view = window.__hublab;
    const t0 = performance.now();
    for (let i = 0; i < 50; i++) {
      const opened = new Promise((resolve) => view.root.addEventListener('hub-opened', resolve, { once: true }));
      view.restart();
      await opened;
    }
    return (performance.now() - t0) / 50;
  });
  console.log(`reset (4 episodes reopened and redrawn): ${ms.toFixed(1)} ms each over 50`);
  await page.close();
}
// Transfer: every response a first visit fetches (the worker's included), each body gzipped (level 9, as a
// static host would compress it; the .wasm too), until the page offers Play.
async function transfer(url, { widget = null } = {}) {
  const { page, close } = await newPage(browser);
  const sizes = new Map();
  page.context().on('response', async (r) => {
    try { sizes.set(new URL(r.url()).pathname, zlib.gzipSync(await r.body(), { level: 9 }).length); } catch { /* a redirect or aborted body */ }
  });
  await page.goto(`${env.base}/${url}`);
  if (widget) await page.locator(widget).scrollIntoViewIfNeeded();
  await page.waitForFunction((sel) => document.querySelector(`${sel} [data-role=status]`)?.textContent.includes('Press Play'), widget ?? '', { timeout: 60000 });
  await page.waitForTimeout(500);
  const total = [...sizes.values()].reduce((a, b) => a + b, 0);
  const largest = [...sizes].sort((a, b) => b[1] - a[1]).slice(0, 4).map(([p, b]) => `${p} ${(b / 1024).toFixed(0)} KB`).join(', ');
  console.log(`${url}: ${sizes.size} files, ${(total / 1024).toFixed(0)} KB gzipped (goal: < 400 KB); largest: ${largest}`);
  await close();
}
await transfer('index.html?scenario=paper-recommendation&task=1217&policy=ats-posterior&seed=1&steps=300');
await transfer('lesson.html', { widget: '#figure-1' });
await env.close();
