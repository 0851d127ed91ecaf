// Issue 18 item 4: the result panel shows where the borders lie (balance and border
// length ÷ bounding-box diagonal, from the result's `measures`), and the cuts view
// (checkbox #cuts-view or key C) adds the outlined cut loops above the surface and
// removes them again. Checked on the gallery's 3-hole plate (2 cut loops).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { torusPalette, unassignedColour } from '../../web/palette.js';
import { openPage, repoRoot, waitIdle } from './support/harness.mjs';

let session;
before(async () => {
  session = await openPage();
  await session.page.click('[data-id="plate-3"]');
  await session.page.waitForFunction(() => !document.getElementById('result-panel').hidden, null, { timeout: 180_000 });
  await waitIdle(session.page);
});
after(async () => { if (session) await session.close(); });

const shown = (page, key) => page.$eval(`#measures dd[data-key="${key}"]`, (e) => ({ value: e.dataset.value, text: e.textContent }));
const measures = (page) => page.evaluate(() => window.toricutPage.state.result.measures);

test('ResultPanelShowsTheBorderBalanceOfTheResult', async () => {
  const { page } = session;
  const m = await measures(page);
  const balance = await shown(page, 'balance');
  assert.equal(typeof m.balance, 'number', 'the core reports measures.balance (rebuild web/wasm if not)');
  const value = Number(balance.value);
  assert.ok(balance.value !== '' && value >= 0 && value <= 1, `balance ${balance.value} in [0, 1]`);
  assert.equal(value, m.balance, 'the panel shows the result\'s measures.balance');
  assert.equal(balance.text, m.balance.toFixed(2));
  assert.deepEqual(session.problems, []);
});

// The panel's own wiring, whatever core web/wasm holds: the result re-shown with a balance
// written in (window.toricutPage.showResult), then without one.
test('ResultPanelShowsTheBalanceItIsGivenAndADashWithout', async () => {
  const { page } = session;
  const seen = await page.evaluate(() => {
    const p = window.toricutPage;
    const original = p.state.result;
    const withBalance = structuredClone(original);
    withBalance.measures.balance = 0.625;
    p.showResult(withBalance, 0);
    const a = document.querySelector('#measures dd[data-key="balance"]');
    const given = { value: a.dataset.value, text: a.textContent };
    const without = structuredClone(original);
    delete without.measures.balance;
    p.showResult(without, 0);
    const b = document.querySelector('#measures dd[data-key="balance"]');
    const missing = { value: b.dataset.value, text: b.textContent };
    p.showResult(original, 0);
    return { given, missing };
  });
  assert.deepEqual(seen.given, { value: '0.625', text: '0.63' });
  assert.deepEqual(seen.missing, { value: '', text: '–' });
  assert.deepEqual(session.problems, []);
});

test('ResultPanelShowsTheBorderLengthOverTheBoundingBoxDiagonal', async () => {
  const { page } = session;
  const m = await measures(page);
  assert.ok(m.cutLength > 0 && m.bboxDiagonal > 0, JSON.stringify(m));
  const length = await shown(page, 'borderLength');
  assert.ok(Math.abs(Number(length.value) - m.cutLength / m.bboxDiagonal) < 1e-12, `${length.value} = ${m.cutLength} / ${m.bboxDiagonal}`);
  assert.match(length.text, /^[0-9.]+ × bbox diagonal$/);
  assert.ok(Math.abs(parseFloat(length.text) - m.cutLength / m.bboxDiagonal) < 0.01, length.text);
});

/** The cuts view's object: null, or {inScene, pieces, segments, lift} (lift: smallest / largest point offset ÷ radius). */
const cutsView = (page) => page.evaluate(() => {
  const v = window.toricutPage.state.viewer;
  const group = v.cutsViewObject;
  if (!group) return null;
  let o = group, inScene = false;
  while (o) { if (o.isScene) inScene = true; o = o.parent; }
  const cuts = window.toricutPage.state.result.cuts.flat();
  let lo = Infinity, hi = -Infinity;
  const bounds = v.worldBounds();
  const radius = bounds.max.distanceTo(bounds.min) / 2;
  for (const piece of group.children) {
    const start = piece.children[0].geometry.attributes.instanceStart;
    for (let k = 0; k < start.count; k++) {
      const q = [start.getX(k), start.getY(k), start.getZ(k)];
      const d = Math.min(...cuts.map((c) => Math.hypot(c[0] - q[0], c[1] - q[1], c[2] - q[2])));
      lo = Math.min(lo, d / radius); hi = Math.max(hi, d / radius);
    }
  }
  return { inScene, pieces: group.children.length, visible: group.children.every((c) => c.visible),
    segments: group.children.reduce((n, c) => n + c.userData.segments, 0), lift: [lo, hi],
    plainVisible: v.visibleLoopCount('cuts') };
});

test('CutsViewToggleAddsAndRemovesTheLinesAboveTheSurface', async () => {
  const { page } = session;
  const plain = await page.evaluate(() => ({ loops: window.toricutPage.state.viewer.visibleLoopCount('cuts'),
    segments: window.toricutPage.state.viewer.segmentCount('cuts') }));
  assert.equal(plain.loops, 2, 'two plain cut loops before');
  assert.equal(await cutsView(page), null, 'no cuts-view object while it is off');

  await page.check('#cuts-view');
  const on = await cutsView(page);
  assert.ok(on && on.inScene, 'the cuts view adds its object to the scene');
  assert.equal(on.pieces, 2, 'one outlined line per cut loop');
  assert.equal(on.segments, plain.segments, 'the same segments as the cut loops');
  assert.ok(on.visible);
  assert.equal(on.plainVisible, 0, 'the plain cut loops step aside');
  // Lifted off the surface: every point a small, non-zero distance from the cut loop's points.
  assert.ok(on.lift[0] > 1e-4 && on.lift[1] < 0.02, `lift ${on.lift} × radius`);

  await page.uncheck('#cuts-view');
  assert.equal(await cutsView(page), null, 'unchecking removes the object');
  assert.equal(await page.evaluate(() => window.toricutPage.state.viewer.visibleLoopCount('cuts')), 2, 'the plain cut loops are back');
  assert.deepEqual(session.problems, []);
});

test('KeyCTogglesTheCutsView', async () => {
  const { page } = session;
  await page.evaluate(() => document.activeElement && document.activeElement.blur());
  await page.keyboard.press('c');
  assert.equal(await page.isChecked('#cuts-view'), true);
  assert.ok(await cutsView(page), 'C turns the cuts view on');
  await page.keyboard.press('C');
  assert.equal(await page.isChecked('#cuts-view'), false);
  assert.equal(await cutsView(page), null, 'C again turns it off');
  // Not while typing a number: C in the α field is left to the field.
  await page.focus('#alpha');
  await page.keyboard.press('c');
  assert.equal(await page.isChecked('#cuts-view'), false);
  await page.evaluate(() => document.activeElement.blur());
  assert.deepEqual(session.problems, []);
});

test('CutsViewFollowsANewResultAndTheExplode', async () => {
  const { page } = session;
  await page.check('#cuts-view');
  await page.evaluate(() => window.toricutPage.runDecompose());
  await waitIdle(page);
  const after = await cutsView(page);
  assert.ok(after && after.pieces === 2, 'rebuilt for the new result');
  const moved = await page.evaluate(() => {
    const v = window.toricutPage.state.viewer;
    v.setExplode(1);
    const parts = v.parts.map((p) => p.object.position.clone());
    const pieces = v.cutsViewObject.children.map((c) => c.position.clone());
    v.setExplode(0);
    return { withAPart: pieces.every((q) => parts.some((p) => p.distanceTo(q) < 1e-9)), moved: pieces.some((q) => q.length() > 0) };
  });
  assert.ok(moved.withAPart, 'each cut loop moves with a torus when exploded');
  assert.ok(moved.moved, 'and some move (the outer tori go out)');
  await page.uncheck('#cuts-view');
  assert.deepEqual(session.problems, []);
});

// Its colours, read from where they are set: a white line in a dark outline, so one of
// the two contrasts clearly with every torus colour (and the genus-0 grey).
const linear = (c) => (c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4);
const luminance = (hex) => { const [r, g, b] = [1, 3, 5].map((i) => linear(parseInt(hex.slice(i, i + 2), 16) / 255)); return 0.2126 * r + 0.7152 * g + 0.0722 * b; };
const contrast = (a, b) => { const [x, y] = [luminance(a), luminance(b)].sort((p, q) => q - p); return (x + 0.05) / (y + 0.05); };

test('CutsViewColoursStandOutOnEveryTorusColour', () => {
  const source = readFileSync(path.join(repoRoot, 'web', 'viewer.js'), 'utf8');
  const style = source.match(/cutsViewStyle = \{ colour: '(#[0-9a-fA-F]{6})'.*outline: '(#[0-9a-fA-F]{6})'/);
  assert.ok(style, 'viewer.js names the cuts view colours');
  const [, line, outline] = style;
  assert.ok(contrast(line, outline) >= 7, `line ${line} on its outline ${outline}`);
  for (const c of [...torusPalette, unassignedColour]) {
    const best = Math.max(contrast(line, c), contrast(outline, c));
    assert.ok(best >= 4.5, `${c}: best contrast ${best.toFixed(2)}`);
  }
});
