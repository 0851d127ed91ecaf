// Run by `npm pack` / `npm publish` (package.json "prepack"): the package ships the
// built WebAssembly module (web/wasm/, gitignored), so refuse to pack without it.
import { existsSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const missing = ['web/wasm/toricut_core.js', 'web/wasm/toricut_core.wasm'].filter((f) => !existsSync(path.join(root, f)));
if (missing.length) {
  console.error(`toricut: ${missing.join(' and ')} missing: build the module first (bash scripts/build.sh wasm).`);
  process.exit(1);
}
