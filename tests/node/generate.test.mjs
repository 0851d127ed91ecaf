// The WASM module's generate(): the same meshes as the native `toricut generate`,
// returned as plain typed-array copies that survive heap growth, and errors as
// {ok:false, code, message} values.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { mkdtemp, rm } from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import { loadCore } from './load.mjs';
import { requireCli, runCliOk } from './native.mjs';

// [kind, params]: params as JSON for the module and as --name value for the CLI.
const kCases = [
  ['torus', {}],
  ['plate', { holes: 3 }],
  ['grid', { rows: 2, cols: 2 }],
  ['chain', { k: 3 }],
  ['trefoil', {}],
  ['rings', {}],
  ['dumbbell', {}],
  ['torus', { noise: 0.1 }],
];

let core;
let tmp;

before(async () => {
  requireCli();
  core = await loadCore();
  tmp = await mkdtemp(path.join(os.tmpdir(), 'toricut-generate-'));
});

after(async () => {
  if (tmp) await rm(tmp, { recursive: true, force: true });
});

// Reads the vertices and triangles of an OBJ written by the CLI.
function readObj(file) {
  const positions = [];
  const triangles = [];
  for (const line of readFileSync(file, 'utf8').split('\n')) {
    const fields = line.trim().split(/\s+/);
    if (fields[0] === 'v') positions.push(...fields.slice(1, 4).map(Number));
    if (fields[0] === 'f') {
      assert.equal(fields.length, 4, `a generated mesh has triangles only: ${line}`);
      triangles.push(...fields.slice(1).map((f) => Number(f.split('/')[0]) - 1));
    }
  }
  return { positions, triangles };
}

function assertValidMesh(mesh, what) {
  assert.equal(mesh.ok, true, `${what}: ${mesh.message}`);
  assert.ok(mesh.positions instanceof Float64Array, `${what}: positions is a Float64Array`);
  assert.ok(mesh.triangles instanceof Int32Array, `${what}: triangles is an Int32Array`);
  assert.equal(mesh.positions.length % 3, 0);
  assert.equal(mesh.triangles.length % 3, 0);
  assert.ok(mesh.triangles.length > 0, `${what}: no triangles`);
  const vertices = mesh.positions.length / 3;
  for (const v of mesh.triangles) assert.ok(v >= 0 && v < vertices, `${what}: index ${v} out of range`);
  for (const x of mesh.positions) assert.ok(Number.isFinite(x), `${what}: non-finite coordinate`);
}

for (const [kind, params] of kCases) {
  const label = `${kind} ${JSON.stringify(params)}`;
  test(`WasmGenerateEqualsNativeGenerate ${label}`, () => {
    const mesh = core.generate(kind, JSON.stringify(params));
    assertValidMesh(mesh, label);
    const file = path.join(tmp, `${kind}-${Object.keys(params).join('-') || 'default'}.obj`);
    const cliParams = Object.entries(params).flatMap(([name, value]) => [`--${name}`, String(value)]);
    runCliOk(['generate', kind, ...cliParams, '-o', file]);
    const native = readObj(file);
    assert.deepEqual(Array.from(mesh.triangles), native.triangles, `${label}: triangles differ`);
    assert.equal(mesh.positions.length, native.positions.length, `${label}: vertex count differs`);
    // The OBJ is text: compare the coordinates to the precision a writer keeps.
    let worst = 0;
    for (let i = 0; i < native.positions.length; i++) {
      worst = Math.max(worst, Math.abs(mesh.positions[i] - native.positions[i]));
    }
    assert.ok(worst < 1e-6, `${label}: coordinates differ by ${worst}`);
  });
}

test('GeneratedArraysSurviveHeapGrowth', () => {
  const small = core.generate('torus', '{}');
  assertValidMesh(small, 'torus');
  const positions = Array.from(small.positions);
  const bufferBefore = small.positions.buffer;
  const heapBefore = core.HEAP8.buffer.byteLength;
  // ~140k triangles: several MB of mesh plus the generator's scratch, so the heap must grow.
  const large = core.generate('grid', JSON.stringify({ rows: 8, cols: 8, resolution: 12 }));
  assertValidMesh(large, 'large grid');
  assert.ok(large.triangles.length > 50 * small.triangles.length);
  assert.ok(core.HEAP8.buffer.byteLength > heapBefore, `the heap did not grow (${heapBefore} bytes)`);
  assert.equal(small.positions.buffer, bufferBefore);
  assert.equal(small.positions.byteLength, positions.length * 8, 'the copy was detached');
  assert.deepEqual(Array.from(small.positions), positions);
});

test('GenerateReportsErrorsAsValues', () => {
  const cases = [
    ['no-such-kind', '{}', null],
    ['torus', '{"nu": "many"}', 'invalid_argument'],
    ['torus', '[1, 2]', 'invalid_argument'],
    ['torus', '{not json', 'invalid_argument'],
  ];
  for (const [kind, params, code] of cases) {
    let result;
    assert.doesNotThrow(() => {
      result = core.generate(kind, params);
    }, `generate(${kind}, ${params}) threw`);
    assert.equal(result.ok, false, `generate(${kind}, ${params})`);
    assert.equal(typeof result.code, 'string');
    assert.ok(result.message.length > 0);
    if (code) assert.equal(result.code, code);
    assert.equal(result.positions, undefined);
  }
});
