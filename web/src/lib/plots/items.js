// Each item's posterior mean utility under the followed policy's belief (the view's focus), a band of
// +-1 sd around it, and the truth dashed. Four uPlot series per item: the mean,
// the band's upper and lower edge, the truth.
import { escapeHtml, fmt } from '../format.js';
import { seriesColor } from './lines.js';

const color = (j) => seriesColor(j, 3);

export default function itemsPlot() {
  return {
    key: 'items',
    title: 'Posterior mean utility of each item, +-1 sd (dashed: the truth)',
    howTo: "How to read it: each item's estimated utility with a band of +-1 sd; the band narrows as the agent learns, and the dashed line in the same colour is the truth.",
    needs: ['mean_utility', 'utility_sd'],
    spec: ({ info }) => ({
      series: info.items.flatMap((item, j) => [{ label: item, stroke: color(j), width: 2 },
        { label: `${item} +sd`, stroke: color(j), width: 0, points: { show: false } },
        { label: `${item} -sd`, stroke: color(j), width: 0, points: { show: false } },
        { label: `${item} true`, stroke: color(j), width: 1, dash: [4, 4] }]),
      bands: info.items.map((_, j) => ({ series: [4 * j + 2, 4 * j + 3], fill: `${color(j)}33` })),   // uPlot counts x as series 0
      legend: false, yLabel: 'utility',
    }),
    caption: ({ info, labels, focus }) => `Posterior mean utility of each item under ${escapeHtml(labels[focus])}'s belief, +-1 sd (dashed: the truth): ${
      info.items.map((it, j) => `<span><span style="color:${color(j)}" aria-hidden="true">&#9632;</span> ${escapeHtml(it)}</span>`).join(' ')}`,
    render: ({ store, info, focus, x, at, tShown }) => {
      const p = store.policy(focus);
      const truth = info.truth.utility;
      const lines = info.items.map((_, j) => {
        const mean = p.column('mean_utility', j), sd = p.column('utility_sd', j);
        return [mean, mean.map((m, t) => m + sd[t]), mean.map((m, t) => m - sd[t]), x.map(() => truth[j])];
      });
      return {
        data: [x, ...lines.flat()],
        summary: `At t = ${tShown}, posterior means: ${info.items.map((it, j) => `${it} ${fmt(at(lines[j][0]))} (true ${truth[j]})`).join(', ')}.`,
        tableColumns: info.items.flatMap((_, j) => [4 * j, 4 * j + 3]),
      };
    },
  };
}
