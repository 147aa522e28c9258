// How the explorer writes numbers and text into the page, and its colours.

// A number as the plots' readouts, summaries and tables show it ('' for none).
export const fmt = (v) => (v === null || v === undefined || Number.isNaN(v) ? '' : Number.isInteger(v) ? String(v) : Math.abs(v) >= 100 ? v.toFixed(1) : v.toFixed(3));
// A parameter (a beta, a cost) in at most three significant digits, no trailing zeros: 0.0405, 0.2, 50.
export const short = (v) => (Number.isFinite(v) ? String(Number(v.toPrecision(3))) : String(v));
export const escapeHtml = (s) => String(s).replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');

export const POLICY_COLORS = ['#2457c5', '#d9480f', '#2b8a3e', '#862e9c', '#6c757d'];   // the oracle last
export const SERIES_COLORS = ['#0b7285', '#e67700', '#a61e4d', '#5c940d', '#364fc7', '#862e9c', '#c92a2a', '#495057'];
