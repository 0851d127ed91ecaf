// Page overhead on top of the core (docs/benchmark.md "Page overhead"): drops a
// 20k-triangle genus-2 mesh on the page in headless Chromium (the browser tests'
// harness) a few times and prints, per run, the page's timeline marks (web/page.js
// performance.mark 'toricut:*') and the core's own time (result.timings.total).
//   node scripts/page_overhead.mjs [runs=3]
import { createToricut } from '../web/toricut.js';
import { dropFile, openPage, waitIdle } from '../tests/web/support/harness.mjs';
import { meshToOffText } from '../tests/web/support/meshes.mjs';

const runs = Number(process.argv[2] || 3);
const tc = await createToricut();
const off = Buffer.from(meshToOffText(await tc.generate('chain', { k: 2, resolution: 100 })));
const session = await openPage();
const ms = (x) => Math.round(x);
try {
  console.log('| run | triangles | diagnosis (core info) | display mesh (core read) | mesh drawn (during the decompose) | decompose call | core total | page overhead (wall − core total) |');
  console.log('|---|---|---|---|---|---|---|---|');
  for (let run = 1; run <= runs; run++) {
    await dropFile(session.page, `chain-${run}.off`, off);
    await session.page.waitForFunction(() => performance.getEntriesByName('toricut:result').length > 0, null, { timeout: 300_000 });
    await waitIdle(session.page);
    const r = await session.page.evaluate(() => {
      const t = (n) => performance.getEntriesByName('toricut:' + n)[0].startTime;
      const result = window.toricutPage.state.result;
      return { triangles: result.labels.length, info: t('info') - t('load'), display: t('display-mesh') - t('info'),
        shown: t('shown') - t('decompose'), call: t('result') - t('decompose'), core: result.timings.total, wall: t('result') - t('load') };
    });
    console.log(`| ${run} | ${r.triangles} | ${ms(r.info)} ms | ${ms(r.display)} ms | ${ms(r.shown)} ms | ${ms(r.call)} ms | ${ms(r.core)} ms | ${ms(r.wall - r.core)} ms |`);
  }
} finally {
  await session.close();
}
