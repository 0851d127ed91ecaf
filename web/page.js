// The page: loading (drop, picker, ?model=, gallery), the diagnosis panel, the
// job panel (progress, cancel), options, view toggles and exports; the result
// panel (certificate, measures, legend) is result_panel.js. All heavy work goes
// through toricut.js (a module worker); the viewer (viewer.js) only draws.
import { createToricut, defaultOptions } from './toricut.js';
import { createViewer, cutsViewStyle, loopStyles } from './viewer.js';
import { coreInput, meshToOff } from './mesh_loader.js';
import { findDefectEdges, findNonManifoldVertices } from './defects.js';
import { explainFailure } from './messages.js';
import { exportGlb, exportJson, exportPartsZip, download } from './export.js';
import { $, el, fmt } from './ui.js';
import { markLegend, refinedAttributes, renderResultPanel, showAllParts } from './result_panel.js';

// Gallery: procedural meshes from the core's generators, and small real meshes in samples/.
const gallery = [
  { id: 'torus', label: 'Torus', note: 'genus 1', kind: 'torus', params: {} },
  { id: 'double-torus', label: 'Double torus', note: 'genus 2', kind: 'chain', params: { k: 2 } },
  { id: 'plate-3', label: '3-hole plate', note: 'genus 3', kind: 'plate', params: { holes: 3 } },
  { id: 'trefoil', label: 'Trefoil knot', note: 'genus 1, knotted', kind: 'trefoil', params: {} },
  { id: 'rings', label: 'Interlocked rings', note: 'genus 2, linked', kind: 'rings', params: {} },
  { id: 'grid-64', label: 'Genus-64 grid', note: 'genus 64, 8 × 8 holes, 36k triangles', kind: 'grid', params: { rows: 8, cols: 8, s: 6 } },
  { id: 'grid-64-large', label: 'Genus-64 grid, 344k', note: 'the paper\'s largest case (Table 1), takes a while', kind: 'grid',
    params: { rows: 8, cols: 8, s: 16, nz: 11 } },
  { id: 'eight', label: 'Eight', note: 'genus 2, CGAL', file: 'samples/eight.off' },
  { id: 'joint', label: 'Joint', note: 'genus 2, CGAL', file: 'samples/joint.off' },
  { id: '3torus', label: 'Coarse 3-torus', note: 'genus 3, 23 faces, CGAL', file: 'samples/3torus.off' },
];

const stages = ['read', 'diagnose', 'prepare', 'curvature', 'cycles', 'classify', 'seeds', 'geodesics', 'cuts', 'verify'];

const state = {
  tc: null,
  viewer: null,
  input: null,     // {name, bytes, coreBytes, coreName, mesh, note}
  info: null,
  result: null,
  labels: null,    // per displayed triangle
  parts: [],       // from the viewer: [{label, colour, faces}]
  displayMesh: null,
  job: 0,          // increments per load / run: stale replies are ignored
  busy: false,
};

function showMessage(kind, title, detail) {
  const box = $('message');
  box.hidden = false;
  box.className = 'panel message ' + kind;
  box.replaceChildren(el('strong', {}, title), detail ? el('p', { class: 'detail' }, detail) : '');
  box.dataset.kind = kind;
}

function hideMessage() {
  $('message').hidden = true;
  $('message').replaceChildren();
}

function showFailure(reply) {
  const { title, detail, code } = explainFailure(reply);
  showMessage('error', title, detail);
  $('message').dataset.code = code;
}

let elapsedTimer = 0;
function setBusy(busy, text) {
  state.busy = busy;
  $('stage-name').dataset.stage = '';
  clearInterval(elapsedTimer);
  $('elapsed').textContent = '';
  if (busy) {
    const t0 = performance.now();
    elapsedTimer = setInterval(() => { $('elapsed').textContent = `${Math.round((performance.now() - t0) / 1000)} s`; }, 1000);
  }
  $('job-panel').hidden = !busy;
  if (busy) setProgress(text || 'Starting…', 0);
  document.body.classList.toggle('busy', busy);
}

function setProgress(text, fraction) {
  $('stage-name').textContent = text;
  const pct = Math.max(0, Math.min(100, Math.round(fraction * 100)));
  $('progress-bar').style.width = pct + '%';
  $('progress').setAttribute('aria-valuenow', String(pct));
}

function totalGenus(info) {
  return typeof info.genus === 'number' ? info.genus : null;
}

const count = (x) => (x && typeof x === 'object' ? x.count : x);

// ---------------------------------------------------------------- diagnosis panel
// Fields: docs/info-schema.md (core/topology/report_json.cpp).
function renderDiagnosis(info, input) {
  $('diagnosis-panel').hidden = false;
  $('file-name').textContent = input.name;
  const rows = [];
  const add = (label, value, bad = false, key = '') => {
    if (value === undefined || value === null) return;
    rows.push(el('tr', { class: bad ? 'bad' : '', dataset: { key } }, el('th', {}, label), el('td', {}, fmt(value))));
  };
  const read = info.input || {};
  add('format', read.format, false, 'format');
  add('vertices (V)', info.vertices, false, 'vertices');
  add('edges (E)', info.edges, false, 'edges');
  add('faces (F)', info.faces, false, 'faces');
  add('components', info.componentCount, false, 'components');
  add('boundary loops', info.boundaryLoops, info.boundaryLoops > 0, 'boundaryLoops');
  add('non-manifold edges', count(info.nonManifoldEdges), count(info.nonManifoldEdges) > 0, 'nonManifoldEdges');
  add('non-manifold vertices', count(info.nonManifoldVertices), count(info.nonManifoldVertices) > 0, 'nonManifoldVertices');
  if (info.orientable === false) add('orientation', 'not orientable (one-sided)', true, 'orientation');
  else if (info.orientable === true) {
    add('orientation', info.consistentlyOriented ? 'consistent' :
      `fixable: ${fmt(info.inconsistentEdges)} edges disagree`, false, 'orientation');
  }
  add('genus', info.genus === null ? 'undefined' : info.genus, info.genus === null, 'genus');
  if (read.mergedVertices) add('vertices merged by welding', read.mergedVertices, false, 'merged');
  for (const [key, label] of [['degenerateFaces', 'degenerate faces (dropped)'], ['duplicateFaces', 'duplicate faces (dropped)'],
    ['invalidFaces', 'invalid faces (dropped)'], ['zeroAreaFaces', 'zero-area faces']]) {
    if (info[key]) add(label, info[key], false, key);
  }
  if (input.note) rows.push(el('tr', {}, el('th', {}, 'note'), el('td', {}, input.note)));
  $('diagnosis').replaceChildren(...rows);

  const comps = Array.isArray(info.components) ? info.components : [];
  const compBox = $('components');
  compBox.replaceChildren();
  if (comps.length > 1 || comps.some((c) => c.genus === null)) {
    const list = el('ul', { class: 'components' });
    comps.forEach((c, i) => {
      const bits = [c.genus === null ? `genus undefined (${c.genusUndefinedReason || 'not a manifold'})` : `genus ${fmt(c.genus)}`,
        `${fmt(c.faces)} faces`];
      if (c.boundaryLoops) bits.push(`${fmt(c.boundaryLoops)} boundary loops`);
      list.append(el('li', {}, `component ${i + 1}: ${bits.join(', ')}`));
    });
    compBox.append(el('h3', {}, 'Components'), list);
  }

  const warnings = Array.isArray(info.warnings) ? info.warnings : [];
  const verdict = decomposability(info);
  $('verdict').replaceChildren(el('span', { class: verdict.ok ? 'ok' : 'bad' }, verdict.text),
    ...warnings.map((w) => el('span', { class: 'warning' }, String(w))));
  $('verdict').dataset.decomposable = String(verdict.ok);
}

function decomposability(info) {
  if (info.decomposable) return { ok: true, text: 'Can be decomposed: ' + (info.reason || `genus ${info.genus}`) + '.' };
  const words = explainFailure({ code: info.reasonCode }).title;
  return { ok: false, text: 'Cannot be decomposed: ' + (info.reason || words) + '. ' + (info.reasonCode && info.reasonCode !== 'ok' ? words : '') };
}

// ---------------------------------------------------------------- jobs
// One job at a time: starting a new one while the worker still computes an old
// one cancels it (a fresh worker), so a new file never waits behind a long run.
let inFlight = 0;
function beginJob() {
  if (inFlight > 0) state.tc.cancel();
  return ++state.job;
}

async function track(promise) {
  inFlight++;
  try {
    return await promise;
  } finally {
    inFlight--;
  }
}

// ---------------------------------------------------------------- loading
async function loadBytes(bytes, name, { autoRun = true } = {}) {
  const job = beginJob();
  // Timeline marks (docs/benchmark.md "Page overhead"): load → diagnosis → display mesh → shown;
  // decompose → reply (the core's answer parsed) → result (drawn).
  performance.clearMarks();
  performance.mark('toricut:load');
  hideMessage();
  clearResult();
  $('run').disabled = true;
  $('diagnosis-panel').hidden = true;
  setBusy(true, 'Reading ' + name + '…');
  let input;
  try {
    input = { name, bytes, mesh: null, ...(await coreInput(bytes, name)) };
  } catch (e) {
    if (job !== state.job) return;
    setBusy(false);
    showFailure({ code: 'display_failed', message: String(e && e.message ? e.message : e) });
    clearView(`${name} could not be decoded: nothing to show.`);
    return;
  }
  if (job !== state.job) return;
  setProgress('Diagnosing…', 0.05);
  // One reading of the file by the core gives both the diagnosis and the view's mesh (its triangles
  // are the ones the labels number).
  const read = await track(state.tc.read(input.coreBytes, input.coreName, { ...currentOptions(), diagnose: true }));
  if (job !== state.job) return;
  const info = read.ok ? read.info : read;
  performance.mark('toricut:info');
  performance.mark('toricut:display-mesh');
  setBusy(false);
  state.input = input;
  state.info = info;
  if (!read.ok || !info || !info.ok) {
    showFailure(read.ok && info ? info : read);
    clearView(`${name} could not be opened: nothing to show.`);
    return;
  }
  // The file's own normals and UVs (per triangle corner) when it has them: the view shades with
  // them and the per-torus exports carry them.
  input.mesh = { positions: Float32Array.from(read.positions), triangles: Uint32Array.from(read.triangles),
    normals: read.normals || null, uvs: read.uvs || null };
  // The decomposition is sent to the worker first, so drawing the mesh and the
  // diagnosis here overlaps with the core's work instead of delaying it.
  const verdict = decomposability(info);
  const run = verdict.ok && autoRun ? runDecompose() : null;
  showMesh(input.mesh);
  renderDiagnosis(info, input);
  highlightDefects(input.mesh, info);
  performance.mark('toricut:shown');
  updateRunButton();
  if (run) await run;
}

function showMesh(mesh) {
  state.displayMesh = mesh;
  $('empty-hint').hidden = true;
  delete $('empty-hint').dataset.failed;
  state.viewer.setMesh(mesh);
}

/** An empty view with a line saying why, so a failed file never looks like the previous result. */
function clearView(text) {
  state.displayMesh = null;
  state.viewer.clearMesh();
  $('empty-hint').textContent = text;
  $('empty-hint').hidden = false;
  $('empty-hint').dataset.failed = 'true';
}

function highlightDefects(mesh, info) {
  const { boundary, nonManifold } = findDefectEdges(mesh);
  const lines = [...boundary, ...nonManifold];
  if (count(info.nonManifoldVertices) > 0) {
    // A small cross at each non-manifold vertex.
    const r = meshRadius(mesh) / 60;
    for (const p of findNonManifoldVertices(mesh)) {
      for (let a = 0; a < 3; a++) {
        const q0 = [...p], q1 = [...p];
        q0[a] -= r; q1[a] += r;
        lines.push([q0, q1]);
      }
    }
  }
  state.viewer.setLoops('defects', lines, { closed: false, merge: true });
}

function meshRadius(mesh) {
  let min = [Infinity, Infinity, Infinity], max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < mesh.positions.length; i += 3) {
    for (let a = 0; a < 3; a++) {
      min[a] = Math.min(min[a], mesh.positions[i + a]);
      max[a] = Math.max(max[a], mesh.positions[i + a]);
    }
  }
  return Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]) / 2 || 1;
}

async function loadFile(file) {
  if (!file) return;
  const bytes = new Uint8Array(await file.arrayBuffer());
  await loadBytes(bytes, file.name);
}

async function loadUrl(url, name) {
  const target = new URL(url, location.href);
  if (target.origin !== location.origin) {
    showFailure({ code: 'fetch_failed', message: `Only meshes from this site can be opened by URL (${target.origin} is another site). Download the file and drop it here instead.` });
    return;
  }
  const job = beginJob();
  setBusy(true, 'Downloading ' + target.pathname.split('/').pop() + '…');
  let bytes;
  try {
    const response = await fetch(target, { credentials: 'same-origin' });
    if (!response.ok) throw new Error(`HTTP ${response.status} for ${target.pathname}`);
    bytes = new Uint8Array(await response.arrayBuffer());
  } catch (e) {
    if (job === state.job) {
      setBusy(false);
      showFailure({ code: 'fetch_failed', message: e.message });
      clearResult();
      clearView(`${target.pathname.split('/').pop()} could not be downloaded: nothing to show.`);
    }
    return;
  }
  if (job !== state.job) return;
  await loadBytes(bytes, name || decodeURIComponent(target.pathname.split('/').pop() || 'mesh'));
}

async function loadGenerated(item) {
  const job = beginJob();
  hideMessage();
  setBusy(true, `Generating ${item.label.toLowerCase()}…`);
  const mesh = await track(state.tc.generate(item.kind, item.params));
  if (job !== state.job) return;
  if (!mesh || !mesh.ok) {
    setBusy(false);
    showFailure(mesh);
    return;
  }
  const bytes = meshToOff(mesh.positions, mesh.triangles);
  await loadBytes(bytes, `${item.id}.off`);
}

function openGalleryItem(item) {
  if (item.file) return loadUrl(item.file, item.file.split('/').pop());
  return loadGenerated(item);
}

// ---------------------------------------------------------------- decomposition
// α and β are the weights of eq. (1) (core/decompose/decompose.h DecomposeOptions):
// a number >= 0 each. A value the core would refuse is refused in its field, with
// a message next to it, and Decompose waits until it is fixed: nothing is replaced.
const weightFields = ['alpha', 'beta'];

/** The field's error in words, or '' when its value is a number >= 0. */
function weightError(input) {
  const text = input.value.trim();
  if (input.validity.badInput) return 'Not a number: type a number such as 0.5.';
  if (text === '') return 'Required: a number ≥ 0.';
  const v = Number(text);
  if (!Number.isFinite(v)) return 'Not a number: type a number such as 0.5.';
  if (v < 0) return `${text} is negative: the weight must be ≥ 0.`;
  return '';
}

function checkField(id) {
  const input = $(id);
  const error = weightError(input);
  input.setCustomValidity(error);
  input.setAttribute('aria-invalid', String(!!error));
  $(id + '-error').textContent = error;
  $(id + '-error').hidden = !error;
  return !error;
}

/** True when every option field holds a value the core accepts (each field shows its own error). */
function optionsValid() {
  return weightFields.map(checkField).every(Boolean);
}

function updateRunButton() {
  $('run').disabled = !(state.info && state.info.ok && decomposability(state.info).ok) || !optionsValid();
}

function currentOptions() {
  return { alpha: Number($('alpha').value), beta: Number($('beta').value),
    disjoint: $('disjoint').checked, smoothBorders: $('smooth-borders').checked, weldTolerance: defaultOptions.weldTolerance };
}

// The core's stages in order (core/api ProgressFn), with words for the progress line.
// Each refinement level (the mesh refined where the seeds did not fit,
// core/decompose/decompose.h) runs the stages again from "prepare": the line says so
// and the bar starts again, rather than standing still.
const stageWords = {
  read: 'Reading the file',
  diagnose: 'Checking the surface',
  prepare: 'Checking the surface',
  curvature: 'Principal curvatures',
  cycles: 'Finding handle and tunnel loops',
  classify: 'Classifying loops by linking numbers',
  seeds: 'Placing g disjoint seed tori round the tunnels',
  geodesics: 'Geodesic distances',
  cuts: 'Cutting',
  verify: 'Verifying the result',
};

function stageText(stage, fraction, genus) {
  const i = stages.indexOf(stage);
  let words = stageWords[stage] || stage;
  if (stage === 'cuts' && genus > 1) {
    words += ` ${Math.min(genus - 1, Math.floor(fraction * (genus - 1) + 1e-9))}/${genus - 1}`;
  }
  return { text: words, overall: i >= 0 ? (i + Math.min(1, Math.max(0, fraction))) / stages.length : 0 };
}

async function runDecompose() {
  if (!state.input || !state.info || !state.info.ok) return;
  if (!optionsValid()) {
    const bad = weightFields.find((id) => !$(id).validity.valid);
    showMessage('error', 'Fix the options first.', $(bad + '-error').textContent);
    $('message').dataset.code = 'invalid_option';
    return;
  }
  const job = beginJob();
  const input = state.input;
  const genus = totalGenus(state.info);
  clearResult();
  hideMessage();
  setBusy(true, 'Decomposing…');
  const t0 = performance.now();
  performance.mark('toricut:decompose');
  let shown = 0;
  let level = -1; // refinement level: one "prepare" per level
  const result = await track(state.tc.decompose(input.coreBytes, input.coreName, currentOptions(), (stage, fraction) => {
    if (job !== state.job) return;
    if (stage === 'prepare' && fraction === 0) {
      level++;
      if (level > 0) shown = 0;
    }
    const { text, overall } = stageText(stage, fraction, genus);
    shown = Math.max(shown, overall);
    const refined = level > 0 ? `The seeds needed room: refined where they collided (round ${level}), going on. ` : '';
    setProgress(`${refined}${text} · ${Math.round(shown * 100)} %`, shown);
    $('stage-name').dataset.stage = stage;
    $('stage-name').dataset.level = String(Math.max(0, level));
  }));
  if (job !== state.job) return;
  performance.mark('toricut:reply');
  setBusy(false);
  if (result && !result.ok && result.code === 'verify_failed' && Array.isArray(result.labels)) {
    // The core computed a result its own certificate rejects: show it, marked as not verified.
    showResult(result, performance.now() - t0);
    showFailure(result);
    return;
  }
  if (!result || !result.ok) {
    if (result && result.code === 'cancelled') showMessage('info', 'Cancelled.', 'Pick another mesh or press Decompose to start again.');
    else showFailure(result);
    $('message').dataset.code = (result && result.code) || 'worker_failed';
    return;
  }
  showResult(result, performance.now() - t0);
  performance.mark('toricut:result');
}

function clearResult() {
  state.result = null;
  state.labels = null;
  $('result-panel').hidden = true;
  for (const id of ['export-glb', 'export-stl', 'export-obj', 'export-json']) $(id).disabled = true;
  for (const kind of ['cuts', 'tunnels', 'handles']) state.viewer.setLoops(kind, []);
}

function polylines(list) {
  // Each loop is a list of [x, y, z] points (README "decompose JSON schema").
  return (Array.isArray(list) ? list : []).map((l) => (Array.isArray(l) ? l : []));
}

function showResult(result, elapsedMs) {
  state.result = result;
  // The input's own mesh, unless the result refers to a refined one (an earlier
  // refined or smoothed result may be on view: go back to the input's).
  let mesh = (state.input && state.input.mesh) || state.displayMesh;
  if (!(result.mesh && result.mesh.positions && result.mesh.triangles) && mesh && mesh !== state.displayMesh) {
    showMesh(mesh);
    highlightDefects(mesh, state.info);
  }
  if (result.mesh && result.mesh.positions && result.mesh.triangles) {
    // The core refined the mesh (seeds needed room, or smoothed borders split faces): show its mesh, which the labels refer to.
    mesh = { positions: Float32Array.from(result.mesh.positions.flat ? result.mesh.positions.flat() : result.mesh.positions),
      triangles: Uint32Array.from(result.mesh.triangles.flat ? result.mesh.triangles.flat() : result.mesh.triangles) };
    Object.assign(mesh, refinedAttributes(state.input && state.input.mesh, mesh, result.mesh.inputTriangle));
    showMesh(mesh);
    highlightDefects(mesh, state.info);
  }
  const labels = Int32Array.from(result.labels || []);
  let parts = [];
  if (labels.length * 3 === mesh.triangles.length) {
    parts = state.viewer.setLabels(labels);
    state.labels = labels;
  } else {
    showMessage('warning', 'The result cannot be coloured on this view.',
      `The core labelled ${labels.length} triangles, the view shows ${mesh.triangles.length / 3}.`);
  }
  state.parts = parts;
  state.viewer.setLoops('cuts', polylines(result.cuts), { closed: Array.isArray(result.cutsClosed) ? result.cutsClosed : true });
  state.viewer.setLoops('tunnels', polylines(result.tunnels));
  state.viewer.setLoops('handles', polylines(result.handles));
  applyToggles();

  renderResultPanel(result, { parts, viewer: state.viewer, genus: totalGenus(state.info), elapsedMs });
  for (const id of ['export-glb', 'export-stl', 'export-obj']) $(id).disabled = !state.labels;
  $('export-json').disabled = false;
}

function applyToggles() {
  state.viewer.setLoopVisible('cuts', $('show-cuts').checked);
  state.viewer.setLoopVisible('tunnels', $('show-tunnels').checked);
  state.viewer.setLoopVisible('handles', $('show-handles').checked);
  state.viewer.setLoopVisible('defects', $('show-defects').checked);
  if (state.viewer.cutsView !== $('cuts-view').checked) state.viewer.setCutsView($('cuts-view').checked);
}

// ---------------------------------------------------------------- exports
function baseName() {
  return ((state.input && state.input.name) || 'mesh').replace(/\.[^.]*$/, '');
}

async function onExportGlb() {
  if (!state.labels) return;
  const r = state.result;
  const loops = {
    cuts: { polylines: polylines(r.cuts), closed: Array.isArray(r.cutsClosed) ? r.cutsClosed : true, colour: loopStyles.cuts.colour },
    tunnels: { polylines: polylines(r.tunnels), closed: true, colour: loopStyles.tunnels.colour },
    handles: { polylines: polylines(r.handles), closed: true, colour: loopStyles.handles.colour },
  };
  const glb = await exportGlb(state.viewer.mesh, state.labels, state.parts, loops);
  download(glb, `${baseName()}-tori.glb`, 'model/gltf-binary');
}

function onExportParts(format) {
  if (!state.labels) return;
  const watertight = $('watertight').checked;
  const { blob, uncapped } = exportPartsZip(state.viewer.mesh, state.labels, format, baseName(), { watertight });
  download(blob, `${baseName()}-tori-${format}${watertight ? '-closed' : ''}.zip`, 'application/zip');
  if (uncapped.length) {
    showMessage('warning', `${uncapped.length} ${uncapped.length === 1 ? 'torus was' : 'tori were'} exported open.`,
      `Two cut openings touch on torus ${uncapped.join(', ')}, so it cannot be capped; decompose with “disjoint cuts” to close every torus.`);
  }
}

async function onExportJson() {
  if (!state.result) return;
  const text = await exportJson(state.result, state.input.bytes, state.input.name);
  download(text, `${baseName()}-tori.json`, 'application/json');
}

function onExportPng() {
  download(state.viewer.screenshot(), `${baseName()}-tori.png`, 'image/png');
}

// ---------------------------------------------------------------- wiring
function wireDropZone() {
  let depth = 0;
  const overlay = $('drop-overlay');
  const hasFiles = (e) => e.dataTransfer && [...e.dataTransfer.types].includes('Files');
  window.addEventListener('dragenter', (e) => { if (hasFiles(e)) { depth++; overlay.hidden = false; e.preventDefault(); } });
  window.addEventListener('dragleave', () => { depth = Math.max(0, depth - 1); if (!depth) overlay.hidden = true; });
  window.addEventListener('dragover', (e) => { if (hasFiles(e)) { e.preventDefault(); e.dataTransfer.dropEffect = 'copy'; } });
  window.addEventListener('drop', (e) => {
    e.preventDefault();
    depth = 0;
    overlay.hidden = true;
    const file = e.dataTransfer && e.dataTransfer.files && e.dataTransfer.files[0];
    if (file) loadFile(file);
  });
}

function wireControls() {
  $('file-input').addEventListener('change', (e) => {
    const file = e.target.files && e.target.files[0];
    e.target.value = '';
    loadFile(file);
  });
  $('cancel').addEventListener('click', () => {
    state.tc.cancel(); // the pending call resolves {ok:false, code:'cancelled'}
  });
  $('run').addEventListener('click', () => runDecompose());
  let rerun = 0;
  for (const id of weightFields) $(id).addEventListener('input', updateRunButton);
  for (const id of [...weightFields, 'disjoint', 'smooth-borders']) {
    $(id).addEventListener('change', () => {
      clearTimeout(rerun);
      updateRunButton();
      if ($('run').disabled) return;
      rerun = setTimeout(runDecompose, 250);
    });
  }
  for (const id of ['show-cuts', 'show-tunnels', 'show-handles', 'show-defects', 'cuts-view']) $(id).addEventListener('change', applyToggles);
  $('wireframe').addEventListener('change', (e) => state.viewer.setWireframe(e.target.checked));
  $('explode').addEventListener('input', (e) => state.viewer.setExplode(Number(e.target.value)));
  $('fit').addEventListener('click', () => state.viewer.fit());
  $('z-up').addEventListener('change', (e) => state.viewer.setZUp(e.target.checked));
  $('show-grid').addEventListener('change', (e) => state.viewer.setGrid(e.target.checked));
  for (const b of document.querySelectorAll('[data-view]')) b.addEventListener('click', () => state.viewer.setView(b.dataset.view));
  // Keys: Escape cancels a running job, F fits the view, C toggles the cuts view (not while typing in a field).
  window.addEventListener('keydown', (e) => {
    if (e.target instanceof HTMLInputElement && e.target.type !== 'checkbox' && e.target.type !== 'range') return;
    const plain = !e.ctrlKey && !e.metaKey && !e.altKey;
    if (e.key === 'Escape' && state.busy) state.tc.cancel();
    else if ((e.key === 'f' || e.key === 'F') && plain) state.viewer.fit();
    else if ((e.key === 'c' || e.key === 'C') && plain) {
      $('cuts-view').checked = !$('cuts-view').checked;
      applyToggles();
    }
  });
  $('show-all').addEventListener('click', () => showAllParts(state.viewer));
  $('export-glb').addEventListener('click', onExportGlb);
  $('export-json').addEventListener('click', onExportJson);
  $('export-stl').addEventListener('click', () => onExportParts('stl'));
  $('export-obj').addEventListener('click', () => onExportParts('obj'));
  $('export-png').addEventListener('click', onExportPng);
  for (const [kind, style] of Object.entries(loopStyles)) {
    const key = document.querySelector('.key.' + kind);
    if (key) key.style.background = style.colour;
  }
  document.querySelector('.key.cuts-view').style.background = cutsViewStyle.colour;
  const box = $('gallery');
  for (const item of gallery) {
    box.append(el('button', { type: 'button', class: 'gallery-item', dataset: { id: item.id }, onclick: () => openGalleryItem(item) },
      el('span', { class: 'label' }, item.label), el('span', { class: 'note' }, item.note)));
  }
}

async function main() {
  state.viewer = createViewer($('viewport'));
  state.viewer.on('hover', (label) => markLegend('hover', label));
  state.viewer.on('pick', (label) => markLegend('selected', label));
  wireControls();
  wireDropZone();
  state.tc = await createToricut();
  const version = await state.tc.version();
  if (typeof version === 'string') $('version').textContent = version;
  else showFailure(version);
  document.body.dataset.ready = 'true';
  const model = new URLSearchParams(location.search).get('model');
  if (model) await loadUrl(model);
}

// Page-level safety net: an unexpected failure becomes a message, never a silent stop.
window.addEventListener('unhandledrejection', (e) => {
  e.preventDefault();
  setBusy(false);
  showFailure({ code: 'worker_failed', message: String(e.reason && e.reason.message ? e.reason.message : e.reason) });
});

main();

// For tests and the curious: the page's state, read-only in spirit.
window.toricutPage = { state, loadBytes, runDecompose, showResult, gallery };
