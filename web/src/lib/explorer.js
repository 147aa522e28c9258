// One explorer view: the controls, the plots, the planner view and the log of
// policies racing on one world, driven by the shared worker (client.js). The
// page (app.js), the <hub-explorer> widget and embed.html all mount this.
//
// mountExplorer(root, config, options) -> Explorer
//   config:  from params.js (readQuery or readAttributes)
//   options: {client, problems (params.js's notes, shown once), onConfigChange(config) (the page writes its URL),
//             title (names the view for screen readers), baseUrl (where the static files live, for embed code)}
import { sharedClient } from './client.js';
import { viewHtml } from './view.js';
import { Figure, POLICY_COLORS, SERIES_COLORS, fmt, escapeHtml } from './plots.js';
import { MAX_POLICIES, MAX_STEPS, MAX_SEED, PLOTS, toQuery, toAttributes } from './params.js';
import { meanBands } from './stats.js';
import { ScenarioEditor } from './editor.js';
import { parseSpec, renderOptions } from './options.js';
import { exportText, download, EXPORT_TYPES } from './export.js';
import { busyMark, clearBusy, readBusy } from './busy.js';

const DRAW_CHUNK = 2;      // figures drawn per task while playing (redraw's chunked mode)
const DRAW_MS = 100;        // at most one frame per DRAW_MS: nobody sees 60 redraws a second of five plots
const LOG_LINES = 200;
const CUSTOM = '(custom)';

export async function mountExplorer(root, config, options = {}) {
  const view = new Explorer(root, config, options);
  await view.start();
  return view;
}

export class Explorer {
  constructor(root, config, { client = sharedClient(), problems = [], onConfigChange = null, title = 'hublab explorer', baseUrl = null } = {}) {
    this.root = root;
    this.config = { ...config };
    this.client = client;
    this.problems = problems;
    this.onConfigChange = onConfigChange;
    this.baseUrl = baseUrl ?? new URL('../', import.meta.url).href;
    this.custom = null;            // a scenario object, when not a preset
    this.info = null;
    this.labels = [];
    this.data = null;
    this.playing = false;
    this.cursor = null;            // the step shown (null: the newest)
    this.figures = {};
    this.seedRuns = null;          // N-seed mode: per policy, the return curves of the seeds done
    this.pending = {};             // reply type -> [resolve], answered in order
    this.timings = { progress: 0, draw: 0 };   // the longest progress handler and drawing task, ms (for the browser tests' report)
    // What one main-thread task did while playing, counted rather than timed, so
    // the browser tests can hold the page to it on a loaded machine: the most
    // drawing steps run in one task while playing or finishing a run (at
    // most DRAW_CHUNK), and how many such tasks there were.
    this.work = { drawChunk: DRAW_CHUNK, mostStepsPerTask: 0, tasksWhilePlaying: 0 };
    root.classList.add('hx');
    root.innerHTML = viewHtml({ title });
    this.channel = client.connect((m) => this.onMessage(m));
  }

  part(role) { return this.root.querySelector(`[data-role="${role}"]`); }
  all(selector) { return [...this.root.querySelectorAll(selector)]; }

  status(text, error = false) {
    const el = this.part('status');
    el.textContent = text;
    el.classList.toggle('hx-error', error);
  }

  notice(text, button = null) {
    const el = this.part('notice');
    el.hidden = !text;
    el.textContent = text ?? '';
    if (button) {
      const b = document.createElement('button');
      b.type = 'button';
      b.className = 'hx-secondary';
      b.textContent = button.label;
      b.addEventListener('click', () => { this.notice(null); button.action(); });
      el.append(' ', b);
    }
  }

  request(type, replyType, payload = {}) {
    return new Promise((resolve) => {
      (this.pending[replyType] ??= []).push(resolve);
      this.channel.send({ type, ...payload });
    });
  }

  // ---- starting -----------------------------------------------------------

  async start() {
    this.applyVisibility();
    this.bindControls();
    const ready = await this.client.ready();
    this.version = ready.version;
    this.presets = ready.presets;
    this.schemas = ready.policies;
    await this.resolveScenario();
    this.fillControls();
    if (this.problems.length) this.notice(`Some settings were adjusted: ${this.problems.join('; ')}.`);
    const busy = readBusy(this.query());
    if (busy === 'open') {
      this.status('Not opened: this configuration did not finish opening last time (the page was closed or hung).', true);
      this.notice('Not replayed automatically.', { label: 'Open it anyway', action: () => this.open() });
      return;
    }
    this.open();
    if (busy === 'play') this.notice('The last run of this configuration did not finish (the page was closed or hung), so it does not start by itself.');
    else if (this.config.autoplay && !matchMedia('(prefers-reduced-motion: reduce)').matches) this.autoplay = true;
  }

  // The scenario: a preset by name, or an object from scenario-json or scenario-url.
  async resolveScenario() {
    const presetNames = this.presets.map((p) => p.name);
    if (this.config['scenario-json']) {
      try {
        this.custom = JSON.parse(this.config['scenario-json']);
      } catch (error) {
        this.problems.push(`scenario-json: not valid JSON (${error.message}); using the preset`);
      }
    } else if (this.config['scenario-url']) {
      try {
        const response = await fetch(new URL(this.config['scenario-url'], location.href));
        if (!response.ok) throw new Error(`HTTP ${response.status}`);
        this.custom = await response.json();
      } catch (error) {
        this.problems.push(`scenario-url: could not load ${this.config['scenario-url']} (${error.message}); using the preset`);
      }
    }
    if (!this.custom && !presetNames.includes(this.config.scenario)) {
      this.problems.push(`scenario: no preset named "${this.config.scenario}" (presets: ${presetNames.join(', ')}); using paper-recommendation`);
      this.config.scenario = 'paper-recommendation';
    }
  }

  scenarioValue() { return this.custom ?? this.config.scenario; }

  // The teachers whose beta the agent does not know (it weighs candidates), in order.
  hiddenTeachers() { return (this.info?.beta_candidates ?? []).flatMap((c, m) => (c.length > 0 ? [m] : [])); }

  applyVisibility() {
    const hidden = new Set(this.config.hide);
    if (!this.config.controls) for (const p of ['scenario', 'task', 'editor', 'policies', 'seed', 'steps', 'speed', 'mode', 'export', 'share']) hidden.add(p);
    for (const el of this.all('[data-part]')) el.hidden = hidden.has(el.dataset.part);
    const plots = new Set(this.config.plots.length ? this.config.plots : PLOTS);
    // The rationality plot only where the agent weighs candidate betas for some teacher (known once a run opens).
    const hiddenBetas = this.hiddenTeachers().length > 0;
    for (const el of this.all('[data-plot]'))
      if (el.dataset.plot !== 'seeds') el.hidden = !plots.has(el.dataset.plot) || this.config.mode === 'seeds' || (el.dataset.plot === 'rationality' && !hiddenBetas);
    const seeds = this.config.mode === 'seeds';
    this.part('seeds').closest('label').hidden = !seeds;
    // Many seeds have one plot; the step-by-step parts belong to a single episode.
    for (const part of ['planner', 'log', 'scrub']) if (seeds) this.root.querySelector(`[data-part=${part}]`).hidden = true;
    this.part('step').disabled = seeds;
    this.all('[data-plot=seeds]')[0].hidden = this.config.mode !== 'seeds';
    this.root.classList.toggle('hx-no-controls', !this.config.controls);
  }

  fillControls() {
    const select = this.part('scenario');
    select.replaceChildren(...this.presets.map((p) => new Option(p.name, p.name)));
    if (this.custom) select.append(new Option(`${this.custom.name ?? 'custom'} ${CUSTOM}`, CUSTOM));
    select.value = this.custom ? CUSTOM : this.config.scenario;
    this.part('seed').value = this.config.seed;
    this.part('steps').value = this.config.steps;
    this.part('speed').value = this.config.speed;
    this.part('mode').value = this.config.mode;
    this.part('seeds').value = this.config.seeds;
    this.part('turbo').checked = this.config.turbo;
    this.renderPolicies();
  }

  // One checkbox per policy (the oracle always runs), and an options form per chosen one.
  renderPolicies() {
    const box = this.part('policies');
    const chosen = new Map(this.config.policies.map((spec) => [parseSpec(spec).name, spec]));
    box.replaceChildren();
    for (const schema of this.schemas.filter((p) => p.name !== 'oracle')) {
      const row = document.createElement('div');
      row.className = 'hx-policy';
      const label = document.createElement('label');
      label.className = 'hx-check-label';
      label.title = schema.summary;
      const input = document.createElement('input');
      input.type = 'checkbox';
      input.value = schema.name;
      input.checked = chosen.has(schema.name);
      label.append(input, ` ${schema.name}`);
      const options = document.createElement('div');
      row.append(label, options);
      box.append(row);
      if (input.checked) {
        renderOptions(options, schema, chosen.get(schema.name), this.info?.teachers ?? [], (spec) => {
          this.config.policies = this.config.policies.map((p) => (parseSpec(p).name === schema.name ? spec : p));
          this.restart();
        });
      }
      input.addEventListener('change', () => {
        const names = this.all('[data-role=policies] input[type=checkbox][value]').filter((i) => i.checked && !i.closest('.hx-options')).map((i) => i.value);
        if (names.length === 0 || names.length > MAX_POLICIES) {
          input.checked = !input.checked;
          this.status(`Pick 1 to ${MAX_POLICIES} policies.`, true);
          return;
        }
        this.config.policies = names.map((n) => this.config.policies.find((p) => parseSpec(p).name === n) ?? n);
        this.renderPolicies();
        this.restart();
      });
    }
  }

  fillTasks() {
    const tasks = this.info.scenario.tasks ?? [];
    const select = this.part('task');
    const options = tasks.map((t) => new Option(t.name, t.name));
    if (this.config.task && !tasks.some((t) => t.name === this.config.task)) options.push(new Option(`state ${this.config.task}`, this.config.task));
    select.replaceChildren(...options);
    select.value = this.config.task || tasks[0]?.name || '';
  }

  bindControls() {
    const on = (role, event, fn) => this.part(role).addEventListener(event, fn);
    on('play', 'click', () => this.play());
    on('step', 'click', () => this.step());
    on('reset', 'click', () => this.restart());
    on('reseed', 'click', () => { this.config.seed = Math.floor(Math.random() * 1e9); this.part('seed').value = this.config.seed; this.restart(); });
    on('cancel', 'click', () => this.cancel());
    on('scenario', 'change', () => {
      const value = this.part('scenario').value;
      if (value === CUSTOM) return;
      this.custom = null;
      this.config.scenario = value;
      this.config['scenario-json'] = '';
      this.config['scenario-url'] = '';
      this.config.task = '';
      this.restart();
    });
    on('task', 'change', () => { this.config.task = this.part('task').value; this.restart(); });
    on('random-world', 'click', () => this.randomWorld());
    const integer = (role, key, min, max, what) => on(role, 'change', () => {
      const v = Number(this.part(role).value);
      if (Number.isInteger(v) && v >= min && v <= max) { this.config[key] = v; this.restart(); } else this.status(`${what} must be a whole number in [${min}, ${max}].`, true);
    });
    integer('seed', 'seed', 0, MAX_SEED, 'The seed');
    integer('steps', 'steps', 1, MAX_STEPS, 'Steps');
    integer('seeds', 'seeds', 2, 500, 'Seeds');
    on('speed', 'change', () => { this.config.speed = this.part('speed').value; this.changed(); this.channel.send({ type: 'speed', stepsPerSecond: this.stepsPerSecond() }); });
    on('mode', 'change', () => { this.config.mode = this.part('mode').value; this.applyVisibility(); this.restart(); });
    on('turbo', 'change', () => { this.config.turbo = this.part('turbo').checked; this.changed(); });
    on('scrub', 'input', () => this.showStep(Number(this.part('scrub').value)));
    on('live', 'click', () => this.showStep(null));
    for (const b of this.all('[data-role=export]')) b.addEventListener('click', () => this.exportRun(b.dataset.format));
    on('copy-link', 'click', () => this.copy(this.shareUrl(), 'Link copied.'));
    on('copy-embed', 'click', () => this.showEmbedCode());
    this.editor = new ScenarioEditor({ json: this.part('json'), check: this.part('json-check'), apply: this.part('apply'), form: this.part('form') }, {
      check: (text) => this.checkScenario(text),
      apply: (scenario) => this.applyScenario(scenario),
    });
    // Keyboard shortcuts, when focus is in this view but not in a field (or on the page, for the page's one view).
    this.root.addEventListener('keydown', (e) => this.shortcut(e));
    // Printing shows every data table (print CSS opens them): fill them first.
    let closed = [];
    addEventListener('beforeprint', () => {
      closed = Object.values(this.figures).map((f) => f.tableEl).filter((d) => d && !d.open);
      for (const f of Object.values(this.figures)) f.fillTable();
      for (const d of closed) d.open = true;
    });
    addEventListener('afterprint', () => { for (const d of closed) d.open = false; closed = []; });
  }

  shortcut(e) {
    if (e.target.matches?.('input, select, textarea, [data-role=plot]') || e.ctrlKey || e.metaKey || e.altKey) return;
    if (e.key === ' ' && e.target.matches?.('button, summary, a')) return;   // their own click
    const action = { ' ': () => this.play(), ArrowRight: () => this.step(), r: () => this.restart(), n: () => this.part('reseed').click() }[e.key];
    if (!action) return;
    e.preventDefault();
    action();
  }

  // What is under way, remembered across a reload (busy.js).
  mark(what) { this.unmark(); this.busyKey = this.query(); busyMark(this.busyKey, what); }
  unmark() { if (this.busyKey !== undefined) clearBusy(this.busyKey); this.busyKey = undefined; }

  stepsPerSecond() { return this.config.speed === 'max' ? Infinity : Number(this.config.speed); }

  query() { return toQuery(this.config); }

  changed() { this.onConfigChange?.(this.config); }

  // ---- episodes -------------------------------------------------------------

  episodeConfig() {
    return { scenario: this.scenarioValue(), task: this.config.task, seed: this.config.seed, steps: this.config.steps, policies: this.config.policies };
  }

  open() {
    this.mark('open');
    this.status('Opening the episodes...');
    this.channel.send({ type: 'open', config: this.episodeConfig() });
  }

  restart() {
    this.setPlaying(false);
    this.changed();
    this.open();
  }

  // {ok, facts} or {ok: false, field, reason, message}, from the core.
  checkScenario(text) { return this.request('check', 'checked', { scenario: text }).then((m) => m.result); }

  // A scenario from the editor replaces the current one only if it checks:
  // otherwise its error shows and the last good episodes stay.
  async applyScenario(scenario) {
    const result = await this.checkScenario(JSON.stringify(scenario));
    if (!result.ok) {
      this.status(`The scenario was not applied: ${result.message}`, true);
      return;
    }
    this.custom = scenario;
    this.config['scenario-json'] = JSON.stringify(scenario);
    this.config['scenario-url'] = '';
    this.config.scenario = scenario.name ?? 'custom';
    this.fillControls();
    this.restart();
  }

  async randomWorld() {
    const result = await this.checkScenario(JSON.stringify(this.info?.scenario ?? this.scenarioValue()));
    if (!result.ok) return;
    const f = result.facts;
    const states = Math.min(MAX_SEED, f.utility_vectors * f.distributions_per_arm ** f.arms);
    this.config.task = String(1 + Math.floor(Math.random() * states));
    this.restart();
  }

  setPlaying(on) {
    this.playing = on;
    this.part('play').textContent = on ? 'Pause' : 'Play';
    this.part('play').setAttribute('aria-pressed', String(on));
    if (on) this.mark('play'); else this.unmark();
  }

  play() {
    if (!this.info) return;
    if (this.playing) {
      this.setPlaying(false);
      this.channel.send({ type: 'pause' });
      this.status(`Paused at step ${this.data[0].t.at(-1)}.`);
      this.redraw(true);
      return;
    }
    this.setPlaying(true);
    this.showStep(null);
    if (this.config.mode === 'seeds') {
      this.seedRuns = this.labels.map(() => []);
      this.channel.send({ type: 'seeds', config: this.episodeConfig(), seeds: this.config.seeds });
      this.status(`Running ${this.config.seeds} seeds...`);
      return;
    }
    this.channel.send({ type: 'run', stepsPerSecond: this.stepsPerSecond() });
    this.status(this.config.turbo ? 'Playing (turbo: the plots appear at the end)...' : 'Playing...');
  }

  step() {
    if (!this.info || this.config.mode === 'seeds') return;
    this.setPlaying(false);
    this.channel.send({ type: 'step' });
  }

  async cancel() {
    this.setPlaying(false);
    this.status('Cancelling: restarting the worker...');
    await this.client.cancel();
  }

  onMessage(m) {
    const waiting = this.pending[m.type];
    if (waiting?.length) { waiting.shift()(m); return; }
    switch (m.type) {
      case 'opened': this.onOpened(m); break;
      case 'progress': {
        const start = performance.now();
        this.onProgress(m);
        this.timings.progress = Math.max(this.timings.progress, performance.now() - start);
        break;
      }
      case 'seed': this.onSeed(m); break;
      case 'insight': this.showInsight(m.insights[0], m.t); break;
      case 'scenario': this.editor.show(m.scenario, this.info?.task ?? ''); break;
      case 'policies': this.schemas = m.policies; this.renderPolicies(); break;
      case 'cancelled':
        this.open();
        this.notice('Cancelled: the computation was stopped (the worker restarted) and the configuration reopened.');
        break;
      case 'error':
        this.unmark();
        this.setPlaying(false);
        this.status(m.message, true);
        break;
      default: break;
    }
  }

  onOpened(m) {
    this.unmark();
    const first = !this.info;
    this.info = m.info;
    this.labels = m.labels;
    this.seedRuns = null;
    const items = this.info.items, arms = this.info.arms, teachers = this.info.teachers;
    this.data = this.labels.map(() => ({ t: [], reward: [], entropy: [], queries: [], best: arms.map(() => []),
      items: items.map(() => ({ mean: [], hi: [], lo: [] })), teachers: teachers.map(() => []), asked: teachers.map(() => 0), trueBeta: teachers.map(() => []),
      nQueries: 0, events: [], insight: null }));
    this.fillTasks();
    // A reset of the same shape keeps its figures (and their canvases): only the data goes.
    const shape = JSON.stringify([this.labels, items, arms, teachers, this.info.truth.utility, this.info.beta_candidates, this.info.truth.betas]);
    if (shape !== this.figureShape) { this.figureShape = shape; this.setUpFigures(); }
    this.applyVisibility();
    this.part('log').replaceChildren();
    this.showStep(null);
    const source = JSON.stringify(this.scenarioValue());
    const editorSource = `${source} ${this.info.task}`;
    if (editorSource !== this.editorSource) {   // the editor shows the scenario and the world in use
      this.editorSource = editorSource;
      if (this.custom) this.editor.show(this.custom, this.info.task);
      else this.channel.send({ type: 'scenario', preset: this.config.scenario });
    }
    if (source !== this.policiesFor) {   // option schemas depend on the scenario only
      this.policiesFor = source;
      this.channel.send({ type: 'policies', scenario: this.scenarioValue() });
    }
    const mode = this.config.mode === 'seeds' ? ` Play runs ${this.config.seeds} seeds (${this.config.seed} on).` : '';
    this.status(`${this.info.scenario.name}, task ${this.info.task}: ${this.info.steps} steps.${mode} Press Play (space) or Step (right arrow).`);
    this.root.dispatchEvent(new CustomEvent('hub-opened', { bubbles: true }));
    if (this.autoplay && first) { this.autoplay = false; this.play(); }
  }

  onProgress(m) {
    const k = this.info.arms.length, nItems = this.info.items.length, nTeachers = this.info.teachers.length;
    m.policies.forEach((p, i) => {
      const d = this.data[i];
      const rows = p.rows;
      for (let r = 0; r < rows.discounted_return.length; r++) {
        d.t.push(p.from + r);
        d.reward.push(rows.discounted_return[r]);
        d.entropy.push(rows.belief_entropy[r]);
        for (let a = 0; a < k; a++) d.best[a].push(rows.arm_best_probability[r * k + a]);
        for (let m = 0; m < nTeachers; m++) d.trueBeta[m].push(rows.true_beta_probability[r * nTeachers + m]);
        for (let j = 0; j < nItems; j++) {
          const mean = rows.mean_utility[r * nItems + j], sd = rows.utility_sd[r * nItems + j];
          d.items[j].mean.push(mean); d.items[j].hi.push(mean + sd); d.items[j].lo.push(mean - sd);
        }
        const code = rows.code[r];
        if (code >= k) { d.nQueries++; d.asked[code - k]++; }
        d.queries.push(d.nQueries);
        d.asked.forEach((count, m2) => d.teachers[m2].push(count));
      }
      d.insight = p.insight ?? d.insight;
      if (i === 0) { d.events.push(...p.events); this.appendLog(p.events); }
    });
    if (m.done) {
      this.setPlaying(false);
      // Said once every figure shows the last step: what the status says is what the page shows.
      this.redraw(true, { chunked: true, then: () => this.status(`Done: ${m.t} steps.`) });
    } else if (m.policies[0].from === 0) this.redraw(true, { chunked: this.playing });   // the rows of t = 0: now
    else if (!this.config.turbo || !this.playing) this.scheduleDraw(!this.playing);
    else this.status(`Playing (turbo): step ${m.t} of ${this.info.steps}...`);
  }

  onSeed(m) {
    m.returns.forEach((r, i) => this.seedRuns[i].push(r));
    this.drawSeeds();
    if (m.k >= m.seeds) {
      this.setPlaying(false);
      this.status(`Done: ${m.seeds} seeds (${this.config.seed} to ${this.config.seed + m.seeds - 1}), ${this.info.steps} steps each.`);
    } else {
      this.status(`Seed ${m.k} of ${m.seeds} done...`);
    }
  }

  appendLog(events) {
    const log = this.part('log');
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

  // ---- figures ------------------------------------------------------------

  setUpFigures() {
    for (const f of Object.values(this.figures)) f.destroy();
    const info = this.info, labels = this.labels;
    const policyLine = (label, i) => ({ label, stroke: POLICY_COLORS[i === labels.length - 1 ? POLICY_COLORS.length - 1 : i], width: 2, dash: label === 'oracle' ? [6, 4] : undefined });
    const fig = (key, spec) => new Figure(this.root.querySelector(`[data-plot="${key}"]`), { ...spec, onCursor: (t) => this.showStep(t) });
    const itemColor = (j) => SERIES_COLORS[(j + 3) % SERIES_COLORS.length];
    const learners = labels.slice(0, -1);
    this.figures = {
      reward: fig('reward', { series: labels.map(policyLine), yLabel: 'return' }),
      regret: fig('regret', { series: learners.map(policyLine), yLabel: 'regret' }),
      best: fig('best', { series: info.arms.map((a, i) => ({ label: a, stroke: SERIES_COLORS[i % SERIES_COLORS.length], width: 2 })), yLabel: 'P(best)' }),
      entropy: fig('entropy', { series: learners.map(policyLine), yLabel: 'nats' }),
      items: fig('items', {
        series: info.items.flatMap((item, j) => [{ label: item, stroke: itemColor(j), width: 2 },
          { label: `${item} +sd`, stroke: itemColor(j), width: 0, points: { show: false } },
          { label: `${item} -sd`, stroke: itemColor(j), width: 0, points: { show: false } },
          { label: `${item} true`, stroke: itemColor(j), width: 1, dash: [4, 4] }]),
        bands: info.items.map((_, j) => ({ series: [2 + 4 * j, 3 + 4 * j], fill: `${itemColor(j)}33` })),
        legend: false, yLabel: 'utility',
      }),
      teachers: fig('teachers', { series: info.teachers.map((name, m) => ({ label: name, stroke: SERIES_COLORS[(m + 5) % SERIES_COLORS.length], width: 2 })), yLabel: 'queries' }),
      rationality: fig('rationality', { series: this.hiddenTeachers().map((m) => ({ label: `${info.teachers[m]} (true \u03b2 ${info.truth.betas[m]})`, stroke: SERIES_COLORS[(m + 5) % SERIES_COLORS.length], width: 2 })),
        yLabel: 'P(true \u03b2)' }),
      seeds: fig('seeds', {
        series: labels.flatMap((l, i) => [{ ...policyLine(l, i), points: { show: false } }, { label: `${l} lo`, stroke: policyLine(l, i).stroke, width: 0, points: { show: false } },
          { label: `${l} hi`, stroke: policyLine(l, i).stroke, width: 0, points: { show: false } }]),
        bands: labels.map((l, i) => ({ series: [3 + 3 * i, 2 + 3 * i], fill: `${policyLine(l, i).stroke}2a` })),
        yLabel: 'mean return', legend: true, legendHide: labels.flatMap((_, i) => [3 * i + 1, 3 * i + 2]),
      }),
    };
    const caption = (key, text) => { this.root.querySelector(`[data-plot="${key}"] [data-role=caption]`).innerHTML = text; };
    const first = escapeHtml(labels[0]);
    caption('items', `Posterior mean utility of each item under ${first}'s belief, +-1 sd (dashed: the truth): ${info.items.map((it, j) => `<span style="color:${itemColor(j)}">&#9632; ${escapeHtml(it)}</span>`).join(' ')}`);
    caption('teachers', `Queries ${first} sent to each teacher so far`);
    caption('best', `Probability that each arm is best, under ${first}'s belief`);
    caption('rationality', `Posterior probability of each teacher's true rationality under ${first}'s belief: ${this.hiddenTeachers().map((m) =>
      `${escapeHtml(info.teachers[m])}, true &beta; ${info.truth.betas[m]} among ${info.beta_candidates[m].join(', ')}`).join('; ') || 'every teacher\'s &beta; is known'}`);
    this.part('planner-title').textContent = `Inside ${labels[0]}`;
  }

  scheduleDraw(withTables = false) {
    this.tablesDue ||= withTables;
    if (this.drawPending) return;
    this.drawPending = true;
    const wait = Math.max(0, DRAW_MS - (performance.now() - (this.lastDraw ?? 0)));
    setTimeout(() => requestAnimationFrame(() => this.redraw(false, { chunked: this.playing })), wait);
  }

  // Draws every figure, the scoreboard and the planner view. With `chunked`
  // (while playing, and the last frame of a run) the figures are drawn a few
  // per animation frame, then `then` runs: on a machine whose cores the
  // worker keeps busy, a frame that repaints every canvas at once spent up
  // to 40 ms waiting for the compositor (Chromium's trace: "Commit"), a long
  // task that delays input.
  redraw(withTables = false, { chunked = false, then = null } = {}) {
    this.lastDraw = performance.now();
    this.drawPending = false;
    const steps = this.drawSteps();
    const finish = () => {
      if (withTables || this.tablesDue) { for (const f of Object.values(this.figures)) f.refreshTable(); this.tablesDue = false; }
      then?.();
    };
    // Runs steps [k, end) as one task, timed and counted; the last task finishes.
    const task = (k, end) => {
      const start = performance.now();
      for (let i = k; i < end; ++i) steps[i]();
      if (end === steps.length) finish();
      this.timings.draw = Math.max(this.timings.draw, performance.now() - start);
      if (chunked || this.playing) { ++this.work.tasksWhilePlaying; this.work.mostStepsPerTask = Math.max(this.work.mostStepsPerTask, end - k); }
    };
    if (!chunked) { task(0, steps.length); return; }
    const run = (k) => {
      const end = Math.min(k + DRAW_CHUNK, steps.length);
      task(k, end);
      if (end < steps.length) requestAnimationFrame(() => run(end));   // the next frame: each frame paints and commits only a few canvases
    };
    run(0);
  }

  // The pieces of one frame, in order, each reading the data as it is when it runs.
  drawSteps() {
    const now = () => {   // the frame's quantities, from the data as it is now
      const d0 = this.data[0], x = d0.t, last = x.length - 1;
      return { d0, x, last, at: (arr) => arr[this.cursor ?? last], tShown: this.cursor ?? x[last] ?? 0,
        learners: this.data.slice(0, -1), oracle: this.data.at(-1) };
    };
    const labels = this.labels;
    const list = (names, values) => names.map((n, i) => `${n} ${fmt(values[i])}`).join(', ');
    return [
      () => {
        const { x, at, tShown } = now();
        this.figures.reward.setData([x, ...this.data.map((d) => d.reward)], { summary: `At t = ${tShown}: ${list(labels, this.data.map((d) => at(d.reward)))}.` });
      },
      () => {
        const { x, at, tShown, learners, oracle } = now();
        const regret = learners.map((d) => d.reward.map((r, i) => oracle.reward[i] - r));
        this.figures.regret.setData([x, ...regret], { summary: `Regret at t = ${tShown}: ${list(labels.slice(0, -1), regret.map(at))}.` });
      },
      () => {
        const { d0, x, at, tShown } = now();
        this.figures.best.setData([x, ...d0.best], { summary: `At t = ${tShown}, P(best): ${list(this.info.arms, d0.best.map(at))} (truly best: ${this.info.arms[this.info.truth.best_arm] ?? '?'}).` });
      },
      () => {
        const { x, at, tShown, learners } = now();
        this.figures.entropy.setData([x, ...learners.map((d) => d.entropy)], { summary: `Entropy at t = ${tShown}: ${list(labels.slice(0, -1), learners.map((d) => at(d.entropy)))} nats.` });
      },
      () => {
        const { d0, x, at, tShown } = now();
        const truth = this.info.truth.utility;
        this.figures.items.setData([x, ...d0.items.flatMap((it, j) => [it.mean, it.hi, it.lo, x.map(() => truth[j])])], {
          summary: `At t = ${tShown}, posterior means: ${this.info.items.map((it, j) => `${it} ${fmt(at(d0.items[j].mean))} (true ${truth[j]})`).join(', ')}.`,
          tableColumns: this.info.items.flatMap((_, j) => [4 * j, 4 * j + 3]),
        });
      },
      () => {
        const { d0, x, at, tShown } = now();
        this.figures.teachers.setData([x, ...d0.teachers], { summary: `Queries by t = ${tShown}: ${list(this.info.teachers, d0.teachers.map(at))}.` });
      },
      () => {
        const { d0, x, at, tShown } = now();
        const shown = this.hiddenTeachers();
        this.figures.rationality.setData([x, ...shown.map((m) => d0.trueBeta[m])], {
          summary: `At t = ${tShown}, P(true \u03b2): ${list(shown.map((m) => this.info.teachers[m]), shown.map((m) => at(d0.trueBeta[m])))}.` });
      },
      () => {
        const { d0, x, last } = now();
        this.drawScoreboard();
        if (this.cursor === null) this.showInsight(d0.insight, x[last]);
        const scrub = this.part('scrub');
        scrub.max = String(Math.max(0, last));
        if (this.cursor === null) scrub.value = scrub.max;
        for (const f of Object.values(this.figures)) f.setCursor(this.cursor);
      },
    ];
  }

  drawScoreboard() {
    const body = this.part('scoreboard').tBodies[0];
    const seeds = this.seedRuns?.[0]?.length ? this.seedStats : null;
    body.replaceChildren(...this.labels.map((label, i) => {
      const d = this.data[i];
      const idx = this.cursor ?? d.t.length - 1;
      const row = document.createElement('tr');
      row.dataset.policy = label;
      const color = POLICY_COLORS[i === this.labels.length - 1 ? POLICY_COLORS.length - 1 : i];
      const value = seeds ? `${seeds[i].mean.at(-1).toFixed(3)} +- ${(seeds[i].hi.at(-1) - seeds[i].mean.at(-1)).toFixed(3)}` : (d.reward[idx] ?? 0).toFixed(3);
      row.innerHTML = `<th scope="row"><span style="color:${color}" aria-hidden="true">&#9632;</span> ${escapeHtml(label)}</th><td class="num">${seeds ? `${this.seedRuns[0].length} seeds` : d.t[idx] ?? 0}</td>` +
        `<td class="num" data-testid="return">${value}</td><td class="num">${seeds ? '' : d.queries[idx] ?? 0}</td>`;
      return row;
    }));
  }

  drawSeeds() {
    const n = this.seedRuns[0].length;
    this.seedStats = this.seedRuns.map((runs) => meanBands(runs));
    const x = [...this.seedStats[0].mean.keys()];
    const last = x.length - 1;
    this.figures.seeds.setData([x, ...this.seedStats.flatMap((s) => [s.mean, s.lo, s.hi])], {
      summary: `Mean discounted return over ${n} seeds at t = ${last}: ${this.labels.map((l, i) => `${l} ${fmt(this.seedStats[i].mean[last])} (95% CI ${fmt(this.seedStats[i].lo[last])} to ${fmt(this.seedStats[i].hi[last])})`).join(', ')}.`,
      tableColumns: this.labels.map((_, i) => 3 * i),
    });
    this.figures.seeds.refreshTable();
    this.drawScoreboard();
  }

  // Scrubbing: show step t (null: follow the newest) in every plot, the scoreboard, the log and the planner view.
  showStep(t) {
    if (!this.data) return;
    const last = this.data[0].t.length - 1;
    if (t !== null && this.playing) this.play();   // scrubbing pauses
    this.cursor = t === null || t >= last ? null : Math.max(0, t);
    this.part('scrub-value').textContent = this.cursor === null ? 'live' : `t = ${this.cursor}`;
    this.part('scrub').value = String(this.cursor ?? last);
    for (const li of this.all('[data-role=log] li')) li.classList.toggle('hx-current', Number(li.dataset.t) === this.cursor);
    if (this.cursor !== null) this.channel.send({ type: 'insight', t: Math.max(1, this.cursor) });
    if (last >= 0) this.redraw(false, { chunked: this.playing });   // Play shows the newest step: in chunks, like every frame while playing
  }

  showInsight(insight, t) {
    this.part('insight-summary').textContent = insight ? `At step ${t}, ${this.labels[0]} ${insight.summary}.` : '';
    this.part('insight').tBodies[0].replaceChildren(...(insight?.actions ?? []).slice().sort((a, b) => (b.visits ?? 0) - (a.visits ?? 0)).map((a) => {
      const row = document.createElement('tr');
      row.innerHTML = `<td>${escapeHtml(a.action_name)}</td><td class="num">${a.value.toFixed(3)}</td><td class="num">${a.visits ?? ''}</td>`;
      return row;
    }));
    this.part('insight-path').textContent = insight?.best_path?.length ? `Most visited path: ${insight.best_path.map((p) => p.action_name).join(' -> ')}` : '';
  }

  // ---- sharing and export -----------------------------------------------------

  meta() {
    return { hublab_version: this.version, seed: this.config.seed, config: { ...this.episodeConfig(), speed: this.config.speed, mode: this.config.mode }, url: this.shareUrl() };
  }

  shareUrl() { return `${this.baseUrl}index.html?${this.query()}`; }

  async exportRun(format) {
    if (!this.info) return;
    const reply = await this.request('export', 'export', { format });
    const [ext, type] = EXPORT_TYPES[format];
    const name = `hublab-${this.info.scenario.name}-task${this.info.task}-seed${this.config.seed}-t${this.data[0].t.at(-1)}.${ext}`;
    download(name, exportText(format, reply.files, this.meta()), type);
    this.status(`Exported ${name}.`);
  }

  embedCode() {
    const title = `hublab explorer: ${this.labels.slice(0, -1).join(' vs ')} on ${this.info?.scenario.name ?? this.config.scenario}`;
    const config = { ...this.config, hide: this.config.hide, autoplay: false };
    const v = encodeURIComponent(this.version);
    return `<script type="module" src="${this.baseUrl}hub-explorer.js?v=${v}"></script>\n` +
      `<hub-explorer${toAttributes(config)} version="${escapeHtml(this.version)}" label="${escapeHtml(title)}"></hub-explorer>\n\n` +
      `<!-- where scripts are not allowed: -->\n<iframe src="${escapeHtml(`${this.baseUrl}embed.html?${this.query()}&v=${v}`)}" title="${escapeHtml(title)}" style="width:100%;border:0" loading="lazy"></iframe>`;
  }

  showEmbedCode() {
    const area = this.part('embed-code');
    area.hidden = false;
    area.value = this.embedCode();
    area.select();
    this.copy(area.value, 'Embed code copied (it pins this version).');
  }

  async copy(text, done) {
    try {
      await navigator.clipboard.writeText(text);
      this.status(done);
    } catch {
      this.status('Copy it from the box (the browser did not allow the clipboard).');
    }
  }

  // The C++ heap in use in the worker (the tests check it stays flat).
  heapBytes() { return this.request('heap', 'heap').then((m) => m.bytes); }

  destroy() {
    for (const f of Object.values(this.figures)) f.destroy();
    this.channel.close();
  }
}
