// The explorer's text panels, each a small renderer over the episode store:
// the scoreboard (each policy's return so far), the teachers (what the followed
// policy, the view's focus, believes about each one), the planner view (what it
// thought at the step shown) and the log (what happened, in words).
import { POLICY_COLORS, escapeHtml, short } from './format.js';
import { KEPT_EVENTS } from './episode_store.js';

const LOG_LINES = KEPT_EVENTS;   // the log shows what the store keeps: a refocused log is rebuilt from it

// The scoreboard's rows at row index `cursor` (null: the newest); `seeds`: the
// many-seeds mode's statistics ({runs, stats}), or null.
export function renderScoreboard(table, store, labels, cursor, seeds = null) {
  table.tBodies[0].replaceChildren(...labels.map((label, i) => {
    const p = store.policy(i);
    const idx = cursor ?? p.t.length - 1;
    const row = document.createElement('tr');
    row.dataset.policy = label;
    const color = POLICY_COLORS[i === labels.length - 1 ? POLICY_COLORS.length - 1 : i];
    const returns = p.column('discounted_return');
    const value = seeds ? `${seeds.stats[i].mean.at(-1).toFixed(3)} +- ${(seeds.stats[i].hi.at(-1) - seeds.stats[i].mean.at(-1)).toFixed(3)}` : (returns[idx] ?? 0).toFixed(3);
    row.innerHTML = `<th scope="row"><span style="color:${color}" aria-hidden="true">&#9632;</span> ${escapeHtml(label)}</th><td class="num">${seeds ? `${seeds.runs} seeds` : p.t[idx] ?? 0}</td>` +
      `<td class="num" data-testid="return">${value}</td><td class="num">${seeds ? '' : p.queries[idx] ?? 0}</td>`;
    return row;
  }));
}

// Per teacher at row index `cursor` (null: the newest), for policy `focus`:
// its true beta (and the candidates when the agent is not told it), its cost,
// the policy's posterior mean beta and probability of the true one ("known"
// when the agent is told the beta), and the
// queries the teacher has answered.
export function renderTeachers(table, store, cursor, focus = 0) {
  const { info } = store;
  const p = store.policy(focus);
  const idx = cursor ?? p.t.length - 1;
  table.tBodies[0].replaceChildren(...info.teachers.map((name, m) => {
    const candidates = info.beta_candidates[m] ?? [];
    const hidden = candidates.length > 0;
    const row = document.createElement('tr');
    row.dataset.teacher = name;
    const mean = p.column('beta_mean', m)[idx];
    const truth = p.column('true_beta_probability', m)[idx];
    // A beta the agent is told has no belief to show: say so rather than leave a blank.
    const belief = (value) => (hidden ? (value !== undefined ? value.toFixed(3) : '') : '<small>known</small>');
    row.innerHTML = `<th scope="row">${escapeHtml(name)}</th><td>${short(info.truth.betas[m])}${hidden ? ` <small>hidden among ${escapeHtml(candidates.map(short).join(', '))}</small>` : ''}</td>` +
      `<td class="num">${short(info.scenario.teachers[m].cost)}</td><td class="num" data-testid="beta-mean">${belief(mean)}</td>` +
      `<td class="num" data-testid="true-beta">${belief(truth)}</td><td class="num">${p.asked[m][idx] ?? 0}</td>`;
    return row;
  }));
}

// Per item at row index `cursor` (null: the newest), for policy `focus`: the
// posterior probability of each of its utility levels as a strip of cells
// (shaded by the probability, the number written in it, the true level
// outlined and named), which reads at a glance where the items plot's bands
// overlap. Needs the store to keep 'item_marginals' (one column per level,
// item by item, as info.utility_levels lists them).
export function renderItemBeliefs(table, store, cursor, focus = 0) {
  const { info } = store;
  const p = store.policy(focus);
  const idx = cursor ?? p.t.length - 1;
  let column = 0;
  table.tBodies[0].replaceChildren(...info.items.map((item, i) => {
    const levels = info.utility_levels[i];
    const row = document.createElement('tr');
    row.dataset.item = item;
    const cells = levels.map((level, l) => {
      const prob = p.column('item_marginals', column + l)[idx] ?? 0;
      const truth = level === info.truth.utility[i];
      return `<span class="hx-level${truth ? ' hx-true' : ''}" style="--p:${(100 * prob).toFixed(1)}%" data-level="${level}">` +
        `<span class="hx-level-value">${level}${truth ? ' (true)' : ''}:</span> <span class="num">${prob.toFixed(2)}</span></span>`;
    });
    column += levels.length;
    row.innerHTML = `<th scope="row">${escapeHtml(item)}</th><td><div class="hx-strip">${cells.join('')}</div></td>`;
    return row;
  }));
}

// parts: {summary, table, path}; `insight` the core's (null: nothing to show), at step t, of policy `label`.
export function renderInsight(parts, insight, t, label) {
  parts.summary.textContent = insight ? `At step ${t}, ${label} ${insight.summary}.` : '';
  parts.table.tBodies[0].replaceChildren(...(insight?.actions ?? []).slice().sort((a, b) => (b.visits ?? 0) - (a.visits ?? 0)).map((a) => {
    const row = document.createElement('tr');
    row.innerHTML = `<td>${escapeHtml(a.action_name)}</td><td class="num">${a.value.toFixed(3)}</td><td class="num">${a.visits ?? ''}</td>`;
    return row;
  }));
  parts.path.textContent = insight?.best_path?.length ? `Most visited path: ${insight.best_path.map((p) => p.action_name).join(' -> ')}` : '';
}

// Adds `events` ({t, action_name, observation}) at the top of the log, keeping the last LOG_LINES.
export function appendLog(log, events) {
  const items = events.map((e) => {
    const li = document.createElement('li');
    li.value = e.t;
    li.dataset.t = e.t;
    // An answer names its teacher and the pair compared ("survey: cough > fever"), whoever chose the pair.
    li.textContent = e.action_name.startsWith('ask') ? `ask ${e.observation}` : `${e.action_name}: got ${e.observation}`;
    return li;
  });
  log.prepend(...items.reverse());
  while (log.children.length > LOG_LINES) log.lastChild.remove();
}
