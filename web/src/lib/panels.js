// The explorer's text panels, each a small renderer over the episode store:
// the scoreboard (each policy's return so far), the planner view (what the
// first policy thought at the step shown) and the log (what happened, in words).
import { POLICY_COLORS, escapeHtml } from './format.js';

const LOG_LINES = 200;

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
    li.textContent = e.action_name.startsWith('ask') ? `${e.action_name}: ${e.observation}` : `${e.action_name}: got ${e.observation}`;
    return li;
  });
  log.prepend(...items.reverse());
  while (log.children.length > LOG_LINES) log.lastChild.remove();
}
