// After the worker dies (out of memory, a trap), the page says so in words and
// the next job runs in a fresh worker. The crash is made real: a module worker
// that runs web/worker.js but aborts, like an Emscripten OOM, on one file name.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { openPage, waitIdle } from './support/harness.mjs';

let session;
before(async () => { session = await openPage(); });
after(async () => { if (session) await session.close(); });

test('WorkerOutOfMemoryIsReportedAndTheNextJobSucceeds', async () => {
  const { page } = session;
  const replies = await page.evaluate(async () => {
    const source = `
      import ${JSON.stringify(new URL('/worker.js', location.href).href)};
      const real = self.onmessage;
      self.onmessage = (event) => {
        if (event.data.name === 'crash.off') throw new Error('Aborted(OOM)');
        real(event);
      };`;
    const workerUrl = URL.createObjectURL(new Blob([source], { type: 'text/javascript' }));
    const { createToricut } = await import('/toricut.js');
    const tc = await createToricut({ workerUrl });
    const bytes = new Uint8Array(await (await fetch('/samples/eight.off')).arrayBuffer());
    const crashed = await tc.info(bytes, 'crash.off');
    const next = await tc.info(bytes, 'eight.off');
    // The page, given this instance, shows the crash in words and then recovers.
    const page = window.toricutPage;
    page.state.tc = tc;
    await page.loadBytes(bytes, 'crash.off', { autoRun: false });
    const message = document.getElementById('message').textContent;
    await page.loadBytes(bytes, 'eight.off', { autoRun: false });
    const genus = document.querySelector('#diagnosis tr[data-key="genus"] td').textContent;
    tc.dispose();
    return { crashed, next: { ok: next.ok, genus: next.genus }, message, genus,
      messageHidden: document.getElementById('message').hidden };
  });
  assert.equal(replies.crashed.ok, false);
  assert.equal(replies.crashed.code, 'out_of_memory');
  assert.deepEqual(replies.next, { ok: true, genus: 2 });
  assert.match(replies.message, /more memory than this browser tab/);
  assert.equal(replies.genus, '2');
  assert.equal(replies.messageHidden, true);
});

test('ModelUrlParameterOpensASameOriginMesh', async () => {
  const { page } = session;
  await page.goto(session.url + '?model=samples/eight.off');
  await page.waitForFunction(() => !document.getElementById('result-panel').hidden, null, { timeout: 120_000 });
  assert.equal(await page.textContent('#file-name'), 'eight.off');
  assert.equal((await page.$$('#legend li')).length, 2);
});

test('ModelUrlOfAnotherSiteIsRefusedWithoutARequest', async () => {
  const { page } = session;
  const before = session.requests.length;
  await page.goto(session.url + '?model=' + encodeURIComponent('http://example.invalid/x.off'));
  await page.waitForSelector('#message:not([hidden])');
  assert.match(await page.textContent('#message'), /Only meshes from this site/);
  assert.deepEqual(session.requests.slice(before).filter((r) => new URL(r).hostname === 'example.invalid'), []);
  assert.deepEqual(session.problems, []);
});

test('ChangingAnOptionReRunsTheDecomposition', async () => {
  const { page } = session;
  await page.goto(session.url + '?model=samples/eight.off');
  await page.waitForFunction(() => !document.getElementById('result-panel').hidden, null, { timeout: 120_000 });
  assert.equal(await page.evaluate(() => window.toricutPage.state.result.options.disjoint), false);
  await page.check('#disjoint');
  await page.waitForFunction(() => window.toricutPage.state.result && window.toricutPage.state.result.options.disjoint === true,
    null, { timeout: 120_000 });
  await page.fill('#beta', '0.8');
  await page.dispatchEvent('#beta', 'change');
  await page.waitForFunction(() => window.toricutPage.state.result && window.toricutPage.state.result.options.beta === 0.8,
    null, { timeout: 120_000 });
  await waitIdle(page);
  assert.equal(await page.getAttribute('#certificate', 'data-verified'), 'true');
});

test('ExplodeMovesToriApartAndBack', async () => {
  const { page } = session;
  const offsets = async () => page.evaluate(() => window.toricutPage.state.viewer.parts.map((p) => p.object.position.length()));
  assert.ok((await offsets()).every((d) => d === 0));
  await page.$eval('#explode', (el) => { el.value = '0.5'; el.dispatchEvent(new Event('input')); });
  assert.ok((await offsets()).some((d) => d > 0));
  await page.$eval('#explode', (el) => { el.value = '0'; el.dispatchEvent(new Event('input')); });
  assert.ok((await offsets()).every((d) => d === 0));
  assert.deepEqual(session.problems, []);
});
