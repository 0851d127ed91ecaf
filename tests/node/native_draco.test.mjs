// The native glTF reader decodes KHR_draco_mesh_compression with Debian's
// libdraco and gives exactly the triangles the npm decoder gives (issue 21,
// docs/robustness.md): assimp-testmodels' Draco 2CylinderEngine.gltf is decoded
// here with glTF-Transform + draco3dgltf, as the page decodes compressed glTF,
// into a world-space triangle soup in the documented triangle order (default
// scene, depth-first nodes, primitives in order). The native CLI must count
// the same triangles, and the soup written as OBJ must diagnose exactly as the
// Draco file does natively -- the same components in the same order (numbered by
// their smallest triangle) -- which holds only if both orders agree.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { NodeIO } from '@gltf-transform/core';
import { KHRDracoMeshCompression } from '@gltf-transform/extensions';
import draco3d from 'draco3dgltf';
import { requireCli, runCli } from './native.mjs';

const dracoFile = '/usr/share/assimp/models/glTF2/draco/2CylinderEngine.gltf';

// Column-major 4x4 times point.
function transform(m, x, y, z) {
  return [m[0] * x + m[4] * y + m[8] * z + m[12], m[1] * x + m[5] * y + m[9] * z + m[13],
    m[2] * x + m[6] * y + m[10] * z + m[14]];
}
function determinant3(m) {
  return m[0] * (m[5] * m[10] - m[6] * m[9]) - m[4] * (m[1] * m[10] - m[2] * m[9]) + m[8] * (m[1] * m[6] - m[2] * m[5]);
}

async function decodedSoup() {
  const io = new NodeIO().registerExtensions([KHRDracoMeshCompression])
    .registerDependencies({ 'draco3d.decoder': await draco3d.createDecoderModule() });
  const doc = await io.read(dracoFile);
  const root = doc.getRoot();
  const scene = root.getDefaultScene() || root.listScenes()[0];
  const lines = [];
  let vertices = 0, triangles = 0;
  const visit = (node) => {
    const mesh = node.getMesh();
    if (mesh) {
      const m = node.getWorldMatrix();
      const flip = determinant3(m) < 0;
      for (const prim of mesh.listPrimitives()) {
        if (prim.getMode() !== 4) continue;
        const pos = prim.getAttribute('POSITION');
        const idx = prim.getIndices();
        const base = vertices;
        for (let i = 0; i < pos.getCount(); ++i) {
          const [x, y, z] = pos.getElement(i, []);
          const p = transform(m, x, y, z);
          lines.push(`v ${p[0]} ${p[1]} ${p[2]}`);
        }
        vertices += pos.getCount();
        const n = idx ? idx.getCount() : pos.getCount();
        for (let t = 0; t + 2 < n; t += 3) {
          const a = (idx ? idx.getScalar(t) : t) + base + 1;
          let b = (idx ? idx.getScalar(t + 1) : t + 1) + base + 1;
          let c = (idx ? idx.getScalar(t + 2) : t + 2) + base + 1;
          if (flip) [b, c] = [c, b];
          lines.push(`f ${a} ${b} ${c}`);
          ++triangles;
        }
      }
    }
    for (const child of node.listChildren()) visit(child);
  };
  for (const child of scene.listChildren()) visit(child);
  return { obj: lines.join('\n') + '\n', triangles };
}

test('NativeDracoReaderGivesTheTrianglesOfTheNpmDecoder', { skip: !existsSync(dracoFile) && 'assimp-testmodels not installed' }, async () => {
  requireCli();
  const { obj, triangles } = await decodedSoup();
  const native = runCli(['info', '--json', dracoFile]);
  assert.equal(native.status, 0, native.stderr);
  const fromDraco = JSON.parse(native.stdout);
  assert.equal(fromDraco.ok, true);
  assert.equal(fromDraco.input.triangles, triangles, 'triangle count differs from glTF-Transform + draco3d');

  const dir = mkdtempSync(path.join(os.tmpdir(), 'toricut-draco-'));
  try {
    const objFile = path.join(dir, 'decoded.obj');
    writeFileSync(objFile, obj);
    const fromObj = JSON.parse(runCli(['info', '--json', objFile]).stdout);
    for (const key of ['vertices', 'edges', 'faces', 'degenerateFaces', 'boundaryLoops', 'genus', 'componentCount']) {
      assert.equal(fromObj[key], fromDraco[key], `${key} differs between the npm-decoded soup and the native Draco read`);
    }
    assert.deepEqual(fromObj.components, fromDraco.components, 'components (in triangle order) differ');
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});
