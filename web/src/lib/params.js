// The one schema of an explorer's configuration, read from a page's URL
// (explorer, embed.html) or a <hub-explorer> element's attributes, with the
// same names, types, ranges and defaults. Every value is validated: a number
// out of range is clamped, anything unreadable falls back to its default, and
// each such change is reported in words (the view shows them) rather than
// failing the whole page. docs/EMBEDDING.md documents every parameter.

import { PLOT_KEYS } from './plots/index.js';

export const PLOTS = PLOT_KEYS;
export const PARTS = ['about', 'scenario', 'task', 'editor', 'policies', 'focus', 'seed', 'steps', 'speed', 'mode', 'export', 'share',
  'scoreboard', 'teachers', 'beliefs', 'scrub', 'planner', 'log'];
export const SPEEDS = ['10', '50', '200', 'max'];
export const MAX_POLICIES = 4;
export const MAX_STEPS = 100000;
export const MAX_SEED = 2 ** 53;

// name: [type, default, help, extra]; the order is the order of a written query.
export const PARAMS = {
  scenario: ['text', 'paper-recommendation', 'a preset\'s name'],
  'scenario-url': ['text', '', 'the URL of a scenario JSON file (docs/SCENARIO_FORMAT.md), instead of a preset'],
  'scenario-json': ['text', '', 'a whole scenario as JSON (what the editor writes into a shared link)'],
  task: ['text', '', 'a task name or a 1-based state index (default: the scenario\'s first)'],
  policies: ['list', ['ats-posterior', 'naive:T=50,teacher=2'], `1 to ${MAX_POLICIES} policy specifications, separated by ";" (the oracle always runs)`],
  focus: ['text', '', 'the policy the belief plots, planner view, teachers panel and log follow: one of policies, as written there (default: the first)'],
  seed: ['int', 1, 'the seed: with the task it fixes every episode', { min: 0, max: MAX_SEED }],
  steps: ['int', 300, 'steps per episode', { min: 1, max: MAX_STEPS }],
  speed: ['choice', 'max', 'steps per second while playing', { choices: SPEEDS }],
  mode: ['choice', 'single', 'single: one seed, every plot live; seeds: many seeds, mean return with 95% bands', { choices: ['single', 'seeds'] }],
  seeds: ['int', 20, 'how many seeds in seeds mode (seed, seed + 1, ...)', { min: 2, max: 500 }],
  turbo: ['bool', false, 'skip drawing while playing (plots appear at the end)'],
  plots: ['set', PLOTS, 'which plots, separated by ","', { choices: PLOTS }],
  hide: ['set', [], 'parts of the view to hide, separated by ","', { choices: PARTS }],
  controls: ['bool', true, 'show the controls (off: the plots only, with Play)'],
  autoplay: ['bool', false, 'start playing when shown (never under prefers-reduced-motion)'],
};

function readOne(name, raw, problems) {
  const [type, fallback, , extra = {}] = PARAMS[name];
  const complain = (why, value = fallback) => { problems.push(`${name}: ${why}; using ${format(name, value)}`); return value; };
  if (raw === null || raw === undefined) return fallback;
  const text = String(raw).trim();
  switch (type) {
    case 'text': return text;
    case 'int': {
      const x = Number(text);
      if (text === '' || !Number.isFinite(x)) return complain(`"${text}" is not a number`);
      const r = Math.round(x);
      if (r < extra.min) return complain(`must be >= ${extra.min}`, extra.min);
      if (r > extra.max) return complain(`must be <= ${extra.max}`, extra.max);
      if (r !== x) return complain('must be a whole number', r);
      return r;
    }
    case 'bool':
      if (['', '1', 'true', 'on', 'yes'].includes(text)) return true;
      if (['0', 'false', 'off', 'no'].includes(text)) return false;
      return complain(`"${text}" is not on or off`);
    case 'choice':
      return extra.choices.includes(text) ? text : complain(`must be one of ${extra.choices.join(', ')}`);
    case 'set': {
      const values = text.split(',').map((v) => v.trim()).filter(Boolean);
      const unknown = values.filter((v) => !extra.choices.includes(v));
      if (unknown.length) problems.push(`${name}: ignoring ${unknown.join(', ')} (known: ${extra.choices.join(', ')})`);
      return values.filter((v) => extra.choices.includes(v));
    }
    case 'list': {
      const values = text.split(';').map((v) => v.trim()).filter((v) => v && v !== 'oracle');
      if (!values.length) return complain('names no policy');
      if (values.length > MAX_POLICIES) return complain(`at most ${MAX_POLICIES} policies`, values.slice(0, MAX_POLICIES));
      return values;
    }
    default: return fallback;
  }
}

function format(name, value) {
  const type = PARAMS[name][0];
  if (type === 'list') return value.join(';');
  if (type === 'set') return value.join(',');
  if (type === 'bool') return value ? '1' : '0';
  return String(value);
}

// {config, problems}: `get(name)` returns a parameter's raw text or null.
export function readParams(get) {
  const problems = [];
  const config = {};
  for (const name of Object.keys(PARAMS)) config[name] = readOne(name, get(name), problems);
  return { config, problems };
}

// From a URL's query. The URL may also name policies one per `policy`
// parameter (?policy=a&policy=b), which reads the same as policies=a;b.
export function readQuery(search) {
  const q = new URLSearchParams(search);
  const repeated = q.getAll('policy');
  return readParams((name) => (name === 'policies' && repeated.length ? repeated.join(';') : q.get(name)));
}

// From an element's attributes (the same names).
export const readAttributes = (element) => readParams((name) => element.getAttribute(name));

// The query that reproduces `config`: parameters at their defaults are left out.
export function toQuery(config, { keepDefaults = ['scenario', 'seed', 'steps'] } = {}) {
  const q = new URLSearchParams();
  for (const name of Object.keys(PARAMS)) {
    const value = config[name];
    if (value === undefined || value === null) continue;
    const text = format(name, value);
    if (!keepDefaults.includes(name) && text === format(name, PARAMS[name][1])) continue;
    q.set(name, text);
  }
  return q.toString();
}

// The same as element attributes: ` name="value"` pairs.
export function toAttributes(config, options) {
  const q = new URLSearchParams(toQuery(config, options));
  const escape = (s) => s.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;');
  return [...q].map(([k, v]) => ` ${k}="${escape(v)}"`).join('');
}
