// Means with 95% confidence intervals over seeds, for the N-seed mode.

// The 0.975 quantile of Student's t with df degrees of freedom: exact table to
// df = 30, beyond that the Cornish-Fisher expansion (error < 1e-4 there).
const T975 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160, 2.145, 2.131,
  2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042];
export function t975(df) {
  if (df < 1) return NaN;
  if (df <= 30) return T975[df - 1];
  const z = 1.959964;
  return z + (z ** 3 + z) / (4 * df) + (5 * z ** 5 + 16 * z ** 3 + 3 * z) / (96 * df * df);
}

// Per column j of `rows` (equal-length arrays): {mean, lo, hi} of the 95% CI
// of the mean (lo = hi = mean for one row).
export function meanBands(rows) {
  const n = rows.length;
  const width = n ? rows[0].length : 0;
  const mean = new Float64Array(width), lo = new Float64Array(width), hi = new Float64Array(width);
  const q = t975(n - 1);
  for (let j = 0; j < width; j++) {
    let s = 0;
    for (const r of rows) s += r[j];
    const m = s / n;
    let ss = 0;
    for (const r of rows) ss += (r[j] - m) ** 2;
    const half = n > 1 ? q * Math.sqrt(ss / (n - 1) / n) : 0;
    mean[j] = m; lo[j] = m - half; hi[j] = m + half;
  }
  return { mean, lo, hi };
}
