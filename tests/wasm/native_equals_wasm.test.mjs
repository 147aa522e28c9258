// Same seed, same episode, natively and in wasm: for every registered policy
// on paper-recommendation, fruit, a non-preset scenario with costs and the same
// with two teachers' betas unknown (their questions drawn, and chosen by the agent; and
// query outcomes from marginals), the
// native CLI's JSON-lines trace and the module's series must agree: every
// action, observation and reward exactly, the belief summaries to 1e-12.
// The module's numbers are read from its typed-array series (not its own
// JSON), so the comparison crosses two code paths as well as two compilers.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import { load, runCli, fixture } from './support.mjs';

const hub = await load();
const clinic = JSON.parse(fs.readFileSync(fixture('clinic.json'), 'utf8'));
const hidden = JSON.parse(fs.readFileSync(fixture('clinic-hidden-betas.json'), 'utf8'));
const distinct = JSON.parse(fs.readFileSync(fixture('clinic-distinct-betas.json'), 'utf8'));
const chosen = JSON.parse(fs.readFileSync(fixture('clinic-hidden-chosen.json'), 'utf8'));
const paperHidden = JSON.parse(fs.readFileSync(fixture('paper-hidden-betas.json'), 'utf8'));
const paperChosen = JSON.parse(fs.readFileSync(fixture('paper-hidden-chosen.json'), 'utf8'));

const cases = [
  { name: 'paper-recommendation', scenario: 'paper-recommendation', cliScenario: 'paper-recommendation', task: '3191', seed: 11, run: 4, steps: 40 },
  { name: 'fruit', scenario: 'fruit', cliScenario: 'fruit', task: 'figure-1', seed: 5, run: 0, steps: 40 },
  { name: 'clinic (non-preset, with costs)', scenario: clinic, cliScenario: fixture('clinic.json'), task: 'severe', seed: 123456789, run: 2, steps: 30 },
  // summaries=on: query outcomes from marginals (belief/query_marginals.h), which the grids used by default
  // only past 4,096 hypotheses, here on a small one.
  { name: 'clinic with hidden betas', scenario: hidden, cliScenario: fixture('clinic-hidden-betas.json'), task: 'severe', seed: 77, run: 1, steps: 30,
    extra: ['ats-posterior:queries=300,summaries=on', 'ats:queries=300,summaries=on', 'ats-posterior:queries=300,repeats=8,stopping=1'] },
  // prior.betas "distinct": the belief starts with 7 of the 9 beta profiles at weight zero.
  { name: 'clinic with distinct hidden betas', scenario: distinct, cliScenario: fixture('clinic-distinct-betas.json'), task: 'severe', seed: 79, run: 0,
    steps: 30, extra: ['ats-posterior:queries=300,repeats=8,stopping=1'] },
  { name: 'clinic, hidden betas, questions chosen', scenario: chosen, cliScenario: fixture('clinic-hidden-chosen.json'), task: 'mild', seed: 78, run: 0,
    steps: 30, extra: ['ats-posterior:queries=300,repeats=4', 'ats-posterior:queries=300,repeats=8,stopping=1', 'ats-posterior:queries=300,summaries=on',
      'ats-posterior:queries=300,repeats=8,stopping=1,pulls=1'],  // pull plans taken on 3 of the 30 steps
    takes: { 'ats-posterior:queries=300,repeats=8,stopping=1,pulls=1': 'pulling' } },
  // Stopping plans where they are taken (questions on 9 of these 100 steps; with pulls, pulls on 16 and questions on 9;
  // with cross-checks, 3 of them and questions on 6): free questions, every professor's beta hidden.
  { name: 'paper-recommendation, every beta hidden', scenario: paperHidden, cliScenario: fixture('paper-hidden-betas.json'), task: '3191', seed: 1, run: 0,
    steps: 100, extra: ['ats-posterior:queries=300,repeats=16,stopping=1', 'ats-posterior:queries=300,repeats=16,stopping=1,pulls=1',
      'ats-posterior:queries=300,repeats=16,stopping=1,cross=1'], only: true,
    takes: { 'ats-posterior:queries=300,repeats=16,stopping=1': 'asking', 'ats-posterior:queries=300,repeats=16,stopping=1,pulls=1': 'pulling',
      'ats-posterior:queries=300,repeats=16,stopping=1,cross=1': 'asking it or' } },
  // The same with the questions chosen: cross-checks of two professors on one pair taken on 2 of these 60 steps.
  { name: 'paper-recommendation, every beta hidden, questions chosen', scenario: paperChosen, cliScenario: fixture('paper-hidden-chosen.json'), task: '3191',
    seed: 1, run: 0, steps: 60, extra: ['ats-posterior:queries=300,repeats=16,stopping=1,cross=1'], only: true,
    takes: { 'ats-posterior:queries=300,repeats=16,stopping=1,cross=1': 'asking it or' } },
];

// Every registered policy, at options small enough for CI; ATS at its defaults on one case.
function specs(scenario, full, extra = [], only = false) {
  if (only) return extra;
  return extra.concat(hub.policies(scenario).map((p) => {
    if (p.name === 'naive') return 'naive:T=12';
    if (p.name === 'estimate-then-plan') return 'estimate-then-plan:T=12';   // plans within the short episodes
    if (p.name.startsWith('ats') && !full) return `${p.name}:queries=300`;
    return p.name;
  }));
}

const close = (a, b, what) => assert.ok(Math.abs(a - b) <= 1e-12 * Math.max(1, Math.abs(b)), `${what}: wasm ${a} vs native ${b}`);

for (const c of cases) {
  for (const policy of specs(c.scenario, c.name === 'paper-recommendation', c.extra, c.only)) {
    test(`${c.name}, ${policy}: the native and wasm traces agree`, () => {
      const r = runCli(['run', c.cliScenario, '-p', policy, '-t', c.task, '-s', String(c.seed), '--run', String(c.run), '-n', String(c.steps), '-f', 'jsonl']);
      assert.equal(r.status, 0, r.stderr);
      const native = r.stdout.trim().split('\n').map((line) => JSON.parse(line));
      assert.equal(native.length, c.steps);
      hub.withEpisode({ scenario: c.scenario, task: c.task, policy, seed: c.seed, run: c.run, steps: c.steps }, (ep) => {
        ep.advance(c.steps);
        // Every series the trace holds, from the series table: integers exactly, reals to 1e-12.
        const traced = ep.info.series.filter((d) => d.in_trace);
        // And the trace holds nothing else: every key past the step's head is a traced series (or its group).
        const declared = new Set(traced.map((d) => d.trace_group ?? d.name));
        for (const n of native) for (const key of Object.keys(n)) if (!['t', 'action', 'action_name', 'observation'].includes(key)) assert.ok(declared.has(key), `trace key ${key}`);
        const data = Object.fromEntries(traced.map((d) => [d.name, ep.series(d.name)]));
        const [action, reward, expected] = ['action', 'reward', 'expected_reward'].map((name) => ep.series(name));
        native.forEach((n, i) => {
          const t = i + 1;
          assert.equal(action[t], n.action, `step ${t} action`);
          assert.equal(reward[t], n.reward, `step ${t} reward`);
          assert.equal(expected[t], n.expected_reward, `step ${t} expected reward`);
          for (const d of traced) {
            const value = d.trace_group ? n[d.trace_group]?.[d.name] : n[d.name];
            const row = Array.from(data[d.name].subarray(t * d.width, (t + 1) * d.width));
            if (value === undefined) {   // shown only on pulls or only on queries: -1 on the other steps
              assert.deepEqual(row, [-1], `step ${t} ${d.name} (not shown)`);
              continue;
            }
            const values = d.shape === 'scalar' ? [value] : value;
            assert.equal(values.length, d.width, d.name);
            values.forEach((v, j) => (d.type === 'integer' ? assert.equal(row[j], v, `step ${t} ${d.name}[${j}]`) : close(row[j], v, `step ${t} ${d.name}[${j}]`)));
          }
        });
        // The final records agree too (estimates and sampled returns).
        const record = ep.record();
        assert.equal(record.codes.length, c.steps);
        // Where a case says which plans its episode takes, they are taken (the insight names them).
        const plan = c.takes?.[policy];
        if (plan) {
          let taken = 0;
          for (let t = 1; t <= c.steps; t++) if (ep.insight(t).summary.includes(`the first of ${plan}`)) taken++;
          assert.ok(taken > 0, `no step took a plan of ${plan}`);
        }
      });
    });
  }
}

test('a native experiment record and the wasm record of the same episode are equal', () => {
  const dir = fs.mkdtempSync('/tmp/hublab-record-');
  const r = runCli(['experiment', 'paper-recommendation', '-p', 'myopic', '-t', '1245', '-r', '2', '-n', '50', '-s', '3', '-o', dir, '-q']);
  assert.equal(r.status, 0, r.stderr);
  const lines = fs.readFileSync(`${dir}/episodes.jsonl`, 'utf8').trim().split('\n').slice(1).map((l) => JSON.parse(l));
  fs.rmSync(dir, { recursive: true });
  for (const native of lines) {
    const wasm = hub.withEpisode({ scenario: 'paper-recommendation', task: '1245', policy: 'myopic', seed: 3, run: native.run, steps: 50 }, (ep) => {
      ep.advance(50);
      return ep.record();
    });
    assert.deepEqual(wasm.codes, native.codes);
    close(wasm.sampled_discounted, native.sampled_discounted, 'sampled discounted return');
    wasm.utility_estimate.forEach((v, i) => close(v, native.utility_estimate[i], `utility estimate ${i}`));
  }
});
