// What the core reads for a file the user opened. The core reads every format
// itself, and its reading is also the page's display mesh (toricut.js `read`), so
// the view and the per-triangle labels agree by construction. The one exception is
// compressed glTF (Draco, meshopt): the core has no decoders, so the page decodes it
// with the decoders that ship in the `three` package and hands the core the decoded
// triangles as an OFF file, in the core's glTF order (depth-first nodes,
// core/io/read.h) -- or as an OBJ file with `vn` / `vt` per corner when every
// primitive has normals (UVs), so the core's `read` returns them as for any file.
import { Matrix3, Matrix4, Vector3 } from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { DRACOLoader } from 'three/addons/loaders/DRACOLoader.js';
import { MeshoptDecoder } from 'three/addons/libs/meshopt_decoder.module.js';

export function extensionOf(name, bytes) {
  if (bytes && bytes.length >= 4 && bytes[0] === 0x67 && bytes[1] === 0x6c && bytes[2] === 0x54 && bytes[3] === 0x46) {
    return 'glb';
  }
  const m = /\.([a-z0-9]+)$/i.exec(name || '');
  return m ? m[1].toLowerCase() : '';
}

// ---------------------------------------------------------------- soup collection
// A soup is {positions: number[] (xyz per corner-vertex), triangles: number[]} before welding,
// with normals (xyz) and uvs (uv, v up as in OBJ) per soup vertex while every geometry has them
// (null once one has not).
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
  const normal = geometry.getAttribute('normal');
  if (soup.normals && normal && normal.count === pos.count) {
    const normalMatrix = new Matrix3().getNormalMatrix(matrix || new Matrix4());
    for (let i = 0; i < normal.count; i++) {
      v.fromBufferAttribute(normal, i).applyMatrix3(normalMatrix).normalize();
      soup.normals.push(v.x, v.y, v.z);
    }
  } else {
    soup.normals = null;
  }
  const uv = geometry.getAttribute('uv');
  if (soup.uvs && uv && uv.count === pos.count) {
    // three.js keeps glTF's UVs as stored (v down); OBJ's v points up.
    for (let i = 0; i < uv.count; i++) soup.uvs.push(uv.getX(i), 1 - uv.getY(i));
  } else {
    soup.uvs = null;
  }
  const index = geometry.getIndex();
  const groups = geometry.groups && geometry.groups.length ? geometry.groups : null;
  const count = index ? index.count : pos.count;
  // Material groups cover the index in order, so the whole index is the file's order.
  const start = groups ? 0 : geometry.drawRange.start;
  const end = groups ? count : Math.min(count, geometry.drawRange.start + geometry.drawRange.count);
  for (let i = start; i + 2 < end; i += 3) {
    if (index) soup.triangles.push(base + index.getX(i), base + index.getX(i + 1), base + index.getX(i + 2));
    else soup.triangles.push(base + i, base + i + 1, base + i + 2);
  }
}

function collectObject(root) {
  const soup = { positions: [], triangles: [], normals: [], uvs: [] };
  root.updateMatrixWorld(true);
  root.traverse((object) => {
    // Depth-first, children in file order: the core's glTF node order.
    if (object.isMesh && !object.isPoints && !object.isLine) appendGeometry(soup, object.geometry, object.matrixWorld);
  });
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

/** An OBJ file of a soup with per-vertex normals and / or uvs: `f v/vt/vn`, vt / vn numbered as v. */
function soupToObj(soup) {
  const parts = ['# decoded in the page (three.js) for the toricut core'];
  for (let i = 0; i < soup.positions.length; i += 3) {
    parts.push(`v ${soup.positions[i]} ${soup.positions[i + 1]} ${soup.positions[i + 2]}`);
  }
  if (soup.uvs) for (let i = 0; i < soup.uvs.length; i += 2) parts.push(`vt ${soup.uvs[i]} ${soup.uvs[i + 1]}`);
  if (soup.normals) {
    for (let i = 0; i < soup.normals.length; i += 3) parts.push(`vn ${soup.normals[i]} ${soup.normals[i + 1]} ${soup.normals[i + 2]}`);
  }
  const corner = (v) => (soup.uvs && soup.normals ? `${v}/${v}/${v}` : soup.uvs ? `${v}/${v}` : `${v}//${v}`);
  for (let i = 0; i < soup.triangles.length; i += 3) {
    parts.push(`f ${corner(soup.triangles[i] + 1)} ${corner(soup.triangles[i + 1] + 1)} ${corner(soup.triangles[i + 2] + 1)}`);
  }
  return new TextEncoder().encode(parts.join('\n') + '\n');
}

/**
 * What the core must read for `bytes` (a file named `name`): {coreBytes, coreName, note},
 * the file itself unless it is compressed glTF, which is decoded here (note says so).
 * Throws an Error with a readable message when a compressed glTF cannot be decoded.
 */
export async function coreInput(bytes, name) {
  const ext = extensionOf(name, bytes);
  const compressed = compressedGltfExtensions(bytes, ext);
  if (!compressed.length) return { coreBytes: bytes, coreName: name, note: '' };
  const gltf = await parseGltf(bytes, ext);
  const soup = collectObject(gltf.scene || gltf.scenes[0]);
  const withAttributes = !!(soup.normals || soup.uvs) && soup.positions.length > 0;
  return {
    coreBytes: withAttributes ? soupToObj(soup) : soupToOff(soup),
    coreName: name.replace(/\.[^.]*$/, '') + (withAttributes ? '.decoded.obj' : '.decoded.off'),
    note: `Decompressed (${compressed.join(', ')}) in the page before analysis.`,
  };
}
