// Small DOM and number helpers shared by the page's modules (page.js, result_panel.js).
export const $ = (id) => document.getElementById(id);

export function el(tag, attrs = {}, ...children) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') node.className = v;
    else if (k === 'dataset') Object.assign(node.dataset, v);
    else if (k.startsWith('on')) node.addEventListener(k.slice(2), v);
    else node.setAttribute(k, v);
  }
  for (const c of children) if (c !== null && c !== undefined) node.append(c);
  return node;
}

/** A number for people: digit groups, a few significant digits, never an exponent ("1,580", "0.0123"). */
export function formatNumber(x, digits = 4) {
  if (!Number.isFinite(x)) return String(x);
  if (Number.isInteger(x)) return x.toLocaleString('en');
  return x.toLocaleString('en', { maximumSignificantDigits: digits });
}
export const fmt = (x) => (typeof x === 'number' ? formatNumber(x) : String(x));

export function formatSeconds(ms) {
  // The core reports milliseconds (core/decompose/decompose.h DecomposeTimings).
  if (typeof ms !== 'number') return '–';
  return ms >= 1000 ? (ms / 1000).toFixed(2) + ' s' : Math.round(ms) + ' ms';
}
