// The file's own normals and UVs reach the view and the exports: an OBJ with `vn` and
// `vt` on every corner (a genus-2 plate, one normal and one UV per vertex, chosen so
// that no computed normal could match them) is drawn with those normals and UVs, and
// the per-torus OBJ files and the GLB carry them.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { createToricut } from '../../web/toricut.js';
import { openPage, pickFile, waitIdle } from './support/harness.mjs';
import { unzip } from './support/zip.mjs';

let session;
let tc;
let plate;          // the generator's mesh: the OBJ's v and f, so the core's welded mesh is the same
let vertexNormal;   // per vertex, as written in the OBJ (float-rounded when read back)
let vertexUv;

/** Normal: the position turned and normalised (never the surface's normal); UV: the position scaled. */
function attributesOf(positions) {
  const n = positions.length / 3;
  const normals = new Float64Array(3 * n), uvs = new Float64Array(2 * n);
  for (let v = 0; v < n; v++) {
    const [x, y, z] = [positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]];
    const d = [y + 0.3, z - 0.2, x + 0.7];
    const len = Math.hypot(...d) || 1;
    for (let k = 0; k < 3; k++) normals[3 * v + k] = d[k] / len;
    uvs[2 * v] = 0.5 + 0.1 * x + 0.01 * z;
    uvs[2 * v + 1] = 0.5 + 0.1 * y + 0.03 * z;
  }
  return { normals, uvs };
}

function plateObj() {
  const lines = [];
  const { positions, triangles } = plate;
  for (let i = 0; i < positions.length; i += 3) lines.push(`v ${positions[i]} ${positions[i + 1]} ${positions[i + 2]}`);
  for (let i = 0; i < vertexUv.length; i += 2) lines.push(`vt ${vertexUv[i]} ${vertexUv[i + 1]}`);
  for (let i = 0; i < vertexNormal.length; i += 3) lines.push(`vn ${vertexNormal[i]} ${vertexNormal[i + 1]} ${vertexNormal[i + 2]}`);
  const c = (v) => `${v + 1}/${v + 1}/${v + 1}`;
  for (let i = 0; i < triangles.length; i += 3) lines.push(`f ${c(triangles[i])} ${c(triangles[i + 1])} ${c(triangles[i + 2])}`);
  return Buffer.from(lines.join('\n') + '\n');
}

before(async () => {
  tc = await createToricut();
  plate = await tc.generate('plate', { holes: 2 });
  ({ normals: vertexNormal, uvs: vertexUv } = attributesOf(plate.positions));
  session = await openPage();
  await pickFile(session.page, 'plate2.obj', plateObj());
  await session.page.waitForFunction(() => !document.getElementById('result-panel').hidden ||
    !document.getElementById('message').hidden, null, { timeout: 180_000 });
  await waitIdle(session.page);
});
after(async () => { if (session) await session.close(); });

async function download(selector) {
  const [file] = await Promise.all([session.page.waitForEvent('download'), session.page.click(selector)]);
  return readFile(await file.path());
}

const close = (a, b, eps = 1e-5) => Math.abs(a - b) <= eps;

test('AnObjWithVnAndVtIsDrawnWithTheFilesNormalsAndUvs', async () => {
  const { page } = session;
  assert.equal(await page.isHidden('#message'), true, await page.textContent('#message'));
  assert.equal(await page.getAttribute('#certificate', 'data-verified'), 'true');
  // Every drawn corner: [label, triangle, corner, normal xyz, uv] from the viewer's geometries.
  const drawn = await page.evaluate(() => {
    const { state } = window.toricutPage;
    const labels = state.labels;
    return state.viewer.parts.map((part) => {
      const g = part.object.geometry;
      const tris = [];
      for (let t = 0; t < labels.length; t++) if ((labels[t] >= 0 ? labels[t] : -1) === part.label) tris.push(t);
      return { label: part.label, tris, fromFile: g.userData.normalsFromFile === true,
        normal: Array.from(g.getAttribute('normal').array), uv: g.getAttribute('uv') ? Array.from(g.getAttribute('uv').array) : null };
    });
  });
  assert.equal(drawn.length, 2, 'two tori');
  const { triangles } = plate;
  let corners = 0;
  for (const part of drawn) {
    assert.equal(part.fromFile, true, `torus ${part.label}: normals from the file`);
    assert.ok(part.uv, `torus ${part.label} has a uv attribute`);
    assert.equal(part.normal.length, 9 * part.tris.length);
    assert.equal(part.uv.length, 6 * part.tris.length);
    part.tris.forEach((t, k) => {
      for (let i = 0; i < 3; i++) {
        const v = triangles[3 * t + i];
        for (let j = 0; j < 3; j++) {
          assert.ok(close(part.normal[9 * k + 3 * i + j], vertexNormal[3 * v + j]),
            `torus ${part.label} triangle ${t} corner ${i}: normal ${part.normal.slice(9 * k + 3 * i, 9 * k + 3 * i + 3)}`);
        }
        for (let j = 0; j < 2; j++) assert.ok(close(part.uv[6 * k + 2 * i + j], vertexUv[2 * v + j]));
        corners++;
      }
    });
  }
  assert.equal(corners, triangles.length, 'every corner drawn once');
  assert.deepEqual(session.problems, []);
});

test('EachPerTorusObjHasOneVtPerDistinctUvOfItsTorusAndEveryCornerUsesThem', async () => {
  const entries = unzip(await download('#export-obj'));
  const labels = await session.page.evaluate(() => Array.from(window.toricutPage.state.result.labels));
  // Per torus, how many distinct UVs and normals its corners have in the view (what the file must list).
  const distinct = await session.page.evaluate(() => {
    const { state } = window.toricutPage;
    const { uvs, normals } = state.viewer.mesh;
    const out = {};
    state.labels.forEach((l, t) => {
      out[l] = out[l] || { uv: new Set(), normal: new Set() };
      for (let i = 0; i < 3; i++) {
        const c = 3 * t + i;
        out[l].uv.add(`${uvs[2 * c]} ${uvs[2 * c + 1]}`);
        out[l].normal.add(`${normals[3 * c]} ${normals[3 * c + 1]} ${normals[3 * c + 2]}`);
      }
    });
    return Object.fromEntries(Object.entries(out).map(([l, s]) => [l, { uv: s.uv.size, normal: s.normal.size }]));
  });
  assert.equal(entries.length, 2);
  for (const entry of entries) {
    const text = entry.bytes.toString('utf8');
    const v = [], vt = [], vn = [], faces = [];
    for (const line of text.split('\n')) {
      const [kind, ...rest] = line.trim().split(/\s+/);
      if (kind === 'v') v.push(rest.map(Number));
      else if (kind === 'vt') vt.push(rest.map(Number));
      else if (kind === 'vn') vn.push(rest.map(Number));
      else if (kind === 'f') faces.push(rest.map((c) => c.split('/').map(Number)));
    }
    const label = Number(entry.name.match(/torus-(\d+)/)[1]);
    assert.equal(faces.length, labels.filter((l) => l === label).length, `${entry.name}: its torus's triangles`);
    // One vt (vn) per distinct UV (normal) of the torus's corners; the input has one per vertex, so at most as many as v.
    assert.equal(vt.length, distinct[label].uv, `${entry.name}: ${vt.length} vt`);
    assert.equal(vn.length, distinct[label].normal, `${entry.name}: ${vn.length} vn`);
    assert.ok(vt.length <= v.length && vt.length > v.length / 2, `${entry.name}: ${vt.length} vt for ${v.length} v`);
    for (const face of faces) {
      assert.equal(face.length, 3);
      for (const [vi, ti, ni] of face) {
        assert.ok(vi >= 1 && vi <= v.length && ti >= 1 && ti <= vt.length && ni >= 1 && ni <= vn.length, `${entry.name}: corner ${vi}/${ti}/${ni}`);
        // The UV and normal of a corner are those of its vertex in the input (matched by position).
        const p = v[vi - 1];
        const expectedUv = [0.5 + 0.1 * p[0] + 0.01 * p[2], 0.5 + 0.1 * p[1] + 0.03 * p[2]];
        assert.ok(close(vt[ti - 1][0], expectedUv[0], 1e-4) && close(vt[ti - 1][1], expectedUv[1], 1e-4), `${entry.name}: vt ${vt[ti - 1]}`);
        assert.ok(close(Math.hypot(...vn[ni - 1]), 1, 1e-4), `${entry.name}: unit vn`);
      }
    }
    // The core reads the part back with a normal and a UV on every corner.
    const back = await tc.read(entry.bytes, entry.name);
    assert.equal(back.ok, true, back.message);
    assert.equal(back.uvs.length, 6 * faces.length);
    assert.equal(back.normals.length, 9 * faces.length);
  }
  assert.deepEqual(session.problems, []);
});

test('TheGlbCarriesEachTorussNormalsAndTexcoords', async () => {
  const glb = await download('#export-glb');
  const jsonLength = glb.readUInt32LE(12);
  const doc = JSON.parse(glb.subarray(20, 20 + jsonLength).toString('utf8'));
  const tori = doc.meshes.filter((m) => m.primitives.every((p) => p.mode === undefined || p.mode === 4));
  assert.equal(tori.length, 2);
  for (const mesh of tori) {
    for (const primitive of mesh.primitives) {
      assert.ok('NORMAL' in primitive.attributes && 'TEXCOORD_0' in primitive.attributes, JSON.stringify(primitive.attributes));
      const count = doc.accessors[primitive.attributes.POSITION].count;
      assert.equal(doc.accessors[primitive.attributes.TEXCOORD_0].count, count);
    }
  }
  assert.deepEqual(session.problems, []);
});
