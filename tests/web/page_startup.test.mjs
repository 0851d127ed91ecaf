// The worker starts and the WebAssembly module is fetched and compiled when the
// page loads, not when the first file arrives: the page is ready (the core has
// answered its version) before anything is dropped, and opening a mesh fetches
// nothing more.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { openPage, waitIdle } from './support/harness.mjs';

let session;
before(async () => { session = await openPage(); });
after(async () => { if (session) await session.close(); });

test('TheCoreIsLoadedBeforeTheFirstFile', async () => {
  const { page, requests } = session;
  assert.equal(page.workers().length, 1, 'one worker running');
  assert.ok(requests.some((r) => r.endsWith('/wasm/toricut_core.wasm')), 'the module was fetched at load');
  assert.match(await page.textContent('#version'), /\d/, 'the core answered its version');
  const before = requests.length;
  await page.click('[data-id="torus"]');
  await page.waitForFunction(() => !document.getElementById('result-panel').hidden, null, { timeout: 60_000 });
  await waitIdle(page);
  const after = requests.slice(before).filter((r) => !r.startsWith('blob:') && !r.startsWith('data:'));
  assert.deepEqual(after, [], 'nothing fetched for the first mesh');
  assert.deepEqual(session.problems, []);
});
