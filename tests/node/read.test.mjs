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

// The file's own normals and UVs (core/io/read.h MeshAttributes): per triangle corner,
// in the order of `triangles`, as Float32Arrays; absent when the file has none.
const seamObj = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n' +
  'vt 0 0\nvt 0.5 0\nvt 0 0.5\nvt 0.75 0.25\nvt 1 1\nvt 0.25 0.75\nvn 0 0 1\nvn 0 0.6 0.8\n' +
  'f 1/1/1 2/2/1 3/3/2\nf 4/4/2 5/5/2 6/6/1\n';

test('ReadReturnsTheObjFilesNormalsAndUvsPerTriangleCorner', () => {
  const r = core.read(enc(seamObj), 'seam.obj', '{}');
  assert.equal(r.ok, true, r.message);
  assert.equal(r.positions.length / 3, 4, 'the seam copies are welded');
  assert.ok(r.normals instanceof Float32Array && r.uvs instanceof Float32Array);
  assert.equal(r.normals.length, 3 * r.triangles.length);
  assert.equal(r.uvs.length, 2 * r.triangles.length);
  assert.deepEqual(Array.from(r.uvs), [0, 0, 0.5, 0, 0, 0.5, 0.75, 0.25, 1, 1, 0.25, 0.75]);
  assert.deepEqual(Array.from(r.normals, (x) => Math.round(x * 100) / 100),
    [0, 0, 1, 0, 0, 1, 0, 0.6, 0.8, 0, 0.6, 0.8, 0, 0.6, 0.8, 0, 0, 1]);
});

test('ReadAttributesLeaveTheWeldedMeshTheSameAsWithoutThem', () => {
  const withAttributes = core.read(enc(seamObj), 'seam.obj', '{}');
  const plain = core.read(enc(seamObj.replace(/^v[tn] .*\n/gm, '').replace(/\/\d+\/\d+/g, '')), 'seam.obj', '{}');
  assert.equal(plain.ok, true, plain.message);
  assert.equal(plain.normals, undefined);
  assert.equal(plain.uvs, undefined);
  assert.deepEqual(Array.from(withAttributes.positions), Array.from(plain.positions));
  assert.deepEqual(Array.from(withAttributes.triangles), Array.from(plain.triangles));
  const info = JSON.parse(core.info(enc(seamObj), 'seam.obj', '{}'));
  assert.equal(info.faces, withAttributes.triangles.length / 3);
});

test('ReadReturnsPlyVertexAttributesAndStlFacetNormalsAndNothingForOff', () => {
  const ply = 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n' +
    'property float nx\nproperty float ny\nproperty float nz\nproperty float s\nproperty float t\n' +
    'element face 1\nproperty list uchar int vertex_indices\nend_header\n' +
    '0 0 0 0 0 1 0 0\n1 0 0 0 0 1 1 0\n0 1 0 0 0 1 0 1\n3 0 1 2\n';
  const p = core.read(enc(ply), 't.ply', '{}');
  assert.equal(p.ok, true, p.message);
  assert.deepEqual(Array.from(p.normals), [0, 0, 1, 0, 0, 1, 0, 0, 1]);
  assert.deepEqual(Array.from(p.uvs), [0, 0, 1, 0, 0, 1]);
  const stl = 'solid s\nfacet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid s\n';
  const s = core.read(enc(stl), 't.stl', '{}');
  assert.equal(s.ok, true, s.message);
  assert.deepEqual(Array.from(s.normals), [0, 0, -1, 0, 0, -1, 0, 0, -1]);
  assert.equal(s.uvs, undefined);
  const o = core.read(enc('OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n'), 't.off', '{}');
  assert.equal(o.ok, true, o.message);
  assert.equal(o.normals, undefined);
  assert.equal(o.uvs, undefined);
});

test('ReadThroughTheApiTransfersTheAttributes', async () => {
  const tc = await createToricut();
  const r = await tc.read(enc(seamObj), 'seam.obj');
  assert.equal(r.ok, true, r.message);
  assert.ok(r.normals instanceof Float32Array && r.normals.length === 18);
  assert.ok(r.uvs instanceof Float32Array && r.uvs.length === 12);
});

test('ReadWithDiagnoseGivesTheSameInfoAsInfoFromOneReading', async () => {
  const tc = await createToricut();
  const mesh = await tc.generate('chain', { k: 2 });
  const lines = ['OFF', `${mesh.positions.length / 3} ${mesh.triangles.length / 3} 0`];
  for (let i = 0; i < mesh.positions.length; i += 3) lines.push(`${mesh.positions[i]} ${mesh.positions[i + 1]} ${mesh.positions[i + 2]}`);
  for (let i = 0; i < mesh.triangles.length; i += 3) lines.push(`3 ${mesh.triangles[i]} ${mesh.triangles[i + 1]} ${mesh.triangles[i + 2]}`);
  for (const [name, bytes] of [['chain.off', enc(lines.join('\n'))], ['seam.obj', enc(seamObj)]]) {
    const both = await tc.read(bytes, name, { diagnose: true });
    assert.equal(both.ok, true, both.message);
    assert.deepEqual(both.info, await tc.info(bytes, name), name);
    const plain = await tc.read(bytes, name);
    assert.equal(plain.info, undefined, 'no info unless asked');
    assert.deepEqual(Array.from(both.triangles), Array.from(plain.triangles));
  }
  const raw = core.read(enc(obj), 'square.obj', '{"diagnose":true}');
  assert.equal(typeof raw.info, 'string', 'the binding gives the JSON text');
  assert.equal(JSON.parse(raw.info).faces, 3);
  assert.equal(core.read(enc(obj), 'square.obj', '{"diagnose":1}').code, 'invalid_argument', 'diagnose is a boolean');
});

test('DecomposeAfterReadOfTheSameBytesGivesTheSameResultAsWithoutTheRead', async () => {
  const mesh = JSON.parse(JSON.stringify({ ...core.generate('plate', '{"holes":3}') }, (k, v) => (ArrayBuffer.isView(v) ? Array.from(v) : v)));
  const lines = ['OFF', `${mesh.positions.length / 3} ${mesh.triangles.length / 3} 0`];
  for (let i = 0; i < mesh.positions.length; i += 3) lines.push(`${mesh.positions[i]} ${mesh.positions[i + 1]} ${mesh.positions[i + 2]}`);
  for (let i = 0; i < mesh.triangles.length; i += 3) lines.push(`3 ${mesh.triangles[i]} ${mesh.triangles[i + 1]} ${mesh.triangles[i + 2]}`);
  const bytes = enc(lines.join('\n'));
  const strip = (text) => { const r = JSON.parse(text); delete r.timings; return r; };
  core.read(enc(obj), 'square.obj', '{}'); // another file read last: decompose reads these bytes itself
  const fresh = strip(core.decompose(bytes, 'plate.off', '{}', () => {}));
  assert.equal(fresh.ok, true, fresh.message);
  assert.equal(core.read(bytes, 'plate.off', '{}').ok, true);
  assert.deepEqual(strip(core.decompose(bytes, 'plate.off', '{}', () => {})), fresh, 'the kept reading gives the same result');
  const renamed = strip(core.decompose(bytes, 'plate2.off', '{}', () => {}));
  assert.deepEqual(renamed.labels, fresh.labels);
  const changed = bytes.slice();
  changed[changed.length - 2] = changed[changed.length - 2] === 0x31 ? 0x32 : 0x31; // another last index: another file
  const other = JSON.parse(core.decompose(changed, 'plate.off', '{}', () => {}));
  assert.notDeepEqual(other, { ...fresh, timings: other.timings }, 'different bytes are read again');
});
