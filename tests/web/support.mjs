// What the browser tests share: web/dist served on 127.0.0.1, Debian's
// Chromium driven by playwright-core from web/node_modules (never a
// downloaded browser), pages opened with their console errors and long tasks
// collected, and the native CLI for reference numbers.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { spawnSync } from 'node:child_process';
import { fileURLToPath, pathToFileURL } from 'node:url';

export const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const dist = process.env.HUBLAB_WEB_DIST ?? path.join(root, 'web/dist');
export const cli = process.env.HUBLAB_CLI ?? path.join(root, 'build/native/native/hublab');
export const shots = path.join(root, 'build/web-screens');
const { chromium } = await import(pathToFileURL(path.join(root, 'web/node_modules/playwright-core/index.mjs')).href);

const TYPES = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.css': 'text/css', '.wasm': 'application/wasm',
  '.png': 'image/png', '.json': 'application/json' };

// {base, browser, close()}: the server and the browser for one test file.
export async function startBrowser() {
  const server = http.createServer((req, res) => {
    const file = path.join(dist, decodeURIComponent(new URL(req.url, 'http://x').pathname).replace(/\/$/, '/index.html'));
    if (!file.startsWith(dist) || !fs.existsSync(file)) { res.writeHead(404); res.end(); return; }
    res.writeHead(200, { 'content-type': TYPES[path.extname(file)] ?? 'application/octet-stream' });
    fs.createReadStream(file).pipe(res);
  });
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  fs.mkdirSync(shots, { recursive: true });
  const browser = await chromium.launch({
    executablePath: '/usr/bin/chromium',
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync'],
  });
  return { base: `http://127.0.0.1:${server.address().port}`, browser, close: async () => { await browser.close(); server.close(); } };
}

// A new page (in its own context unless one is given) with console errors and long tasks collected.
export async function newPage(browser, { viewport = { width: 1280, height: 800 }, context = null, reducedMotion = 'no-preference' } = {}) {
  const ctx = context ?? await browser.newContext({ viewport, reducedMotion, acceptDownloads: true });
  const page = await ctx.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.addInitScript(() => {
    window.__longTasks = [];
    new PerformanceObserver((list) => { for (const e of list.getEntries()) window.__longTasks.push(e.duration); })
      .observe({ type: 'longtask', buffered: true });
  });
  return { page, errors, close: () => (context ? page.close() : ctx.close()) };
}


// The explorer page at `query` (on env from startBrowser), once it offers Play.
export async function openExplorer(env, query, options) {
  const p = await newPage(env.browser, options);
  await p.page.goto(`${env.base}/index.html${query}`);
  await waitForStatus(p.page, /Press Play/, { timeout: 30000 });
  return p;
}

// Waits until the status line of the first view (under `prefix`) matches `pattern`.
// On a timeout the error says what the status line said instead.
export async function waitForStatus(page, pattern, { prefix = '', timeout = 60000 } = {}) {
  const sel = `${prefix} [data-role=status]`.trim();
  try {
    await page.waitForFunction(([s, source]) => {
      const el = document.querySelector(s);
      return el && new RegExp(source).test(el.textContent);
    }, [sel, pattern.source], { timeout });
  } catch (error) {
    const said = await page.$eval(sel, (el) => el.textContent).catch(() => '(no status line)');
    throw new Error(`status never matched ${pattern} in ${timeout} ms; it says: ${said}`, { cause: error });
  }
}

// The scoreboard rows of a view: [{policy, t, ret}].
export function scoreboard(page, prefix = '') {
  return page.$$eval(`${prefix} [data-role=scoreboard] tbody tr`.trim(), (rows) => rows.map((r) => ({
    policy: r.dataset.policy, t: Number(r.children[1].textContent), text: r.querySelector('[data-testid=return]').textContent,
    ret: Number(r.querySelector('[data-testid=return]').textContent), queries: r.children[3].textContent })));
}

export function nativeSteps({ scenario = 'paper-recommendation', task = '1217', policy, seed = 1, steps }) {
  const args = ['run', scenario, '-p', policy, '-s', String(seed), '-n', String(steps), '-f', 'jsonl'];
  if (task) args.push('-t', task);
  const r = spawnSync(cli, args, { encoding: 'utf8' });
  assert.equal(r.status, 0, r.stderr);
  return r.stdout.trim().split('\n').map((line) => JSON.parse(line));
}

// How many of the native episode's steps asked a teacher.
export const nativeQueries = (episode) => nativeSteps(episode).filter((s) => s.action_name.startsWith('ask')).length;

// The native CLI's discounted expected return after `upTo` steps (default:
// all) of an episode of `steps` steps (planners look to the episode's end, so
// a shorter episode is another episode), discounted by the scenario's `discount`.
export function nativeReturnCurve({ discount = 0.99, ...episode }) {
  let g = 1, sum = 0;
  return nativeSteps(episode).map((step) => { g *= discount; sum += g * step.expected_reward; return sum; });
}

// The same at step upTo (default: the last).
export function nativeReturn({ upTo, ...episode }) {
  return nativeReturnCurve(episode)[(upTo ?? episode.steps) - 1];
}

export const shot = (name) => path.join(shots, name);

// Clicks a view's export button of `format` and reads the file it downloads: {name, text}.
export async function readExport(page, format) {
  const [download] = await Promise.all([page.waitForEvent('download'), page.locator(`[data-role=export][data-format=${format}]`).click()]);
  return { name: download.suggestedFilename(), text: fs.readFileSync(await download.path(), 'utf8') };
}
