// The npm package: `npm pack` gives a tarball that installs into an empty folder
// without the network (`npm install --offline`) and decomposes a mesh from Node
// through the package name; its types resolve through the package's `exports`;
// it carries the LICENSE and the built module, and nothing of the tests.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync, existsSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { repoRoot } from './load.mjs';

const run = (cmd, args, cwd) => {
  const r = spawnSync(cmd, args, { cwd, encoding: 'utf8', env: { ...process.env, npm_config_audit: 'false', npm_config_fund: 'false' } });
  assert.equal(r.status, 0, `${cmd} ${args.join(' ')}\n${r.stdout}\n${r.stderr}`);
  return r.stdout;
};

let work, app, tarball, packed;
before(() => {
  work = mkdtempSync(path.join(os.tmpdir(), 'toricut-pack-'));
  packed = JSON.parse(run('npm', ['pack', '--json', '--pack-destination', work], repoRoot))[0];
  tarball = path.join(work, packed.filename);
  app = path.join(work, 'app');
  spawnSync('mkdir', [app]);
  writeFileSync(path.join(app, 'package.json'), JSON.stringify({ name: 'app', version: '1.0.0', private: true, type: 'module' }));
  run('npm', ['install', '--offline', '--no-save', tarball], app);
});
after(() => { if (work) rmSync(work, { recursive: true, force: true }); });

test('TarballHoldsTheApiTheModuleAndTheLicenceOnly', () => {
  const files = packed.files.map((f) => f.path).sort();
  for (const f of ['LICENSE', 'package.json', 'web/toricut.js', 'web/toricut.d.ts', 'web/worker.js', 'web/wasm/toricut_core.js', 'web/wasm/toricut_core.wasm']) {
    assert.ok(files.includes(f), `${f} in the tarball (${files.join(', ')})`);
  }
  assert.deepEqual(files.filter((f) => f.startsWith('tests/') || f.startsWith('core/') || f.startsWith('node_modules/')), []);
  const pkg = JSON.parse(readFileSync(path.join(app, 'node_modules', 'toricut', 'package.json'), 'utf8'));
  assert.equal(pkg.license, 'MIT');
  assert.notEqual(pkg.private, true);
  const licence = readFileSync(path.join(app, 'node_modules', 'toricut', 'LICENSE'), 'utf8');
  for (const notice of [/MIT License/, /Eigen.*Mozilla Public License 2\.0/s, /Boost.*Boost Software License 1\.0/s, /tinygltf.*MIT/s, /nlohmann|JSON for Modern C\+\+/]) {
    assert.match(licence, notice);
  }
  assert.equal(existsSync(path.join(app, 'node_modules', 'three')), false, 'the API pulls in no dependency');
});

test('InstalledPackageDecomposesAMeshByItsName', () => {
  writeFileSync(path.join(app, 'use.mjs'), `
import { createToricut, defaultOptions } from 'toricut';
const tc = await createToricut();
const mesh = await tc.generate('chain', { k: 2 });
const lines = ['OFF', (mesh.positions.length / 3) + ' ' + (mesh.triangles.length / 3) + ' 0'];
for (let i = 0; i < mesh.positions.length; i += 3) lines.push(mesh.positions.slice(i, i + 3).join(' '));
for (let i = 0; i < mesh.triangles.length; i += 3) lines.push('3 ' + mesh.triangles.slice(i, i + 3).join(' '));
const result = await tc.decompose(new TextEncoder().encode(lines.join('\\n')), 'double.off', defaultOptions);
console.log(JSON.stringify({ ok: result.ok, genus: result.genus, parts: result.parts.map((p) => p.genus),
  certified: result.certificate.ok, labels: result.labels.length, triangles: mesh.triangles.length / 3 }));
`);
  const out = JSON.parse(run(process.execPath, ['use.mjs'], app).trim());
  assert.equal(out.ok, true);
  assert.equal(out.genus, 2);
  assert.deepEqual(out.parts, [1, 1]);
  assert.equal(out.certified, true);
  assert.equal(out.labels, out.triangles);
});

test('TypesResolveThroughThePackageExports', () => {
  writeFileSync(path.join(app, 'use.ts'), `
import { createToricut, type DecomposeResult } from 'toricut';
export async function parts(bytes: Uint8Array): Promise<number> {
  const tc = await createToricut();
  const r = await tc.decompose(bytes, 'x.off', { alpha: 1, maxRefinements: 2 });
  if (!r.ok) return -1;
  const result: DecomposeResult = r;
  return result.parts.length;
}
`);
  const tsc = path.join(repoRoot, 'node_modules', '.bin', 'tsc');
  const ok = spawnSync(tsc, ['--noEmit', '--strict', '--target', 'es2022', '--module', 'nodenext', '--moduleResolution', 'nodenext', 'use.ts'], { cwd: app, encoding: 'utf8' });
  assert.equal(ok.status, 0, ok.stdout + ok.stderr);
  writeFileSync(path.join(app, 'bad.ts'), `import { createToricut } from 'toricut';\nconst n: number = createToricut;\n`);
  const bad = spawnSync(tsc, ['--noEmit', '--strict', '--module', 'nodenext', '--moduleResolution', 'nodenext', 'bad.ts'], { cwd: app, encoding: 'utf8' });
  assert.notEqual(bad.status, 0, 'the declarations are really used (a misuse fails)');
});
