// Makes the page screenshots for the README (docs/screenshots/): a gallery
// sample, and the 82k-face botijo from ../shared/meshes when it is there.
//   node tests/web/make_screenshots.mjs        (after npm run build)
import { existsSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { openPage, pickFile, repoRoot, waitIdle } from './support/harness.mjs';

const out = path.join(repoRoot, 'docs', 'screenshots');
const botijo = path.join(repoRoot, '..', 'shared', 'meshes', 'closed', 'dir_botijo_g5_82k.off');

async function shoot(session, file, { explode = 0 } = {}) {
  const { page } = session;
  await waitIdle(page, 900_000);
  await page.waitForFunction(() => !document.getElementById('result-panel').hidden, null, { timeout: 900_000 });
  await page.$eval('#explode', (el, v) => { el.value = String(v); el.dispatchEvent(new Event('input')); }, explode);
  await page.waitForTimeout(500);
  await page.screenshot({ path: path.join(out, file) });
  if (session.problems.length) throw new Error(session.problems.join('\n'));
  console.log('wrote', path.join(out, file));
}

const session = await openPage();
try {
  await session.page.click('[data-id="plate-3"]');
  await shoot(session, 'gallery-plate.png');
  if (existsSync(botijo)) {
    await pickFile(session.page, path.basename(botijo), readFileSync(botijo));
    await session.page.waitForFunction(() => !document.getElementById('job-panel').hidden);
    await shoot(session, 'botijo.png');
  } else {
    console.log(`skipped the botijo: ${botijo} is not there`);
  }
} finally {
  await session.close();
}
