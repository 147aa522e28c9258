// Regret: the oracle's discounted return minus each learner's.
import { learners, policyLine, readout } from './lines.js';

export default function regretPlot() {
  return {
    key: 'regret',
    title: 'Regret: the oracle\'s discounted return minus each policy\'s',
    howTo: 'How to read it: lower is better; a line that levels off belongs to a policy that found the best arm, one that keeps climbing is still paying for not knowing.',
    needs: ['discounted_return'],
    spec: ({ labels }) => ({ series: labels.slice(0, -1).map(policyLine(labels)), yLabel: 'regret' }),
    render: ({ store, labels, x, at, tShown }) => {
      const oracle = store.policy(labels.length - 1).column('discounted_return');
      const regret = learners(labels).map((i) => store.policy(i).column('discounted_return').map((r, t) => oracle[t] - r));
      return { data: [x, ...regret], summary: `Regret at t = ${tShown}: ${readout(labels.slice(0, -1), regret.map(at))}.` };
    },
  };
}
