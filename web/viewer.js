// The three.js view: the mesh (one THREE.Mesh per torus), defects and loops as fat
// lines (LineSegments2), explode, wireframe, hide / isolate, picking (hover, click,
// double click), Z up, standard views, grid and axes, fit-to-view and PNG screenshots.
// Renders on demand (orbit changes, state changes), never in a busy loop, so an idle
// page costs nothing.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { LineSegments2 } from 'three/addons/lines/LineSegments2.js';
import { LineSegmentsGeometry } from 'three/addons/lines/LineSegmentsGeometry.js';
import { LineMaterial } from 'three/addons/lines/LineMaterial.js';
import { colourParts, partAdjacency, torusColour, unassignedColour } from './palette.js';

export const loopStyles = {
  cuts: { colour: '#ffffff', width: 4, label: 'Cut loops' },
  tunnels: { colour: '#111111', width: 3.5, label: 'Tunnel loops' },
  handles: { colour: '#7a7a7a', width: 3, label: 'Handle loops' },
  defects: { colour: '#ff2020', width: 4, label: 'Defects' },
};

// The cuts view: the cut loops again, white with a dark outline, lifted off
// the surface along its normal, so a border reads on every torus colour (light and
// dark) and is not half-buried in the triangles it runs along.
export const cutsViewStyle = { colour: '#ffffff', width: 3.5, outline: '#000000', outlineWidth: 7.5, lift: 0.004 };

// Nearest-vertex lookup on a uniform grid (loops are assigned to the part they lie on).
function buildVertexGrid(positions, cell) {
  const grid = new Map();
  const key = (x, y, z) => `${Math.floor(x / cell)},${Math.floor(y / cell)},${Math.floor(z / cell)}`;
  for (let v = 0; v < positions.length / 3; v++) {
    const k = key(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
    if (!grid.has(k)) grid.set(k, []);
    grid.get(k).push(v);
  }
  return (p) => {
    const cx = Math.floor(p[0] / cell), cy = Math.floor(p[1] / cell), cz = Math.floor(p[2] / cell);
    let best = -1, bestD = Infinity;
    for (let dx = -1; dx <= 1; dx++) for (let dy = -1; dy <= 1; dy++) for (let dz = -1; dz <= 1; dz++) {
      const list = grid.get(`${cx + dx},${cy + dy},${cz + dz}`);
      if (!list) continue;
      for (const v of list) {
        const d = (positions[3 * v] - p[0]) ** 2 + (positions[3 * v + 1] - p[1]) ** 2 + (positions[3 * v + 2] - p[2]) ** 2;
        if (d < bestD) { bestD = d; best = v; }
      }
    }
    return best;
  };
}

// Per-corner normals, smooth across edges whose faces differ by less than the
// crease angle and sharp across the others (CAD plates keep flat faces, scans look
// smooth). Face normals are area-weighted (unnormalised cross products).
function creasedCornerNormals(positions, triangles, creaseDegrees = 35) {
  const nt = triangles.length / 3, nv = positions.length / 3;
  const faceN = new Float64Array(3 * nt);
  const unit = new Float64Array(3 * nt);
  for (let t = 0; t < nt; t++) {
    const a = 3 * triangles[3 * t], b = 3 * triangles[3 * t + 1], c = 3 * triangles[3 * t + 2];
    const ux = positions[b] - positions[a], uy = positions[b + 1] - positions[a + 1], uz = positions[b + 2] - positions[a + 2];
    const vx = positions[c] - positions[a], vy = positions[c + 1] - positions[a + 1], vz = positions[c + 2] - positions[a + 2];
    const x = uy * vz - uz * vy, y = uz * vx - ux * vz, z = ux * vy - uy * vx;
    const len = Math.hypot(x, y, z) || 1;
    faceN[3 * t] = x; faceN[3 * t + 1] = y; faceN[3 * t + 2] = z;
    unit[3 * t] = x / len; unit[3 * t + 1] = y / len; unit[3 * t + 2] = z / len;
  }
  const start = new Int32Array(nv + 1);
  for (let i = 0; i < triangles.length; i++) start[triangles[i] + 1]++;
  for (let v = 0; v < nv; v++) start[v + 1] += start[v];
  const fill = start.slice(0, nv);
  const around = new Int32Array(triangles.length);
  for (let t = 0; t < nt; t++) for (let i = 0; i < 3; i++) around[fill[triangles[3 * t + i]]++] = t;
  const cosCrease = Math.cos((creaseDegrees * Math.PI) / 180);
  const out = new Float32Array(9 * nt);
  for (let t = 0; t < nt; t++) {
    for (let i = 0; i < 3; i++) {
      const v = triangles[3 * t + i];
      let x = 0, y = 0, z = 0;
      for (let k = start[v]; k < start[v + 1]; k++) {
        const f = around[k];
        if (unit[3 * f] * unit[3 * t] + unit[3 * f + 1] * unit[3 * t + 1] + unit[3 * f + 2] * unit[3 * t + 2] < cosCrease) continue;
        x += faceN[3 * f]; y += faceN[3 * f + 1]; z += faceN[3 * f + 2];
      }
      const len = Math.hypot(x, y, z) || 1;
      out[9 * t + 3 * i] = x / len; out[9 * t + 3 * i + 1] = y / len; out[9 * t + 3 * i + 2] = z / len;
    }
  }
  return out;
}

function polylinesToSegments(polylines, closed) {
  const out = [];
  for (const line of polylines) {
    if (!Array.isArray(line) || line.length < 2) continue;
    const n = line.length;
    const last = closed ? n : n - 1;
    for (let i = 0; i < last; i++) {
      const a = line[i], b = line[(i + 1) % n];
      if (a === b) continue;
      out.push(a[0], a[1], a[2], b[0], b[1], b[2]);
    }
  }
  return out;
}

function boundingPoints(positions) {
  const box = new THREE.Box3();
  const p = new THREE.Vector3();
  for (let i = 0; i < positions.length; i += 3) box.expandByPoint(p.fromArray(positions, i));
  return [box.min, box.max];
}

export function createViewer(container) {
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
  renderer.outputColorSpace = THREE.SRGBColorSpace;
  container.appendChild(renderer.domElement);
  renderer.domElement.setAttribute('aria-label', 'Mesh view: drag to orbit, scroll to zoom');

  const scene = new THREE.Scene();
  // The view follows the page's theme (style.css, prefers-color-scheme).
  const darkBackground = '#23272e', lightBackground = '#e4e7eb';
  const lightTheme = window.matchMedia('(prefers-color-scheme: light)');
  const applyTheme = () => {
    scene.background = new THREE.Color(lightTheme.matches ? lightBackground : darkBackground);
    requestRender();
  };
  const camera = new THREE.PerspectiveCamera(40, 1, 0.01, 1000);
  scene.add(new THREE.HemisphereLight('#ffffff', '#50545c', 1.6));
  const headlight = new THREE.DirectionalLight('#ffffff', 1.6);
  headlight.position.set(0.4, 0.6, 1);
  camera.add(headlight);
  scene.add(camera);

  const controls = new OrbitControls(camera, renderer.domElement);
  controls.enableDamping = false;

  const root = new THREE.Group(); // everything that belongs to the current mesh
  scene.add(root);

  const state = {
    mesh: null,          // {positions, triangles}
    labels: null,        // per displayed triangle, once coloured
    cornerNormals: null, // 9 floats per triangle
    parts: [],           // [{label, object, colour, offsetDir, faces}]
    loopObjects: {},     // kind -> [{object, label}]
    loopVisible: { cuts: true, tunnels: true, handles: true, defects: true },
    explode: 0,
    wireframe: false,
    radius: 1,
    centre: new THREE.Vector3(),
    lineMaterials: [],
    hovered: null,       // label under the pointer (or hovered in the legend)
    cuts: { polylines: [], closed: true }, // the last cut loops, for the cuts view
    cutsView: false,
    cutsViewGroup: null, // THREE.Group of outlined, lifted cut loops while the cuts view is on
    vertexNormals: null,
    selected: null,      // label picked by a click
  };
  const listeners = { hover: [], pick: [] };

  let frame = 0;
  const render = () => {
    frame = 0;
    renderer.render(scene, camera);
  };
  const requestRender = () => {
    if (!frame) frame = requestAnimationFrame(render);
  };
  controls.addEventListener('change', requestRender);
  applyTheme();
  lightTheme.addEventListener('change', applyTheme);

  // Until the user moves the camera, a resize (rotating a phone) fits the view again.
  let fitted = false;
  controls.addEventListener('start', () => { fitted = false; });
  const resize = () => {
    const w = Math.max(1, container.clientWidth), h = Math.max(1, container.clientHeight);
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    if (fitted && state.mesh) fit();
    for (const m of state.lineMaterials) m.resolution.set(w, h);
    requestRender();
  };
  new ResizeObserver(resize).observe(container);

  function clear() {
    for (const child of [...root.children]) {
      root.remove(child);
      child.traverse((o) => {
        if (o.geometry) o.geometry.dispose();
        if (o.material) o.material.dispose();
      });
    }
    state.parts = [];
    state.loopObjects = {};
    state.lineMaterials = [];
    state.cutsViewGroup = null;
    state.cuts = { polylines: [], closed: true };
    state.vertexNormals = null;
  }

  // A part's triangles (ids into the displayed mesh) as unindexed geometry with the
  // corner normals (the file's, or creased ones) and the file's UVs when it has them.
  function makePartMesh(tris, colour) {
    const mesh = state.mesh;
    const pos = new Float32Array(9 * tris.length);
    const nor = new Float32Array(9 * tris.length);
    const uv = mesh.uvs ? new Float32Array(6 * tris.length) : null;
    for (let k = 0; k < tris.length; k++) {
      const t = tris[k];
      for (let i = 0; i < 3; i++) {
        const v = mesh.triangles[3 * t + i];
        pos[9 * k + 3 * i] = mesh.positions[3 * v];
        pos[9 * k + 3 * i + 1] = mesh.positions[3 * v + 1];
        pos[9 * k + 3 * i + 2] = mesh.positions[3 * v + 2];
      }
      nor.set(state.cornerNormals.subarray(9 * t, 9 * t + 9), 9 * k);
      if (uv) uv.set(mesh.uvs.subarray(6 * t, 6 * t + 6), 6 * k);
    }
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(pos, 3));
    geometry.setAttribute('normal', new THREE.BufferAttribute(nor, 3));
    if (uv) geometry.setAttribute('uv', new THREE.BufferAttribute(uv, 2));
    geometry.userData.normalsFromFile = state.normalsFromFile;
    geometry.computeBoundingSphere();
    const material = new THREE.MeshStandardMaterial({
      color: colour, roughness: 0.62, metalness: 0, side: THREE.DoubleSide,
      polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1,
    });
    const object = new THREE.Mesh(geometry, material);
    const wire = new THREE.Mesh(geometry, new THREE.MeshBasicMaterial({
      color: '#000000', wireframe: true, transparent: true, opacity: 0.25 }));
    wire.visible = state.wireframe;
    wire.userData.isWire = true;
    object.add(wire);
    root.add(object);
    return object;
  }

  /**
   * Shows a plain mesh ({positions: Float32Array, triangles: Uint32Array, normals?, uvs?}),
   * replacing everything. normals (9 per triangle) and uvs (6 per triangle), per triangle
   * corner as the core's `read` returns them, are the file's own: the view shades with
   * those normals (creased ones are computed when there are none) and keeps the UVs.
   */
  function setMesh(mesh) {
    clear();
    const nt = mesh.triangles.length / 3;
    const normals = mesh.normals && mesh.normals.length === 9 * nt ? Float32Array.from(mesh.normals) : null;
    const uvs = mesh.uvs && mesh.uvs.length === 6 * nt ? Float32Array.from(mesh.uvs) : null;
    state.mesh = { ...mesh, normals, uvs };
    state.labels = null;
    state.hovered = null;
    state.selected = null;
    state.normalsFromFile = !!normals;
    state.cornerNormals = normals || creasedCornerNormals(mesh.positions, mesh.triangles);
    const sphere = new THREE.Sphere();
    sphere.setFromPoints(boundingPoints(mesh.positions));
    state.radius = sphere.radius || 1;
    state.centre.copy(sphere.center);
    state.vertexGrid = null;
    const all = Array.from({ length: mesh.triangles.length / 3 }, (_, t) => t);
    state.parts = [{ label: -1, object: makePartMesh(all, '#c8c8c8'), colour: '#c8c8c8', faces: all.length }];
    rebuildGrid();
    fit();
  }

  /**
   * Colours the mesh by per-triangle labels (length = triangle count). Returns the
   * parts [{label, colour, faces}] in ascending label order (label -1 last).
   */
  function setLabels(labels) {
    const mesh = state.mesh;
    if (!mesh || labels.length * 3 !== mesh.triangles.length) throw new Error('labels do not match the displayed mesh');
    for (const old of state.parts) {
      root.remove(old.object);
      old.object.traverse((o) => { o.geometry.dispose(); o.material.dispose(); });
    }
    const byLabel = new Map();
    for (let t = 0; t < labels.length; t++) {
      const l = labels[t] >= 0 ? labels[t] : -1;
      if (!byLabel.has(l)) byLabel.set(l, []);
      byLabel.get(l).push(t);
    }
    const colourIndex = colourParts(partAdjacency(mesh.triangles, labels, mesh.positions.length / 3));
    const order = [...byLabel.keys()].sort((a, b) => (a < 0) - (b < 0) || a - b);
    const centroid = new THREE.Vector3(), p = new THREE.Vector3();
    state.labels = labels;
    state.parts = order.map((label) => {
      const tris = byLabel.get(label);
      centroid.set(0, 0, 0);
      for (const t of tris) {
        for (let i = 0; i < 3; i++) centroid.add(p.fromArray(mesh.positions, 3 * mesh.triangles[3 * t + i]));
      }
      centroid.divideScalar(Math.max(1, 3 * tris.length));
      const colour = label < 0 ? unassignedColour : torusColour(colourIndex.get(label));
      return { label, colour, faces: tris.length, object: makePartMesh(tris, colour),
        offsetDir: centroid.clone().sub(state.centre) };
    });
    state.hovered = null;
    state.selected = null;
    applyExplode();
    return state.parts.map(({ label, colour, faces }) => ({ label, colour, faces }));
  }

  function vertexLabels() {
    const labelsOfVertex = new Int32Array(state.mesh.positions.length / 3).fill(-1);
    const tri = state.mesh.triangles;
    for (let t = 0; t < state.labels.length; t++) {
      for (let i = 0; i < 3; i++) if (labelsOfVertex[tri[3 * t + i]] < 0) labelsOfVertex[tri[3 * t + i]] = state.labels[t];
    }
    return labelsOfVertex;
  }

  /**
   * Draws polylines ([[x,y,z],...] each) of one kind (cuts, tunnels, handles, defects).
   * closed: true / false for all, or an array of booleans, one per polyline.
   */
  function setLoops(kind, polylines, { closed = true, merge = false } = {}) {
    for (const { object } of state.loopObjects[kind] || []) {
      root.remove(object);
      object.geometry.dispose();
      object.material.dispose();
      state.lineMaterials = state.lineMaterials.filter((m) => m !== object.material);
    }
    state.loopObjects[kind] = [];
    if (kind === 'cuts') {
      state.cuts = { polylines: state.mesh && polylines ? polylines : [], closed };
      rebuildCutsView();
    }
    if (!state.mesh || !polylines || !polylines.length) { requestRender(); return; }
    const style = loopStyles[kind] || loopStyles.cuts;
    if (merge) {
      // Many short pieces (defect edges): one draw call, not one object each.
      addLineObject(kind, style, polylinesToSegments(polylines, closed === true), -1);
      applyExplode();
      return;
    }
    if (!state.vertexGrid) state.vertexGrid = buildVertexGrid(state.mesh.positions, state.radius / 40);
    const vl = state.labels && state.parts.length > 1 ? vertexLabels() : null;
    for (let n = 0; n < polylines.length; n++) {
      const line = polylines[n];
      const segments = polylinesToSegments([line], Array.isArray(closed) ? closed[n] !== false : closed);
      if (!segments.length) continue;
      addLineObject(kind, style, segments, loopLabel(line, vl));
    }
    applyExplode();
  }

  // The part a loop belongs to (moves with it when exploded): majority of its points' nearest vertices.
  function loopLabel(line, vl) {
    let label = -1;
    if (!vl) return label;
    const votes = new Map();
    for (const point of line) {
      const l = vl[state.vertexGrid(point)];
      if (l !== undefined) votes.set(l, (votes.get(l) || 0) + 1);
    }
    let best = 0;
    for (const [l, count] of [...votes].sort((a, b) => a[0] - b[0])) if (count > best) { best = count; label = l; }
    return label;
  }

  // Unit vertex normals (area-weighted), turned outward when the mesh's signed volume
  // says its triangles wind inward, so "lifted" means towards the outside.
  function vertexNormals() {
    if (state.vertexNormals) return state.vertexNormals;
    const { positions: P, triangles: T } = state.mesh;
    const n = new Float64Array(P.length);
    let volume = 0;
    for (let t = 0; t < T.length; t += 3) {
      const a = 3 * T[t], b = 3 * T[t + 1], c = 3 * T[t + 2];
      const ux = P[b] - P[a], uy = P[b + 1] - P[a + 1], uz = P[b + 2] - P[a + 2];
      const vx = P[c] - P[a], vy = P[c + 1] - P[a + 1], vz = P[c + 2] - P[a + 2];
      const x = uy * vz - uz * vy, y = uz * vx - ux * vz, z = ux * vy - uy * vx;
      volume += P[a] * x + P[a + 1] * y + P[a + 2] * z;
      for (const v of [a, b, c]) { n[v] += x; n[v + 1] += y; n[v + 2] += z; }
    }
    const sign = volume < 0 ? -1 : 1;
    for (let v = 0; v < n.length; v += 3) {
      const len = Math.hypot(n[v], n[v + 1], n[v + 2]) || 1;
      n[v] *= sign / len; n[v + 1] *= sign / len; n[v + 2] *= sign / len;
    }
    state.vertexNormals = n;
    return n;
  }

  function removeCutsView() {
    const group = state.cutsViewGroup;
    if (!group) return;
    root.remove(group);
    for (const line of group.children) {
      line.traverse((o) => {
        if (o.geometry) o.geometry.dispose();
        if (o.material) { o.material.dispose(); state.lineMaterials = state.lineMaterials.filter((m) => m !== o.material); }
      });
    }
    state.cutsViewGroup = null;
  }

  // The cuts view's lines: per cut loop an outline (wide, dark, no depth write) and a
  // white line over it, both lifted by cutsViewStyle.lift × the model's radius along the
  // normal of each point's nearest vertex.
  function rebuildCutsView() {
    removeCutsView();
    const { polylines, closed } = state.cuts;
    if (!state.cutsView || !state.mesh || !polylines.length) { applyExplode(); return; }
    if (!state.vertexGrid) state.vertexGrid = buildVertexGrid(state.mesh.positions, state.radius / 40);
    const normals = vertexNormals();
    const lift = cutsViewStyle.lift * state.radius;
    const vl = state.labels && state.parts.length > 1 ? vertexLabels() : null;
    const group = new THREE.Group();
    group.name = 'cuts-view';
    const resolution = [renderer.domElement.width / renderer.getPixelRatio(), renderer.domElement.height / renderer.getPixelRatio()];
    const lineMaterial = (colour, width, order) => {
      const m = new LineMaterial({ color: colour, linewidth: width, worldUnits: false, depthTest: true, depthWrite: order > 3 });
      m.resolution.set(...resolution);
      state.lineMaterials.push(m);
      return m;
    };
    for (let n = 0; n < polylines.length; n++) {
      const line = polylines[n];
      if (!Array.isArray(line) || line.length < 2) continue;
      const lifted = line.map((p) => {
        const v = 3 * state.vertexGrid(p);
        return v < 0 ? p : [p[0] + lift * normals[v], p[1] + lift * normals[v + 1], p[2] + lift * normals[v + 2]];
      });
      const segments = polylinesToSegments([lifted], Array.isArray(closed) ? closed[n] !== false : closed);
      if (!segments.length) continue;
      const geometry = new LineSegmentsGeometry();
      geometry.setPositions(segments);
      const outline = new LineSegments2(geometry, lineMaterial(cutsViewStyle.outline, cutsViewStyle.outlineWidth, 3));
      outline.renderOrder = 3;
      const core = new LineSegments2(geometry, lineMaterial(cutsViewStyle.colour, cutsViewStyle.width, 4));
      core.renderOrder = 4;
      const piece = new THREE.Group();
      piece.add(outline, core);
      piece.userData.label = loopLabel(line, vl);
      piece.userData.segments = segments.length / 6;
      group.add(piece);
    }
    state.cutsViewGroup = group;
    root.add(group);
    applyExplode();
  }

  /** The cuts view on or off: outlined cut loops above the surface (the plain cut loops hide meanwhile). */
  function setCutsView(on) {
    state.cutsView = !!on;
    rebuildCutsView();
  }

  function addLineObject(kind, style, segments, label) {
    if (!segments.length) return;
    const geometry = new LineSegmentsGeometry();
    geometry.setPositions(segments);
    const material = new LineMaterial({ color: style.colour, linewidth: style.width, worldUnits: false, depthTest: true });
    material.resolution.set(renderer.domElement.width / renderer.getPixelRatio(), renderer.domElement.height / renderer.getPixelRatio());
    state.lineMaterials.push(material);
    const object = new LineSegments2(geometry, material);
    object.renderOrder = 2;
    object.visible = state.loopVisible[kind] !== false;
    object.userData.segments = segments.length / 6;
    root.add(object);
    state.loopObjects[kind].push({ object, label });
  }

  function partByLabel(label) {
    return state.parts.find((p) => p.label === label);
  }

  // Hover and selection brighten a torus (emissive in its own colour), selection more.
  function applyHighlight() {
    for (const part of state.parts) {
      const k = part.label === state.selected ? 0.45 : part.label === state.hovered ? 0.25 : 0;
      part.object.material.emissive.set(part.colour).multiplyScalar(k);
    }
    requestRender();
  }

  /** Highlights one torus as hovered (null: none); listeners hear it. */
  function highlight(label) {
    const next = label !== null && label !== undefined && partByLabel(label) && state.labels ? label : null;
    if (next === state.hovered) return;
    state.hovered = next;
    applyHighlight();
    for (const f of listeners.hover) f(next);
  }

  /** Selects one torus (null: none); listeners hear it. */
  function select(label) {
    const next = label !== null && label !== undefined && partByLabel(label) && state.labels ? label : null;
    state.selected = next;
    applyHighlight();
    for (const f of listeners.pick) f(next);
  }

  // Picking: the torus under the pointer, by a ray through the visible parts.
  const raycaster = new THREE.Raycaster();
  const ndc = new THREE.Vector2();
  function labelAt(clientX, clientY) {
    if (!state.labels) return null;
    const rect = renderer.domElement.getBoundingClientRect();
    ndc.set(((clientX - rect.left) / rect.width) * 2 - 1, -((clientY - rect.top) / rect.height) * 2 + 1);
    raycaster.setFromCamera(ndc, camera);
    const objects = state.parts.filter((p) => p.object.visible).map((p) => p.object);
    const hit = raycaster.intersectObjects(objects, false)[0];
    if (!hit) return null;
    const part = state.parts.find((p) => p.object === hit.object);
    return part ? part.label : null;
  }

  let hoverFrame = 0;
  let lastPointer = null;
  let down = null;
  const canvas = renderer.domElement;
  canvas.addEventListener('pointermove', (e) => {
    lastPointer = [e.clientX, e.clientY];
    if (e.buttons || hoverFrame) return; // no picking while orbiting; one ray per frame
    hoverFrame = requestAnimationFrame(() => {
      hoverFrame = 0;
      if (lastPointer) highlight(labelAt(lastPointer[0], lastPointer[1]));
    });
  });
  canvas.addEventListener('pointerleave', () => { lastPointer = null; highlight(null); });
  canvas.addEventListener('pointerdown', (e) => { down = [e.clientX, e.clientY]; });
  canvas.addEventListener('pointerup', (e) => {
    // A click, not the end of an orbit: the pointer barely moved.
    if (!down || e.button !== 0 || Math.hypot(e.clientX - down[0], e.clientY - down[1]) > 4) return;
    down = null;
    select(labelAt(e.clientX, e.clientY));
  });
  canvas.addEventListener('dblclick', (e) => {
    const label = labelAt(e.clientX, e.clientY);
    if (label !== null) { isolate(label); select(label); }
  });

  function applyExplode() {
    const k = state.explode;
    for (const part of state.parts) {
      if (part.offsetDir) part.object.position.copy(part.offsetDir).multiplyScalar(k);
    }
    for (const kind of Object.keys(state.loopObjects)) {
      for (const { object, label } of state.loopObjects[kind]) {
        const part = partByLabel(label);
        object.position.copy(part ? part.object.position : new THREE.Vector3());
        object.visible = state.loopVisible[kind] !== false && (!part || part.object.visible) &&
          !(kind === 'cuts' && state.cutsViewGroup);
      }
    }
    if (state.cutsViewGroup) {
      for (const piece of state.cutsViewGroup.children) {
        const part = partByLabel(piece.userData.label);
        piece.position.copy(part ? part.object.position : new THREE.Vector3());
        piece.visible = !part || part.object.visible;
      }
    }
    requestRender();
  }

  /** Explode amount in [0, 1]: each torus moves away from the centre by up to its own centroid distance. */
  function setExplode(amount) {
    state.explode = Math.max(0, Number(amount) || 0);
    applyExplode();
  }

  function setWireframe(on) {
    state.wireframe = !!on;
    root.traverse((o) => { if (o.userData.isWire) o.visible = state.wireframe; });
    requestRender();
  }

  function setPartVisible(label, visible) {
    const part = partByLabel(label);
    if (part) part.object.visible = !!visible;
    applyExplode();
  }

  function isolate(label) {
    for (const part of state.parts) part.object.visible = part.label === label;
    applyExplode();
  }

  function showAll() {
    for (const part of state.parts) part.object.visible = true;
    applyExplode();
  }

  function setLoopVisible(kind, visible) {
    state.loopVisible[kind] = !!visible;
    applyExplode();
  }

  // Z up (CAD and 3D-printing files): the model turns -90° about x, so its +z points up
  // on screen; the views, the grid and the camera stay in the world's y-up frame.
  const views = {
    default: { dir: [0.3, 0.35, 1], up: [0, 1, 0] }, // mostly along +z: plates and tori face-on, y-up models upright
    front: { dir: [0, 0, 1], up: [0, 1, 0] }, back: { dir: [0, 0, -1], up: [0, 1, 0] },
    right: { dir: [1, 0, 0], up: [0, 1, 0] }, left: { dir: [-1, 0, 0], up: [0, 1, 0] },
    top: { dir: [0, 1, 0], up: [0, 0, -1] }, bottom: { dir: [0, -1, 0], up: [0, 0, 1] },
  };
  let currentView = 'default';
  const grid = new THREE.Group();
  grid.visible = false;
  scene.add(grid);

  /** The model's bounding box in world coordinates (after the Z-up turn). */
  function worldBounds() {
    const box = new THREE.Box3();
    if (!state.mesh) return box;
    const [min, max] = boundingPoints(state.mesh.positions);
    root.updateMatrixWorld(true);
    for (let i = 0; i < 8; i++) {
      box.expandByPoint(new THREE.Vector3(i & 1 ? max.x : min.x, i & 2 ? max.y : min.y, i & 4 ? max.z : min.z).applyMatrix4(root.matrixWorld));
    }
    return box;
  }

  function rebuildGrid() {
    for (const child of [...grid.children]) { grid.remove(child); child.geometry.dispose(); child.material.dispose(); }
    if (!state.mesh) return;
    const box = worldBounds();
    const size = 2.4 * state.radius;
    const floor = new THREE.GridHelper(size, 12, '#8a939e', '#59616b');
    floor.position.set((box.min.x + box.max.x) / 2, box.min.y, (box.min.z + box.max.z) / 2);
    const axes = new THREE.AxesHelper(state.radius * 0.6); // x red, y green, z blue (world frame)
    axes.position.copy(floor.position);
    grid.add(floor, axes);
    requestRender();
  }

  function setZUp(on) {
    state.zUp = !!on;
    root.rotation.x = state.zUp ? -Math.PI / 2 : 0;
    root.updateMatrixWorld(true);
    rebuildGrid();
    fit();
  }

  function setGrid(on) {
    grid.visible = !!on;
    requestRender();
  }

  /** One of the standard views (default, front, back, left, right, top, bottom), fitted. */
  function setView(name) {
    if (!views[name]) throw new Error('unknown view ' + name);
    currentView = name;
    fit();
  }

  function fit() {
    const r = state.radius;
    // r is half the bounding-box diagonal: a sphere of radius r seen under the smaller
    // of the vertical and horizontal half-angles fills the view without being cropped,
    // in a wide window as in a phone's tall one.
    const halfV = THREE.MathUtils.degToRad(camera.fov / 2);
    const halfH = Math.atan(Math.tan(halfV) * camera.aspect);
    const distance = r / Math.sin(Math.min(halfV, halfH));
    fitted = true;
    const view = views[currentView];
    const dir = new THREE.Vector3(...view.dir).normalize();
    root.updateMatrixWorld(true);
    const centre = state.centre.clone().applyMatrix4(root.matrixWorld);
    camera.near = distance / 100;
    camera.far = distance * 10;
    camera.position.copy(centre).addScaledVector(dir, distance);
    camera.up.set(...view.up);
    camera.lookAt(centre);
    camera.updateProjectionMatrix();
    controls.target.copy(centre);
    controls.update();
    requestRender();
  }

  /** PNG of the current view as a data URL. */
  function screenshot() {
    renderer.render(scene, camera);
    return renderer.domElement.toDataURL('image/png');
  }

  resize();
  return {
    /** Shows nothing (after a failed load). */
    clearMesh() { clear(); state.mesh = null; state.labels = null; state.hovered = null; state.selected = null; rebuildGrid(); requestRender(); },
    setMesh, setLabels, setLoops, setExplode, setWireframe, setPartVisible, isolate, showAll, setLoopVisible,
    fit, screenshot, render: requestRender, renderNow: render, highlight, select, labelAt,
    setZUp, setGrid, setView, worldBounds, setCutsView,
    get cutsView() { return state.cutsView; },
    /** The cuts view's THREE.Group (in the scene) while it is on and there are cuts, else null. */
    get cutsViewObject() { return state.cutsViewGroup; },
    get zUp() { return !!state.zUp; },
    get gridVisible() { return grid.visible; },
    get view() { return currentView; },
    get camera() { return camera; },
    /** Listeners: 'hover' and 'pick', each called with a label or null. */
    on(event, f) { listeners[event].push(f); },
    get hovered() { return state.hovered; },
    get selected() { return state.selected; },
    loopCount: (kind) => (state.loopObjects[kind] || []).length,
    segmentCount: (kind) => (state.loopObjects[kind] || []).reduce((n, { object }) => n + object.userData.segments, 0),
    visibleLoopCount: (kind) => (state.loopObjects[kind] || []).filter(({ object }) => object.visible).length,
    get wireframe() { return state.wireframe; },
    get parts() { return state.parts; },
    get mesh() { return state.mesh; },
    dispose() {
      clear();
      controls.dispose();
      renderer.dispose();
      renderer.domElement.remove();
    },
  };
}
