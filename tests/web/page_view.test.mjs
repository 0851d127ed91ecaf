// View controls: Z up turns the model so its +z points up, the standard views look
// along the world axes, and the grid and axes toggle. Checked on the gallery torus
// (its axis is z): looking along the axis shows the hole at the centre of the view
// (background pixel), looking across it shows the ring (a mesh pixel).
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

/** Is the centre of the view background (the hole) or the mesh? */
async function centreIsBackground(page) {
  return page.evaluate(async () => {
    window.toricutPage.state.viewer.renderNow();
    const canvas = document.querySelector('#viewport canvas');
    const bitmap = await createImageBitmap(canvas);
    const c = new OffscreenCanvas(bitmap.width, bitmap.height);
    const ctx = c.getContext('2d');
    ctx.drawImage(bitmap, 0, 0);
    const px = (x, y) => ctx.getImageData(x, y, 1, 1).data;
    const bg = px(1, 1), mid = px(bitmap.width >> 1, bitmap.height >> 1);
    return Math.abs(bg[0] - mid[0]) + Math.abs(bg[1] - mid[1]) + Math.abs(bg[2] - mid[2]) < 12;
  });
}

const cameraDirection = (page) => page.evaluate(() => {
  const v = window.toricutPage.state.viewer;
  const centre = v.worldBounds().getCenter(v.camera.position.clone());
  return v.camera.position.clone().sub(centre).normalize().toArray().map((x) => Math.round(x * 1000) / 1000 + 0);
});

test('StandardViewsLookAlongTheAxes', async () => {
  const { page } = session;
  await page.click('[data-view="front"]');
  assert.deepEqual(await cameraDirection(page), [0, 0, 1]);
  assert.equal(await centreIsBackground(page), true, 'front view of a z-axis torus: the hole');
  await page.click('[data-view="top"]');
  assert.deepEqual(await cameraDirection(page), [0, 1, 0]);
  assert.equal(await centreIsBackground(page), false, 'top view: the ring across');
});

test('ZUpTurnsTheModelSoItsZPointsUp', async () => {
  const { page } = session;
  await page.check('#z-up');
  const { local, world } = await page.evaluate(() => {
    const v = window.toricutPage.state.viewer;
    const p = v.mesh.positions;
    const ext = [0, 1, 2].map((a) => { let lo = Infinity, hi = -Infinity; for (let i = a; i < p.length; i += 3) { lo = Math.min(lo, p[i]); hi = Math.max(hi, p[i]); } return hi - lo; });
    const b = v.worldBounds();
    return { local: ext, world: [b.max.x - b.min.x, b.max.y - b.min.y, b.max.z - b.min.z] };
  });
  assert.ok(Math.abs(world[0] - local[0]) < 1e-4 && Math.abs(world[1] - local[2]) < 1e-4 && Math.abs(world[2] - local[1]) < 1e-4,
    `world extents ${world} are the local ${local} with z up`);
  await page.click('[data-view="top"]');
  assert.equal(await centreIsBackground(page), true, 'z up, top view: looking down the axis, the hole');
  await page.click('[data-view="front"]');
  assert.equal(await centreIsBackground(page), false, 'z up, front view: the ring');
  await page.uncheck('#z-up');
  await page.click('[data-view="default"]');
});

test('GridAndAxesToggle', async () => {
  const { page } = session;
  assert.equal(await page.evaluate(() => window.toricutPage.state.viewer.gridVisible), false);
  await page.check('#show-grid');
  assert.equal(await page.evaluate(() => window.toricutPage.state.viewer.gridVisible), true);
  await page.uncheck('#show-grid');
  assert.equal(await page.evaluate(() => window.toricutPage.state.viewer.gridVisible), false);
  assert.deepEqual(session.problems, []);
});
