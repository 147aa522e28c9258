// axe-core (npm, web/node_modules) on every page a person opens: the explorer
// (after a run, with the editor and a policy's options open, at desktop and
// phone widths), the course page with its widgets and iframe, and an
// experiment's report.html. Zero violations of any rule axe checks by default
// (WCAG 2.x A and AA, and best practices).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { spawnSync } from 'node:child_process';
import { pathToFileURL } from 'node:url';
import { startBrowser, newPage, openExplorer, waitForStatus, root, cli } from './support.mjs';

const AXE = path.join(root, 'web/node_modules/axe-core/axe.min.js');
let env, out;
before(async () => {
  env = await startBrowser();
  out = fs.mkdtempSync(path.join(os.tmpdir(), 'hublab-axe-'));
  const r = spawnSync(cli, ['experiment', 'fruit', '-p', 'myopic', 'random', '-r', '2', '-n', '40', '-o', out, '-q'], { encoding: 'utf8' });
  assert.equal(r.status, 0, r.stderr);
});
after(async () => { await env?.close(); fs.rmSync(out, { recursive: true, force: true }); });

// axe's violations on the page (and its frames, which axe enters itself), as readable lines.
async function violations(page) {
  for (const frame of page.frames()) await frame.addScriptTag({ path: AXE });
  const result = await page.evaluate(() => window.axe.run(document, { resultTypes: ['violations'] }));
  return result.violations.flatMap((v) => v.nodes.map((n) => `${v.id} (${v.impact}): ${n.target.join(' ')}: ${n.failureSummary.replace(/\s+/g, ' ')}`));
}

for (const viewport of [{ width: 1280, height: 800 }, { width: 390, height: 844 }]) {
  test(`the explorer at ${viewport.width} px: no axe violations`, async () => {
    const { page, errors, close } = await openExplorer(env, '?scenario=fruit&policies=ats-posterior;naive:T=20&steps=60&seed=2', { viewport });
    await page.locator('[data-role=play]').click();
    await waitForStatus(page, /^Done/);
    await page.locator('[data-part=editor] summary').click();
    await page.locator('.hx-options summary').first().click();
    await page.locator('[data-role=scrub]').fill('20');
    assert.deepEqual(await violations(page), []);
    assert.deepEqual(errors, []);
    await close();
  });
}

test('the course page with its widgets and iframe: no axe violations', async () => {
  const { page, errors, close } = await newPage(env.browser);
  await page.goto(`${env.base}/examples/course-page.html`);
  await waitForStatus(page, /Press Play/, { prefix: '#widget-a' });
  await page.locator('#widget-b').scrollIntoViewIfNeeded();
  await waitForStatus(page, /Press Play/, { prefix: '#widget-b' });
  await page.locator('#frame').scrollIntoViewIfNeeded();
  await page.waitForFunction(() => /Press Play/.test(document.getElementById('frame').contentDocument?.querySelector('[data-role=status]')?.textContent ?? ''));
  assert.deepEqual(await violations(page), []);
  assert.deepEqual(errors, []);
  await close();
});

test("an experiment's report.html: no axe violations", async () => {
  const { page, errors, close } = await newPage(env.browser);
  await page.goto(pathToFileURL(path.join(out, 'report.html')).href);
  await page.waitForFunction(() => /policies\./.test(document.getElementById('report-status').textContent));
  assert.deepEqual(await violations(page), []);
  assert.deepEqual(errors, []);
  await close();
});
