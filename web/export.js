// Exports of a decomposition: a GLB with one node per torus (its colour as the
// material, and a per-vertex `_TORUS_ID` attribute), one STL or OBJ file per torus
// in a zip, the result JSON with the input's SHA-256, and a PNG screenshot.
// Everything is made in the page; nothing is uploaded.
import * as THREE from 'three';
import { GLTFExporter } from 'three/addons/exporters/GLTFExporter.js';

/**
 * A three.js scene with one mesh per part, each with its own compact vertices.
 * mesh: {positions: Float32Array, triangles: Uint32Array, normals?, uvs?}; labels: per triangle;
 * parts: [{label, colour}] (label -1 = triangles in no torus). The file's normals and UVs
 * (per triangle corner, as the core's `read` gives them) become the parts' NORMAL and
 * TEXCOORD_0 (v turned down again, as glTF wants), a vertex split where its corners differ;
 * without them the normals are computed and there are no UVs.
 */
export function buildPartsScene(mesh, labels, parts) {
  const scene = new THREE.Scene();
  scene.name = 'toricut';
  const nt = mesh.triangles.length / 3;
  const fileNormals = mesh.normals && mesh.normals.length === 9 * nt ? mesh.normals : null;
  const fileUvs = mesh.uvs && mesh.uvs.length === 6 * nt ? mesh.uvs : null;
  for (const part of parts) {
    const remap = new Map();
    const positions = [];
    const normals = [];
    const uvs = [];
    const index = [];
    for (let t = 0; t < labels.length; t++) {
      const l = labels[t] >= 0 ? labels[t] : -1;
      if (l !== part.label) continue;
      for (let i = 0; i < 3; i++) {
        const v = mesh.triangles[3 * t + i];
        const c = 3 * t + i;
        // One glTF vertex per distinct (position, normal, uv).
        const key = fileNormals || fileUvs
          ? `${v}|${fileNormals ? Array.from(fileNormals.subarray(3 * c, 3 * c + 3)).join(',') : ''}|${fileUvs ? fileUvs[2 * c] + ',' + fileUvs[2 * c + 1] : ''}`
          : v;
        let id = remap.get(key);
        if (id === undefined) {
          id = remap.size;
          remap.set(key, id);
          positions.push(mesh.positions[3 * v], mesh.positions[3 * v + 1], mesh.positions[3 * v + 2]);
          if (fileNormals) normals.push(fileNormals[3 * c], fileNormals[3 * c + 1], fileNormals[3 * c + 2]);
          if (fileUvs) uvs.push(fileUvs[2 * c], 1 - fileUvs[2 * c + 1]);
        }
        index.push(id);
      }
    }
    if (!index.length) continue;
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
    // glTF custom attributes start with "_"; the exporter writes this as _TORUS_ID.
    geometry.setAttribute('_torus_id', new THREE.Float32BufferAttribute(new Float32Array(remap.size).fill(part.label), 1));
    geometry.setIndex(index);
    if (fileNormals) geometry.setAttribute('normal', new THREE.Float32BufferAttribute(normals, 3));
    else geometry.computeVertexNormals();
    if (fileUvs) geometry.setAttribute('uv', new THREE.Float32BufferAttribute(uvs, 2));
    const material = new THREE.MeshStandardMaterial({ color: part.colour, roughness: 0.6, metalness: 0 });
    material.name = part.label >= 0 ? `torus ${part.label}` : 'no torus';
    const node = new THREE.Mesh(geometry, material);
    node.name = part.label >= 0 ? `torus ${part.label}` : 'genus 0 (no torus)';
    node.userData = { torusId: part.label };
    scene.add(node);
  }
  return scene;
}

/**
 * The loops as glTF line primitives under one node "loops": each loop a node named
 * "<kind> loop <i>" (i as in the result JSON's list), a LINE_LOOP when closed, a
 * LINE_STRIP when open. loops: {kind: {polylines, closed: boolean[] | boolean, colour}}.
 */
function loopsGroup(loops) {
  const group = new THREE.Group();
  group.name = 'loops';
  for (const [kind, { polylines, closed, colour }] of Object.entries(loops)) {
    const material = new THREE.LineBasicMaterial({ color: colour });
    material.name = `${kind} loops`;
    polylines.forEach((line, i) => {
      if (!Array.isArray(line) || line.length < 2) return;
      const geometry = new THREE.BufferGeometry();
      geometry.setAttribute('position', new THREE.Float32BufferAttribute(line.flat(), 3));
      const isClosed = Array.isArray(closed) ? closed[i] !== false : closed !== false;
      const object = isClosed ? new THREE.LineLoop(geometry, material) : new THREE.Line(geometry, material);
      object.name = `${kind.replace(/s$/, '')} loop ${i}`;
      group.add(object);
    });
  }
  return group;
}

/** GLB bytes (ArrayBuffer) of buildPartsScene, with the loops (see loopsGroup) when given. */
export async function exportGlb(mesh, labels, parts, loops = null) {
  const scene = buildPartsScene(mesh, labels, parts);
  if (loops) scene.add(loopsGroup(loops));
  const exporter = new GLTFExporter();
  return exporter.parseAsync(scene, { binary: true, onlyVisible: false });
}

export async function sha256Hex(bytes) {
  const digest = await crypto.subtle.digest('SHA-256', bytes);
  return [...new Uint8Array(digest)].map((b) => b.toString(16).padStart(2, '0')).join('');
}

/** The decompose JSON (the CLI's schema) with the input file's name, size and SHA-256 added to `input`. */
export async function exportJson(result, bytes, name) {
  const input = { ...(result.input || {}), name, bytes: bytes.byteLength, sha256: await sha256Hex(bytes) };
  return JSON.stringify({ ...result, input });
}

/** Saves a Blob / ArrayBuffer / string / data URL as a download. */
export function download(data, fileName, type) {
  const a = document.createElement('a');
  let url;
  if (typeof data === 'string' && data.startsWith('data:')) url = data;
  else url = URL.createObjectURL(data instanceof Blob ? data : new Blob([data], { type }));
  a.href = url;
  a.download = fileName;
  document.body.appendChild(a);
  a.click();
  a.remove();
  if (url.startsWith('blob:')) setTimeout(() => URL.revokeObjectURL(url), 10000);
}

/**
 * Each part as its own compact mesh: [{label, positions: Float32Array, triangles: Uint32Array,
 * normals, uvs}] in ascending label order (label -1, triangles in no torus, last when present).
 * normals (9 per triangle) and uvs (6 per triangle) are the mesh's per-corner ones for the
 * part's triangles in order, or null when the mesh has none.
 */
export function splitParts(mesh, labels) {
  const nt = mesh.triangles.length / 3;
  const fileNormals = mesh.normals && mesh.normals.length === 9 * nt ? mesh.normals : null;
  const fileUvs = mesh.uvs && mesh.uvs.length === 6 * nt ? mesh.uvs : null;
  const byLabel = new Map();
  for (let t = 0; t < labels.length; t++) {
    const l = labels[t] >= 0 ? labels[t] : -1;
    if (!byLabel.has(l)) byLabel.set(l, []);
    byLabel.get(l).push(t);
  }
  const order = [...byLabel.keys()].sort((a, b) => (a < 0) - (b < 0) || a - b);
  return order.map((label) => {
    const tris = byLabel.get(label);
    const remap = new Map();
    const triangles = new Uint32Array(3 * tris.length);
    tris.forEach((t, k) => {
      for (let i = 0; i < 3; i++) {
        const v = mesh.triangles[3 * t + i];
        if (!remap.has(v)) remap.set(v, remap.size);
        triangles[3 * k + i] = remap.get(v);
      }
    });
    const positions = new Float32Array(3 * remap.size);
    for (const [v, id] of remap) positions.set(mesh.positions.subarray(3 * v, 3 * v + 3), 3 * id);
    let normals = null, uvs = null;
    if (fileNormals) {
      normals = new Float32Array(9 * tris.length);
      tris.forEach((t, k) => normals.set(fileNormals.subarray(9 * t, 9 * t + 9), 9 * k));
    }
    if (fileUvs) {
      uvs = new Float32Array(6 * tris.length);
      tris.forEach((t, k) => uvs.set(fileUvs.subarray(6 * t, 6 * t + 6), 6 * k));
    }
    return { label, positions, triangles, normals, uvs };
  });
}

/**
 * Wavefront OBJ text of one part (shared vertices, 1-based indices as the format wants).
 * With the part's per-corner uvs / normals: `vt` / `vn` lines (each distinct value once)
 * and `f v/vt/vn` corners. Triangles past the attributes (the caps of a watertight part)
 * have no `vt` and, when the part has normals, their own flat `vn`.
 */
export function partToObj(part, name) {
  const lines = [`# toricut: ${name}`, `o ${name.replace(/\s+/g, '_')}`];
  const p = part.positions, t = part.triangles;
  for (let i = 0; i < p.length; i += 3) lines.push(`v ${p[i]} ${p[i + 1]} ${p[i + 2]}`);
  const withAttributes = part.normals ? part.normals.length / 9 : part.uvs ? part.uvs.length / 6 : 0;
  if (!withAttributes) {
    for (let i = 0; i < t.length; i += 3) lines.push(`f ${t[i] + 1} ${t[i + 1] + 1} ${t[i + 2] + 1}`);
    return lines.join('\n') + '\n';
  }
  // Distinct values, numbered from 1 in order of first use.
  const table = (keyword) => {
    const ids = new Map();
    return (values) => {
      const key = values.join(' ');
      let id = ids.get(key);
      if (id === undefined) {
        id = ids.size + 1;
        ids.set(key, id);
        lines.push(`${keyword} ${key}`);
      }
      return id;
    };
  };
  const vt = table('vt'), vn = table('vn');
  const faces = [];
  for (let k = 0; k < t.length / 3; k++) {
    const corners = [];
    let capNormal = 0;
    if (k >= withAttributes && part.normals) {
      const [a, b, c] = [3 * t[3 * k], 3 * t[3 * k + 1], 3 * t[3 * k + 2]];
      const u = [p[b] - p[a], p[b + 1] - p[a + 1], p[b + 2] - p[a + 2]];
      const w = [p[c] - p[a], p[c + 1] - p[a + 1], p[c + 2] - p[a + 2]];
      const n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
      const len = Math.hypot(...n) || 1;
      capNormal = vn(n.map((x) => x / len));
    }
    for (let i = 0; i < 3; i++) {
      const c = 3 * k + i;
      const v = t[c] + 1;
      if (k >= withAttributes) corners.push(capNormal ? `${v}//${capNormal}` : `${v}`);
      else if (part.uvs && part.normals) {
        corners.push(`${v}/${vt([part.uvs[2 * c], part.uvs[2 * c + 1]])}/${vn([part.normals[3 * c], part.normals[3 * c + 1], part.normals[3 * c + 2]])}`);
      } else if (part.uvs) corners.push(`${v}/${vt([part.uvs[2 * c], part.uvs[2 * c + 1]])}`);
      else corners.push(`${v}//${vn([part.normals[3 * c], part.normals[3 * c + 1], part.normals[3 * c + 2]])}`);
    }
    faces.push(`f ${corners.join(' ')}`);
  }
  return lines.concat(faces).join('\n') + '\n';
}

/** Binary STL of one part: an 80-byte header, the triangle count, 50 bytes per triangle. */
export function partToStl(part, name) {
  const n = part.triangles.length / 3;
  const buffer = new ArrayBuffer(84 + 50 * n);
  const view = new DataView(buffer);
  const header = new TextEncoder().encode(`toricut ${name}`.slice(0, 80));
  new Uint8Array(buffer, 0, 80).set(header);
  view.setUint32(80, n, true);
  const p = part.positions, t = part.triangles;
  for (let k = 0; k < n; k++) {
    const o = 84 + 50 * k;
    const [a, b, c] = [3 * t[3 * k], 3 * t[3 * k + 1], 3 * t[3 * k + 2]];
    const u = [p[b] - p[a], p[b + 1] - p[a + 1], p[b + 2] - p[a + 2]];
    const w = [p[c] - p[a], p[c + 1] - p[a + 1], p[c + 2] - p[a + 2]];
    const nx = u[1] * w[2] - u[2] * w[1], ny = u[2] * w[0] - u[0] * w[2], nz = u[0] * w[1] - u[1] * w[0];
    const len = Math.hypot(nx, ny, nz) || 1;
    view.setFloat32(o, nx / len, true); view.setFloat32(o + 4, ny / len, true); view.setFloat32(o + 8, nz / len, true);
    for (let i = 0; i < 3; i++) {
      const v = [a, b, c][i];
      for (let j = 0; j < 3; j++) view.setFloat32(o + 12 + 12 * i + 4 * j, p[v + j], true);
    }
    // The 2-byte attribute count stays 0.
  }
  return new Uint8Array(buffer);
}

const crcTable = (() => {
  const table = new Uint32Array(256);
  for (let n = 0; n < 256; n++) {
    let c = n;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    table[n] = c >>> 0;
  }
  return table;
})();

function crc32(bytes) {
  let c = 0xffffffff;
  for (let i = 0; i < bytes.length; i++) c = crcTable[(c ^ bytes[i]) & 0xff] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}

/**
 * A zip archive (stored, no compression) of [{name, bytes: Uint8Array | string}]:
 * local headers, the files, the central directory (PKWARE APPNOTE, section 4.3).
 */
export function zip(files) {
  const dosDate = (1 << 5) | 1; // 1980-01-01, the format's first day (no clock is read)
  const encoder = new TextEncoder();
  const chunks = [];
  const central = [];
  let offset = 0;
  for (const file of files) {
    const name = encoder.encode(file.name);
    const data = typeof file.bytes === 'string' ? encoder.encode(file.bytes) : file.bytes;
    const crc = crc32(data);
    const local = new DataView(new ArrayBuffer(30));
    local.setUint32(0, 0x04034b50, true); // local file header signature
    local.setUint16(4, 20, true);         // version needed: 2.0
    local.setUint16(6, 0x0800, true);     // names are UTF-8
    local.setUint16(12, dosDate, true);
    local.setUint32(14, crc, true);
    local.setUint32(18, data.length, true);
    local.setUint32(22, data.length, true);
    local.setUint16(26, name.length, true);
    chunks.push(new Uint8Array(local.buffer), name, data);
    const entry = new DataView(new ArrayBuffer(46));
    entry.setUint32(0, 0x02014b50, true); // central directory header signature
    entry.setUint16(4, 20, true);
    entry.setUint16(6, 20, true);
    entry.setUint16(8, 0x0800, true);
    entry.setUint16(14, dosDate, true);
    entry.setUint32(16, crc, true);
    entry.setUint32(20, data.length, true);
    entry.setUint32(24, data.length, true);
    entry.setUint16(28, name.length, true);
    entry.setUint32(42, offset, true);
    central.push(new Uint8Array(entry.buffer), name);
    offset += 30 + name.length + data.length;
  }
  const size = central.reduce((n, c) => n + c.length, 0);
  const end = new DataView(new ArrayBuffer(22));
  end.setUint32(0, 0x06054b50, true);     // end of central directory signature
  end.setUint16(8, files.length, true);
  end.setUint16(10, files.length, true);
  end.setUint32(12, size, true);
  end.setUint32(16, offset, true);
  return new Blob([...chunks, ...central, new Uint8Array(end.buffer)], { type: 'application/zip' });
}

/**
 * The part closed for 3D printing: each boundary loop (a cut opening) capped by a fan
 * of triangles round a new vertex at the loop's centroid, oriented like the part, so
 * a punctured torus becomes a closed genus-1 surface. Returns null when a boundary
 * vertex has more than one outgoing boundary edge (two openings touch there, cuts not
 * disjoint): such a part cannot be capped this way.
 */
export function capBoundaries(part) {
  const t = part.triangles;
  const count = new Map();
  const key = (a, b) => (a < b ? `${a},${b}` : `${b},${a}`);
  for (let i = 0; i < t.length; i += 3) {
    for (let j = 0; j < 3; j++) {
      const k = key(t[i + j], t[i + (j + 1) % 3]);
      count.set(k, (count.get(k) || 0) + 1);
    }
  }
  const next = new Map(); // boundary half-edge a -> b, in the faces' orientation
  for (let i = 0; i < t.length; i += 3) {
    for (let j = 0; j < 3; j++) {
      const a = t[i + j], b = t[i + (j + 1) % 3];
      if (count.get(key(a, b)) !== 1) continue;
      if (next.has(a)) return null;
      next.set(a, b);
    }
  }
  const positions = Array.from(part.positions);
  const triangles = Array.from(t);
  const done = new Set();
  for (const start of next.keys()) {
    if (done.has(start)) continue;
    const loop = [];
    for (let v = start; !done.has(v); v = next.get(v)) {
      if (!next.has(v)) return null;
      done.add(v);
      loop.push(v);
    }
    const c = positions.length / 3;
    const centroid = [0, 1, 2].map((a) => loop.reduce((sum, v) => sum + part.positions[3 * v + a], 0) / loop.length);
    positions.push(...centroid);
    for (let i = 0; i < loop.length; i++) triangles.push(loop[(i + 1) % loop.length], loop[i], c);
  }
  // The attributes stay those of the part's own triangles (the first ones); the caps have none.
  return { label: part.label, positions: Float32Array.from(positions), triangles: Uint32Array.from(triangles),
    normals: part.normals || null, uvs: part.uvs || null };
}

/**
 * A zip with one STL ('stl') or OBJ ('obj') file per torus, named by its label as in
 * the legend and the GLB; watertight: each part's openings capped (capBoundaries).
 * Returns {blob, uncapped: labels that could not be capped (exported open)}.
 */
export function exportPartsZip(mesh, labels, format, baseName, { watertight = false } = {}) {
  const uncapped = [];
  const parts = splitParts(mesh, labels).map((part) => {
    if (!watertight) return part;
    const closed = capBoundaries(part);
    if (!closed) uncapped.push(part.label);
    return closed || part;
  });
  const files = parts.map((part) => {
    const name = part.label >= 0 ? `torus ${part.label}` : 'no torus';
    const file = `${baseName}-${part.label >= 0 ? `torus-${part.label}` : 'no-torus'}.${format}`;
    return { name: file, bytes: format === 'stl' ? partToStl(part, name) : partToObj(part, name) };
  });
  return { blob: zip(files), uncapped };
}
