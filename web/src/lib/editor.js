// The scenario editor: the whole scenario as JSON (docs/SCENARIO_FORMAT.md),
// checked by the core as you type, every error shown with its field; and a
// short form for the common edits (teachers' beta and cost, the world's item
// utilities and arm distributions, steps, discount) that rewrites the JSON.
// Applying a scenario that does not check keeps the last good one running.
import { escapeHtml } from './format.js';

const CHECK_DELAY_MS = 250;

// The core names a field by its path ("teachers[2].beta"); people know it by name: the path with the
// named element's name after it ('teachers[2] "RT-PCR".beta'), for teachers, items, arms and tasks.
export function namedField(field, scenario) {
  return field.replace(/^(teachers|items|arms|tasks)\[(\d+)\]/, (whole, list, i) => {
    const entry = scenario?.[list]?.[Number(i)];
    const name = typeof entry === 'string' ? entry : entry?.name;
    return typeof name === 'string' && name ? `${whole} "${name}"` : whole;
  });
}

// The form field that edits the core's `field` (teachers[2].cost -> teachers.2.cost; the task in
// use's utility[i] and arms[k] -> task.utility.i, task.arms.k), if the form has one.
function formPath(field, scenario, taskName) {
  const m = field.match(/^tasks\[(\d+)\]\.(utility|arms)\[(\d+)\]/);
  if (m) return scenario?.tasks?.[Number(m[1])]?.name === taskName ? `task.${m[2]}.${m[3]}` : null;
  const t = field.match(/^(teachers)\[(\d+)\]\.(beta|cost)$/) ?? field.match(/^(steps|discount|query_choice|prior\.betas)$/);
  return t ? (t[2] !== undefined ? `${t[1]}.${t[2]}.${t[3]}` : t[1]) : null;
}

export class ScenarioEditor {
  // parts: {json, check, apply, form}; check(text) -> Promise<{ok, facts} | {ok: false, field, message}>;
  // apply(scenario object, task) when the user applies a scenario (task: the world to run, when the form
  // made the running world a named task; else undefined: the task in use stays).
  constructor(parts, { check, apply }) {
    Object.assign(this, { parts, check, apply });
    this.timer = null;
    this.scenario = null;
    this.task = '';
    parts.json.addEventListener('input', () => {
      clearTimeout(this.timer);
      this.timer = setTimeout(() => this.validate(), CHECK_DELAY_MS);
    });
    parts.apply.addEventListener('click', () => this.applyText());
  }

  // Stops a pending check (the view is going away).
  destroy() { clearTimeout(this.timer); }

  // Shows `scenario` (an object, every field explicit) with `task` the world the form edits; `world`
  // ({utility, arms}, the episode's truth) is that world when `task` is a state index, not a named task.
  show(scenario, task, world = null) {
    this.scenario = structuredClone(scenario);
    this.task = task;
    this.world = world;
    this.parts.json.value = JSON.stringify(scenario, null, 2);
    this.setCheck('', false);
    this.renderForm();
  }

  setCheck(text, bad) {
    this.parts.check.textContent = text;
    this.parts.check.classList.toggle('hx-error', bad);
    this.parts.json.setAttribute('aria-invalid', bad ? 'true' : 'false');
  }

  // The text parsed, or null with the error shown (JSON syntax errors say where).
  parse() {
    try {
      return JSON.parse(this.parts.json.value);
    } catch (error) {
      this.setCheck(`scenario: not valid JSON: ${error.message}`, true);
      return null;
    }
  }

  async validate() {
    const scenario = this.parse();
    if (!scenario) return false;
    const result = await this.check(JSON.stringify(scenario));
    this.markField(result.ok ? null : result);
    if (result.ok) {
      const f = result.facts;
      const betas = f.beta_profiles > 1 ? ` x ${f.beta_profiles} combinations of the unknown betas` : '';
      this.setCheck(`Valid: ${f.items} items, ${f.arms} arms, ${f.teachers} teachers, ${f.utility_vectors} utility vectors${betas} x ${f.distributions_per_arm} distributions per arm, ${f.tasks} tasks.`, false);
    } else {
      this.setCheck(`${namedField(result.field, scenario)}: ${result.reason}`, true);
    }
    return result.ok;
  }

  // An error of a field the form shows goes beside that field too (the JSON's line is further down).
  markField(error) {
    const form = this.parts.form;
    for (const el of form.querySelectorAll('.hx-field-error')) el.remove();
    for (const el of form.querySelectorAll('[aria-invalid=true]')) el.removeAttribute('aria-invalid');
    const path = error && formPath(error.field, this.scenario, this.currentTask()?.name);
    const input = path && form.querySelector(`[data-path="${path}"]`);
    if (!input) return;
    input.setAttribute('aria-invalid', 'true');
    const note = document.createElement('span');
    note.className = 'hx-field-error hx-error';
    note.setAttribute('role', 'alert');
    note.textContent = `${namedField(error.field, this.scenario)}: ${error.reason}`;
    input.after(note);
  }

  applyText(task = undefined) {
    const scenario = this.parse();
    if (!scenario) return;
    this.validate();
    this.scenario = scenario;
    this.renderForm();
    this.apply(scenario, task);   // the core checks it again and reports the field if it is wrong
  }

  // The world the form edits: the named task in use, or for a state index N the task "state N"
  // that an earlier edit added (applied or not), or the running world itself (an edit adds it
  // under that name), or the first task.
  currentTask() {
    const tasks = this.scenario?.tasks ?? [];
    const named = tasks.find((t) => t.name === this.task) ?? (this.world && this.task ? tasks.find((t) => t.name === `state ${this.task}`) : undefined);
    if (named) return named;
    if (this.world && this.task) return { name: `state ${this.task}`, utility: this.world.utility, arms: this.world.arms, running: true };
    return tasks[0];
  }

  renderForm() {
    const s = this.scenario;
    const form = this.parts.form;
    if (!s || !Array.isArray(s.teachers) || !Array.isArray(s.items)) { form.replaceChildren(); return; }
    const num = (path, value, attrs = '') => `<input type="number" step="any" data-path="${path}" value="${escapeHtml(value ?? '')}" ${attrs}>`;
    const task = this.currentTask();
    const levels = (i) => (Array.isArray(s.grid?.utility_levels?.[0]) ? s.grid.utility_levels[i] : s.grid?.utility_levels) ?? [];
    let html = `<div class="hx-form-row"><label>Steps ${num('steps', s.steps, 'min="1" max="100000"')}</label><label>Discount ${num('discount', s.discount, 'min="0" max="1"')}</label></div>` +
      // Who picks the pair a teacher compares (query_choice): the profile's draw, as in the paper, or the
      // agent. A row of its own: beside two number fields its option texts were cut off.
      `<div class="hx-form-row"><label>Questions <select data-path="query_choice" data-type="string" aria-label="Who chooses the questions">${[['profile', 'drawn from the query profile'], ['agent', 'chosen by the agent']]
        .map(([v, text]) => `<option value="${v}" ${(s.query_choice ?? 'profile') === v ? 'selected' : ''}>${text}</option>`).join('')}</select></label></div>`;
    // With a hidden beta: may two teachers share one (prior.betas)? "distinct" is "one of each, nobody says who".
    if (s.teachers.some((t) => Array.isArray(t.beta_candidates))) {
      html += `<div class="hx-form-row"><label>Hidden betas <select data-path="prior.betas" data-type="string" aria-label="How the hidden betas are related">${[['independent', 'independent'], ['distinct', 'no two teachers alike']]
        .map(([v, text]) => `<option value="${v}" ${(s.prior?.betas ?? 'independent') === v ? 'selected' : ''}>${text}</option>`).join('')}</select></label></div>`;
    }
    html += '<table class="hx-form-table"><caption>Teachers</caption><thead><tr><th scope="col">teacher</th><th scope="col">beta</th><th scope="col">cost</th></tr></thead><tbody>';
    s.teachers.forEach((t, i) => {
      // A hidden beta (beta_candidates): the value here is the world's truth, which the agents must learn.
      const hidden = Array.isArray(t.beta_candidates) ? ` <small>true; hidden among ${escapeHtml(t.beta_candidates.join(', '))}</small>` : '';
      html += `<tr><th scope="row">${escapeHtml(t.name ?? `teacher ${i + 1}`)}</th><td>${num(`teachers.${i}.beta`, t.beta, 'min="0" aria-label="beta"')}${hidden}</td><td>${num(`teachers.${i}.cost`, t.cost, 'min="0" aria-label="cost"')}</td></tr>`;
    });
    html += '</tbody></table>';
    if (task) {
      html += `<table class="hx-form-table"><caption>The world "${escapeHtml(task.name ?? '')}": true utilities</caption><tbody>`;
      s.items.forEach((item, i) => {
        const opts = levels(i).map((v) => `<option ${v === task.utility[i] ? 'selected' : ''}>${v}</option>`).join('');
        html += `<tr><th scope="row">${escapeHtml(item)}</th><td><select data-path="task.utility.${i}" aria-label="${escapeHtml(item)} utility">${opts}</select></td></tr>`;
      });
      html += '</tbody></table><table class="hx-form-table"><caption>Arm distributions over items</caption><tbody>';
      s.arms.forEach((arm, k) => {
        html += `<tr><th scope="row">${escapeHtml(arm)}</th><td><input type="text" data-path="task.arms.${k}" value="${escapeHtml(task.arms[k].join(', '))}" aria-label="${escapeHtml(arm)} distribution"></td></tr>`;
      });
      html += '</tbody></table>';
    }
    form.innerHTML = html;
    form.onchange = (e) => this.formChanged(e.target);
  }

  formChanged(input) {
    const path = input.dataset.path.split('.');
    const s = structuredClone(this.scenario);
    const current = this.currentTask();
    if (path[0] === 'task' && current?.running) {   // the running world of a state index becomes a task
      s.tasks = [...(s.tasks ?? []), { name: current.name, utility: [...current.utility], arms: current.arms.map((a) => [...a]) }];
    }
    // An edit of a world other than the one running (the state index's, now a task) runs that task.
    const task = path[0] === 'task' && current && current.name !== this.task ? current.name : undefined;
    if (path[0] === 'prior') s.prior ??= {};
    let target = path[0] === 'task' ? (s.tasks ?? []).find((t) => t.name === current?.name) : s;
    if (path[0] === 'task') path.shift();
    const key = path.pop();
    for (const p of path) target = target[p];
    const value = input.dataset.type === 'string' ? input.value : path.at(-1) === 'arms' ? input.value.split(',').map((v) => Number(v.trim())) : Number(input.value);
    target[key] = value;
    this.parts.json.value = JSON.stringify(s, null, 2);
    this.applyText(task);
  }
}
