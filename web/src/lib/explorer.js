// One explorer view, the coordinator of its pieces: the markup (view.js), the
// controls (controls.js), the policy picker (options.js), the episode store
// (episode_store.js), one figure per plot module (plots/, drawn through
// figure.js), the panels (panels.js: scoreboard, planner view, log), the
// scenario editor (editor.js), and the shared worker that runs the core
// (client.js). The page (app.js), the <hub-explorer> widget and embed.html all
// mount this.
//
// mountExplorer(root, config, options) -> Explorer
//   config:  from params.js (readQuery or readAttributes)
//   options: {client, problems (params.js's notes, shown once), onConfigChange(config) (the page writes its URL),
//             title (names the view for screen readers), baseUrl (where the static files live, for embed code),
//             probe (probe.js: what the view reports of its own work; default: nothing),
//             onFailure(message) (the WebAssembly module or its worker failed before the view could start: the
//             host shows its static fallback; the view has said it in its notice and status already),
//             explainFirstVisit (open "What am I looking at?" on a browser's first visit, until it is closed once: the page's choice),
//             pauseUnseen (a run playing pauses while the view is off screen or its tab hidden, and plays on when seen
//             again: the widget's and the iframe's choice, not the page's, where a long run in a background tab is wanted)}
// destroy() removes everything the view added outside its root (listeners on
// the window) and frees its episodes in the worker.
import { sharedClient } from './client.js';
import { viewHtml } from './view.js';
import { Figure } from './figure.js';
import { MAX_POLICIES, MAX_SEED, PARAMS, PLOTS, toQuery, toAttributes } from './params.js';
import { EPISODE_PLOTS, PLOT_NEEDS, SEEDS_PLOT } from './plots/index.js';
import { createEpisodeStore, storedSeries, teacherLabel } from './episode_store.js';
import { ScenarioEditor, namedField } from './editor.js';
import { renderPolicyPicker } from './options.js';
import { Controls } from './controls.js';
import { appendLog, renderInsight, renderItemBeliefs, renderScoreboard, renderTeachers } from './panels.js';
import { exportText, seedsExportText, download, EXPORT_TYPES } from './export.js';
import { busyMark, clearBusy, readBusy } from './busy.js';
import { escapeHtml } from './format.js';
import { NO_PROBE } from './probe.js';

const ABOUT_SEEN = 'hublab:about-seen';   // localStorage: the first-visit explanation was closed once
export const DRAW_CHUNK = 2;   // figures drawn per task while playing (redraw's chunked mode)
const SEEDS_MEMORY_BYTES = 512 * 2 ** 20;   // the many-seeds mode's curves, in the page, the worker and the module's copy
const DRAW_MS = 100;           // at most one frame per DRAW_MS: nobody sees 60 redraws a second of five plots
const KEPT_SERIES = storedSeries([...PLOT_NEEDS, 'discounted_return', 'beta_mean', 'true_beta_probability', 'item_marginals']);   // the plots', the panels' and the store's own

export async function mountExplorer(root, config, options = {}) {
  const view = new Explorer(root, config, options);
  await view.start();
  return view;
}

export class Explorer {
  constructor(root, config, { client = sharedClient(), problems = [], onConfigChange = null, title = 'hublab explorer', baseUrl = null, probe = NO_PROBE,
    pauseUnseen = false, explainFirstVisit = false, onFailure = null } = {}) {
    this.root = root;
    this.config = { ...config };
    this.client = client;
    this.problems = problems;
    this.onConfigChange = onConfigChange;
    this.baseUrl = baseUrl ?? new URL('../', import.meta.url).href;
    this.probe = probe;
    this.lifetime = new AbortController();   // every listener outside the root goes with it
    this.custom = null;          // a scenario object, when not a preset
    this.info = null;            // the open episodes' facts (the core's info)
    this.labels = [];            // the policies running, the oracle last
    this.focus = 0;              // the index in labels of the policy the belief plots, teachers panel, planner view and log follow
    this.specs = [];             // config.policies parsed by the core: [{name, options, text}]
    this.pendingSpecs = null;    // the same with a policy's options changed, until the episodes of open #pendingSeq open
    this.pendingSeq = 0;
    this.openSeq = 0;            // the number of the last open sent (the worker's answers echo it)
    this.answeredSeq = 0;        // the number of the last open answered (opened or error)
    this.playWhenOpen = false;   // Play was pressed while an open was on its way
    this.store = null;           // the episodes' series (episode_store.js)
    this.figures = {};           // plot key -> Figure
    this.zoom = null;            // the x range every plot shows (a drag on one of them), or null: all of t
    this.playing = false;
    this.cursor = null;          // the step shown (null: the newest)
    this.seedRuns = null;        // many-seeds mode: per policy, the return curves of the seeds done
    this.seedJob = 0;            // the number of the last many-seeds job sent (its 'seed' messages echo it)
    this.pending = {};           // reply type -> [resolve], answered in order
    this.draw = { pending: false, last: 0, tablesDue: false, timer: 0, frame: 0 };   // the next frame's timer and animation frame
    this.destroyed = false;
    this.onScreen = true;        // (pauseUnseen) the view intersects the viewport
    this.pausedUnseen = false;   // (pauseUnseen) a run paused because nobody could see it: it plays on when seen
    this.onFailure = onFailure;
    root.classList.add('hx');
    root.innerHTML = viewHtml({ title });
    this.controls = new Controls(root, this, this.lifetime.signal);
    this.channel = client.connect((m) => this.onMessage(m));
    if (pauseUnseen) this.watchSeen();
    this.explainOnce(explainFirstVisit);
  }

  // The explanation opens by itself on a first visit; closing it (or "Got it") is remembered in localStorage.
  explainOnce(firstVisit) {
    const about = this.part('about');
    const seen = () => { try { return localStorage.getItem(ABOUT_SEEN) === '1'; } catch { return true; } };
    if (firstVisit && !seen()) about.open = true;
    const remember = () => { try { localStorage.setItem(ABOUT_SEEN, '1'); } catch { /* private mode: shown again next time */ } };
    about.addEventListener('toggle', () => { if (!about.open) remember(); });
    // At once, not on the toggle event, which comes a task later: a reload right after "Got it" would lose it.
    this.part('about-done').addEventListener('click', () => { about.open = false; remember(); });
  }

  // Off screen or in a hidden tab nobody sees a run play: it pauses (the
  // worker's cores go back to the page) and plays on when seen again.
  watchSeen() {
    this.seenObserver = new IntersectionObserver((entries) => { this.onScreen = entries.at(-1).isIntersecting; this.seenChanged(); });
    this.seenObserver.observe(this.root);
    document.addEventListener('visibilitychange', () => this.seenChanged(), { signal: this.lifetime.signal });
  }

  seen() { return this.onScreen && document.visibilityState !== 'hidden'; }

  seenChanged() {
    const seen = this.seen();
    if (!seen && this.playing && this.config.mode !== 'seeds') {
      this.play();   // pauses
      this.pausedUnseen = true;
      this.status(`Paused at step ${this.store.x.at(-1)} while out of view; it plays on when seen again.`);
    } else if (seen && this.pausedUnseen) {
      this.pausedUnseen = false;
      if (!this.playing) this.play();
    }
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
    this.editor = new ScenarioEditor({ json: this.part('json'), check: this.part('json-check'), apply: this.part('apply'), form: this.part('form') }, {
      check: (text) => this.checkScenario(text),
      apply: (scenario, task) => this.applyScenario(scenario, task),
    });
    // Printing shows every data table (print CSS opens them): fill them first.
    let closed = [];
    const signal = this.lifetime.signal;
    addEventListener('beforeprint', () => {
      closed = Object.values(this.figures).map((f) => f.tableEl).filter((d) => d && !d.open);
      for (const f of Object.values(this.figures)) f.fillTable();
      for (const d of closed) d.open = true;
    }, { signal });
    addEventListener('afterprint', () => { for (const d of closed) d.open = false; closed = []; }, { signal });
    const ready = await this.client.ready();
    this.version = ready.version;
    this.simd = ready.simd;   // which module the worker loaded: with wasm SIMD or the fallback without
    this.presets = ready.presets;
    this.schemas = ready.policies;
    await this.resolveScenario();
    await this.parsePolicies();
    this.controls.fill(this.config, this.presets, this.custom);
    this.renderPolicies();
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

  // config.policies as the core parses them; one that does not parse is left out, and said.
  async parsePolicies(policies = this.config.policies) {
    const { specs } = await this.request('parse', 'parsed', { specs: policies });
    const known = this.schemas.map((p) => p.name).filter((n) => n !== 'oracle');
    this.specs = specs.filter((s, i) => {
      if (!s.ok) this.problems.push(`policies: "${policies[i]}" left out (${s.message})`);
      else if (!known.includes(s.name)) this.problems.push(`policies: "${policies[i]}" left out (no policy of that name; known: ${known.join(', ')})`);
      return s.ok && known.includes(s.name);
    });
    if (!this.specs.length) {
      const fallback = PARAMS.policies[1];
      this.problems.push(`policies: none left; using ${fallback.join(';')}`);
      return this.parsePolicies(fallback);
    }
    this.config.policies = this.specs.map((s) => s.text);
  }

  scenarioValue() { return this.custom ?? this.config.scenario; }

  applyVisibility() {
    const hidden = new Set(this.config.hide);
    if (!this.config.controls) for (const p of ['scenario', 'task', 'editor', 'policies', 'focus', 'seed', 'steps', 'speed', 'mode', 'export', 'share']) hidden.add(p);
    for (const el of this.all('[data-part]')) el.hidden = hidden.has(el.dataset.part);
    const plots = new Set(this.config.plots.length ? this.config.plots : PLOTS);
    const seeds = this.config.mode === 'seeds';
    for (const plot of EPISODE_PLOTS) {
      const el = this.root.querySelector(`[data-plot="${plot.key}"]`);
      el.hidden = !plots.has(plot.key) || seeds || (plot.shown && (!this.info || !plot.shown(this.viewFacts())));
    }
    this.part('seeds').closest('label').hidden = !seeds;
    // Many seeds have one plot; the step-by-step parts belong to a single episode.
    // Following one of one policy is no choice: the control shows with two or more.
    if (this.labels.length <= 2) this.root.querySelector('[data-part=focus]').hidden = true;
    for (const part of ['planner', 'log', 'scrub', 'teachers', 'beliefs', 'focus']) if (seeds) this.root.querySelector(`[data-part=${part}]`).hidden = true;
    this.part('step').disabled = seeds;
    this.root.querySelector(`[data-plot="${SEEDS_PLOT.key}"]`).hidden = !seeds;
    this.root.classList.toggle('hx-no-controls', !this.config.controls);
  }

  // One checkbox per policy (the oracle always runs), and an options form per chosen one.
  renderPolicies() {
    renderPolicyPicker(this.part('policies'), {
      schemas: this.schemas,
      chosen: this.specs,
      teachers: this.info ? this.info.teachers.map((name, m) => ({ name, label: teacherLabel(this.info, m) })) : [],
      onToggle: (names) => {
        if (names.length === 0 || names.length > MAX_POLICIES) {
          this.status(`Pick 1 to ${MAX_POLICIES} policies.`, true);
          return false;
        }
        // The user's order: the policies kept as they were, a newly ticked one last.
        const kept = this.currentSpecs().filter((s) => names.includes(s.name));
        const chosen = [...kept, ...names.filter((n) => !kept.some((s) => s.name === n)).map((n) => ({ ok: true, name: n, options: [], text: n }))];
        if (this.focus > 0 && !names.includes(this.labels[this.focus]?.split(':')[0])) this.config.focus = '';   // the followed one was unticked: follow the first
        if (this.pendingSpecs) this.pendingSpecs = chosen;
        else { this.specs = chosen; this.config.policies = chosen.map((s) => s.text); }
        this.renderPolicies();
        this.restart();
        return true;
      },
      // The worker writes the specification with the core as it opens the episodes (worker.js);
      // the configuration and the URL take it when they open.
      onOptions: (spec) => {
        this.pendingSpecs = this.currentSpecs().map((s) => (s.name === spec.name ? { ok: true, ...spec, text: null } : s));
        this.restart();
      },
    });
  }

  // The policies as chosen: with an options change that has not opened yet, that one.
  currentSpecs() { return this.pendingSpecs ?? this.specs; }

  // What becomes of a key pressed in the view (or, for the page's one view, on the page).
  shortcut(e) { this.controls.shortcut(e); }

  // What is under way, remembered across a reload (busy.js).
  mark(what) { this.unmark(); this.busyKey = this.query(); busyMark(this.busyKey, what); }
  unmark() { if (this.busyKey !== undefined) clearBusy(this.busyKey); this.busyKey = undefined; }

  stepsPerSecond() { return this.config.speed === 'max' ? Infinity : Number(this.config.speed); }

  query() { return toQuery(this.config); }

  changed() { this.onConfigChange?.(this.config); }

  // A setting changed (controls.js): the value is in config; some need a new run, some not.
  setConfig(key, value, { restart = true } = {}) {
    this.config[key] = value;
    if (key === 'mode') this.applyVisibility();
    if (key === 'speed') this.channel.send({ type: 'speed', stepsPerSecond: this.stepsPerSecond() });
    if (restart) this.restart();
    else this.changed();
  }

  choosePreset(name) {
    this.custom = null;
    Object.assign(this.config, { scenario: name, 'scenario-json': '', 'scenario-url': '', task: '' });
    this.restart();
  }

  reseed() {
    this.config.seed = Math.floor(Math.random() * 1e9);
    this.part('seed').value = this.config.seed;
    this.restart();
  }

  // ---- episodes -------------------------------------------------------------

  episodeConfig() {
    return { scenario: this.scenarioValue(), task: this.config.task, seed: this.config.seed, steps: this.config.steps, policies: this.config.policies };
  }

  open() {
    this.mark('open');
    this.status('Opening the episodes...');
    // A policy whose options changed goes as {name, options}: the worker writes its specification.
    const policies = this.currentSpecs().map((s) => s.text ?? { name: s.name, options: s.options });
    this.openSeq += 1;
    if (this.pendingSpecs) this.pendingSeq = this.openSeq;
    this.channel.send({ type: 'open', seq: this.openSeq, config: { ...this.episodeConfig(), policies, series: KEPT_SERIES } });
  }

  // An open is on its way: a reply to an earlier one may have arrived, but a
  // Play now would run episodes the next reply replaces.
  opening() { return this.answeredSeq !== this.openSeq; }

  restart() {
    this.setPlaying(false);
    this.pausedUnseen = false;   // a new configuration waits for Play
    if (!this.pendingSpecs) this.changed();   // else once the episodes open, with the specifications written
    this.open();
  }

  // {ok, facts} or {ok: false, field, reason, message}, from the core.
  checkScenario(text) { return this.request('check', 'checked', { scenario: text }).then((m) => m.result); }

  // A scenario from the editor replaces the current one only if it checks:
  // otherwise its error shows and the last good episodes stay.
  // task: the world to run (the editor's form made the running world a named task), else the one in use.
  async applyScenario(scenario, task) {
    const result = await this.checkScenario(JSON.stringify(scenario));
    if (!result.ok) {
      this.status(`The scenario was not applied: ${namedField(result.field, scenario)}: ${result.reason}`, true);
      return;
    }
    if (task !== undefined) this.config.task = task;
    this.custom = scenario;
    this.config['scenario-json'] = JSON.stringify(scenario);
    this.config['scenario-url'] = '';
    this.config.scenario = scenario.name ?? 'custom';
    this.controls.fill(this.config, this.presets, this.custom);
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
    if (this.opening()) { this.playWhenOpen = true; return; }   // Play acts on the newest configuration: once its episodes open
    if (this.playing) {
      this.setPlaying(false);
      this.channel.send({ type: 'pause' });
      if (this.config.mode === 'seeds') {   // the worker ends the job: the seeds done stay, to look at and export
        this.seedJob += 1;
        this.status(`Stopped after ${this.seedRuns?.[0]?.length ?? 0} of ${this.config.seeds} seeds; Play runs them again from seed ${this.config.seed}.`);
        return;
      }
      this.status(`Paused at step ${this.store.x.at(-1)}.`);
      this.redraw(true);
      return;
    }
    if (this.config.mode === 'seeds') {
      // Every seed's return curve is kept for the bands and the export, here and in the worker (and copied
      // into the module for each band): refuse what a tab cannot hold, before anything runs.
      const bytes = 3 * 8 * this.config.seeds * (this.config.steps + 1) * this.labels.length;
      if (bytes > SEEDS_MEMORY_BYTES) {
        this.status(`seeds, steps: ${this.config.seeds} seeds x ${this.config.steps} steps x ${this.labels.length} policies would keep ` +
          `${Math.round(bytes / 2 ** 20)} MiB of return curves (at most ${SEEDS_MEMORY_BYTES / 2 ** 20} MiB): choose fewer seeds or steps.`, true);
        return;
      }
    }
    this.setPlaying(true);
    this.showStep(null);
    if (this.config.mode === 'seeds') {
      this.seedRuns = this.labels.map(() => []);
      this.seedStats = null;
      this.seedJob += 1;
      this.channel.send({ type: 'seeds', job: this.seedJob, config: this.episodeConfig(), seeds: this.config.seeds });
      this.status(`Running ${this.config.seeds} seeds...`);
      return;
    }
    this.channel.send({ type: 'run', stepsPerSecond: this.stepsPerSecond() });
    this.status(this.config.turbo ? 'Playing (turbo: the plots appear at the end)...' : 'Playing...');
  }

  step() {
    if (!this.info || this.opening() || this.config.mode === 'seeds') return;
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
    if (m.type === 'error' && !this.version && (m.field === 'module' || m.field === 'worker')) { this.failed(m.message); return; }
    switch (m.type) {
      case 'opened': this.onOpened(m); break;
      case 'progress': {
        const start = performance.now();
        this.onProgress(m);
        this.probe.progressHandled(performance.now() - start);
        break;
      }
      case 'seed': this.onSeed(m); break;
      case 'insight': this.showInsight(m.insights[this.focus], m.t); break;
      case 'scenario': this.editor.show(m.scenario, this.info?.task ?? '', this.info?.truth); break;
      case 'policies': this.schemas = m.policies; this.renderPolicies(); break;
      case 'cancelled':
        this.open();
        this.notice('Cancelled: the computation was stopped (the worker restarted) and the configuration reopened.');
        break;
      case 'error': {
        if (m.seq !== undefined && m.seq === this.pendingSeq) this.pendingSpecs = null;   // that change failed: the last good configuration stays
        if (m.seq !== undefined) this.answeredSeq = m.seq;
        // The error of an older open, with a newer one on its way: the newer one's busy mark, its pending
        // Play and the status line are the newer one's to settle.
        if (m.seq !== undefined && m.seq !== this.openSeq) break;
        this.unmark();
        this.setPlaying(false);
        this.playWhenOpen = false;
        this.status(m.message, true);
        // Nothing on screen yet (the first open failed): say it at the top, where the eye is.
        if (!this.info && m.seq !== undefined) this.notice(`Nothing is running: ${m.message}. Change the setting named there, or pick another preset.`);
        break;
      }
      default: break;
    }
  }

  // What the plots' specs and captions read: the episodes' facts and the policies.
  viewFacts() { return { info: this.info, labels: this.labels, focus: this.focus }; }

  // The policy the views follow: config.focus names it (as in config.policies, or the first policy
  // of the same name, e.g. after its options changed); none named, or gone, is the first.
  focusIndex() {
    const named = this.config.focus;
    if (!named) return 0;
    const policies = this.labels.slice(0, -1);
    const exact = policies.indexOf(named);
    const byName = policies.findIndex((l) => l.split(':')[0] === named.split(':')[0]);
    if (exact >= 0 || byName >= 0) return exact >= 0 ? exact : byName;
    const said = this.part('notice').hidden ? '' : this.part('notice').textContent;
    this.notice(`${said ? `${said} ` : ''}focus: no policy "${named}" is running (${policies.join(', ')}); the views follow ${policies[0]}.`);
    this.config.focus = '';
    return 0;
  }

  // The user picked the policy the views follow: the figures, the teachers panel, the log and the planner view switch now.
  setFocus(index) {
    if (index === this.focus || !this.store) return;
    this.focus = index;
    this.config.focus = index === 0 ? '' : this.labels[index];
    this.changed();
    this.setUpFigures();
    this.applyVisibility();
    this.rebuildLog();
    this.showStep(this.cursor);
  }

  rebuildLog() {
    this.part('log').replaceChildren();
    appendLog(this.part('log'), this.store.policy(this.focus).events);
    for (const li of this.all('[data-role=log] li')) li.classList.toggle('hx-current', Number(li.dataset.t) === this.cursor);
  }

  onOpened(m) {
    this.answeredSeq = m.seq;
    const stale = this.opening();   // a newer configuration is on its way: its busy mark stays
    if (!stale) this.unmark();
    this.info = m.info;
    this.labels = m.labels;
    const optionsChanged = this.pendingSpecs && m.seq === this.pendingSeq;
    if (optionsChanged) {   // the specifications the core wrote are the labels, in order, the oracle last
      this.specs = this.pendingSpecs.map((s, i) => ({ ...s, text: m.labels[i] }));
      this.config.policies = this.specs.map((s) => s.text);
      this.pendingSpecs = null;
      // The same policies in the same places: the one followed stays followed under its new name.
      if (this.focus > 0 && this.focus < m.labels.length - 1) this.config.focus = m.labels[this.focus];
    }
    this.seedRuns = null;
    this.store = createEpisodeStore(this.info, this.labels, KEPT_SERIES);
    this.controls.fillTasks(this.info, this.config);
    this.focus = this.focusIndex();
    if (this.focus > 0) this.config.focus = this.labels[this.focus];   // as the core writes it
    this.controls.fillFocus(this.labels, this.focus);
    if (optionsChanged) this.changed();   // the URL takes the new specifications and the focus together
    // A reset of the same shape keeps its figures (and their canvases): only the data goes.
    const shape = JSON.stringify([this.labels, this.focus, this.info.items, this.info.arms, this.info.teachers, this.info.truth.utility, this.info.beta_candidates, this.info.truth.betas]);
    if (shape !== this.figureShape) { this.figureShape = shape; this.setUpFigures(); }
    if (this.zoom) this.zoomAll(null);   // new episodes start at t = 0: a zoom into the last ones would show nothing
    this.applyVisibility();
    this.part('log').replaceChildren();
    this.showStep(null);
    const source = JSON.stringify(this.scenarioValue());
    const editorSource = `${source} ${this.info.task}`;
    if (editorSource !== this.editorSource) {   // the editor shows the scenario and the world in use
      this.editorSource = editorSource;
      if (this.custom) this.editor.show(this.custom, this.info.task, this.info.truth);
      else this.channel.send({ type: 'scenario', preset: this.config.scenario });
    }
    if (source !== this.policiesFor) {   // option schemas depend on the scenario only
      this.policiesFor = source;
      this.channel.send({ type: 'policies', scenario: this.scenarioValue() });
    }
    if (stale) { this.status('Opening the episodes...'); return; }
    const mode = this.config.mode === 'seeds' ? ` Play runs ${this.config.seeds} seeds (${this.config.seed} on).` : '';
    this.status(`${this.info.scenario.name}, task ${this.info.task}: ${this.info.steps} steps.${mode} Press Play (space) or Step (right arrow).`);
    this.root.dispatchEvent(new CustomEvent('hub-opened', { bubbles: true }));
    if (this.autoplay || this.playWhenOpen) {   // autoplay: set only as the page starts
      this.autoplay = this.playWhenOpen = false;
      if (this.seenObserver && !this.seen()) this.pausedUnseen = true;   // nobody sees it yet: it plays once seen
      else this.play();
    }
  }

  onProgress(m) {
    this.store.append(m.policies);
    appendLog(this.part('log'), m.policies[this.focus].events);
    if (m.done) {
      this.setPlaying(false);
      // Said once every figure shows the last step: what the status says is what the page shows.
      this.redraw(true, { chunked: true, then: () => this.status(`Done: ${m.t} steps.`) });
    } else if (m.policies[0].from === 0) this.redraw(true, { chunked: this.playing });   // the rows of t = 0: now
    else if (!this.config.turbo || !this.playing) this.scheduleDraw(!this.playing);
    else this.status(`Playing (turbo): step ${m.t} of ${this.info.steps}...`);
  }

  onSeed(m) {
    if (m.job !== this.seedJob || !this.seedRuns) return;   // a seed of a job ended since (paused, restarted, reopened)
    m.returns.forEach((r, i) => this.seedRuns[i].push(r));
    this.seedStats = m.bands;
    this.drawSeeds();
    if (m.k >= m.seeds) {
      this.setPlaying(false);
      this.status(`Done: ${m.seeds} seeds (${this.config.seed} to ${this.config.seed + m.seeds - 1}), ${this.info.steps} steps each.`);
    } else {
      this.status(`Seed ${m.k} of ${m.seeds} done...`);
    }
  }

  // The module never loaded (blocked, no WebAssembly or a feature it needs): nothing can run here.
  failed(message) {
    const text = `The explorer could not start: ${message}. It runs hublab compiled to WebAssembly and needs a browser with ` +
      'WebAssembly exceptions (Chromium 95+, Firefox 100+, Safari 15.2+), and the page must be allowed to load its .wasm file.';
    this.status(text, true);
    this.notice(text);
    this.onFailure?.(text);
  }

  // ---- figures ------------------------------------------------------------

  setUpFigures() {
    for (const f of Object.values(this.figures)) f.destroy();
    const facts = this.viewFacts();
    this.figures = {};
    for (const plot of [...EPISODE_PLOTS, SEEDS_PLOT]) {
      const el = this.root.querySelector(`[data-plot="${plot.key}"]`);
      this.figures[plot.key] = new Figure(el, { ...plot.spec(facts), onCursor: (t) => this.showStep(t), onZoom: (range) => this.zoomAll(range) });
      if (plot.caption) el.querySelector('[data-role=caption]').innerHTML = plot.caption(facts);
    }
    // Every number on the scoreboard defined where it is shown, with the names the CLI and the reports use.
    this.part('scoreboard-title').textContent = `Discounted return so far: the sum over steps t of ${this.info.scenario.discount}^t times the step's expected reward ` +
      '(the pulled arm\'s mean utility, or minus the teacher\'s cost), as hublab run and the reports print it; queries: the teachers asked so far.';
    const followed = this.labels[this.focus];
    this.part('planner-title').textContent = `Inside ${followed}`;
    this.part('teachers-title').textContent = `The teachers, and what ${followed} believes about them`;
    this.part('beliefs-title').textContent = `What ${followed} believes about each item's utility: the probability of each level`;
    this.part('log-title').textContent = `What happened (${followed})`;
    if (this.zoom) for (const f of Object.values(this.figures)) f.zoomTo(this.zoom);
  }

  // One x range for every plot (a drag on any of them), kept through updates; null: all of t.
  zoomAll(range) {
    this.zoom = range;
    for (const f of Object.values(this.figures)) f.zoomTo(range);
  }

  scheduleDraw(withTables = false) {
    this.draw.tablesDue ||= withTables;
    if (this.draw.pending) return;
    this.draw.pending = true;
    const wait = Math.max(0, DRAW_MS - (performance.now() - this.draw.last));
    this.draw.timer = setTimeout(() => { this.draw.frame = requestAnimationFrame(() => this.redraw(false, { chunked: this.playing })); }, wait);
  }

  // Draws every figure, the scoreboard and the planner view. With `chunked`
  // (while playing, and the last frame of a run) the figures are drawn a few
  // per animation frame, then `then` runs: on a machine whose cores the
  // worker keeps busy, a frame that repaints every canvas at once spent up
  // to 40 ms waiting for the compositor (Chromium's trace: "Commit"), a long
  // task that delays input.
  redraw(withTables = false, { chunked = false, then = null } = {}) {
    if (this.destroyed) return;
    this.draw.last = performance.now();
    this.draw.pending = false;
    const steps = this.drawSteps();
    const finish = () => {
      if (withTables || this.draw.tablesDue) { for (const f of Object.values(this.figures)) f.refreshTable(); this.draw.tablesDue = false; }
      then?.();
    };
    // Runs steps [k, end) as one task, timed and counted; the last task finishes.
    const task = (k, end) => {
      const start = performance.now();
      for (let i = k; i < end; ++i) steps[i]();
      if (end === steps.length) finish();
      this.probe.drawTask(end - k, performance.now() - start, chunked || this.playing);
    };
    if (!chunked) { task(0, steps.length); return; }
    const run = (k) => {
      const end = Math.min(k + DRAW_CHUNK, steps.length);
      task(k, end);
      if (end < steps.length) this.draw.frame = requestAnimationFrame(() => { if (!this.destroyed) run(end); });   // the next frame: each frame paints and commits only a few canvases
    };
    run(0);
  }

  // The frame the plots render: the store as it is when the step runs, at the step shown.
  frame() {
    const x = this.store.x, last = x.length - 1, idx = this.cursor ?? last;
    return { ...this.viewFacts(), store: this.store, x, at: (arr) => arr[idx], tShown: this.cursor ?? x[last] ?? 0 };
  }

  // The pieces of one frame, in order: each figure, then the scoreboard, planner view and scrubber.
  drawSteps() {
    return [
      ...EPISODE_PLOTS.map((plot) => () => {
        const { data, summary, tableColumns } = plot.render(this.frame());
        this.figures[plot.key].setData(data, { summary, tableColumns });
      }),
      () => {
        const last = this.store.x.length - 1;
        this.drawScoreboard();
        if (this.cursor === null) this.showInsight(this.store.policy(this.focus).insight, this.store.x[last]);
        const scrub = this.part('scrub');
        scrub.max = String(Math.max(0, last));
        if (this.cursor === null) scrub.value = scrub.max;
        for (const f of Object.values(this.figures)) f.setCursor(this.cursor);
      },
    ];
  }

  drawScoreboard() {
    const seeds = this.seedRuns?.[0]?.length ? { runs: this.seedRuns[0].length, stats: this.seedStats } : null;
    renderScoreboard(this.part('scoreboard'), this.store, this.labels, this.cursor, seeds);
    renderTeachers(this.part('teachers'), this.store, this.cursor, this.focus);
    renderItemBeliefs(this.part('beliefs'), this.store, this.cursor, this.focus);
  }

  drawSeeds() {
    const { data, summary, tableColumns } = SEEDS_PLOT.render({ labels: this.labels, stats: this.seedStats, seeds: this.seedRuns[0].length });
    this.figures[SEEDS_PLOT.key].setData(data, { summary, tableColumns });
    this.figures[SEEDS_PLOT.key].refreshTable();
    this.drawScoreboard();
  }

  // Scrubbing: show step t (null: follow the newest) in every plot, the scoreboard, the log and the planner view.
  showStep(t) {
    if (!this.store) return;
    const last = this.store.x.length - 1;
    if (t !== null && this.playing) this.play();   // scrubbing pauses
    this.cursor = t === null || t >= last ? null : Math.max(0, t);
    this.part('scrub-value').textContent = this.cursor === null ? 'live' : `t = ${this.cursor}`;
    this.part('scrub').value = String(this.cursor ?? last);
    for (const li of this.all('[data-role=log] li')) li.classList.toggle('hx-current', Number(li.dataset.t) === this.cursor);
    if (this.cursor !== null) this.channel.send({ type: 'insight', t: Math.max(1, this.cursor) });
    if (last >= 0) this.redraw(false, { chunked: this.playing });   // Play shows the newest step: in chunks, like every frame while playing
  }

  showInsight(insight, t) {
    renderInsight({ summary: this.part('insight-summary'), table: this.part('insight'), path: this.part('insight-path') }, insight, t, this.labels[this.focus]);
  }

  // ---- sharing and export -----------------------------------------------------

  meta() {
    const seeds = this.config.mode === 'seeds' ? { seeds: this.config.seeds } : {};
    return { hublab_version: this.version, seed: this.config.seed, config: { ...this.episodeConfig(), speed: this.config.speed, mode: this.config.mode, ...seeds }, url: this.shareUrl() };
  }

  shareUrl() { return `${this.baseUrl}index.html?${this.query()}`; }

  async exportRun(format) {
    if (!this.info) return;
    const [ext, type] = EXPORT_TYPES[format];
    if (this.config.mode === 'seeds') {
      const runs = this.seedRuns?.[0]?.length ?? 0;
      if (!runs) { this.status('Nothing to export yet: press Play to run the seeds.', true); return; }
      const seeds = Array.from({ length: runs }, (_, k) => this.config.seed + k);
      const name = `hublab-${this.info.scenario.name}-task${this.info.task}-seeds${seeds[0]}-${seeds.at(-1)}-t${this.info.steps}.${ext}`;
      download(name, seedsExportText(format, { labels: this.labels, seeds, runs: this.seedRuns, bands: this.seedStats }, this.meta()), type);
      this.status(`Exported ${name}.`);
      return;
    }
    const reply = await this.request('export', 'export', { format });
    const name = `hublab-${this.info.scenario.name}-task${this.info.task}-seed${this.config.seed}-t${this.store.x.at(-1)}.${ext}`;
    download(name, exportText(format, reply.files, this.meta()), type);
    this.status(`Exported ${name}.`);
  }

  // The folder of this version's files: build-web.sh lays out a copy of every file under
  // v<version>/, which later releases leave alone, so an embed pinned there keeps working.
  pinnedBase() {
    const folder = `v${this.version}/`;
    return this.baseUrl.endsWith(`/${folder}`) ? this.baseUrl : `${this.baseUrl}${folder}`;
  }

  embedCode() {
    const title = `hublab explorer: ${this.labels.slice(0, -1).join(' vs ')} on ${this.info?.scenario.name ?? this.config.scenario}`;
    const config = { ...this.config, hide: this.config.hide, autoplay: false };
    const base = this.pinnedBase();
    // The element's content is what a reader sees where the script cannot run (blocked, no CORS, no JavaScript).
    return `<script type="module" src="${base}hub-explorer.js"></script>\n` +
      `<hub-explorer${toAttributes(config)} version="${escapeHtml(this.version)}" label="${escapeHtml(title)}">` +
      `<a href="${escapeHtml(`${base}index.html?${this.query()}`)}">${escapeHtml(title)}</a> (an interactive figure: it needs JavaScript and WebAssembly)</hub-explorer>\n\n` +
      `<!-- where scripts are not allowed: -->\n<iframe src="${escapeHtml(`${base}embed.html?${this.query()}`)}" title="${escapeHtml(title)}" style="width:100%;border:0" loading="lazy"></iframe>`;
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
    this.destroyed = true;
    clearTimeout(this.draw.timer);
    cancelAnimationFrame(this.draw.frame);
    this.lifetime.abort();
    this.seenObserver?.disconnect();
    this.editor?.destroy();
    for (const f of Object.values(this.figures)) f.destroy();
    this.figures = {};
    this.channel.close();
  }
}

