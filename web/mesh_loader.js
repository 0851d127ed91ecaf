// Display geometry for the page: reads a mesh file with three.js's loaders into
// flat, welded arrays whose triangles are in the core's documented order
// (core/io/read.h: faces in file order, polygons fan-triangulated (v0,v1,v2),
// (v0,v2,v3), ...; glTF primitives in depth-first node order), so the core's
// per-triangle labels colour the right triangles.
//
// The core always reads the original bytes itself (it owns diagnosis and error
// messages). The one exception is compressed glTF (Draco, meshopt): the core has
// no decoders, so the page decodes it with the decoders that ship in the `three`
// package and hands the core the decoded triangles as an OFF file.
import { Vector3 } from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { DRACOLoader } from 'three/addons/loaders/DRACOLoader.js';
import { OBJLoader } from 'three/addons/loaders/OBJLoader.js';
import { PLYLoader } from 'three/addons/loaders/PLYLoader.js';
import { STLLoader } from 'three/addons/loaders/STLLoader.js';
import { MeshoptDecoder } from 'three/addons/libs/meshopt_decoder.module.js';

export const supportedExtensions = ['glb', 'gltf', 'obj', 'ply', 'stl', 'off'];

export function extensionOf(name, bytes) {
  if (bytes && bytes.length >= 4 && bytes[0] === 0x67 && bytes[1] === 0x6c && bytes[2] === 0x54 && bytes[3] === 0x46) {
    return 'glb';
  }
  const m = /\.([a-z0-9]+)$/i.exec(name || '');
  return m ? m[1].toLowerCase() : '';
}

// ---------------------------------------------------------------- soup collection
// A soup is {positions: number[] (xyz per corner-vertex), triangles: number[]} before welding.
function appendGeometry(soup, geometry, matrix) {
  const pos = geometry.getAttribute('position');
  if (!pos) return;
  const base = soup.positions.length / 3;
  const v = new Vector3();
  for (let i = 0; i < pos.count; i++) {
    v.fromBufferAttribute(pos, i);
    if (matrix) v.applyMatrix4(matrix);
    soup.positions.push(v.x, v.y, v.z);
  }
  const index = geometry.getIndex();
  const groups = geometry.groups && geometry.groups.length ? geometry.groups : null;
  const count = index ? index.count : pos.count;
  // OBJLoader puts faces of one object in file order and marks materials with groups
  // that cover the same order, so the draw range in order is the file order.
  const start = groups ? 0 : geometry.drawRange.start;
  const end = groups ? count : Math.min(count, geometry.drawRange.start + geometry.drawRange.count);
  for (let i = start; i + 2 < end; i += 3) {
    if (index) soup.triangles.push(base + index.getX(i), base + index.getX(i + 1), base + index.getX(i + 2));
    else soup.triangles.push(base + i, base + i + 1, base + i + 2);
  }
}

function collectObject(root) {
  const soup = { positions: [], triangles: [] };
  root.updateMatrixWorld(true);
  root.traverse((object) => {
    // Depth-first, children in file order: the core's glTF node order.
    if (object.isMesh && !object.isPoints && !object.isLine) appendGeometry(soup, object.geometry, object.matrixWorld);
  });
  return soup;
}

function collectGeometry(geometry) {
  const soup = { positions: [], triangles: [] };
  appendGeometry(soup, geometry, null);
  return soup;
}

function parseGltf(bytes, ext) {
  return new Promise((resolve, reject) => {
    const loader = new GLTFLoader();
    const draco = new DRACOLoader();
    draco.setDecoderPath(dracoPath());
    loader.setDRACOLoader(draco);
    loader.setMeshoptDecoder(MeshoptDecoder);
    const data = ext === 'gltf' ? new TextDecoder().decode(bytes) : bytes.slice().buffer;
    loader.parse(data, '', (gltf) => {
      draco.dispose();
      resolve(gltf);
    }, (error) => {
      draco.dispose();
      reject(error instanceof Error ? error : new Error(String(error && error.message ? error.message : error)));
    });
  });
}

function dracoPath() {
  try {
    return import.meta.resolve('three/addons/libs/draco/');
  } catch (e) {
    return new URL('/node_modules/three/examples/jsm/libs/draco/', location.href).href;
  }
}

// glTF JSON of a .gltf or .glb, or null.
function gltfJson(bytes, ext) {
  try {
    if (ext === 'gltf') return JSON.parse(new TextDecoder().decode(bytes));
    const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    const length = view.getUint32(12, true);
    if (view.getUint32(16, true) !== 0x4e4f534a) return null; // 'JSON'
    return JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + length)));
  } catch (e) {
    return null;
  }
}

const compressionExtensions = ['KHR_draco_mesh_compression', 'EXT_meshopt_compression', 'KHR_meshopt_compression'];

export function compressedGltfExtensions(bytes, ext) {
  if (ext !== 'glb' && ext !== 'gltf') return [];
  const json = gltfJson(bytes, ext);
  const used = (json && json.extensionsUsed) || [];
  return compressionExtensions.filter((e) => used.includes(e));
}

// OFF (Geomview): no loader ships with three. Header "OFF" (optionally with a
// prefix such as C/N/ST), counts "V F E", V lines of >= 3 numbers, F lines
// "n i0 ... i(n-1) [colour]". '#' starts a comment.
function parseOff(bytes) {
  const text = new TextDecoder().decode(bytes);
  const tokens = [];
  // Tokenise line by line so a face line's trailing colour values are not read as the next face.
  const lines = text.split(/\r?\n/);
  for (const raw of lines) {
    const line = raw.replace(/#.*/, '').trim();
    if (line) tokens.push(line.split(/\s+/));
  }
  if (!tokens.length) throw new Error('empty OFF file');
  let row = 0;
  let head = tokens[row];
  if (!/OFF$/i.test(head[0])) throw new Error('not an OFF file (first word is not OFF)');
  let counts = head.slice(1);
  if (counts.length < 2) counts = tokens[++row] || [];
  const nv = parseInt(counts[0], 10);
  const nf = parseInt(counts[1], 10);
  if (!(nv >= 0) || !(nf >= 0)) throw new Error('OFF header has no vertex / face counts');
  const soup = { positions: [], triangles: [] };
  for (let i = 0; i < nv; i++) {
    const t = tokens[++row];
    if (!t) throw new Error('OFF file ends inside the vertex list');
    soup.positions.push(Number(t[0]), Number(t[1]), Number(t[2]));
  }
  for (let f = 0; f < nf; f++) {
    const t = tokens[++row];
    if (!t) throw new Error('OFF file ends inside the face list');
    const n = parseInt(t[0], 10);
    for (let j = 1; j + 1 < n; j++) soup.triangles.push(+t[1], +t[1 + j], +t[2 + j]);
  }
  return soup;
}

// Exact weld by position (the core's default, -0 == +0): gives shared vertices
// for smooth normals, part adjacency and boundary detection.
export function weldSoup(soup) {
  const map = new Map();
  const remap = new Int32Array(soup.positions.length / 3);
  const positions = [];
  for (let i = 0; i < remap.length; i++) {
    const x = soup.positions[3 * i] + 0, y = soup.positions[3 * i + 1] + 0, z = soup.positions[3 * i + 2] + 0;
    const key = x + ',' + y + ',' + z;
    let id = map.get(key);
    if (id === undefined) {
      id = positions.length / 3;
      map.set(key, id);
      positions.push(x, y, z);
    }
    remap[i] = id;
  }
  const triangles = new Uint32Array(soup.triangles.length);
  for (let i = 0; i < triangles.length; i++) {
    const v = soup.triangles[i];
    triangles[i] = v >= 0 && v < remap.length ? remap[v] : 0;
  }
  return { positions: new Float32Array(positions), triangles };
}

/** An OFF file (text, full double precision) of flat positions / triangle vertex ids. */
export function meshToOff(positions, triangles) {
  return soupToOff({ positions, triangles });
}

function soupToOff(soup) {
  const parts = ['OFF', `${soup.positions.length / 3} ${soup.triangles.length / 3} 0`];
  for (let i = 0; i < soup.positions.length; i += 3) {
    parts.push(`${soup.positions[i]} ${soup.positions[i + 1]} ${soup.positions[i + 2]}`);
  }
  for (let i = 0; i < soup.triangles.length; i += 3) {
    parts.push(`3 ${soup.triangles[i]} ${soup.triangles[i + 1]} ${soup.triangles[i + 2]}`);
  }
  return new TextEncoder().encode(parts.join('\n') + '\n');
}

/**
 * Reads `bytes` (a file named `name`) for display. Returns
 * {mesh: {positions: Float32Array, triangles: Uint32Array}, coreBytes, coreName, note}
 * where coreBytes/coreName are what the core must read (the original file unless
 * it is compressed glTF). Throws an Error with a readable message when three.js
 * cannot read it (the core's own message is usually better: show that first).
 */
export async function loadDisplayMesh(bytes, name) {
  const ext = extensionOf(name, bytes);
  let soup;
  let coreBytes = bytes;
  let coreName = name;
  let note = '';
  if (ext === 'off') {
    soup = parseOff(bytes);
  } else if (ext === 'obj') {
    soup = collectObject(new OBJLoader().parse(new TextDecoder().decode(bytes)));
  } else if (ext === 'stl') {
    soup = collectGeometry(new STLLoader().parse(bytes.slice().buffer));
  } else if (ext === 'ply') {
    soup = collectGeometry(new PLYLoader().parse(bytes.slice().buffer));
  } else if (ext === 'glb' || ext === 'gltf') {
    const compressed = compressedGltfExtensions(bytes, ext);
    const gltf = await parseGltf(bytes, ext);
    soup = collectObject(gltf.scene || gltf.scenes[0]);
    if (compressed.length) {
      coreBytes = soupToOff(soup);
      coreName = name.replace(/\.[^.]*$/, '') + '.decoded.off';
      note = `Decompressed (${compressed.join(', ')}) in the page before analysis.`;
    }
  } else {
    throw new Error(`"${name}" is not a supported mesh file (use ${supportedExtensions.map((e) => '.' + e).join(', ')}).`);
  }
  return { mesh: weldSoup(soup), coreBytes, coreName, note };
}
