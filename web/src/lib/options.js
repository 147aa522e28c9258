// A policy's options as a form, generated from the option schemas the core
// reports (hub.policies(scenario): key, type, default, min, max, choices,
// help), and the specification string that the form stands for
// ("naive:T=50,teacher=2"; options at their defaults are left out).
import { escapeHtml } from './plots.js';

// {name, options: {key: text}} from "name:key=value,key=value".
export function parseSpec(spec) {
  const [name, rest = ''] = spec.split(/:(.*)/s);
  const options = {};
  for (const pair of rest.split(',').filter(Boolean)) {
    const [k, v = ''] = pair.split(/=(.*)/s);
    options[k.trim()] = v.trim();
  }
  return { name: name.trim(), options };
}

export function specOf(name, options) {
  const pairs = Object.entries(options).filter(([, v]) => v !== '' && v !== undefined).map(([k, v]) => `${k}=${v}`);
  return pairs.length ? `${name}:${pairs.join(',')}` : name;
}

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
      const options = [`<option value="">default</option>`, ...teachers.map((t, i) => `<option value="${i + 1}" ${String(i + 1) === current || t === current ? 'selected' : ''}>${i + 1}: ${escapeHtml(t)}</option>`)];
      return label(`<select id="${id}" data-key="${option.key}" data-default="">${options.join('')}</select>`);
    }
    default: {
      const range = `${option.min !== undefined ? ` min="${option.min}"` : ''}${option.max !== undefined ? ` max="${option.max}"` : ''}`;
      const step = option.type === 'int' ? '1' : 'any';
      return label(`<input id="${id}" type="number" step="${step}"${range} data-key="${option.key}" data-default="${escapeHtml(option.default)}" value="${escapeHtml(current)}" placeholder="${escapeHtml(option.default || 'none')}">`);
    }
  }
}

// The options form of one policy inside `el`; onChange(spec) when an option changes.
export function renderOptions(el, schema, spec, teachers, onChange) {
  const { name, options } = parseSpec(spec);
  if (!schema?.options?.length) { el.replaceChildren(); return; }
  el.innerHTML = `<details class="hx-options"><summary>${escapeHtml(name)} options</summary><div class="hx-form">${schema.options.map((o) => `<div>${inputFor(o, options[o.key], teachers)}</div>`).join('')}</div></details>`;
  el.querySelector('.hx-form').addEventListener('change', () => {
    const chosen = {};
    for (const input of el.querySelectorAll('[data-key]')) {
      const value = input.type === 'checkbox' ? (input.checked ? '1' : '0') : input.value.trim();
      if (value !== input.dataset.default) chosen[input.dataset.key] = value;
    }
    onChange(specOf(name, chosen));
  });
}
