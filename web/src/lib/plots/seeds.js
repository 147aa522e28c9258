// Many-seeds mode: each policy's mean cumulative discounted return over the
// seeds run so far, with its 95% confidence band. Three uPlot series per
// policy: the mean, the band's lower and upper edge (their legend rows hidden).
import { fmt } from '../format.js';
import { policyLine } from './lines.js';

export default function seedsPlot() {
  return {
    key: 'seeds',
    title: 'Mean cumulative discounted reward over seeds, with 95% confidence bands',
    howTo: "How to read it: each policy's mean over the seeds run, with its 95% confidence band; bands that do not overlap at the end differ beyond chance.",
    needs: [],
    spec: ({ labels }) => {
      const line = policyLine(labels);
      return {
        series: labels.flatMap((l, i) => [{ ...line(l, i), points: { show: false } }, { label: `${l} lo`, stroke: line(l, i).stroke, width: 0, points: { show: false } },
          { label: `${l} hi`, stroke: line(l, i).stroke, width: 0, points: { show: false } }]),
        bands: labels.map((l, i) => ({ series: [3 * i + 3, 3 * i + 2], fill: `${line(l, i).stroke}2a` })),
        yLabel: 'mean return', legend: true, legendHide: labels.flatMap((_, i) => [3 * i + 1, 3 * i + 2]),
      };
    },
    // stats: per policy {mean, lo, hi} (the core's Student-t intervals, worker.js), over `seeds` seeds.
    render: ({ labels, stats, seeds }) => {
      const x = [...stats[0].mean.keys()];
      const last = x.length - 1;
      return {
        data: [x, ...stats.flatMap((s) => [s.mean, s.lo, s.hi])],
        summary: `Mean discounted return over ${seeds} seeds at t = ${last}: ${labels.map((l, i) => `${l} ${fmt(stats[i].mean[last])} (95% CI ${fmt(stats[i].lo[last])} to ${fmt(stats[i].hi[last])})`).join(', ')}.`,
        tableColumns: labels.map((_, i) => 3 * i),
      };
    },
  };
}
