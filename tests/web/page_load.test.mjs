// The page loads under its strict CSP with no error, shows the gallery and the
// privacy statement, and requests nothing but its own assets.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { createHash } from 'node:crypto';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { foreignRequests, openPage, repoRoot } from './support/harness.mjs';

let session;
before(async () => { session = await openPage(); });
after(async () => { if (session) await session.close(); });

test('ImportMapHashInTheCspMatchesTheImportMap', () => {
  const html = readFileSync(path.join(repoRoot, 'web', 'index.html'), 'utf8');
  const map = /<script type="importmap">([\s\S]*?)<\/script>/.exec(html)[1];
  const hash = createHash('sha256').update(map).digest('base64');
  assert.ok(html.includes(`'sha256-${hash}'`), `the CSP must list 'sha256-${hash}' for the import map`);
  assert.ok(!/unsafe-eval'|unsafe-inline/.test(html.replace("'wasm-unsafe-eval'", '')), 'no unsafe-eval / unsafe-inline');
});

test('PageLoadsWithoutErrorsAndStatesPrivacy', async () => {
  const { page } = session;
  const privacy = await page.textContent('#privacy');
  assert.match(privacy, /never leaves your browser/);
  const items = await page.$$eval('#gallery .gallery-item', (els) => els.map((e) => e.dataset.id));
  for (const id of ['torus', 'double-torus', 'plate-3', 'trefoil', 'rings', 'grid-64', 'eight']) assert.ok(items.includes(id), id);
  const version = await page.textContent('#version');
  assert.match(version, /\d+\.\d+/);
  assert.deepEqual(session.problems, []);
});

test('GalleryTorusIsDiagnosedAsGenusOne', async () => {
  const { page } = session;
  await page.click('[data-id="torus"]');
  await page.waitForFunction(() => !document.getElementById('result-panel').hidden, null, { timeout: 120_000 });
  const genus = await page.textContent('#diagnosis tr[data-key="genus"] td');
  assert.equal(genus.trim(), '1');
  const legend = await page.$$('#legend li');
  assert.equal(legend.length, 1);
  assert.deepEqual(session.problems, []);
});

test('NoRequestLeavesTheServer', () => {
  assert.deepEqual(foreignRequests(session.requests, session.origin), []);
  assert.ok(session.requests.some((r) => r.endsWith('/wasm/toricut_core.wasm')), 'the worker loaded the core');
});
