// The embeddable API (web/toricut.js) used from Node on the WASM build: same
// functions as in the browser, plain data back, errors as values, and the same
// labels as the native CLI (`toricut decompose FILE --json -`).
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import { mkdtemp, writeFile } from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import { createToricut, defaultOptions } from '../../web/toricut.js';
import { meshToOffText } from './support/meshes.mjs';
import { repoRoot, requireBuild } from './support/harness.mjs';

const cli = path.join(repoRoot, process.env.TORICUT_BUILD_DIR || 'build', 'toricut');
const eight = path.join(repoRoot, 'web', 'samples', 'eight.off');
let tc;

before(async () => {
  requireBuild();
  tc = await createToricut();
});

test('DefaultOptionsAreTheNativeCoresDefaults', () => {
  const out = spawnSync(cli, ['decompose', eight, '--json', '-', '--quiet'], { encoding: 'utf8', maxBuffer: 1 << 28 });
  assert.equal(out.status, 0, out.stderr);
  const { options } = JSON.parse(out.stdout);
  assert.deepEqual([defaultOptions.alpha, defaultOptions.beta, defaultOptions.disjoint], [options.alpha, options.beta, options.disjoint]);
  assert.equal(defaultOptions.weldTolerance, 0, 'exact weld unless asked');
});

test('InfoOnASampleReportsItsGenusAsPlainData', async () => {
  const info = await tc.info(readFileSync(eight), 'eight.off');
  assert.equal(info.ok, true, JSON.stringify(info));
  assert.equal(info.genus, 2);
  assert.equal(info.decomposable, true);
  assert.equal(info.input.format, 'off');
});

test('BrokenInputIsAnErrorValueNotAThrow', async () => {
  const bytes = readFileSync(eight);
  const truncated = bytes.subarray(0, Math.floor(bytes.length / 3));
  const info = await tc.info(truncated, 'eight.off');
  assert.equal(info.ok, false);
  assert.equal(typeof info.code, 'string');
  assert.ok(info.message.length > 0);
  const unknown = await tc.info(new TextEncoder().encode('hello'), 'notes.txt');
  assert.equal(unknown.ok, false);
});

test('GenerateReturnsTypedArraysOfAClosedMesh', async () => {
  const mesh = await tc.generate('plate', { holes: 3 });
  assert.equal(mesh.ok, true);
  assert.ok(mesh.positions instanceof Float64Array);
  assert.ok(mesh.triangles instanceof Int32Array);
  assert.equal(mesh.triangles.length % 3, 0);
  const info = await tc.info(new TextEncoder().encode(meshToOffText(mesh)), 'plate.off');
  assert.equal(info.genus, 3);
  assert.equal(info.boundaryLoops, 0);
});

test('DecomposeReportsProgressAndEveryPartHasGenusOne', async () => {
  const stages = [];
  const result = await tc.decompose(readFileSync(eight), 'eight.off', {}, (stage, fraction) => {
    assert.ok(fraction >= 0 && fraction <= 1, `fraction ${fraction}`);
    stages.push(stage);
  });
  assert.equal(result.ok, true, JSON.stringify({ code: result.code, message: result.message }));
  assert.equal(result.parts.filter((p) => p.label >= 0).length, 2);
  for (const part of result.parts) assert.equal(part.genus, 1);
  assert.equal(result.certificate.ok, true);
  assert.equal(result.labels.length, 634);
  assert.ok(stages.includes('read') && stages.includes('verify'), stages.join(','));
});

test('NodeApiGivesTheSameLabelsAsTheNativeCli', async (t) => {
  assert.ok(existsSync(cli), `native CLI ${cli} is missing: run \`npm run build:native\``);
  const dir = await mkdtemp(path.join(os.tmpdir(), 'toricut-web-api-'));
  const plate = await tc.generate('plate', { holes: 3 });
  const platePath = path.join(dir, 'plate3.off');
  await writeFile(platePath, meshToOffText(plate));
  for (const file of [eight, platePath]) {
    const run = spawnSync(cli, ['decompose', file, '--json', '-', '--quiet'], { encoding: 'utf8', maxBuffer: 1 << 30 });
    assert.equal(run.status, 0, `${cli} decompose ${file} --json -: ${run.stderr}`);
    const native = JSON.parse(run.stdout);
    const wasm = await tc.decompose(readFileSync(file), path.basename(file), {});
    assert.equal(wasm.ok, true);
    assert.deepEqual(wasm.labels, native.labels, `labels differ for ${path.basename(file)}`);
    assert.deepEqual(wasm.cuts, native.cuts, `cut loops differ for ${path.basename(file)}`);
  }
});
