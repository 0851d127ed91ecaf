// <toricut-viewer src="mesh.off" alpha="1" beta="0.5" disjoint></toricut-viewer>:
// the page's viewer and legend as one custom element for any page. It fetches
// `src` (same rules as fetch: same origin or CORS), decomposes it with the
// embeddable API (toricut.js, one worker shared by all elements on the page) and
// shows the coloured tori, their loops and a legend. Changing an attribute runs
// again. Events: 'decomposed' (detail: the result JSON) and 'error' (detail:
// {code, message}). Needs `three` in the page's import map (web/README.md).
import { createToricut, defaultOptions } from './toricut.js';
import { createViewer } from './viewer.js';
import { coreInput } from './mesh_loader.js';

let shared = null; // one core for every element
const core = () => (shared ||= createToricut());

const styles = `
:host { display: block; position: relative; min-height: 240px; font: 13px system-ui, sans-serif; color: #e7eaee; background: #23272e; }
.view { position: absolute; inset: 0; }
.view canvas { display: block; width: 100%; height: 100%; }
.status { position: absolute; left: 8px; top: 6px; margin: 0; pointer-events: none; }
.status[data-kind=error] { color: #ff6b5e; }
ul { position: absolute; right: 6px; top: 6px; max-height: calc(100% - 12px); overflow-y: auto; margin: 0; padding: 4px 8px;
  list-style: none; background: #1f242bcc; border-radius: 6px; }
li { display: flex; align-items: center; gap: 6px; }
li.hover { font-weight: 600; }
.swatch { width: 12px; height: 12px; border-radius: 3px; }
@media (prefers-color-scheme: light) { :host { color: #1b1f24; background: #e4e7eb; } ul { background: #ffffffcc; } }
`;

class ToricutViewer extends HTMLElement {
  static observedAttributes = ['src', 'alpha', 'beta', 'disjoint'];

  connectedCallback() {
    if (!this.shadowRoot) {
      const root = this.attachShadow({ mode: 'open' });
      const style = document.createElement('style');
      style.textContent = styles;
      this.view = Object.assign(document.createElement('div'), { className: 'view' });
      this.status = Object.assign(document.createElement('p'), { className: 'status' });
      this.legend = document.createElement('ul');
      this.legend.hidden = true;
      this.status.setAttribute('role', 'status');
      root.append(style, this.view, this.status, this.legend);
    }
    if (!this.viewer) {
      this.viewer = createViewer(this.view);
      this.viewer.on('hover', (label) => {
        for (const li of this.legend.children) li.classList.toggle('hover', Number(li.dataset.label) === label);
      });
    }
    this.schedule();
  }

  disconnectedCallback() {
    if (this.viewer) this.viewer.dispose();
    this.viewer = null;
  }

  attributeChangedCallback() {
    if (this.viewer) this.schedule();
  }

  /** The current result (null until decomposed). */
  get result() { return this.current || null; }

  schedule() {
    clearTimeout(this.timer);
    this.timer = setTimeout(() => this.run(), 0); // several attribute changes, one run
  }

  say(text, kind = 'info') {
    this.status.textContent = text;
    this.status.dataset.kind = kind;
  }

  fail(code, message) {
    this.say(message, 'error');
    this.legend.hidden = true;
    this.dispatchEvent(new CustomEvent('error', { detail: { code, message } }));
  }

  options() {
    const weight = (name) => {
      if (!this.hasAttribute(name)) return defaultOptions[name];
      const v = Number(this.getAttribute(name));
      return Number.isFinite(v) && v >= 0 && this.getAttribute(name).trim() !== '' ? v : null;
    };
    return { alpha: weight('alpha'), beta: weight('beta'), disjoint: this.hasAttribute('disjoint') };
  }

  async run() {
    const src = this.getAttribute('src');
    const run = (this.runs = (this.runs || 0) + 1);
    const stale = () => run !== this.runs || !this.viewer;
    this.current = null;
    if (!src) { this.say('No src attribute: nothing to show.'); return; }
    const options = this.options();
    for (const name of ['alpha', 'beta']) {
      if (options[name] === null) { this.fail('invalid_argument', `${name}="${this.getAttribute(name)}" is not a number ≥ 0.`); return; }
    }
    const name = decodeURIComponent(new URL(src, location.href).pathname.split('/').pop() || 'mesh');
    this.say(`Opening ${name}…`);
    let input;
    try {
      const response = await fetch(src);
      if (!response.ok) throw new Error(`HTTP ${response.status}`);
      input = await coreInput(new Uint8Array(await response.arrayBuffer()), name);
    } catch (e) {
      if (!stale()) { this.viewer.clearMesh(); this.fail('fetch_failed', `${name} could not be opened: ${e.message}`); }
      return;
    }
    const tc = await core();
    const read = await tc.read(input.coreBytes, input.coreName);
    if (stale()) return;
    if (!read.ok) { this.viewer.clearMesh(); this.fail(read.code, `${name}: ${read.message}`); return; }
    this.viewer.setMesh({ positions: Float32Array.from(read.positions), triangles: Uint32Array.from(read.triangles),
      normals: read.normals || null, uvs: read.uvs || null });
    this.say(`Cutting ${name} into tori…`);
    const result = await tc.decompose(input.coreBytes, input.coreName, options);
    if (stale()) return;
    if (!result.ok) { this.fail(result.code, result.message); return; }
    if (result.mesh) { // refined by the core: its mesh is the one the labels number
      this.viewer.setMesh({ positions: Float32Array.from(result.mesh.positions), triangles: Uint32Array.from(result.mesh.triangles) });
    }
    const parts = this.viewer.setLabels(Int32Array.from(result.labels));
    this.viewer.setLoops('cuts', result.cuts, { closed: result.cutsClosed });
    this.viewer.setLoops('tunnels', result.tunnels);
    this.viewer.setLoopVisible('handles', false);
    this.legend.replaceChildren(...parts.map((p) => {
      const li = document.createElement('li');
      li.dataset.label = String(p.label);
      li.dataset.colour = p.colour;
      const swatch = Object.assign(document.createElement('span'), { className: 'swatch' });
      swatch.style.background = p.colour;
      li.append(swatch, p.label >= 0 ? `Torus ${p.label}` : 'No torus');
      li.addEventListener('mouseenter', () => this.viewer.highlight(p.label));
      li.addEventListener('mouseleave', () => this.viewer.highlight(null));
      return li;
    }));
    this.legend.hidden = false;
    this.say(result.certificate && result.certificate.ok
      ? `genus ${result.genus} → ${result.numParts} tori, verified` : `genus ${result.genus}: not verified`);
    this.current = result;
    this.dispatchEvent(new CustomEvent('decomposed', { detail: result }));
  }
}

if (!customElements.get('toricut-viewer')) customElements.define('toricut-viewer', ToricutViewer);
