// The policy picker: one checkbox per policy and, for each chosen one, its
// options as a form generated from the option schemas the core reports
// (hub.policies(scenario): key, type, default, min, max, choices, help).
// Specifications are parsed and written by the core (hub.parseSpec,
// hub.formatSpec, through the worker): here a policy is {name, options:
// [{key, value}]}, options at their defaults left out.
import { escapeHtml } from './format.js';

function inputFor(option, value, teachers) {
  const id = `o-${Math.random().toString(36).slice(2)}`;
  const help = escapeHtml(option.help ?? '');
  const label = (control) => `<label title="${help}" for="${id}">${escapeHtml(option.key)}</label>${control}`;
  const current = value ?? option.default ?? '';
  switch (option.type) {
    case 'bool':
      return `<label title="${help}" class="hx-check-label"><input type="checkbox" data-key="${option.key}" data-default="${option.default}" ${current === '1' ? 'checked' : ''}> ${escapeHtml(option.key)}</label>`;
    case 'choice':
      return label(`<select id="${id}" data-key="${option.key}" data-default="${escapeHtml(option.default)}">${option.choices.map((c) => `<option ${c === current ? 'selected' : ''}>${escapeHtml(c)}</option>`).join('')}</select>`);
    case 'teacher': {
      // Teachers are named by their 1-based index, as on the command line.
      const options = [`<option value="">default</option>`, ...teachers.map((t, i) => `<option value="${i + 1}" ${String(i + 1) === current || t.name === current ? 'selected' : ''}>${i + 1}: ${escapeHtml(t.label)}</option>`)];
      return label(`<select id="${id}" data-key="${option.key}" data-default="">${options.join('')}</select>`);
    }
    default: {
      const range = `${option.min !== undefined ? ` min="${option.min}"` : ''}${option.max !== undefined ? ` max="${option.max}"` : ''}`;
      const step = option.type === 'int' ? '1' : 'any';
      return label(`<input id="${id}" type="number" step="${step}"${range} data-key="${option.key}" data-default="${escapeHtml(option.default)}" value="${escapeHtml(current)}" placeholder="${escapeHtml(option.default || 'none')}">`);
    }
  }
}

// The options form of one policy inside `el`; onChange({name, options}) when an option changes.
function renderOptions(el, schema, spec, teachers, onChange) {
  const given = Object.fromEntries(spec.options.map((o) => [o.key, o.value]));
  if (!schema?.options?.length) { el.replaceChildren(); return; }
  el.innerHTML = `<details class="hx-options"><summary>${escapeHtml(spec.name)} options</summary><div class="hx-form">${schema.options.map((o) => `<div>${inputFor(o, given[o.key], teachers)}</div>`).join('')}</div></details>`;
  // A field's own change event also fires when it loses focus after a
  // scripted or repeated edit: only a form that says something new is a change.
  let said = null;
  el.querySelector('.hx-form').addEventListener('change', () => {
    const options = [];
    for (const input of el.querySelectorAll('[data-key]')) {
      const value = input.type === 'checkbox' ? (input.checked ? '1' : '0') : input.value.trim();
      if (value !== input.dataset.default) options.push({ key: input.dataset.key, value });
    }
    const text = JSON.stringify(options);
    if (text === said) return;
    said = text;
    onChange({ name: spec.name, options });
  });
}

// One checkbox per policy of `schemas` but the oracle (which always runs), checked
// for those of `chosen` (parsed specs, in the user's order), with the options
// form of each chosen one; teachers: [{name, label}] (label with beta and cost,
// for a teacher option's menu). onToggle(names): the checked names, in menu order;
// onOptions({name, options}): a chosen policy's options changed.
export function renderPolicyPicker(box, { schemas, chosen, teachers, onToggle, onOptions }) {
  box.replaceChildren();
  for (const schema of schemas.filter((p) => p.name !== 'oracle')) {
    const spec = chosen.find((s) => s.name === schema.name);
    const row = document.createElement('div');
    row.className = 'hx-policy';
    const label = document.createElement('label');
    label.className = 'hx-check-label';
    label.title = schema.summary;
    const input = document.createElement('input');
    input.type = 'checkbox';
    input.value = schema.name;
    input.checked = Boolean(spec);
    label.append(input, ` ${schema.name}`);
    const options = document.createElement('div');
    row.append(label, options);
    box.append(row);
    if (spec) renderOptions(options, schema, spec, teachers, onOptions);
    input.addEventListener('change', () => {
      const names = [...box.querySelectorAll('input[type=checkbox][value]')].filter((i) => i.checked && !i.closest('.hx-options')).map((i) => i.value);
      if (!onToggle(names)) input.checked = !input.checked;   // refused (too few or too many)
    });
  }
}
