// hublab in JavaScript: a thin wrapper over the WebAssembly module that
// returns plain JS values (objects, arrays, typed arrays) and throws real
// Errors. One artifact serves a page, a module Worker and node:
//
//   import { loadHublab } from './hublab.mjs';
//   const hub = await loadHublab();              // node: loadHublab({wasmBinary})
//   hub.withEpisode({scenario: 'paper-recommendation', task: '1217',
//                    policy: 'ats-posterior', seed: 1}, (ep) => {
//     ep.advance(100);
//     console.log(ep.series('arm_best_probability'));  // Float64Array, (t+1) x arms
//   });
//
// Memory: an Episode holds C++ memory until free() is called. withEpisode()
// frees it for you; an Episode is also a disposable (`using ep = ...` where the
// runtime has explicit resource management), and one that is garbage
// collected unfreed is freed then (FinalizationRegistry), which is a safety
// net, not a plan: free episodes you are done with.
import createHublabCore from './hublab-core.mjs';

// Errors from the module: the message names the field ("policy naive.T: must lie in [0, 100000000]").
export class HublabError extends Error {
  constructor(message) {
    super(message);
    this.name = 'HublabError';
    const colon = message.indexOf(': ');
    this.field = colon > 0 ? message.slice(0, colon) : '';
  }
}

function unwrap(result) {
  if (result !== null && typeof result === 'object' && 'hublabError' in result) throw new HublabError(result.hublabError);
  return result;
}

const json = (result) => JSON.parse(unwrap(result));

// A value as JSON text for the module, or a HublabError naming `field`: JSON
// cannot hold a BigInt (TypeError), a cycle (TypeError) or an object nested
// deeper than the engine's stack (RangeError), and those are bad input too.
function jsonText(value, field) {
  try {
    return JSON.stringify(value);
  } catch (error) {
    throw new HublabError(`${field}: cannot be written as JSON (${error.message})`);
  }
}

// A scenario argument: a preset name, or a scenario object or its JSON text.
function scenarioText(scenario) {
  if (typeof scenario === 'string') return scenario;
  if (scenario !== null && typeof scenario === 'object') return jsonText(scenario, 'scenario');
  throw new HublabError('scenario: must be a preset name, a scenario object or its JSON text');
}

// What checkScenario says of a scenario it cannot read: its answer, never an exception.
function refusal(error) {
  const message = error instanceof HublabError ? error.message : String(error);
  const colon = message.indexOf(': ');
  return { ok: false, field: colon > 0 ? message.slice(0, colon) : 'scenario', reason: colon > 0 ? message.slice(colon + 2) : message, message };
}

const finalizer = typeof FinalizationRegistry === 'function' ? new FinalizationRegistry((native) => native.delete()) : null;

export class Episode {
  #native;
  #info = null;

  constructor(native) {
    this.#native = native;
    finalizer?.register(this, native, this);
  }

  #live() {
    if (!this.#native) throw new HublabError('episode: already freed');
    return this.#native;
  }

  // Takes up to n more steps (default 1); returns how many it took.
  advance(n = 1) { return unwrap(this.#live().advance(n)); }
  get t() { return unwrap(this.#live().t()); }
  get steps() { return unwrap(this.#live().steps()); }
  get done() { return unwrap(this.#live().done()); }
  // The episode's facts: scenario, task, policy, action names, truth, steps.
  get info() { return (this.#info ??= json(this.#live().info())); }
  // Rows [from, to) of a named series (Int32Array or Float64Array, row-major),
  // one row per time t = 0..this.t (row 0: the start). See seriesNames().
  series(name, from = 0, to = this.t + 1) { return unwrap(this.#live().series(name, from, to)); }
  seriesWidth(name) { return unwrap(this.#live().seriesWidth(name)); }
  // What the policy thought at step t's decision (1 <= t <= this.t).
  insight(t = this.t) { return json(this.#live().insight(t)); }
  // Steps [from, to) in words, for a log: [{t, action, action_name, observation, reward}].
  events(from = 1, to = this.t + 1) { return json(this.#live().events(from, to)); }
  // Step t as the CLI's JSON lines trace writes it.
  step(t = this.t) { return json(this.#live().step(t)); }
  // The whole trace so far, as `hublab run` writes it: 'csv' or 'jsonl'.
  trace(format = 'csv') { return unwrap(this.#live().trace(format)); }
  // The episode's record, as an experiment's results file stores it.
  record() { return json(this.#live().record()); }

  get freed() { return this.#native === null; }
  free() {
    if (!this.#native) return;
    finalizer?.unregister(this);
    this.#native.delete();
    this.#native = null;
  }
  [Symbol.dispose ?? Symbol.for('Symbol.dispose')]() { this.free(); }
}

export class Hublab {
  #m;
  constructor(module) { this.#m = module; }

  // hublab's version (also in every Episode's info and in exports).
  get version() { return this.#m.version(); }
  // [{name, summary}] of the built-in scenarios.
  presets() { return json(this.#m.presets()); }
  // A preset as a scenario object (every field explicit).
  presetScenario(name) { return JSON.parse(unwrap(this.#m.presetJson(name))); }
  // Checks a scenario (object or JSON text): {ok: true, facts, scenario} or
  // {ok: false, field, reason, message}. Never throws for a bad scenario.
  // The memory limit defaults to the core's for a browser tab (1 GiB).
  checkScenario(scenario, { memoryLimitMiB } = {}) {
    let text;
    try {
      if (typeof scenario !== 'string' && (scenario === null || typeof scenario !== 'object'))
        throw new HublabError('scenario: must be a scenario object or its JSON text');
      text = typeof scenario === 'string' ? scenario : jsonText(scenario, 'scenario');
    } catch (error) {
      return refusal(error);
    }
    return json(this.#m.checkScenario(text, memoryLimitMiB));
  }
  // Every policy with its option schema, for a scenario (preset name or object).
  policies(scenario = 'fruit') { return json(this.#m.policies(scenarioText(scenario))); }
  // The experiment suites' policy lists, for a scenario.
  suites(scenario = 'fruit') { return json(this.#m.suites(scenarioText(scenario))); }
  // The names of the series an Episode offers (core/experiment/series.h).
  seriesNames() { return json(this.#m.seriesNames()); }
  // Every series: [{name, type: 'integer' | 'real', shape, meaning, in_trace, trace_group}].
  seriesInfo() { return json(this.#m.seriesInfo()); }
  // A policy specification by the core's grammar: {ok: true, name, options: [{key, value}], text}
  // or {ok: false, field, reason, message}; formatSpec({name, options}) writes one back ({ok, text}).
  parseSpec(text) { return json(this.#m.parseSpec(text)); }
  formatSpec(spec) { return json(this.#m.formatSpec(jsonText(spec, 'spec'))); }
  // Per column of a row-major table (Float64Array of rows x width values): the
  // mean and its level-confidence Student-t interval, {mean, lo, hi} Float64Arrays
  // (exact t quantiles; one row gives lo = hi = mean).
  columnIntervals(values, rows, level = 0.95) { return unwrap(this.#m.columnIntervals(values, rows, level)); }
  // Bytes of C++ heap in use (for leak checks).
  heapBytesInUse() { return this.#m.heapBytesInUse(); }

  // Opens an episode: config = {scenario, task, policy, seed, run, steps,
  // memory_limit_mib} (scenario: a preset name or a scenario object). Throws
  // a HublabError naming the field on bad input. Free it when done.
  openEpisode(config) {
    if (config === null || typeof config !== 'object') throw new HublabError('config: must be an object');
    const native = new this.#m.Session();
    try {
      unwrap(native.open(jsonText(config, 'config')));
    } catch (error) {
      native.delete();
      throw error;
    }
    return new Episode(native);
  }

  // Opens an episode, runs fn(episode) and frees it, whatever fn does; returns fn's result.
  withEpisode(config, fn) {
    const episode = this.openEpisode(config);
    try {
      return fn(episode);
    } finally {
      episode.free();
    }
  }
}

// Loads the module. `options` go to the Emscripten factory; in node pass
// {wasmBinary: <the bytes of hublab-core.wasm>} (node's fetch cannot read files).
export async function loadHublab(options = {}) {
  return new Hublab(await createHublabCore(options));
}
