// The explorer's markup: one template for the page, the widget and the
// embed. Parts carry data-part (the names `hide=` takes) and plots data-plot
// (the names `plots=` takes); the code finds everything through them, never
// by id, so several views live on one page.

import { EPISODE_PLOTS, SEEDS_PLOT } from './plots/index.js';

const figure = ({ key, title, howTo }, hidden = false) => `
  <figure data-plot="${key}"${hidden ? ' hidden' : ''}>
    <figcaption data-role="caption">${title}</figcaption>
    <p class="hx-howto">${howTo}</p>
    <div data-role="plot" class="hx-plot"></div>
    <p data-role="summary" class="hx-summary" aria-live="off"></p>
    <details class="hx-table"><summary>Data table</summary><table data-role="table"></table></details>
  </figure>`;

export function viewHtml({ title = 'hublab explorer' } = {}) {
  return `
  <p data-role="notice" class="hx-notice" aria-live="polite" hidden></p>
  <div class="hx-about" data-part="about">
    <details data-role="about">
      <summary>What am I looking at?</summary>
      <p>An agent must learn what people value without being told. Picture a fruit stand that gets its fruit from an
      <em>orchard</em> (mostly apples) or a <em>market</em> (mostly bananas). Customers love apples and barely like
      bananas, but the agent does not know that. Each step it either <em>pulls an arm</em> (takes fruit from one source
      and earns what customers think of it, without being told how much) or <em>pays a teacher</em> to say which of two
      fruits customers prefer. Teachers differ: a <em>noisy</em> one is cheap and answers nearly at random (rationality
      &beta; = 0.2), an <em>expert</em> costs more and is rarely wrong (&beta; = 5). This is a Hidden Utility Bandit (HUB);
      <em>Active Teacher Selection</em> (ATS) plans ahead to decide <em>when</em> to ask and <em>whom</em>.</p>
      <p>Every policy here runs on the same world with the same seed. The <b>oracle</b> knows the world: its dashed line
      is the best anyone could do. The <b>discounted return</b> adds up each step's expected reward, weighted so that early
      steps count more. Each plot says how to read it; the planner view shows why a planner chose what it did. Press
      <b>Play</b> to start.
      From <a href="https://arxiv.org/abs/2310.15288" target="_blank" rel="noopener">Freedman et al., <i>Active Teacher
      Selection for Reward Learning</i></a>; computed by hublab's C++ core compiled to WebAssembly, in your browser.</p>
      <button type="button" data-role="about-done" class="hx-secondary">Got it</button>
    </details>
  </div>
  <div class="hx-layout">
    <section class="hx-controls" aria-label="${title}: configuration">
      <label data-part="scenario">Scenario <select data-role="scenario"></select></label>
      <div data-part="task" class="hx-row">
        <label>Task <select data-role="task"></select></label>
        <button type="button" data-role="random-world" class="hx-secondary" title="A world drawn from the scenario's grid">Random world</button>
      </div>
      <details data-part="editor" class="hx-editor">
        <summary>Edit the scenario</summary>
        <div data-role="form" class="hx-form"></div>
        <label>Scenario JSON (the format of hublab's docs/SCENARIO_FORMAT.md)
          <textarea data-role="json" rows="10" spellcheck="false" aria-describedby=""></textarea></label>
        <p data-role="json-check" class="hx-check" aria-live="polite"></p>
        <button type="button" data-role="apply">Apply</button>
      </details>
      <fieldset data-part="policies"><legend>Policies (1 to 4; the oracle always runs)</legend><div data-role="policies"></div></fieldset>
      <label data-part="focus" title="The belief plots, the planner view, the teachers panel and the log show this policy's episode">Views follow <select data-role="focus"></select></label>
      <label data-part="seed">Seed <input data-role="seed" type="number" min="0" step="1" inputmode="numeric"></label>
      <label data-part="steps">Steps <input data-role="steps" type="number" min="1" max="100000" step="1" inputmode="numeric"></label>
      <label data-part="speed">Speed <select data-role="speed">
        <option value="10">10 steps/s</option><option value="50">50 steps/s</option>
        <option value="200">200 steps/s</option><option value="max">as fast as possible</option></select></label>
      <div data-part="mode" class="hx-row">
        <label>Runs <select data-role="mode"><option value="single">one seed, live</option><option value="seeds">many seeds: mean, 95% band</option></select></label>
        <label>Seeds <input data-role="seeds" type="number" min="2" max="500" step="1"></label>
        <label class="hx-check-label"><input data-role="turbo" type="checkbox"> Turbo (draw at the end)</label>
      </div>
      <div class="hx-buttons">
        <button type="button" data-role="play" aria-keyshortcuts="Space">Play</button>
        <button type="button" data-role="step" aria-keyshortcuts="ArrowRight">Step</button>
        <button type="button" data-role="reset" aria-keyshortcuts="R">Reset</button>
        <button type="button" data-role="reseed" aria-keyshortcuts="N">New seed</button>
        <button type="button" data-role="cancel" class="hx-secondary" title="Stop the computation now (restarts the worker)">Cancel</button>
      </div>
      <p data-role="status" role="status" class="hx-status">Loading the WebAssembly module...</p>
      <div data-part="export" class="hx-buttons" role="group" aria-label="Export the run">
        <button type="button" data-role="export" data-format="csv" class="hx-secondary">Export CSV</button>
        <button type="button" data-role="export" data-format="jsonl" class="hx-secondary">Export JSON lines</button>
        <button type="button" data-role="export" data-format="json" class="hx-secondary">Export records</button>
      </div>
      <div data-part="share" class="hx-share">
        <div class="hx-buttons">
          <button type="button" data-role="copy-link" class="hx-secondary">Copy link</button>
          <button type="button" data-role="copy-embed" class="hx-secondary">Copy embed code</button>
        </div>
        <textarea data-role="embed-code" rows="5" readonly hidden aria-label="Embed code"></textarea>
      </div>
    </section>
    <section class="hx-results" aria-label="${title}: results">
      <table data-part="scoreboard" data-role="scoreboard" class="hx-scoreboard">
        <caption data-role="scoreboard-title">Discounted return so far</caption>
        <thead><tr><th scope="col">policy</th><th scope="col" class="num">t</th><th scope="col" class="num">discounted return</th><th scope="col" class="num">queries</th></tr></thead><tbody></tbody>
      </table>
      <table data-part="teachers" data-role="teachers" class="hx-scoreboard hx-teachers">
        <caption data-role="teachers-title">The teachers, and what the first policy believes about them</caption>
        <thead><tr><th scope="col">teacher</th><th scope="col">true &beta;</th><th scope="col" class="num">cost</th><th scope="col" class="num">mean &beta;</th><th scope="col" class="num">P(true &beta;)</th><th scope="col" class="num">queries</th></tr></thead><tbody></tbody>
      </table>
      <table data-part="beliefs" data-role="beliefs" class="hx-scoreboard hx-beliefs">
        <caption data-role="beliefs-title">What the first policy believes about each item's utility</caption>
        <thead><tr><th scope="col">item</th><th scope="col">probability of each utility level (shaded; the true level outlined)</th></tr></thead><tbody></tbody>
      </table>
      <label data-part="scrub" class="hx-scrub">Step shown <input data-role="scrub" type="range" min="0" max="0" value="0" step="1">
        <output data-role="scrub-value">live</output> <button type="button" data-role="live" class="hx-secondary">Follow</button></label>
      ${EPISODE_PLOTS.map((p) => figure(p)).join('')}
      ${figure(SEEDS_PLOT, true)}
      <section data-part="planner" class="hx-planner" aria-label="${title}: inside the planner">
        <h2 data-role="planner-title">Inside the first policy</h2>
        <p data-role="insight-summary"></p>
        <table data-role="insight"><thead><tr><th scope="col">action</th><th scope="col" class="num">value (Q)</th><th scope="col" class="num">visits</th></tr></thead><tbody></tbody></table>
        <p data-role="insight-path"></p>
      </section>
      <section data-part="log" class="hx-log" aria-label="${title}: what happened">
        <h2 data-role="log-title">What happened (first policy)</h2>
        <ol data-role="log" reversed tabindex="0" aria-label="The steps, newest first (scrolls)"></ol>
      </section>
    </section>
  </div>`;
}
