// Each policy's cumulative discounted expected reward (the paper's return), the oracle dashed.
import { policyLine, readout } from './lines.js';

export default function rewardPlot() {
  return {
    key: 'reward',
    title: 'Cumulative discounted expected reward (dashed: the oracle)',
    howTo: 'How to read it: higher is better; the gap to the dashed oracle is what not knowing the world costs. A flat stretch is a policy asking teachers or pulling a poor arm.',
    needs: ['discounted_return'],
    spec: ({ labels }) => ({ series: labels.map(policyLine(labels)), yLabel: 'return' }),
    render: ({ store, labels, x, at, tShown }) => {
      const returns = labels.map((_, i) => store.policy(i).column('discounted_return'));
      return { data: [x, ...returns], summary: `At t = ${tShown}: ${readout(labels, returns.map(at))}.` };
    },
  };
}
