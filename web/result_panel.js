// The result panel: the certificate line, the core's timings and what it did to
// the mesh (refined where the seeds needed room, borders smoothed), where the
// borders lie (measures), and the legend of tori. page.js calls renderResultPanel
// once per result; the legend talks to the viewer it is given.
import { $, el, fmt, formatNumber, formatSeconds } from './ui.js';

/**
 * The panel for one decompose() result (docs/decompose-schema.md).
 * parts: the viewer's [{label, colour, faces}]; genus: the diagnosis' genus when
 * the result has none; elapsedMs: the page's own clock, shown when the core gave no timings.
 */
export function renderResultPanel(result, { parts, viewer, genus, elapsedMs }) {
  // Certificate.
  const cert = result.certificate || {};
  const g = typeof result.genus === 'number' ? result.genus : genus;
  const resultParts = Array.isArray(result.parts) ? result.parts : [];
  const tori = resultParts.filter((p) => p.label === undefined || p.label >= 0);
  const allGenusOne = tori.length > 0 && tori.every((p) => p.genus === undefined || p.genus === 1);
  const certBox = $('certificate');
  if (cert.ok === true) {
    certBox.className = 'certificate ok';
    certBox.textContent = `genus ${g} → ${tori.length} ${tori.length === 1 ? 'part' : 'parts'}, each genus 1: verified`;
  } else {
    certBox.className = 'certificate bad';
    const failures = Array.isArray(cert.failures) ? cert.failures.map((f) => (typeof f === 'string' ? f : f.message || f.check || JSON.stringify(f))) : [];
    certBox.textContent = `genus ${g} → ${tori.length} parts${allGenusOne ? ', each genus 1' : ''}: NOT verified` +
      (failures.length ? ` — ${failures.join('; ')}` : cert.ok === undefined ? ' (no certificate returned)' : '');
  }
  certBox.dataset.verified = String(cert.ok === true);
  renderTimings(result, elapsedMs);
  renderMeasures(result.measures);
  renderLegend(parts, resultParts, viewer);
  $('result-panel').hidden = false;
}

function renderTimings(result, elapsedMs) {
  const t = result.timings || {};
  const total = typeof t.total === 'number' ? t.total : null;
  const inputTriangles = result.input && result.input.triangles;
  const outputTriangles = Array.isArray(result.labels) ? result.labels.length : 0;
  const refined = result.refinementLevels > 0
    ? ` The seeds needed room: the core split ${outputTriangles - inputTriangles} more triangles where they collided ` +
      `(${result.refinementLevels} ${result.refinementLevels === 1 ? 'round' : 'rounds'}, ${outputTriangles} triangles for ${inputTriangles}), and the view shows the refined mesh.`
    : '';
  const smoothed = result.smoothedBorders > 0
    ? ` ${result.smoothedBorders} ${result.smoothedBorders === 1 ? 'border was' : 'borders were'} straightened inside the faces next to ${result.smoothedBorders === 1 ? 'it' : 'them'}` +
      ` (${outputTriangles} triangles for ${inputTriangles}), and the view shows the split mesh.`
    : '';
  const loops = (result.components || []).reduce((n, c) => n + ((c.seedSource && c.seedSource.loops) || 0), 0);
  const seeded = loops > 0
    ? ` ${loops} ${loops === 1 ? 'torus grew' : 'tori grew'} round a shortest loop where no tunnel had room.`
    : '';
  $('timings').textContent = (total !== null
    ? `Core time: ${formatSeconds(total)} (preprocessing ${formatSeconds(t.pre)}, cycles ${formatSeconds(t.cycles)}, cuts ${formatSeconds(t.decomp)}, check ${formatSeconds(t.verify)}).`
    : `Took ${(elapsedMs / 1000).toFixed(2)} s.`) + refined + smoothed + seeded;
  $('timings').dataset.smoothedBorders = String(result.smoothedBorders > 0 ? result.smoothedBorders : 0);
}

/**
 * The file's normals and UVs on the core's refined mesh: each refined triangle lies in
 * its input triangle (inputTriangle), so each corner's values are the input triangle's
 * interpolated at the corner's barycentric coordinates (normals renormalised).
 * {normals, uvs}, each null when the input has none or the map does not fit.
 */
export function refinedAttributes(input, refined, inputTriangle) {
  const none = { normals: null, uvs: null };
  if (!input || !(input.normals || input.uvs) || !Array.isArray(inputTriangle) ||
      inputTriangle.length * 3 !== refined.triangles.length) return none;
  const nt = refined.triangles.length / 3;
  const normals = input.normals ? new Float32Array(9 * nt) : null;
  const uvs = input.uvs ? new Float32Array(6 * nt) : null;
  const P = input.positions, Q = refined.positions;
  for (let t = 0; t < nt; t++) {
    const s = inputTriangle[t];
    if (!(s >= 0 && 3 * s < input.triangles.length)) return none;
    const [a, b, c] = [3 * input.triangles[3 * s], 3 * input.triangles[3 * s + 1], 3 * input.triangles[3 * s + 2]];
    const e1 = [P[b] - P[a], P[b + 1] - P[a + 1], P[b + 2] - P[a + 2]];
    const e2 = [P[c] - P[a], P[c + 1] - P[a + 1], P[c + 2] - P[a + 2]];
    const d11 = e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2], d12 = e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2];
    const d22 = e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2];
    const det = d11 * d22 - d12 * d12;
    for (let i = 0; i < 3; i++) {
      const q = 3 * refined.triangles[3 * t + i];
      const r = [Q[q] - P[a], Q[q + 1] - P[a + 1], Q[q + 2] - P[a + 2]];
      const r1 = r[0] * e1[0] + r[1] * e1[1] + r[2] * e1[2], r2 = r[0] * e2[0] + r[1] * e2[1] + r[2] * e2[2];
      const wb = det > 0 ? (d22 * r1 - d12 * r2) / det : 1 / 3, wc = det > 0 ? (d11 * r2 - d12 * r1) / det : 1 / 3;
      const w = [1 - wb - wc, wb, wc];
      const c = 3 * t + i;
      if (normals) {
        const n = [0, 0, 0];
        for (let k = 0; k < 3; k++) for (let j = 0; j < 3; j++) n[j] += w[k] * input.normals[9 * s + 3 * k + j];
        const len = Math.hypot(...n) || 1;
        for (let j = 0; j < 3; j++) normals[3 * c + j] = n[j] / len;
      }
      if (uvs) {
        for (let j = 0; j < 2; j++) uvs[2 * c + j] = w.reduce((sum, wk, k) => sum + wk * input.uvs[6 * s + 2 * k + j], 0);
      }
    }
  }
  return { normals, uvs };
}


// Where the borders lie (docs/decompose-schema.md `measures`, core/verify/border_measures.h):
// balance (1 = every border midway between the tunnels of its two parts, 0 = hugging
// a tunnel), the total border length relative to the bounding-box diagonal and
// the border turn (docs/algorithm.md §6.9: mean and 95th percentile, degrees). A
// figure the core did not report is shown as "–", never guessed. The rows carry the
// numbers as data-value (tests).
export function renderMeasures(measures) {
  const m = measures && typeof measures === 'object' ? measures : {};
  const num = (x) => (typeof x === 'number' && Number.isFinite(x) ? x : null);
  const balance = num(m.balance);
  const length = num(m.cutLength) !== null && num(m.bboxDiagonal) > 0 ? m.cutLength / m.bboxDiagonal : null;
  const turnMean = num(m.turnMean), turnP95 = num(m.turnP95);
  const row = (key, label, value, text, title) => [
    el('dt', { title }, label),
    el('dd', { dataset: { key, value: value === null ? '' : String(value) }, title }, value === null ? '–' : text),
  ];
  $('measures').replaceChildren(
    ...row('balance', 'border balance', balance, balance === null ? '' : balance.toFixed(2),
      '1 = every border midway between the tunnels of the two tori it separates, 0 = borders hugging a tunnel'),
    ...row('borderLength', 'border length', length, length === null ? '' : `${formatNumber(length, 3)} × bbox diagonal`,
      'total length of the borders between tori ÷ the diagonal of the bounding box'),
    ...row('borderTurn', 'border turn', turnMean, turnMean === null ? '' :
      `${turnMean.toFixed(1)}° mean${turnP95 === null ? '' : `, ${turnP95.toFixed(1)}° p95`}`,
      'angle between consecutive border segments at each border vertex where two tori meet (tangent plane): mean and 95th percentile; 0 = straight'));
}

// Tori are numbered by their label, from 0, as in the labels, the GLB's node names
// and the per-torus files.
const partName = (label) => (label >= 0 ? `Torus ${label}` : 'No torus (genus-0 pieces)');

export function renderLegend(parts, resultParts, viewer) {
  const info = new Map(resultParts.map((p) => [p.label, p]));
  const list = $('legend');
  list.replaceChildren();
  for (const part of parts) {
    const meta = info.get(part.label) || {};
    const area = typeof meta.area === 'number' ? `, area ${formatNumber(meta.area, 3)}` : '';
    const faces = meta.faces !== undefined ? meta.faces : part.faces;
    const hide = el('button', { type: 'button', class: 'button tiny hide', 'aria-pressed': 'false' }, 'Hide');
    hide.addEventListener('click', () => {
      const hidden = hide.getAttribute('aria-pressed') !== 'true';
      hide.setAttribute('aria-pressed', String(hidden));
      hide.textContent = hidden ? 'Show' : 'Hide';
      row.classList.toggle('hidden', hidden);
      viewer.setPartVisible(part.label, !hidden);
    });
    const isolate = el('button', { type: 'button', class: 'button tiny isolate' }, 'Isolate');
    isolate.addEventListener('click', () => isolatePart(viewer, part.label));
    const name = el('button', { type: 'button', class: 'name', title: 'Select' }, partName(part.label));
    name.addEventListener('click', () => viewer.select(viewer.selected === part.label ? null : part.label));
    const row = el('li', { class: 'torus', dataset: { label: String(part.label), colour: part.colour } },
      el('span', { class: 'swatch' }),
      name,
      el('span', { class: 'meta' }, `${fmt(faces)} faces${area}`),
      hide, isolate);
    row.addEventListener('mouseenter', () => viewer.highlight(part.label));
    row.addEventListener('mouseleave', () => viewer.highlight(null));
    row.querySelector('.swatch').style.background = part.colour;
    list.append(row);
  }
}

export function isolatePart(viewer, label) {
  viewer.isolate(label);
  for (const r of $('legend').children) {
    const on = Number(r.dataset.label) === label;
    r.classList.toggle('hidden', !on);
    const b = r.querySelector('button[aria-pressed]');
    b.setAttribute('aria-pressed', String(!on));
    b.textContent = on ? 'Hide' : 'Show';
  }
}

/** Legend rows follow the view: the hovered torus and the selected one. */
export function markLegend(className, label) {
  for (const r of $('legend').children) {
    const on = label !== null && Number(r.dataset.label) === label;
    r.classList.toggle(className, on);
    if (className === 'selected') {
      if (on) r.setAttribute('aria-current', 'true');
      else r.removeAttribute('aria-current');
      if (on) r.scrollIntoView({ block: 'nearest' });
    }
  }
}

export function showAllParts(viewer) {
  viewer.showAll();
  for (const r of $('legend').children) {
    r.classList.remove('hidden');
    const b = r.querySelector('button[aria-pressed]');
    b.setAttribute('aria-pressed', 'false');
    b.textContent = 'Hide';
  }
}

