// The package as a user gets it: `npm pack`, the tarball's file list (the
// LICENSE and every file the README links to included), an offline
// `npm install` of the tarball into a fresh project outside the repository,
// then that install used from Node ESM (ready on import, and the loader
// alone), from CommonJS (require), from TypeScript (tsc on the declarations
// through "exports"), from a Vite-built page in Chromium, and dist/ itself
// from a static server in Chromium (no bundler); an uncaught error's stack;
// and a git install, which must stop with the way that works.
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

/** The relative link targets of a Markdown text ([text](target)), without their #anchors. */
function markdownLinks(text) {
  return [...text.matchAll(/\]\(([^)\s]+)\)/g)]
    .map((m) => m[1])
    .filter((target) => !/^([a-z]+:|#)/i.test(target))
    .map((target) => decodeURI(target.split('#')[0]));
}

test('the tarball holds dist/, package.json, README.md, LICENSE and the files the README links to', async () => {
  const readme = await readFile(path.join(root, 'README.md'), 'utf8');
  const linked = markdownLinks(readme).map((target) => path.posix.normalize(target));
  const allowed = new Set(['package.json', 'README.md', 'LICENSE', ...linked]);
  const extra = packedFiles.filter((f) => !f.startsWith('dist/') && !allowed.has(f));
  assert.deepEqual(extra, [], `files outside dist/ in the tarball: ${extra.join(', ')}`);
  const sources = packedFiles.filter((f) => /\.(cpp|hpp|h|cmake|o|a)$|(^|\/)(tests?|build|wasm|core|src|scripts)\//.test(f));
  assert.deepEqual(sources, [], 'no sources, tests or build products');
  for (const f of ['package.json', 'README.md', 'LICENSE', 'dist/index.js', 'dist/create.js', 'dist/index.cjs', 'dist/quatkit.d.ts', 'dist/rigid.js', 'dist/rigid.cjs', 'dist/rigid.d.ts', 'dist/motion.js', 'dist/motion.cjs', 'dist/motion.d.ts']) {
    assert.ok(packedFiles.includes(f), `${f} is in the tarball`);
  }
  for (const module of ['quatkit', 'quatkit_rigid', 'quatkit_motion']) {
    for (const flavour of ['simd', 'scalar']) {
      for (const ext of ['mjs', 'wasm']) assert.ok(packedFiles.includes(`dist/${module}_${flavour}.${ext}`), `dist/${module}_${flavour}.${ext}`);
    }
  }
  // Every file the package points at is in it.
  const installed = path.join(project, 'node_modules', 'quatkit');
  const manifest = JSON.parse(await readFile(path.join(installed, 'package.json'), 'utf8'));
  const exportTargets = (entry) => (typeof entry === 'string' ? [entry] : Object.values(entry ?? {}).flatMap(exportTargets));
  const targets = [manifest.main, manifest.types, ...exportTargets(manifest.exports)].filter((t) => t && t !== './package.json');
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

test('the README of the installed package: every relative link resolves, the LICENSE is the MIT text', async () => {
  const installed = path.join(project, 'node_modules', 'quatkit');
  const markdownFiles = packedFiles.filter((f) => f.endsWith('.md'));
  assert.ok(markdownFiles.includes('README.md'));
  const broken = [];
  for (const file of markdownFiles) {
    const text = await readFile(path.join(installed, file), 'utf8');
    for (const target of markdownLinks(text)) {
      if (!existsSync(path.join(installed, path.dirname(file), target))) broken.push(`${file} → ${target}`);
    }
  }
  assert.deepEqual(broken, [], 'links that do not resolve inside the installed package');
  const license = await readFile(path.join(installed, 'LICENSE'), 'utf8');
  assert.equal(license, await readFile(path.join(root, 'LICENSE'), 'utf8'));
  assert.match(license, /^MIT License/);
  const manifest = JSON.parse(await readFile(path.join(installed, 'package.json'), 'utf8'));
  assert.equal(manifest.license, 'MIT');
});

test('Node ESM: `import { multiply, fromEuler } from "quatkit"` ready on import, and createQuatkit, from the installed tarball', async () => {
  const script = `
import { createQuatkit, QuatkitError, simdSupported, multiply, fromEuler, fromAxisAngle, rotate, toArray, build } from 'quatkit';
import createDefault from 'quatkit';
import * as entry from 'quatkit';
import { createQuatkit as createOnly } from 'quatkit/create';
const direct = toArray(multiply(fromAxisAngle([0, 0, 1], Math.PI / 2), fromEuler([0, 0, 0], 'XYZ')), 'wxyz');
const directV = rotate(fromAxisAngle([0, 0, 1], Math.PI / 2), [1, 0, 0]);
const qk = await createQuatkit();
const unbound = Object.keys(qk).filter((name) => entry[name] !== qk[name]);
const loaderNames = ['createQuatkit', 'QuatkitError', 'simdSupported', 'default'];
const extra = Object.keys(entry).filter((name) => !(name in qk) && !loaderNames.includes(name));
const q = qk.fromAxisAngle([0, 0, 1], Math.PI / 2);
const scalar = await createQuatkit({ simd: false });
let code;
try { qk.normalize({ w: 0, x: 0, y: 0, z: 0 }); } catch (e) { code = e instanceof QuatkitError ? e.code : String(e); }
console.log(JSON.stringify({
  resolved: typeof import.meta.resolve === 'function' ? import.meta.resolve('quatkit') : null,
  sameDefault: createDefault === createQuatkit, sameLoader: createOnly === createQuatkit, simdSupported, build: qk.build,
  directBuild: build, direct, directV, unbound, extra,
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
  assert.equal(r.sameLoader, true, "quatkit/create's createQuatkit is the main entry's");
  assert.deepEqual(r.unbound, [], 'every member of the default instance is a named export of the entry, bound to it');
  assert.deepEqual(r.extra, [], 'the entry exports the API and the loader, nothing else');
  assert.equal(r.directBuild, 'simd');
  assert.deepEqual(r.direct, r.q, 'multiply(q, identity) with the direct imports is q');
  assert.deepEqual(r.directV, r.v);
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

test('CommonJS: `require("quatkit")` gives createQuatkit, and names the fix for the rest', async () => {
  const script = `
const quatkit = require('quatkit');
let message = null;
try { quatkit.multiply; } catch (error) { message = error instanceof TypeError ? error.message : String(error); }
quatkit.createQuatkit().then(async (qk) => {
  const esm = await import('quatkit');
  console.log(JSON.stringify({
    resolved: require.resolve('quatkit'), keys: Object.keys(quatkit), message, thenable: typeof quatkit.then,
    build: qk.build, q: qk.toArray(qk.fromAxisAngle([0, 0, 1], Math.PI / 2), 'wxyz'),
    sameInstance: esm.multiply === qk.multiply, sameDefault: quatkit.default === quatkit.createQuatkit,
  }));
});
`;
  await writeFile(path.join(project, 'require-check.cjs'), script);
  const { stdout } = await timed('node CJS check', () =>
    run(process.execPath, ['require-check.cjs'], { cwd: project, env: { NODE_PATH: '', NODE_OPTIONS: '' } }),
  );
  const r = JSON.parse(stdout);
  assert.equal(r.resolved, path.join(project, 'node_modules', 'quatkit', 'dist', 'index.cjs'));
  assert.deepEqual(r.keys.sort(), ['createQuatkit', 'default']);
  assert.equal(r.thenable, 'undefined', 'the CommonJS exports are not mistaken for a promise');
  assert.match(r.message ?? '', /require\('quatkit'\)\.multiply is not available/);
  assert.match(r.message, /await require\('quatkit'\)\.createQuatkit\(\)/, 'the message names the fix');
  assert.equal(r.build, 'simd');
  if (nodeResult) assert.deepEqual(r.q, nodeResult.q);
  assert.equal(r.sameInstance, true, 'the same default instance as the ES module');
  assert.equal(r.sameDefault, true);
});

test('the area entries from the installed tarball: `quatkit/rigid` and `quatkit/motion`, ESM (ready on import) and CommonJS', async () => {
  const esm = `
import { sclerp, transformPoints, allocF64, build as rigidBuild, createRigid, QuatkitError } from 'quatkit/rigid';
import { sampleTrack, rotationSpline, createMotion, build as motionBuild } from 'quatkit/motion';
import { QuatkitError as MainError } from 'quatkit';
const half = sclerp({ rotation: { w: 1, x: 0, y: 0, z: 0 }, translation: [0, 0, 0] }, { rotation: { w: Math.SQRT1_2, x: 0, y: 0, z: Math.SQRT1_2 }, translation: [0, 0, 2] }, 0.5);
const h = allocF64(3);
h.array.set([1, 0, 0]);
const moved = Array.from(transformPoints(half, h).array);
const q = sampleTrack(Float64Array.of(0, 1), Float64Array.of(1, 0, 0, 0, 0, 0, 0, 1), 0.5);
const spline = rotationSpline(Float64Array.of(0, 1, 2), Float64Array.of(1, 0, 0, 0, Math.SQRT1_2, 0, 0, Math.SQRT1_2, 0, 0, 0, 1), 1);
let sameError = null;
try { sampleTrack(Float64Array.of(1, 0), Float64Array.of(1, 0, 0, 0, 1, 0, 0, 0), 0.5); } catch (e) { sameError = e instanceof MainError && e instanceof QuatkitError; }
console.log(JSON.stringify({
  rigid: import.meta.resolve('quatkit/rigid'), motion: import.meta.resolve('quatkit/motion'), rigidBuild, motionBuild,
  half, moved, q, rate: spline.angularVelocity, sameError,
  scalar: (await createRigid({ simd: false })).build + ' ' + (await createMotion({ simd: false })).build,
}));
`;
  await writeFile(path.join(project, 'areas-check.mjs'), esm);
  const { stdout } = await timed('node ESM check of the area entries', () =>
    run(process.execPath, ['areas-check.mjs'], { cwd: project, env: { NODE_PATH: '', NODE_OPTIONS: '' } }),
  );
  const r = JSON.parse(stdout);
  const dist = path.join(project, 'node_modules', 'quatkit', 'dist');
  assert.equal(fileURLToPath(r.rigid), path.join(dist, 'rigid.js'));
  assert.equal(fileURLToPath(r.motion), path.join(dist, 'motion.js'));
  assert.equal(r.rigidBuild, 'simd');
  assert.equal(r.motionBuild, 'simd');
  assert.equal(r.scalar, 'scalar scalar');
  // Half of a quarter turn about z with a slide of 2 along z (a screw along the z axis): 45° about z and a slide of 1.
  const c = Math.SQRT1_2, c8 = Math.cos(Math.PI / 8), s8 = Math.sin(Math.PI / 8);
  assert.ok(Math.abs(r.half.rotation.w - c8) < 1e-15 && Math.abs(r.half.rotation.z - s8) < 1e-15, JSON.stringify(r.half));
  assert.ok(Math.abs(r.half.translation.x) < 1e-15 && Math.abs(r.half.translation.y) < 1e-15 && Math.abs(r.half.translation.z - 1) < 1e-15, JSON.stringify(r.half));
  assert.ok(Math.abs(r.moved[0] - c) < 1e-15 && Math.abs(r.moved[1] - c) < 1e-15 && Math.abs(r.moved[2] - 1) < 1e-15, `moved ${r.moved}`);
  assert.ok(Math.abs(r.q.w - c) < 1e-15 && Math.abs(r.q.z - c) < 1e-15, JSON.stringify(r.q));
  assert.ok(Math.abs(r.rate.z - Math.PI / 2) < 1e-12, `spline rate ${JSON.stringify(r.rate)}`);
  assert.equal(r.sameError, true, "a motion error is a QuatkitError of 'quatkit' too");

  const cjs = `
const rigid = require('quatkit/rigid'), motion = require('quatkit/motion');
let message = null;
try { rigid.sclerp; } catch (error) { message = error.message; }
Promise.all([rigid.createRigid(), motion.createMotion()]).then(async ([rk, mk]) => {
  const esm = await import('quatkit/rigid');
  console.log(JSON.stringify({
    resolved: [require.resolve('quatkit/rigid'), require.resolve('quatkit/motion')], keys: [Object.keys(rigid).sort(), Object.keys(motion).sort()],
    message, same: esm.sclerp === rk.sclerp, motionBuild: mk.build,
  }));
});
`;
  await writeFile(path.join(project, 'areas-check.cjs'), cjs);
  const c2 = JSON.parse((await timed('node CJS check of the area entries', () =>
    run(process.execPath, ['areas-check.cjs'], { cwd: project, env: { NODE_PATH: '', NODE_OPTIONS: '' } }))).stdout);
  assert.deepEqual(c2.resolved, [path.join(dist, 'rigid.cjs'), path.join(dist, 'motion.cjs')]);
  assert.deepEqual(c2.keys, [['createRigid', 'default'], ['createMotion', 'default']]);
  assert.match(c2.message ?? '', /require\('quatkit\/rigid'\)\.sclerp is not available/);
  assert.match(c2.message, /await require\('quatkit\/rigid'\)\.createRigid\(\)/);
  assert.equal(c2.same, true, 'the same default instance as the ES module');
  assert.equal(c2.motionBuild, 'simd');
});

test('an uncaught error prints a short line of the bundle, and its source with --enable-source-maps', async () => {
  // multiply(1, 2) throws a TypeError from the argument checks, uncaught.
  await writeFile(path.join(project, 'uncaught.mjs'), "import { multiply } from 'quatkit';\nmultiply(1, 2);\n");
  const failure = (args) =>
    run(process.execPath, [...args, 'uncaught.mjs'], { cwd: project, env: { NODE_PATH: '', NODE_OPTIONS: '' } }).then(
      () => assert.fail('multiply(1, 2) did not throw'),
      (error) => error.message,
    );
  const plain = await failure([]);
  assert.match(plain, /TypeError: multiply/);
  // Node prints the line of the bundle that threw: a line, not the whole bundle.
  const longest = Math.max(...plain.split('\n').map((line) => line.length));
  assert.ok(longest < 400, `the longest line printed is ${longest} characters:\n${plain.slice(0, 2000)}`);
  assert.match(plain, /node_modules\/quatkit\/dist\/create\.js:\d+:\d+/, 'the stack names the bundle and a line');
  const mapped = await failure(['--enable-source-maps']);
  const frame = mapped.match(/wasm\/js\/(\w+)\.js:(\d+):\d+/);
  assert.ok(frame, `with source maps the stack names one of wasm/js/*.js:\n${mapped.slice(0, 2000)}`);
  const source = await readFile(path.join(root, 'wasm', 'js', `${frame[1]}.js`), 'utf8');
  assert.ok(Number(frame[2]) <= source.split('\n').length, `${frame[0]} is a line of wasm/js/${frame[1]}.js`);
});

test('a git install stops with a message that names the tarball route (dist/ is not in git)', async () => {
  // A git repository with the package's manifest and prepare script, as a
  // clone of this repository has them (dist/ ignored); the devDependencies are
  // left out only so that npm's preparation of the clone needs no download.
  const repo = path.join(work, 'git-repo');
  await mkdir(path.join(repo, 'scripts'), { recursive: true });
  const manifest = JSON.parse(await readFile(path.join(root, 'package.json'), 'utf8'));
  delete manifest.devDependencies;
  await writeFile(path.join(repo, 'package.json'), JSON.stringify(manifest, null, 2));
  for (const f of ['README.md', 'LICENSE', 'scripts/prepare-package.mjs']) await cp(path.join(root, f), path.join(repo, f));
  const git = (...args) => run('git', ['-c', 'user.name=quatkit', '-c', 'user.email=test@quatkit.invalid', ...args], { cwd: repo });
  await git('init', '-q');
  await git('add', '-A');
  await git('commit', '-q', '-m', 'a clone without dist/');
  const app = path.join(work, 'git-consumer');
  await mkdir(app);
  await writeFile(path.join(app, 'package.json'), JSON.stringify({ name: 'git-consumer', private: true }));
  const outcome = await timed('npm install <git url>', () =>
    run('npm', ['install', '--offline', '--no-package-lock', `git+file://${repo}`], { cwd: app, env: npmEnv, timeout: 60_000 }).then(
      () => null,
      (error) => error.message,
    ),
  );
  assert.notEqual(outcome, null, 'the git install must fail rather than install a package without dist/');
  assert.match(outcome, /a git install cannot work/);
  assert.match(outcome, /npm pack/, 'the message names the tarball route');
  assert.ok(!existsSync(path.join(app, 'node_modules', 'quatkit')), 'nothing half-installed');
});

test('TypeScript: the declarations resolve through "exports" (tsc --noEmit, strict)', async () => {
  await writeFile(
    path.join(project, 'tsconfig.json'),
    JSON.stringify(
      {
        compilerOptions: { target: 'es2022', module: 'nodenext', moduleResolution: 'nodenext', strict: true, noEmit: true, skipLibCheck: false, types: [] },
        files: ['types-check.ts', 'types-check-require.cts'],
      },
      null,
      2,
    ),
  );
  await writeFile(
    path.join(project, 'types-check.ts'),
    `import { createQuatkit, QuatkitError, simdSupported, multiply, fromEuler, HeapArray, type Quat, type Quatkit } from 'quatkit';
import createDefault from 'quatkit';
import { createQuatkit as createOnly, type Quatkit as Api } from 'quatkit/create';

// Ready on import: the named exports are typed as the members of Quatkit.
const direct: Quat = multiply(fromEuler([0.1, 0.2, 0.3], 'ZYX'), { w: 1, x: 0, y: 0, z: 0 });
const sameLoader: typeof createQuatkit = createOnly;
const heap: boolean = HeapArray.prototype !== undefined;
// @ts-expect-error fromEuler takes a convention string
fromEuler([0, 0, 0], 42);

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
export { x, build, same, flag, isError, direct, sameLoader, heap };
const api: Api = qk;
export { api };

// The area entries, through their own "exports" conditions; their Quat is the main entry's.
import { sclerp, allocF64, type QuatkitRigid, type Pose } from 'quatkit/rigid';
import { sampleTrack, createMotion, type QuatkitMotion } from 'quatkit/motion';
const pose: Pose = sclerp({ rotation: q, translation: [0, 0, 0] }, { rotation: q, translation: [1, 0, 0] }, 0.5);
const sampled: Quat = sampleTrack(new Float64Array(2), new Float64Array(8), 0.5);
const motionApi: Promise<QuatkitMotion> = createMotion();
const heapOfRigid: HeapArray<'f64'> = allocF64(3);
// @ts-expect-error sclerp takes poses, not quaternions
sclerp(q, q, 0.5);
export { pose, sampled, motionApi, heapOfRigid };
export type { QuatkitRigid };
`,
  );
  // CommonJS: require('quatkit') resolves to index.d.cts (the "require" condition).
  await writeFile(
    path.join(project, 'types-check-require.cts'),
    `import quatkit = require('quatkit');
import type { Quatkit } from 'quatkit';

import rigid = require('quatkit/rigid');
import type { QuatkitRigid } from 'quatkit/rigid';

const loading: Promise<Quatkit> = quatkit.createQuatkit({ simd: false });
const rigidLoading: Promise<QuatkitRigid> = rigid.createRigid();
// @ts-expect-error the API is not on require('quatkit'): it loads asynchronously
quatkit.multiply;
// @ts-expect-error nor on require('quatkit/rigid')
rigid.sclerp;
export = [loading, rigidLoading];
`,
  );
  const result = await timed('tsc --noEmit', () =>
    run(process.execPath, [tscBin, '-p', 'tsconfig.json'], { cwd: project }).catch((e) => e),
  );
  assert.ok(!(result instanceof Error), result.message);
});

test('Vite: a consumer page built by `vite build` loads the SIMD .wasm in Chromium; a page of the area entries loads theirs only', async () => {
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

  // The area entries' page: their two modules, not the main one.
  const areasPage = await browser.newPage();
  const areasSeen = watchPage(areasPage);
  const areas = await timed('vite areas page in chromium', async () => {
    await areasPage.goto(`${server.url}/areas.html`);
    await areasPage.waitForSelector('#out:not([data-status="loading"])', { timeout: 15_000 });
    return { status: await areasPage.getAttribute('#out', 'data-status'), text: await areasPage.textContent('#out') };
  });
  await areasPage.close();
  assert.equal(areas.status, 'done', areas.text);
  const a = JSON.parse(areas.text);
  assert.equal(a.build, 'simd');
  assert.equal(a.motionBuild, 'simd');
  assert.equal(a.x, 1);
  assert.ok(Math.abs(a.q[0] - Math.SQRT1_2) <= 2e-16 && Math.abs(a.q[3] - Math.SQRT1_2) <= 2e-16, `q = ${a.q}`);
  assert.deepEqual(areasSeen.errors, [], 'no console errors');
  assert.deepEqual(areasSeen.failed, [], 'no failed requests');
  const areaWasm = areasSeen.responses.filter((x) => new URL(x.url).pathname.endsWith('.wasm')).map((x) => new URL(x.url).pathname.replace(/-[^/.]*\.wasm$/, '.wasm')).sort();
  assert.deepEqual(areaWasm, ['/assets/quatkit_motion_simd.wasm', '/assets/quatkit_rigid_simd.wasm'], `the area page fetched ${areaWasm.join(', ')}`);
});

test('no bundler: dist/ from a static server, `import { fromAxisAngle, createQuatkit } from "./index.js"` in Chromium', async () => {
  const html = `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><link rel="icon" href="data:,"><title>quatkit from dist/</title></head>
<body><pre id="out" data-status="loading">loading…</pre>
<script type="module">
import { createQuatkit, simdSupported, fromAxisAngle, toArray } from './index.js';
const out = document.querySelector('#out');
try {
  const qk = await createQuatkit();
  const scalar = await createQuatkit({ simd: false });
  const q = qk.fromAxisAngle([0, 0, 1], Math.PI / 2);
  const s = scalar.fromAxisAngle([0, 0, 1], Math.PI / 2);
  out.textContent = JSON.stringify({ simdSupported, build: qk.build, q: qk.toArray(q, 'wxyz'), v: qk.rotate(q, [1, 0, 0]),
    scalarBuild: scalar.build, scalarQ: scalar.toArray(s, 'wxyz'), text: qk.format(q, 'sheet', 6),
    direct: toArray(fromAxisAngle([0, 0, 1], Math.PI / 2), 'wxyz') });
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
  assert.deepEqual(r.direct, r.q, 'the direct imports, ready on import, give the same');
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
