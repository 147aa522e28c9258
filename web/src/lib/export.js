// A run's trace as a downloaded file. Every export starts with what made it:
// the hublab version, the seed, the whole configuration and the link that
// reproduces it. CSV: those as "# " comment lines (pandas: comment='#'), then
// the CLI's trace columns with a leading policy column. JSON lines: a header
// object, then one object per step with its policy. Records: one JSON object.
// The many-seeds mode exports its own table (seedsExportText).

const csvCell = (s) => (/[",\n]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s);

export function exportText(format, files, meta) {
  if (format === 'csv') {
    const lines = [`# hublab ${meta.hublab_version}`, `# seed ${meta.seed}`, `# config ${JSON.stringify(meta.config)}`, `# url ${meta.url}`];
    files.forEach((f, i) => {
      const [header, ...rows] = f.text.trimEnd().split('\n');
      if (i === 0) lines.push(`policy,${header}`);
      for (const row of rows) lines.push(`${csvCell(f.label)},${row}`);
    });
    return lines.join('\n') + '\n';
  }
  if (format === 'jsonl') {
    const lines = [JSON.stringify(meta)];
    for (const f of files) for (const line of f.text.trimEnd().split('\n').filter(Boolean)) lines.push(JSON.stringify({ policy: f.label, ...JSON.parse(line) }));
    return lines.join('\n') + '\n';
  }
  return JSON.stringify({ ...meta, episodes: files.map((f) => ({ policy: f.label, ...JSON.parse(f.text) })) }, null, 1) + '\n';
}

// The many-seeds mode's results as a downloaded file: per policy and step t
// (1..T, the CLI trace's rows), the mean discounted return over the seeds run,
// its 95% band (lo95, hi95) and each seed's own value (column seed_<seed>,
// what `hublab run -s <seed>` accumulates). runs: per policy, the seeds'
// discounted_return series (row 0 is t = 0); bands: per policy {mean, lo, hi}
// over the same rows; seeds: the seed of each run, in order.
export function seedsExportText(format, { labels, seeds, runs, bands }, meta) {
  const header = { ...meta, seeds_run: seeds };
  const steps = bands[0].mean.length - 1;
  const columns = seeds.map((s) => `seed_${s}`);
  const row = (i, t) => ({ policy: labels[i], t, mean: bands[i].mean[t], lo95: bands[i].lo[t], hi95: bands[i].hi[t],
    ...Object.fromEntries(columns.map((c, k) => [c, runs[i][k][t]])) });
  const rows = labels.flatMap((_, i) => Array.from({ length: steps }, (__, t) => row(i, t + 1)));
  if (format === 'csv') {
    const lines = [`# hublab ${meta.hublab_version}`, `# seed ${meta.seed}`, `# seeds run ${seeds.join(' ')}`, `# config ${JSON.stringify(meta.config)}`, `# url ${meta.url}`,
      ['policy', 't', 'mean', 'lo95', 'hi95', ...columns].join(',')];
    for (const r of rows) lines.push([csvCell(r.policy), r.t, r.mean, r.lo95, r.hi95, ...columns.map((c) => r[c])].join(','));
    return lines.join('\n') + '\n';
  }
  if (format === 'jsonl') return [header, ...rows].map((r) => JSON.stringify(r)).join('\n') + '\n';
  const series = (a) => Array.from(a).slice(1);
  return JSON.stringify({ ...header, policies: labels.map((policy, i) => ({ policy, mean: series(bands[i].mean), lo95: series(bands[i].lo), hi95: series(bands[i].hi),
    runs: seeds.map((seed, k) => ({ seed, discounted_return: series(runs[i][k]) })) })) }, null, 1) + '\n';
}

export function download(name, text, type) {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

export const EXPORT_TYPES = { csv: ['csv', 'text/csv'], jsonl: ['jsonl', 'application/x-ndjson'], json: ['json', 'application/json'] };
