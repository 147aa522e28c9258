// The explorer's computation: one module Worker owns the WebAssembly module
// and serves every explorer view on the page (the explorer, or several
// <hub-explorer> widgets sharing one module instance). Each view is a session
// with its own episodes (one per policy, all on the same world and seed); the
// worker advances the running sessions in slices of about SLICE_MS so that V8
// optimises the code and no page thread ever waits, and posts only what is
// new since the last message, as typed arrays (transferred, not copied).
//
// Every message carries the session's `id`. In:
//   {type: 'open', id, seq, config: {scenario, task, seed, steps, policies: [spec | {name, options}], series?: [name]}}
//                                      series: the ones to post (default: every series of the core's table)
//   {type: 'run', id, stepsPerSecond}  (Infinity: as fast as possible)  | {type: 'speed', id, stepsPerSecond}
//   {type: 'step', id} | {type: 'pause', id} | {type: 'close', id}
//   {type: 'insight', id, t}           the planners' view at step t (for scrubbing)
//   {type: 'export', id, format}       'csv' | 'jsonl' | 'json' (records)
//   {type: 'seeds', id, job, config, seeds} run `seeds` seeds (seed, seed + 1, ...) to the end, no drawing;
//                                      'pause' ends the job (its 'seed' messages carry `job`)
//   {type: 'scenario', id, preset}     a preset's scenario, every field explicit
//   {type: 'check', id, scenario}      a scenario checked (ok, facts) or its error naming the field
//   {type: 'heap', id}                 the C++ heap in use, in bytes
//   {type: 'policies', id, scenario}   the policies and their option schemas for a scenario
//   {type: 'parse', id, specs}         specifications parsed by the core's grammar (hub.parseSpec)
// Out: {type: 'ready', version, simd, presets, policies} (once, no id), and per id
//   'opened' {seq, info, labels} | 'progress' {t, done, policies: [{label, from, rows, events, insight}]}
//   | 'insight' {t, insights} | 'export' {format, files: [{label, text}]} | 'seed' {job, k, seeds, labels, returns, bands: [{mean, lo, hi}]}
//   | 'scenario' {scenario} | 'checked' {result} | 'heap' {bytes} | 'policies' {policies} | 'parsed' {specs}
//   | 'error' {message, field, seq (an open's)}
// The module: built with wasm SIMD, or without it where the browser lacks it
// (client.js detects it and starts this worker as worker.js?simd=0). This
// module's own URL, not the worker's: a widget from another origin starts
// the worker from a blob that imports this file.
const SIMD = new URL(import.meta.url).searchParams.get('simd') !== '0';
const { loadHublab } = SIMD ? await import('../wasm/hublab.mjs') : await import('../wasm/nosimd/hublab.mjs');

const SLICE_MS = 30;
const ORACLE = 'oracle';
let hub = null;
let SERIES = [];   // every series of the core's table (hub.seriesNames()), posted as it grows
const sessions = new Map();   // id -> {episodes: [{label, episode, sent}], series, running, stepsPerSecond, nextDue, seeds}
let timer = null;

function post(message, transfer = []) { self.postMessage(message, transfer); }
// Ends a session's many-seeds job, freeing the episodes of the seed under way.
function stopSeeds(s) {
  if (s.seeds?.episodes) freeAll(s.seeds.episodes);
  s.seeds = null;
}
function fail(id, error, seq = undefined) {
  const s = sessions.get(id);
  if (s) { s.running = false; stopSeeds(s); }
  post({ type: 'error', id, seq, message: String(error?.message ?? error), field: error?.field ?? '' });
}
function freeAll(episodes) { for (const e of episodes) e.episode.free(); }
function session(id) {
  if (!sessions.has(id)) sessions.set(id, { episodes: [], running: false, stepsPerSecond: Infinity, nextDue: 0, seeds: null });
  return sessions.get(id);
}

// A policy as a specification: a string, or {name, options: [{key, value}]} written by the core's grammar.
function specText(policy) {
  if (typeof policy === 'string') return policy;
  const written = hub.formatSpec(policy);
  if (!written.ok) throw Object.assign(new Error(written.message), { field: written.field });
  return written.text;
}

// The episodes of a configuration, the oracle last; on any error none stays open.
function openEpisodes(config, seed = config.seed) {
  const specs = labelsOf(config);
  const opened = [];
  try {
    for (const policy of specs) {
      opened.push({ label: policy, sent: 0, episode: hub.openEpisode({ scenario: config.scenario, task: config.task, policy, seed, steps: config.steps }) });
    }
  } catch (error) {
    freeAll(opened);
    throw error;
  }
  return opened;
}

// A new configuration replaces a session's episodes only once all of them
// opened: on an error the page keeps its last good state.
function open(id, config, seq) {
  const s = session(id);
  const opened = openEpisodes(config);
  freeAll(s.episodes);
  s.episodes = opened;
  s.series = config.series ?? SERIES;
  s.running = false;
  stopSeeds(s);
  post({ type: 'opened', id, seq, info: opened[0].episode.info, labels: opened.map((e) => e.label) });
  report(id, s);
}

function close(id) {
  const s = sessions.get(id);
  if (!s) return;
  freeAll(s.episodes);
  stopSeeds(s);
  sessions.delete(id);
}

const allDone = (episodes) => episodes.every((e) => e.episode.done);
const labelsOf = (config) => [...config.policies.map(specText).filter((p) => p !== ORACLE), ORACLE];

// Everything new since the last report, per episode.
function report(id, s) {
  const transfer = [];
  const policies = s.episodes.map((e) => {
    const t = e.episode.t;
    const rows = {};
    for (const name of s.series) {
      rows[name] = e.episode.series(name, e.sent, t + 1);
      transfer.push(rows[name].buffer);
    }
    const events = e.episode.events(Math.max(1, e.sent), t + 1);
    const insight = t >= 1 ? e.episode.insight(t) : null;
    const out = { label: e.label, from: e.sent, rows, events, insight };
    e.sent = t + 1;
    return out;
  });
  const t = Math.min(...s.episodes.map((e) => e.episode.t));
  post({ type: 'progress', id, t, done: allDone(s.episodes), policies }, transfer);
}

// The rows of equal length as one row-major Float64Array.
function concat(rows) {
  const out = new Float64Array(rows.length * (rows[0]?.length ?? 0));
  rows.forEach((r, i) => out.set(r, i * r.length));
  return out;
}

// N-seed mode: one seed's episodes at a time, run to the end in slices; each
// finished seed posts its discounted-return curves and, over the seeds so far,
// each policy's mean curve with its 95% band (the core's exact Student-t interval).
function seedsSlice(id, s, budgetMs) {
  const job = s.seeds;
  const until = performance.now() + budgetMs;
  while (performance.now() < until) {
    if (!job.episodes) job.episodes = openEpisodes(job.config, job.config.seed + job.k);
    for (const e of job.episodes) e.episode.advance(1);
    if (allDone(job.episodes)) {
      const returns = job.episodes.map((e) => e.episode.series('discounted_return'));
      freeAll(job.episodes);
      job.episodes = null;
      job.k += 1;
      returns.forEach((r, i) => job.runs[i].push(r));
      const bands = job.runs.map((runs) => hub.columnIntervals(concat(runs), runs.length, 0.95));
      post({ type: 'seed', id, job: job.job, k: job.k, seeds: job.seeds, labels: job.labels, returns, bands }, bands.flatMap((b) => [b.mean.buffer, b.lo.buffer, b.hi.buffer]));
      if (job.k >= job.seeds) { stopSeeds(s); return; }
    }
  }
}

// One round over the running sessions: fast ones share the slice, paced ones take one step when due.
function tick() {
  timer = null;
  const now = performance.now();
  const fast = [...sessions].filter(([, s]) => s.seeds || (s.running && !Number.isFinite(s.stepsPerSecond)));
  const budget = SLICE_MS / Math.max(1, fast.length);
  for (const [id, s] of sessions) {
    try {
      if (s.seeds) { seedsSlice(id, s, budget); continue; }
      if (!s.running) continue;
      if (Number.isFinite(s.stepsPerSecond)) {
        if (now < s.nextDue) continue;
        for (const e of s.episodes) e.episode.advance(1);
        s.nextDue = now + 1000 / s.stepsPerSecond;
      } else {
        const until = performance.now() + budget;
        while (performance.now() < until && !allDone(s.episodes)) for (const e of s.episodes) e.episode.advance(1);
      }
      report(id, s);
      if (allDone(s.episodes)) s.running = false;
    } catch (error) {
      fail(id, error);
    }
  }
  schedule();
}

function schedule() {
  if (timer) return;
  const active = [...sessions.values()].filter((s) => s.seeds || s.running);
  if (!active.length) return;
  const now = performance.now();
  const wait = Math.min(...active.map((s) => (s.seeds || !Number.isFinite(s.stepsPerSecond) ? 0 : Math.max(0, s.nextDue - now))));
  timer = setTimeout(tick, wait);
}

function exportFiles(s, format) {
  if (format === 'json') return s.episodes.map((e) => ({ label: e.label, text: JSON.stringify({ info: e.episode.info, record: e.episode.record() }) }));
  return s.episodes.map((e) => ({ label: e.label, text: e.episode.trace(format) }));
}

const handlers = {
  // An open's answer (opened or error) carries its `seq`, so a view can tell which configuration it answers.
  open: (id, m) => {
    try {
      open(id, m.config, m.seq);
    } catch (error) {
      fail(id, error, m.seq);
    }
  },
  run: (id, m) => { const s = session(id); s.stepsPerSecond = m.stepsPerSecond ?? Infinity; s.running = !allDone(s.episodes); s.nextDue = 0; },
  speed: (id, m) => { session(id).stepsPerSecond = m.stepsPerSecond; },
  pause: (id) => { const s = session(id); s.running = false; stopSeeds(s); },   // many seeds: the seeds done stay with the page
  step: (id) => { const s = session(id); s.running = false; for (const e of s.episodes) e.episode.advance(1); report(id, s); },
  close: (id) => close(id),
  insight: (id, m) => {
    const s = session(id);
    post({ type: 'insight', id, t: m.t, insights: s.episodes.map((e) => (m.t >= 1 && m.t <= e.episode.t ? e.episode.insight(m.t) : null)) });
  },
  export: (id, m) => post({ type: 'export', id, format: m.format, files: exportFiles(session(id), m.format) }),
  seeds: (id, m) => {
    const s = session(id);
    s.running = false;
    stopSeeds(s);
    const labels = labelsOf(m.config);
    s.seeds = { job: m.job, config: m.config, seeds: m.seeds, k: 0, episodes: null, labels, runs: labels.map(() => []) };
  },
  scenario: (id, m) => post({ type: 'scenario', id, scenario: hub.presetScenario(m.preset) }),
  check: (id, m) => post({ type: 'checked', id, result: hub.checkScenario(m.scenario) }),
  heap: (id) => post({ type: 'heap', id, bytes: hub.heapBytesInUse() }),
  policies: (id, m) => post({ type: 'policies', id, policies: hub.policies(m.scenario) }),
  parse: (id, m) => post({ type: 'parsed', id, specs: m.specs.map((spec) => hub.parseSpec(spec)) }),
};

self.onmessage = ({ data }) => {
  if (!hub) return;   // the page sends nothing before 'ready'
  try {
    handlers[data.type]?.(data.id, data);
  } catch (error) {
    fail(data.id, error);
  }
  schedule();
};

// V8 first runs wasm in a baseline tier and compiles optimised code in the
// background once functions are hot; done while the page is still loading,
// that compile neither slows the first episodes nor competes with the page's
// own thread when the user presses Play.
function warmUp(ms) {
  hub.withEpisode({ scenario: 'paper-recommendation', task: '1245', policy: 'ats-posterior', seed: 99, steps: 100000 }, (ep) => {
    const until = performance.now() + ms;
    while (performance.now() < until) ep.advance(1);
  });
}

loadHublab().then((h) => {
  hub = h;
  SERIES = hub.seriesNames();
  warmUp(250);
  post({ type: 'ready', version: hub.version, simd: SIMD, presets: hub.presets(), policies: hub.policies('paper-recommendation') });
}, (error) => post({ type: 'error', id: null, message: `the WebAssembly module did not load: ${error}`, field: 'module' }));
