// Draco- and meshopt-compressed GLB files are decoded in the page with the
// decoders inside the `three` package (no CDN), then diagnosed and decomposed
// by the core. The compressed files are made here with glTF-Transform.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { Document, NodeIO } from '@gltf-transform/core';
import { KHRDracoMeshCompression, EXTMeshoptCompression } from '@gltf-transform/extensions';
import { draco, meshopt } from '@gltf-transform/functions';
import draco3d from 'draco3dgltf';
import { MeshoptEncoder } from 'meshoptimizer';
import { createToricut } from '../../web/toricut.js';
import { foreignRequests, openPage, pickFile, waitIdle } from './support/harness.mjs';

let session;
let plate;

async function plateGlb(compress) {
  const doc = new Document();
  const buffer = doc.createBuffer();
  const position = doc.createAccessor().setType('VEC3').setArray(Float32Array.from(plate.positions)).setBuffer(buffer);
  const indices = doc.createAccessor().setType('SCALAR').setArray(Uint32Array.from(plate.triangles)).setBuffer(buffer);
  const prim = doc.createPrimitive().setAttribute('POSITION', position).setIndices(indices);
  const mesh = doc.createMesh('plate').addPrimitive(prim);
  doc.createScene().addChild(doc.createNode('plate').setMesh(mesh));
  const io = new NodeIO().registerExtensions([KHRDracoMeshCompression, EXTMeshoptCompression]);
  if (compress === 'draco') {
    io.registerDependencies({ 'draco3d.encoder': await draco3d.createEncoderModule(), 'draco3d.decoder': await draco3d.createDecoderModule() });
    await doc.transform(draco({ method: 'edgebreaker' }));
  } else {
    await MeshoptEncoder.ready;
    io.registerDependencies({ 'meshopt.encoder': MeshoptEncoder });
    await doc.transform(meshopt({ encoder: MeshoptEncoder, level: 'medium' }));
  }
  return Buffer.from(await io.writeBinary(doc));
}

before(async () => {
  const tc = await createToricut();
  plate = await tc.generate('plate', { holes: 2 });
  session = await openPage();
});
after(async () => { if (session) await session.close(); });

for (const kind of ['draco', 'meshopt']) {
  test(`${kind === 'draco' ? 'Draco' : 'Meshopt'}CompressedGlbIsDecodedInThePageAndDecomposed`, async () => {
    const { page } = session;
    const glb = await plateGlb(kind);
    assert.ok(glb.toString('latin1').includes(kind === 'draco' ? 'KHR_draco_mesh_compression' : 'EXT_meshopt_compression'));
    await pickFile(page, `plate-${kind}.glb`, glb);
    await page.waitForFunction(() => !document.getElementById('result-panel').hidden ||
      !document.getElementById('message').hidden, null, { timeout: 180_000 });
    await waitIdle(page);
    assert.equal(await page.isHidden('#message'), true, await page.textContent('#message'));
    assert.equal(await page.textContent('#diagnosis tr[data-key="genus"] td'), '2');
    assert.match(await page.textContent('#diagnosis'), /Decompressed/);
    assert.equal(await page.getAttribute('#certificate', 'data-verified'), 'true');
    assert.equal((await page.$$('#legend li')).length, 2);
    assert.deepEqual(session.problems, []);
  });
}

test('DecodersCameFromThisServer', () => {
  assert.deepEqual(foreignRequests(session.requests, session.origin), []);
  assert.ok(session.requests.some((r) => r.includes('/node_modules/three/examples/jsm/libs/draco/')), 'three\'s Draco decoder was used');
});
