// One figure of the explorer: a uPlot chart with hover readouts (uPlot's live
// legend), a keyboard data cursor (focus a plot, then arrow keys, Home, End),
// a one-line text summary and a data table for screen readers and print. What
// each figure shows is its plot module's (plots/).
//
// Zoom: a drag across a plot picks a range of t, a double-click resets it.
// Either goes to onZoom(range | null), and the view applies it to every figure
// (zoomTo): the plots keep one x range, and keep it through new data and
// scrubbing (uPlot alone would reset it at the next setData).
import uPlot from '../vendor/uPlot.min.mjs';
import { fmt, escapeHtml } from './format.js';

const TABLE_ROWS = 11;

export class Figure {
  // el: the figure's element with [data-role=plot|summary|table] inside;
  // onCursor(index) is called when the keyboard moves the cursor.
  // legendHide: indices into series whose legend rows are left out (a band's edges).
  // onZoom(range): a drag (range {min, max} of t) or double-click (null) on this plot.
  constructor(el, { series, yLabel, bands, legend = true, legendHide = [], onCursor, onZoom }) {
    this.el = el;
    this.series = series;
    this.plotEl = el.querySelector('[data-role=plot]');
    this.plotEl.replaceChildren();
    this.columns = [];
    this.zoom = null;   // the x range shown, or null: all of it
    const width = Math.max(260, this.plotEl.clientWidth || 420);
    // The cursor marks a step (a vertical line and the series' points there); a
    // horizontal line would mark a y value the data do not have.
    const hooks = {
      setSelect: [(u) => {
        if (u.select.width < 2) return;
        onZoom?.({ min: u.posToVal(u.select.left, 'x'), max: u.posToVal(u.select.left + u.select.width, 'x') });
      }],
    };
    this.plot = new uPlot({
      width, height: 210, scales: { x: { time: false } }, legend: { show: legend, live: true }, cursor: { y: false }, hooks,
      axes: [{ label: 't', stroke: 'currentColor', grid: { stroke: '#8884' } }, { label: yLabel, stroke: 'currentColor', grid: { stroke: '#8884' } }],
      series: [{ label: 't' }, ...series], bands,
    }, [[]].concat(series.map(() => [])), this.plotEl);
    const rows = this.plot.root.querySelectorAll('.u-legend .u-series');
    for (const i of legendHide) if (rows[i + 1]) rows[i + 1].hidden = true;
    this.resize = new ResizeObserver(() => {
      const w = this.plotEl.clientWidth;
      if (w > 0 && Math.abs(w - this.plot.width) > 2) this.plot.setSize({ width: w, height: 210 });
    });
    this.resize.observe(this.plotEl);
    this.plot.over.addEventListener('dblclick', () => onZoom?.(null));
    // The data table is built when someone opens it (or prints), not on every
    // frame: seven tables rebuilt at the end of a run made a long task.
    this.tableEl = el.querySelector('details.hx-table');
    this.tableEl?.addEventListener('toggle', () => { if (this.tableEl.open) this.fillTable(); });
    this.plotEl.tabIndex = 0;
    this.plotEl.setAttribute('role', 'img');
    this.plotEl.addEventListener('keydown', (e) => {
      const n = this.plot.data[0].length;
      if (!n) return;
      const now = this.plot.cursor.idx ?? n - 1;
      const next = { ArrowLeft: now - 1, ArrowRight: now + 1, Home: 0, End: n - 1, PageDown: now + 10, PageUp: now - 10 }[e.key];
      if (next === undefined) return;
      e.preventDefault();
      onCursor?.(Math.max(0, Math.min(n - 1, next)));
    });
  }

  // data: [x, ...one array per series]; tableColumns: indices into series for the table.
  setData(data, { summary, tableColumns } = {}) {
    this.plot.setData(data);
    this.data = data;
    if (this.zoom) this.plot.setScale('x', this.zoom);
    if (summary !== undefined) {
      this.el.querySelector('[data-role=summary]').textContent = summary;
      this.plotEl.setAttribute('aria-label', summary);
    }
    this.tableColumns = tableColumns ?? this.series.map((_, i) => i);
  }

  // Shows the x range {min, max} (null: all the data), now and after every setData.
  zoomTo(range) {
    this.zoom = range;
    const x = this.plot.data[0];
    if (range) this.plot.setScale('x', range);
    else if (x.length) this.plot.setScale('x', { min: x[0], max: x[x.length - 1] });
  }

  // The data table (TABLE_ROWS rows evenly spread), rebuilt when it is open and the data change, when opened, or to print.
  refreshTable() { if (this.tableEl?.open) this.fillTable(); }

  // The data table, now.
  fillTable() {
    const table = this.el.querySelector('[data-role=table]');
    if (!table || !this.data) return;
    const x = this.data[0];
    const cols = this.tableColumns;
    const head = `<tr><th scope="col">t</th>${cols.map((c) => `<th scope="col">${escapeHtml(this.series[c].label)}</th>`).join('')}</tr>`;
    const picks = x.length <= TABLE_ROWS ? [...x.keys()] : [...Array(TABLE_ROWS).keys()].map((k) => Math.round((k * (x.length - 1)) / (TABLE_ROWS - 1)));
    const rows = picks.map((i) => `<tr><th scope="row">${x[i]}</th>${cols.map((c) => `<td class="num">${fmt(this.data[c + 1][i])}</td>`).join('')}</tr>`);
    table.innerHTML = `<thead>${head}</thead><tbody>${rows.join('')}</tbody>`;
  }

  // Shows the cursor (and the legend's readout) at row `index`, or hides it (null).
  setCursor(index) {
    const u = this.plot;
    if (index === null || !u.data[0].length) { u.setCursor({ left: -10, top: -10 }); return; }
    const x = u.data[0][Math.min(index, u.data[0].length - 1)];
    u.setCursor({ left: u.valToPos(x, 'x'), top: u.bbox.height / devicePixelRatio / 2 });   // top: inside the plot (cursor.y is off, no line there)
  }

  destroy() { this.resize.disconnect(); this.plot.destroy(); }
}
