// Issue 18 item 3 on the page: the "smooth borders" toggle in the options panel
// re-runs the decomposition with {smoothBorders: true}; the result shown is the
// smoothed one (its refined mesh in the view, each triangle coloured, certified),
// with the border turn in the measures; unchecking goes back to the edge borders.
// Checked on the gallery's 3-hole plate.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { openPage, waitIdle } from './support/harness.mjs';

let session;
before(async () => {
  session = await openPage();
  await session.page.click('[data-id="plate-3"]');
  await session.page.waitForFunction(() => !document.getElementById('result-panel').hidden, null, { timeout: 180_000 });
  await waitIdle(session.page);
});
after(async () => { if (session) await session.close(); });

const shownResult = (page) => page.evaluate(() => {
  const { state } = window.toricutPage;
  const r = state.result;
  return {
    smoothBorders: r.options.smoothBorders, smoothedBorders: r.smoothedBorders, refined: r.refined,
    certified: r.certificate.ok, labels: r.labels.length, inputTriangles: r.input.triangles,
    viewTriangles: state.viewer.mesh.triangles.length / 3, colouredTriangles: state.labels ? state.labels.length : 0,
    verifiedLine: document.getElementById('certificate').dataset.verified,
    smoothedNote: document.getElementById('timings').dataset.smoothedBorders,
    turn: document.querySelector('#measures dd[data-key="borderTurn"]').dataset.value,
    turnMean: r.measures.turnMean,
  };
});

test('SmoothBordersToggleExistsAndIsOffByDefault', async () => {
  const { page } = session;
  assert.ok(await page.$('#smooth-borders'), 'the options panel has a #smooth-borders checkbox');
  assert.equal(await page.isChecked('#smooth-borders'), false);
  assert.match(await page.textContent('label[for="smooth-borders"]'), /smooth borders/i);
  const r = await shownResult(page);
  assert.equal(r.smoothBorders, false);
  assert.equal(r.refined, false);
  assert.equal(r.labels, r.inputTriangles, 'labels per input triangle without the option');
  assert.deepEqual(session.problems, []);
});

test('CheckingSmoothBordersShowsACertifiedSmoothedResultOnItsRefinedMesh', async () => {
  const { page } = session;
  const before = await shownResult(page);
  await page.check('#smooth-borders');
  await page.waitForFunction(() => window.toricutPage.state.result && window.toricutPage.state.result.options.smoothBorders === true,
    null, { timeout: 180_000 });
  await waitIdle(page);
  const r = await shownResult(page);
  assert.equal(r.certified, true);
  assert.equal(r.verifiedLine, 'true');
  assert.ok(r.smoothedBorders > 0, 'some border was straightened');
  assert.equal(r.refined, true);
  assert.ok(r.labels > r.inputTriangles, 'faces were split');
  assert.equal(r.viewTriangles, r.labels, 'the view shows the refined mesh');
  assert.equal(r.colouredTriangles, r.labels, 'every triangle of it is coloured');
  assert.equal(r.smoothedNote, String(r.smoothedBorders), 'the panel says the borders were smoothed');
  assert.equal(Number(r.turn), r.turnMean, 'the panel shows the border turn');
  assert.ok(r.turnMean < before.turnMean, `the borders turn less: ${before.turnMean} -> ${r.turnMean}`);
  assert.deepEqual(session.problems, []);
});

test('UncheckingSmoothBordersGoesBackToTheEdgeBorders', async () => {
  const { page } = session;
  await page.uncheck('#smooth-borders');
  await page.waitForFunction(() => window.toricutPage.state.result && window.toricutPage.state.result.options.smoothBorders === false,
    null, { timeout: 180_000 });
  await waitIdle(page);
  const r = await shownResult(page);
  assert.equal(r.refined, false);
  assert.equal(r.viewTriangles, r.inputTriangles);
  assert.deepEqual(session.problems, []);
});
