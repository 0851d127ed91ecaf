// Torus colours. The first seven follow the hues of the Okabe–Ito palette (Okabe &
// Ito 2008, "Color Universal Design"), distinguishable under the common
// colour-vision deficiencies; five more hues make twelve. Every colour has a
// mid luminance, so it keeps a contrast of at least 2:1 against the view's dark
// and its light background (style.css, viewer.js), and any two differ clearly
// (CIE Lab ΔE ≥ 20; tests/web/palette.test.mjs checks both).
//
// Adjacent tori always get different colours: a greedy colouring of the part
// adjacency graph takes, for each part, a colour none of its coloured neighbours
// has (the least used such colour, so many tori spread over the palette). A part
// with neighbours of every palette colour (more than 11 neighbours) gets an extra
// colour, so the colouring is proper at any genus.

export const torusPalette = ['#D48A00', '#3E9BDB', '#009E73', '#A89400', '#0067A8', '#D55E00',
  '#CC79A7', '#8E6AC8', '#8C5A2B', '#5FA83A', '#E0457B', '#1FA9A0'];
export const unassignedColour = '#9a9a9a'; // triangles of genus-0 components (label -1)

/** Colour of palette index i: the palette, then golden-angle hues at mid lightness. */
export function torusColour(i) {
  if (i < torusPalette.length) return torusPalette[i];
  const hue = ((i - torusPalette.length) * 137.508 + 20) % 360;
  return `hsl(${hue.toFixed(1)}, 60%, 42%)`;
}

/**
 * Part adjacency from per-triangle labels: parts sharing a vertex are adjacent.
 * triangles: flat vertex ids (3 per triangle); labels: per triangle (-1 = none).
 * Returns a Map label -> Set of adjacent labels (labels >= 0 only).
 */
export function partAdjacency(triangles, labels, vertexCount) {
  const first = new Int32Array(vertexCount).fill(-1); // a label at each vertex
  const more = new Map(); // vertex -> Set of its labels, only where there are several
  const adjacency = new Map();
  for (let t = 0; t < labels.length; t++) {
    const label = labels[t];
    if (label < 0) continue;
    if (!adjacency.has(label)) adjacency.set(label, new Set());
    for (let i = 0; i < 3; i++) {
      const v = triangles[3 * t + i];
      if (first[v] < 0) first[v] = label;
      else if (first[v] !== label) {
        if (!more.has(v)) more.set(v, new Set([first[v]]));
        more.get(v).add(label);
      }
    }
  }
  for (const around of more.values()) {
    for (const a of around) for (const b of around) if (a !== b) adjacency.get(a).add(b);
  }
  return adjacency;
}

/**
 * Colour index per label (Map label -> index for torusColour); deterministic
 * (labels in ascending order); no two adjacent labels share an index.
 */
export function colourParts(adjacency, paletteSize = torusPalette.length) {
  const labels = [...adjacency.keys()].sort((a, b) => a - b);
  const colour = new Map();
  const used = [];
  for (const label of labels) {
    const taken = new Set();
    for (const n of adjacency.get(label)) if (colour.has(n)) taken.add(colour.get(n));
    let best = -1;
    for (let c = 0; c < Math.max(paletteSize, used.length); c++) {
      if (taken.has(c)) continue;
      if (best < 0 || (used[c] || 0) < (used[best] || 0)) best = c;
    }
    if (best < 0) best = Math.max(paletteSize, used.length); // every colour is next door: a new one
    colour.set(label, best);
    used[best] = (used[best] || 0) + 1;
  }
  return colour;
}
