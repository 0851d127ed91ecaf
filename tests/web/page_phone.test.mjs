// On a phone (390 × 844, touch) the header and the privacy note stay visible above
// the view, the whole model fits in the view, and every control is a 44 px tap
// target. With prefers-color-scheme: light the page and the view are light.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { openPage, waitIdle } from './support/harness.mjs';

let phone;
before(async () => {
  phone = await openPage({ viewport: { width: 390, height: 844 }, isMobile: true, colorScheme: 'light' });
  await phone.page.click('[data-id="plate-3"]');
  await phone.page.waitForFunction(() => !document.getElementById('result-panel').hidden, null, { timeout: 180_000 });
  await waitIdle(phone.page);
});
after(async () => { if (phone) await phone.close(); });

/** The element is on screen and nothing covers its middle. */
async function visibleAndOnTop(page, selector) {
  return page.$eval(selector, (e) => {
    const r = e.getBoundingClientRect();
    const x = r.left + Math.min(r.width / 2, 20), y = r.top + r.height / 2;
    const top = document.elementFromPoint(x, y);
    return { inViewport: r.top >= 0 && r.bottom <= innerHeight && r.left >= 0 && r.right <= innerWidth && r.width > 0,
      onTop: !!top && (top === e || e.contains(top)), rect: [r.left, r.top, r.width, r.height] };
  });
}

test('HeaderAndPrivacyNoteAreVisibleAboveTheView', async () => {
  const { page } = phone;
  await page.evaluate(() => window.scrollTo(0, 0));
  for (const selector of ['.topbar h1', '#privacy']) {
    const v = await visibleAndOnTop(page, selector);
    assert.ok(v.inViewport && v.onTop, `${selector} visible: ${JSON.stringify(v)}`);
  }
  const [header, view] = await Promise.all([page.$eval('.topbar', (e) => e.getBoundingClientRect().bottom),
    page.$eval('#viewport canvas', (e) => e.getBoundingClientRect().top)]);
  assert.ok(view >= header, `the view (top ${view}) starts below the header (bottom ${header})`);
  const width = await page.evaluate(() => document.documentElement.scrollWidth);
  assert.ok(width <= 390, `no sideways scrolling (${width} px wide)`);
});

test('TheWholeModelIsInTheView', async () => {
  const { page } = phone;
  // Every pixel on the canvas's border is background: the model touches no edge, so
  // nothing is cropped; and some pixels are not background: the model is there.
  const { edgeHits, inside, size } = await page.evaluate(async () => {
    window.toricutPage.state.viewer.renderNow();
    const canvas = document.querySelector('#viewport canvas');
    const bitmap = await createImageBitmap(canvas);
    const c = new OffscreenCanvas(bitmap.width, bitmap.height);
    const ctx = c.getContext('2d');
    ctx.drawImage(bitmap, 0, 0);
    const { data, width, height } = ctx.getImageData(0, 0, bitmap.width, bitmap.height);
    const bg = [data[0], data[1], data[2]];
    const isBg = (i) => Math.abs(data[i] - bg[0]) + Math.abs(data[i + 1] - bg[1]) + Math.abs(data[i + 2] - bg[2]) < 12;
    let edgeHits = 0, inside = 0;
    for (let y = 0; y < height; y++) {
      for (let x = 0; x < width; x++) {
        const edge = x < 2 || y < 2 || x >= width - 2 || y >= height - 2;
        if (!isBg(4 * (y * width + x))) { if (edge) edgeHits++; else inside++; }
      }
    }
    return { edgeHits, inside: inside / (width * height), size: [width, height] };
  });
  assert.equal(edgeHits, 0, `model pixels on the border of the ${size.join(' × ')} view`);
  assert.ok(inside > 0.05, `the model covers ${(inside * 100).toFixed(1)} % of the view`);
});

test('EveryControlIsA44PixelTapTarget', async () => {
  const { page } = phone;
  const small = await page.$$eval('button, .toggles label, .option label, input[type=number]', (els) => els
    .filter((e) => e.getClientRects().length > 0 && getComputedStyle(e).visibility !== 'hidden')
    .map((e) => ({ what: e.id || e.className || e.textContent.trim().slice(0, 20), w: e.getBoundingClientRect().width, h: e.getBoundingClientRect().height }))
    .filter((b) => b.w < 44 || b.h < 44));
  assert.deepEqual(small, []);
});

test('LightThemeMakesThePageAndTheViewLight', async () => {
  const { page } = phone;
  const luminance = (rgb) => { const [r, g, b] = rgb.match(/\d+/g).map(Number); return (0.2126 * r + 0.7152 * g + 0.0722 * b) / 255; };
  assert.ok(luminance(await page.evaluate(() => getComputedStyle(document.documentElement).backgroundColor)) > 0.8, 'light page');
  assert.ok(luminance(await page.$eval('.panel', (e) => getComputedStyle(e).backgroundColor)) > 0.8, 'light panels');
  assert.ok(luminance(await page.$eval('.panel', (e) => getComputedStyle(e).color)) < 0.3, 'dark text');
  const corner = await page.evaluate(async () => {
    window.toricutPage.state.viewer.renderNow();
    const bitmap = await createImageBitmap(document.querySelector('#viewport canvas'));
    const c = new OffscreenCanvas(4, 4);
    c.getContext('2d').drawImage(bitmap, 0, 0);
    const d = c.getContext('2d').getImageData(0, 0, 1, 1).data;
    return `rgb(${d[0]}, ${d[1]}, ${d[2]})`;
  });
  assert.ok(luminance(corner) > 0.7, `light 3D view (${corner})`);
  assert.deepEqual(phone.problems, []);
});
