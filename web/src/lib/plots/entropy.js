// The entropy of each learner's belief.
import { learners, policyLine, readout } from './lines.js';

export default function entropyPlot() {
  return {
    key: 'entropy',
    title: 'Belief entropy (nats)',
    howTo: "How to read it: how unsure the agent's belief is about the world, in nats; each informative answer or pull lowers it, and 0 would mean certainty.",
    needs: ['belief_entropy'],
    spec: ({ labels }) => ({ series: labels.slice(0, -1).map(policyLine(labels)), yLabel: 'nats' }),
    render: ({ store, labels, x, at, tShown }) => {
      const entropy = learners(labels).map((i) => store.policy(i).column('belief_entropy'));
      return { data: [x, ...entropy], summary: `Entropy at t = ${tShown}: ${readout(labels.slice(0, -1), entropy.map(at))} nats.` };
    },
  };
}
