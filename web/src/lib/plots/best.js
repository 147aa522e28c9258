// The posterior probability that each arm is best, under the followed policy's belief (the view's focus).
import { escapeHtml } from '../format.js';
import { readout, seriesColor } from './lines.js';

export default function bestPlot() {
  return {
    key: 'best',
    title: 'Probability that each arm is best',
    howTo: 'How to read it: each line is how sure the agent is that an arm is the best one; a line reaching 1 means it has made up its mind (right or wrong: the summary below names the truly best arm).',
    needs: ['arm_best_probability'],
    spec: ({ info }) => ({ series: info.arms.map((a, k) => ({ label: a, stroke: seriesColor(k), width: 2 })), yLabel: 'P(best)' }),
    caption: ({ labels, focus }) => `Probability that each arm is best, under ${escapeHtml(labels[focus])}'s belief`,
    render: ({ store, info, focus, x, at, tShown }) => {
      const best = info.arms.map((_, k) => store.policy(focus).column('arm_best_probability', k));
      return { data: [x, ...best], summary: `At t = ${tShown}, P(best): ${readout(info.arms, best.map(at))} (truly best: ${info.arms[info.truth.best_arm] ?? '?'}).` };
    },
  };
}
