// The benchmark programs build and give correct answers (npm test never
// times anything: `npm run bench` does).  Each kernel — quatkit's and every
// peer's — runs once on a tiny N and its output is compared with the
// benchmarks' double-precision reference, so a wrong layout, convention or
// kernel fails here before it could be timed.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import path from 'node:path';
import { nativeBuilds, root } from '../../scripts/native.mjs';
import { runJsBench } from '../../bench/js/bench.mjs';
import { runTrackBench } from '../../bench/js/track_bench.mjs';
import { runRigidBench } from '../../bench/js/rigid_bench.mjs';

const dir = path.join(root, 'build', 'bench');

function cmake(args) {
  const r = spawnSync('cmake', args, { cwd: root, encoding: 'utf8' });
  assert.equal(r.status, 0, `cmake ${args.join(' ')}\n${r.stdout}\n${r.stderr}`);
}

test('native: the benchmark builds (-O3 -march=native) and every kernel matches the reference at N = 7', () => {
  if (!existsSync(path.join(dir, 'CMakeCache.txt'))) cmake(['-S', '.', '-B', dir, ...nativeBuilds.bench]);
  cmake(['--build', dir, '--parallel', '2']);
  const r = spawnSync(path.join(dir, 'bench', 'quatkit_batch_bench'), ['--check=7'], { encoding: 'utf8' });
  const rows = r.stdout.split('\n').filter((l) => / (ok|FAIL)$/.test(l));
  // 5 operations × float, double × quatkit, Eigen, GLM.
  assert.equal(rows.length, 30, r.stdout);
  assert.deepEqual(rows.filter((l) => l.endsWith('FAIL')), [], r.stdout);
  assert.equal(r.status, 0, r.stdout + r.stderr);
});

test('JavaScript: every batch and single-op row matches the reference at N = 7', async () => {
  const { rows } = await runJsBench({ sizes: [7], check: true });
  // batch: 11 operations × 2 types × 4 (quatkit heap, quatkit typed, gl-matrix, three), but toEuler, which
  // gl-matrix lacks (rotate, multiply, slerp, normalize, toMat3, conjugate, inverse, angularDistance, fromMat3,
  // fromEuler, toEuler): 2 × (11 × 4 − 1); single: 8 operations
  // (multiply, rotate, normalize, slerp, conjugate, inverse, dot, fromAxisAngle) × 3 libraries.
  const batch = rows.filter((r) => r.group === 'batch');
  assert.equal(batch.length, 86);
  for (const op of ['conjugate', 'inverse', 'angularDistance', 'fromMat3', 'fromEuler', 'toEuler']) {
    assert.equal(batch.filter((r) => r.op === op).length, op === 'toEuler' ? 6 : 8, op);
  }
  assert.equal(rows.filter((r) => r.group === 'single').length, 24);
  for (const r of rows) {
    assert.ok(r.error <= r.bound, `${r.group} ${r.op} ${r.kind} ${r.lib}: max error ${r.error} > ${r.bound}`);
  }
});

test('native: the keyframe-track benchmark (quatkit vs a hand loop of Eigen slerp) gives correct answers', () => {
  if (!existsSync(path.join(dir, 'CMakeCache.txt'))) cmake(['-S', '.', '-B', dir, ...nativeBuilds.bench]);
  cmake(['--build', dir, '--parallel', '2', '--target', 'quatkit_track_bench']);
  const r = spawnSync(path.join(dir, 'bench', 'quatkit_track_bench'), ['--check'], { encoding: 'utf8' });
  const rows = r.stdout.split('\n').filter((l) => / (ok|FAIL)$/.test(l));
  assert.equal(rows.length, 3, r.stdout);
  assert.equal(r.status, 0, r.stdout + r.stderr);
});

test('native: the rigid-motion benchmark (quatkit vs Eigen Isometry3, a GLM mat4 loop, a hand Eigen DLB loop) gives correct answers', () => {
  if (!existsSync(path.join(dir, 'CMakeCache.txt'))) cmake(['-S', '.', '-B', dir, ...nativeBuilds.bench]);
  cmake(['--build', dir, '--parallel', '2', '--target', 'quatkit_rigid_bench']);
  // One short repetition of each: its max_err counter is its output against quatkit's scalar functions.
  const r = spawnSync(path.join(dir, 'bench', 'quatkit_rigid_bench'), ['--benchmark_format=json', '--benchmark_min_time=0.001'], { encoding: 'utf8', maxBuffer: 1 << 24 });
  assert.equal(r.status, 0, r.stderr);
  const runs = JSON.parse(r.stdout).benchmarks;
  assert.deepEqual(runs.map((b) => b.name).sort(), ['skin_dq_eigen', 'skin_dq_quatkit', 'skin_linear_quatkit', 'transform_eigen', 'transform_glm', 'transform_quatkit']);
  for (const b of runs) if (b.max_err !== undefined) assert.ok(b.max_err <= 1e-5, `${b.name}: max_err ${b.max_err}`);
});

test('JavaScript: the quatkit/motion track and quatkit/rigid benchmarks agree with three.js and gl-matrix on small inputs', async () => {
  const track = await runTrackBench({ keysN: 20, samples: 500, reps: 1 });
  assert.equal(track.rows.length, 2);
  for (const r of track.rows) assert.ok(r.worst <= r.bound, `track ${r.kind}: differs from three.js by ${r.worst}`);
  const rigid = await runRigidBench({ points: 300, vertices: 200, bones: 8, reps: 1 });
  assert.equal(rigid.rows.length, 7);
  for (const r of rigid.rows) assert.ok(r.error <= r.bound, `${r.op} ${r.lib}: error ${r.error}`);
});
