// The WebAssembly module through its JS wrapper: what it offers, bad input
// from JS (an Error with the CLI's message, never a number, an abort or a
// hang), and memory that stays flat.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import { load, wrapper, runCli, fixture } from './support.mjs';

const hub = await load();
const { HublabError } = await wrapper();

test('presets, policies with option schemas, suites and series names come out as plain JS values', () => {
  const presets = hub.presets().map((p) => p.name);
  assert.deepEqual(presets, ['fruit', 'paper-recommendation', 'covid-vaccine']);
  const paper = hub.presetScenario('paper-recommendation');
  assert.equal(paper.items.length, 3);
  assert.equal(paper.tasks.length, 20);
  const policies = hub.policies('paper-recommendation');
  // The module's catalog is the native one: every registered policy with its options, every suite and series.
  const native = JSON.parse(runCli(['list', '--json']).stdout);
  assert.deepEqual(hub.policies('fruit'), native.policies);
  assert.deepEqual(hub.suites('fruit'), native.suites);
  assert.deepEqual(hub.seriesInfo(), native.series);
  assert.deepEqual(hub.presets(), native.presets);
  assert.deepEqual(policies.map((p) => p.name), native.policies.map((p) => p.name));
  const naive = policies.find((p) => p.name === 'naive');
  assert.deepEqual(naive.options[0], { key: 'T', type: 'int', default: '50', min: 0, max: 100000000, help: 'exploration steps' });
  assert.deepEqual(naive.options.find((o) => o.key === 'teacher').choices, ['Professor 1', 'Professor 2', 'Professor 3']);
  assert.equal(policies.find((p) => p.name === 'oracle').reads_truth, true);
  // The schema is computed for the scenario given, as an object too.
  const clinic = JSON.parse(fs.readFileSync(fixture('clinic.json'), 'utf8'));
  assert.deepEqual(hub.policies(clinic).find((p) => p.name === 'naive').options[1].choices, ['survey', 'antigen', 'pcr']);
  assert.equal(hub.suites('paper-recommendation')[0].policies.length, 11);  // ats as the paper's text and as its code ran (issue 21)
  assert.ok(hub.seriesNames().includes('arm_best_probability'));
});

test('an episode steps n at a time and reads back typed arrays of one row per time', () => {
  hub.withEpisode({ scenario: 'paper-recommendation', task: '1217', policy: 'ats-posterior', seed: 3, steps: 25 }, (ep) => {
    assert.equal(ep.t, 0);
    assert.equal(ep.advance(10), 10);
    assert.equal(ep.advance(100), 15);
    assert.equal(ep.done, true);
    assert.equal(ep.steps, 25);
    const actions = ep.series('action');
    assert.ok(actions instanceof Int32Array);
    assert.equal(actions.length, 26);
    assert.equal(actions[0], -1);
    const best = ep.series('arm_best_probability');
    assert.ok(best instanceof Float64Array);
    assert.equal(best.length, 26 * 3);
    for (let t = 0; t <= 25; t++) assert.ok(Math.abs(best[3 * t] + best[3 * t + 1] + best[3 * t + 2] - 1) < 1e-12);
    assert.equal(ep.seriesWidth('item_marginals'), 9);
    assert.equal(ep.series('mean_utility', 5, 6).length, 3);
    const insight = ep.insight(25);
    assert.equal(insight.kind, 'planner');
    assert.ok(insight.actions.every((a) => typeof a.visits === 'number' && typeof a.value === 'number'));
    assert.ok(insight.best_path.length >= 1);
    assert.equal(ep.info.truth.best_arm, 0);
    assert.deepEqual(ep.info.actions, ['pull ICLR', 'pull ICML', 'pull AAAI', 'ask Professor 1', 'ask Professor 2', 'ask Professor 3']);
    assert.equal(ep.step(1).t, 1);
    const events = ep.events(1, 4);
    assert.equal(events.length, 3);
    assert.equal(events[0].action_name, ep.info.actions[actions[1]]);
    assert.equal(typeof events[0].observation, 'string');
    assert.equal(ep.info.hublab_version, hub.version);
    assert.match(hub.version, /^\d+\.\d+\.\d+$/);
    assert.equal(ep.trace('jsonl').trim().split('\n').length, 25);
    assert.equal(ep.trace('csv').trim().split('\n').length, 26);
    assert.equal(ep.record().codes.length, 25);
  });
});

// The message the CLI prints for the same input ("hublab: error: MESSAGE").
function cliMessage(args) {
  const r = runCli(args);
  assert.equal(r.status, 2, `the CLI rejects ${args.join(' ')}`);
  return r.stderr.trim().split('\n')[0].replace(/^hublab: error: /, '');
}

function rejects(config) {
  try {
    hub.openEpisode(config).free();
  } catch (e) {
    assert.ok(e instanceof HublabError, `a HublabError, not ${e}`);
    assert.ok(e instanceof Error);
    return e.message;
  }
  assert.fail(`accepted ${JSON.stringify(config)}`);
}

test("columnIntervals: each column's mean with its exact Student-t 95% interval", () => {
  // Rows (1, 2), (3, 4), (5, 9): columns with means 3 and 5, sd 2 and sqrt(13); t_{0.975, 2} = 4.302652729749464
  // (closed form (2p - 1) / sqrt(2 p (1 - p))), not the table's 4.303.
  const t2 = 0.95 / Math.sqrt(2 * 0.975 * 0.025);
  const { mean, lo, hi } = hub.columnIntervals(new Float64Array([1, 2, 3, 4, 5, 9]), 3);
  assert.deepEqual([...mean], [3, 5]);
  assert.ok(Math.abs(hi[0] - (3 + t2 * 2 / Math.sqrt(3))) < 1e-12, String(hi[0]));
  assert.ok(Math.abs(lo[1] - (5 - t2 * Math.sqrt(13) / Math.sqrt(3))) < 1e-12, String(lo[1]));
  // Five rows: t_{0.975, 4} = 2.7764451051977944 (mpmath), where a three-decimal table says 2.776.
  const five = hub.columnIntervals(new Float64Array([1, 2, 3, 4, 5]), 5);
  assert.ok(Math.abs(five.hi[0] - (3 + 2.7764451051977944 * Math.sqrt(0.5))) < 1e-12, String(five.hi[0]));
  const one = hub.columnIntervals(new Float64Array([7, 8]), 1);
  assert.deepEqual([...one.lo], [7, 8]);
  assert.throws(() => hub.columnIntervals([1, 2], 1), (e) => e instanceof HublabError && /^values: must be a Float64Array/.test(e.message));
  assert.throws(() => hub.columnIntervals(new Float64Array(5), 2), (e) => e instanceof HublabError && /^values: /.test(e.message));
  assert.throws(() => hub.columnIntervals(new Float64Array(4), 2, 1.5), (e) => e instanceof HublabError && /level/.test(e.message));
  assert.throws(() => hub.columnIntervals(new Float64Array(4), 0), (e) => e instanceof HublabError && /^rows: /.test(e.message));
});

test('bad input from JS gives an Error with the message the CLI prints', () => {
  assert.equal(rejects({ scenario: 'fruit', policy: 'bogus' }), cliMessage(['run', 'fruit', '-p', 'bogus']));
  assert.equal(rejects({ scenario: 'fruit', policy: 'naive:T=-3' }), cliMessage(['run', 'fruit', '-p', 'naive:T=-3']));
  assert.equal(rejects({ scenario: 'fruit', policy: 'ats:depth=0' }), cliMessage(['run', 'fruit', '-p', 'ats:depth=0']));
  assert.equal(rejects({ scenario: 'fruit', policy: 'naive:estimator=best' }), cliMessage(['run', 'fruit', '-p', 'naive:estimator=best']));
  // (The CLI also tries a file of that name; the module has no files.)
  assert.equal(rejects({ scenario: 'nope' }), 'scenario: unknown preset "nope" (presets: fruit, paper-recommendation, covid-vaccine)');
  assert.match(cliMessage(['run', 'nope']), /^scenario: "nope" is neither a preset/);
  const broken = { items: ['a', 'b'], arms: ['x'], teachers: [{ beta: -1 }], grid: { utility_levels: [0, 1], arm_resolution: 1 } };
  fs.writeFileSync('/tmp/hublab-broken.json', JSON.stringify(broken));
  assert.equal(rejects({ scenario: broken }), cliMessage(['validate', '/tmp/hublab-broken.json']).replace('/tmp/hublab-broken.json: ', ''));
  // A grid too large for memory is refused up front, naming the grid.
  const huge = { items: ['a', 'b', 'c', 'd', 'e', 'f', 'g', 'h', 'i', 'j'], arms: ['x', 'y'], teachers: [{ beta: 1 }],
    grid: { utility_levels: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9], arm_resolution: 2 } };
  assert.match(rejects({ scenario: huge }), /^grid: the exact belief needs/);
  // Wrong types and NaN name the field.
  assert.equal(rejects({ scenario: 'fruit', seed: NaN }), 'config.seed: must be a number, not null');
  assert.equal(rejects({ scenario: 'fruit', seed: 'one' }), 'config.seed: must be a number, not string');
  assert.equal(rejects({ scenario: 'fruit', steps: 2.5 }), 'config.steps: must be an integer');
  assert.equal(rejects({ scenario: 'fruit', run: -1 }), 'config.run: must lie in [0, 1000000000]');
  assert.match(rejects({ scenario: 'fruit', colour: 'red' }), /^config\.colour: unknown key/);
  assert.match(rejects({ scenario: 42 }), /^config\.scenario: must be a preset name or a scenario object/);
  assert.throws(() => hub.openEpisode(null), HublabError);
  // The catalog reports a bad scenario instead of throwing.
  const checked = hub.checkScenario(broken);
  assert.equal(checked.ok, false);
  assert.equal(checked.field, 'teachers[0].beta');
  assert.equal(hub.checkScenario('{"items": [').ok, false);
  assert.throws(() => hub.policies('{"items": ['), HublabError);
  // Bad arguments to an open episode.
  hub.withEpisode({ scenario: 'fruit', steps: 3 }, (ep) => {
    assert.throws(() => ep.advance(-1), /^HublabError: steps: must lie in/);
    assert.throws(() => ep.advance(NaN), /steps: must be an integer/);
    assert.throws(() => ep.advance('2'), /steps: must be a number/);
    assert.throws(() => ep.series('bogus'), /series: unknown series "bogus"/);
    assert.throws(() => ep.series('reward', 3, 1), /series: bad range/);
    assert.throws(() => ep.insight(1), /insight: step 1 is not in \[1, 0\]/);
    assert.throws(() => ep.trace('xml'), /format: "xml" is not one of: csv, jsonl/);
  });
});

test("a grid beyond the module's memory is an Error, not an abort, and the module goes on working", () => {
  const big = { items: ['a', 'b', 'c', 'd', 'e', 'f', 'g', 'h'], arms: ['x'], teachers: [{ beta: 1 }],
    grid: { utility_levels: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9], arm_resolution: 1 } };  // 10^8 utility vectors
  const checked = hub.checkScenario(big, { memoryLimitMiB: 1 << 20 });
  assert.equal(checked.ok, false);
  assert.equal(checked.field, 'grid');
  const before = hub.heapBytesInUse();
  assert.throws(() => hub.openEpisode({ scenario: big, task: 1, memory_limit_mib: 1 << 20 }), /^HublabError: memory: out of memory/);
  assert.ok(hub.heapBytesInUse() - before <= 4096, 'the failed allocation left nothing behind');
  assert.equal(hub.withEpisode({ scenario: 'fruit', steps: 3 }, (ep) => ep.advance(3)), 3);
});

test('values JSON cannot hold are HublabErrors, and checkScenario answers instead of throwing (issue 22)', () => {
  // Each was a TypeError or RangeError from JSON.stringify, thrown past the wrapper.
  let deep = {};
  for (let i = 0; i < 50000; ++i) deep = { x: deep };
  const cyclic = { items: ['a', 'b'] };
  cyclic.self = cyclic;
  for (const [scenario, pattern] of [[undefined, /must be a scenario object or its JSON text/], [42, /must be a scenario object/],
    [{ items: ['a', 'b'], steps: 10n }, /cannot be written as JSON/], [deep, /cannot be written as JSON/], [cyclic, /cannot be written as JSON/]]) {
    const checked = hub.checkScenario(scenario);
    assert.equal(checked.ok, false);
    assert.equal(checked.field, 'scenario');
    assert.match(checked.message, pattern);
  }
  assert.throws(() => hub.openEpisode({ scenario: 'fruit', seed: 1n }), (e) => e instanceof HublabError && /^config: cannot be written as JSON/.test(e.message));
  assert.throws(() => hub.openEpisode({ scenario: deep }), HublabError);
  assert.throws(() => hub.policies(cyclic), HublabError);
  assert.throws(() => hub.formatSpec({ name: 'naive', options: [{ key: 'T', value: 5n }] }), HublabError);
  hub.withEpisode({ scenario: 'fruit', steps: 3 }, (ep) => {
    assert.throws(() => ep.advance(1n), /steps: must be a number/);
    assert.throws(() => ep.series('reward', 0n, 1), /from: must be a number/);
  });
  // 3,000 items: a "uniform" profile of 8,997,000 pairs is refused from its count, before it is made
  // (it took 12.7 s and a 2.1 GB heap, then printed Aborted() and left the module dead).
  const items = Array.from({ length: 3000 }, (_, i) => `i${i}`);
  const many = hub.checkScenario({ items, arms: ['x'], teachers: [{ beta: 1 }], grid: { utility_levels: [0], arm_resolution: 1 } });
  assert.equal(many.ok, false);
  assert.equal(many.field, 'query_profile');
  assert.match(many.reason, /^8997000 pairs need about 3\.35 GiB, more than the memory limit of 1 GiB/);
  assert.equal(hub.withEpisode({ scenario: 'fruit', steps: 3 }, (ep) => ep.advance(3)), 3);
});

test('a freed episode refuses use, and freeing twice is harmless', () => {
  const ep = hub.openEpisode({ scenario: 'fruit' });
  ep.advance(2);
  ep.free();
  ep.free();
  assert.equal(ep.freed, true);
  assert.throws(() => ep.advance(1), /episode: already freed/);
  assert.throws(() => hub.withEpisode({ scenario: 'fruit' }, () => { throw new Error('inside'); }), /inside/);
});

test('memory stays flat over 100,000 rejected calls and 1,000 episodes opened and freed', () => {
  const calls = [
    () => hub.openEpisode({ scenario: 'fruit', policy: 'naive:T=-3' }),
    () => hub.openEpisode({ scenario: 'fruit', seed: NaN }),
    () => hub.openEpisode({ scenario: { items: ['a'] } }),
    () => hub.policies('{"items": ['),
  ];
  const reject = (n) => {
    for (let i = 0; i < n; i++) assert.throws(calls[i % calls.length], HublabError);
  };
  reject(2000);  // warm-up: lazily built tables, first-time allocations
  const before = hub.heapBytesInUse();
  reject(100000);
  const after = hub.heapBytesInUse();
  assert.ok(after - before <= 4096, `heap grew by ${after - before} bytes over 100,000 rejected calls`);

  const open = (n) => {
    for (let i = 0; i < n; i++) hub.withEpisode({ scenario: 'paper-recommendation', policy: 'ats:queries=20', steps: 3 }, (ep) => ep.advance(3));
  };
  open(50);
  const start = hub.heapBytesInUse();
  open(1000);
  const end = hub.heapBytesInUse();
  assert.ok(end - start <= 4096, `heap grew by ${end - start} bytes over 1,000 episodes`);
});
