#!/usr/bin/env node
// The explorer's measured goals (docs/PERFORMANCE.md), in Debian's Chromium through
// playwright-core: first paint, time until Play is offered, and a 1000-step
// ats-posterior episode (with the oracle) from Play to Done, three page loads.
// Needs web/dist (scripts/build-web.sh). Run: node scripts/bench-web.mjs
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const { chromium } = await import(pathToFileURL(path.join(root, 'web/node_modules/playwright-core/index.mjs')).href);
const dist = path.join(root, 'web/dist');
const T = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.css': 'text/css', '.wasm': 'application/wasm' };
const server = http.createServer((req, res) => { const f = path.join(dist, new URL(req.url, 'http://x').pathname); if (!fs.existsSync(f)) { res.writeHead(404); res.end(); return; } res.writeHead(200, { 'content-type': T[path.extname(f)] }); fs.createReadStream(f).pipe(res); });
await new Promise((r) => server.listen(0, '127.0.0.1', r));
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'] });
for (let i = 0; i < 3; i++) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  await page.goto(`http://127.0.0.1:${server.address().port}/index.html?scenario=paper-recommendation&task=1217&policy=ats-posterior&seed=1&steps=1000`);
  await page.waitForFunction(() => document.getElementById('status').textContent.includes('Press Play'));
  const paint = await page.evaluate(() => performance.getEntriesByType('paint').map((p) => [p.name, Math.round(p.startTime)]));
  const ready = await page.evaluate(() => Math.round(performance.now()));
  const t0 = Date.now();
  await page.getByTestId('play').click();
  await page.waitForFunction(() => document.getElementById('status').textContent.startsWith('Done'), null, { timeout: 60000 });
  console.log(`run ${i + 1}: 1000 steps in ${((Date.now() - t0) / 1000).toFixed(2)} s; paints ${JSON.stringify(paint)}; ready to play at ${ready} ms`);
  await page.close();
}
await browser.close(); server.close();
