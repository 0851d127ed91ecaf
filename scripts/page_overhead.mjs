// Page overhead on top of the core (docs/benchmark.md "Page overhead"): drops a
// 20k-triangle genus-2 mesh on the page in headless Chromium (the browser tests'
// harness) a few times and prints, per run, the page's timeline marks (web/page.js
// performance.mark 'toricut:*') and the core's own time (result.timings.total).
//   node scripts/page_overhead.mjs [runs=3]            one page, `runs` files dropped on it in turn
//   node scripts/page_overhead.mjs [pages=6] --fresh   `pages` fresh pages (a new browser each), two
//                                                      files each: every page's first file is a
//                                                      "first file after page load"
// Then the medians: first files, later files.
import { createToricut } from '../web/toricut.js';
import { dropFile, openPage, waitIdle } from '../tests/web/support/harness.mjs';
import { meshToOffText } from '../tests/web/support/meshes.mjs';

const args = process.argv.slice(2);
const fresh = args.includes('--fresh');
const runs = Number(args.find((a) => /^\d+$/.test(a)) || (fresh ? 6 : 3));
const tc = await createToricut();
const off = Buffer.from(meshToOffText(await tc.generate('chain', { k: 2, resolution: 100 })));
const ms = (x) => Math.round(x);
const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length ? (s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2) : NaN;
};

async function measure(session, name) {
  // The previous file's marks go first, so the wait below cannot see its 'result'.
  await session.page.evaluate(() => performance.clearMarks());
  await dropFile(session.page, name, off);
  await session.page.waitForFunction(() => performance.getEntriesByName('toricut:result').length > 0 &&
    window.toricutPage.state.result, null, { timeout: 300_000 });
  await waitIdle(session.page);
  return session.page.evaluate(() => {
    const t = (n) => {
      const e = performance.getEntriesByName('toricut:' + n)[0];
      return e ? e.startTime : NaN;
    };
    const result = window.toricutPage.state.result;
    return { triangles: result.labels.length, info: t('info') - t('load'), display: t('display-mesh') - t('info'),
      shown: t('shown') - t('decompose'), call: t('reply') - t('decompose'), showResult: t('result') - t('reply'),
      core: result.timings.total, wall: t('result') - t('load') };
  });
}

console.log('| page | file | triangles | diagnosis (core info) | display mesh (core read) | mesh drawn (during the decompose) | decompose call | result drawn | core total | page overhead (wall − core total) |');
console.log('|---|---|---|---|---|---|---|---|---|---|');
const first = [], later = [];
const row = (page, file, r) => {
  (file === 1 ? first : later).push(r.wall - r.core);
  console.log(`| ${page} | ${file} | ${r.triangles} | ${ms(r.info)} ms | ${ms(r.display)} ms | ${ms(r.shown)} ms | ${ms(r.call)} ms | ` +
    `${ms(r.showResult)} ms | ${ms(r.core)} ms | ${ms(r.wall - r.core)} ms |`);
};
if (fresh) {
  for (let p = 1; p <= runs; p++) {
    const session = await openPage();
    try {
      for (let f = 1; f <= 2; f++) row(p, f, await measure(session, `chain-${f}.off`));
    } finally {
      await session.close();
    }
  }
} else {
  const session = await openPage();
  try {
    for (let f = 1; f <= runs; f++) row(1, f, await measure(session, `chain-${f}.off`));
  } finally {
    await session.close();
  }
}
console.log(`\nfirst file after page load: median ${ms(median(first))} ms over ${first.length} (${first.map(ms).join(', ')})`);
if (later.length) console.log(`later files: median ${ms(median(later))} ms over ${later.length} (${later.map(ms).join(', ')})`);
