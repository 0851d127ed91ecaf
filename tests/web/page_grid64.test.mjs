// The gallery's genus-64 grid decomposes in the page: 64 parts, certified, and
// no two adjacent tori (sharing a vertex) share a colour in the viewer's
// materials. Hovering and clicking the mesh picks a torus and its legend row.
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

test('NoTwoAdjacentToriShareAColour', async () => {
  const { page } = session;
  const { triangles, labels, materials } = await page.evaluate(() => {
    const v = window.toricutPage.state.viewer;
    return {
      triangles: Array.from(v.mesh.triangles),
      labels: Array.from(window.toricutPage.state.labels),
      materials: v.parts.map((p) => [p.label, '#' + p.object.material.color.getHexString()]),
    };
  });
  const colour = new Map(materials);
  // Adjacency counted here, from the faces: two tori touch when a vertex has triangles of both.
  const around = new Map();
  for (let t = 0; t < labels.length; t++) {
    for (let i = 0; i < 3; i++) {
      const v = triangles[3 * t + i];
      if (!around.has(v)) around.set(v, new Set());
      around.get(v).add(labels[t]);
    }
  }
  const pairs = new Set();
  for (const set of around.values()) {
    for (const a of set) for (const b of set) if (a < b && a >= 0) pairs.add(`${a},${b}`);
  }
  assert.ok(pairs.size >= 2 * 7 * 8, `an 8 × 8 grid has at least 112 touching pairs (found ${pairs.size})`);
  const clashes = [...pairs].filter((p) => { const [a, b] = p.split(',').map(Number); return colour.get(a) === colour.get(b); });
  assert.deepEqual(clashes, [], 'adjacent tori with the same material colour');
  // The legend swatches show the materials' colours.
  const swatches = await page.$$eval('#legend li', (els) => els.map((e) => [Number(e.dataset.label), getComputedStyle(e.querySelector('.swatch')).backgroundColor]));
  for (const [label, css] of swatches) {
    const [r, g, b] = css.match(/\d+/g).map(Number);
    assert.equal('#' + [r, g, b].map((x) => x.toString(16).padStart(2, '0')).join(''), colour.get(label), `swatch of torus ${label}`);
  }
});

async function pointOnTorus(page) {
  // A canvas point whose ray hits a torus (the viewer's own picking), in page coordinates.
  return page.evaluate(() => {
    const v = window.toricutPage.state.viewer;
    const rect = document.querySelector('#viewport canvas').getBoundingClientRect();
    for (let fy = 0.5; fy < 0.9; fy += 0.03) {
      for (let fx = 0.5; fx < 0.9; fx += 0.03) {
        const x = rect.left + fx * rect.width, y = rect.top + fy * rect.height;
        const label = v.labelAt(x, y);
        if (label !== null) return { x, y, label };
      }
    }
    return null;
  });
}

test('HoverHighlightsATorusAndItsLegendRowAndClickSelectsIt', async () => {
  const { page } = session;
  const spot = await pointOnTorus(page);
  assert.ok(spot, 'some point of the view shows a torus');
  await page.mouse.move(spot.x, spot.y);
  await page.waitForFunction((l) => window.toricutPage.state.viewer.hovered === l, spot.label);
  assert.deepEqual(await page.$$eval('#legend li.hover', (els) => els.map((e) => Number(e.dataset.label))), [spot.label]);
  const emissive = await page.evaluate(() => window.toricutPage.state.viewer.parts.map((p) => [p.label, p.object.material.emissive.getHex()]));
  assert.deepEqual(emissive.filter(([, e]) => e !== 0).map(([l]) => l), [spot.label], 'only the hovered torus is brightened');
  await page.mouse.click(spot.x, spot.y);
  assert.equal(await page.evaluate(() => window.toricutPage.state.viewer.selected), spot.label);
  assert.equal(await page.getAttribute(`#legend li[data-label="${spot.label}"]`, 'aria-current'), 'true');
  // Hovering a legend row highlights its torus in the view.
  await page.hover('#legend li:nth-child(5)');
  const rowLabel = Number(await page.getAttribute('#legend li:nth-child(5)', 'data-label'));
  assert.equal(await page.evaluate(() => window.toricutPage.state.viewer.hovered), rowLabel);
  // A double click isolates the torus under the pointer.
  await page.mouse.dblclick(spot.x, spot.y);
  const visible = await page.evaluate(() => window.toricutPage.state.viewer.parts.filter((p) => p.object.visible).map((p) => p.label));
  assert.deepEqual(visible, [spot.label]);
  await page.click('#show-all');
  assert.deepEqual(session.problems, []);
});
