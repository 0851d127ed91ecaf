// The binding's read(): the core's own reading of a file, which the page shows and
// whose triangles decompose's labels number. Its triangles are the file's faces
// fan-triangulated in file order (core/io/read.h), vertices welded by position, and
// there are exactly as many as decompose returns labels, in every format.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { loadCore } from './load.mjs';
import { createToricut } from '../../web/toricut.js';

const core = await loadCore();
const enc = (text) => new TextEncoder().encode(text);

// A square with a quad and a triangle, one vertex written twice (welded), in OBJ.
const obj = 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 1 0 0\nf 1 2 3 4\nf 6 5 3\n';

test('ReadFanTriangulatesInFileOrderAndWelds', () => {
  const r = core.read(enc(obj), 'square.obj', '{}');
  assert.equal(r.ok, true, r.message);
  assert.equal(r.format, 'obj');
  assert.ok(r.positions instanceof Float64Array && r.triangles instanceof Int32Array);
  assert.equal(r.positions.length / 3, 5, 'the repeated vertex is welded');
  const at = (v) => Array.from(r.positions.subarray(3 * v, 3 * v + 3));
  const tris = [];
  for (let i = 0; i < r.triangles.length; i += 3) tris.push([0, 1, 2].map((j) => at(r.triangles[i + j])));
  assert.deepEqual(tris, [
    [[0, 0, 0], [1, 0, 0], [1, 1, 0]], // quad (1 2 3 4): (v0, v1, v2), (v0, v2, v3)
    [[0, 0, 0], [1, 1, 0], [0, 1, 0]],
    [[1, 0, 0], [2, 0, 0], [1, 1, 0]], // the triangle, its first vertex welded to v2
  ]);
});

test('ReadHasAsManyTrianglesAsDecomposeHasLabelsInEveryFormat', async () => {
  const tc = await createToricut();
  const mesh = await tc.generate('chain', { k: 2 });
  const off = ['OFF', `${mesh.positions.length / 3} ${mesh.triangles.length / 3} 0`];
  const objLines = [];
  for (let i = 0; i < mesh.positions.length; i += 3) {
    const p = `${mesh.positions[i]} ${mesh.positions[i + 1]} ${mesh.positions[i + 2]}`;
    off.push(p);
    objLines.push('v ' + p);
  }
  for (let i = 0; i < mesh.triangles.length; i += 3) {
    off.push(`3 ${mesh.triangles[i]} ${mesh.triangles[i + 1]} ${mesh.triangles[i + 2]}`);
    objLines.push(`f ${mesh.triangles[i] + 1} ${mesh.triangles[i + 1] + 1} ${mesh.triangles[i + 2] + 1}`);
  }
  for (const [name, bytes] of [['chain.off', enc(off.join('\n'))], ['chain.obj', enc(objLines.join('\n'))]]) {
    const read = await tc.read(bytes, name);
    assert.equal(read.ok, true, read.message);
    const result = await tc.decompose(bytes, name);
    assert.equal(result.ok, true, result.message);
    assert.equal(read.triangles.length / 3, result.labels.length, name);
    assert.deepEqual(Array.from(read.triangles), Array.from(mesh.triangles), `${name}: the generator's own triangles`);
  }
});

test('ReadReportsBadInputAsAValue', async () => {
  const tc = await createToricut();
  const bad = await tc.read(enc('OFF\n4 2 0\n0 0 0\n'), 'short.off');
  assert.equal(bad.ok, false);
  assert.equal(typeof bad.code, 'string');
  assert.ok(bad.message.length > 10, bad.message);
  assert.equal(core.read(enc(obj), 'square.obj', '{"alpha":1}').code, 'invalid_argument', 'only weldTolerance');
});
