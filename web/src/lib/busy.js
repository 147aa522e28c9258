// Remembers, across reloads, a configuration whose opening or run has not
// finished: if the page hung on it (a grid too large, a planner too slow) and
// the user reloads, it is not replayed by itself. localStorage, keyed by the
// configuration's query; a browser without storage just forgets.

const KEY = 'hublab-busy:';

function store() {
  try { return window.localStorage; } catch { return null; }
}

// What was under way for `query` when the page last went away: 'open', 'play' or null.
export function readBusy(query) { return store()?.getItem(KEY + query) ?? null; }
export function busyMark(query, what) { try { store()?.setItem(KEY + query, what); } catch { /* full or denied */ } }
export function clearBusy(query) { try { store()?.removeItem(KEY + query); } catch { /* denied */ } }
