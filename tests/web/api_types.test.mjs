// web/toricut.d.ts (hand-written) declares every export of web/toricut.js, and
// TypeScript (strict) accepts a typical use of the API and rejects a misuse.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import * as api from '../../web/toricut.js';
import { repoRoot } from './support/harness.mjs';

const dts = readFileSync(path.join(repoRoot, 'web', 'toricut.d.ts'), 'utf8');
const tsc = path.join(repoRoot, 'node_modules', '.bin', 'tsc');

function typecheck(source) {
  const dir = mkdtempSync(path.join(os.tmpdir(), 'toricut-dts-'));
  const file = path.join(dir, 'use.ts');
  writeFileSync(file, source.replaceAll('API', path.join(repoRoot, 'web', 'toricut.js')));
  return spawnSync(tsc, ['--noEmit', '--strict', '--target', 'es2022', '--module', 'nodenext', '--moduleResolution', 'nodenext', file],
    { encoding: 'utf8' });
}

const typicalUse = `
import { createToricut, defaultOptions, type DecomposeResult } from 'API';
export async function run(bytes: Uint8Array): Promise<number> {
  const tc = await createToricut({ wasmUrl: 'wasm/toricut_core.wasm' });
  const info = await tc.info(bytes, 'x.off', { weldTolerance: 0 });
  if (info.ok && info.decomposable && info.genus !== null) console.log(info.genus, info.components[0].faces);
  const r = await tc.decompose(bytes, 'x.off', { alpha: defaultOptions.alpha, beta: 0.5, disjoint: true },
    (stage: string, fraction: number) => console.log(stage, fraction));
  const mesh = await tc.generate('plate', { holes: 3 });
  if (mesh.ok) console.log(mesh.positions.length, mesh.triangles.length);
  tc.cancel();
  tc.dispose();
  if (!r.ok) return r.code.length;
  const result: DecomposeResult = r;
  return result.labels.length + result.parts[0].genus + result.cuts[0][0][2] + result.timings.total;
}
`;

test('EveryExportOfToricutJsIsDeclared', () => {
  for (const name of Object.keys(api)) {
    assert.match(dts, new RegExp(`export declare (function|const) ${name}\\b`), `${name} is not declared in toricut.d.ts`);
  }
});

test('StrictTypeScriptAcceptsTheTypicalUse', () => {
  const run = typecheck(typicalUse);
  assert.equal(run.status, 0, run.stdout + run.stderr);
});

test('StrictTypeScriptRejectsAMisuse', () => {
  const run = typecheck(typicalUse.replace("{ holes: 3 }", "{ holes: 'three' }"));
  assert.notEqual(run.status, 0, 'a string parameter for generate must not type-check');
  assert.match(run.stdout, /TS2322|TS2345/);
});
