// The explorer's page: controls, URL state, plots. All computation happens in
// worker.js; this thread only draws (at most once per animation frame).
import uPlot from './vendor/uPlot.esm.js';

const $ = (id) => document.getElementById(id);
const COLORS = ['#2457c5', '#d9480f', '#2b8a3e', '#862e9c', '#495057'];     // policies (the oracle last)
const ARM_COLORS = ['#0b7285', '#e67700', '#a61e4d', '#5c940d', '#364fc7', '#862e9c', '#c92a2a', '#495057'];
const MAX_POLICIES = 4;
const DEFAULT = { scenario: 'paper-recommendation', task: '1217', policies: ['ats-posterior', 'naive:T=50,teacher=2'], seed: 1, steps: 300, speed: 'Infinity' };

const worker = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
let ready = false;
let config = readUrl();
let labels = [];
let info = null;
let data = null;      // per policy: {t: [], reward: [], entropy: [], best: [[arm]...], queries}
let playing = false;
let drawPending = false;
let plots = {};

function readUrl() {
  const q = new URLSearchParams(location.search);
  const int = (v, fallback, min, max) => {
    const x = Number(v);
    return Number.isInteger(x) && x >= min && x <= max ? x : fallback;
  };
  const policies = q.getAll('policy').filter((p) => p && p !== 'oracle').slice(0, MAX_POLICIES);
  return {
    scenario: q.get('scenario') ?? DEFAULT.scenario,
    task: q.get('task') ?? (q.get('scenario') ? '' : DEFAULT.task),
    policies: policies.length ? policies : DEFAULT.policies,
    seed: int(q.get('seed'), DEFAULT.seed, 0, 2 ** 53),
    steps: int(q.get('steps'), DEFAULT.steps, 1, 100000),
    speed: ['10', '50', '200', 'Infinity'].includes(q.get('speed')) ? q.get('speed') : DEFAULT.speed,
  };
}

function writeUrl() {
  const q = new URLSearchParams();
  q.set('scenario', config.scenario);
  if (config.task) q.set('task', config.task);
  for (const p of config.policies) q.append('policy', p);
  q.set('seed', String(config.seed));
  q.set('steps', String(config.steps));
  q.set('speed', config.speed);
  history.replaceState(null, '', `${location.pathname}?${q}`);
}

function status(text, error = false) {
  $('status').textContent = text;
  $('status').classList.toggle('error', error);
}

function buildControls(presets, policies) {
  $('scenario').replaceChildren(...presets.map((p) => new Option(p.name, p.name)));
  $('scenario').value = config.scenario;
  const box = $('policies');
  box.querySelectorAll('label').forEach((l) => l.remove());
  const chosen = new Set(config.policies.map((p) => p.split(':')[0]));
  for (const p of policies.filter((p) => p.name !== 'oracle')) {
    const label = document.createElement('label');
    const input = document.createElement('input');
    input.type = 'checkbox';
    input.value = p.name;
    input.checked = chosen.has(p.name);
    input.title = p.summary;
    label.append(input, ` ${p.name}`);
    box.append(label);
  }
  box.addEventListener('change', () => {
    const names = [...box.querySelectorAll('input:checked')].map((i) => i.value);
    if (names.length === 0 || names.length > MAX_POLICIES) {
      status(`Pick 1 to ${MAX_POLICIES} policies.`, true);
      return;
    }
    // Keep the options of policies already chosen.
    config.policies = names.map((n) => config.policies.find((p) => p.split(':')[0] === n) ?? n);
    restart();
  });
  $('seed').value = config.seed;
  $('steps').value = config.steps;
  $('speed').value = config.speed;
}

function fillTasks(scenario) {
  const tasks = scenario.tasks ?? [];
  $('task').replaceChildren(...tasks.map((t) => new Option(t.name, t.name)));
  if (!tasks.some((t) => t.name === config.task)) config.task = tasks[0]?.name ?? '';
  $('task').value = config.task;
}

function makePlot(el, series, yLabel, extra = {}) {
  el.replaceChildren();
  const width = Math.max(280, el.clientWidth || 420);
  return new uPlot({ width, height: 220, scales: { x: { time: false } }, axes: [{ label: 't' }, { label: yLabel }],
    series: [{ label: 't' }, ...series], ...extra }, [[]].concat(series.map(() => [])), el);
}

// Per item three series (mean, mean + sd, mean - sd, the last two drawn as a band) and the truth.
function itemSeries() {
  const out = [];
  info.items.forEach((item, i) => {
    const color = ARM_COLORS[(i + 3) % ARM_COLORS.length];
    out.push({ label: item, stroke: color, width: 2 },
      { label: `${item} +sd`, stroke: color, width: 0, show: true, points: { show: false } },
      { label: `${item} -sd`, stroke: color, width: 0, show: true, points: { show: false } },
      { label: `${item} true`, stroke: color, width: 1, dash: [4, 4] });
  });
  return out;
}

function setUpPlots() {
  const line = (label, i, dash) => ({ label, stroke: COLORS[i % COLORS.length], width: 2, dash });
  plots.reward = makePlot($('plot-reward'), labels.map((l, i) => line(l, i, l === 'oracle' ? [6, 4] : undefined)), 'return');
  plots.entropy = makePlot($('plot-entropy'), labels.filter((l) => l !== 'oracle').map((l, i) => line(l, i)), 'nats');
  plots.best = makePlot($('plot-best'), info.arms.map((a, i) => ({ label: a, stroke: ARM_COLORS[i % ARM_COLORS.length], width: 2 })), 'P(best)');
  const bands = info.items.map((_, i) => ({ series: [1 + 4 * i + 1, 1 + 4 * i + 2], fill: `${ARM_COLORS[(i + 3) % ARM_COLORS.length]}33` }));
  // Four series per item would crowd a legend: the caption names the items in their colours.
  plots.items = makePlot($('plot-items'), itemSeries(), 'utility', { bands, legend: { show: false } });
  plots.teachers = makePlot($('plot-teachers'), info.teachers.map((name, i) => ({ label: name, stroke: ARM_COLORS[(i + 5) % ARM_COLORS.length], width: 2 })), 'queries');
  const caption = $('caption-items');
  caption.textContent = `Posterior mean utility of each item under ${labels[0]}'s belief, +-1 sd (dashed: the truth): `;
  info.items.forEach((item, i) => {
    const swatch = document.createElement('span');
    swatch.style.color = ARM_COLORS[(i + 3) % ARM_COLORS.length];
    swatch.textContent = `\u25A0 ${item} `;
    caption.append(swatch);
  });
  $('caption-teachers').textContent = `Queries ${labels[0]} sent to each teacher so far`;
  $('caption-best').textContent = `Probability that each arm is best, under ${labels[0]}'s belief`;
  // The row of t = 0 (the prior) arrives with the 'opened' report; drawing it now
  // pays uPlot's first-draw costs (fonts, axes) before Play, not during it.
}

function restart() {
  playing = false;
  $('play').textContent = 'Play';
  writeUrl();
  status('Opening the episodes...');
  worker.postMessage({ type: 'open', config: { scenario: config.scenario, task: config.task, seed: config.seed, steps: config.steps, policies: config.policies } });
}

function onOpened(message) {
  info = message.info;
  labels = message.labels;
  data = labels.map(() => ({ t: [], reward: [], entropy: [], best: info.arms.map(() => []), queries: 0,
    items: info.items.map(() => ({ mean: [], hi: [], lo: [] })), teachers: info.teachers.map(() => []), asked: info.teachers.map(() => 0) }));
  fillTasks(info.scenario);
  setUpPlots();
  $('log').replaceChildren();
  status(`${info.scenario.name}, task ${info.task}: ${info.steps} steps. Press Play (space) or Step (right arrow).`);
}

function onProgress(message) {
  const k = info.arms.length;
  message.policies.forEach((p, i) => {
    const d = data[i];
    const n = p.rows.discounted_return.length;
    for (let r = 0; r < n; r++) {
      d.t.push(p.from + r);
      d.reward.push(p.rows.discounted_return[r]);
      d.entropy.push(p.rows.entropy[r]);
      for (let a = 0; a < k; a++) d.best[a].push(p.rows.arm_best_probability[r * k + a]);
      const n_items = info.items.length;
      for (let j = 0; j < n_items; j++) {
        const mean = p.rows.mean_utility[r * n_items + j], sd = p.rows.utility_sd[r * n_items + j];
        d.items[j].mean.push(mean);
        d.items[j].hi.push(mean + sd);
        d.items[j].lo.push(mean - sd);
      }
      const code = p.rows.code[r];
      if (code >= k) {
        d.queries++;
        d.asked[code - k]++;
      }
      d.asked.forEach((count, m) => d.teachers[m].push(count));
    }
    d.insight = p.insight ?? d.insight;
    if (i === 0) appendLog(p.events);
  });
  if (message.done) {
    playing = false;
    $('play').textContent = 'Play';
    status(`Done: ${message.t} steps.`);
  }
  scheduleDraw();
}

function appendLog(events) {
  const log = $('log');
  const items = events.map((e) => {
    const li = document.createElement('li');
    li.value = e.t;
    li.textContent = e.action_name.startsWith('ask') ? `${e.action_name}: ${e.observation}` : `${e.action_name}: got ${e.observation}`;
    return li;
  });
  log.prepend(...items.reverse());
  while (log.children.length > 200) log.lastChild.remove();
}

// At most one frame every DRAW_MS: five plots and the tables redrawn at 60 Hz
// would keep the page's thread busy for nothing a person can see.
const DRAW_MS = 100;
let lastDraw = 0;
function scheduleDraw() {
  if (drawPending) return;
  drawPending = true;
  const wait = Math.max(0, DRAW_MS - (performance.now() - lastDraw));
  setTimeout(() => requestAnimationFrame(draw), wait);
}

// The longest main-thread handling of a message and of a frame, in ms (read by the browser tests).
window.__hublabTimings = { progress: 0, draw: 0 };

function draw() {
  const start = performance.now();
  lastDraw = start;
  drawFrame();
  window.__hublabTimings.draw = Math.max(window.__hublabTimings.draw, performance.now() - start);
}

function drawFrame() {
  drawPending = false;
  // Every episode advances in lockstep, so all arrays have the same length.
  const x = data[0].t;
  plots.reward.setData([x, ...data.map((d) => d.reward)]);
  plots.entropy.setData([x, ...data.filter((_, i) => labels[i] !== 'oracle').map((d) => d.entropy)]);
  plots.best.setData([x, ...data[0].best]);
  plots.items.setData([x, ...data[0].items.flatMap((it, j) => [it.mean, it.hi, it.lo, x.map(() => info.truth.utility[j])])]);
  plots.teachers.setData([x, ...data[0].teachers]);
  const body = $('scoreboard').tBodies[0];
  body.replaceChildren(...labels.map((l, i) => {
    const d = data[i];
    const row = document.createElement('tr');
    row.dataset.policy = l;
    const last = d.reward.length - 1;
    row.innerHTML = `<td><span style="color:${COLORS[i % COLORS.length]}">&#9632;</span> ${l}</td><td class="num">${d.t[last] ?? 0}</td>` +
      `<td class="num" data-testid="return">${(d.reward[last] ?? 0).toFixed(3)}</td><td class="num">${d.queries}</td>`;
    return row;
  }));
  const insight = data[0].insight;
  $('insight-summary').textContent = insight ? `${labels[0]} ${insight.summary}.` : '';
  $('insight').tBodies[0].replaceChildren(...(insight?.actions ?? []).slice().sort((a, b) => (b.visits ?? 0) - (a.visits ?? 0)).map((a) => {
    const row = document.createElement('tr');
    row.innerHTML = `<td>${a.action_name}</td><td class="num">${a.value.toFixed(3)}</td><td class="num">${a.visits ?? ''}</td>`;
    return row;
  }));
  $('insight-path').textContent = insight?.best_path?.length ? `Most visited path: ${insight.best_path.map((p) => p.action_name).join(' -> ')}` : '';
}

function play() {
  if (!ready || !info) return;
  playing = !playing;
  $('play').textContent = playing ? 'Pause' : 'Play';
  worker.postMessage(playing ? { type: 'run', stepsPerSecond: Number(config.speed) } : { type: 'pause' });
  if (playing) status('Playing...');
}

worker.onmessage = ({ data: message }) => {
  switch (message.type) {
    case 'ready':
      ready = true;
      buildControls(message.presets, message.policies);
      restart();
      break;
    case 'opened': onOpened(message); break;
    case 'progress': {
      const start = performance.now();
      onProgress(message);
      window.__hublabTimings.progress = Math.max(window.__hublabTimings.progress, performance.now() - start);
      break;
    }
    case 'error': status(message.message, true); playing = false; $('play').textContent = 'Play'; break;
    default: break;
  }
};
worker.onerror = (e) => status(`The worker failed: ${e.message}`, true);

$('play').addEventListener('click', play);
$('step').addEventListener('click', () => { if (ready && info) { playing = false; $('play').textContent = 'Play'; worker.postMessage({ type: 'step' }); } });
$('reset').addEventListener('click', restart);
$('reseed').addEventListener('click', () => { config.seed = Math.floor(Math.random() * 1e9); $('seed').value = config.seed; restart(); });
$('scenario').addEventListener('change', () => { config.scenario = $('scenario').value; config.task = ''; restart(); });
$('task').addEventListener('change', () => { config.task = $('task').value; restart(); });
$('seed').addEventListener('change', () => { const s = Number($('seed').value); if (Number.isInteger(s) && s >= 0) { config.seed = s; restart(); } else status('The seed must be a whole number >= 0.', true); });
$('steps').addEventListener('change', () => { const s = Number($('steps').value); if (Number.isInteger(s) && s >= 1 && s <= 100000) { config.steps = s; restart(); } else status('Steps must be a whole number in [1, 100000].', true); });
$('speed').addEventListener('change', () => { config.speed = $('speed').value; writeUrl(); worker.postMessage({ type: 'speed', stepsPerSecond: Number(config.speed) }); });
document.addEventListener('keydown', (e) => {
  if (e.target.matches('input, select, textarea')) return;
  if (e.key === ' ') { e.preventDefault(); play(); }
  else if (e.key === 'ArrowRight') $('step').click();
  else if (e.key === 'r') $('reset').click();
  else if (e.key === 'n') $('reseed').click();
});
