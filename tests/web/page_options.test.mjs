// The option fields: α and β are labelled as the core defines them (eq. (1),
// core/decompose/decompose.h), a bad value is refused in its field with a message
// and never run, and the value the user typed stays in the field.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { openPage, waitIdle } from './support/harness.mjs';

let session;
before(async () => {
  session = await openPage();
  await session.page.click('[data-id="torus"]');
  await session.page.waitForFunction(() => !document.getElementById('result-panel').hidden, null, { timeout: 120_000 });
  await waitIdle(session.page);
});
after(async () => { if (session) await session.close(); });

test('AlphaIsTheDistanceWeightAndBetaTheCurvatureWeight', async () => {
  const { page } = session;
  assert.match(await page.textContent('label[for="alpha"]'), /α.*distance/i);
  assert.doesNotMatch(await page.textContent('label[for="alpha"]'), /curvature/i);
  assert.match(await page.textContent('label[for="beta"]'), /β.*curvature/i);
  assert.doesNotMatch(await page.textContent('label[for="beta"]'), /distance/i);
});

test('ANegativeAlphaIsRefusedInItsFieldAndNotRun', async () => {
  const { page } = session;
  const resultBefore = await page.evaluate(() => window.toricutPage.state.result.options);
  await page.fill('#alpha', '-2');
  await page.dispatchEvent('#alpha', 'change');
  await page.waitForSelector('#alpha-error:not([hidden])');
  assert.match(await page.textContent('#alpha-error'), /negative|≥ 0/);
  assert.equal(await page.inputValue('#alpha'), '-2', 'the typed value is kept, not replaced');
  assert.equal(await page.getAttribute('#alpha', 'aria-invalid'), 'true');
  assert.equal(await page.$eval('#alpha', (e) => e.validity.valid), false);
  assert.equal(await page.isDisabled('#run'), true);
  await page.waitForTimeout(600); // longer than the re-run delay
  assert.equal(await page.isVisible('#job-panel'), false, 'no decomposition started');
  // A direct call refuses too and says why.
  await page.evaluate(() => window.toricutPage.runDecompose());
  assert.equal(await page.getAttribute('#message', 'data-code'), 'invalid_option');
  assert.deepEqual(await page.evaluate(() => window.toricutPage.state.result && window.toricutPage.state.result.options), resultBefore);
});

test('AnEmptyBetaIsRefusedAndAValidValueRunsWithThatValue', async () => {
  const { page } = session;
  await page.fill('#alpha', '2');
  await page.fill('#beta', '');
  await page.dispatchEvent('#beta', 'change');
  await page.waitForSelector('#beta-error:not([hidden])');
  assert.equal(await page.isHidden('#alpha-error'), true, 'α is fine now');
  assert.equal(await page.isDisabled('#run'), true);
  await page.fill('#beta', '0.25');
  await page.dispatchEvent('#beta', 'change');
  assert.equal(await page.isHidden('#beta-error'), true);
  await page.waitForFunction(() => {
    const r = window.toricutPage.state.result;
    return r && r.options && r.options.beta === 0.25;
  }, null, { timeout: 120_000 });
  await waitIdle(page);
  const options = await page.evaluate(() => window.toricutPage.state.result.options);
  assert.equal(options.alpha, 2);
  assert.equal(options.beta, 0.25);
  assert.deepEqual(session.problems, []);
});
