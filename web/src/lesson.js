// lesson.html's own script: under each part's widget, a link that opens the
// same experiment in the full explorer (the widget's attributes as the
// explorer's URL, lib/params.js), which is also what the printed lesson shows;
// and the print button.
import { PLOTS, readAttributes, toQuery } from './lib/params.js';

for (const widget of document.querySelectorAll('.part hub-explorer')) {
  // The same experiment with every part and plot shown: the full explorer.
  const config = { ...readAttributes(widget).config, hide: [], plots: PLOTS };
  const link = document.createElement('a');
  link.href = new URL(`index.html?${toQuery(config)}`, location.href).href;
  link.textContent = 'Open this experiment in the full explorer';
  widget.parentElement.querySelector('.open-link').replaceChildren(link);
}
document.getElementById('print').addEventListener('click', () => print());
