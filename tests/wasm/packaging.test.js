// The package as a user gets it: `npm pack`, the tarball's file list, an
// offline `npm install` of the tarball into a fresh project outside the
// repository, then that install used from Node ESM, from TypeScript (tsc on
// the declarations through "exports"), from a Vite-built page in Chromium,
// and dist/ itself from a static server in Chromium (no bundler).
// Needs dist/ built (`node scripts/build-wasm.mjs`; `npm test` does it) and
// Debian's Chromium (/usr/bin/chromium).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFile } from 'node:child_process';
import { existsSync } from 'node:fs';
import { cp, mkdir, mkdtemp, readdir, readFile, rm, stat, writeFile } from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchChromium, serveStatic, watchPage } from '../browser/chromium.js';

const root = fileURLToPath(new URL('../..', import.meta.url));
const dist = path.join(root, 'dist');
const consumerSources = fileURLToPath(new URL('./vite-consumer/', import.meta.url));
const viteBin = path.join(root, 'node_modules', 'vite', 'bin', 'vite.js');
const tscBin = path.join(root, 'node_modules', 'typescript', 'bin', 'tsc');

const timings = [];
async function timed(label, work) {
  const start = performance.now();
  try {
    return await work();
  } finally {
    timings.push(`${label} ${((performance.now() - start) / 1000).toFixed(2)} s`);
  }
}

/** Runs a command; rejects with its output when it fails. */
function run(command, args, { cwd, env, timeout = 30_000 } = {}) {
  return new Promise((resolve, reject) => {
    execFile(command, args, { cwd, env: { ...process.env, ...env }, timeout, maxBuffer: 64 << 20 }, (error, stdout, stderr) => {
      if (error) {
        const why = error.killed ? `killed after ${timeout} ms` : `exit ${error.code ?? error.signal}`;
        reject(new Error(`\`${command} ${args.join(' ')}\` failed (${why}) in ${cwd}\n${stdout}\n${stderr}`));
      } else resolve({ stdout, stderr });
    });
  });
}

const npmEnv = {
  npm_config_audit: 'false',
  npm_config_fund: 'false',
  npm_config_update_notifier: 'false',
  npm_config_loglevel: 'error',
};

// The JS files of the package (and the quatkit_*.wasm) must be loadable from
// the tarball alone: every relative import / new URL(…, import.meta.url).
function relativeReferences(source) {
  const found = new Set();
  const patterns = [
    /\bfrom\s*['"](\.{1,2}\/[^'"]+)['"]/g,
    /\bimport\s*\(\s*['"](\.{1,2}\/[^'"]+)['"]\s*\)/g,
    /\bimport\s*['"](\.{1,2}\/[^'"]+)['"]/g,
    /\bnew URL\(\s*['"]([^'":]+)['"]\s*,\s*import\.meta\.url/g,
  ];
  for (const pattern of patterns) for (const match of source.matchAll(pattern)) found.add(match[1]);
  return [...found];
}

let work; // temporary folder: the tarball, the consumer project
let project; // the consumer project with quatkit installed from the tarball
let tarball;
let packedFiles;
let nodeResult; // what Node computed with the installed package
let browserPromise;
const servers = [];

before(async () => {
  if (!existsSync(path.join(dist, 'index.js')) || !existsSync(path.join(dist, 'quatkit.d.ts'))) {
    throw new Error('dist/ is not built: run `node scripts/build-wasm.mjs` first (`npm test` builds it before the suites)');
  }
  // Chromium starts while npm works; its failure is reported by the browser tests.
  browserPromise = timed('chromium launch (beside npm)', () => launchChromium());
  browserPromise.catch(() => {});

  work = await mkdtemp(path.join(os.tmpdir(), 'quatkit-packaging-'));
  project = path.join(work, 'consumer');
  await mkdir(project);

  const packed = await timed('npm pack', () =>
    run('npm', ['pack', '--json', '--pack-destination', work], { cwd: root, env: npmEnv }),
  );
  const [info] = JSON.parse(packed.stdout);
  tarball = path.join(work, info.filename);
  packedFiles = info.files.map((f) => f.path).sort();

  await writeFile(
    path.join(project, 'package.json'),
    JSON.stringify({ name: 'quatkit-consumer', version: '1.0.0', private: true, type: 'module' }, null, 2),
  );
  // No network: the package has no runtime dependencies.
  await timed('npm install <tarball> (offline)', () =>
    run('npm', ['install', '--offline', '--no-package-lock', tarball], { cwd: project, env: npmEnv }),
  );
});

after(async () => {
  const browser = await browserPromise?.catch(() => null);
  await browser?.close();
  await Promise.all(servers.map((s) => s.close()));
  if (work) await rm(work, { recursive: true, force: true, maxRetries: 3 });
  if (timings.length > 0) console.log(`# packaging timings: ${timings.join(', ')}`);
});

test('the tarball holds only dist/ files, package.json, README.md and LICENSE', async () => {
  const extra = packedFiles.filter((f) => !f.startsWith('dist/') && !['package.json', 'README.md', 'LICENSE'].includes(f));
  assert.deepEqual(extra, [], `files outside dist/ in the tarball: ${extra.join(', ')}`);
  const sources = packedFiles.filter((f) => /\.(cpp|hpp|h|cmake|txt|o|a)$|(^|\/)(tests?|build|wasm|core|src)\//.test(f));
  assert.deepEqual(sources, [], 'no sources, tests or build products');
  for (const f of ['package.json', 'README.md', 'LICENSE', 'dist/index.js', 'dist/quatkit.d.ts']) {
    assert.ok(packedFiles.includes(f), `${f} is in the tarball`);
  }
  for (const flavour of ['simd', 'scalar']) {
    for (const ext of ['mjs', 'wasm']) assert.ok(packedFiles.includes(`dist/quatkit_${flavour}.${ext}`), `dist/quatkit_${flavour}.${ext}`);
  }
  // Every file the package points at is in it.
  const installed = path.join(project, 'node_modules', 'quatkit');
  const manifest = JSON.parse(await readFile(path.join(installed, 'package.json'), 'utf8'));
  const targets = [manifest.main, manifest.types, ...Object.values(manifest.exports['.'] ?? {})].filter(Boolean);
  for (const target of targets) assert.ok(packedFiles.includes(path.posix.normalize(target)), `${target} (package.json) is in the tarball`);
  assert.equal(manifest.type, 'module');
  assert.equal(manifest.sideEffects, false);
  assert.deepEqual(manifest.dependencies ?? {}, {}, 'no runtime dependencies');
  // …and every file the shipped modules load.
  for (const file of packedFiles.filter((f) => /\.m?js$/.test(f))) {
    const source = await readFile(path.join(installed, file), 'utf8');
    for (const ref of relativeReferences(source)) {
      const target = path.posix.join(path.posix.dirname(file), ref);
      assert.ok(packedFiles.includes(target), `${file} loads ${ref}, which is not in the tarball`);
    }
  }
  // The installed copy is the tarball's list.
  const installedFiles = (await readdir(path.join(installed, 'dist'))).map((f) => `dist/${f}`).sort();
  assert.deepEqual(installedFiles, packedFiles.filter((f) => f.startsWith('dist/')));
  const { size } = await stat(tarball);
  console.log(`# tarball ${path.basename(tarball)}: ${packedFiles.length} files, ${(size / 1024).toFixed(1)} KiB`);
});

test('Node ESM: `import { createQuatkit } from "quatkit"` from the installed tarball', async () => {
  const script = `
import { createQuatkit, QuatkitError, simdSupported } from 'quatkit';
import createDefault from 'quatkit';
const qk = await createQuatkit();
const q = qk.fromAxisAngle([0, 0, 1], Math.PI / 2);
const scalar = await createQuatkit({ simd: false });
let code;
try { qk.normalize({ w: 0, x: 0, y: 0, z: 0 }); } catch (e) { code = e instanceof QuatkitError ? e.code : String(e); }
console.log(JSON.stringify({
  resolved: typeof import.meta.resolve === 'function' ? import.meta.resolve('quatkit') : null,
  sameDefault: createDefault === createQuatkit, simdSupported, build: qk.build,
  q: qk.toArray(q, 'wxyz'), v: qk.rotate(q, [1, 0, 0]),
  scalarBuild: scalar.build, scalarQ: scalar.toArray(scalar.fromAxisAngle([0, 0, 1], Math.PI / 2), 'wxyz'),
  code, text: qk.format(q, 'sheet', 6),
}));
`;
  await writeFile(path.join(project, 'node-check.mjs'), script);
  // NODE_PATH and NODE_OPTIONS from the test runner must not help it resolve.
  const { stdout } = await timed('node ESM check', () =>
    run(process.execPath, ['node-check.mjs'], { cwd: project, env: { NODE_PATH: '', NODE_OPTIONS: '' } }),
  );
  nodeResult = JSON.parse(stdout);
  const r = nodeResult;
  if (r.resolved !== null) {
    assert.equal(fileURLToPath(r.resolved), path.join(project, 'node_modules', 'quatkit', 'dist', 'index.js'));
  }
  assert.equal(r.sameDefault, true);
  assert.equal(r.simdSupported, true, 'Node ≥ 18 runs WebAssembly SIMD');
  assert.equal(r.build, 'simd');
  assert.equal(r.scalarBuild, 'scalar');
  // 90° about +z: [cos 45°, (0, 0, sin 45°)], and it takes x to y.
  const [w, x, y, z] = r.q;
  assert.ok(Math.abs(w - Math.SQRT1_2) <= 2e-16 && x === 0 && y === 0 && Math.abs(z - Math.SQRT1_2) <= 2e-16, `q = ${r.q}`);
  assert.ok(Math.abs(r.v.x) < 1e-15 && Math.abs(r.v.y - 1) < 1e-15 && Math.abs(r.v.z) < 1e-15, `v = ${JSON.stringify(r.v)}`);
  assert.deepEqual(r.scalarQ, r.q, 'the scalar build agrees');
  assert.equal(r.code, 'zero_norm');
  assert.equal(r.text, '[0.707107, (0, 0, 0.707107)]');
});

test('TypeScript: the declarations resolve through "exports" (tsc --noEmit, strict)', async () => {
  await writeFile(
    path.join(project, 'tsconfig.json'),
    JSON.stringify(
      {
        compilerOptions: { target: 'es2022', module: 'nodenext', moduleResolution: 'nodenext', strict: true, noEmit: true, skipLibCheck: false, types: [] },
        files: ['types-check.ts'],
      },
      null,
      2,
    ),
  );
  await writeFile(
    path.join(project, 'types-check.ts'),
    `import { createQuatkit, QuatkitError, simdSupported, type Quat, type Quatkit } from 'quatkit';
import createDefault from 'quatkit';

const qk: Quatkit = await createQuatkit();
const q: Quat = qk.fromAxisAngle([0, 0, 1], Math.PI / 2);
const x: number = qk.rotate(q, { x: 1, y: 0, z: 0 }).x;
const build: 'simd' | 'scalar' = qk.build;
const same: typeof createQuatkit = createDefault;
const flag: boolean = simdSupported;
const isError = (e: unknown): boolean => e instanceof QuatkitError && typeof e.code === 'string';
// The declarations are real types, not \`any\`:
// @ts-expect-error a quaternion is not an array
qk.multiply([1, 0, 0, 0], q);
// @ts-expect-error rotate returns a Vec3, it has no w
qk.rotate(q, [1, 0, 0]).w;
// @ts-expect-error the order is 'wxyz' or 'xyzw'
qk.toArray(q, 'zyxw');
export { x, build, same, flag, isError };
`,
  );
  const result = await timed('tsc --noEmit', () =>
    run(process.execPath, [tscBin, '-p', 'tsconfig.json'], { cwd: project }).catch((e) => e),
  );
  assert.ok(!(result instanceof Error), result.message);
});

test('Vite: a consumer page built by `vite build` loads the SIMD .wasm in Chromium', async () => {
  for (const file of await readdir(consumerSources)) await cp(path.join(consumerSources, file), path.join(project, file));
  await timed('vite build', () => run(process.execPath, [viteBin, 'build'], { cwd: project, timeout: 45_000 }));
  const site = path.join(project, 'site');
  const assets = await readdir(path.join(site, 'assets'));
  const wasmAssets = assets.filter((f) => f.endsWith('.wasm'));
  assert.ok(wasmAssets.some((f) => f.startsWith('quatkit_simd')), `a quatkit_simd*.wasm asset in ${assets.join(', ')}`);
  // Not embedded: no JS chunk carries the module as base64.
  for (const f of assets.filter((a) => a.endsWith('.js'))) {
    const source = await readFile(path.join(site, 'assets', f), 'utf8');
    assert.ok(!source.includes('data:application/wasm') && !source.includes('AGFzbQ'), `${f} embeds no wasm`);
  }

  const server = await serveStatic(site);
  servers.push(server);
  const browser = await browserPromise;
  const page = await browser.newPage();
  const seen = watchPage(page);
  const result = await timed('vite page in chromium', async () => {
    await page.goto(`${server.url}/`);
    await page.waitForSelector('#out:not([data-status="loading"])', { timeout: 15_000 });
    return { status: await page.getAttribute('#out', 'data-status'), text: await page.textContent('#out') };
  });
  await page.close();
  assert.equal(result.status, 'done', result.text);
  const r = JSON.parse(result.text);
  assert.equal(r.build, 'simd', 'Chromium runs the SIMD build');
  if (nodeResult) {
    assert.deepEqual(r.q, nodeResult.q, 'the same bits as in Node');
    assert.deepEqual(r.v, nodeResult.v);
  }
  assert.ok(Math.abs(r.q[0] - Math.SQRT1_2) <= 2e-16 && Math.abs(r.q[3] - Math.SQRT1_2) <= 2e-16, `q = ${r.q}`);
  assert.deepEqual(seen.errors, [], 'no console errors');
  assert.deepEqual(seen.failed, [], 'no failed requests');
  assert.deepEqual(seen.responses.filter((x) => x.status >= 400), [], 'no HTTP errors');
  const wasm = seen.responses.filter((x) => new URL(x.url).pathname.endsWith('.wasm'));
  assert.equal(wasm.length, 1, `one .wasm fetched: ${wasm.map((x) => x.url).join(', ')}`);
  assert.match(new URL(wasm[0].url).pathname, /^\/assets\/quatkit_simd[^/]*\.wasm$/);
  assert.equal(wasm[0].contentType, 'application/wasm');
});

test('no bundler: dist/ from a static server, `import { createQuatkit } from "./index.js"` in Chromium', async () => {
  const html = `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><link rel="icon" href="data:,"><title>quatkit from dist/</title></head>
<body><pre id="out" data-status="loading">loading…</pre>
<script type="module">
import { createQuatkit, simdSupported } from './index.js';
const out = document.querySelector('#out');
try {
  const qk = await createQuatkit();
  const scalar = await createQuatkit({ simd: false });
  const q = qk.fromAxisAngle([0, 0, 1], Math.PI / 2);
  const s = scalar.fromAxisAngle([0, 0, 1], Math.PI / 2);
  out.textContent = JSON.stringify({ simdSupported, build: qk.build, q: qk.toArray(q, 'wxyz'), v: qk.rotate(q, [1, 0, 0]),
    scalarBuild: scalar.build, scalarQ: scalar.toArray(s, 'wxyz'), text: qk.format(q, 'sheet', 6) });
  out.dataset.status = 'done';
} catch (error) {
  out.textContent = String(error?.stack ?? error);
  out.dataset.status = 'error';
  console.error(error);
}
</script></body></html>
`;
  const server = await serveStatic(dist, { files: { '/quatkit-page.html': html } });
  servers.push(server);
  const browser = await browserPromise;
  const page = await browser.newPage();
  const seen = watchPage(page);
  const result = await timed('dist/ page in chromium', async () => {
    await page.goto(`${server.url}/quatkit-page.html`);
    await page.waitForSelector('#out:not([data-status="loading"])', { timeout: 15_000 });
    return { status: await page.getAttribute('#out', 'data-status'), text: await page.textContent('#out') };
  });
  await page.close();
  assert.equal(result.status, 'done', result.text);
  const r = JSON.parse(result.text);
  assert.equal(r.simdSupported, true);
  assert.equal(r.build, 'simd');
  assert.equal(r.scalarBuild, 'scalar');
  assert.deepEqual(r.scalarQ, r.q, 'the scalar build agrees');
  if (nodeResult) assert.deepEqual(r.q, nodeResult.q, 'the same bits as in Node');
  assert.equal(r.text, '[0.707107, (0, 0, 0.707107)]');
  assert.deepEqual(seen.errors, [], 'no console errors');
  assert.deepEqual(seen.failed, [], 'no failed requests');
  assert.deepEqual(seen.responses.filter((x) => x.status >= 400), [], 'no HTTP errors');
  const wasm = seen.responses.filter((x) => new URL(x.url).pathname.endsWith('.wasm'));
  assert.deepEqual(wasm.map((x) => new URL(x.url).pathname).sort(), ['/quatkit_scalar.wasm', '/quatkit_simd.wasm']);
  assert.ok(wasm.every((x) => x.contentType === 'application/wasm'));
  // Node-only code is never reached in the browser.
  assert.ok(!server.requests.some((p) => p.includes('node:')), server.requests.join(', '));
});
