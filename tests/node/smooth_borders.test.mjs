// {smoothBorders: true} through the WASM module (issue 18 item 3; docs/algorithm.md
// §6.9): the borders are straightened inside faces, the result refers to the
// refined mesh it returns (`refined`, `mesh.inputTriangle`), it is certified, the
// borders turn less, and the native CLI's --smooth-borders gives the same labels.
// Without the option nothing changes: labels per input triangle, no mesh.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { mkdtemp, rm } from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import { loadCore } from './load.mjs';
import { requireCli, runCli, runCliOk } from './native.mjs';

let core;
let tmp;
let file;

before(async () => {
  requireCli();
  core = await loadCore();
  tmp = await mkdtemp(path.join(os.tmpdir(), 'toricut-smooth-'));
  file = path.join(tmp, 'plate-4-noisy.obj');
  runCliOk(['generate', 'plate', '--holes', '4', '--noise', '0.1', '--seed', '7', '-o', file]);
});

after(async () => {
  if (tmp) await rm(tmp, { recursive: true, force: true });
});

function wasmDecompose(options) {
  return JSON.parse(core.decompose(new Uint8Array(readFileSync(file)), file, JSON.stringify(options), () => {}));
}

test('SmoothBordersResultIsCertifiedOnTheRefinedMeshItReturns', () => {
  const r = wasmDecompose({ smoothBorders: true });
  assert.equal(r.ok, true, r.message);
  assert.equal(r.certificate.ok, true, r.certificate.failures.join('; '));
  assert.equal(r.options.smoothBorders, true);
  assert.ok(r.smoothedBorders > 0, `no border smoothed: ${r.warnings.join('; ')}`);
  assert.equal(r.refined, true);
  assert.ok(r.mesh, 'a refined result carries its mesh');
  const nt = r.labels.length;
  assert.ok(nt > r.input.triangles, 'faces were split');
  assert.equal(r.mesh.triangles.length, 3 * nt);
  assert.equal(r.mesh.inputTriangle.length, nt);
  for (const t of r.mesh.inputTriangle) assert.ok(t >= 0 && t < r.input.triangles, `inputTriangle ${t}`);
  const nv = r.mesh.positions.length / 3;
  for (const v of r.mesh.triangles) assert.ok(v >= 0 && v < nv);
  for (const p of r.parts) assert.equal(p.genus, 1);
});

test('SmoothBordersTurnLessThanTheEdgeBorders', () => {
  const plain = wasmDecompose({});
  const smooth = wasmDecompose({ smoothBorders: true });
  assert.ok(plain.measures.turnVertices > 0 && smooth.measures.turnVertices > 0);
  assert.ok(smooth.measures.turnMean < plain.measures.turnMean,
    `mean turn ${plain.measures.turnMean} -> ${smooth.measures.turnMean}`);
  assert.ok(smooth.measures.turnP95 <= plain.measures.turnP95,
    `p95 turn ${plain.measures.turnP95} -> ${smooth.measures.turnP95}`);
});

test('SmoothBordersWasmLabelsEqualNativeLabels', () => {
  const wasm = wasmDecompose({ smoothBorders: true });
  const { status, stdout, stderr } = runCli(['decompose', file, '--smooth-borders', '--json', '-', '--quiet']);
  assert.equal(status, 0, stderr);
  const native = JSON.parse(stdout);
  assert.deepEqual(wasm.labels, native.labels);
  assert.deepEqual(wasm.mesh.triangles, native.mesh.triangles);
  assert.deepEqual(wasm.mesh.inputTriangle, native.mesh.inputTriangle);
});

test('WithoutSmoothBordersLabelsStayPerInputTriangle', () => {
  const r = wasmDecompose({});
  assert.equal(r.ok, true, r.message);
  assert.equal(r.refined, false);
  assert.equal(r.smoothedBorders, 0);
  assert.equal(r.mesh, undefined);
  assert.equal(r.labels.length, r.input.triangles);
});
