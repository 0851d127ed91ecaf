// Embeddable toricut API: diagnose and decompose a triangle mesh into tori.
//
//   import { createToricut } from './toricut.js';
//   const tc = await createToricut();                 // browser: runs the core in a module worker
//   const info = await tc.info(bytes, 'eight.off');   // {ok:true, ...} or {ok:false, code, message}
//   const mesh = await tc.read(bytes, 'eight.off');   // the core's mesh: {ok, positions, triangles}
//   const res = await tc.decompose(bytes, 'eight.off', { alpha: 1, beta: 0.5 },
//                                  (stage, fraction) => console.log(stage, fraction));
//   tc.dispose();
//
// In the browser every call is a message to one worker (web/worker.js); cancel()
// terminates that worker and starts a fresh one, so a long job never blocks the page.
// In Node there is no worker: the WASM module is loaded in-process (same functions,
// same results). All functions resolve with plain data and never reject for a bad
// mesh: failures are {ok:false, code, message}; cancellation resolves
// {ok:false, code:'cancelled'}; a crashed or out-of-memory core resolves
// {ok:false, code:'out_of_memory' | 'worker_failed'} and the next call gets a fresh core.

/** Default decompose options (README "Options"). */
export const defaultOptions = Object.freeze({ alpha: 4, beta: 0.5, disjoint: false, weldTolerance: 0, smoothBorders: false });

const isNode = typeof process !== 'undefined' && process.versions != null && process.versions.node != null &&
  typeof window === 'undefined' && typeof WorkerGlobalScope === 'undefined';

function toBytes(data) {
  if (data instanceof Uint8Array) return data;
  if (data instanceof ArrayBuffer) return new Uint8Array(data);
  if (ArrayBuffer.isView(data)) return new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
  throw new TypeError('toricut: bytes must be a Uint8Array, ArrayBuffer or typed array');
}

function parseReply(reply) {
  if (typeof reply !== 'string') return reply;
  try {
    return JSON.parse(reply);
  } catch (e) {
    return { ok: false, code: 'bad_reply', message: 'The core returned malformed JSON: ' + e.message };
  }
}

function crashReply(error) {
  const text = String((error && (error.message || error)) || 'unknown error');
  // Emscripten reports a failed memory growth as an abort mentioning memory / OOM.
  if (/memory|OOM|Cannot enlarge/i.test(text)) {
    return { ok: false, code: 'out_of_memory', message: 'The mesh needs more memory than this browser tab can give (' + text + ').' };
  }
  return { ok: false, code: 'worker_failed', message: 'The decomposition engine stopped unexpectedly: ' + text };
}

// decompose takes every option; info only the reading ones (unknown keys are errors in the core).
function optionsJson(options) {
  return JSON.stringify({ ...defaultOptions, ...(options || {}) });
}

function infoOptionsJson(options) {
  const o = options || {};
  return JSON.stringify({ weldTolerance: o.weldTolerance !== undefined ? o.weldTolerance : defaultOptions.weldTolerance });
}

// read: the reading options, and `diagnose` (the core then adds `info`, the diagnosis of the same reading).
function readOptionsJson(options) {
  const o = options || {};
  const json = JSON.parse(infoOptionsJson(o));
  if (o.diagnose) json.diagnose = true;
  return JSON.stringify(json);
}

// The core gives `info` as its JSON text: parsed like info()'s reply.
function withParsedInfo(value) {
  if (value && typeof value.info === 'string') value.info = parseReply(value.info);
  return value;
}

// ---------------------------------------------------------------- Node: in-process core
async function createInProcess({ wasmUrl } = {}) {
  const fs = await import('node:fs/promises');
  const coreUrl = new URL('./wasm/toricut_core.js', import.meta.url);
  const wasmLocation = wasmUrl ? new URL(wasmUrl, import.meta.url) : new URL('./wasm/toricut_core.wasm', import.meta.url);
  const { default: createToricutCore } = await import(coreUrl.href);
  const wasmBinary = await fs.readFile(wasmLocation);
  let core = null;
  const load = async () => {
    if (!core) core = await createToricutCore({ wasmBinary });
    return core;
  };
  await load();
  const guarded = async (fn) => {
    try {
      return await fn(await load());
    } catch (e) {
      core = null; // an aborted module cannot be reused
      return crashReply(e);
    }
  };
  return {
    info: (bytes, name, options) =>
      guarded(async (c) => parseReply(c.info(toBytes(bytes), String(name || ''), infoOptionsJson(options)))),
    decompose: (bytes, name, options, onProgress) =>
      guarded(async (c) => parseReply(c.decompose(toBytes(bytes), String(name || ''), optionsJson(options),
        (stage, fraction) => { if (onProgress) onProgress(stage, fraction); }))),
    generate: (kind, params) => guarded(async (c) => parseReply(c.generate(String(kind), JSON.stringify(params || {})))),
    read: (bytes, name, options) =>
      guarded(async (c) => withParsedInfo(c.read(toBytes(bytes), String(name || ''), readOptionsJson(options)))),
    version: () => guarded(async (c) => c.version()),
    cancel() { /* calls run synchronously in Node: nothing is ever pending */ },
    dispose() { core = null; },
  };
}

// ---------------------------------------------------------------- browser: module worker
function createWithWorker({ workerUrl, wasmUrl } = {}) {
  const url = workerUrl || new URL('./worker.js', import.meta.url);
  const pending = new Map(); // id -> {resolve, onProgress}
  let nextId = 1;
  let worker = null;
  let disposed = false;

  const settleAll = (reply) => {
    const jobs = [...pending.values()];
    pending.clear();
    for (const job of jobs) job.resolve(reply);
  };

  const spawn = () => {
    worker = new Worker(url, { type: 'module', name: 'toricut-core' });
    worker.onmessage = (event) => {
      const msg = event.data || {};
      const job = pending.get(msg.id);
      if (msg.type === 'progress') {
        if (job && job.onProgress) job.onProgress(msg.stage, msg.fraction);
        return;
      }
      if (msg.type === 'fatal') { // the core aborted: every job in it is lost
        restart(crashReply(msg.message));
        return;
      }
      if (!job) return;
      pending.delete(msg.id);
      if (msg.type === 'result') job.resolve('value' in msg ? msg.value : parseReply(msg.reply));
      else if (msg.type === 'error') job.resolve({ ok: false, code: msg.code || 'worker_failed', message: msg.message });
    };
    worker.onerror = (event) => {
      event.preventDefault();
      restart(crashReply(event.message || 'the worker could not start'));
    };
    worker.onmessageerror = () => restart(crashReply('a message could not be read'));
    worker.postMessage({ type: 'init', wasmUrl: wasmUrl ? String(new URL(wasmUrl, location.href)) : null });
  };

  // After a crash the next call starts a fresh worker (a worker that cannot even
  // load is then not respawned in a loop); cancel starts one at once, so the next
  // job does not wait for the core to compile.
  const restart = (reply, { respawn = false } = {}) => {
    if (worker) worker.terminate();
    worker = null;
    settleAll(reply);
    if (respawn && !disposed) spawn();
  };

  const call = (type, payload, transfer, onProgress) => {
    if (disposed) return Promise.resolve({ ok: false, code: 'disposed', message: 'This toricut instance was disposed.' });
    const id = nextId++;
    return new Promise((resolve) => {
      pending.set(id, { resolve, onProgress });
      if (!worker) spawn();
      worker.postMessage({ type, id, ...payload }, transfer);
    });
  };

  // The bytes are copied before transfer so the caller keeps its buffer.
  const copy = (bytes) => toBytes(bytes).slice();

  spawn();
  return {
    info(bytes, name, options) {
      const b = copy(bytes);
      return call('info', { bytes: b, name: String(name || ''), options: infoOptionsJson(options) }, [b.buffer]);
    },
    decompose(bytes, name, options, onProgress) {
      const b = copy(bytes);
      return call('decompose', { bytes: b, name: String(name || ''), options: optionsJson(options) }, [b.buffer], onProgress);
    },
    generate(kind, params) {
      return call('generate', { kind: String(kind), params: JSON.stringify(params || {}) }, []);
    },
    read(bytes, name, options) {
      const b = copy(bytes);
      return call('read', { bytes: b, name: String(name || ''), options: readOptionsJson(options) }, [b.buffer])
        .then(withParsedInfo);
    },
    version() {
      return call('version', {}, []);
    },
    cancel() {
      restart({ ok: false, code: 'cancelled', message: 'Cancelled.' }, { respawn: true });
    },
    dispose() {
      disposed = true;
      if (worker) worker.terminate();
      worker = null;
      settleAll({ ok: false, code: 'disposed', message: 'This toricut instance was disposed.' });
    },
  };
}

/**
 * Creates a toricut instance. Options: workerUrl (browser; default ./worker.js next to this file),
 * wasmUrl (default ./wasm/toricut_core.wasm next to this file).
 */
export async function createToricut(options = {}) {
  return isNode ? createInProcess(options) : createWithWorker(options);
}
