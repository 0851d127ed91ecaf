// The progress line: a percentage with every stage, and when the core refines a
// too-coarse mesh (the gallery's 23-face 3-torus) and runs the stages again, the
// line says so and the bar starts again instead of standing still.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { openPage, waitIdle } from './support/harness.mjs';

let session;
before(async () => { session = await openPage(); });
after(async () => { if (session) await session.close(); });

test('ProgressShowsPercentagesAndSaysWhenTheMeshIsRefined', async () => {
  const { page } = session;
  await page.evaluate(() => {
    window.progressSeen = [];
    const line = document.getElementById('stage-name'), bar = document.getElementById('progress');
    new MutationObserver(() => window.progressSeen.push({ text: line.textContent, pct: Number(bar.getAttribute('aria-valuenow')) }))
      .observe(line, { childList: true, characterData: true, subtree: true });
  });
  await page.click('[data-id="3torus"]');
  await page.waitForFunction(() => !document.getElementById('result-panel').hidden, null, { timeout: 120_000 });
  await waitIdle(page);
  // Refined while the seeds were placed (the refinement may be taken back at the end).
  const warnings = await page.evaluate(() => window.toricutPage.state.result.warnings);
  assert.ok(warnings.some((w) => /where the seeds need room/.test(w)), 'the coarse 3-torus is refined: ' + JSON.stringify(warnings));
  const seen = (await page.evaluate(() => window.progressSeen)).filter((s) => !/^(Downloading|Reading|Diagnosing|Decomposing|Starting)/.test(s.text));
  assert.ok(seen.length > 3, JSON.stringify(seen));
  for (const s of seen) {
    assert.match(s.text, / · \d+ %$/, `a percentage in "${s.text}"`);
    assert.equal(Number(s.text.match(/(\d+) %$/)[1]), s.pct, 'the line and the bar agree');
  }
  const refined = seen.findIndex((s) => /refined where they collided \(round 1\), going on/.test(s.text));
  assert.ok(refined > 0, 'the refinement is announced');
  assert.ok(seen[refined].pct < seen[refined - 1].pct, 'the bar starts again with the refined mesh');
  assert.deepEqual(session.problems, []);
});
