// The explorer's computation: a module Worker that owns the WebAssembly
// module and one episode per policy (all on the same world and seed), and
// advances them in slices of about 30 ms so that V8 optimises the code and the
// page never waits. It posts only what is new since the last message, as
// typed arrays (transferred, not copied).
//
// Messages in:  {type: 'open', config: {scenario, task, seed, steps, policies: [spec]}}
//               {type: 'run', stepsPerSecond}  (Infinity: as fast as possible)
//               {type: 'step'} | {type: 'pause'}
// Messages out: {type: 'ready', version, presets, policies}
//               {type: 'opened', info, labels}  |  {type: 'error', message, field}
//               {type: 'progress', t, done, policies: [{label, rows: {series: typed array}, events, insight}]}
import { loadHublab } from './hublab.mjs';

const SLICE_MS = 30;
const ORACLE = 'oracle';
let hub = null;
let episodes = [];   // [{label, episode, sent}] (sent: rows already posted)
let running = false;
let stepsPerSecond = Infinity;
let timer = null;

const SERIES = ['discounted_return', 'expected_reward', 'entropy', 'arm_best_probability', 'mean_utility', 'utility_sd', 'code'];

function closeAll() {
  for (const e of episodes) e.episode.free();
  episodes = [];
}

function post(message, transfer = []) { self.postMessage(message, transfer); }

function fail(error) {
  running = false;
  post({ type: 'error', message: String(error.message ?? error), field: error.field ?? '' });
}

// Opens every episode of a configuration; on any error the episodes already
// running stay as they were (the page keeps its last good state).
function open(config) {
  running = false;
  const specs = [...config.policies.filter((p) => p !== ORACLE), ORACLE];
  const opened = [];
  try {
    for (const policy of specs) {
      const episode = hub.openEpisode({ scenario: config.scenario, task: config.task, policy, seed: config.seed, steps: config.steps });
      opened.push({ label: policy, episode, sent: 0 });
    }
  } catch (error) {
    for (const e of opened) e.episode.free();
    fail(error);
    return;
  }
  closeAll();
  episodes = opened;
  post({ type: 'opened', info: episodes[0].episode.info, labels: episodes.map((e) => e.label) });
  report();
}

// Everything new since the last report, per episode.
function report() {
  const transfer = [];
  const policies = episodes.map((e) => {
    const t = e.episode.t;
    const rows = {};
    for (const name of SERIES) {
      rows[name] = e.episode.series(name, e.sent, t + 1);
      transfer.push(rows[name].buffer);
    }
    const events = e.sent < 1 ? e.episode.events(1, t + 1) : e.episode.events(e.sent, t + 1);
    const insight = t >= 1 ? e.episode.insight(t) : null;
    const out = { label: e.label, from: e.sent, rows, events, insight };
    e.sent = t + 1;
    return out;
  });
  const t = Math.min(...episodes.map((e) => e.episode.t));
  const done = episodes.every((e) => e.episode.done);
  post({ type: 'progress', t, done, policies }, transfer);
}

function advanceAll(n) {
  for (const e of episodes) e.episode.advance(n);
}

// One slice: as many steps as fit in SLICE_MS (or as the speed allows), then report.
function slice() {
  timer = null;
  if (!running) return;
  try {
    const start = performance.now();
    if (Number.isFinite(stepsPerSecond)) {
      advanceAll(1);
    } else {
      while (performance.now() - start < SLICE_MS && !episodes.every((e) => e.episode.done)) advanceAll(1);
    }
    report();
    if (episodes.every((e) => e.episode.done)) {
      running = false;
      return;
    }
    const delay = Number.isFinite(stepsPerSecond) ? Math.max(0, 1000 / stepsPerSecond - (performance.now() - start)) : 0;
    timer = setTimeout(slice, delay);
  } catch (error) {
    fail(error);
  }
}

self.onmessage = ({ data }) => {
  if (!hub) return;
  try {
    switch (data.type) {
      case 'open': open(data.config); break;
      case 'run':
        stepsPerSecond = data.stepsPerSecond ?? Infinity;
        if (!running) { running = true; if (!timer) timer = setTimeout(slice, 0); }
        break;
      case 'speed': stepsPerSecond = data.stepsPerSecond; break;
      case 'pause': running = false; break;
      case 'step': running = false; advanceAll(1); report(); break;
      default: break;
    }
  } catch (error) {
    fail(error);
  }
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
  warmUp(250);
  post({ type: 'ready', version: hub.version, presets: hub.presets(), policies: hub.policies('paper-recommendation') });
}, (error) => post({ type: 'error', message: `the WebAssembly module did not load: ${error}`, field: 'module' }));
