// The explorer in a real browser (Debian's Chromium, driven by playwright-core
// from web/node_modules; never a downloaded browser), used as a person would:
// it loads with no console errors, plays ATS against naive for 300 steps with
// every plot, the log and the planner view updating, shows the same numbers as
// the native CLI, keeps the main thread free of long tasks while playing, and
// takes screenshots at desktop and phone widths (build/web-screens/).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { spawnSync } from 'node:child_process';
import { fileURLToPath, pathToFileURL } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const dist = process.env.HUBLAB_WEB_DIST ?? path.join(root, 'web/dist');
const cli = process.env.HUBLAB_CLI ?? path.join(root, 'build/native/native/hublab');
const shots = path.join(root, 'build/web-screens');
const { chromium } = await import(pathToFileURL(path.join(root, 'web/node_modules/playwright-core/index.mjs')).href);

const TYPES = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.css': 'text/css', '.wasm': 'application/wasm', '.png': 'image/png' };
let server, base, browser;

before(async () => {
  server = http.createServer((req, res) => {
    const file = path.join(dist, decodeURIComponent(new URL(req.url, 'http://x').pathname).replace(/\/$/, '/index.html'));
    if (!file.startsWith(dist) || !fs.existsSync(file)) { res.writeHead(404); res.end(); return; }
    res.writeHead(200, { 'content-type': TYPES[path.extname(file)] ?? 'application/octet-stream' });
    fs.createReadStream(file).pipe(res);
  });
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  base = `http://127.0.0.1:${server.address().port}`;
  fs.mkdirSync(shots, { recursive: true });
  browser = await chromium.launch({
    executablePath: '/usr/bin/chromium',
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync'],
  });
});

after(async () => {
  await browser?.close();
  server?.close();
});

// A page at `query`, with its console errors and long tasks collected.
async function openPage(query, viewport = { width: 1280, height: 800 }) {
  const page = await browser.newPage({ viewport });
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.addInitScript(() => {
    window.__longTasks = [];
    new PerformanceObserver((list) => { for (const e of list.getEntries()) window.__longTasks.push(e.duration); })
      .observe({ type: 'longtask', buffered: true });
  });
  await page.goto(`${base}/index.html${query}`);
  await page.waitForFunction(() => document.getElementById('status').textContent.includes('Press Play'), null, { timeout: 30000 });
  return { page, errors };
}

// The discounted return of the native CLI's episode at its last step.
function nativeReturn(policy, steps) {
  const r = spawnSync(cli, ['run', 'paper-recommendation', '-p', policy, '-t', '1217', '-s', '1', '-n', String(steps), '-f', 'jsonl'], { encoding: 'utf8' });
  assert.equal(r.status, 0, r.stderr);
  let g = 1, sum = 0;
  for (const line of r.stdout.trim().split('\n')) { g *= 0.99; sum += g * JSON.parse(line).expected_reward; }
  return sum;
}

test('playing ATS against naive for 300 steps updates every view and matches the native CLI', async () => {
  const query = '?scenario=paper-recommendation&task=1217&policy=ats-posterior&policy=naive:T=50,teacher=2&seed=1&steps=300';
  const { page, errors } = await openPage(query);
  // Playwright installs its selector engine in the page on the first locator
  // call, itself a long task: let that happen before counting.
  await page.getByTestId('play').waitFor();
  await page.waitForTimeout(100);
  const before = await page.evaluate(() => window.__longTasks.length);
  await page.getByTestId('play').click();
  await page.waitForFunction(() => document.getElementById('status').textContent.startsWith('Done'), null, { timeout: 120000 });
  await page.waitForTimeout(200);  // the last frame
  // Read before the screenshot, whose own layout and paint would count as a long task.
  const longTasks = await page.evaluate((n) => window.__longTasks.slice(n), before);
  await page.screenshot({ path: path.join(shots, 'explorer-desktop.png'), fullPage: true });
  const board = await page.$$eval('#scoreboard tbody tr', (rows) => rows.map((r) => ({
    policy: r.dataset.policy, t: Number(r.children[1].textContent), ret: Number(r.querySelector('[data-testid=return]').textContent) })));
  assert.deepEqual(board.map((b) => b.policy), ['ats-posterior', 'naive:T=50,teacher=2', 'oracle']);
  for (const b of board) {
    assert.equal(b.t, 300, `${b.policy} reached step 300`);
    assert.ok(Math.abs(b.ret - nativeReturn(b.policy, 300)) < 0.0005 + 1e-9, `${b.policy}: page ${b.ret}, native ${nativeReturn(b.policy, 300)}`);
  }
  assert.ok(board[0].ret > board[1].ret, 'ATS earns more than naive on this task');
  assert.ok(await page.$$eval('#log li', (l) => l.length) >= 100, 'the log lists the steps');
  assert.match(await page.$eval('#log li', (l) => l.textContent), /^(pull .*: got |ask .*: .* > )/);
  assert.ok(await page.$$eval('#insight tbody tr', (r) => r.length) >= 2, 'the planner view shows the root actions');
  assert.match(await page.getByTestId('insight-summary').textContent(), /simulations/);
  for (const id of ['plot-reward', 'plot-best', 'plot-entropy', 'plot-items', 'plot-teachers']) assert.equal(await page.$$eval(`#${id} canvas`, (c) => c.length), 1, id);
  assert.deepEqual(longTasks.filter((d) => d > 50), [], 'no long task over 50 ms on the main thread while playing');
  assert.deepEqual(errors, []);
  await page.close();
});

test('the page works at a phone width, and a shared URL reproduces the run', async () => {
  const query = '?scenario=paper-recommendation&task=3191&policy=myopic&seed=7&steps=40';
  const { page, errors } = await openPage(query, { width: 390, height: 844 });
  await page.keyboard.press('Space');  // keyboard-only play
  await page.waitForFunction(() => document.getElementById('status').textContent.startsWith('Done'), null, { timeout: 60000 });
  await page.waitForTimeout(200);
  const first = await page.$eval('#scoreboard [data-testid=return]', (c) => c.textContent);
  await page.screenshot({ path: path.join(shots, 'explorer-phone.png'), fullPage: true });
  const url = page.url();
  assert.match(url, /seed=7/);
  const again = await openPage(new URL(url).search, { width: 390, height: 844 });
  await again.page.getByTestId('play').click();
  await again.page.waitForFunction(() => document.getElementById('status').textContent.startsWith('Done'), null, { timeout: 60000 });
  await again.page.waitForTimeout(200);
  assert.equal(await again.page.$eval('#scoreboard [data-testid=return]', (c) => c.textContent), first);
  assert.deepEqual(errors.concat(again.errors), []);
  await page.close();
  await again.page.close();
});

test('a bad policy option in the URL shows the field error', async () => {
  const page = await browser.newPage();
  await page.goto(`${base}/index.html?scenario=fruit&policy=naive:T=-5`);
  await page.waitForFunction(() => document.getElementById('status').classList.contains('error'), null, { timeout: 30000 });
  assert.match(await page.getByTestId('status').textContent(), /^policy naive\.T: must lie in \[0, 100000000\]/);
  await page.close();
});
