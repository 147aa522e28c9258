// Writes hublab-series.d.ts, the typings of the module's per-step series,
// from the series table itself (core/experiment/series.h, read through the
// built module's seriesInfo()), so that the typings cannot fall behind it.
// Run by the wasm build after linking: node write-series-types.mjs DIR, where
// DIR holds hublab.mjs, hublab-core.mjs and hublab-core.wasm.
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const dir = path.resolve(process.argv[2] ?? '.');
const { loadHublab } = await import(pathToFileURL(path.join(dir, 'hublab.mjs')).href);
const hub = await loadHublab({ wasmBinary: fs.readFileSync(path.join(dir, 'hublab-core.wasm')) });

const per = { scalar: 'one number', item: 'one number per item', item_level: "one number per level of each item (item-major)",
  arm: 'one number per arm', teacher: 'one number per teacher' };
const lines = [
  '// Generated from the series table (core/experiment/series.h) by wasm/write-series-types.mjs',
  '// when the module is built: do not edit. One row per time t = 0..t, row-major.',
  '',
  'export interface SeriesTypes {',
];
for (const s of hub.seriesInfo()) {
  lines.push(`  /** ${s.meaning.replaceAll('*/', '* /')} (${per[s.shape]} per row${s.in_trace ? '; in traces' : ''}) */`);
  lines.push(`  ${s.name}: ${s.type === 'integer' ? 'Int32Array' : 'Float64Array'};`);
}
lines.push('}', '', 'export type SeriesName = keyof SeriesTypes;', '');
fs.writeFileSync(path.join(dir, 'hublab-series.d.ts'), lines.join('\n'));
