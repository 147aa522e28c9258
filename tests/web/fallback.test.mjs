// When the explorer cannot run as built: the .wasm blocked (the page shows its
// static fallback with the poster, the widgets a message and a link), the
// widget's script blocked (the element's own content stays), a browser
// without wasm SIMD (feature detection forced off: the module built without
// SIMD plays the same episode as the native CLI), and the poster never
// fetched when the explorer runs.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { startBrowser, newPage, waitForStatus, scoreboard, nativeReturn, readExport, cli, dist, shot } from './support.mjs';

let env;
before(async () => { env = await startBrowser(); });
after(async () => { await env?.close(); });

test('the poster is fetched only for the fallback: a normal load does not download it', async () => {
  const { page, errors, close } = await newPage(env.browser);
  const requests = [];
  page.on('request', (r) => requests.push(new URL(r.url()).pathname));
  await page.goto(`${env.base}/index.html?scenario=fruit&policies=myopic&steps=20`);
  await waitForStatus(page, /Press Play/);
  assert.equal(await page.locator('.hx-fallback').isVisible(), false);
  assert.ok(!requests.includes('/poster.png'), `requests: ${requests.join(' ')}`);
  assert.equal(await page.evaluate(() => window.__hublab.simd), true, 'this Chromium has wasm SIMD: the SIMD module');
  assert.deepEqual(errors, []);
  await close();
});

test('with the .wasm blocked the page shows its static fallback and the widgets say why, with a link', async () => {
  const { page, close } = await newPage(env.browser);
  await page.context().route('**/*.wasm', (route) => route.abort());
  await page.goto(`${env.base}/index.html?scenario=fruit&policies=myopic`);
  await page.waitForFunction(() => !document.querySelector('.hx-fallback').hidden, null, { timeout: 30000 });
  assert.match(await page.locator('#explorer .hx-notice').textContent(), /^The explorer could not start: the WebAssembly module did not load/);
  assert.equal(await page.locator('[data-role=scoreboard]').count(), 0, 'no empty view left on the page');
  await page.waitForFunction(() => document.querySelector('.hx-fallback img')?.naturalWidth > 0);
  await page.screenshot({ path: shot('explorer-wasm-blocked.png') });
  const course = await newPage(env.browser, { context: page.context() });
  await course.page.goto(`${env.base}/examples/course-page.html`);
  const box = course.page.locator('#widget-a .hub-explorer-fallback');
  await box.waitFor({ timeout: 30000 });
  assert.match(await box.textContent(), /could not start: the WebAssembly module did not load/);
  assert.match(await box.locator('a').getAttribute('href'), /index\.html\?scenario=paper-recommendation&task=1217/);
  await course.page.locator('#widget-a').screenshot({ path: shot('widget-wasm-blocked.png') });
  await course.close();
  await close();
});

test("with the widget's script blocked the element keeps its own content: a link to the experiment", async () => {
  const { page, close } = await newPage(env.browser);
  await page.context().route('**/hub-explorer.js', (route) => route.abort());
  await page.goto(`${env.base}/examples/course-page.html`);
  await page.waitForTimeout(500);
  assert.match(await page.locator('#widget-a').textContent(), /Exercise 1: ATS against naive\s+\(an interactive figure: it needs JavaScript and WebAssembly\)/);
  assert.equal(await page.locator('#widget-a a').isVisible(), true);
  await close();
});

test('the fallback module holds no wasm SIMD instruction, the main one does (binaryen wasm-dis)', () => {
  const simd = (file) => {
    const r = spawnSync('wasm-dis', ['--all-features', file], { encoding: 'utf8', maxBuffer: 1 << 30 });
    assert.equal(r.status, 0, r.stderr);
    return (r.stdout.match(/\b(v128|i8x16|i16x8|i32x4|i64x2|f32x4|f64x2)\./g) ?? []).length;
  };
  assert.equal(simd(`${dist}/wasm/nosimd/hublab-core.wasm`), 0);
  assert.ok(simd(`${dist}/wasm/hublab-core.wasm`) > 100, 'the main module is the SIMD build');
});

test('a browser without wasm SIMD gets the module built without it, and the same episode', async () => {
  const { page: probe, close: closeProbe } = await newPage(env.browser);
  // Feature detection forced off: validation fails for every module, as the SIMD probe does in such a browser.
  await probe.addInitScript(() => { WebAssembly.validate = () => false; });
  await probe.goto(`${env.base}/index.html?scenario=fruit&policies=ats-posterior;myopic&seed=4&steps=60`);
  await waitForStatus(probe, /Press Play/, { timeout: 60000 });
  assert.equal(await probe.evaluate(() => window.__hublab.simd), false);
  await probe.locator('[data-role=play]').click();
  await waitForStatus(probe, /^Done/);
  for (const r of await scoreboard(probe)) {
    const native = nativeReturn({ scenario: 'fruit', task: '', policy: r.policy, seed: 4, steps: 60 });
    assert.ok(Math.abs(r.ret - native) < 0.0005 + 1e-9, `${r.policy}: no-SIMD module ${r.ret}, native ${native}`);
  }
  // Trace for trace: the exported rows are the CLI's, every column as printed.
  const rows = (await readExport(probe, 'csv')).text.trimEnd().split('\n').filter((l) => !l.startsWith('#'));
  for (const policy of ['ats-posterior', 'myopic']) {
    const r = spawnSync(cli, ['run', 'fruit', '-p', policy, '-s', '4', '-n', '60', '-f', 'csv'], { encoding: 'utf8' });
    const native = r.stdout.trimEnd().split('\n');
    assert.equal(rows[0], `policy,${native[0]}`);
    assert.deepEqual(rows.filter((l) => l.startsWith(`${policy},`)).map((l) => l.slice(policy.length + 1)), native.slice(1), `${policy}: every row`);
  }
  await closeProbe();
});
