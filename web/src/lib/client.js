// The page's side of the worker: one Worker (one WebAssembly module instance)
// shared by every explorer view on the page, messages routed by session id.
// cancel() terminates the worker outright (a planner step cannot be
// interrupted from outside) and starts a fresh one; every view is told and
// reopens its own configuration.

let nextId = 1;

// A module of one function returning a v128 constant: it validates only where
// the browser has wasm SIMD (the explorer's main module is built with it).
const SIMD_PROBE = new Uint8Array([0x00, 0x61, 0x73, 0x6d, 0x01, 0x00, 0x00, 0x00,   // magic, version 1
  0x01, 0x05, 0x01, 0x60, 0x00, 0x01, 0x7b,                                         // types: () -> v128
  0x03, 0x02, 0x01, 0x00,                                                           // one function of type 0
  0x0a, 0x16, 0x01, 0x14, 0x00, 0xfd, 0x0c, ...new Array(16).fill(0), 0x0b]);      // its body: v128.const 0, end
export const hasWasmSimd = () => { try { return WebAssembly.validate(SIMD_PROBE); } catch { return false; } };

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
  #failure = null;      // the module's load error, once it came: a view that connects later hears it too
  #waiting = [];

  // url: the worker; without wasm SIMD it loads the module built without it (worker.js?simd=0).
  constructor(url = new URL('./worker.js', import.meta.url)) {
    this.#url = new URL(url);
    if (!hasWasmSimd()) this.#url.searchParams.set('simd', '0');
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
        this.#failure = data;
        for (const handler of this.#views.values()) handler(data);
        return;
      }
      this.#views.get(data.id)?.(data);
    };
    this.#worker.onerror = (e) => {
      const failure = { type: 'error', message: `the worker failed: ${e.message ?? 'unknown error'}`, field: 'worker' };
      if (!this.#ready) this.#failure = failure;
      for (const handler of this.#views.values()) handler(failure);
    };
  }

  // The 'ready' message ({version, presets, policies}) once the module is loaded.
  ready() { return this.#ready ? Promise.resolve(this.#ready) : new Promise((resolve) => this.#waiting.push(resolve)); }

  // A view's channel: send(message) adds its id; handler gets its messages.
  connect(handler) {
    const id = nextId++;
    this.#views.set(id, handler);
    if (this.#failure) { const failure = this.#failure; queueMicrotask(() => handler(failure)); }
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
