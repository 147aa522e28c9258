// The explorer's episode store, under node (it is pure data: no DOM, no
// worker): rows appended as the worker posts them, by the core's series names
// and widths, and the query counts that follow from the step codes.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { createEpisodeStore, hiddenTeachers, KEPT_EVENTS } from '../../web/src/lib/episode_store.js';
import { EPISODE_PLOTS, PLOT_NEEDS, PLOT_KEYS } from '../../web/src/lib/plots/index.js';
import { cli } from './support.mjs';

// An episode's facts as the core's info() gives them: 2 arms, 3 items, 2 teachers.
const info = {
  arms: ['a', 'b'], items: ['x', 'y', 'z'], teachers: ['t0', 't1'], beta_candidates: [[], [0.5, 2]],
  series: [{ name: 'code', width: 1 }, { name: 'discounted_return', width: 1 }, { name: 'mean_utility', width: 3 }, { name: 'true_beta_probability', width: 2 }],
};

// A progress message's rows for one policy: `codes` from time `from`, mean utilities 10 t + item.
function update(from, codes) {
  const n = codes.length;
  return {
    from,
    rows: {
      code: Int32Array.from(codes),
      discounted_return: Float64Array.from(codes, (_, r) => from + r),
      mean_utility: Float64Array.from({ length: 3 * n }, (_, k) => 10 * (from + Math.floor(k / 3)) + (k % 3)),
      true_beta_probability: Float64Array.from({ length: 2 * n }, (_, k) => (k % 2 === 0 ? 1 : 0.5)),
    },
    events: [],
    insight: null,
  };
}

test('the store keeps each series by name and element, one row per time, across messages', () => {
  const store = createEpisodeStore(info, ['p', 'oracle'], ['discounted_return', 'mean_utility']);
  store.append([update(0, [-1, 0, 2]), update(0, [-1, 0, 0])]);
  store.append([update(3, [3, 1]), update(3, [0, 0])]);
  assert.deepEqual(store.x, [0, 1, 2, 3, 4]);
  const p = store.policy(0);
  assert.deepEqual(p.column('discounted_return'), [0, 1, 2, 3, 4]);
  assert.deepEqual(p.column('mean_utility', 2), [2, 12, 22, 32, 42]);
  assert.deepEqual(p.column('mean_utility', 0), [0, 10, 20, 30, 40]);
  // Codes >= the number of arms are queries: to teacher code - arms.
  assert.deepEqual(p.queries, [0, 0, 1, 2, 2]);
  assert.deepEqual(p.asked, [[0, 0, 1, 1, 1], [0, 0, 0, 1, 1]]);
  assert.deepEqual(store.policy(1).queries, [0, 0, 0, 0, 0]);
  assert.throws(() => p.column('true_beta_probability'), /not kept/);
  assert.throws(() => createEpisodeStore(info, ['p'], ['no_such_series']), /no series "no_such_series"/);
});

test('hidden teachers are those with candidate betas; the plots read only series the core has', () => {
  assert.deepEqual(hiddenTeachers(info), [1]);
  assert.deepEqual(hiddenTeachers({ beta_candidates: [[], []] }), []);
  assert.deepEqual(PLOT_KEYS, EPISODE_PLOTS.map((p) => p.key));
  assert.equal(new Set(PLOT_KEYS).size, PLOT_KEYS.length);
  // Every plot's needs are series of the core's table, as the native CLI lists it.
  const listed = spawnSync(cli, ['list', '--json'], { encoding: 'utf8' });
  assert.equal(listed.status, 0, listed.stderr);
  const names = JSON.parse(listed.stdout).series.map((d) => d.name);
  for (const name of PLOT_NEEDS) assert.ok(names.includes(name), `${name} is a series of the core`);
});

test('each plot renders from a store alone: one data row per uPlot series and a summary', () => {
  const full = { ...info, truth: { best_arm: 0, utility: [1, 2, 3], betas: [1, 2] }, beta_candidates: [[], [0.5, 2]], scenario: { teachers: [{ cost: 0.1 }, { cost: 1 }] },
    series: [...info.series, { name: 'utility_sd', width: 3 }, { name: 'arm_best_probability', width: 2 }, { name: 'belief_entropy', width: 1 }] };
  const labels = ['p', 'q', 'oracle'];
  const store = createEpisodeStore(full, labels, PLOT_NEEDS);
  // Each policy's rows differ (shifted by its index), so a plot that follows the focus shows that policy's.
  const rows = (from, n, shift) => ({
    from, events: [], insight: null,
    rows: Object.fromEntries(full.series.map((s) => [s.name, (s.name === 'code' ? Int32Array : Float64Array).from({ length: s.width * n }, (_, k) => (s.name === 'code' ? (k + shift) % 4 : k + 10 * shift))])),
  });
  store.append(labels.map((_, i) => rows(0, 4, i)));
  const x = store.x;
  for (const focus of [0, 1]) {
    const frame = { info: full, labels, focus, store, x, at: (a) => a[x.length - 1], tShown: 3 };
    for (const plot of EPISODE_PLOTS) {
      const spec = plot.spec({ info: full, labels, focus });
      const { data, summary } = plot.render(frame);
      assert.equal(data.length, spec.series.length + 1, `${plot.key}: x and one row per series`);
      for (const d of data) assert.equal(d.length, x.length, `${plot.key}: rows as long as x`);
      assert.match(summary, /t = 3/, plot.key);
      if (plot.caption) assert.doesNotMatch(plot.caption({ info: full, labels, focus }), focus === 1 ? /\bp's/ : /\bq's/, `${plot.key}: the caption names the followed policy`);
    }
    // Teachers are named with their beta (hidden when the agent is not told it) and cost.
    assert.deepEqual(EPISODE_PLOTS.find((p) => p.key === 'teachers').spec({ info: full, labels, focus }).series.map((s) => s.label),
      ['t0 (\u03b2 1, cost 0.1)', 't1 (\u03b2 hidden, cost 1)']);
    const teachers = EPISODE_PLOTS.find((p) => p.key === 'teachers').render(frame).data.slice(1);
    assert.deepEqual(teachers, store.policy(focus).asked, `the queries plot follows policy ${focus}`);
    const best = EPISODE_PLOTS.find((p) => p.key === 'best').render(frame).data[1];
    assert.deepEqual(best, store.policy(focus).column('arm_best_probability', 0));
  }
  assert.notDeepEqual(store.policy(0).asked, store.policy(1).asked, 'the two policies differ, so the check above can fail');
});

test("the store keeps each policy's last KEPT_EVENTS events, for a log rebuilt when the focus changes", () => {
  const store = createEpisodeStore(info, ['p', 'oracle'], []);
  const code = (n) => ({ code: Int32Array.from({ length: n }, () => 0) });
  const events = (from, n) => Array.from({ length: n }, (_, k) => ({ t: from + k, action_name: 'pull a', observation: 'x' }));
  store.append([{ from: 0, rows: code(1), events: [] }, { from: 0, rows: code(1), events: [] }]);
  store.append([{ from: 1, rows: code(150), events: events(1, 150) }, { from: 1, rows: code(150), events: [] }]);
  store.append([{ from: 151, rows: code(150), events: events(151, 150) }, { from: 151, rows: code(150), events: [] }]);
  const kept = store.policy(0).events;
  assert.equal(kept.length, KEPT_EVENTS);
  assert.deepEqual([kept[0].t, kept.at(-1).t], [300 - KEPT_EVENTS + 1, 300]);
  assert.deepEqual(store.policy(1).events, []);
});
