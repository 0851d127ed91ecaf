// A tiny static server for the page, on 127.0.0.1 only:
//   /                             -> web/  (index.html for folders)
//   /node_modules/three/build/    -> node_modules/three/build/
//   /node_modules/three/examples/jsm/ -> node_modules/three/examples/jsm/
// Usage: node scripts/serve.mjs [--port N]   (or PORT=N; default 8080; 0 = any free port)
// Tests import { startServer } and get { server, url } back.
import http from 'node:http';
import { createReadStream } from 'node:fs';
import { stat } from 'node:fs/promises';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const repoRoot = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');

const kMimeTypes = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.map': 'application/json; charset=utf-8',
  '.wasm': 'application/wasm',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.jpg': 'image/jpeg',
  '.jpeg': 'image/jpeg',
  '.gif': 'image/gif',
  '.webp': 'image/webp',
  '.ico': 'image/x-icon',
  '.txt': 'text/plain; charset=utf-8',
  '.md': 'text/markdown; charset=utf-8',
  '.obj': 'text/plain; charset=utf-8',
  '.off': 'text/plain; charset=utf-8',
  '.ply': 'application/octet-stream',
  '.stl': 'model/stl',
  '.gltf': 'model/gltf+json',
  '.glb': 'model/gltf-binary',
  '.bin': 'application/octet-stream',
};

// URL prefix -> folder; the longest matching prefix wins.
function mounts(root) {
  return [
    ['/node_modules/three/examples/jsm/', path.join(root, 'node_modules', 'three', 'examples', 'jsm')],
    ['/node_modules/three/build/', path.join(root, 'node_modules', 'three', 'build')],
    ['/', path.join(root, 'web')],
  ];
}

// Maps a request path to a file inside one of the mounted folders, or null.
export function resolvePath(urlPath, root = repoRoot) {
  let decoded;
  try {
    decoded = decodeURIComponent(urlPath);
  } catch {
    return null;
  }
  if (decoded.includes('\0')) return null;
  for (const [prefix, dir] of mounts(root)) {
    if (!decoded.startsWith(prefix)) continue;
    const file = path.resolve(dir, '.' + path.posix.sep + decoded.slice(prefix.length));
    // Refuse anything that escapes the mounted folder (.., encoded slashes).
    if (file !== dir && !file.startsWith(dir + path.sep)) return null;
    return file;
  }
  return null;
}

async function handle(req, res, root) {
  if (req.method !== 'GET' && req.method !== 'HEAD') {
    res.writeHead(405, { Allow: 'GET, HEAD', 'Content-Type': 'text/plain; charset=utf-8' });
    res.end('method not allowed\n');
    return;
  }
  const urlPath = new URL(req.url, 'http://127.0.0.1').pathname;
  let file = resolvePath(urlPath, root);
  let info = null;
  if (file) {
    try {
      info = await stat(file);
      if (info.isDirectory()) {
        if (!urlPath.endsWith('/')) {
          res.writeHead(301, { Location: urlPath + '/' });
          res.end();
          return;
        }
        file = path.join(file, 'index.html');
        info = await stat(file);
      }
    } catch {
      info = null;
    }
  }
  if (!info || !info.isFile()) {
    res.writeHead(404, { 'Content-Type': 'text/plain; charset=utf-8' });
    res.end('not found\n');
    return;
  }
  res.writeHead(200, {
    'Content-Type': kMimeTypes[path.extname(file).toLowerCase()] || 'application/octet-stream',
    'Content-Length': info.size,
    'Cache-Control': 'no-cache',
    'X-Content-Type-Options': 'nosniff',
  });
  if (req.method === 'HEAD') {
    res.end();
    return;
  }
  createReadStream(file)
    .on('error', () => res.destroy())
    .pipe(res);
}

// Starts the server; resolves to { server, url } once it listens.
export function startServer({ port = 8080, host = '127.0.0.1', root = repoRoot } = {}) {
  const server = http.createServer((req, res) => {
    handle(req, res, root).catch(() => {
      if (!res.headersSent) res.writeHead(500);
      res.end();
    });
  });
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(port, host, () => {
      server.off('error', reject);
      const { port: actual } = server.address();
      resolve({ server, url: `http://${host}:${actual}/` });
    });
  });
}

function portFromArgs(argv) {
  const i = argv.indexOf('--port');
  if (i >= 0 && argv[i + 1] !== undefined) return Number(argv[i + 1]);
  if (process.env.PORT) return Number(process.env.PORT);
  return 8080;
}

if (import.meta.url === pathToFileURL(process.argv[1] || '').href) {
  const port = portFromArgs(process.argv.slice(2));
  startServer({ port })
    .then(({ url }) => console.log(`toricut page: ${url}  (Ctrl+C to stop)`))
    .catch((error) => {
      console.error(`cannot serve on 127.0.0.1:${port}: ${error.message}`);
      process.exit(1);
    });
}
