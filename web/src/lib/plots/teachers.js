// How many queries the followed policy (the view's focus) has sent to each teacher so far.
import { escapeHtml } from '../format.js';
import { readout, seriesColor } from './lines.js';
import { teacherLabel } from '../episode_store.js';

export default function teachersPlot() {
  return {
    key: 'teachers',
    title: 'Queries to each teacher so far',
    howTo: 'How to read it: a step up means that teacher was asked; a good policy asks whoever gives the most information for the cost.',
    needs: [],
    spec: ({ info }) => ({ series: info.teachers.map((_, m) => ({ label: teacherLabel(info, m), stroke: seriesColor(m, 5), width: 2 })), yLabel: 'queries' }),
    caption: ({ labels, focus }) => `Queries ${escapeHtml(labels[focus])} sent to each teacher so far`,
    render: ({ store, info, focus, x, at, tShown }) => {
      const asked = store.policy(focus).asked;
      return { data: [x, ...asked], summary: `Queries by t = ${tShown}: ${readout(info.teachers, asked.map(at))}.` };
    },
  };
}
