// Exports of a decomposition: a GLB with one node per torus (its colour as the
// material, and a per-vertex `_TORUS_ID` attribute), the result JSON with the
// input's SHA-256, and a PNG screenshot. Everything is made in the page; nothing
// is uploaded.
import * as THREE from 'three';
import { GLTFExporter } from 'three/addons/exporters/GLTFExporter.js';

/**
 * A three.js scene with one mesh per part, each with its own compact vertices.
 * mesh: {positions: Float32Array, triangles: Uint32Array}; labels: per triangle;
 * parts: [{label, colour}] (label -1 = triangles in no torus).
 */
export function buildPartsScene(mesh, labels, parts) {
  const scene = new THREE.Scene();
  scene.name = 'toricut';
  for (const part of parts) {
    const remap = new Map();
    const positions = [];
    const index = [];
    for (let t = 0; t < labels.length; t++) {
      const l = labels[t] >= 0 ? labels[t] : -1;
      if (l !== part.label) continue;
      for (let i = 0; i < 3; i++) {
        const v = mesh.triangles[3 * t + i];
        let id = remap.get(v);
        if (id === undefined) {
          id = remap.size;
          remap.set(v, id);
          positions.push(mesh.positions[3 * v], mesh.positions[3 * v + 1], mesh.positions[3 * v + 2]);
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
    geometry.computeVertexNormals();
    const material = new THREE.MeshStandardMaterial({ color: part.colour, roughness: 0.6, metalness: 0 });
    material.name = part.label >= 0 ? `torus ${part.label}` : 'no torus';
    const node = new THREE.Mesh(geometry, material);
    node.name = part.label >= 0 ? `torus ${part.label}` : 'genus 0 (no torus)';
    node.userData = { torusId: part.label };
    scene.add(node);
  }
  return scene;
}

/** GLB bytes (ArrayBuffer) of buildPartsScene. */
export async function exportGlb(mesh, labels, parts) {
  const scene = buildPartsScene(mesh, labels, parts);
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
