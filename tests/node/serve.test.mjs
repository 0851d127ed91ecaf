// scripts/serve.mjs: serves web/ and three.js on 127.0.0.1 with the right MIME
// types, and nothing outside the mounted folders.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync } from 'node:fs';
import { mkdtemp, mkdir, writeFile, rm } from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import { startServer, resolvePath } from '../../scripts/serve.mjs';
import { repoRoot } from './load.mjs';

// A throw-away root with the same layout as the repo, so the test does not
// depend on what web/ holds today.
let root;
let server;
let url;

before(async () => {
  root = await mkdtemp(path.join(os.tmpdir(), 'toricut-serve-'));
  await mkdir(path.join(root, 'web', 'wasm'), { recursive: true });
  await mkdir(path.join(root, 'node_modules', 'three', 'build'), { recursive: true });
  await mkdir(path.join(root, 'node_modules', 'three', 'examples', 'jsm', 'controls'), { recursive: true });
  await writeFile(path.join(root, 'web', 'index.html'), '<!doctype html><title>t</title>');
  await writeFile(path.join(root, 'web', 'wasm', 'toricut_core.wasm'), Buffer.from([0, 0x61, 0x73, 0x6d]));
  await writeFile(path.join(root, 'web', 'main.js'), 'export {};');
  await writeFile(path.join(root, 'node_modules', 'three', 'build', 'three.module.js'), 'export const REVISION = "x";');
  await writeFile(path.join(root, 'node_modules', 'three', 'examples', 'jsm', 'controls', 'OrbitControls.js'), 'export {};');
  await writeFile(path.join(root, 'secret.txt'), 'outside web/');
  ({ server, url } = await startServer({ port: 0, root }));
});

after(async () => {
  await new Promise((resolve) => server.close(resolve));
  await rm(root, { recursive: true, force: true });
});

async function get(p) {
  const response = await fetch(new URL(p, url), { redirect: 'manual' });
  return { status: response.status, type: response.headers.get('content-type'), body: await response.text() };
}

test('ListensOnLoopbackOnly', () => {
  assert.equal(server.address().address, '127.0.0.1');
});

test('FolderServesIndexHtml', async () => {
  const r = await get('/');
  assert.equal(r.status, 200);
  assert.match(r.type, /^text\/html/);
  assert.match(r.body, /<title>t<\/title>/);
});

test('WasmIsServedAsApplicationWasm', async () => {
  const r = await get('/wasm/toricut_core.wasm');
  assert.equal(r.status, 200);
  assert.equal(r.type, 'application/wasm');
});

test('JavaScriptModulesHaveAJavaScriptMimeType', async () => {
  for (const p of ['/main.js', '/node_modules/three/build/three.module.js',
    '/node_modules/three/examples/jsm/controls/OrbitControls.js']) {
    const r = await get(p);
    assert.equal(r.status, 200, p);
    assert.match(r.type, /^text\/javascript/, p);
  }
});

test('PathsOutsideTheMountsAreNotServed', async () => {
  for (const p of ['/../secret.txt', '/%2e%2e/secret.txt', '/..%2fsecret.txt', '/node_modules/three/package.json',
    '/node_modules/three/build/../../../secret.txt', '/missing.js']) {
    const r = await get(p);
    assert.equal(r.status, 404, p);
  }
  assert.equal(resolvePath('/%2e%2e%2fsecret.txt', root), null);
  assert.equal(resolvePath('/bad%zz', root), null);
});

test('NonGetMethodsAreRejected', async () => {
  const response = await fetch(new URL('/main.js', url), { method: 'POST', body: 'x' });
  assert.equal(response.status, 405);
});

test('RepoThreeBuildIsMountedWhenInstalled', { skip: !existsSync(path.join(repoRoot, 'node_modules', 'three')) && 'npm ci not run' }, () => {
  const file = resolvePath('/node_modules/three/build/three.module.js');
  assert.ok(existsSync(file), file);
});
