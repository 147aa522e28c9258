// The scenario editor: the whole scenario as JSON (docs/SCENARIO_FORMAT.md),
// checked by the core as you type, every error shown with its field; and a
// short form for the common edits (teachers' beta and cost, the world's item
// utilities and arm distributions, steps, discount) that rewrites the JSON.
// Applying a scenario that does not check keeps the last good one running.
import { escapeHtml } from './format.js';

const CHECK_DELAY_MS = 250;

export class ScenarioEditor {
  // parts: {json, check, apply, form}; check(text) -> Promise<{ok, facts} | {ok: false, field, message}>;
  // apply(scenario object, text) when the user applies a scenario.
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

  // Shows `scenario` (an object, every field explicit) with `task` the world the form edits.
  show(scenario, task) {
    this.scenario = structuredClone(scenario);
    this.task = task;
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
    if (result.ok) {
      const f = result.facts;
      const betas = f.beta_profiles > 1 ? ` x ${f.beta_profiles} combinations of the unknown betas` : '';
      this.setCheck(`Valid: ${f.items} items, ${f.arms} arms, ${f.teachers} teachers, ${f.utility_vectors} utility vectors${betas} x ${f.distributions_per_arm} distributions per arm, ${f.tasks} tasks.`, false);
    } else {
      this.setCheck(result.message, true);
    }
    return result.ok;
  }

  applyText() {
    const scenario = this.parse();
    if (!scenario) return;
    this.validate();
    this.scenario = scenario;
    this.renderForm();
    this.apply(scenario);   // the core checks it again and reports the field if it is wrong
  }

  currentTask() {
    const tasks = this.scenario?.tasks ?? [];
    return tasks.find((t) => t.name === this.task) ?? tasks[0];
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
    let target = path[0] === 'task' ? (s.tasks ?? []).find((t) => t.name === this.currentTask()?.name) : s;
    if (path[0] === 'task') path.shift();
    const key = path.pop();
    for (const p of path) target = target[p];
    const value = input.dataset.type === 'string' ? input.value : path.at(-1) === 'arms' ? input.value.split(',').map((v) => Number(v.trim())) : Number(input.value);
    target[key] = value;
    this.parts.json.value = JSON.stringify(s, null, 2);
    this.applyText();
  }
}
