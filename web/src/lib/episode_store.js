// What an explorer view knows of its episodes: per policy, the rows of the
// series it keeps, one per time t = 0..t, as the worker posts them, and what
// follows from them (queries so far, per teacher). Pure data: no DOM, no
// worker, so it is tested under node (tests/web/store.test.mjs).
//
// Series are the core's (core/experiment/series.h), named as its table names
// them; each one's width comes from the episode's info (info.series). The
// store keeps the series it is asked to keep (the plots' needs), and 'code'
// for the query counts.
//
//   const store = createEpisodeStore(info, labels, ['discounted_return', 'mean_utility']);
//   store.append(progress.policies);   // the worker's 'progress' message
//   store.policy(0).column('mean_utility', 2)   // item 2's posterior mean, t = 0..t
//   store.policy(0).events                       // the last KEPT_EVENTS steps in words (the log's)

import { short } from './format.js';

// The series a store keeps given the ones asked for: those and its own (the step codes, for the query counts).
export const storedSeries = (keep) => [...new Set([...keep, 'code'])];

// The teachers whose beta the agent does not know (it weighs candidates), in order.
export const hiddenTeachers = (info) => (info?.beta_candidates ?? []).flatMap((c, m) => (c.length > 0 ? [m] : []));

export const KEPT_EVENTS = 200;

// A teacher as the views name it: with its beta (or "beta hidden" when the agent is not told it) and cost.
export const teacherLabel = (info, m) => {
  const hidden = (info.beta_candidates?.[m] ?? []).length > 0;
  return `${info.teachers[m]} (${hidden ? '\u03b2 hidden' : `\u03b2 ${short(info.truth.betas[m])}`}, cost ${short(info.scenario.teachers[m].cost)})`;
};

export function createEpisodeStore(info, labels, keep = []) {
  const widths = new Map(info.series.map((s) => [s.name, s.width]));
  const kept = storedSeries(keep);
  for (const name of kept) if (!widths.has(name)) throw new Error(`episode store: no series "${name}" (known: ${[...widths.keys()].join(', ')})`);
  const arms = info.arms.length;
  const teachers = info.teachers.length;

  const policies = labels.map((label) => ({
    label,
    t: [],
    columns: new Map(kept.map((name) => [name, Array.from({ length: widths.get(name) }, () => [])])),
    queries: [],                                    // queries asked by t
    asked: Array.from({ length: teachers }, () => []),  // per teacher, queries it answered by t
    counts: { queries: 0, asked: new Array(teachers).fill(0) },
    insight: null,                                  // the planner's view at the last step
    events: [],                                     // the last KEPT_EVENTS events ({t, action_name, observation, ...})
  }));

  const view = (p) => ({
    label: p.label,
    t: p.t,
    // Element j of series `name`, t = 0..t.
    column: (name, j = 0) => {
      const c = p.columns.get(name);
      if (!c) throw new Error(`episode store: series "${name}" is not kept`);
      return c[j];
    },
    queries: p.queries,
    asked: p.asked,
    insight: p.insight,
    events: p.events,
  });

  return {
    labels,
    info,
    // The rows of one 'progress' message: [{label, from, rows: {name: typed array}, events, insight}], one per policy.
    append(updates) {
      updates.forEach((u, i) => {
        const p = policies[i];
        const rows = u.rows.code.length;
        for (let r = 0; r < rows; r++) {
          p.t.push(u.from + r);
          for (const [name, cols] of p.columns) {
            const data = u.rows[name];
            const w = cols.length;
            for (let j = 0; j < w; j++) cols[j].push(data[r * w + j]);
          }
          const code = u.rows.code[r];
          if (code >= arms) { p.counts.queries++; p.counts.asked[code - arms]++; }
          p.queries.push(p.counts.queries);
          p.counts.asked.forEach((n, m) => p.asked[m].push(n));
        }
        p.insight = u.insight ?? p.insight;
        if (u.events?.length) {
          p.events.push(...u.events);
          if (p.events.length > KEPT_EVENTS) p.events.splice(0, p.events.length - KEPT_EVENTS);
        }
      });
    },
    policy: (i) => view(policies[i]),
    // The times held (the first policy's: every policy is as far or further).
    get x() { return policies[0].t; },
    get size() { return policies.length; },
  };
}
