// Module worker that runs the toricut WASM core, so parsing, diagnosis and
// decomposition never block the page.
//
// Protocol (every message is {type, id, ...}):
//   in:  {type:'init', wasmUrl}                                    once, first
//        {type:'info'|'decompose', id, bytes: Uint8Array, name, options: JSON text}
//        {type:'generate', id, kind, params: JSON text}
//        {type:'read', id, bytes: Uint8Array, name, options: JSON text}
//        {type:'version', id}
//   out: {type:'progress', id, stage, fraction}   at most every 40 ms, and on every stage change
//        {type:'result', id, reply: JSON text}    info / decompose (parsed by toricut.js)
//        {type:'result', id, value}               generate / read / version (typed arrays transferred)
//        {type:'error', id, code, message}        the call failed outside the core's own checks
//        {type:'fatal', message}                  the core aborted (e.g. out of memory): the owner
//                                                 terminates this worker and starts a fresh one
// Cancel is not a message: the owner terminates the worker (three.js DRACOLoader's pattern).
import createToricutCore from './wasm/toricut_core.js';

let corePromise = null;
const queue = [];

function loadCore(wasmUrl) {
  const settings = {};
  if (wasmUrl) settings.locateFile = (file) => (file.endsWith('.wasm') ? wasmUrl : file);
  return createToricutCore(settings);
}

function progressReporter(id) {
  let lastStage = '';
  let lastTime = 0;
  return (stage, fraction) => {
    const now = performance.now();
    if (stage === lastStage && now - lastTime < 40 && fraction < 1) return;
    lastStage = stage;
    lastTime = now;
    postMessage({ type: 'progress', id, stage: String(stage), fraction: Number(fraction) });
  };
}

function typedTransfers(value) {
  const list = [];
  if (value && typeof value === 'object') {
    for (const key of Object.keys(value)) {
      const v = value[key];
      if (ArrayBuffer.isView(v) && v.byteOffset === 0 && v.byteLength === v.buffer.byteLength) list.push(v.buffer);
    }
  }
  return list;
}

function run(core, msg) {
  switch (msg.type) {
    case 'info':
      postMessage({ type: 'result', id: msg.id, reply: core.info(msg.bytes, msg.name, msg.options) });
      break;
    case 'decompose':
      postMessage({ type: 'result', id: msg.id,
        reply: core.decompose(msg.bytes, msg.name, msg.options, progressReporter(msg.id)) });
      break;
    case 'generate': {
      let value = core.generate(msg.kind, msg.params);
      if (typeof value === 'string') value = JSON.parse(value);
      postMessage({ type: 'result', id: msg.id, value }, typedTransfers(value));
      break;
    }
    case 'read': {
      const value = core.read(msg.bytes, msg.name, msg.options);
      postMessage({ type: 'result', id: msg.id, value }, typedTransfers(value));
      break;
    }
    case 'version':
      postMessage({ type: 'result', id: msg.id, value: core.version() });
      break;
    default:
      postMessage({ type: 'error', id: msg.id, code: 'invalid_argument', message: 'Unknown request ' + msg.type });
  }
}

async function handle(msg) {
  let core;
  try {
    core = await corePromise;
  } catch (e) {
    postMessage({ type: 'error', id: msg.id, code: 'load_failed',
      message: 'The decomposition engine (WebAssembly) could not be loaded: ' + (e && e.message ? e.message : e) });
    return;
  }
  try {
    run(core, msg);
  } catch (e) {
    // A C++ exception never crosses the binding (it returns {ok:false}); anything thrown
    // here is an abort of the module (out of memory, a trap), which leaves it unusable.
    postMessage({ type: 'fatal', message: String(e && e.message ? e.message : e) });
  }
}

// The browser compiles WebAssembly quickly first (baseline code) and optimises a
// function only once it has run a while; a long call keeps running the baseline
// code it started in. So the first real mesh ran the slow code in every stage the
// page waits for (reading, diagnosis, the result's JSON) and the first file's page
// overhead was ~150 ms more than a later file's (docs/benchmark.md "Page overhead").
// Right after loading, the worker therefore reads + diagnoses and decomposes a
// genus-3 chain of 10.8k triangles (not the benchmark's mesh: another genus and
// size), enough work for the hot functions to be optimised, while the user is still
// choosing a file; the page says it is ready after that (about a second on a busy
// 2-core machine). A smaller warm-up (a 1.2k-triangle double torus, as before)
// left most of the gap.
const warmUpShape = { kind: 'chain', params: { k: 3, resolution: 60 } };

function warmUp(core) {
  const mesh = core.generate(warmUpShape.kind, JSON.stringify(warmUpShape.params));
  if (!mesh || !mesh.ok) return;
  const lines = [`OFF\n${mesh.positions.length / 3} ${mesh.triangles.length / 3} 0`];
  for (let i = 0; i < mesh.positions.length; i += 3) lines.push(`${mesh.positions[i]} ${mesh.positions[i + 1]} ${mesh.positions[i + 2]}`);
  for (let i = 0; i < mesh.triangles.length; i += 3) lines.push(`3 ${mesh.triangles[i]} ${mesh.triangles[i + 1]} ${mesh.triangles[i + 2]}`);
  const bytes = new TextEncoder().encode(lines.join('\n'));
  core.read(bytes, 'warm-up.off', '{"diagnose":true}');
  core.decompose(bytes, 'warm-up.off', '{}', () => {});
}

self.onmessage = (event) => {
  const msg = event.data || {};
  if (msg.type === 'init') {
    corePromise = loadCore(msg.wasmUrl).then((core) => {
      try {
        warmUp(core);
      } catch {
        // An abort here would abort the first request too, which then reports it.
      }
      return core;
    });
    corePromise.catch(() => {}); // reported per request
    while (queue.length) handle(queue.shift());
    return;
  }
  if (!corePromise) queue.push(msg);
  else handle(msg);
};
