// Torus colours: the Okabe–Ito palette (Okabe & Ito 2008, "Color Universal
// Design"), distinguishable under the common colour-vision deficiencies, without
// its black (kept for the loops). Adjacent tori get different colours by a greedy
// colouring of the part adjacency graph that prefers the least-used colour, so
// a few tori all get distinct colours and many tori spread over the palette.

export const torusPalette = ['#E69F00', '#56B4E9', '#009E73', '#F0E442', '#0072B2', '#D55E00', '#CC79A7'];
export const unassignedColour = '#9a9a9a'; // triangles of genus-0 components (label -1)

/**
 * Part adjacency from per-triangle labels: parts sharing a vertex are adjacent.
 * triangles: flat vertex ids (3 per triangle); labels: per triangle (-1 = none).
 * Returns a Map label -> Set of adjacent labels (labels >= 0 only).
 */
export function partAdjacency(triangles, labels, vertexCount) {
  const first = new Int32Array(vertexCount).fill(-2);
  const adjacency = new Map();
  const link = (a, b) => {
    if (!adjacency.has(a)) adjacency.set(a, new Set());
    if (!adjacency.has(b)) adjacency.set(b, new Set());
    adjacency.get(a).add(b);
    adjacency.get(b).add(a);
  };
  for (let t = 0; t < labels.length; t++) {
    const label = labels[t];
    if (label < 0) continue;
    if (!adjacency.has(label)) adjacency.set(label, new Set());
    for (let i = 0; i < 3; i++) {
      const v = triangles[3 * t + i];
      if (first[v] === -2) first[v] = label;
      else if (first[v] !== label) link(first[v], label);
    }
  }
  return adjacency;
}

/** Colour index per label (Map label -> palette index); deterministic (labels in ascending order). */
export function colourParts(adjacency, paletteSize = torusPalette.length) {
  const labels = [...adjacency.keys()].sort((a, b) => a - b);
  const colour = new Map();
  const used = new Array(paletteSize).fill(0);
  for (const label of labels) {
    const taken = new Array(paletteSize).fill(0);
    for (const n of adjacency.get(label)) if (colour.has(n)) taken[colour.get(n)]++;
    let best = 0;
    for (let c = 1; c < paletteSize; c++) {
      // Fewest neighbours with this colour first (0 when possible), then least used, then lowest index.
      if (taken[c] < taken[best] || (taken[c] === taken[best] && used[c] < used[best])) best = c;
    }
    colour.set(label, best);
    used[best]++;
  }
  return colour;
}
