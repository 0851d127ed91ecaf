// Cancel during a large job: the page answers at once, says it was cancelled,
// and the next job (in a fresh worker) succeeds.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { openPage, waitIdle } from './support/harness.mjs';

let session;
before(async () => { session = await openPage(); });
after(async () => { if (session) await session.close(); });

test('CancelDuringALargeJobKeepsThePageResponsiveAndTheNextJobSucceeds', async () => {
  const { page } = session;
  await page.click('[data-id="grid-64-large"]');
  // Wait until the decomposition itself runs (a stage past reading).
  await page.waitForFunction(() => ['curvature', 'cycles', 'classify', 'seeds', 'geodesics', 'cuts']
    .includes(document.getElementById('stage-name').dataset.stage), null, { timeout: 120_000, polling: 50 });
  const t0 = Date.now();
  const answered = await page.evaluate(() => 1 + 1);
  assert.equal(answered, 2);
  assert.ok(Date.now() - t0 < 1000, 'the main thread answers while the worker computes');
  await page.click('#cancel');
  await waitIdle(page, 5000);
  assert.match(await page.textContent('#message'), /Cancelled/);
  assert.equal(await page.isHidden('#result-panel'), true);
  await page.click('[data-id="double-torus"]');
  await page.waitForFunction(() => !document.getElementById('result-panel').hidden, null, { timeout: 120_000 });
  assert.equal(await page.getAttribute('#certificate', 'data-verified'), 'true');
  assert.equal((await page.$$('#legend li')).length, 2);
  assert.deepEqual(session.problems, []);
});

test('OpeningAnotherMeshDuringALongJobDoesNotWaitForIt', async () => {
  const { page } = session;
  await page.click('[data-id="grid-64-large"]');
  await page.waitForFunction(() => ['curvature', 'cycles', 'classify', 'seeds', 'geodesics', 'cuts']
    .includes(document.getElementById('stage-name').dataset.stage), null, { timeout: 120_000, polling: 50 });
  const t0 = Date.now();
  await page.click('[data-id="torus"]');
  await page.waitForFunction(() => !document.getElementById('result-panel').hidden, null, { timeout: 60_000 });
  assert.ok(Date.now() - t0 < 30_000, `the torus took ${Date.now() - t0} ms`);
  assert.equal(await page.textContent('#file-name'), 'torus.off');
  assert.equal((await page.$$('#legend li')).length, 1);
  assert.deepEqual(session.problems, []);
});
