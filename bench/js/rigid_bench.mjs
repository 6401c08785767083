// Rigid-motion benchmarks of the package in Node (issue 13): transforming
// 10⁶ points by one pose (quatkit/rigid's transformPoints on a HeapArray,
// against gl-matrix vec3.transformMat4 and three.js Vector3.applyMatrix4
// loops), and skinning 10⁵ vertices × 4 influences, 64 bones (quatkit
// skinDualQuat / skinLinear on HeapArrays, against three.js's CPU
// SkinnedMesh.applyBoneTransform, which is linear blend skinning).  Each
// result is checked before timing: the transforms against each other, LBS
// against three.js's, DQ against the poses where all four influences agree.
// CPU time (process.cpuUsage), median of `reps`.  Target: wasm ≥ 3× three.js.
//
//   node bench/js/rigid_bench.mjs [--json] [--reps=7]   (after the wasm build: dist/)
// bench/run.mjs runs it (--json) for bench/results.md; tests/bench/bench.test.js
// calls runRigidBench with small sizes to check the answers.
import { mat4, vec3 } from 'gl-matrix';
import * as THREE from 'three';
import { pathToFileURL } from 'node:url';
import { createRigid } from '../../dist/rigid.js';
import { cpuMs as cpuTime } from './cpu_time.mjs';

/** Rows {op, lib, ms (per run), n, error (largest difference from the reference), bound}. */
export async function runRigidBench({ points: N = 1_000_000, vertices: V = 100_000, bones: B = 64, reps = 7 } = {}) {
  const rk = await createRigid();
  let seed = 2026;
  const random = () => ((seed = (Math.imul(seed, 1664525) + 1013904223) >>> 0) / 2 ** 32) * 2 - 1;
  const unit = () => {
    const q = { w: random(), x: random(), y: random(), z: random() };
    const n = Math.hypot(q.w, q.x, q.y, q.z);
    return { w: q.w / n, x: q.x / n, y: q.y / n, z: q.z / n };
  };
  const cpuMs = (f) => cpuTime(f, reps, 1);
  const maxDiff = (a, b) => a.reduce((m, x, i) => Math.max(m, Math.abs(x - b[i])), 0);
  const rows = [];

  // ---- transform N points by one pose ----
  const pose = { rotation: unit(), translation: { x: 0.5, y: -0.25, z: 2 } };
  const points = rk.allocF32(3 * N), moved = rk.allocF32(3 * N);
  points.array.forEach((_, i, a) => (a[i] = random()));
  const plain = Float32Array.from(points.array), plainOut = new Float32Array(3 * N);
  const m = rk.poseToMat4(pose);
  const glm = mat4.clone(m);
  const threeM = new THREE.Matrix4().fromArray(m);
  const v = vec3.create();
  const tv = new THREE.Vector3();
  const runs = {
    'quatkit HeapArrays': () => rk.transformPoints(pose, points, { out: moved }),
    'quatkit typed arrays': () => rk.transformPoints(pose, plain, { out: plainOut }),
    'gl-matrix vec3.transformMat4': () => {
      for (let i = 0; i < N; ++i) {
        vec3.set(v, plain[3 * i], plain[3 * i + 1], plain[3 * i + 2]);
        vec3.transformMat4(v, v, glm);
        plainOut[3 * i] = v[0];
        plainOut[3 * i + 1] = v[1];
        plainOut[3 * i + 2] = v[2];
      }
    },
    'three.js Vector3.applyMatrix4': () => {
      for (let i = 0; i < N; ++i) tv.fromArray(plain, 3 * i).applyMatrix4(threeM).toArray(plainOut, 3 * i);
    },
  };
  // The reference: the pose's transformPoint in double, per point.
  const reference = new Float64Array(3 * N);
  for (let i = 0; i < N; ++i) {
    const p = rk.transformPoint(pose, [plain[3 * i], plain[3 * i + 1], plain[3 * i + 2]]);
    reference.set([p.x, p.y, p.z], 3 * i);
  }
  for (const [lib, f] of Object.entries(runs)) {
    f();
    const result = lib === 'quatkit HeapArrays' ? moved.array : plainOut;
    rows.push({ op: 'transform points', lib, n: N, error: maxDiff(result, reference), bound: 1e-5, ms: cpuMs(f) });
  }

  // ---- skinning V vertices × 4 influences ----
  const positions = rk.allocF32(3 * V), weights = rk.allocF32(4 * V), skinned = rk.allocF32(3 * V);
  const joints = new Uint16Array(4 * V);
  positions.array.forEach((_, i, a) => (a[i] = random()));
  for (let i = 0; i < V; ++i) {
    const w = [0, 1, 2, 3].map(() => 0.05 + Math.abs(random()));
    const total = w.reduce((s, x) => s + x, 0);
    for (let k = 0; k < 4; ++k) {
      weights.array[4 * i + k] = w[k] / total;
      joints[4 * i + k] = Math.floor(((random() + 1) / 2) * B) % B;
    }
  }
  const bonePoses = Array.from({ length: B }, () => ({ rotation: unit(), translation: { x: random(), y: random(), z: random() } }));
  const bones = rk.allocF32(7 * B), boneMatrices = rk.allocF32(16 * B);
  bonePoses.forEach((p, b) => {
    bones.array.set([p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z, p.translation.x, p.translation.y, p.translation.z], 7 * b);
    boneMatrices.array.set(rk.poseToMat4(p), 16 * b);
  });
  // three.js: a SkinnedMesh whose bones' world matrices are the poses (bind matrices identity), skinned on the CPU one vertex at a time.
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(Float32Array.from(positions.array), 3));
  geometry.setAttribute('skinIndex', new THREE.Uint16BufferAttribute(joints, 4));
  geometry.setAttribute('skinWeight', new THREE.BufferAttribute(Float32Array.from(weights.array), 4));
  const threeBones = bonePoses.map(() => new THREE.Bone());
  const mesh = new THREE.SkinnedMesh(geometry, new THREE.MeshBasicMaterial());
  const skeleton = new THREE.Skeleton(threeBones, threeBones.map(() => new THREE.Matrix4()));
  mesh.bind(skeleton, new THREE.Matrix4());
  threeBones.forEach((bone, b) => bone.matrixWorld.fromArray(rk.poseToMat4(bonePoses[b])));
  skeleton.update();
  const target = new THREE.Vector3();
  const threeSkinned = new Float32Array(3 * V);
  const runThree = () => {
    for (let i = 0; i < V; ++i) {
      target.fromBufferAttribute(geometry.attributes.position, i);
      mesh.applyBoneTransform(i, target);
      target.toArray(threeSkinned, 3 * i);
    }
  };
  runThree();
  const runLinear = () => rk.skinLinear(positions, joints, weights, boneMatrices, { out: skinned });
  runLinear();
  rows.push({ op: 'skin (linear blend)', lib: 'quatkit skinLinear HeapArrays', n: V, error: maxDiff(skinned.array, threeSkinned), bound: 1e-5, ms: cpuMs(runLinear) });
  // DQ: where all four influences are one bone, each vertex moves rigidly by that bone's pose.
  const oneBone = new Uint16Array(4 * V).map((_, i) => joints[4 * (i >> 2)]);
  rk.skinDualQuat(positions, oneBone, weights, bones, { out: skinned });
  let dqError = 0;
  for (let i = 0; i < V; ++i) {
    const p = rk.transformPoint(bonePoses[oneBone[4 * i]], [positions.array[3 * i], positions.array[3 * i + 1], positions.array[3 * i + 2]]);
    dqError = Math.max(dqError, Math.abs(p.x - skinned.array[3 * i]), Math.abs(p.y - skinned.array[3 * i + 1]), Math.abs(p.z - skinned.array[3 * i + 2]));
  }
  const runDq = () => rk.skinDualQuat(positions, joints, weights, bones, { out: skinned });
  rows.push({ op: 'skin (dual quaternion)', lib: 'quatkit skinDualQuat HeapArrays', n: V, error: dqError, bound: 1e-5, ms: cpuMs(runDq) });
  rows.push({ op: 'skin (linear blend)', lib: 'three.js SkinnedMesh.applyBoneTransform', n: V, error: 0, bound: 1e-5, ms: cpuMs(runThree) });
  for (const h of [points, moved, positions, weights, skinned, bones, boneMatrices]) h.dispose();
  return { build: rk.build, reps, rows };
}

/** The markdown table of a run: ns per element, and quatkit's speed-up on three.js against the target. */
export function rigidTable({ build, reps, rows }) {
  const ns = (r) => ((r.ms * 1e6) / r.n).toFixed(2);
  const threeOf = (op) => rows.find((r) => r.lib.startsWith('three.js') && (op.startsWith('skin') ? r.op.startsWith('skin') : r.op === op));
  return [
    `CPU time per element (median of ${reps}; quatkit/rigid ${build} build, Node ${process.version}); float data.  Target: three.js / quatkit ≥ 3×.`,
    '',
    '| operation | library | ns per element | three.js / this | target ≥ 3× | max error |',
    '|---|---|---:|---:|---|---:|',
    ...rows.map((r) => {
      const three = threeOf(r.op);
      const quatkit = r.lib.startsWith('quatkit');
      const speedup = three.ms / r.n / (r.ms / r.n);
      return `| ${r.op} | ${r.lib} | ${ns(r)} | ${speedup.toFixed(2)}× | ${quatkit ? (speedup >= 3 ? 'met' : 'missed') : ''} | ${r.error.toExponential(1)} |`;
    }),
  ];
}

if (import.meta.url === pathToFileURL(process.argv[1]).href) {
  const reps = Number(process.argv.find((a) => a.startsWith('--reps='))?.slice(7) ?? 7);
  const run = await runRigidBench({ reps });
  const wrong = run.rows.filter((r) => !(r.error <= r.bound));
  if (wrong.length > 0) throw new Error(`wrong answers: ${wrong.map((r) => `${r.op} ${r.lib} ${r.error}`).join(', ')}`);
  console.log(process.argv.includes('--json') ? JSON.stringify(run) : rigidTable(run).join('\n'));
}
