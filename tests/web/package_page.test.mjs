// The installed npm package on a bundler-free page: `npm pack`, `npm install`
// of the tarball into an empty folder, and a plain HTML page there whose import
// map says only where 'toricut' lives. In real Chromium the page imports
// createToricut by the package name, decomposes a mesh in the package's worker
// and gets a certified result; nothing is fetched from outside the folder.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { createServer } from 'node:http';
import { mkdtempSync, mkdirSync, readFileSync, rmSync, writeFileSync, statSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { chromium } from 'playwright-core';
import { chromiumArgs, chromiumPath, repoRoot, requireBuild } from './support/harness.mjs';

const run = (cmd, args, cwd) => {
  const r = spawnSync(cmd, args, { cwd, encoding: 'utf8', env: { ...process.env, npm_config_audit: 'false', npm_config_fund: 'false' } });
  assert.equal(r.status, 0, `${cmd} ${args.join(' ')}\n${r.stdout}\n${r.stderr}`);
  return r.stdout;
};

const types = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.wasm': 'application/wasm', '.off': 'text/plain' };

// A plain static server of the app folder, as any web host would be (no project code).
function serveFolder(root) {
  const server = createServer((req, res) => {
    const file = path.join(root, decodeURIComponent(new URL(req.url, 'http://x').pathname));
    if (!file.startsWith(root + path.sep)) { res.writeHead(403).end(); return; }
    try {
      if (!statSync(file).isFile()) throw new Error('not a file');
      res.writeHead(200, { 'Content-Type': types[path.extname(file)] || 'application/octet-stream' });
      res.end(readFileSync(file));
    } catch { res.writeHead(404).end(); }
  });
  return new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve(server)));
}

const page = `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>uses toricut</title>
<script type="importmap">{"imports": {"toricut": "./node_modules/toricut/web/toricut.js"}}</script>
<script type="module">
import { createToricut, defaultOptions } from 'toricut';
const tc = await createToricut();
const bytes = new Uint8Array(await (await fetch('./double.off')).arrayBuffer());
const r = await tc.decompose(bytes, 'double.off', defaultOptions);
window.result = r.ok ? { ok: true, genus: r.genus, parts: r.parts.map((p) => p.genus), certified: r.certificate.ok, labels: r.labels.length }
                     : { ok: false, message: r.message };
</script></head><body></body></html>`;

let work, app, server, browser;
before(async () => {
  requireBuild();
  work = mkdtempSync(path.join(os.tmpdir(), 'toricut-pack-page-'));
  const packed = JSON.parse(run('npm', ['pack', '--json', '--pack-destination', work], repoRoot))[0];
  app = path.join(work, 'app');
  mkdirSync(app);
  writeFileSync(path.join(app, 'package.json'), JSON.stringify({ name: 'app', version: '1.0.0', private: true }));
  run('npm', ['install', '--offline', '--no-save', path.join(work, packed.filename)], app);
  writeFileSync(path.join(app, 'index.html'), page);
  // The mesh: a double torus from the repository's own generator, written as OFF.
  const gen = run(process.execPath, ['--input-type=module', '-e', `
import { createToricut } from ${JSON.stringify(path.join(repoRoot, 'web', 'toricut.js'))};
const m = await (await createToricut()).generate('chain', { k: 2 });
const out = ['OFF', (m.positions.length / 3) + ' ' + (m.triangles.length / 3) + ' 0'];
for (let i = 0; i < m.positions.length; i += 3) out.push(Array.from(m.positions.slice(i, i + 3)).join(' '));
for (let i = 0; i < m.triangles.length; i += 3) out.push('3 ' + Array.from(m.triangles.slice(i, i + 3)).join(' '));
process.stdout.write(out.join('\\n'));`], repoRoot);
  writeFileSync(path.join(app, 'double.off'), gen);
  server = await serveFolder(app);
  browser = await chromium.launch({ executablePath: chromiumPath, args: chromiumArgs, headless: true });
});
after(async () => {
  if (browser) await browser.close();
  if (server) await new Promise((resolve) => server.close(resolve));
  if (work) rmSync(work, { recursive: true, force: true });
});

test('AnImportMapPageDecomposesThroughTheInstalledPackage', async () => {
  const origin = `http://127.0.0.1:${server.address().port}`;
  const context = await browser.newContext();
  const requests = [];
  const problems = [];
  await context.route('**/*', (route) => {
    const url = route.request().url();
    requests.push(url);
    if (url.startsWith(origin + '/') || url.startsWith('blob:') || url.startsWith('data:')) return route.continue();
    problems.push(`blocked request to ${url}`);
    return route.abort();
  });
  const tab = await context.newPage();
  tab.on('pageerror', (e) => problems.push(`uncaught: ${e.message}`));
  await tab.goto(origin + '/index.html');
  await tab.waitForFunction(() => window.result, null, { timeout: 120_000 });
  const r = await tab.evaluate(() => window.result);
  assert.equal(r.ok, true, r.message);
  assert.equal(r.genus, 2);
  assert.deepEqual(r.parts, [1, 1], 'every part has genus 1');
  assert.equal(r.certified, true);
  assert.deepEqual(problems, []);
  assert.ok(requests.some((u) => u.endsWith('/node_modules/toricut/web/wasm/toricut_core.wasm')),
    'the module came from the installed package');
  await context.close();
});
