// Sampling a 1,000-key rotation track at 1,000,000 sorted times in Node:
// quatkit/motion's sampleTrack (wasm: keyframes_at's per-segment slerp
// constants and polynomial samples) against three.js's QuaternionKeyframeTrack interpolant
// (slerpFlat per sample, its cached segment search), the same x y z w data,
// checked against each other before timing (three's track converts to
// Float32Array whatever it is given: its f64 row is float math).  CPU time
// (process.cpuUsage), median of `reps`.  Target (issue 12): wasm ≥ 3× three.js.
//
//   node bench/js/track_bench.mjs [--json] [--reps=7]   (after the wasm build: dist/)
// bench/run.mjs runs it (--json) for bench/results.md; tests/bench/bench.test.js
// calls runTrackBench with a small track to check the answers.
import * as THREE from 'three';
import { pathToFileURL } from 'node:url';
import { createQuatkit } from '../../dist/index.js';
import { createMotion } from '../../dist/motion.js';
import { cpuMs as cpuTime } from './cpu_time.mjs';

/** Rows {kind, three, typed, heap (ms per run), worst (largest difference from three.js, up to sign), bound}. */
export async function runTrackBench({ keysN = 1000, samples = 1_000_000, reps = 7 } = {}) {
  const qk = await createQuatkit();
  const mk = await createMotion();

  // a seeded random walk of keys (x y z w), times with gaps in [0.1, 1)
  let seed = 20261217;
  const rand = () => ((seed = (Math.imul(seed, 1664525) + 1013904223) >>> 0) / 2 ** 32);
  const times = new Float64Array(keysN), keys = new Float64Array(4 * keysN);
  let q = qk.identity(), t = 0;
  for (let i = 0; i < keysN; ++i) {
    times[i] = t;
    keys.set([q.x, q.y, q.z, q.w], 4 * i);
    t += 0.1 + 0.9 * rand();
    q = qk.normalize(qk.multiply(q, qk.fromRotationVector([0.8 * rand() - 0.4, 0.8 * rand() - 0.4, 0.8 * rand() - 0.4])));
  }
  const at = Float64Array.from({ length: samples }, (_, j) => (times[keysN - 1] * j) / (samples - 1));

  const cpuMs = (f) => cpuTime(f, reps);

  const rows = [];
  for (const [kind, Arr] of [['f32', Float32Array], ['f64', Float64Array]]) {
    const tk = Arr.from(times), kk = Arr.from(keys), ta = Arr.from(at);
    // three.js: its track stores Float32Array (or the given array type) and interpolates per call
    const track = new THREE.QuaternionKeyframeTrack('.quaternion', tk, kk);
    const interpolant = track.createInterpolant(new Arr(4));
    const threeOut = new Arr(4 * samples);
    const runThree = () => {
      for (let j = 0; j < samples; ++j) threeOut.set(interpolant.evaluate(ta[j]), 4 * j);
    };
    const ours = new Arr(4 * samples);
    const runOurs = () => mk.sampleTrack(tk, kk, ta, { order: 'xyzw', out: ours });
    const alloc = (n) => (kind === 'f32' ? mk.allocF32(n) : mk.allocF64(n));
    const heapT = alloc(keysN), heapK = alloc(4 * keysN), heapA = alloc(samples), heapO = alloc(4 * samples);
    heapT.array.set(tk);
    heapK.array.set(kk);
    heapA.array.set(ta);
    const runHeap = () => mk.sampleTrack(heapT, heapK, heapA, { order: 'xyzw', out: heapO });
    // correctness first: the two agree up to sign (q and −q) within the kind's rounding, and the heap run is the typed one
    runThree();
    runOurs();
    runHeap();
    let worst = 0;
    for (let j = 0; j < 4 * samples; j += 4) {
      let plus = 0, minus = 0;
      for (let k = 0; k < 4; ++k) {
        plus = Math.max(plus, Math.abs(ours[j + k] - threeOut[j + k]));
        minus = Math.max(minus, Math.abs(ours[j + k] + threeOut[j + k]));
      }
      worst = Math.max(worst, Math.min(plus, minus));
    }
    const heapSame = heapO.array.every((x, i) => x === ours[i]);
    // three's KeyframeTrack stores times and values as Float32Array whatever it is given (its
    // TimeBufferType / ValueBufferType): times near 550 are rounded by ~3e-5, hence the bound
    const bound = 5e-4;
    const three = cpuMs(runThree), typed = cpuMs(runOurs), heap = cpuMs(runHeap);
    rows.push({ kind, three, typed, heap, worst: heapSame ? worst : Infinity, bound });
    for (const h of [heapT, heapK, heapA, heapO]) h.dispose();
  }
  return { build: mk.build, keysN, samples, reps, rows };
}

/** The markdown table of a run. */
export function trackTable({ build, keysN, samples, reps, rows }) {
  const ns = (ms) => ((ms * 1e6) / samples).toFixed(1);
  return [
    `Sampling a ${keysN.toLocaleString('en')}-key track at ${samples.toLocaleString('en')} sorted times, ns per sample (CPU time, median of ${reps}; quatkit/motion ${build} build, Node ${process.version}).  Target: three.js / quatkit ≥ 3×.`,
    '',
    '| kind | three.js interpolant | quatkit typed arrays | quatkit HeapArrays | three / quatkit heap | target ≥ 3× | max difference |',
    '|---|---:|---:|---:|---:|---|---:|',
    ...rows.map((r) => `| ${r.kind} | ${ns(r.three)} | ${ns(r.typed)} | ${ns(r.heap)} | ${(r.three / r.heap).toFixed(2)}× | ${r.three / r.heap >= 3 ? 'met' : 'missed'} | ${r.worst.toExponential(1)} |`),
  ];
}

if (import.meta.url === pathToFileURL(process.argv[1]).href) {
  const reps = Number(process.argv.find((a) => a.startsWith('--reps='))?.slice(7) ?? 7);
  const run = await runTrackBench({ reps });
  const wrong = run.rows.filter((r) => !(r.worst <= r.bound));
  if (wrong.length > 0) throw new Error(`quatkit and three.js differ: ${wrong.map((r) => `${r.kind} ${r.worst}`).join(', ')}`);
  console.log(process.argv.includes('--json') ? JSON.stringify(run) : trackTable(run).join('\n'));
}
