#!/usr/bin/env node
// The benchmark (docs/benchmark.md), native CLI and WASM build side by side.
//   node scripts/bench.mjs [--runs N] [--quick] [--cases LIST] [--folder DIR] [--timeout S]
//                          [--bin build/toricut] [--wasm-dir web/wasm] [--no-wasm] [--write-doc] [--merge]
// (`npm run bench` = this script with its defaults.)
//
// The case table comes from `toricut bench --list` (one source of truth, see
// core/cli/bench_cmd.cpp). For every case:
//   native: `toricut bench --cases NAME --runs N --json -` (forked child per
//           case: median stage timings, peak RSS from wait4, timeout);
//   WASM:   a child `node scripts/bench.mjs --wasm-child FILE N` that loads
//           web/wasm/toricut_core.js, runs decompose() N times on the file's
//           bytes (the mesh written by `toricut generate`, or the real file)
//           and reports the timings, the WASM heap size (Module.HEAP8.length)
//           and Node's peak RSS; killed after --timeout seconds.
// Prints the markdown table; --write-doc also puts it into docs/benchmark.md
// (between the bench:table markers), with the machine/load section and the
// SVG plots docs/benchmark-tris.svg and docs/benchmark-genus.svg.
// Results are kept in .cache/bench/latest.json; --merge keeps the rows of cases
// not run this time from it (so a long benchmark can be run group by group).
import { spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');

function parseArgs(argv) {
  const o = { runs: 3, quick: false, cases: null, folder: null, timeout: 1800, bin: null,
              wasmDir: path.join(root, 'web', 'wasm'), wasm: true, writeDoc: false, meshes: null, merge: false };
  for (let i = 0; i < argv.length; ++i) {
    const a = argv[i];
    const next = () => {
      if (i + 1 >= argv.length) throw new Error(`${a} needs a value`);
      return argv[++i];
    };
    if (a === '--runs') o.runs = Number(next());
    else if (a === '--quick') o.quick = true;
    else if (a === '--cases') o.cases = next();
    else if (a === '--folder') o.folder = path.resolve(next());
    else if (a === '--meshes') o.meshes = path.resolve(next());
    else if (a === '--timeout') o.timeout = Number(next());
    else if (a === '--bin') o.bin = path.resolve(next());
    else if (a === '--wasm-dir') o.wasmDir = path.resolve(next());
    else if (a === '--no-wasm') o.wasm = false;
    else if (a === '--write-doc') o.writeDoc = true;
    else if (a === '--merge') o.merge = true;
    else throw new Error(`unknown argument ${a}`);
  }
  if (!(o.runs >= 1) || !(o.timeout > 0)) throw new Error('--runs and --timeout must be positive');
  if (o.quick) o.runs = 1;
  if (!o.bin) {
    o.bin = [process.env.TORICUT_BIN, path.join(root, 'build', 'toricut')].find((b) => b && existsSync(b));
    if (!o.bin) throw new Error('no native CLI: run `npm run build:native` (or pass --bin / TORICUT_BIN)');
  }
  return o;
}

// ---- WASM child: one case, N runs, JSON on stdout --------------------------
async function wasmChild(file, runs, wasmDir) {
  process.env.TORICUT_WASM_DIR = wasmDir;
  const { loadCore } = await import('../tests/node/load.mjs');
  const core = await loadCore(wasmDir);
  const bytes = new Uint8Array(readFileSync(file));
  const out = { runs: [], triangles: 0, genus: 0, certified: true, error: null };
  for (let r = 0; r < runs; ++r) {
    const cpu0 = process.cpuUsage();
    const doc = JSON.parse(core.decompose(bytes, path.basename(file), '{}', () => {}));
    const cpu = process.cpuUsage(cpu0);
    if (!doc.ok && !doc.certificate) {
      out.error = `${doc.code}: ${doc.message}`;
      out.certified = false;
      break;
    }
    out.runs.push({ ...doc.timings, cpu: (cpu.user + cpu.system) / 1000 });
    out.triangles = doc.input ? doc.input.triangles : 0;
    out.genus = doc.genus;
    out.certified = out.certified && Boolean(doc.certificate && doc.certificate.ok);
  }
  out.heapBytes = core.HEAP8 ? core.HEAP8.length : null;
  out.maxRssKb = process.resourceUsage().maxRSS;
  process.stdout.write(JSON.stringify(out) + '\n');
}

// ---- helpers ---------------------------------------------------------------
const median = (v) => {
  if (!v.length) return NaN;
  const s = [...v].sort((a, b) => a - b);
  const n = s.length;
  return n % 2 ? s[(n - 1) / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
};
const stages = ['pre', 'cycles', 'decomp', 'verify', 'total', 'cpu'];
const medians = (runs) => Object.fromEntries(stages.map((k) => [k, median(runs.map((r) => r[k]))]));

function run(cmd, args, timeoutMs) {
  const r = spawnSync(cmd, args, { cwd: root, encoding: 'utf8', maxBuffer: 1 << 30, timeout: timeoutMs,
                                   killSignal: 'SIGKILL' });
  return r;
}

function benchArgs(o) {
  const a = [];
  if (o.folder) a.push('--folder', o.folder);
  if (o.meshes) a.push('--meshes', o.meshes);
  if (o.quick) a.push('--quick');
  else if (o.cases) a.push('--cases', o.cases);
  return a;
}

function listCases(o) {
  const r = run(o.bin, ['bench', '--list', ...benchArgs(o)]);
  if (r.status !== 0) throw new Error(`toricut bench --list failed: ${r.stderr}`);
  return JSON.parse(r.stdout);
}

function nativeCase(o, c) {
  const args = ['bench', '--cases', c.name, '--runs', String(o.runs), '--timeout', String(o.timeout), '--json', '-'];
  if (o.folder) args.push('--folder', o.folder);
  if (o.meshes) args.push('--meshes', o.meshes);
  const r = run(o.bin, args, (o.timeout + 60) * 1000);
  try {
    return JSON.parse(r.stdout).cases[0];
  } catch {
    return { status: 'error', message: (r.stderr || String(r.error || '')).trim().slice(0, 200), certified: false };
  }
}

function meshFile(o, c) {
  if (c.kind === 'file') return existsSync(c.path) ? path.resolve(root, c.path) : null;
  const dir = path.join(root, '.cache', 'bench');
  mkdirSync(dir, { recursive: true });
  const file = path.join(dir, `${c.name}.off`);
  const args = ['generate', c.kind];
  for (const [k, v] of Object.entries(c.params)) args.push(`--${k}`, String(v));
  const r = run(o.bin, [...args, '-o', file]);
  if (r.status !== 0) throw new Error(`toricut ${args.join(' ')} failed: ${r.stderr}`);
  return file;
}

function wasmCase(o, file) {
  const t0 = Date.now();
  const r = run(process.execPath, ['--max-old-space-size=4096', fileURLToPath(import.meta.url), '--wasm-child', file,
                                   String(o.runs), o.wasmDir], o.timeout * 1000);
  if (r.error && r.error.code === 'ETIMEDOUT') return { status: 'timeout', certified: false };
  if (r.signal) return { status: r.signal === 'SIGKILL' && Date.now() - t0 >= o.timeout * 1000 ? 'timeout' : 'error',
                         message: `killed by ${r.signal}`, certified: false };
  try {
    const w = JSON.parse(r.stdout.trim().split('\n').pop());
    return { status: w.error ? 'error' : 'ok', message: w.error, median: medians(w.runs), certified: w.certified,
             heapBytes: w.heapBytes, maxRssKb: w.maxRssKb, triangles: w.triangles, genus: w.genus };
  } catch {
    return { status: 'error', message: (r.stderr || '').trim().split('\n').slice(-1)[0], certified: false };
  }
}

// ---- table -----------------------------------------------------------------
const ms = (x) => (Number.isFinite(x) ? Math.round(x).toLocaleString('en-US') : '');
const brief = (m) => (m ? ` (${m.length > 90 ? `${m.slice(0, 90)}…` : m})` : '');
const mb = (x) => (Number.isFinite(x) ? `${Math.round(x / 1048576)}` : '');

function tableRows(results) {
  const head = '| case | #tri | g | native t_pre | t_cycles | t_decomp | t_total | WASM t_pre | t_cycles | t_decomp | ' +
               't_total | WASM/native wall (CPU) | CPU ms native / WASM | native RSS MB | WASM heap MB (node RSS) | certified | paper (Table 1) |';
  const sep = '|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---|';
  const rows = results.map(({ c, n, w }) => {
    const cells = [c.name, (n.triangles || c.expectedTriangles || '').toLocaleString('en-US'), n.genus ?? c.expectedGenus];
    if (n.status === 'ok') cells.push(...['pre', 'cycles', 'decomp', 'total'].map((k) => ms(n.median[k])));
    else cells.push(n.status + brief(n.message), '', '', '');
    const cpuN = n.status === 'ok' ? n.median.cpu : NaN;
    if (!w) cells.push('not run', '', '', '', '');
    else if (w.status === 'ok') {
      cells.push(...['pre', 'cycles', 'decomp', 'total'].map((k) => ms(w.median[k])));
      cells.push(n.status === 'ok' ? `${(w.median.total / n.median.total).toFixed(2)}× ` +
                 `(${Number.isFinite(cpuN) && cpuN > 0 ? (w.median.cpu / cpuN).toFixed(2) + '×' : '?'})` : '');
    } else cells.push(w.status + brief(w.message), '', '', '', '');
    cells.push(`${ms(cpuN)} / ${w && w.status === 'ok' ? ms(w.median.cpu) : ''}`);
    cells.push(n.peakRssKb ? String(Math.round(n.peakRssKb / 1024)) : '');
    cells.push(w && w.status === 'ok' ? `${mb(w.heapBytes)} (${Math.round(w.maxRssKb / 1024)})` : '');
    const nOk = n.status === 'ok' && n.certified;
    const wOk = !w || (w.status === 'ok' && w.certified);
    cells.push(n.status === 'missing' ? 'n/a' : nOk && wOk ? 'yes' : `NO${nOk ? ' (wasm)' : ' (native)'}`);
    cells.push(c.paper || '');
    return `| ${cells.join(' | ')} |`;
  });
  return [head, sep, ...rows].join('\n');
}

// ---- SVG plots (log-log polylines, written by hand) ------------------------
function svgPlot({ title, xLabel, series, xKey }) {
  const W = 640, H = 400, L = 70, R = 150, T = 40, B = 50;
  const pts = series.flatMap((s) => s.points);
  if (!pts.length) return null;
  const lx = (v) => Math.log10(v);
  const xs = pts.map((p) => lx(p.x)), ys = pts.map((p) => lx(p.y));
  let [x0, x1] = [Math.min(...xs), Math.max(...xs)];
  let [y0, y1] = [Math.floor(Math.min(...ys)), Math.ceil(Math.max(...ys))];
  if (x1 - x0 < 1e-9) { x0 -= 0.5; x1 += 0.5; }
  x0 -= 0.05 * (x1 - x0); x1 += 0.05 * (x1 - x0);
  if (y1 === y0) y1 = y0 + 1;
  const X = (v) => L + ((lx(v) - x0) / (x1 - x0)) * (W - L - R);
  const Y = (v) => H - B - ((lx(v) - y0) / (y1 - y0)) * (H - T - B);
  const out = [`<svg xmlns="http://www.w3.org/2000/svg" width="${W}" height="${H}" viewBox="0 0 ${W} ${H}" ` +
               `font-family="sans-serif" font-size="12">`,
               `<rect width="${W}" height="${H}" fill="white"/>`,
               `<text x="${W / 2 - R / 2}" y="22" text-anchor="middle" font-size="14">${title}</text>`,
               `<line x1="${L}" y1="${H - B}" x2="${W - R}" y2="${H - B}" stroke="black"/>`,
               `<line x1="${L}" y1="${T}" x2="${L}" y2="${H - B}" stroke="black"/>`,
               `<text x="${(L + W - R) / 2}" y="${H - 12}" text-anchor="middle">${xLabel} (log scale)</text>`,
               `<text transform="translate(16 ${(T + H - B) / 2}) rotate(-90)" text-anchor="middle">t_total, ms (log scale)</text>`];
  for (let e = y0; e <= y1; ++e) {
    const y = Y(10 ** e);
    out.push(`<line x1="${L - 4}" y1="${y}" x2="${W - R}" y2="${y}" stroke="#ddd"/>`,
             `<text x="${L - 8}" y="${y + 4}" text-anchor="end">${(10 ** e).toLocaleString('en-US')}</text>`);
  }
  const xTicks = [...new Set(pts.map((p) => p.x))].sort((a, b) => a - b);
  for (const v of xTicks) {
    const x = X(v);
    const label = xKey === 'tris' ? `${Math.round(v / 1000)}k` : String(v);
    out.push(`<line x1="${x}" y1="${H - B}" x2="${x}" y2="${H - B + 4}" stroke="black"/>`,
             `<text x="${x}" y="${H - B + 18}" text-anchor="middle">${label}</text>`);
  }
  series.forEach((s, i) => {
    if (!s.points.length) return;
    const d = s.points.map((p) => `${X(p.x).toFixed(1)},${Y(p.y).toFixed(1)}`).join(' ');
    out.push(`<polyline fill="none" stroke="${s.color}" stroke-width="2"${s.dash ? ' stroke-dasharray="6 4"' : ''} points="${d}"/>`);
    for (const p of s.points) out.push(`<circle cx="${X(p.x).toFixed(1)}" cy="${Y(p.y).toFixed(1)}" r="3" fill="${s.color}"/>`);
    out.push(`<line x1="${W - R + 12}" y1="${T + 10 + 20 * i}" x2="${W - R + 36}" y2="${T + 10 + 20 * i}" stroke="${s.color}" ` +
             `stroke-width="2"${s.dash ? ' stroke-dasharray="6 4"' : ''}/>`,
             `<text x="${W - R + 42}" y="${T + 14 + 20 * i}">${s.label}</text>`);
  });
  out.push('</svg>');
  return out.join('\n') + '\n';
}

// A reference line of the given slope through the first point (log-log).
function reference(points, slope) {
  if (points.length < 2) return [];
  const p0 = points[0];
  return points.map((p) => ({ x: p.x, y: p0.y * (p.x / p0.x) ** slope }));
}

function plots(results) {
  const pick = (group, key, side) => results
    .filter(({ c, n, w }) => c.group === group && (side === 'n' ? n.status === 'ok' : w && w.status === 'ok'))
    .map(({ c, n, w }) => ({ x: key === 'tris' ? (n.triangles || c.expectedTriangles) : (n.genus || c.expectedGenus),
                             y: (side === 'n' ? n : w).median.total }))
    .sort((a, b) => a.x - b.x);
  const tn = pick('tris', 'tris', 'n'), tw = pick('tris', 'tris', 'w');
  const gn = pick('genus', 'genus', 'n'), gw = pick('genus', 'genus', 'w');
  return {
    tris: svgPlot({ title: 'Time vs #triangles (8-hole plate, genus 8)', xLabel: '#triangles', xKey: 'tris',
                    series: [{ label: 'native', color: '#1f77b4', points: tn }, { label: 'WASM', color: '#d62728', points: tw },
                             { label: 'linear', color: '#888', dash: true, points: reference(tn, 1) }] }),
    genus: svgPlot({ title: 'Time vs genus (grid plates, ~200k triangles)', xLabel: 'genus', xKey: 'genus',
                     series: [{ label: 'native', color: '#1f77b4', points: gn }, { label: 'WASM', color: '#d62728', points: gw },
                              { label: 'linear', color: '#888', dash: true, points: reference(gn, 1) }] }),
  };
}

function machine() {
  const cpu = os.cpus();
  let loadNote = '';
  try { loadNote = readFileSync('/proc/loadavg', 'utf8').trim(); } catch { loadNote = os.loadavg().join(' '); }
  return { cpu: `${cpu.length} × ${cpu[0] ? cpu[0].model : 'unknown'}`, memGb: (os.totalmem() / 2 ** 30).toFixed(1),
           os: `${os.type()} ${os.release()}`, node: process.version, loadavg: loadNote };
}

function replaceBetween(text, tag, body) {
  const open = `<!-- bench:${tag} -->`, close = `<!-- /bench:${tag} -->`;
  const i = text.indexOf(open), j = text.indexOf(close);
  if (i < 0 || j < i) return `${text}\n${open}\n${body}\n${close}\n`;
  return `${text.slice(0, i + open.length)}\n${body}\n${text.slice(j)}`;
}

async function main() {
  const argv = process.argv.slice(2);
  if (argv[0] === '--wasm-child') return wasmChild(argv[1], Number(argv[2]), argv[3]);
  const o = parseArgs(argv);
  if (o.wasm && !existsSync(path.join(o.wasmDir, 'toricut_core.js'))) {
    console.error(`no WASM module in ${o.wasmDir}: run \`npm run build:wasm\` (or pass --no-wasm)`);
    process.exit(2);
  }
  const cases = listCases(o);
  const loadBefore = machine().loadavg;
  const started = new Date();
  const results = [];
  console.log(tableRows([]));
  for (const c of cases) {
    const n = nativeCase(o, c);
    let w = null;
    if (o.wasm && n.status === 'timeout') w = { status: 'skipped (native timed out)', certified: false };
    else if (o.wasm && n.status !== 'missing') {
      const file = meshFile(o, c);
      w = file ? wasmCase(o, file) : { status: 'missing', certified: false };
    }
    results.push({ c, n, w });
    console.log(tableRows([{ c, n, w }]).split('\n').pop());
  }
  // The CI smoke run (--quick) keeps its own file, so it never replaces a full run's results.
  const latest = path.join(root, '.cache', 'bench', o.quick ? 'quick.json' : 'latest.json');
  let runsInfo = [];
  if (o.merge && existsSync(latest)) {
    const prev = JSON.parse(readFileSync(latest, 'utf8'));
    const fresh = new Set(results.map(({ c }) => c.name));
    const kept = prev.results.filter(({ c }) => !fresh.has(c.name));
    results.unshift(...kept);
    const order = ['quick', 'table1', 'tris', 'genus', 'big', 'real', 'folder'];
    const rank = ({ c }) => order.indexOf(c.group);
    results.sort((a, b) => rank(a) - rank(b));  // stable: table order within a group
    runsInfo = prev.info.history || [prev.info];
  }
  const m = machine();
  const info = { started: started.toISOString(), finished: new Date().toISOString(), runs: o.runs, timeout: o.timeout,
                 machine: m, loadBefore, loadAfter: m.loadavg, bin: o.bin, wasmDir: o.wasmDir };
  mkdirSync(path.join(root, '.cache', 'bench'), { recursive: true });
  info.history = [...runsInfo.map(({ history, ...rest }) => rest), { ...info, cases: cases.map((c) => c.name) }];
  writeFileSync(latest, JSON.stringify({ info, results }, null, 1));
  if (o.writeDoc) {
    const p = plots(results);
    if (p.tris) writeFileSync(path.join(root, 'docs', 'benchmark-tris.svg'), p.tris);
    if (p.genus) writeFileSync(path.join(root, 'docs', 'benchmark-genus.svg'), p.genus);
    const docPath = path.join(root, 'docs', 'benchmark.md');
    let doc = existsSync(docPath) ? readFileSync(docPath, 'utf8') : '# Benchmark\n';
    doc = replaceBetween(doc, 'table', tableRows(results));
    doc = replaceBetween(doc, 'machine',
      `- machine: ${m.cpu}, ${m.memGb} GB RAM, ${m.os}, Node ${m.node}\n` +
      `- native CLI \`${path.relative(root, o.bin)}\` (built ${statSync(o.bin).mtime.toISOString()}), WASM module ` +
      `\`${path.relative(root, o.wasmDir)}/toricut_core.wasm\`` +
      (o.wasm ? ` (built ${statSync(path.join(o.wasmDir, 'toricut_core.wasm')).mtime.toISOString()})` : '') + '\n' +
      info.history.map((h) => `- run ${h.started} → ${h.finished}: ${h.runs} run(s) per case (median), timeout ` +
        `${h.timeout} s per case; load average (1/5/15 min, running/total, last pid) before \`${h.loadBefore}\`, ` +
        `after \`${h.loadAfter}\`; cases: ${(h.cases || []).join(', ')}`).join('\n'));
    writeFileSync(docPath, doc);
  }
  const bad = results.filter(({ n, w }) => n.status !== 'missing' &&
                             !(n.status === 'ok' && n.certified && (!w || (w.status === 'ok' && w.certified))));
  if (bad.length) {
    console.error(`not certified / failed: ${bad.map(({ c }) => c.name).join(', ')}`);
    process.exitCode = 1;
  }
}

main().catch((e) => {
  console.error(`bench: ${e.message}`);
  process.exit(2);
});
