// The page's side of the worker: one Worker (one WebAssembly module instance)
// shared by every explorer view on the page, messages routed by session id.
// cancel() terminates the worker outright (a planner step cannot be
// interrupted from outside) and starts a fresh one; every view is told and
// reopens its own configuration.

let nextId = 1;

// A module worker from `url`. A page that embeds the widget from another
// origin cannot start a worker from that origin directly, but can start one
// from a blob that imports it (the host must send CORS headers).
function startWorker(url) {
  if (url.origin === location.origin) return new Worker(url, { type: 'module' });
  const blob = new Blob([`import ${JSON.stringify(url.href)};`], { type: 'text/javascript' });
  return new Worker(URL.createObjectURL(blob), { type: 'module' });
}

export class HubClient {
  #url;
  #worker = null;
  #views = new Map();   // id -> handler(message)
  #ready = null;        // the 'ready' message, once it came
  #waiting = [];

  constructor(url = new URL('./worker.js', import.meta.url)) {
    this.#url = url;
    this.#spawn();
  }

  #spawn() {
    this.#ready = null;
    this.#worker = startWorker(this.#url);
    this.#worker.onmessage = ({ data }) => {
      if (data.type === 'ready') {
        this.#ready = data;
        for (const resolve of this.#waiting.splice(0)) resolve(data);
        return;
      }
      if (data.id === null || data.id === undefined) {   // the module did not load: every view hears it
        for (const handler of this.#views.values()) handler(data);
        return;
      }
      this.#views.get(data.id)?.(data);
    };
    this.#worker.onerror = (e) => {
      for (const handler of this.#views.values()) handler({ type: 'error', message: `the worker failed: ${e.message ?? 'unknown error'}`, field: 'worker' });
    };
  }

  // The 'ready' message ({version, presets, policies}) once the module is loaded.
  ready() { return this.#ready ? Promise.resolve(this.#ready) : new Promise((resolve) => this.#waiting.push(resolve)); }

  // A view's channel: send(message) adds its id; handler gets its messages.
  connect(handler) {
    const id = nextId++;
    this.#views.set(id, handler);
    return {
      id,
      send: (message, transfer = []) => this.#worker.postMessage({ ...message, id }, transfer),
      close: () => { this.#worker.postMessage({ type: 'close', id }); this.#views.delete(id); },
    };
  }

  // Stops whatever the worker is doing, for every view: they get {type: 'cancelled'}.
  async cancel() {
    this.#worker.terminate();
    this.#spawn();
    await this.ready();
    for (const handler of this.#views.values()) handler({ type: 'cancelled' });
  }
}

let shared = null;
// The page's one client: every view on a page shares it (and its module instance).
export function sharedClient() {
  shared ??= new HubClient();
  return shared;
}
