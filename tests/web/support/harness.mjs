// Browser-test harness: the project's static server (scripts/serve.mjs) on a free
// 127.0.0.1 port, Debian's chromium driven by playwright-core (headless,
// SwiftShader WebGL), and a record of everything that could go wrong unseen:
// uncaught errors, console errors, CSP violations and any request that leaves
// 127.0.0.1 (such requests are also blocked, so a test cannot reach out).
import { chromium } from 'playwright-core';
import { existsSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { startServer } from '../../../scripts/serve.mjs';

export const repoRoot = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..', '..');
export const chromiumPath = process.env.TORICUT_CHROMIUM || '/usr/bin/chromium';
export const cgalMeshes = process.env.TORICUT_CGAL_MESHES
  ? path.resolve(process.env.TORICUT_CGAL_MESHES)
  : path.join(repoRoot, '.cache', 'cgal', 'data', 'meshes');

export const chromiumArgs = ['--headless', '--no-sandbox', '--enable-unsafe-swiftshader', '--use-angle=swiftshader',
  '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'];

export function requireBuild() {
  for (const f of ['web/wasm/toricut_core.js', 'web/wasm/toricut_core.wasm', 'node_modules/three/build/three.module.js']) {
    if (!existsSync(path.join(repoRoot, f))) throw new Error(`${f} is missing: run \`npm install\` and \`npm run build\` first`);
  }
}

/**
 * Starts server + browser + page (path: another page under web/, e.g. 'examples/element.html';
 * viewport, colorScheme 'dark' | 'light', isMobile: a phone).
 * Returns {page, url, problems, requests, close()}.
 * problems: uncaught page errors, console errors, CSP violations, blocked requests.
 */
export async function openPage({ query = '', path: pagePath = '', viewport = { width: 1280, height: 800 }, colorScheme = 'dark', isMobile = false } = {}) {
  requireBuild();
  const { server, url } = await startServer({ port: 0 });
  const origin = new URL(url).origin;
  const browser = await chromium.launch({ executablePath: chromiumPath, args: chromiumArgs, headless: true });
  const context = await browser.newContext({ viewport, colorScheme, isMobile, hasTouch: isMobile, acceptDownloads: true });
  const problems = [];
  const requests = [];
  await context.route('**/*', (route) => {
    const target = route.request().url();
    if (target.startsWith(origin + '/') || target.startsWith('blob:') || target.startsWith('data:')) return route.continue();
    problems.push(`blocked request to ${target}`);
    return route.abort();
  });
  const page = await context.newPage();
  page.on('request', (r) => requests.push(r.url()));
  page.on('pageerror', (e) => problems.push(`uncaught: ${e.message}`));
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console error: ${m.text()}`); });
  page.on('worker', (w) => w.on('console', (m) => { if (m.type() === 'error') problems.push(`worker console error: ${m.text()}`); }));
  await page.addInitScript(() => {
    document.addEventListener('securitypolicyviolation', (e) => {
      console.error(`CSP violation: ${e.violatedDirective} ${e.blockedURI}`);
    });
  });
  await page.goto(url + pagePath + query);
  // The toricut page says when its core is ready; another page (pagePath) is ready when loaded.
  if (!pagePath) await page.waitForFunction(() => document.body.dataset.ready === 'true', null, { timeout: 60_000 });
  return {
    page, url, origin, problems, requests, context,
    async close() {
      await browser.close();
      await new Promise((resolve) => server.close(resolve));
    },
  };
}

/** Waits until the page is idle after a load / decompose (job panel hidden). */
export async function waitIdle(page, timeout = 300_000) {
  await page.waitForFunction(() => document.getElementById('job-panel').hidden, null, { timeout, polling: 100 });
}

/** Gives a file to the page's file input, as a user picking it would. */
export async function pickFile(page, name, buffer) {
  await page.setInputFiles('#file-input', { name, mimeType: 'application/octet-stream', buffer: Buffer.from(buffer) });
}

/** Drops a file on the page through a DataTransfer, as a user dragging it would. */
export async function dropFile(page, name, buffer) {
  const data = Buffer.from(buffer).toString('base64');
  await page.evaluate(({ name, data }) => {
    const bytes = Uint8Array.from(atob(data), (c) => c.charCodeAt(0));
    const transfer = new DataTransfer();
    transfer.items.add(new File([bytes], name));
    const target = document.getElementById('viewport');
    for (const type of ['dragenter', 'dragover', 'drop']) {
      target.dispatchEvent(new DragEvent(type, { dataTransfer: transfer, bubbles: true, cancelable: true }));
    }
  }, { name, data });
}

/** Every request went to the test server (or was a blob:/data: URL made by the page). */
export function foreignRequests(requests, origin) {
  return requests.filter((r) => !(r.startsWith(origin + '/') || r.startsWith('blob:') || r.startsWith('data:')));
}

/**
 * Which of `colours` (CSS hex) appear in the canvas: a colour counts when at least
 * `minShare` of the canvas pixels are saturated and within 8° of its hue (shading
 * changes lightness, not hue). Returns the colours found.
 */
export async function coloursInCanvas(page, colours, minShare = 0.003) {
  return page.evaluate(async ({ colours, minShare }) => {
    const hue = (r, g, b) => {
      const max = Math.max(r, g, b), min = Math.min(r, g, b);
      if (max - min < 1e-6) return null;
      let h;
      if (max === r) h = ((g - b) / (max - min)) % 6;
      else if (max === g) h = (b - r) / (max - min) + 2;
      else h = (r - g) / (max - min) + 4;
      return (h * 60 + 360) % 360;
    };
    const targets = colours.map((hex) => {
      const n = parseInt(hex.slice(1), 16);
      return { hex, h: hue((n >> 16) / 255, ((n >> 8) & 255) / 255, (n & 255) / 255), count: 0 };
    });
    // The viewer renders on the next animation frame after a change; draw now so
    // the pixels read here are those of the current state (no race with rAF).
    window.toricutPage?.state?.viewer?.renderNow?.();
    const canvas = document.querySelector('#viewport canvas');
    const bitmap = await createImageBitmap(canvas);
    const c = new OffscreenCanvas(bitmap.width, bitmap.height);
    const ctx = c.getContext('2d');
    ctx.drawImage(bitmap, 0, 0);
    const { data } = ctx.getImageData(0, 0, bitmap.width, bitmap.height);
    for (let i = 0; i < data.length; i += 4) {
      const r = data[i] / 255, g = data[i + 1] / 255, b = data[i + 2] / 255;
      const max = Math.max(r, g, b), min = Math.min(r, g, b);
      if (max < 0.15 || (max - min) / max < 0.3) continue; // dark background, greys, highlights
      const h = hue(r, g, b);
      for (const t of targets) {
        const d = Math.abs(h - t.h);
        if (Math.min(d, 360 - d) <= 8) t.count++;
      }
    }
    const total = data.length / 4;
    return targets.filter((t) => t.count / total >= minShare).map((t) => t.hex);
  }, { colours, minShare });
}
