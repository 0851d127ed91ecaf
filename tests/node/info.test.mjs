// The WASM module's info() gives byte-identical JSON to the native
// `toricut info --json` on the same bytes: procedural meshes written by
// `toricut generate` in every writable format, real libcgal-demo meshes, and
// broken inputs. Failures come back as {ok:false, code, message} values.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync } from 'node:fs';
import { mkdtemp, rm, writeFile } from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import { loadCore, repoRoot } from './load.mjs';
import { cgalMeshes, requireCli, runCli, runCliOk } from './native.mjs';

// Error codes as the core names them (core/mesh/status.cpp), read from the source
// so the list cannot drift.
const kCodes = new Set(
  [...readFileSync(path.join(repoRoot, 'core', 'mesh', 'status.cpp'), 'utf8').matchAll(/return "([a-z_]+)";/g)]
    .map((m) => m[1])
    .filter((c) => c !== 'ok'),
);

// [file name, generate arguments]: each generator, and each output format.
const kGenerated = [
  ['torus.obj', ['torus']],
  ['torus.off', ['torus']],
  ['torus.ply', ['torus']],
  ['torus.stl', ['torus']],
  ['plate-3.obj', ['plate', '--holes', '3']],
  ['grid-2x3.off', ['grid', '--rows', '2', '--cols', '3']],
  ['chain-3.ply', ['chain', '--k', '3']],
  ['trefoil.stl', ['trefoil']],
  ['rings.obj', ['rings']],
  ['dumbbell.obj', ['dumbbell']],
  ['noisy-torus.obj', ['torus', '--noise', '0.1']],
];

// libcgal-demo meshes (scripts/fetch-test-meshes.sh): genus 2, genus 133,
// badly oriented, a non-manifold vertex, boundary loops, other formats.
const kCgal = ['eight.off', 'cheese.off', 'boeing.off', 'cow.off', 'double-torus-3-holes.off', '3torus.off',
  'knot2.off', 'pig.stl', 'b9.ply'];

let core;
let tmp;

before(async () => {
  requireCli();
  core = await loadCore();
  tmp = await mkdtemp(path.join(os.tmpdir(), 'toricut-info-'));
});

after(async () => {
  if (tmp) await rm(tmp, { recursive: true, force: true });
});

// Native and WASM see the same file name, so any name-dependent field agrees too.
function nativeInfo(file) {
  const { status, stdout, stderr } = runCli(['info', file, '--json']);
  assert.ok(status === 0 || status === 1, `toricut info ${file} --json exited ${status}: ${stderr}`);
  return { status, json: stdout.replace(/\n$/, '') };
}

function wasmInfo(file) {
  return core.info(new Uint8Array(readFileSync(file)), file, '{}');
}

function assertSameInfo(file) {
  const native = nativeInfo(file);
  const wasm = wasmInfo(file);
  assert.equal(typeof wasm, 'string');
  const parsed = JSON.parse(wasm);
  assert.equal(wasm, native.json, `info JSON differs for ${path.basename(file)}`);
  assert.equal(native.status === 0, parsed.ok === true, `native exit ${native.status} but ok=${parsed.ok}`);
  return parsed;
}

function assertErrorValue(result, what) {
  assert.equal(typeof result, 'object', `${what}: not an object`);
  assert.equal(result.ok, false, `${what}: ok should be false`);
  assert.ok(kCodes.has(result.code), `${what}: unknown code ${JSON.stringify(result.code)}`);
  assert.equal(typeof result.message, 'string');
  assert.ok(result.message.length > 0, `${what}: empty message`);
}

for (const [name, args] of kGenerated) {
  test(`WasmInfoEqualsNativeInfoOnGenerated ${name}`, () => {
    const file = path.join(tmp, name);
    runCliOk(['generate', ...args, '-o', file]);
    const info = assertSameInfo(file);
    assert.equal(info.ok, true, `a generated mesh must read cleanly: ${JSON.stringify(info).slice(0, 300)}`);
  });
}

for (const name of kCgal) {
  test(`WasmInfoEqualsNativeInfoOnCgalMesh ${name}`, () => {
    const file = path.join(cgalMeshes, name);
    assert.ok(existsSync(file), `${file} missing: run scripts/setup.sh (fetches libcgal-demo meshes)`);
    assertSameInfo(file);
  });
}

// Broken inputs: [file name, bytes, expected code or null when the file reads but is
// reported (e.g. non-manifold)]. Built from literal text or from a generated mesh.
function brokenInputs() {
  const torusStl = path.join(tmp, 'broken-source.stl');
  runCliOk(['generate', 'torus', '-o', torusStl]);
  const stl = readFileSync(torusStl);
  const png = Buffer.from('89504e470d0a1a0a0000000d49484452000000010000000108060000001f15c489', 'hex');
  return [
    ['empty.obj', Buffer.alloc(0), 'empty_input'],
    ['truncated.stl', stl.subarray(0, Math.floor(stl.length / 2)), 'truncated'],
    ['picture.obj', png, null],
    ['picture.png', png, 'unknown_format'],
    ['nan.obj', Buffer.from('v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n'), null],
    ['index.obj', Buffer.from('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n'), 'index_out_of_range'],
    ['fin.obj', Buffer.from('v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 0 0 -1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n'), null],
    ['header.off', Buffer.from('OFF\n99999999999 1 0\n0 0 0\n'), null],
  ];
}

test('WasmInfoEqualsNativeInfoOnBrokenInputs', async () => {
  for (const [name, bytes, code] of brokenInputs()) {
    const file = path.join(tmp, name);
    await writeFile(file, bytes);
    const info = assertSameInfo(file);
    if (code !== null) {
      assertErrorValue(info, name);
      assert.equal(info.code, code, `${name}: ${info.message}`);
    } else if (!info.ok) {
      assertErrorValue(info, name);
    }
  }
});

test('PngBytesNamedObjAreAnErrorNotAMesh', async () => {
  const file = path.join(tmp, 'png-named.obj');
  await writeFile(file, Buffer.from('89504e470d0a1a0a0000000d4948445200000001', 'hex'));
  const info = JSON.parse(wasmInfo(file));
  assertErrorValue(info, 'png-named.obj');
});

test('InfoRejectsNonBytesWithInvalidArgument', () => {
  for (const bad of [42, 'v 0 0 0', null, {}, [1, 2, 3]]) {
    const result = JSON.parse(core.info(bad, 'x.obj', '{}'));
    assertErrorValue(result, `info(${JSON.stringify(bad)})`);
    assert.equal(result.code, 'invalid_argument');
  }
});

test('InfoAcceptsArrayBufferAndOtherViews', () => {
  const bytes = Buffer.from('v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n');
  const expected = core.info(new Uint8Array(bytes), 'tet.obj', '{}');
  const copy = new Uint8Array(bytes);
  assert.equal(core.info(copy.buffer, 'tet.obj', '{}'), expected);
  // A view into the middle of a larger buffer: only the viewed bytes count.
  const padded = new Uint8Array(bytes.length + 16);
  padded.set(bytes, 8);
  assert.equal(core.info(new DataView(padded.buffer, 8, bytes.length), 'tet.obj', '{}'), expected);
});

test('InvalidOptionsJsonIsInvalidArgument', () => {
  const bytes = new Uint8Array(Buffer.from('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n'));
  const result = JSON.parse(core.info(bytes, 'tri.obj', '{not json'));
  assertErrorValue(result, 'info with bad options');
  assert.equal(result.code, 'invalid_argument');
});

test('ModuleReportsTheProjectVersion', () => {
  const pkg = JSON.parse(readFileSync(path.join(repoRoot, 'package.json'), 'utf8'));
  assert.equal(core.version(), pkg.version);
});
