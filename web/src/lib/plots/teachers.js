// How many queries the first policy has sent to each teacher so far.
import { escapeHtml } from '../format.js';
import { readout, seriesColor } from './lines.js';

export default function teachersPlot() {
  return {
    key: 'teachers',
    title: 'Queries to each teacher so far',
    needs: [],
    spec: ({ info }) => ({ series: info.teachers.map((name, m) => ({ label: name, stroke: seriesColor(m, 5), width: 2 })), yLabel: 'queries' }),
    caption: ({ labels }) => `Queries ${escapeHtml(labels[0])} sent to each teacher so far`,
    render: ({ store, info, x, at, tShown }) => {
      const asked = store.policy(0).asked;
      return { data: [x, ...asked], summary: `Queries by t = ${tShown}: ${readout(info.teachers, asked.map(at))}.` };
    },
  };
}
