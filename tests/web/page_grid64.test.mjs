// The gallery's genus-64 grid decomposes in the page: 64 parts, certified.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { openPage } from './support/harness.mjs';

let session;
before(async () => { session = await openPage(); });
after(async () => { if (session) await session.close(); });

test('GalleryGenus64GridGivesSixtyFourCertifiedTori', async () => {
  const { page } = session;
  await page.click('[data-id="grid-64"]');
  await page.waitForFunction(() => !document.getElementById('result-panel').hidden, null, { timeout: 300_000 });
  assert.equal(await page.getAttribute('#certificate', 'data-verified'), 'true');
  assert.equal((await page.$$('#legend li')).length, 64);
  assert.deepEqual(session.problems, []);
});
