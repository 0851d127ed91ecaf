// The WASM module's decompose() labels every triangle exactly as the native
// `toricut decompose FILE --json -` does, reports progress, and returns errors as
// values. Skipped, with a message, only while no build defines
// toricut::decomposeJson; once the native build or core/api's sources define it,
// a module without decompose() is a failure, so CI cannot skip it silently.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync } from 'node:fs';
import { mkdtemp, rm, writeFile } from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import { isDeepStrictEqual } from 'node:util';
import { loadCore, repoRoot } from './load.mjs';
import { cgalMeshes, nativeDefinesDecomposeJson, requireCli, runCli, runCliOk, sourceDefinesDecomposeJson } from './native.mjs';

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
      .filter(([key]) => !/^timings?$|seconds$|elapsed|duration/i.test(key))
      .map(([key, v]) => [key, withoutTimings(v)]));
  }
  return value;
}

function runNativeDecompose(file) {
  const { status, stdout, stderr } = runCli(['decompose', file, '--json', '-', '--quiet']);
  assert.ok(status === 0 || status === 1, `toricut decompose ${file} --json - exited ${status}: ${stderr}`);
  return { status, stdout, stderr };
}

function nativeDecompose(file) {
  return JSON.parse(runNativeDecompose(file).stdout);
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

// One native and one WASM run per fixture, shared by the tests below.
const runs = new Map();
function runBoth(name, makeFile) {
  if (!runs.has(name)) {
    const file = makeFile();
    const stages = [];
    const wasm = wasmDecompose(file, (stage, fraction) => stages.push([stage, fraction]));
    runs.set(name, { native: nativeDecompose(file), wasm, stages });
  }
  return runs.get(name);
}

// The stage names api.h documents for ProgressFn (its "// Progress:" comment).
function documentedStages() {
  const header = readFileSync(path.join(repoRoot, 'core', 'api', 'api.h'), 'utf8').split('\n');
  const start = header.findIndex((line) => line.startsWith('// Progress:'));
  assert.ok(start >= 0, 'core/api/api.h no longer documents the progress stages');
  let comment = '';
  for (let i = start; i < header.length && header[i].startsWith('//'); i++) comment += header[i];
  return new Set([...comment.matchAll(/"([a-z_]+)"/g)].map((m) => m[1]));
}

for (const [name, makeFile] of kFixtures) {
  test(`WasmDecomposeLabelsEqualNativeLabels ${name}`, (t) => {
    if (skipReason) return t.skip(skipReason);
    const { native, wasm } = runBoth(name, makeFile);
    assert.equal(native.ok, true, `${name}: native: ${native.message}`);
    assert.equal(wasm.ok, true, `${name}: wasm: ${wasm.message}`);
    assert.ok(Array.isArray(wasm.labels), `${name}: no labels array in ${Object.keys(wasm)}`);
    assert.equal(wasm.labels.length, native.labels.length, `${name}: label counts differ`);
    const firstDiff = wasm.labels.findIndex((label, i) => label !== native.labels[i]);
    assert.equal(firstDiff, -1, `${name}: labels differ first at triangle ${firstDiff}`);
    assert.equal(wasm.numParts, native.numParts);
    assert.deepEqual(wasm.certificate, native.certificate, `${name}: certificates differ`);
  });

  // api.h promises byte-identical documents from the CLI and the binding;
  // timings are the only fields allowed to differ.
  test(`WasmDecomposeJsonEqualsNativeJson ${name}`, (t) => {
    if (skipReason) return t.skip(skipReason);
    const { native, wasm } = runBoth(name, makeFile);
    const a = withoutTimings(wasm);
    const b = withoutTimings(native);
    const differing = [...new Set([...Object.keys(a), ...Object.keys(b)])]
      .filter((key) => !isDeepStrictEqual(a[key], b[key]));
    assert.deepEqual(differing, [], `${name}: fields differ between WASM and native: ${differing.join(', ')}`);
  });

  test(`DecomposeProgressUsesTheDocumentedStages ${name}`, (t) => {
    if (skipReason) return t.skip(skipReason);
    const { stages } = runBoth(name, makeFile);
    const documented = documentedStages();
    assert.ok(stages.length > 0, 'no progress reported');
    for (const [stage, fraction] of stages) {
      assert.ok(documented.has(stage), `progress stage "${stage}" is not among api.h's ${[...documented].join(', ')}`);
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
    // The CLI prints the JSON document for decomposition errors, but only a
    // "toricut: FILE: message" line for read errors: compare what it gives.
    const native = runNativeDecompose(file);
    assert.equal(native.status, 1, `${name}: the CLI should fail too`);
    if (native.stdout.trim()) {
      assert.deepEqual(withoutTimings(wasm), withoutTimings(JSON.parse(native.stdout)), `${name}: error differs`);
    } else {
      assert.ok(native.stderr.includes(wasm.message), `${name}: CLI said ${native.stderr.trim()}, WASM ${wasm.message}`);
    }
  }
});

// With {"trace": true} the document carries the seed and min-cut stages'
// diagnostics (the lines of the CLI's --trace), also when it is a failure, so a
// failing run can be read from Node or the page; without it, no trace.
test('TraceIsGivenOnRequestAlsoWithAFailure', async (t) => {
  if (skipReason) return t.skip(skipReason);
  const double = generated('trace-double.off', ['chain', '--k', '2'])();
  const bytes = new Uint8Array(readFileSync(double));
  const plain = JSON.parse(core.decompose(bytes, double, '{}', null));
  assert.equal(plain.trace, undefined);
  const traced = JSON.parse(core.decompose(bytes, double, '{"trace":true}', null));
  assert.equal(traced.ok, true);
  assert.ok(traced.trace.some((l) => /seeds: 2 of 2/.test(l)), traced.trace.join('\n'));
  assert.deepEqual(withoutTimings({ ...traced, trace: undefined, options: undefined }),
    withoutTimings({ ...plain, trace: undefined, options: undefined }), 'tracing changes nothing else');
  // A coarse 6 x 6 grid plate with no refinement allowed: the seeds do not fit.
  const grid = generated('trace-grid.off', ['grid', '--rows', '6', '--cols', '6', '--s', '1'])();
  const failed = JSON.parse(core.decompose(new Uint8Array(readFileSync(grid)), grid, '{"trace":true,"maxRefinements":0}', null));
  assert.equal(failed.ok, false);
  assert.equal(failed.code, 'split_failed');
  assert.ok(failed.trace.some((l) => /seeds: \d+ of 36/.test(l)), failed.trace.join('\n'));
});
