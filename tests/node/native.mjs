// Helpers for the Node tests: the native CLI (build/toricut, or
// $TORICUT_BUILD_DIR/toricut), the libcgal-demo meshes, and whether the native
// build defines toricut::decomposeJson.
import { spawnSync } from 'node:child_process';
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { repoRoot } from './load.mjs';

export const buildDir = path.resolve(repoRoot, process.env.TORICUT_BUILD_DIR || 'build');
export const cliPath = path.join(buildDir, 'toricut');
export const cgalMeshes = process.env.TORICUT_CGAL_MESHES
  ? path.resolve(process.env.TORICUT_CGAL_MESHES)
  : path.join(repoRoot, '.cache', 'cgal', 'data', 'meshes');

// Runs the CLI; stdout as a string (UTF-8), never throws on a non-zero exit.
export function runCli(args, { timeoutMs = 600_000 } = {}) {
  const result = spawnSync(cliPath, args, { encoding: 'utf8', maxBuffer: 1 << 30, timeout: timeoutMs });
  if (result.error) throw new Error(`cannot run ${cliPath} ${args.join(' ')}: ${result.error.message}`);
  return { status: result.status, stdout: result.stdout, stderr: result.stderr };
}

// Like runCli, but a non-zero exit is an error naming the command.
export function runCliOk(args, options) {
  const result = runCli(args, options);
  if (result.status !== 0) {
    throw new Error(`${cliPath} ${args.join(' ')} exited ${result.status}: ${result.stderr.trim()}`);
  }
  return result;
}

export function requireCli() {
  if (!existsSync(cliPath)) {
    throw new Error(`native CLI ${cliPath} is missing: run \`npm run build:native\` (or scripts/test.sh) first`);
  }
}

// Does the native build define toricut::decomposeJson? Read from the static
// libraries' symbol tables (nm), independent of how the WASM build decided.
export function nativeDefinesDecomposeJson() {
  if (!existsSync(buildDir)) return false;
  const archives = readdirSync(buildDir).filter((f) => /^libtc_.*\.a$/.test(f)).map((f) => path.join(buildDir, f));
  if (archives.length === 0) return false;
  const result = spawnSync('nm', ['--defined-only', '-C', ...archives], { encoding: 'utf8', maxBuffer: 1 << 28 });
  if (result.error || result.status !== 0) {
    throw new Error(`nm failed on ${archives.join(' ')}: ${result.error ? result.error.message : result.stderr}`);
  }
  return /\bT toricut::decomposeJson\(/.test(result.stdout);
}

// Does core/api define toricut::decomposeJson in its sources? (The same test
// wasm/CMakeLists.txt uses to decide whether to export decompose().)
export function sourceDefinesDecomposeJson() {
  const dir = path.join(repoRoot, 'core', 'api');
  return readdirSync(dir)
    .filter((f) => f.endsWith('.cpp'))
    .some((f) => /std::string\s+(toricut::)?decomposeJson\s*\(/.test(readFileSync(path.join(dir, f), 'utf8')));
}
