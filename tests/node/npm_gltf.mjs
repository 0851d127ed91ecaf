// glTF decoded the way the page does it, with npm's decoders (glTF-Transform
// with draco3dgltf and meshoptimizer): the scene's triangles in node order,
// world-transformed, as an OBJ soup, for tests to compare or decompose.
import { NodeIO } from '@gltf-transform/core';
import { KHRDracoMeshCompression, EXTMeshoptCompression } from '@gltf-transform/extensions';
import draco3d from 'draco3dgltf';
import { MeshoptDecoder } from 'meshoptimizer';

// Column-major 4x4 times point.
function transform(m, x, y, z) {
  return [m[0] * x + m[4] * y + m[8] * z + m[12], m[1] * x + m[5] * y + m[9] * z + m[13],
    m[2] * x + m[6] * y + m[10] * z + m[14]];
}
function determinant3(m) {
  return m[0] * (m[5] * m[10] - m[6] * m[9]) - m[4] * (m[1] * m[10] - m[2] * m[9]) + m[8] * (m[1] * m[6] - m[2] * m[5]);
}

export async function readingIo() {
  await MeshoptDecoder.ready;
  return new NodeIO().registerExtensions([KHRDracoMeshCompression, EXTMeshoptCompression])
    .registerDependencies({ 'draco3d.decoder': await draco3d.createDecoderModule(), 'meshopt.decoder': MeshoptDecoder });
}

export async function decodedSoup(file) {
  const doc = await (await readingIo()).read(file);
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

