// For each teacher whose beta is hidden, the followed policy's (the focus) posterior
// probability of its true beta: does the agent learn who is reliable? Shown
// only when some teacher's beta is hidden.
import { escapeHtml, short } from '../format.js';
import { hiddenTeachers } from '../episode_store.js';
import { readout, seriesColor } from './lines.js';

export default function rationalityPlot() {
  return {
    key: 'rationality',
    title: 'Posterior probability of each teacher\'s true rationality (shown when some teacher\'s &beta; is hidden)',
    howTo: 'How to read it: for each teacher whose &beta; the agent is not told, the probability it gives the true one; a line rising toward 1 means it has worked out how reliable that teacher is.',
    needs: ['true_beta_probability'],
    shown: ({ info }) => hiddenTeachers(info).length > 0,
    spec: ({ info }) => ({
      series: hiddenTeachers(info).map((m) => ({ label: `${info.teachers[m]} (true \u03b2 ${short(info.truth.betas[m])})`, stroke: seriesColor(m, 5), width: 2 })),
      yLabel: 'P(true \u03b2)',
    }),
    caption: ({ info, labels, focus }) => `Posterior probability of each teacher's true rationality under ${escapeHtml(labels[focus])}'s belief: ${hiddenTeachers(info).map((m) =>
      `${escapeHtml(info.teachers[m])}, true &beta; ${short(info.truth.betas[m])} among ${info.beta_candidates[m].map(short).join(', ')}`).join('; ') || 'every teacher\'s &beta; is known'}`,
    render: ({ store, info, focus, x, at, tShown }) => {
      const shown = hiddenTeachers(info);
      const p = store.policy(focus);
      const probability = shown.map((m) => p.column('true_beta_probability', m));
      return { data: [x, ...probability], summary: `At t = ${tShown}, P(true \u03b2): ${readout(shown.map((m) => info.teachers[m]), probability.map(at))}.` };
    },
  };
}
