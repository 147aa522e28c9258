// What the plot modules share: how a policy's line looks, and a readout list.
import { POLICY_COLORS, SERIES_COLORS, fmt } from '../format.js';

// The line of policy i of `labels` (the oracle, last, dashed and grey).
export const policyLine = (labels) => (label, i) => ({
  label, stroke: POLICY_COLORS[i === labels.length - 1 ? POLICY_COLORS.length - 1 : i], width: 2, dash: label === 'oracle' ? [6, 4] : undefined,
});

// The colour of series j among several of one kind (arms, items, teachers), offset so that kinds differ.
export const seriesColor = (j, offset = 0) => SERIES_COLORS[(j + offset) % SERIES_COLORS.length];

// "a 1.000, b 2.500": names with their values, for a summary sentence.
export const readout = (names, values) => names.map((n, i) => `${n} ${fmt(values[i])}`).join(', ');

// The learners' indices (every policy but the oracle, which is last).
export const learners = (labels) => labels.slice(0, -1).map((_, i) => i);
