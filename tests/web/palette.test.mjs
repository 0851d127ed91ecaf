// web/palette.js: the torus colours stay distinguishable from each other and from
// the view's dark and light backgrounds, and the colouring of the part adjacency
// graph is proper (no two adjacent parts share a colour) whatever the degree.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { colourParts, partAdjacency, torusColour, torusPalette } from '../../web/palette.js';
import { repoRoot } from './support/harness.mjs';

const linear = (c) => (c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4);
const rgb = (hex) => [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16) / 255);
const luminance = (hex) => { const [r, g, b] = rgb(hex).map(linear); return 0.2126 * r + 0.7152 * g + 0.0722 * b; };
const contrast = (a, b) => { const [x, y] = [luminance(a), luminance(b)].sort((p, q) => q - p); return (x + 0.05) / (y + 0.05); };
function lab(hex) {
  const [r, g, b] = rgb(hex).map(linear);
  const f = (t) => (t > 0.008856 ? Math.cbrt(t) : 7.787 * t + 16 / 116);
  const X = f((0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047), Y = f(0.2126 * r + 0.7152 * g + 0.0722 * b);
  const Z = f((0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883);
  return [116 * Y - 16, 500 * (X - Y), 200 * (Y - Z)];
}

// The view's backgrounds, read from where they are set.
const viewerSource = readFileSync(path.join(repoRoot, 'web', 'viewer.js'), 'utf8');
const backgrounds = Object.fromEntries([...viewerSource.matchAll(/(dark|light)Background = '(#[0-9a-fA-F]{6})'/g)].map((m) => [m[1], m[2]]));

test('PaletteColoursStandOutOnTheDarkAndTheLightView', () => {
  assert.ok(backgrounds.dark && backgrounds.light, 'viewer.js names its two backgrounds');
  for (const c of torusPalette) {
    for (const [name, bg] of Object.entries(backgrounds)) assert.ok(contrast(c, bg) >= 2, `${c} on ${name} ${bg}: ${contrast(c, bg).toFixed(2)}`);
  }
});

test('PaletteColoursDifferClearlyFromEachOther', () => {
  assert.ok(torusPalette.length >= 9, 'enough colours to colour a grid (8 neighbours) greedily');
  for (let i = 0; i < torusPalette.length; i++) {
    for (let j = i + 1; j < torusPalette.length; j++) {
      const d = Math.hypot(...lab(torusPalette[i]).map((x, k) => x - lab(torusPalette[j])[k]));
      assert.ok(d >= 20, `${torusPalette[i]} and ${torusPalette[j]}: ΔE ${d.toFixed(1)}`);
    }
  }
});

test('ColouringIsProperEvenWhenAPartTouchesMoreThanThePaletteSize', () => {
  // A wheel: part 0 touches 20 parts round it, which touch their neighbours in the ring.
  const adjacency = new Map([[0, new Set()]]);
  const n = 20;
  for (let i = 1; i <= n; i++) adjacency.set(i, new Set([0, ((i % n) + 1), (((i - 2 + n) % n) + 1)]));
  for (let i = 1; i <= n; i++) adjacency.get(0).add(i);
  const colour = colourParts(adjacency);
  for (const [a, ns] of adjacency) for (const b of ns) assert.notEqual(colour.get(a), colour.get(b), `${a}-${b}`);
  assert.equal(new Set([...colour.values()].map(torusColour)).size, new Set(colour.values()).size, 'distinct indices, distinct colours');
});

test('PartAdjacencyFindsEveryPairMeetingAtAVertex', () => {
  // Four triangles round vertex 0, each of another part: all six pairs touch.
  const triangles = [0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 1];
  const adjacency = partAdjacency(triangles, [0, 1, 2, 3], 5);
  for (let a = 0; a < 4; a++) assert.equal(adjacency.get(a).size, 3, `part ${a}`);
});
