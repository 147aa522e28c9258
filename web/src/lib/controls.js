// The explorer's controls: the configuration's fields, the run buttons and the
// keyboard shortcuts, filled from the configuration and bound to the view
// (explorer.js), which decides what a change does. Every listener goes with
// the view (`signal`): a destroyed view leaves none behind.
import { PARAMS } from './params.js';

const CUSTOM = '(custom)';

export class Controls {
  // root: the view's element; view: its Explorer; signal: ends every listener.
  constructor(root, view, signal) {
    this.root = root;
    this.view = view;
    this.bind(signal);
  }

  part(role) { return this.root.querySelector(`[data-role="${role}"]`); }

  // The fields as `config` says (presets: the scenario menu; custom: a scenario object, or null).
  fill(config, presets, custom) {
    const select = this.part('scenario');
    select.replaceChildren(...presets.map((p) => new Option(p.name, p.name)));
    if (custom) select.append(new Option(`${custom.name ?? 'custom'} ${CUSTOM}`, CUSTOM));
    select.value = custom ? CUSTOM : config.scenario;
    this.part('seed').value = config.seed;
    this.part('steps').value = config.steps;
    this.part('speed').value = config.speed;
    this.part('mode').value = config.mode;
    this.part('seeds').value = config.seeds;
    this.part('turbo').checked = config.turbo;
  }

  // The policies the views may follow (the oracle's belief is the truth: not offered), `focus` chosen.
  fillFocus(labels, focus) {
    const select = this.part('focus');
    select.replaceChildren(...labels.slice(0, -1).map((l, i) => new Option(l, String(i))));
    select.value = String(focus);
  }

  // The task menu: the scenario's named tasks, and the state index in use if it is none of them.
  fillTasks(info, config) {
    const tasks = info.scenario.tasks ?? [];
    const select = this.part('task');
    const options = tasks.map((t) => new Option(t.name, t.name));
    if (config.task && !tasks.some((t) => t.name === config.task)) options.push(new Option(`state ${config.task}`, config.task));
    select.replaceChildren(...options);
    select.value = config.task || tasks[0]?.name || '';
  }

  bind(signal) {
    const view = this.view;
    const on = (role, event, fn) => this.part(role).addEventListener(event, fn, { signal });
    on('play', 'click', () => view.play());
    on('step', 'click', () => view.step());
    on('reset', 'click', () => view.restart());
    on('reseed', 'click', () => view.reseed());
    on('cancel', 'click', () => view.cancel());
    on('scenario', 'change', () => {
      const value = this.part('scenario').value;
      if (value !== CUSTOM) view.choosePreset(value);
    });
    on('task', 'change', () => view.setConfig('task', this.part('task').value));
    on('focus', 'change', () => view.setFocus(Number(this.part('focus').value)));
    on('random-world', 'click', () => view.randomWorld());
    // An integer field, in the range params.js gives it.
    const integer = (key, what) => on(key, 'change', () => {
      const { min, max } = PARAMS[key][3];
      const v = Number(this.part(key).value);
      if (Number.isInteger(v) && v >= min && v <= max) view.setConfig(key, v);
      else view.status(`${what} must be a whole number in [${min}, ${max}].`, true);
    });
    integer('seed', 'The seed');
    integer('steps', 'Steps');
    integer('seeds', 'Seeds');
    on('speed', 'change', () => view.setConfig('speed', this.part('speed').value, { restart: false }));
    on('mode', 'change', () => view.setConfig('mode', this.part('mode').value));
    on('turbo', 'change', () => view.setConfig('turbo', this.part('turbo').checked, { restart: false }));
    on('scrub', 'input', () => view.showStep(Number(this.part('scrub').value)));
    on('live', 'click', () => view.showStep(null));
    for (const b of this.root.querySelectorAll('[data-role=export]')) b.addEventListener('click', () => view.exportRun(b.dataset.format), { signal });
    on('copy-link', 'click', () => view.copy(view.shareUrl(), 'Link copied.'));
    on('copy-embed', 'click', () => view.showEmbedCode());
    // Keyboard shortcuts, when focus is in this view but not in a field (or on the page, for the page's one view).
    this.root.addEventListener('keydown', (e) => this.shortcut(e), { signal });
  }

  shortcut(e) {
    if (e.target.matches?.('input, select, textarea, [data-role=plot]') || e.ctrlKey || e.metaKey || e.altKey) return;
    if (e.key === ' ' && e.target.matches?.('button, summary, a')) return;   // their own click
    const view = this.view;
    const action = { ' ': () => view.play(), ArrowRight: () => view.step(), r: () => view.restart(), n: () => view.reseed() }[e.key];
    if (!action) return;
    e.preventDefault();
    action();
  }
}
