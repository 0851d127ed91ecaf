// The native glTF reader decodes KHR_draco_mesh_compression (Debian's libdraco)
// and EXT_meshopt_compression (libmeshoptimizer 0.18) and gives exactly the
// triangles the npm decoders give (docs/robustness.md). Each file is
// decoded here with glTF-Transform (+ draco3dgltf / meshoptimizer), as the page
// decodes compressed glTF, into a world-space triangle soup in the documented
// triangle order (default scene, depth-first nodes, primitives in order). The
// native CLI must count the same triangles, and the soup written as OBJ must
// diagnose exactly as the compressed file does natively -- the same components
// in the same order (numbered by their smallest triangle), which holds only if
// both orders agree. Files: assimp-testmodels' Draco 2CylinderEngine.gltf, and
// meshopt GLBs made here with glTF-Transform (a torus, at two levels).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { Document, NodeIO } from '@gltf-transform/core';
import { EXTMeshoptCompression } from '@gltf-transform/extensions';
import { meshopt } from '@gltf-transform/functions';
import { MeshoptEncoder } from 'meshoptimizer';
import { requireCli, runCli } from './native.mjs';
import { decodedSoup } from './npm_gltf.mjs';

const dracoFile = '/usr/share/assimp/models/glTF2/draco/2CylinderEngine.gltf';

// The native diagnosis of `file` equals that of the npm-decoded soup.
async function expectNativeReadsLikeTheNpmDecoder(file) {
  requireCli();
  const { obj, triangles } = await decodedSoup(file);
  const native = runCli(['info', '--json', file]);
  assert.equal(native.status, 0, native.stderr);
  const fromFile = JSON.parse(native.stdout);
  assert.equal(fromFile.ok, true);
  assert.equal(fromFile.input.triangles, triangles, 'triangle count differs from the npm decoder');
  const dir = mkdtempSync(path.join(os.tmpdir(), 'toricut-compressed-'));
  try {
    const objFile = path.join(dir, 'decoded.obj');
    writeFileSync(objFile, obj);
    const fromObj = JSON.parse(runCli(['info', '--json', objFile]).stdout);
    for (const key of ['vertices', 'edges', 'faces', 'degenerateFaces', 'boundaryLoops', 'genus', 'componentCount']) {
      assert.equal(fromObj[key], fromFile[key], `${key} differs between the npm-decoded soup and the native read`);
    }
    assert.deepEqual(fromObj.components, fromFile.components, 'components (in triangle order) differ');
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
  return fromFile;
}

test('NativeDracoReaderGivesTheTrianglesOfTheNpmDecoder', { skip: !existsSync(dracoFile) && 'assimp-testmodels not installed' }, async () => {
  const info = await expectNativeReadsLikeTheNpmDecoder(dracoFile);
  assert.ok(info.warnings.some((w) => w.includes('KHR_draco_mesh_compression')));
});

// A torus (n x m quads split in two), meshopt-compressed by glTF-Transform.
async function meshoptTorusGlb(level) {
  const n = 24, m = 12, pos = [], tri = [];
  for (let i = 0; i < n; ++i) for (let j = 0; j < m; ++j) {
    const u = 2 * Math.PI * i / n, v = 2 * Math.PI * j / m;
    pos.push((2 + 0.6 * Math.cos(v)) * Math.cos(u), (2 + 0.6 * Math.cos(v)) * Math.sin(u), 0.6 * Math.sin(v));
  }
  for (let i = 0; i < n; ++i) for (let j = 0; j < m; ++j) {
    const a = i * m + j, b = ((i + 1) % n) * m + j, c = ((i + 1) % n) * m + (j + 1) % m, d = i * m + (j + 1) % m;
    tri.push(a, b, c, a, c, d);
  }
  const doc = new Document();
  const buffer = doc.createBuffer();
  const position = doc.createAccessor().setType('VEC3').setArray(Float32Array.from(pos)).setBuffer(buffer);
  const indices = doc.createAccessor().setType('SCALAR').setArray(Uint32Array.from(tri)).setBuffer(buffer);
  const prim = doc.createPrimitive().setAttribute('POSITION', position).setIndices(indices);
  doc.createScene().addChild(doc.createNode('torus').setMesh(doc.createMesh('torus').addPrimitive(prim)));
  await MeshoptEncoder.ready;
  const io = new NodeIO().registerExtensions([EXTMeshoptCompression]).registerDependencies({ 'meshopt.encoder': MeshoptEncoder });
  await doc.transform(meshopt({ encoder: MeshoptEncoder, level }));
  return Buffer.from(await io.writeBinary(doc));
}

for (const level of ['medium', 'high']) {
  test(`NativeMeshoptReaderGivesTheTrianglesOfTheNpmDecoder (${level})`, async () => {
    const dir = mkdtempSync(path.join(os.tmpdir(), 'toricut-meshopt-'));
    try {
      const file = path.join(dir, `torus-${level}.glb`);
      const glb = await meshoptTorusGlb(level);
      assert.ok(glb.toString('latin1').includes('EXT_meshopt_compression'));
      writeFileSync(file, glb);
      const info = await expectNativeReadsLikeTheNpmDecoder(file);
      assert.equal(info.genus, 1);
      assert.ok(info.warnings.some((w) => w.includes('EXT_meshopt_compression')));
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });
}
