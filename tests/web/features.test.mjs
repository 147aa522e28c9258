// The explorer's tools, each used as a person would: the scenario editor (a
// broken scenario shows its field and keeps the last good state; the form's
// edits run and travel in the URL), the policy options form, exports, the
// N-seed mode against the native CLI, cancel, the guard against replaying a
// configuration that hung, the module's heap over 1,000 resets, and the plot of hidden rationality.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import { startBrowser, newPage, openExplorer as open, waitForStatus, scoreboard, nativeReturn, nativeReturnCurve, nativeQueries, readExport, dist, shot } from './support.mjs';

let env;
before(async () => { env = await startBrowser(); });
after(async () => { await env?.close(); });

const openExplorer = (query, options) => open(env, query, options);

test('a broken scenario shows the field error inline and keeps the last good state', async () => {
  const { page, errors, close } = await openExplorer('?scenario=fruit&policies=myopic&seed=4&steps=30');
  await page.locator('[data-role=play]').click();
  await waitForStatus(page, /^Done/);
  const good = await scoreboard(page);
  await page.locator('[data-part=editor] summary').click();
  await page.waitForFunction(() => document.querySelector('[data-role=json]').value.includes('"teachers"'));
  const broken = JSON.parse(await page.locator('[data-role=json]').inputValue());
  broken.teachers[1].beta = -2;
  await page.locator('[data-role=json]').fill(JSON.stringify(broken, null, 2));
  await page.waitForFunction(() => /teachers\[1\] "expert"\.beta/.test(document.querySelector('[data-role=json-check]').textContent));
  assert.match(await page.locator('[data-role=json-check]').textContent(), /^teachers\[1\] "expert"\.beta: /);
  assert.equal(await page.locator('[data-role=json]').getAttribute('aria-invalid'), 'true');
  await page.locator('[data-role=apply]').click();
  await page.waitForFunction(() => document.querySelector('[data-role=status]').classList.contains('hx-error'));
  assert.match(await page.locator('[data-role=status]').textContent(), /teachers\[1\] "expert"\.beta/);
  assert.deepEqual(await scoreboard(page), good, 'the last good episodes stay on screen');
  await page.locator('[data-role=json]').fill('{"items": ["a", "b"], ');
  await page.waitForFunction(() => /not valid JSON/.test(document.querySelector('[data-role=json-check]').textContent));
  await page.screenshot({ path: shot('explorer-editor-error.png') });
  assert.deepEqual(errors, []);
  await close();
});

test('the scenario form edits a teacher; the edit runs, travels in the URL and reproduces', async () => {
  const { page, errors, close } = await openExplorer('?scenario=fruit&policies=myopic&seed=4&steps=30');
  await page.locator('[data-part=editor] summary').click();
  const beta = page.locator('[data-path="teachers.1.beta"]');
  await beta.waitFor();
  await beta.fill('0.5');
  await beta.dispatchEvent('change');
  await waitForStatus(page, /Press Play/);
  assert.match(page.url(), /scenario-json=/);
  assert.equal(await page.locator('[data-role=scenario]').inputValue(), '(custom)');
  await page.locator('[data-role=play]').click();
  await waitForStatus(page, /^Done/);
  const board = await scoreboard(page);
  // The same scenario edited by hand, run by the native CLI.
  const scenario = JSON.parse(new URL(page.url()).searchParams.get('scenario-json'));
  assert.equal(scenario.teachers[1].beta, 0.5);
  const file = `${env.tmp ?? '/tmp'}/hublab-web-edited-${process.pid}.json`;
  fs.writeFileSync(file, JSON.stringify(scenario));
  const native = nativeReturn({ scenario: file, task: '', policy: 'myopic', seed: 4, steps: 30 });
  fs.rmSync(file);
  assert.ok(Math.abs(board[0].ret - native) < 0.0005 + 1e-9, `edited scenario: page ${board[0].ret}, native ${native}`);
  const again = await openExplorer(new URL(page.url()).search);
  await again.page.locator('[data-role=play]').click();
  await waitForStatus(again.page, /^Done/);
  assert.deepEqual(await scoreboard(again.page), board);
  assert.deepEqual(errors.concat(again.errors), []);
  await again.close();
  await close();
});

test('the options form comes from the schemas and writes the policy specification', async () => {
  const { page, errors, close } = await openExplorer('?scenario=paper-recommendation&task=1217&policies=naive&seed=1&steps=80');
  await page.locator('[data-role=policies] .hx-options summary').click();
  const T = page.locator('[data-role=policies] [data-key=T]');
  assert.equal(await T.inputValue(), '50');
  assert.equal(await T.getAttribute('min'), '0');
  await T.fill('20');
  await T.dispatchEvent('change');
  await page.locator('[data-role=policies] select[data-key=teacher]').selectOption('3');
  await waitForStatus(page, /Press Play/);
  await page.waitForFunction(() => /policies=naive%3AT%3D20%2Cteacher%3D3/.test(location.search));
  await page.locator('[data-role=play]').click();
  await waitForStatus(page, /^Done/);
  const board = await scoreboard(page);
  assert.equal(board[0].policy, 'naive:T=20,teacher=3');
  const native = nativeReturn({ policy: 'naive:T=20,teacher=3', steps: 80 });
  assert.equal(board[0].queries, String(nativeQueries({ policy: 'naive:T=20,teacher=3', steps: 80 })));
  assert.ok(Math.abs(board[0].ret - native) < 0.0005 + 1e-9, `page ${board[0].ret}, native ${native}`);
  // Typing a value and pressing Play at once: the field's change (on losing focus) reopens the
  // episodes, and Play runs the new configuration once they are open, not the old one.
  await T.fill('30');
  await page.locator('[data-role=play]').click();
  await waitForStatus(page, /^Done/);
  const edited = await scoreboard(page);
  assert.equal(edited[0].policy, 'naive:T=30,teacher=3');
  assert.equal(edited[0].queries, String(nativeQueries({ policy: 'naive:T=30,teacher=3', steps: 80 })));
  assert.deepEqual(errors, []);
  await close();
});

test('exports carry the version, the seed and the configuration, and the rows of every policy', async () => {
  const { page, errors, close } = await openExplorer('?scenario=fruit&policies=myopic;random&seed=9&steps=25');
  await page.locator('[data-role=play]').click();
  await waitForStatus(page, /^Done/);
  const version = await page.evaluate(() => window.__hublab.version);
  const read = (format) => readExport(page, format);
  const csv = await read('csv');
  assert.match(csv.name, /^hublab-fruit-taskfigure-1-seed9-t25\.csv$/);
  const lines = csv.text.trimEnd().split('\n');
  assert.equal(lines[0], `# hublab ${version}`);
  assert.equal(lines[1], '# seed 9');
  const config = JSON.parse(lines[2].slice('# config '.length));
  assert.deepEqual([config.scenario, config.seed, config.steps, config.policies], ['fruit', 9, 25, ['myopic', 'random']]);
  assert.match(lines[4], /^policy,t,/);
  const rows = lines.slice(5);
  assert.equal(rows.length, 3 * 25, 'myopic, random and the oracle, 25 steps each');
  assert.deepEqual([...new Set(rows.map((r) => r.split(',')[0]))], ['myopic', 'random', 'oracle']);
  const jsonl = (await read('jsonl')).text.trimEnd().split('\n').map((l) => JSON.parse(l));
  assert.equal(jsonl[0].hublab_version, version);
  assert.equal(jsonl.length, 1 + 75);
  assert.equal(jsonl[1].policy, 'myopic');
  const records = JSON.parse((await read('json')).text);
  assert.equal(records.episodes.length, 3);
  assert.equal(records.seed, 9);
  assert.deepEqual(errors, []);
  await close();
});

test('N-seed mode: the mean and 95% band over seeds match the native CLI', async () => {
  const { page, errors, close } = await openExplorer('?scenario=fruit&policies=myopic&seed=20&steps=40&mode=seeds&seeds=6');
  assert.equal(await page.locator('[data-plot=seeds]').isVisible(), true);
  await page.locator('[data-role=play]').click();
  await waitForStatus(page, /^Done: 6 seeds/);
  const curves = [20, 21, 22, 23, 24, 25].map((seed) => nativeReturnCurve({ scenario: 'fruit', task: '', policy: 'myopic', seed, steps: 40 }));
  const returns = curves.map((c) => c.at(-1));
  const mean = returns.reduce((a, b) => a + b) / 6;
  const sd = Math.sqrt(returns.reduce((a, r) => a + (r - mean) ** 2, 0) / 5);
  const half = 2.5705818356363155 * sd / Math.sqrt(6);   // t_{0.975, 5}, exact (mpmath)
  const [m, h] = (await scoreboard(page))[0].text.split(' +- ').map(Number);
  assert.ok(Math.abs(m - mean) < 0.0005 + 1e-9, `mean: page ${m}, native ${mean}`);
  assert.ok(Math.abs(h - half) < 0.0005 + 1e-9, `95% half-width: page ${h}, native ${half}`);
  assert.match(await page.locator('[data-plot=seeds] [data-role=summary]').textContent(), /over 6 seeds/);
  await page.screenshot({ path: shot('explorer-seeds.png'), fullPage: true });
  // The export: every seed's row, step by step, equals the CLI's run of that seed; the band is the exact one.
  const read = (format) => readExport(page, format);
  const csv = await read('csv');
  assert.match(csv.name, /^hublab-fruit-taskfigure-1-seeds20-25-t40\.csv$/);
  const lines = csv.text.trimEnd().split('\n');
  assert.equal(lines[2], '# seeds run 20 21 22 23 24 25');
  const config = JSON.parse(lines[3].slice('# config '.length));
  assert.deepEqual([config.mode, config.seeds, config.seed, config.steps], ['seeds', 6, 20, 40]);
  assert.equal(lines[5], 'policy,t,mean,lo95,hi95,seed_20,seed_21,seed_22,seed_23,seed_24,seed_25');
  const rows = lines.slice(6).map((l) => l.split(','));
  assert.equal(rows.length, 2 * 40, 'myopic and the oracle, 40 steps each');
  for (const r of rows.filter((row) => row[0] === 'myopic')) {
    const t = Number(r[1]);
    const values = r.slice(5).map(Number);
    values.forEach((v, k) => assert.ok(Math.abs(v - curves[k][t - 1]) < 1e-9, `seed ${20 + k} t ${t}: page ${v}, native ${curves[k][t - 1]}`));
    const m = values.reduce((a, b) => a + b) / 6;
    const s = Math.sqrt(values.reduce((a, v) => a + (v - m) ** 2, 0) / 5);
    assert.ok(Math.abs(Number(r[2]) - m) < 1e-9 && Math.abs(Number(r[4]) - (m + 2.5705818356363155 * s / Math.sqrt(6))) < 1e-9, `band at t ${t}`);
  }
  const jsonl = (await read('jsonl')).text.trimEnd().split('\n').map((l) => JSON.parse(l));
  assert.deepEqual(jsonl[0].seeds_run, [20, 21, 22, 23, 24, 25]);
  assert.equal(jsonl.length, 1 + 80);
  assert.equal(jsonl[40].seed_25, Number(rows[39][10]));
  const records = JSON.parse((await read('json')).text);
  assert.equal(records.policies[0].runs.length, 6);
  assert.equal(records.policies[0].runs[5].discounted_return.length, 40);
  assert.equal(records.config.seeds, 6);
  assert.deepEqual(errors, []);
  await close();
});

test('Cancel stops a long computation at once and the view works again', async () => {
  const { page, errors, close } = await openExplorer('?scenario=paper-recommendation&task=1217&policies=ats:queries=20000&seed=1&steps=2000');
  await page.locator('[data-role=play]').click();
  await page.waitForTimeout(500);
  await page.locator('[data-role=cancel]').click();
  await page.waitForFunction(() => /^Cancelled/.test(document.querySelector('[data-role=notice]').textContent), null, { timeout: 10000 });
  await waitForStatus(page, /Press Play/, { timeout: 10000 });
  await page.locator('[data-role=step]').click();
  await page.waitForFunction(() => document.querySelector('[data-role=scoreboard] tbody tr td').textContent === '1');
  assert.deepEqual(errors, []);
  await close();
});

test('a configuration that hung is not replayed on reload', async () => {
  const query = '?scenario=fruit&policies=myopic&seed=3&steps=50';
  const { page, errors, close } = await openExplorer(query);
  const key = await page.evaluate(() => `hublab-busy:${location.search.slice(1)}`);
  await page.evaluate((k) => localStorage.setItem(k, 'open'), key);   // as if the page had died while opening
  await page.reload();
  await waitForStatus(page, /^Not opened/);
  assert.equal(await page.locator('[data-role=scoreboard] tbody tr').count(), 0);
  await page.locator('[data-role=notice] button').click();
  await waitForStatus(page, /Press Play/);
  assert.equal(await page.evaluate((k) => localStorage.getItem(k), key), null);
  assert.deepEqual(errors, []);
  await close();
});

test("the module's heap stays flat over 1,000 resets", async () => {
  const { page, errors, close } = await openExplorer('?scenario=paper-recommendation&task=1217&policies=ats-posterior;naive;myopic&seed=1&steps=300');
  const heapAfter = (n) => page.evaluate(async (count) => {
    const view = window.__hublab;
    for (let i = 0; i < count; i++) {
      const opened = new Promise((resolve) => view.root.addEventListener('hub-opened', resolve, { once: true }));
      view.restart();
      await opened;
    }
    return view.heapBytes();
  }, n);
  const warm = await heapAfter(50);
  const later = await heapAfter(1000);
  // Anything kept per reset would add at least 1,000 x 8 bytes; allocator bookkeeping may move a few hundred.
  assert.ok(later - warm < 1000, `heap after 50 resets ${warm} B, after 1,050 ${later} B`);
  assert.deepEqual(errors, []);
  await close();
});

test('Copy embed code pins the versioned folder, with a title and a fallback link, and the pinned copy runs', async () => {
  const { page, errors, close } = await openExplorer('?scenario=fruit&policies=myopic&seed=3&steps=50&hide=log');
  await page.locator('[data-role=copy-embed]').click();
  const code = await page.locator('[data-role=embed-code]').inputValue();
  const version = await page.evaluate(() => window.__hublab.version);
  const base = `http://127\\.0\\.0\\.1:\\d+/v${version.replace(/\./g, '\\.')}/`;
  assert.match(code, new RegExp(`<script type="module" src="${base}hub-explorer\\.js"></script>`));
  assert.match(code, new RegExp(`<hub-explorer scenario="fruit" policies="myopic" seed="3" steps="50" hide="log" version="${version}" label="hublab explorer: myopic on fruit"><a href="${base}index\\.html\\?[^"]+">hublab explorer: myopic on fruit</a> \\(an interactive figure: it needs JavaScript and WebAssembly\\)</hub-explorer>`));
  assert.match(code, new RegExp(`<iframe src="${base}embed\\.html\\?scenario=fruit&amp;policies=myopic&amp;seed=3&amp;steps=50&amp;hide=log" title="hublab explorer: myopic on fruit"`));
  // The snippet, pasted into a page, runs from the versioned folder.
  const iframe = code.match(/<iframe src="([^"]+)"/)[1].replace(/&amp;/g, '&');
  const pinned = await newPage(env.browser);
  await pinned.page.goto(iframe);
  await waitForStatus(pinned.page, /Press Play/);
  assert.equal(await pinned.page.evaluate(() => window.__hublab.version), version);
  await pinned.close();
  assert.deepEqual(errors, []);
  await close();
});

test('a scenario by URL (scenario-url) runs, and Random world picks a state of its grid', async () => {
  fs.copyFileSync(new URL('../wasm/fixtures/clinic.json', import.meta.url), `${dist}/test-clinic.json`);
  try {
    const { page, errors, close } = await openExplorer('?scenario-url=test-clinic.json&policies=myopic&seed=2&steps=30');
    assert.match(await page.locator('[data-role=scenario]').inputValue(), /\(custom\)/);
    await page.locator('[data-role=play]').click();
    await waitForStatus(page, /^Done/);
    const native = nativeReturn({ scenario: `${dist}/test-clinic.json`, task: '', policy: 'myopic', seed: 2, steps: 30, discount: 0.97 });
    const board = await scoreboard(page);
    assert.ok(Math.abs(board[0].ret - native) < 0.0005 + 1e-9, `page ${board[0].ret}, native ${native}`);
    await page.locator('[data-role=random-world]').click();
    await page.waitForFunction(() => /[?&]task=\d+/.test(location.search));
    await waitForStatus(page, /Press Play/);
    assert.match(await page.locator('[data-role=task] option:checked').textContent(), /^state \d+$/);
    assert.deepEqual(errors, []);
    await close();
  } finally {
    fs.rmSync(`${dist}/test-clinic.json`);
  }
});

test('without JavaScript the page shows its poster and a table of results', async () => {
  const context = await env.browser.newContext({ javaScriptEnabled: false });
  const page = await context.newPage();
  await page.goto(`${env.base}/index.html`);
  assert.equal(await page.locator('[data-testid=fallback]').isVisible(), true);
  assert.ok(await page.locator('[data-testid=fallback] tbody tr').count() >= 5);
  await page.locator('[data-testid=fallback] img').scrollIntoViewIfNeeded();
  await page.waitForFunction(() => document.querySelector('[data-testid=fallback] img').naturalWidth > 0);
  await context.close();
});

test('with teachers of hidden rationality, a plot follows each one\'s posterior probability of its true beta', async () => {
  const fixture = fs.readFileSync(new URL('../wasm/fixtures/clinic-hidden-betas.json', import.meta.url), 'utf8');
  const query = `?scenario-json=${encodeURIComponent(JSON.stringify(JSON.parse(fixture)))}&policies=random&seed=3&steps=40`;
  const { page, errors, close } = await openExplorer(query);
  const figure = page.locator('[data-plot=rationality]');
  await figure.waitFor({ state: 'visible' });
  // One line per hidden teacher (the antigen test's beta is known), named with its true beta.
  const caption = await figure.locator('[data-role=caption]').textContent();
  assert.match(caption, /survey, true β 0\.3 among 0\.3, 2, 8; pcr, true β 8 among 0\.3, 2, 8/);
  assert.doesNotMatch(caption, /antigen/);
  await page.locator('[data-role=play]').click();
  await waitForStatus(page, /^Done/);
  const summary = () => figure.locator('[data-role=summary]').textContent();
  const values = (text) => Object.fromEntries([...text.matchAll(/(survey|pcr) ([0-9]+(?:\.[0-9]+)?)/g)].map((m) => [m[1], Number(m[2])]));
  const last = values(await summary());
  assert.deepEqual(Object.keys(last).sort(), ['pcr', 'survey']);
  for (const p of Object.values(last)) assert.ok(p >= 0 && p <= 1, `a probability: ${p}`);
  await page.screenshot({ path: shot('explorer-hidden-betas.png'), fullPage: true });
  // The prior, at t = 0: 1/3 for the survey (uniform over three), 2/4 for the PCR test (weights 1 : 1 : 2).
  const scrub = page.locator('[data-role=scrub]');
  await scrub.evaluate((el) => { el.value = '0'; el.dispatchEvent(new Event('input', { bubbles: true })); });
  await page.waitForFunction(() => document.querySelector('[data-plot=rationality] [data-role=summary]').textContent.startsWith('At t = 0,'));
  assert.deepEqual(values(await summary()), { survey: 0.333, pcr: 0.5 });
  // The teachers panel says the same at the step shown, and says "known" for the beta the agent is told.
  const panel = async () => page.$$eval('[data-role=teachers] tbody tr', (rows) => rows.map((r) => ({ teacher: r.dataset.teacher,
    truth: r.querySelector('[data-testid=true-beta]').textContent, mean: r.querySelector('[data-testid=beta-mean]').textContent })));
  assert.deepEqual(await panel(), [{ teacher: 'survey', truth: '0.333', mean: '3.433' }, { teacher: 'antigen', truth: 'known', mean: 'known' },
    { teacher: 'pcr', truth: '0.500', mean: '4.575' }], 'the prior: means (0.3 + 2 + 8) / 3 and (0.3 + 2 + 2 * 8) / 4');
  await page.locator('[data-role=live]').click();
  await page.waitForFunction(() => document.querySelector('[data-role=scrub-value]').textContent === 'live');
  const now = Object.fromEntries((await panel()).map((r) => [r.teacher, r.truth]));
  assert.deepEqual({ survey: Number(now.survey), pcr: Number(now.pcr) }, last, 'the panel and the plot agree at the last step');
  assert.ok(last.survey !== 0.333 || last.pcr !== 0.5, 'forty random steps, half of them queries, move the posteriors');
  // At phone width the figure fits the screen.
  const phone = await openExplorer(query, { viewport: { width: 390, height: 844 } });
  const small = phone.page.locator('[data-plot=rationality]');
  await small.waitFor({ state: 'visible' });
  await phone.page.locator('[data-role=play]').click();
  await waitForStatus(phone.page, /^Done/);
  const box = await small.boundingBox();
  assert.ok(box.x >= 0 && box.x + box.width <= 390, `the figure fits 390 px: ${JSON.stringify(box)}`);
  await small.screenshot({ path: shot('explorer-hidden-betas-phone.png') });
  // A scenario whose betas are all known has no such plot.
  const known = await openExplorer('?scenario=fruit&policies=random&seed=3&steps=10');
  await waitForStatus(known.page, /Press Play/);
  assert.equal(await known.page.locator('[data-plot=rationality]').isHidden(), true);
  assert.deepEqual(errors.concat(known.errors, phone.errors), []);
  await known.close();
  await phone.close();
  await close();
});

test('the scenario form relates hidden betas: with no two teachers alike the prior the panel shows is the restricted one', async () => {
  const fixture = fs.readFileSync(new URL('../wasm/fixtures/clinic-hidden-betas.json', import.meta.url), 'utf8');
  const { page, errors, close } = await openExplorer(`?scenario-json=${encodeURIComponent(fixture)}&policies=random&seed=3&steps=10`);
  await page.locator('[data-part=editor] summary').click();
  const rule = page.locator('[data-path="prior.betas"]');
  await rule.waitFor();
  assert.equal(await rule.inputValue(), 'independent');
  await rule.selectOption('distinct');
  await waitForStatus(page, /Press Play/);
  assert.equal(JSON.parse(new URL(page.url()).searchParams.get('scenario-json')).prior.betas, 'distinct');
  // The antigen test's known 2 rules out 2 for both; survey and PCR differ: (0.3, 8) weight 2 (PCR's prior 1 : 1 : 2), (8, 0.3) weight 1.
  const panel = async () => page.$$eval('[data-role=teachers] tbody tr', (rows) => rows.map((r) => [r.dataset.teacher,
    r.querySelector('[data-testid=true-beta]').textContent, r.querySelector('[data-testid=beta-mean]').textContent]));
  await page.waitForFunction(() => document.querySelector('[data-role=teachers] tbody tr [data-testid=true-beta]')?.textContent === '0.667');
  assert.deepEqual(await panel(), [['survey', '0.667', '2.867'], ['antigen', 'known', 'known'], ['pcr', '0.667', '5.433']],
    'survey: 2/3 at 0.3, mean (2 * 0.3 + 8) / 3; PCR: 2/3 at 8, mean (2 * 8 + 0.3) / 3');
  await page.locator('[data-part=editor]').screenshot({ path: shot('editor-distinct-betas.png') });
  assert.deepEqual(errors, []);
  await close();
});

test('the scenario form lets the agent choose its questions; the log shows the pair asked and the run matches the CLI', async () => {
  const { page, errors, close } = await openExplorer('?scenario=fruit&policies=myopic&seed=4&steps=40');
  await page.locator('[data-part=editor] summary').click();
  const choice = page.locator('[data-path="query_choice"]');
  await choice.waitFor();
  assert.equal(await choice.inputValue(), 'profile');
  await choice.selectOption('agent');
  await waitForStatus(page, /Press Play/);
  const scenario = JSON.parse(new URL(page.url()).searchParams.get('scenario-json'));
  assert.equal(scenario.query_choice, 'agent');
  await page.locator('[data-role=play]').click();
  await waitForStatus(page, /^Done/);
  const asked = await page.$$eval('[data-role=log] li', (items) => items.map((li) => li.textContent).filter((t) => t.startsWith('ask')));
  assert.ok(asked.length > 0, 'myopic asks on fruit');
  for (const line of asked) assert.match(line, /^ask (noisy|expert): (apple > banana|banana > apple)$/);
  const board = await scoreboard(page);
  const file = `${env.tmp ?? '/tmp'}/hublab-web-chosen-${process.pid}.json`;
  fs.writeFileSync(file, JSON.stringify(scenario));
  const native = nativeReturn({ scenario: file, task: '', policy: 'myopic', seed: 4, steps: 40 });
  fs.rmSync(file);
  assert.ok(Math.abs(board[0].ret - native) < 0.0005 + 1e-9, `chosen questions: page ${board[0].ret}, native ${native}`);
  assert.deepEqual(errors, []);
  await close();
});
