// A user drops a genus-3 mesh: three coloured, verified tori with their loops,
// a legend with hide / isolate, and exports (GLB with one node per torus that
// three's GLTFLoader reads back in Node, JSON with labels and the input hash, PNG).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { createHash } from 'node:crypto';
import { readFile } from 'node:fs/promises';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { createToricut } from '../../web/toricut.js';
import { coloursInCanvas, dropFile, foreignRequests, openPage, waitIdle } from './support/harness.mjs';
import { meshToOffText } from './support/meshes.mjs';

let session;
let plateOff;
before(async () => {
  const tc = await createToricut();
  plateOff = Buffer.from(meshToOffText(await tc.generate('plate', { holes: 3 })));
  session = await openPage();
});
after(async () => { if (session) await session.close(); });

async function download(page, selector) {
  const [file] = await Promise.all([page.waitForEvent('download'), page.click(selector)]);
  return { name: file.suggestedFilename(), bytes: await readFile(await file.path()) };
}

test('DroppedGenusThreeMeshShowsThreeVerifiedColouredTori', async () => {
  const { page } = session;
  await dropFile(page, 'plate3.off', plateOff);
  await page.waitForFunction(() => !document.getElementById('result-panel').hidden, null, { timeout: 180_000 });
  await waitIdle(page);
  const rows = await page.$$eval('#legend li', (els) => els.map((e) => ({ label: e.dataset.label, colour: e.dataset.colour })));
  assert.equal(rows.length, 3, JSON.stringify(rows));
  assert.equal(await page.getAttribute('#certificate', 'data-verified'), 'true');
  assert.match(await page.textContent('#certificate'), /genus 3 → 3 parts, each genus 1: verified/);
  const colours = [...new Set(rows.map((r) => r.colour))];
  assert.equal(colours.length, 3, 'three tori, three colours');
  await page.evaluate(() => window.toricutPage.state.viewer.renderNow());
  const seen = await coloursInCanvas(page, colours);
  assert.equal(seen.length, 3, `colours in the canvas: ${seen.join(', ')} of ${colours.join(', ')}`);
  const loops = await page.evaluate(() => window.toricutPage.state.result.cuts.length);
  assert.equal(loops, 2, 'g - 1 = 2 cut loops');
  assert.deepEqual(session.problems, []);
});

test('IsolateShowsOneTorusAndShowAllBringsThemBack', async () => {
  const { page } = session;
  const colours = await page.$$eval('#legend li', (els) => els.map((e) => e.dataset.colour));
  await page.click('#legend li:nth-child(2) button.isolate'); // Isolate torus 2
  assert.deepEqual(await coloursInCanvas(page, colours), [colours[1]]);
  await page.click('#show-all');
  assert.equal((await coloursInCanvas(page, colours)).length, 3);
  await page.click('#legend li:nth-child(1) button.hide'); // Hide torus 1
  assert.ok(!(await coloursInCanvas(page, colours)).includes(colours[0]));
  await page.click('#show-all');
});

test('LoopAndWireframeTogglesChangeTheView', async () => {
  const { page } = session;
  const count = (kind) => page.evaluate((k) => window.toricutPage.state.viewer.visibleLoopCount(k), kind);
  assert.equal(await count('cuts'), 2);
  assert.ok((await count('tunnels')) >= 1, 'tunnel loops drawn');
  await page.uncheck('#show-cuts');
  assert.equal(await count('cuts'), 0);
  await page.check('#show-cuts');
  assert.equal(await count('cuts'), 2);
  assert.equal(await count('handles'), 0, 'handle loops start hidden');
  await page.check('#show-handles');
  assert.equal(await count('handles'), await page.evaluate(() => window.toricutPage.state.result.handles.length));
  await page.uncheck('#show-handles');
  await page.check('#wireframe');
  assert.equal(await page.evaluate(() => window.toricutPage.state.viewer.wireframe), true);
  await page.uncheck('#wireframe');
});

test('ExportedGlbHasOneNodePerTorusWithItsId', async () => {
  const { page } = session;
  const { name, bytes } = await download(page, '#export-glb');
  assert.match(name, /\.glb$/);
  const gltf = await new Promise((resolve, reject) =>
    new GLTFLoader().parse(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength), '', resolve, reject));
  const meshes = [];
  gltf.scene.traverse((o) => { if (o.isMesh) meshes.push(o); });
  assert.equal(meshes.length, 3);
  const ids = meshes.map((m) => {
    const attr = m.geometry.getAttribute('_torus_id');
    assert.ok(attr, 'per-vertex torus id attribute');
    const values = new Set(Array.from(attr.array));
    assert.equal(values.size, 1, 'one torus id per node');
    return [...values][0];
  });
  assert.equal(new Set(ids).size, 3);
  // The legend numbers tori as the GLB does: "Torus N" is the node "torus N" with _TORUS_ID N.
  const legend = await page.$$eval('#legend li', (els) => els.map((e) => [e.dataset.label, e.querySelector('.name').textContent]));
  const json = JSON.parse(bytes.subarray(20, 20 + bytes.readUInt32LE(12)).toString('utf8')); // the GLB's JSON chunk
  for (const [label, text] of legend) {
    assert.equal(text, `Torus ${label}`);
    const node = json.nodes.find((n) => n.name === `torus ${label}`);
    assert.ok(node, `GLB node "torus ${label}" (nodes: ${json.nodes.map((n) => n.name).join(', ')})`);
    const loaded = meshes.find((m) => m.name === `torus_${label}`); // GLTFLoader writes spaces as _
    assert.equal(loaded.geometry.getAttribute('_torus_id').array[0], Number(label));
  }
  // The loops are line primitives: one named node per loop of the result, closed ones as LINE_LOOP (mode 2).
  const result = await page.evaluate(() => {
    const r = window.toricutPage.state.result;
    return { cuts: r.cuts.length, tunnels: r.tunnels.length, handles: r.handles.length, cutsClosed: r.cutsClosed };
  });
  for (const kind of ['cut', 'tunnel', 'handle']) {
    const nodes = json.nodes.filter((n) => new RegExp(`^${kind} loop \\d+$`).test(n.name));
    assert.equal(nodes.length, result[kind + 's'], `${kind} loops in the GLB`);
    for (const node of nodes) {
      const primitive = json.meshes[node.mesh].primitives[0];
      const i = Number(node.name.split(' ').pop());
      const closed = kind !== 'cut' || result.cutsClosed[i] !== false;
      assert.equal(primitive.mode, closed ? 2 : 3, `${node.name}: LINE_LOOP when closed, LINE_STRIP when open`);
      assert.ok(json.accessors[primitive.attributes.POSITION].count >= 3, `${node.name} has its points`);
    }
  }
  for (const meta of await page.$$eval('#legend .meta', (els) => els.map((e) => e.textContent))) {
    assert.doesNotMatch(meta, /e[+-]\d/, `no exponent in "${meta}"`);
  }
  const faces = meshes.reduce((s, m) => s + m.geometry.index.count / 3, 0);
  const labels = await page.evaluate(() => window.toricutPage.state.result.labels.length);
  assert.equal(faces, labels, 'every triangle exported once');
});

test('ExportedJsonHasLabelsLoopsAndTheInputHash', async () => {
  const { page } = session;
  const { bytes } = await download(page, '#export-json');
  const json = JSON.parse(bytes.toString('utf8'));
  assert.equal(json.input.sha256, createHash('sha256').update(plateOff).digest('hex'));
  assert.equal(json.labels.length, json.input.triangles);
  assert.equal(json.cuts.length, 2);
  assert.equal(json.certificate.ok, true);
});

test('ExportedPngIsAPicture', async () => {
  const { page } = session;
  const { bytes } = await download(page, '#export-png');
  assert.deepEqual([...bytes.subarray(0, 8)], [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
  assert.ok(bytes.length > 5000);
});

test('NothingLeftTheBrowser', () => {
  assert.deepEqual(foreignRequests(session.requests, session.origin), []);
  assert.deepEqual(session.problems, []);
});
