// embed.html: the explorer in an iframe, for course platforms that strip
// scripts. Same parameters as the page's URL (docs/EMBEDDING.md). It reports
// its height to the embedding page whenever that changes:
//   parent.postMessage({type: 'hublab:height', height: <CSS px>, href: location.href}, <the parent's origin>)
// and, for Canvas and LMSs that follow its LTI convention, the same height as
//   parent.postMessage('{"subject":"lti.frameResize","height":<CSS px>}', <the parent's origin>)
// The parent's origin is the referrer's (or "*" when the browser sends none;
// the message carries nothing but a height). The embedding page should accept
// it only from the frame's own origin and window (web/examples/course-page.html).
// Like the widget, a run playing pauses while the frame is off screen or its tab hidden.
import { mountExplorer } from './lib/explorer.js';
import { readQuery } from './lib/params.js';

const root = document.getElementById('embed');
const parentOrigin = (() => { try { return document.referrer ? new URL(document.referrer).origin : '*'; } catch { return '*'; } })();

// The content's own height (not the document's, which grows with the frame).
let lastHeight = 0;
function reportHeight() {
  const style = getComputedStyle(document.body);
  const height = Math.ceil(root.getBoundingClientRect().height + parseFloat(style.paddingTop) + parseFloat(style.paddingBottom));
  if (height === lastHeight || window.parent === window) return;
  lastHeight = height;
  window.parent.postMessage({ type: 'hublab:height', height, href: location.href }, parentOrigin);
  // Canvas (and other LMSs following its LTI convention) resize a tool's frame on this message, a JSON string.
  window.parent.postMessage(JSON.stringify({ subject: 'lti.frameResize', height }), parentOrigin);
}
new ResizeObserver(reportHeight).observe(root);

const { config, problems } = readQuery(location.search);
window.__hublab = await mountExplorer(root, config, { problems, title: 'hublab explorer', pauseUnseen: true });
document.addEventListener('keydown', (e) => { if (e.target === document.body) window.__hublab.shortcut(e); });
