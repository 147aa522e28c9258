// A run's trace as a downloaded file. Every export starts with what made it:
// the hublab version, the seed, the whole configuration and the link that
// reproduces it. CSV: those as "# " comment lines (pandas: comment='#'), then
// the CLI's trace columns with a leading policy column. JSON lines: a header
// object, then one object per step with its policy. Records: one JSON object.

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
