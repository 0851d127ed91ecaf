// <toricut-viewer> on a plain HTML page (web/examples/element.html, one line of
// markup and an import map): it decomposes its src, shows the tori in its own
// view with a legend, follows attribute changes and refuses a bad α.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { defaultOptions } from '../../web/toricut.js';
import { foreignRequests, openPage } from './support/harness.mjs';

let session;
before(async () => { session = await openPage({ path: 'examples/element.html' }); });
after(async () => { if (session) await session.close(); });

const result = (page) => page.evaluate(() => {
  const r = document.querySelector('toricut-viewer').result;
  return r && { genus: r.genus, parts: r.numParts, certified: r.certificate.ok, options: r.options };
});

test('TheElementDecomposesItsSourceAndShowsALegend', async () => {
  const { page } = session;
  await page.waitForFunction(() => document.querySelector('toricut-viewer').result, null, { timeout: 120_000 });
  const r = await result(page);
  assert.deepEqual([r.genus, r.parts, r.certified], [2, 2, true]);
  assert.deepEqual([r.options.alpha, r.options.beta, r.options.disjoint],
    [defaultOptions.alpha, defaultOptions.beta, defaultOptions.disjoint], 'no attributes: the defaults');
  const legend = await page.$$eval('toricut-viewer >> li', (els) => els.map((e) => [e.textContent, e.dataset.colour]));
  assert.deepEqual(legend.map(([t]) => t), ['Torus 0', 'Torus 1']);
  assert.notEqual(legend[0][1], legend[1][1], 'two colours');
  assert.match(await page.textContent('toricut-viewer >> .status'), /genus 2 → 2 tori, verified/);
  // The view draws both tori: pixels of each legend colour's hue in the element's canvas.
  const drawn = await page.evaluate(async (colours) => {
    const el = document.querySelector('toricut-viewer');
    el.viewer.renderNow();
    const bitmap = await createImageBitmap(el.shadowRoot.querySelector('canvas'));
    const c = new OffscreenCanvas(bitmap.width, bitmap.height);
    const ctx = c.getContext('2d');
    ctx.drawImage(bitmap, 0, 0);
    const { data } = ctx.getImageData(0, 0, bitmap.width, bitmap.height);
    const hue = (r, g, b) => { const mx = Math.max(r, g, b), mn = Math.min(r, g, b); if (mx === mn) return -1;
      const h = mx === r ? ((g - b) / (mx - mn)) % 6 : mx === g ? (b - r) / (mx - mn) + 2 : (r - g) / (mx - mn) + 4; return (h * 60 + 360) % 360; };
    return colours.map((hex) => {
      const n = parseInt(hex.slice(1), 16), h0 = hue(n >> 16, (n >> 8) & 255, n & 255);
      let count = 0;
      for (let i = 0; i < data.length; i += 4) {
        const mx = Math.max(data[i], data[i + 1], data[i + 2]), mn = Math.min(data[i], data[i + 1], data[i + 2]);
        if (mx < 40 || (mx - mn) / mx < 0.3) continue;
        const d = Math.abs(hue(data[i], data[i + 1], data[i + 2]) - h0);
        if (Math.min(d, 360 - d) <= 8) count++;
      }
      return count / (data.length / 4);
    });
  }, legend.map(([, c]) => c));
  for (const share of drawn) assert.ok(share > 0.005, `each torus is drawn (${drawn.map((s) => s.toFixed(3))})`);
});

test('AttributeChangesRunAgainAndABadAlphaIsRefused', async () => {
  const { page } = session;
  const error = page.evaluate(() => new Promise((resolve) => document.querySelector('toricut-viewer')
    .addEventListener('error', (e) => resolve(e.detail), { once: true })));
  await page.evaluate(() => document.querySelector('toricut-viewer').setAttribute('alpha', '-1'));
  assert.equal((await error).code, 'invalid_argument');
  assert.match(await page.textContent('toricut-viewer >> .status'), /alpha="-1" is not a number ≥ 0/);
  assert.equal(await result(page), null, 'no result for a refused option');
  await page.evaluate(() => { const el = document.querySelector('toricut-viewer'); el.setAttribute('alpha', '2'); el.setAttribute('disjoint', ''); });
  await page.waitForFunction(() => document.querySelector('toricut-viewer').result, null, { timeout: 120_000 });
  const r = await result(page);
  assert.equal(r.options.alpha, 2);
  assert.equal(r.options.disjoint, true);
  assert.equal(r.certified, true);
  assert.deepEqual(foreignRequests(session.requests, session.origin), []);
  assert.deepEqual(session.problems, []);
});
