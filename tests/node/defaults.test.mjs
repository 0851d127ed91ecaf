// The defaults web/toricut.d.ts documents are the core's: a decompose with no
// options reports the options it used (docs/decompose-schema.md `options`), and
// each one must match the "(default X)" of its declaration; web/toricut.js's
// defaultOptions must match them too.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { loadCore, repoRoot } from './load.mjs';
import { defaultOptions } from '../../web/toricut.js';

const dts = readFileSync(path.join(repoRoot, 'web', 'toricut.d.ts'), 'utf8');
const block = dts.slice(dts.indexOf('interface ToricutOptions'), dts.indexOf('}', dts.indexOf('interface ToricutOptions')));

/** key -> documented default (as JSON text), from `/** ... default X ... *\/ key?: type;`. */
function documentedDefaults() {
  const out = {};
  for (const m of block.matchAll(/\/\*\*([^*]*?)\*\/\s*(\w+)\?:/g)) {
    const d = m[1].match(/\bdefault ([^):;,]+)/);
    if (d) out[m[2]] = JSON.parse(d[1].trim());
  }
  return out;
}

async function coreDefaults() {
  const core = await loadCore();
  const torus = core.generate('torus', '{}');
  const lines = [`OFF\n${torus.positions.length / 3} ${torus.triangles.length / 3} 0`];
  for (let i = 0; i < torus.positions.length; i += 3) lines.push(`${torus.positions[i]} ${torus.positions[i + 1]} ${torus.positions[i + 2]}`);
  for (let i = 0; i < torus.triangles.length; i += 3) lines.push(`3 ${torus.triangles[i]} ${torus.triangles[i + 1]} ${torus.triangles[i + 2]}`);
  const result = JSON.parse(core.decompose(new TextEncoder().encode(lines.join('\n')), 'torus.off', '{}', () => {}));
  assert.equal(result.ok, true, result.message);
  return result.options;
}

test('EveryOptionDeclaredInToricutDtsDocumentsTheCoresDefault', async () => {
  const core = await coreDefaults();
  const documented = documentedDefaults();
  assert.deepEqual(Object.keys(documented).sort(), Object.keys(core).sort(), 'each option the core reports has a documented default');
  for (const [key, value] of Object.entries(core)) assert.equal(documented[key], value, `${key}: toricut.d.ts says ${documented[key]}, the core uses ${value}`);
});

test('DefaultOptionsOfToricutJsAreTheCores', async () => {
  const core = await coreDefaults();
  for (const [key, value] of Object.entries(defaultOptions)) assert.equal(value, core[key], key);
});
