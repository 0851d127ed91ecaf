// Broken files get a readable message, the page keeps working, and nothing is
// thrown uncaught.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { openPage, pickFile, waitIdle } from './support/harness.mjs';
import { nonManifoldObj, tetrahedronGlb } from './support/meshes.mjs';

let session;
before(async () => { session = await openPage(); });
after(async () => { if (session) await session.close(); });

test('TruncatedGlbGivesAReadableMessage', async () => {
  const { page } = session;
  const glb = tetrahedronGlb();
  await pickFile(page, 'broken.glb', glb.subarray(0, glb.length - 40));
  await waitIdle(page);
  await page.waitForSelector('#message:not([hidden])');
  const text = await page.textContent('#message strong');
  assert.ok(text.length > 20, text);
  assert.doesNotMatch(text, /undefined|\[object|exception/i);
  assert.equal(await page.getAttribute('#message', 'data-kind'), 'error');
  assert.deepEqual(session.problems, []);
});

test('NonManifoldObjIsExplainedAndItsEdgeHighlighted', async () => {
  const { page } = session;
  await pickFile(page, 'fin.obj', Buffer.from(nonManifoldObj));
  await waitIdle(page);
  await page.waitForSelector('#diagnosis-panel:not([hidden])');
  assert.equal(await page.textContent('#diagnosis tr[data-key="nonManifoldEdges"] td'), '1');
  const verdict = await page.textContent('#verdict');
  assert.match(verdict, /Cannot be decomposed/);
  assert.match(verdict, /manifold/i);
  assert.equal(await page.getAttribute('#verdict', 'data-decomposable'), 'false');
  assert.equal(await page.isDisabled('#run'), true);
  // The edge with three triangles, the 5 boundary edges of the fin, and a cross at each non-manifold vertex.
  const defects = await page.evaluate(() => window.toricutPage.state.viewer.segmentCount('defects'));
  assert.ok(defects >= 1 + 5, `the non-manifold edge is drawn (${defects} segments)`);
  assert.deepEqual(session.problems, []);
});

test('ThePageRecoversAfterErrors', async () => {
  const { page } = session;
  const glb = tetrahedronGlb();
  await pickFile(page, 'tetra.glb', glb);
  await waitIdle(page);
  await page.waitForSelector('#diagnosis-panel:not([hidden])');
  assert.equal(await page.textContent('#diagnosis tr[data-key="genus"] td'), '0');
  assert.match(await page.textContent('#verdict'), /genus 0/i);
  assert.deepEqual(session.problems, []);
});

test('BoundaryLoopIsDrawnInRedAndCounted', async () => {
  const { page } = session;
  // A generated torus with its last triangle removed: one boundary loop of 3 edges.
  const off = await page.evaluate(async () => {
    const mesh = await window.toricutPage.state.tc.generate('torus', {});
    const lines = ['OFF', `${mesh.positions.length / 3} ${mesh.triangles.length / 3 - 1} 0`];
    for (let i = 0; i < mesh.positions.length; i += 3) lines.push(`${mesh.positions[i]} ${mesh.positions[i + 1]} ${mesh.positions[i + 2]}`);
    for (let i = 0; i + 3 < mesh.triangles.length; i += 3) lines.push(`3 ${mesh.triangles[i]} ${mesh.triangles[i + 1]} ${mesh.triangles[i + 2]}`);
    return lines.join('\n');
  });
  await pickFile(page, 'holed-torus.off', Buffer.from(off));
  await page.waitForSelector('#diagnosis-panel:not([hidden])');
  await waitIdle(page);
  assert.equal(await page.textContent('#diagnosis tr[data-key="boundaryLoops"] td'), '1');
  assert.match(await page.getAttribute('#diagnosis tr[data-key="boundaryLoops"]', 'class'), /bad/);
  assert.equal(await page.evaluate(() => window.toricutPage.state.viewer.segmentCount('defects')), 3);
  assert.deepEqual(session.problems, []);
});
