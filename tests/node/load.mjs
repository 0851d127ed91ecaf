// Loads the WebAssembly module (web/wasm/toricut_core.js, copied there by
// `npm run build`) under Node. The module is built for web/worker only (see
// wasm/CMakeLists.txt), so Node passes the .wasm bytes itself: Node's fetch
// cannot load a file path.
//   import { loadCore } from './load.mjs';
//   const core = await loadCore();
//   JSON.parse(core.info(bytes, 'x.obj', '{}'));
import { readFile } from 'node:fs/promises';
import { fileURLToPath, pathToFileURL } from 'node:url';
import path from 'node:path';

export const repoRoot = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
export const wasmDir = process.env.TORICUT_WASM_DIR
  ? path.resolve(process.env.TORICUT_WASM_DIR)
  : path.join(repoRoot, 'web', 'wasm');

export async function loadCore(dir = wasmDir) {
  const { default: createToricutCore } = await import(pathToFileURL(path.join(dir, 'toricut_core.js')).href);
  const wasmBinary = await readFile(path.join(dir, 'toricut_core.wasm'));
  return createToricutCore({ wasmBinary });
}
