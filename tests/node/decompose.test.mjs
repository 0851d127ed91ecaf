// The WASM module's decompose() labels every triangle exactly as the native
// `toricut decompose FILE --json` does, reports progress, and returns errors as
// values. Skipped, with a message, only while no build defines
// toricut::decomposeJson; once the native build or core/api's sources define it,
// a module without decompose() is a failure, so CI cannot skip it silently.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync } from 'node:fs';
import { mkdtemp, rm, writeFile } from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import { loadCore } from './load.mjs';
import { cgalMeshes, nativeDefinesDecomposeJson, requireCli, runCli, runCliOk, sourceDefinesDecomposeJson } from './native.mjs';

const kStages = new Set(['read', 'diagnose', 'curvature', 'cycles', 'classify', 'geodesics', 'cuts', 'verify']);

let core;
let tmp;
let skipReason = false;

before(async () => {
  requireCli();
  core = await loadCore();
  tmp = await mkdtemp(path.join(os.tmpdir(), 'toricut-decompose-'));
  if (typeof core.decompose !== 'function') {
    const native = nativeDefinesDecomposeJson();
    const source = sourceDefinesDecomposeJson();
    if (native || source) {
      throw new Error(`toricut::decomposeJson is defined (${native ? 'native build' : ''}${native && source ? ', ' : ''}` +
        `${source ? 'core/api sources' : ''}) but the WASM module exports no decompose(): rebuild build-wasm ` +
        '(npm run build:wasm); if it persists, wasm/CMakeLists.txt\'s source scan missed the definition');
    }
    skipReason = 'core/api does not define toricut::decomposeJson yet, so the WASM module exports no decompose()';
  }
});

after(async () => {
  if (tmp) await rm(tmp, { recursive: true, force: true });
});

// Timings are the only fields allowed to differ between two runs.
function withoutTimings(value) {
  if (Array.isArray(value)) return value.map(withoutTimings);
  if (value && typeof value === 'object') {
    return Object.fromEntries(Object.entries(value)
      .filter(([key]) => !/(time|seconds|elapsed|duration|ms)$/i.test(key))
      .map(([key, v]) => [key, withoutTimings(v)]));
  }
  return value;
}

function nativeDecompose(file) {
  const { status, stdout, stderr } = runCli(['decompose', file, '--json']);
  assert.ok(status === 0 || status === 1, `toricut decompose ${file} --json exited ${status}: ${stderr}`);
  return JSON.parse(stdout);
}

function wasmDecompose(file, progress = () => {}) {
  const result = core.decompose(new Uint8Array(readFileSync(file)), file, '{}', progress);
  assert.equal(typeof result, 'string');
  return JSON.parse(result);
}

function generated(name, args) {
  return () => {
    const file = path.join(tmp, name);
    runCliOk(['generate', ...args, '-o', file]);
    return file;
  };
}

const kFixtures = [
  ['plate-2.obj', generated('plate-2.obj', ['plate', '--holes', '2'])],
  ['chain-3.off', generated('chain-3.off', ['chain', '--k', '3'])],
  ['rings.obj', generated('rings.obj', ['rings'])],
  ['eight.off', () => {
    const file = path.join(cgalMeshes, 'eight.off');
    assert.ok(existsSync(file), `${file} missing: run scripts/setup.sh`);
    return file;
  }],
];

for (const [name, makeFile] of kFixtures) {
  test(`WasmDecomposeLabelsEqualNativeLabels ${name}`, (t) => {
    if (skipReason) return t.skip(skipReason);
    const file = makeFile();
    const native = nativeDecompose(file);
    const stages = [];
    const wasm = wasmDecompose(file, (stage, fraction) => stages.push([stage, fraction]));
    assert.equal(wasm.ok, true, `${name}: ${wasm.message}`);
    assert.equal(native.ok, true, `${name}: ${native.message}`);
    assert.ok(Array.isArray(wasm.labels), `${name}: no labels array in ${Object.keys(wasm)}`);
    assert.deepEqual(wasm.labels, native.labels, `${name}: labels differ`);
    assert.deepEqual(withoutTimings(wasm), withoutTimings(native), `${name}: results differ beyond labels`);
    assert.ok(stages.length > 0, 'no progress reported');
    for (const [stage, fraction] of stages) {
      assert.ok(kStages.has(stage), `unknown progress stage ${stage}`);
      assert.ok(fraction >= 0 && fraction <= 1, `progress fraction ${fraction} outside [0,1]`);
    }
  });
}

test('DecomposeReportsErrorsAsValues', async (t) => {
  if (skipReason) return t.skip(skipReason);
  const cases = [
    ['empty.obj', Buffer.alloc(0)],
    ['sphere-like.obj', Buffer.from('v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n')],
  ];
  for (const [name, bytes] of cases) {
    const file = path.join(tmp, name);
    await writeFile(file, bytes);
    let wasm;
    assert.doesNotThrow(() => {
      wasm = wasmDecompose(file);
    }, `${name}: decompose threw`);
    assert.equal(wasm.ok, false, name);
    assert.equal(typeof wasm.code, 'string');
    assert.ok(wasm.message.length > 0);
    assert.deepEqual(withoutTimings(wasm), withoutTimings(nativeDecompose(file)), `${name}: error differs from native`);
  }
});
