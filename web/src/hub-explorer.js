// <hub-explorer>: the explorer as one element in anyone's page.
//
//   <script type="module" src=".../hub-explorer.js"></script>
//   <hub-explorer scenario="fruit" policies="ats-posterior; myopic" steps="200" hide="editor,share"></hub-explorer>
//
// Attributes are the explorer's URL parameters (lib/params.js, docs/EMBEDDING.md), plus `label` (names
// the widget for screen readers) and `version` (the hublab version the snippet was made for: a
// different one loaded shows a notice). Nothing loads until the element comes near the viewport:
// then its code, uPlot and, for the first widget, the worker with the WebAssembly module, which
// every widget on the page shares. Autoplay never happens under prefers-reduced-motion. A run
// playing pauses while the widget is off screen or its tab hidden, and plays on when seen again.
const here = new URL('./', import.meta.url);

function addStyles() {
  if (document.querySelector('link[data-hub-explorer]')) return;
  for (const file of ['vendor/uPlot.min.css', 'explorer.css']) {
    const link = document.createElement('link');
    link.rel = 'stylesheet';
    link.href = new URL(file, here).href;
    link.dataset.hubExplorer = '';
    document.head.append(link);
  }
}

class HubExplorerElement extends HTMLElement {
  #observer = null;
  #view = null;
  #started = false;
  #mount = null;   // the mount under way or done; a new one (or none) once the element leaves the page

  connectedCallback() {
    if (this.#started) return;
    if (!this.hasChildNodes()) {
      const placeholder = document.createElement('p');
      placeholder.className = 'hub-explorer-placeholder';
      placeholder.textContent = `${this.getAttribute('label') ?? 'hublab explorer'}: loads when scrolled into view.`;
      this.append(placeholder);
    }
    this.#observer = new IntersectionObserver((entries) => {
      if (entries.some((e) => e.isIntersecting)) this.#start();
    }, { rootMargin: '200px 0px' });
    // A page opened at a #fragment scrolls there once it has loaded: watching
    // before that would start the widgets at the top of the page, out of sight.
    if (location.hash && document.readyState !== 'complete') addEventListener('load', () => this.isConnected && this.#observer?.observe(this), { once: true });
    else this.#observer.observe(this);
  }

  disconnectedCallback() {
    this.#observer?.disconnect();
    this.#view?.destroy();
    this.#view = null;
    this.#started = false;
    this.#mount = null;   // a view still mounting sees this and destroys itself (#start)
  }

  // What a reader sees when the figure cannot run: why, and a link to the same experiment in hublab's page.
  #fallback(text, query) {
    const box = document.createElement('div');
    box.className = 'hub-explorer-fallback';
    box.setAttribute('role', 'alert');
    const p = document.createElement('p');
    p.textContent = text;
    const a = document.createElement('a');
    a.href = new URL(`index.html${query ? `?${query}` : ''}`, here).href;
    a.textContent = 'Open this experiment in the hublab explorer';
    box.append(p, a);
    this.replaceChildren(box);
  }

  // The view, once started (for scripts and tests).
  get view() { return this.#view; }

  async #start() {
    if (this.#started) return;
    this.#started = true;
    const mount = (this.#mount = {});
    this.#observer.disconnect();
    addStyles();
    let modules;
    try {
      modules = await Promise.all([import('./lib/explorer.js'), import('./lib/params.js')]);
    } catch (error) {   // its code did not load (blocked, or a host without CORS for another origin's page)
      this.#fallback(`The interactive figure could not load its code (${error.message}).`, '');
      return;
    }
    const [{ mountExplorer }, { readAttributes, toQuery }] = modules;
    const { config, problems } = readAttributes(this);
    const root = document.createElement('div');
    root.className = 'hx-compact';
    root.setAttribute('role', 'region');
    root.setAttribute('aria-label', this.getAttribute('label') ?? 'hublab explorer');
    this.replaceChildren(root);
    const view = await mountExplorer(root, config, { problems, title: this.getAttribute('label') ?? 'hublab explorer', baseUrl: here.href, pauseUnseen: true,
      onFailure: (text) => this.#fallback(text, toQuery(config)) });
    if (this.#mount !== mount) {   // taken off the page while it was mounting
      view.destroy();
      return;
    }
    this.#view = view;
    const wanted = this.getAttribute('version');
    if (wanted && wanted !== this.#view.version) this.#view.notice(`This widget was made for hublab ${wanted}; the page loaded ${this.#view.version}.`);
    this.dispatchEvent(new CustomEvent('hub-explorer-ready', { bubbles: true }));
  }
}

if (!customElements.get('hub-explorer')) customElements.define('hub-explorer', HubExplorerElement);
