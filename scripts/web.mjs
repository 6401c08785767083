// The playground (web/): built by Vite into build/web (a static folder with
// relative paths) and served by a small static server.
//
//   node scripts/web.mjs build    build dist/ if needed, then the page (always)
//   node scripts/web.mjs serve    serve build/web as it is
//   node scripts/start.mjs        (npm start) build what is stale, then serve
//
// Used by scripts/start.mjs and tests/web/.
import { existsSync, readdirSync, statSync, mkdirSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { root } from './native.mjs';
import { serveFolder } from './static-server.mjs';

export const webSource = path.join(root, 'web');
export const webOut = path.join(root, 'build', 'web');
const distDir = path.join(root, 'dist');
const stampDir = path.join(root, 'build', 'stamps');

/** Newest modification time (ms) under the given files/folders (0 if none). */
function newest(paths) {
  let t = 0;
  const visit = (p) => {
    if (!existsSync(p)) return;
    const s = statSync(p);
    if (s.isDirectory()) for (const e of readdirSync(p)) visit(path.join(p, e));
    else t = Math.max(t, s.mtimeMs);
  };
  paths.forEach(visit);
  return t;
}

const mtime = (p) => (existsSync(p) ? statSync(p).mtimeMs : -Infinity);
const stamp = (name) => {
  mkdirSync(stampDir, { recursive: true });
  writeFileSync(path.join(stampDir, name), `${new Date().toISOString()}\n`);
};

// ---- dist/: the wasm package the page imports ----
// The package's entries (quatkit, quatkit/rigid, quatkit/motion: the playground imports each) and their modules.
const distOutputs = [
  'index.js', 'create.js', 'index.cjs', 'quatkit.d.ts', 'rigid.js', 'rigid.d.ts', 'motion.js', 'motion.d.ts',
  ...['quatkit', 'quatkit_rigid', 'quatkit_motion'].flatMap((m) => ['simd', 'scalar'].flatMap((f) => [`${m}_${f}.mjs`, `${m}_${f}.wasm`])),
].map(
  (f) => path.join(distDir, f),
);
const distInputs = ['wasm', 'core/include', 'CMakeLists.txt'].map((p) => path.join(root, p));

/** True when a file of dist/ is missing. */
export const distIsMissing = () => distOutputs.some((f) => !existsSync(f));

/** True when dist/ is missing a file or older than the wasm/core sources. */
export function distIsStale() {
  if (distIsMissing()) return true;
  const built = Math.max(Math.min(...distOutputs.map(mtime)), mtime(path.join(stampDir, 'dist')));
  return newest(distInputs) > built;
}

/** Builds dist/ with Emscripten (scripts/wasm.mjs) when it is stale. */
export async function ensureDist({ force = false } = {}) {
  if (!force && !distIsStale()) return false;
  const { ensureSystemPackages, wasmPackages } = await import('./system-packages.mjs');
  ensureSystemPackages(['cmake', 'make', ...wasmPackages], 'the WebAssembly build the playground runs on');
  const { buildWasm } = await import('./wasm.mjs');
  buildWasm();
  stamp('dist');
  return true;
}

// ---- build/web: the page ----
// bench/js: the benchmark page (web/bench.html) bundles it.
const webInputs = () => [webSource, distDir, path.join(root, 'bench', 'js'), path.join(root, 'package.json')];

/** True when build/web is missing or older than web/, dist/, bench/js or package.json. */
export function webIsStale() {
  const out = path.join(webOut, 'index.html');
  if (!existsSync(out)) return true;
  return newest(webInputs()) > Math.max(mtime(out), mtime(path.join(stampDir, 'web')));
}

/** Builds the page with Vite into build/web (when stale, or always with force). Returns the folder. */
export async function buildWeb({ force = false, quiet = false } = {}) {
  if (!force && !webIsStale()) return webOut;
  const { build } = await import('vite');
  if (!quiet) console.log(`[quatkit] building the playground with Vite into ${path.relative(root, webOut)}/`);
  await build({ configFile: path.join(webSource, 'vite.config.js'), logLevel: quiet ? 'error' : 'warn' });
  stamp('web');
  return webOut;
}

// ---- serving ----
/**
 * Serves build/web (or `folder`) on 127.0.0.1: `port` (0 = any free port), or with
 * `tryNext` the first free one from `port` up.  Resolves to { url, port, close() }.
 */
export const serveWeb = ({ folder = webOut, port = 5173, tryNext = true } = {}) => serveFolder(folder, { port, tryNext });

// ---- command line ----
if (import.meta.url === pathToFileURL(process.argv[1] ?? '').href) {
  const command = process.argv[2] ?? 'build';
  if (command === 'build') {
    const { ensureNpmDependencies } = await import('./npm-dependencies.mjs');
    ensureNpmDependencies();
    const { exitOnBuildFailure } = await import('./native.mjs');
    await exitOnBuildFailure(ensureDist);
    await buildWeb({ force: true });
    console.log(`[quatkit] playground built in ${path.relative(root, webOut)}/ (static, relative paths)`);
  } else if (command === 'serve') {
    if (!existsSync(path.join(webOut, 'index.html'))) {
      console.error('[quatkit] build/web is empty: run `node scripts/web.mjs build` (or `npm start`) first');
      process.exit(1);
    }
    const { url } = await serveWeb();
    console.log(`[quatkit] serving ${path.relative(root, webOut)}/ at ${url}  (Ctrl-C to stop)`);
  } else {
    console.error('usage: node scripts/web.mjs build | serve');
    process.exit(2);
  }
}
