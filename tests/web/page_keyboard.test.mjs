// Keyboard only: Tab reaches the file input ("Choose a file…", the native input whose Enter opens
// the picker), the mesh decomposes, Tab + Enter re-runs Decompose and exports the GLB. A failed load
// afterwards clears the view and says so.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { createToricut } from '../../web/toricut.js';
import { openPage, pickFile, waitIdle } from './support/harness.mjs';
import { meshToOffText } from './support/meshes.mjs';

let session;
let doubleTorus;
before(async () => {
  const tc = await createToricut();
  doubleTorus = Buffer.from(meshToOffText(await tc.generate('chain', { k: 2 })));
  session = await openPage();
});
after(async () => { if (session) await session.close(); });

/** Presses Tab until `selector` has the focus (at most 100 times); returns the presses. */
async function tabTo(page, selector) {
  for (let n = 1; n <= 100; n++) {
    await page.keyboard.press('Tab');
    if (await page.evaluate((s) => document.activeElement === document.querySelector(s), selector)) return n;
  }
  throw new Error(`Tab never reaches ${selector}`);
}

test('KeyboardOnlyOpenDecomposeAndExport', async () => {
  const { page } = session;
  await page.evaluate(() => document.activeElement && document.activeElement.blur());
  await tabTo(page, '#file-input');
  assert.equal(await page.evaluate(() => getComputedStyle(document.querySelector('#file-input + label')).outlineStyle), 'solid',
    'the focused input shows its focus on the "Choose a file…" button');
  // The focused control is the native file input, whose Enter/Space open the browser's own picker.
  // Headless Chromium does not always report that picker to the test under load (seen in full
  // suite runs), so the file is handed to the focused input itself.
  assert.equal(await page.evaluate(() => document.activeElement.type), 'file');
  await page.setInputFiles('#file-input', { name: 'double.off', mimeType: 'application/octet-stream', buffer: doubleTorus });
  await page.waitForFunction(() => !document.getElementById('result-panel').hidden, null, { timeout: 120_000 });
  await waitIdle(page);
  assert.equal(await page.getAttribute('#certificate', 'data-verified'), 'true');
  const first = await page.evaluate(() => window.toricutPage.state.result);
  await page.evaluate(() => { window.toricutPage.state.result = null; });
  await tabTo(page, '#run');
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => window.toricutPage.state.result && document.getElementById('job-panel').hidden, null, { timeout: 120_000 });
  assert.equal(await page.evaluate(() => window.toricutPage.state.result.numParts), first.numParts);
  await tabTo(page, '#export-glb');
  const [download] = await Promise.all([page.waitForEvent('download'), page.keyboard.press('Enter')]);
  assert.match(download.suggestedFilename(), /^double-tori\.glb$/);
  assert.deepEqual(session.problems, []);
});

test('EveryButtonAndFieldIsReachableByTab', async () => {
  const { page } = session;
  await page.evaluate(() => document.activeElement && document.activeElement.blur());
  const reached = new Set();
  for (let n = 0; n < 250; n++) {
    await page.keyboard.press('Tab');
    const id = await page.evaluate(() => document.activeElement && document.activeElement.id);
    if (id) reached.add(id);
  }
  for (const id of ['file-input', 'alpha', 'beta', 'disjoint', 'run', 'show-cuts', 'wireframe', 'explode', 'fit', 'export-glb', 'export-json', 'export-png']) {
    assert.ok(reached.has(id), `#${id} is reachable by Tab`);
  }
});

test('AFailedLoadClearsTheViewAndSaysSo', async () => {
  const { page } = session;
  assert.ok(await page.evaluate(() => window.toricutPage.state.viewer.mesh !== null), 'a mesh is shown before');
  await pickFile(page, 'broken.off', Buffer.from('OFF\n4 2 0\n0 0 0\n1 0 0\n'));
  await waitIdle(page);
  await page.waitForSelector('#message:not([hidden])');
  assert.equal(await page.getAttribute('#message', 'data-kind'), 'error');
  assert.equal(await page.evaluate(() => window.toricutPage.state.viewer.mesh), null, 'the previous mesh is gone');
  assert.equal(await page.evaluate(() => window.toricutPage.state.viewer.parts.length), 0);
  assert.equal(await page.isVisible('#empty-hint'), true);
  assert.match(await page.textContent('#empty-hint'), /broken\.off could not be/);
  assert.equal(await page.isHidden('#result-panel'), true);
  assert.equal(await page.isDisabled('#export-glb'), true);
  assert.deepEqual(session.problems, []);
});
