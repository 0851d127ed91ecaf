// Per-torus exports from the page: the STL zip and the OBJ zip have one file per
// torus, and each file, read back here from its own faces (STL: vertices welded by
// position), has V − E + F and boundary loops of a punctured torus: genus 1.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { readFile, writeFile, mkdtemp } from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import { createToricut } from '../../web/toricut.js';
import { openPage, pickFile, waitIdle } from './support/harness.mjs';
import { meshToOffText } from './support/meshes.mjs';
import { unzip } from './support/zip.mjs';

let session;
let plateOff;
before(async () => {
  const tc = await createToricut();
  plateOff = Buffer.from(meshToOffText(await tc.generate('plate', { holes: 3 })));
  session = await openPage();
  await session.page.check('#disjoint'); // cut loops never touch: every part's boundary is a set of simple loops
  await pickFile(session.page, 'plate3.off', plateOff);
  await session.page.waitForFunction(() => !document.getElementById('result-panel').hidden, null, { timeout: 180_000 });
  await waitIdle(session.page);
});
after(async () => { if (session) await session.close(); });

function readStl(bytes) {
  const n = bytes.readUInt32LE(80);
  assert.equal(bytes.length, 84 + 50 * n, 'binary STL size');
  const ids = new Map();
  const faces = [];
  for (let k = 0; k < n; k++) {
    const face = [];
    for (let i = 0; i < 3; i++) {
      const o = 84 + 50 * k + 12 + 12 * i;
      const key = [0, 4, 8].map((j) => bytes.readFloatLE(o + j)).join(',');
      if (!ids.has(key)) ids.set(key, ids.size);
      face.push(ids.get(key));
    }
    faces.push(face);
  }
  return { vertices: ids.size, faces };
}

function readObj(text) {
  let vertices = 0;
  const faces = [];
  for (const line of text.split('\n')) {
    const [kind, ...rest] = line.trim().split(/\s+/);
    if (kind === 'v') vertices++;
    else if (kind === 'f') faces.push(rest.map((r) => parseInt(r, 10) - 1));
  }
  return { vertices, faces };
}

/** Euler characteristic, boundary loops and genus (χ = 2 − 2g − b) from the faces. */
function topology({ vertices, faces }) {
  const edges = new Map();
  for (const f of faces) {
    for (let i = 0; i < f.length; i++) {
      const a = f[i], b = f[(i + 1) % f.length];
      const key = a < b ? `${a},${b}` : `${b},${a}`;
      edges.set(key, (edges.get(key) || 0) + 1);
    }
  }
  const boundary = [...edges].filter(([, n]) => n === 1).map(([k]) => k.split(',').map(Number));
  assert.ok([...edges.values()].every((n) => n <= 2), 'manifold edges');
  // Boundary loops: connected components of the boundary edges.
  const parent = new Map();
  const find = (x) => { while (parent.get(x) !== x) x = parent.get(x); return x; };
  for (const [a, b] of boundary) {
    for (const v of [a, b]) if (!parent.has(v)) parent.set(v, v);
    parent.set(find(a), find(b));
  }
  const loops = new Set([...parent.keys()].map(find)).size;
  const euler = vertices - edges.size + faces.length;
  return { euler, loops, genus: (2 - euler - loops) / 2, faces: faces.length };
}

async function downloadZip(selector) {
  const { page } = session;
  const [file] = await Promise.all([page.waitForEvent('download'), page.click(selector)]);
  const bytes = await readFile(await file.path());
  return { name: file.suggestedFilename(), bytes, entries: unzip(bytes) };
}

for (const format of ['stl', 'obj']) {
  test(`Each${format.toUpperCase()}InTheZipIsAGenusOnePart`, async () => {
    const { page } = session;
    const { name, bytes, entries } = await downloadZip(`#export-${format}`);
    assert.equal(name, `plate3-tori-${format}.zip`);
    // Another zip reader agrees (Python's zipfile, CRCs checked).
    const dir = await mkdtemp(path.join(os.tmpdir(), 'toricut-zip-'));
    await writeFile(path.join(dir, 'parts.zip'), bytes);
    const check = spawnSync('python3', ['-m', 'zipfile', '-t', path.join(dir, 'parts.zip')], { encoding: 'utf8' });
    assert.equal(check.status, 0, check.stdout + check.stderr);
    const labels = await page.evaluate(() => Array.from(window.toricutPage.state.result.labels));
    const tori = [...new Set(labels)].filter((l) => l >= 0).sort((a, b) => a - b);
    assert.deepEqual(entries.map((e) => e.name), tori.map((l) => `plate3-torus-${l}.${format}`));
    let faces = 0;
    for (const entry of entries) {
      const t = topology(format === 'stl' ? readStl(entry.bytes) : readObj(entry.bytes.toString('utf8')));
      assert.equal(t.genus, 1, `${entry.name}: χ ${t.euler}, ${t.loops} boundary loops`);
      assert.ok(t.loops >= 1, `${entry.name} is cut open`);
      const label = Number(entry.name.match(/torus-(\d+)/)[1]);
      assert.equal(t.faces, labels.filter((l) => l === label).length, `${entry.name} has its torus's triangles`);
      faces += t.faces;
    }
    assert.equal(faces, labels.length, 'every triangle in one file');
    assert.deepEqual(session.problems, []);
  });
}

// ---------------------------------------------------------------- watertight
const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

/** Does segment p→q cross triangle abc strictly inside both (Möller–Trumbore)? */
function segmentHitsTriangle(p, q, a, b, c) {
  const d = sub(q, p), e1 = sub(b, a), e2 = sub(c, a);
  const h = cross(d, e2), det = dot(e1, h);
  if (Math.abs(det) < 1e-12) return false; // parallel (coplanar overlaps are not looked for)
  const s = sub(p, a), u = dot(s, h) / det;
  const qv = cross(s, e1), v = dot(d, qv) / det, t = dot(e2, qv) / det;
  const eps = 1e-7;
  return u > eps && v > eps && u + v < 1 - eps && t > eps && t < 1 - eps;
}

/** OBJ with its positions: {points, faces}. */
function readObjPoints(text) {
  const points = [], faces = [];
  for (const line of text.split('\n')) {
    const [kind, ...rest] = line.trim().split(/\s+/);
    if (kind === 'v') points.push(rest.map(Number));
    else if (kind === 'f') faces.push(rest.map((r) => parseInt(r, 10) - 1));
  }
  return { points, faces };
}

test('WatertightObjPartsAreClosedOrientedManifoldGenusOneWithoutCapIntersections', async () => {
  const { page } = session;
  await page.check('#watertight');
  const { name, entries } = await downloadZip('#export-obj');
  await page.uncheck('#watertight');
  assert.equal(name, 'plate3-tori-obj-closed.zip');
  const labels = await page.evaluate(() => Array.from(window.toricutPage.state.result.labels));
  assert.equal(entries.length, new Set(labels.filter((l) => l >= 0)).size);
  for (const entry of entries) {
    const { points, faces } = readObjPoints(entry.bytes.toString('utf8'));
    const t = topology({ vertices: points.length, faces });
    assert.equal(t.loops, 0, `${entry.name} is closed`);
    assert.equal(t.euler, 0, `${entry.name}: χ = 0`);
    assert.equal(t.genus, 1, `${entry.name}: genus 1`);
    // Oriented: every directed edge once (its twin in the neighbouring face runs the other way).
    const directed = new Set();
    for (const f of faces) for (let i = 0; i < 3; i++) {
      const k = `${f[i]}>${f[(i + 1) % 3]}`;
      assert.ok(!directed.has(k), `${entry.name}: edge ${k} twice in one direction`);
      directed.add(k);
    }
    // Manifold vertices: the faces round each vertex form one fan (one cycle of its link edges).
    const link = new Map();
    for (const f of faces) for (let i = 0; i < 3; i++) {
      const v = f[i];
      if (!link.has(v)) link.set(v, new Map());
      link.get(v).set(f[(i + 1) % 3], f[(i + 2) % 3]);
    }
    for (const [v, around] of link) {
      const first = around.keys().next().value;
      let steps = 0;
      for (let w = first; ; ) { w = around.get(w); steps++; if (w === first || w === undefined || steps > around.size) break; }
      assert.equal(steps, around.size, `${entry.name}: vertex ${v} is a single fan`);
    }
    // The caps (faces after the torus's own triangles) cross no other face.
    const own = labels.filter((l) => l === Number(entry.name.match(/torus-(\d+)/)[1])).length;
    assert.ok(faces.length > own, `${entry.name} has caps`);
    for (let c = own; c < faces.length; c++) {
      const cap = faces[c].map((i) => points[i]);
      for (let f = 0; f < faces.length; f++) {
        if (faces[f].some((i) => faces[c].includes(i))) continue;
        const other = faces[f].map((i) => points[i]);
        for (let i = 0; i < 3; i++) {
          assert.ok(!segmentHitsTriangle(cap[i], cap[(i + 1) % 3], ...other) && !segmentHitsTriangle(other[i], other[(i + 1) % 3], ...cap),
            `${entry.name}: cap face ${c} crosses face ${f}`);
        }
      }
    }
  }
  assert.deepEqual(session.problems, []);
});
