// A CAD assembly in the WASM core: the Draco-compressed Khronos
// 2CylinderEngine of Debian's assimp-testmodels (genus 161, 706 boundary
// loops, many components), decoded as the page decodes it (npm's decoders,
// here through glTF-Transform) and given to the core as a triangle soup.
// Every component of genus >= 1 becomes certified tori; genus-0 components
// stay whole (-1). The uncompressed GLB (another mesh: genus 157, 962 boundary
// loops, two-sided sheets, non-manifold vertices) is decomposed from its own bytes.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync } from 'node:fs';
import { loadCore } from './load.mjs';
import { decodedSoup } from './npm_gltf.mjs';

const models = '/usr/share/assimp/models/glTF2';
const draco = `${models}/draco/2CylinderEngine.gltf`;
const glb = `${models}/2CylinderEngine-glTF-Binary/2CylinderEngine.glb`;
const missing = !existsSync(draco) && (process.env.CI ? false : 'assimp-testmodels not installed (scripts/setup.sh)');

let core;
before(async () => { core = await loadCore(); });

function expectTori(result, triangles, genus) {
  assert.equal(result.ok, true, result.message);
  assert.equal(result.certificate.ok, true, JSON.stringify(result.certificate.failures));
  assert.equal(result.genus, genus);
  assert.equal(result.numParts, genus);
  assert.ok(result.parts.every((p) => p.genus === 1), 'every part has genus 1');
  assert.ok(result.labels.length >= triangles, 'a label for every triangle (of the refined mesh, if refined)');
  assert.ok(result.components.some((c) => c.genus === 0), 'genus-0 components are kept');
}

test('TheDracoTwinDecodedAsThePageDecodesItIsDecomposedInWasm', { skip: missing }, async () => {
  assert.ok(existsSync(draco), `${draco} missing on CI`);
  const { obj, triangles } = await decodedSoup(draco);
  const result = JSON.parse(core.decompose(new TextEncoder().encode(obj), 'engine-draco.obj', '{}', null));
  expectTori(result, triangles, 161);
});

test('TheEngineGlbIsDecomposedInWasmWithEveryComponentCertified', { skip: missing }, async () => {
  assert.ok(existsSync(glb), `${glb} missing on CI`);
  const result = JSON.parse(core.decompose(new Uint8Array(readFileSync(glb)), 'engine.glb', '{}', null));
  expectTori(result, 0, 157);
  assert.equal(result.certificate.terminalsOk, true, 'no two terminals share a vertex of the input');
});
