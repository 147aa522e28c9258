// The explorer page: one view over the whole page, its configuration in the
// URL (history.replaceState: one entry, however many tweaks), its keyboard
// shortcuts on the whole page.
import { DRAW_CHUNK, mountExplorer } from './lib/explorer.js';
import { readQuery, toQuery } from './lib/params.js';
import { createWorkProbe } from './lib/probe.js';

const root = document.getElementById('explorer');
const fallback = document.querySelector('.hx-fallback');

// The static page instead of a view that cannot run: why (`text`), what the explorer looks like (the
// poster, fetched only now) and what hublab measured.
function showFallback(text) {
  const why = Object.assign(document.createElement('p'), { className: 'hx-notice', textContent: text });
  why.setAttribute('role', 'alert');
  root.replaceChildren(why);
  fallback.hidden = false;
  const img = Object.assign(document.createElement('img'), { src: 'poster.png', width: 1280, height: 800,
    alt: 'The explorer: ats-posterior, naive and the oracle after 300 steps, with reward, belief and teacher plots' });
  fallback.querySelector('[data-role=poster]').replaceChildren(img);
}

if (typeof WebAssembly !== 'object') {
  showFallback('This browser has no WebAssembly, so the explorer cannot run here.');
} else {
  fallback.hidden = true;
  const { config, problems } = readQuery(location.search);
  const writeUrl = (c) => history.replaceState(null, '', `${location.pathname}?${toQuery(c)}`);
  writeUrl(config);
  const probe = createWorkProbe(DRAW_CHUNK);   // what the browser tests and bench-web read of the page's work
  const view = await mountExplorer(root, config, { problems, onConfigChange: writeUrl, title: 'hublab explorer', probe, explainFirstVisit: true, onFailure: showFallback });
  document.addEventListener('keydown', (e) => { if (e.target === document.body) view.shortcut(e); });
  window.__hublab = view;   // for the browser tests: view.probe, the heap
}
