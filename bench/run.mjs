// `npm run bench`: installs what the benchmarks need, builds the native
// benchmark (build/bench, -O3 -march=native) and the npm package (dist/),
// runs the native suite (batch kernels; keyframe tracks and rigid motion
// against Eigen and GLM), the JavaScript suite in Node (batch and single
// operations; quatkit/motion's track sampling and quatkit/rigid's transforms
// and skinning against three.js and gl-matrix), and the same batch
// JavaScript suite in Chromium (the playground's benchmark page,
// web/bench.html), the playground's animation frame rate at 1× and 4× CPU
// throttle (bench/web/fps.mjs), and prints the tables and writes them to
// bench/results.md.
//
//   node bench/run.mjs [--quick]   (--quick: 3 repetitions, no N sweep; for trying changes)
//
// Times are CPU time of the benchmarking process (Google Benchmark's
// cpu_time; process.cpuUsage() in Node): the machine is shared, and time
// spent descheduled is nobody's kernel.  In Chromium: wall time
// (performance.now(); a page has no CPU clock).  Every figure is the median of
// repeated samples, shown with its min–max spread.
import { execFileSync, spawnSync } from 'node:child_process';
import { readFileSync, writeFileSync, existsSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { ensureSystemPackages, nativePackages, wasmPackages, browserPackages, benchPackages } from '../scripts/system-packages.mjs';
import { ensureNpmDependencies } from '../scripts/npm-dependencies.mjs';
import { buildNative, root } from '../scripts/native.mjs';
import { buildWasm } from '../scripts/wasm.mjs';
import { runBenchPage } from './js/browser.mjs';
import { measureFps, fpsTable } from './web/fps.mjs';
import { cell, err, ratio, best, batchTable, singleTable, markdown } from './js/table.mjs';
import { trackTable } from './js/track_bench.mjs';
import { rigidTable } from './js/rigid_bench.mjs';

const quick = process.argv.includes('--quick');
const reps = quick ? 3 : 7;

ensureSystemPackages([...nativePackages, ...wasmPackages, ...browserPackages, ...benchPackages], 'the benchmarks');
ensureNpmDependencies();
const benchDir = buildNative('bench');
buildWasm();

const sh = (cmd, args) => {
  try {
    return execFileSync(cmd, args, { encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'] }).trim();
  } catch {
    return 'unknown';
  }
};
const dpkgVersion = (pkg) => sh('dpkg-query', ['-W', '-f=${Version}', pkg]);
const npmVersion = (pkg) => JSON.parse(readFileSync(path.join(root, 'node_modules', pkg, 'package.json'), 'utf8')).version;

const machine = {
  cpu: sh('sh', ['-c', "lscpu | sed -n 's/^Model name: *//p' | head -1"]),
  cores: os.cpus().length,
  memory: `${Math.round(os.totalmem() / 2 ** 30)} GiB`,
  loadBefore: os.loadavg().map((x) => x.toFixed(2)).join(', '),
  os: sh('sh', ['-c', ". /etc/os-release && echo \"$PRETTY_NAME\""]),
  gxx: sh('g++', ['-dumpfullversion']),
  node: process.version,
  emcc: sh('sh', ['-c', 'emcc --version 2>/dev/null | head -1']),
  versions: `Eigen ${dpkgVersion('libeigen3-dev')}, GLM ${dpkgVersion('libglm-dev')}, Google Benchmark ${dpkgVersion('libbenchmark-dev')}, gl-matrix ${npmVersion('gl-matrix')}, three ${npmVersion('three')}`,
};

// ---- native ----
const exe = path.join(root, benchDir, 'bench', 'quatkit_batch_bench');
console.log('\n[bench] native: correctness at N = 1000');
if (spawnSync(exe, ['--check=1000'], { stdio: 'inherit' }).status !== 0) {
  console.error('[bench] a native kernel gives a wrong answer: not timing it');
  process.exit(1);
}
console.log('[bench] native: timing (a few minutes)');
const nativeArgs = ['--benchmark_format=json', `--benchmark_repetitions=${reps}`, '--benchmark_min_time=0.05'];
if (quick) nativeArgs.push('--no-sweep');
const nativeRun = spawnSync(exe, nativeArgs, { encoding: 'utf8', maxBuffer: 1 << 28, stdio: ['ignore', 'pipe', 'inherit'] });
if (nativeRun.status !== 0) process.exit(1);
const nativeJson = JSON.parse(nativeRun.stdout);

const stats = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  return { median: s[s.length >> 1], min: s[0], max: s[s.length - 1], reps: s.length };
};
/** name "op/type/lib/n" → {median, min, max, error}, ns per element. */
const native = new Map();
{
  const samples = new Map();
  for (const b of nativeJson.benchmarks) {
    if (b.run_type !== 'iteration') continue;
    const entry = samples.get(b.run_name) ?? { times: [], error: b.max_err, n: b.n };
    entry.times.push(b.cpu_time / b.n);
    samples.set(b.run_name, entry);
  }
  for (const [name, e] of samples) native.set(name, { ...stats(e.times), error: e.error });
}

// ---- native: motion over time and rigid motion (issues 12 and 13) ----
/** A Google Benchmark program's runs: run_name → {median, min, max (ms per iteration), maxErr}. */
function googleBenchmark(program) {
  console.log(`[bench] native: ${program}`);
  const r = spawnSync(path.join(root, benchDir, 'bench', program), ['--benchmark_format=json', `--benchmark_repetitions=${reps}`, '--benchmark_min_time=0.05'],
    { encoding: 'utf8', maxBuffer: 1 << 26, stdio: ['ignore', 'pipe', 'inherit'] });
  if (r.status !== 0) process.exit(1);
  const samples = new Map();
  // Google Benchmark writes a counter that is not a number (the stddev of a constant max_err) as a bare NaN: not JSON.
  const json = JSON.parse(r.stdout.replace(/:\s*-?(nan|inf)\b/gi, ': null'));
  for (const b of json.benchmarks) {
    if (b.run_type !== 'iteration') continue;
    const e = samples.get(b.run_name) ?? { times: [], maxErr: b.max_err ?? undefined };
    const toMs = { ns: 1e-6, us: 1e-3, ms: 1, s: 1e3 }[b.time_unit];
    e.times.push(b.cpu_time * toMs);
    samples.set(b.run_name, e);
  }
  return new Map([...samples].map(([name, e]) => [name, { ...stats(e.times), maxErr: e.maxErr }]));
}
const trackNative = googleBenchmark('quatkit_track_bench');
const rigidNative = googleBenchmark('quatkit_rigid_bench');

// ---- JavaScript: the area entries' benchmarks, one process each ----
/** A bench/js program's --json run. */
function jsBench(file) {
  console.log(`[bench] JavaScript: ${file}`);
  const r = spawnSync(process.execPath, [path.join(root, 'bench', 'js', file), '--json', `--reps=${reps}`],
    { encoding: 'utf8', maxBuffer: 1 << 26, cwd: root, stdio: ['ignore', 'pipe', 'inherit'] });
  if (r.status !== 0) process.exit(1);
  return JSON.parse(r.stdout);
}
const trackJs = jsBench('track_bench.mjs');
const rigidJs = jsBench('rigid_bench.mjs');

// ---- JavaScript: one process per group (see bench/js/bench.mjs) ----
const js = [];
let wasmBuild = '';
for (const group of ['f32', 'f64', 'single']) {
  console.log(`[bench] JavaScript: ${group}`);
  const r = spawnSync(process.execPath, [path.join(root, 'bench', 'js', 'bench.mjs'), `--only=${group}`, `--reps=${reps}`],
    { encoding: 'utf8', maxBuffer: 1 << 26, cwd: root, stdio: ['ignore', 'pipe', 'inherit'] });
  if (r.status !== 0) process.exit(1);
  const out = JSON.parse(r.stdout);
  wasmBuild = out.build;
  js.push(...out.rows);
}
console.log('[bench] JavaScript in Chromium: web/bench.html (a few minutes)');
const browserRun = await runBenchPage({ reps, sizes: [100, 1000, 1000000] });
// quatkit's rows must be within its stated accuracy; a peer's error is its own and is shown in the table.
const wrongInBrowser = browserRun.rows.filter((r) => r.lib.startsWith('quatkit') && !(r.error <= r.bound));
if (wrongInBrowser.length > 0) {
  console.error('[bench] quatkit rows above their error bound in Chromium:', wrongInBrowser.map((r) => `${r.op} ${r.kind} ${r.lib}`).join(', '));
  process.exit(1);
}
console.log('[bench] the playground\'s animation in Chromium: frames per second at 1× and 4× CPU throttle');
const fps = await measureFps({ rates: [1, 4], seconds: quick ? 2 : 4 });
const fpsAllViews = await measureFps({ rates: [1, 4], seconds: quick ? 2 : 4, allViews: true });
machine.loadAfter = os.loadavg().map((x) => x.toFixed(2)).join(', ');

// ---- tables ----

const lines = [];
const out = (s = '') => lines.push(s);
out('# quatkit benchmark results');
out();
out('Generated by `npm run bench` (bench/run.mjs); the method is described at the top of bench/run.mjs, bench/native/batch_bench.cpp and bench/js/bench.mjs.');
out(`Run: ${new Date().toISOString()}, ${reps} repetitions per row; each cell is the median ns per element with the (min–max) over the repetitions.`);
out('Ratios: quatkit / the faster peer (below 1 = quatkit is faster); floor = a copy of the same bytes in and out.');
out('max err: the largest absolute component error against a double-precision reference computed from the same inputs (toEuler: of the rotation its angles give, against q up to sign — angles compared one by one are ill-conditioned near gimbal lock).');
out();
out('## Machine');
out();
out(`- CPU: ${machine.cpu}, ${machine.cores} cores, ${machine.memory}; load average before ${machine.loadBefore}, after ${machine.loadAfter} (shared machine: times are process CPU time)`);
out(`- ${machine.os}; g++ ${machine.gxx} -O3 -march=native; Node ${machine.node}; ${machine.emcc}; wasm build: ${wasmBuild}`);
out(`- ${machine.versions}`);
out();
out('## Native batch kernels (C++, x y z w arrays)');
out();
out('| op | type | N | quatkit | Eigen | GLM | floor | quatkit / best peer | quatkit / floor | max err quatkit | Eigen | GLM |');
out('|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|');
const ops = ['rotate', 'multiply', 'slerp', 'normalize', 'to_mat3'];
for (const type of ['f32', 'f64']) {
  for (const op of ops) {
    for (const n of [1000, 1000000]) {
      const g = (lib) => native.get(`${op}/${type}/${lib}/${n}`);
      const q = g('quatkit'), e = g('eigen'), m = g('glm'), f = g('floor');
      out(`| ${op} | ${type} | ${n.toLocaleString('en')} | ${cell(q)} | ${cell(e)} | ${cell(m)} | ${cell(f)} | ${ratio(q, best(e, m))} | ${ratio(q, f)} | ${err(q?.error)} | ${err(e?.error)} | ${err(m?.error)} |`);
    }
  }
}
if (!quick) {
  out();
  out('### Sweep: float rotate, ns per element against N');
  out();
  out('| N | quatkit | Eigen | GLM | floor | quatkit / floor |');
  out('|---:|---:|---:|---:|---:|---:|');
  for (const n of [1, 10, 100, 1000, 10000, 100000, 1000000, 10000000]) {
    const g = (lib) => native.get(`rotate/f32/${lib}/${n}`);
    out(`| ${n.toLocaleString('en')} | ${cell(g('quatkit'))} | ${cell(g('eigen'))} | ${cell(g('glm'))} | ${cell(g('floor'))} | ${ratio(g('quatkit'), g('floor'))} |`);
  }
}

out();
out('## Motion over time and rigid motion, native (C++, g++ -O3 -march=native)');
out();
out('CPU ms per run (median (min–max)); the issue targets are quatkit at least as fast as the Eigen loop (quatkit / Eigen ≤ 1). Keyframe track: 1,000 keys sampled at 10⁶ sorted times (bench/native/track_bench.cpp); transform: 10⁶ points by one pose; skinning: 10⁵ vertices × 4 influences, 64 bones (bench/native/rigid_bench.cpp).');
out();
out('| benchmark | quatkit | peer | peer time | quatkit / peer | target | max err quatkit | peer |');
out('|---|---:|---|---:|---:|---|---:|---:|');
{
  const ms = (x) => (x === undefined ? '—' : `${x.median.toFixed(2)} (${x.min.toFixed(2)}–${x.max.toFixed(2)})`);
  const e = (x) => (x?.maxErr === undefined ? '' : x.maxErr.toExponential(1));
  const row = (what, q, peerName, p, target = true) => {
    const r = q && p ? q.median / p.median : undefined;
    out(`| ${what} | ${ms(q)} | ${peerName} | ${ms(p)} | ${r === undefined ? '—' : r.toFixed(2)} | ${!target || r === undefined ? '' : r <= 1 ? 'met' : 'missed'} | ${e(q)} | ${e(p)} |`);
  };
  for (const type of ['float', 'double']) row(`track sample, ${type}`, trackNative.get(`track_sample/${type}/quatkit`), 'hand Eigen slerp loop', trackNative.get(`track_sample/${type}/eigen`));
  row('C² spline evaluation, double', trackNative.get('spline_eval/double/quatkit'), '—', undefined, false);
  row('transform 10⁶ points, float', rigidNative.get('transform_quatkit'), 'Eigen Isometry3', rigidNative.get('transform_eigen'));
  row('transform 10⁶ points, float', rigidNative.get('transform_quatkit'), 'GLM mat4 loop', rigidNative.get('transform_glm'));
  row('DQ skinning 10⁵ × 4, float', rigidNative.get('skin_dq_quatkit'), 'hand Eigen DLB loop', rigidNative.get('skin_dq_eigen'));
  row('linear skinning 10⁵ × 4, float', rigidNative.get('skin_linear_quatkit'), '—', undefined, false);
}
out();
out('## quatkit/motion and quatkit/rigid in Node (bench/js/track_bench.mjs, bench/js/rigid_bench.mjs)');
out();
trackTable(trackJs).forEach((l) => out(l));
out();
rigidTable(rigidJs).forEach((l) => out(l));
out();
out('## JavaScript batch (Node, x y z w typed arrays)');
out();
out('quatkit heap: HeapArrays from qk.allocF32/allocF64 (zero-copy); quatkit typed: ordinary typed arrays, copied in and out on each call.');
out();
markdown(batchTable(js), 2).forEach((l) => out(l));
out();
out('## JavaScript single-operation API (Node, ns per call)');
out();
out('quatkit: {w, x, y, z} objects, result into a reused `out`; gl-matrix: its Float32Array quats; three.js: Quaternion / Vector3 objects.');
out();
markdown(singleTable(js), 1).forEach((l) => out(l));
out();
out('## JavaScript in Chromium (the playground page web/bench.html, same code and data)');
out();
out(`${browserRun.userAgent}; wasm build: ${browserRun.build}.  Wall time (performance.now()): a page has no CPU clock, so on this shared machine these cells also contain time the browser was descheduled.`);
out();
markdown(batchTable(browserRun.rows), 2).forEach((l) => out(l));
out();
markdown(singleTable(browserRun.rows), 1).forEach((l) => out(l));
out();
out('## The playground\'s animation in Chromium (bench/web/fps.mjs)');
out();
out('The default state playing at 1440 × 900, with Chromium\'s CPU throttle (CDP Emulation.setCPUThrottlingRate) at 1× and 4×: frames painted per second, and the cost of one paint() (JavaScript only; style, layout, raster and compositing come on top). Headless Chromium with --disable-gpu (software raster) on this shared machine: the load average above limits what these show. Target: ≥ 50 frames/s at 4×.');
out();
fpsTable(fps).forEach((l) => out(l));
out();
out('Every view on (issue 14: the rotation axis and arc, v and q v q⁻¹, the q₁q₂ / q₂q₁ ghosts, quaternion space, the sheet panel open; `node bench/web/fps.mjs --all-views`). Target: 60 frames/s at 1×.');
out();
fpsTable(fpsAllViews).forEach((l) => out(l));
out();
const notes = path.join(root, 'bench', 'notes.md');
if (existsSync(notes)) {
  out();
  out(readFileSync(notes, 'utf8').trim());
}
const text = lines.join('\n') + '\n';
console.log('\n' + text);
if (!quick) {
  writeFileSync(path.join(root, 'bench', 'results.md'), text);
  console.log('[bench] written to bench/results.md');
} else {
  console.log('[bench] --quick: bench/results.md not rewritten');
}
