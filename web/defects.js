// Defect edges for highlighting on the displayed (exactly welded) mesh: boundary
// edges (one incident triangle) and non-manifold edges (three or more). The core's
// diagnosis gives the counts the page reports; this only finds where to draw them.

/** Returns {boundary: [[a,b],...], nonManifold: [[a,b],...]} as position pairs. */
export function findDefectEdges(mesh) {
  const { positions, triangles } = mesh;
  const nv = positions.length / 3;
  const counts = new Map(); // undirected edge key (a*nv+b, a<b) -> number of triangles
  for (let t = 0; t < triangles.length; t += 3) {
    for (let i = 0; i < 3; i++) {
      const a = triangles[t + i], b = triangles[t + ((i + 1) % 3)];
      if (a === b) continue;
      const key = a < b ? a * nv + b : b * nv + a;
      counts.set(key, (counts.get(key) || 0) + 1);
    }
  }
  const point = (v) => [positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]];
  const boundary = [], nonManifold = [];
  const keys = [...counts.keys()].sort((x, y) => x - y);
  for (const key of keys) {
    const n = counts.get(key);
    if (n === 2) continue;
    const a = Math.floor(key / nv), b = key % nv;
    (n === 1 ? boundary : nonManifold).push([point(a), point(b)]);
  }
  return { boundary, nonManifold };
}

/**
 * Positions of non-manifold vertices: the triangles around the vertex form more
 * than one fan (connected through edges at the vertex), or an edge at it has
 * three or more triangles.
 */
export function findNonManifoldVertices(mesh) {
  const { positions, triangles } = mesh;
  const nv = positions.length / 3;
  const nt = triangles.length / 3;
  // Triangles around each vertex, CSR.
  const start = new Int32Array(nv + 1);
  for (let i = 0; i < triangles.length; i++) start[triangles[i] + 1]++;
  for (let v = 0; v < nv; v++) start[v + 1] += start[v];
  const fill = start.slice(0, nv);
  const around = new Int32Array(triangles.length);
  for (let t = 0; t < nt; t++) for (let i = 0; i < 3; i++) around[fill[triangles[3 * t + i]]++] = t;
  const out = [];
  const parent = new Map();
  const find = (x) => { while (parent.get(x) !== x) { parent.set(x, parent.get(parent.get(x))); x = parent.get(x); } return x; };
  for (let v = 0; v < nv; v++) {
    const begin = start[v], end = start[v + 1];
    if (end - begin < 2) continue;
    parent.clear();
    const byOther = new Map(); // other endpoint of an edge at v -> triangles on it
    for (let k = begin; k < end; k++) {
      const t = around[k];
      parent.set(t, t);
      for (let i = 0; i < 3; i++) {
        const w = triangles[3 * t + i];
        if (w === v) continue;
        if (!byOther.has(w)) byOther.set(w, []);
        byOther.get(w).push(t);
      }
    }
    let nonManifoldEdge = false;
    for (const list of byOther.values()) {
      if (list.length > 2) nonManifoldEdge = true;
      for (let i = 1; i < list.length; i++) parent.set(find(list[i]), find(list[0]));
    }
    const fans = new Set();
    for (let k = begin; k < end; k++) fans.add(find(around[k]));
    if (nonManifoldEdge || fans.size > 1) out.push([positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]]);
  }
  return out;
}
