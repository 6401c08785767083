// The JavaScript benchmarks: quatkit's npm package (dist/, WebAssembly)
// against gl-matrix and three.js, the same data in the same process.
//
// Batch rows: N elements interleaved in x y z w order (what gl-matrix,
// three.js and glTF store; quatkit's `order: 'xyzw'`), Float32Array or
// Float64Array.  quatkit runs twice: on library-owned heap buffers
// (qk.allocF32/allocF64, zero-copy) and on ordinary typed arrays (copied in
// and out of the heap on every call).  The peers run their usual code on
// the same flat arrays: gl-matrix on a scratch vector/quaternion per element
// (its functions take no offset), three.js through fromArray/toArray, or its
// *Flat functions where it has them (slerpFlat, multiplyQuaternionsFlat).
//
// Single-operation rows: one call per operation on {w, x, y, z} objects
// (quatkit), gl-matrix quats (Float32Array(4), its default) and three.js
// Quaternion objects, results written into a reused output object (except
// quatkit's fromAxisAngle, which has no `out` and returns a new object, and
// dot, a number); fromAxisAngle's axes are unit (gl-matrix and three.js
// assume it; quatkit normalizes any axis).
//
// Every row checks its output against a double-precision reference from the
// same inputs and reports the max absolute component error.  Times: the
// median, min and max of `reps` samples, each long enough (≥ 10 ms) that the
// clock does not matter.  The single operations (a few ns a call, where a
// page's wall clock is at the mercy of the scheduler) time the three
// libraries in turn within each repetition, and each repetition is the
// fastest of 4 runs of ≥ 5 ms (measureInterleaved).
import { createQuatkit } from 'quatkit';
import { quat, vec3, mat3, glMatrix } from 'gl-matrix';
import * as THREE from 'three';
import { singleOps } from './table.mjs';

// ---- inputs and the reference (double, plain formulas in x y z w) ----

/** Seeded xorshift, uniform in [0, 1). */
function rng(seed) {
  let s = seed >>> 0 || 1;
  return () => {
    s ^= s << 13;
    s >>>= 0;
    s ^= s >>> 17;
    s ^= s << 5;
    s >>>= 0;
    return s / 4294967296;
  };
}
function gaussian(u) {
  return () => Math.sqrt(-2 * Math.log(1 - u())) * Math.cos(2 * Math.PI * u());
}

const shapes = {
  rotate: [3, 0, 3], multiply: [4, 4, 4], slerp: [4, 4, 4], normalize: [4, 0, 4], toMat3: [4, 0, 9],
  conjugate: [4, 0, 4], inverse: [4, 0, 4], angularDistance: [4, 4, 1], fromMat3: [9, 0, 4], fromEuler: [3, 0, 4], toEuler: [4, 0, 3],
};
/** The operations whose quaternion results are compared up to sign (q and −q are one rotation; the libraries pick differently). */
const signFree = new Set(['fromMat3', 'fromEuler']);
/** The operations gl-matrix lacks (it has no quaternion → Euler angles). */
const noGlMatrix = new Set(['toEuler']);
const EULER = 'XYZ'; // intrinsic x, then y, then z: three.js's Euler order 'XYZ', gl-matrix's fromEuler order 'xyz'
const T = 0.3;

function randomQuat(g, target, at, k = 1) {
  const c = [g(), g(), g(), g()];
  const n = Math.hypot(...c);
  for (let i = 0; i < 4; ++i) target[at + i] = (k * c[i]) / n;
}

const ref = {
  mul(a, i, b, j, o, k) {
    const ax = a[i], ay = a[i + 1], az = a[i + 2], aw = a[i + 3], bx = b[j], by = b[j + 1], bz = b[j + 2], bw = b[j + 3];
    o[k] = aw * bx + ax * bw + ay * bz - az * by;
    o[k + 1] = aw * by - ax * bz + ay * bw + az * bx;
    o[k + 2] = aw * bz + ax * by - ay * bx + az * bw;
    o[k + 3] = aw * bw - ax * bx - ay * by - az * bz;
  },
  rotate(q, v, i, o, k) {
    const p = [v[i], v[i + 1], v[i + 2], 0], c = [-q[0], -q[1], -q[2], q[3]], t = [0, 0, 0, 0], r = [0, 0, 0, 0];
    ref.mul(q, 0, p, 0, t, 0);
    ref.mul(t, 0, c, 0, r, 0);
    o[k] = r[0];
    o[k + 1] = r[1];
    o[k + 2] = r[2];
  },
  unit(a, i) {
    const n = Math.sqrt(a[i] ** 2 + a[i + 1] ** 2 + a[i + 2] ** 2 + a[i + 3] ** 2);
    return [a[i] / n, a[i + 1] / n, a[i + 2] / n, a[i + 3] / n];
  },
  slerp(a0, i, b0, j, t, o, k) {
    const a = ref.unit(a0, i), b = ref.unit(b0, j);
    if (a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] < 0) for (let m = 0; m < 4; ++m) b[m] = -b[m];
    const s = Math.hypot(a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]);
    const d = Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2], a[3] - b[3]);
    const theta = 2 * Math.atan2(d, s);
    const ka = theta < 1e-9 ? 1 - t : Math.sin((1 - t) * theta) / Math.sin(theta);
    const kb = theta < 1e-9 ? t : Math.sin(t * theta) / Math.sin(theta);
    for (let m = 0; m < 4; ++m) o[k + m] = ka * a[m] + kb * b[m];
  },
  /** The rotation angle from a to b (unit), 4·atan2(‖a − b‖, ‖a + b‖) on one hemisphere. */
  angle(a, i, b, j) {
    const s = a[i] * b[j] + a[i + 1] * b[j + 1] + a[i + 2] * b[j + 2] + a[i + 3] * b[j + 3] < 0 ? -1 : 1;
    let d = 0, p = 0;
    for (let m = 0; m < 4; ++m) {
      d += (a[i + m] - s * b[j + m]) ** 2;
      p += (a[i + m] + s * b[j + m]) ** 2;
    }
    return 4 * Math.atan2(Math.sqrt(d), Math.sqrt(p));
  },
  /** Intrinsic XYZ: q = qx(a) · qy(b) · qz(c), x y z w. */
  fromEuler(e, i, o, k) {
    const h = (t) => [Math.cos(t / 2), Math.sin(t / 2)];
    const [ca, sa] = h(e[i]), [cb, sb] = h(e[i + 1]), [cc, sc] = h(e[i + 2]);
    const t = [0, 0, 0, 0];
    ref.mul([sa, 0, 0, ca], 0, [0, sb, 0, cb], 0, t, 0);
    ref.mul(t, 0, [0, 0, sc, cc], 0, o, k);
  },
  /** Intrinsic XYZ angles of a unit q from its matrix R = Rx(a) Ry(b) Rz(c): b = asin(R₀₂), a = atan2(−R₁₂, R₂₂), c = atan2(−R₀₁, R₀₀). */
  toEuler(q, i, o, k) {
    const m = new Float64Array(9);
    ref.toMat3(q, i, m, 0);
    o[k] = Math.atan2(-m[7], m[8]);
    o[k + 1] = Math.asin(Math.max(-1, Math.min(1, m[6])));
    o[k + 2] = Math.atan2(-m[3], m[0]);
  },
  toMat3(q0, i, m, k) {
    const [x, y, z, w] = ref.unit(q0, i);
    m.set([1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y),
      2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x),
      2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)], k);
  },
};

/** Inputs (rounded to the array type) and the reference output, for one operation, type and N. */
export function dataset(op, Kind, n) {
  const [sa, sb, so] = shapes[op];
  const u = rng(0x5eed + Object.keys(shapes).indexOf(op)), g = gaussian(u);
  const q = new Kind(4);
  randomQuat(g, q, 0);
  const a = new Kind(sa * n), b = new Kind(sb * n);
  const source = new Float64Array(4); // fromMat3: the matrices of random unit quaternions
  for (let i = 0; i < n; ++i) {
    if (op === 'fromEuler') for (let c = 0; c < 3; ++c) a[3 * i + c] = Math.PI * (2 * u() - 1);
    else if (sa === 3) for (let c = 0; c < 3; ++c) a[3 * i + c] = 2 * u() - 1;
    else if (sa === 9) {
      randomQuat(g, source, 0);
      ref.toMat3(source, 0, a, 9 * i);
    } else randomQuat(g, a, 4 * i, op === 'normalize' ? 0.5 + 1.5 * u() : 1);
    if (sb === 4) randomQuat(g, b, 4 * i);
  }
  const expected = new Float64Array(so * n);
  const t = Kind === Float32Array ? Math.fround(T) : T;
  for (let i = 0; i < n; ++i) {
    if (op === 'rotate') ref.rotate(q, a, 3 * i, expected, 3 * i);
    if (op === 'multiply') ref.mul(a, 4 * i, b, 4 * i, expected, 4 * i);
    if (op === 'slerp') ref.slerp(a, 4 * i, b, 4 * i, t, expected, 4 * i);
    if (op === 'normalize') expected.set(ref.unit(a, 4 * i), 4 * i);
    if (op === 'toMat3') ref.toMat3(a, 4 * i, expected, 9 * i);
    if (op === 'conjugate' || op === 'inverse') {
      const s2 = op === 'inverse' ? a[4 * i] ** 2 + a[4 * i + 1] ** 2 + a[4 * i + 2] ** 2 + a[4 * i + 3] ** 2 : 1;
      expected.set([-a[4 * i] / s2, -a[4 * i + 1] / s2, -a[4 * i + 2] / s2, a[4 * i + 3] / s2], 4 * i);
    }
    if (op === 'angularDistance') expected[i] = ref.angle(a, 4 * i, b, 4 * i);
    if (op === 'fromMat3') {
      const m = Array.from(a.subarray(9 * i, 9 * i + 9)); // the quaternion of the (rounded) matrix: Shepperd, trace branch or not
      const tr = m[0] + m[4] + m[8], r = [0, 0, 0, 0];
      if (tr > 0) {
        const w = Math.sqrt(1 + tr) / 2;
        r.splice(0, 4, (m[5] - m[7]) / (4 * w), (m[6] - m[2]) / (4 * w), (m[1] - m[3]) / (4 * w), w);
      } else {
        const j = m[0] >= m[4] && m[0] >= m[8] ? 0 : m[4] >= m[8] ? 1 : 2, j1 = (j + 1) % 3, j2 = (j + 2) % 3, at = (r0, c0) => m[3 * c0 + r0];
        const v = Math.sqrt(1 + at(j, j) - at(j1, j1) - at(j2, j2)) / 2;
        r[j] = v;
        r[j1] = (at(j1, j) + at(j, j1)) / (4 * v);
        r[j2] = (at(j2, j) + at(j, j2)) / (4 * v);
        r[3] = (at(j2, j1) - at(j1, j2)) / (4 * v);
      }
      expected.set(r, 4 * i);
    }
    if (op === 'fromEuler') ref.fromEuler(a, 3 * i, expected, 4 * i);
    if (op === 'toEuler') ref.toEuler(a, 4 * i, expected, 3 * i);
  }
  return { op, Kind, n, q, a, b, expected, out: new Kind(so * n) };
}

/**
 * toEuler's error, as the rotation its angles give against q (the largest
 * component difference up to sign): angles compared one by one are
 * ill-conditioned near gimbal lock (there only a sum or difference is
 * determined; two correct formulas then differ by ~1e-16 / cos b — 2.5e-13
 * in Chromium at 10⁶ random inputs, for quatkit and three.js alike), the
 * rotation they describe is not.
 */
function eulerRotationError(angles, quats) {
  let e = 0;
  const back = new Float64Array(4);
  for (let i = 0; 3 * i < angles.length; ++i) {
    ref.fromEuler(angles, 3 * i, back, 0);
    const unit = ref.unit(quats, 4 * i);
    const s = back[3] * unit[3] + back[0] * unit[0] + back[1] * unit[1] + back[2] * unit[2] < 0 ? -1 : 1;
    for (let m = 0; m < 4; ++m) {
      const d = Math.abs(back[m] - s * unit[m]);
      if (!(d <= e)) e = Number.isNaN(d) ? Infinity : d;
    }
  }
  return e;
}

function maxError(out, expected, anySign = false) {
  let e = 0;
  for (let k = 0; k < expected.length; ++k) {
    // Up to sign: each quaternion's result against ±expected, whichever its w is nearer.
    const s = anySign && Math.abs(out[k - (k % 4) + 3] + expected[k - (k % 4) + 3]) < Math.abs(out[k - (k % 4) + 3] - expected[k - (k % 4) + 3]) ? -1 : 1;
    const d = Math.abs(out[k] - s * expected[k]);
    if (!(d <= e)) e = Number.isNaN(d) ? Infinity : d;
  }
  return e;
}

// ---- the batch kernels of each library, on one dataset ----

/** quatkit on heap arrays: inputs copied into HeapArrays once, outside the timing. */
function quatkitHeap(qk, d) {
  const alloc = d.Kind === Float32Array ? qk.allocF32 : qk.allocF64;
  const heap = (x) => {
    const h = alloc(x.length);
    h.array.set(x);
    return h;
  };
  const a = heap(d.a), b = d.b.length > 0 ? heap(d.b) : null, out = alloc(d.out.length);
  const q = { x: d.q[0], y: d.q[1], z: d.q[2], w: d.q[3] };
  const o = { order: 'xyzw', out };
  const run = {
    rotate: () => qk.rotateVectors(q, a, o),
    multiply: () => qk.multiplyPairs(a, b, o),
    slerp: () => qk.slerpPairs(a, b, T, o),
    normalize: () => qk.normalizeArray(a, o),
    toMat3: () => qk.toMat3Array(a, o),
    conjugate: () => qk.conjugateArray(a, o),
    inverse: () => qk.inverseArray(a, o),
    angularDistance: () => qk.angularDistancePairs(a, b, o),
    fromMat3: () => qk.fromMat3Array(a, o),
    fromEuler: () => qk.fromEulerArray(a, EULER, o),
    toEuler: () => qk.toEulerArray(a, EULER, o),
  }[d.op];
  return {
    run,
    result: () => out.array,
    dispose: () => [a, b, out].forEach((h) => h?.dispose()),
  };
}

/** quatkit on ordinary typed arrays (copy in, copy out on each call). */
function quatkitTyped(qk, d) {
  const q = { x: d.q[0], y: d.q[1], z: d.q[2], w: d.q[3] };
  const o = { order: 'xyzw', out: d.out };
  const run = {
    rotate: () => qk.rotateVectors(q, d.a, o),
    multiply: () => qk.multiplyPairs(d.a, d.b, o),
    slerp: () => qk.slerpPairs(d.a, d.b, T, o),
    normalize: () => qk.normalizeArray(d.a, o),
    toMat3: () => qk.toMat3Array(d.a, o),
    conjugate: () => qk.conjugateArray(d.a, o),
    inverse: () => qk.inverseArray(d.a, o),
    angularDistance: () => qk.angularDistancePairs(d.a, d.b, o),
    fromMat3: () => qk.fromMat3Array(d.a, o),
    fromEuler: () => qk.fromEulerArray(d.a, EULER, o),
    toEuler: () => qk.toEulerArray(d.a, EULER, o),
  }[d.op];
  return { run, result: () => d.out };
}

function glmatrix(d) {
  const { a, b, out, n } = d;
  const Scratch = d.Kind; // gl-matrix's scratch objects in the data's precision
  const q = Scratch.from(d.q), v = new Scratch(3), p = new Scratch(4), r = new Scratch(4), m = new Scratch(9);
  const run = {
    rotate() {
      for (let i = 0, k = 0; i < n; ++i, k += 3) {
        v[0] = a[k]; v[1] = a[k + 1]; v[2] = a[k + 2];
        vec3.transformQuat(v, v, q);
        out[k] = v[0]; out[k + 1] = v[1]; out[k + 2] = v[2];
      }
    },
    multiply() {
      for (let i = 0, k = 0; i < n; ++i, k += 4) {
        p[0] = a[k]; p[1] = a[k + 1]; p[2] = a[k + 2]; p[3] = a[k + 3];
        r[0] = b[k]; r[1] = b[k + 1]; r[2] = b[k + 2]; r[3] = b[k + 3];
        quat.multiply(p, p, r);
        out[k] = p[0]; out[k + 1] = p[1]; out[k + 2] = p[2]; out[k + 3] = p[3];
      }
    },
    slerp() {
      for (let i = 0, k = 0; i < n; ++i, k += 4) {
        p[0] = a[k]; p[1] = a[k + 1]; p[2] = a[k + 2]; p[3] = a[k + 3];
        r[0] = b[k]; r[1] = b[k + 1]; r[2] = b[k + 2]; r[3] = b[k + 3];
        quat.slerp(p, p, r, T);
        out[k] = p[0]; out[k + 1] = p[1]; out[k + 2] = p[2]; out[k + 3] = p[3];
      }
    },
    normalize() {
      for (let i = 0, k = 0; i < n; ++i, k += 4) {
        p[0] = a[k]; p[1] = a[k + 1]; p[2] = a[k + 2]; p[3] = a[k + 3];
        quat.normalize(p, p);
        out[k] = p[0]; out[k + 1] = p[1]; out[k + 2] = p[2]; out[k + 3] = p[3];
      }
    },
    toMat3() {
      for (let i = 0; i < n; ++i) {
        const k = 4 * i;
        p[0] = a[k]; p[1] = a[k + 1]; p[2] = a[k + 2]; p[3] = a[k + 3];
        mat3.fromQuat(m, p);
        out.set(m, 9 * i);
      }
    },
    conjugate() {
      for (let i = 0, k = 0; i < n; ++i, k += 4) {
        p[0] = a[k]; p[1] = a[k + 1]; p[2] = a[k + 2]; p[3] = a[k + 3];
        quat.conjugate(p, p);
        out[k] = p[0]; out[k + 1] = p[1]; out[k + 2] = p[2]; out[k + 3] = p[3];
      }
    },
    inverse() {
      for (let i = 0, k = 0; i < n; ++i, k += 4) {
        p[0] = a[k]; p[1] = a[k + 1]; p[2] = a[k + 2]; p[3] = a[k + 3];
        quat.invert(p, p);
        out[k] = p[0]; out[k + 1] = p[1]; out[k + 2] = p[2]; out[k + 3] = p[3];
      }
    },
    angularDistance() {
      for (let i = 0, k = 0; i < n; ++i, k += 4) {
        p[0] = a[k]; p[1] = a[k + 1]; p[2] = a[k + 2]; p[3] = a[k + 3];
        r[0] = b[k]; r[1] = b[k + 1]; r[2] = b[k + 2]; r[3] = b[k + 3];
        out[i] = quat.getAngle(p, r);
      }
    },
    fromMat3() {
      for (let i = 0, k = 0; i < n; ++i, k += 9) {
        for (let c = 0; c < 9; ++c) m[c] = a[k + c];
        quat.fromMat3(p, m);
        out[4 * i] = p[0]; out[4 * i + 1] = p[1]; out[4 * i + 2] = p[2]; out[4 * i + 3] = p[3];
      }
    },
    fromEuler() {
      const D = 180 / Math.PI; // gl-matrix takes degrees
      for (let i = 0, k = 0; i < n; ++i, k += 3) {
        quat.fromEuler(p, a[k] * D, a[k + 1] * D, a[k + 2] * D, 'xyz');
        out[4 * i] = p[0]; out[4 * i + 1] = p[1]; out[4 * i + 2] = p[2]; out[4 * i + 3] = p[3];
      }
    },
  }[d.op];
  return { run, result: () => out };
}

function three(d) {
  const { a, b, out, n } = d;
  const q = new THREE.Quaternion().fromArray(d.q), v = new THREE.Vector3(), p = new THREE.Quaternion();
  const m4 = new THREE.Matrix4(), m3 = new THREE.Matrix3(), p2 = new THREE.Quaternion(), e = new THREE.Euler();
  const run = {
    rotate() {
      for (let i = 0, k = 0; i < n; ++i, k += 3) v.fromArray(a, k).applyQuaternion(q).toArray(out, k);
    },
    multiply() {
      for (let k = 0; k < 4 * n; k += 4) THREE.Quaternion.multiplyQuaternionsFlat(out, k, a, k, b, k);
    },
    slerp() {
      for (let k = 0; k < 4 * n; k += 4) THREE.Quaternion.slerpFlat(out, k, a, k, b, k, T);
    },
    normalize() {
      for (let k = 0; k < 4 * n; k += 4) p.fromArray(a, k).normalize().toArray(out, k);
    },
    toMat3() {
      for (let i = 0; i < n; ++i) m3.setFromMatrix4(m4.makeRotationFromQuaternion(p.fromArray(a, 4 * i))).toArray(out, 9 * i);
    },
    conjugate() {
      for (let k = 0; k < 4 * n; k += 4) p.fromArray(a, k).conjugate().toArray(out, k);
    },
    inverse() {
      for (let k = 0; k < 4 * n; k += 4) p.fromArray(a, k).invert().toArray(out, k); // three.js's invert is the conjugate: unit quaternions
    },
    angularDistance() {
      for (let i = 0; i < n; ++i) out[i] = p.fromArray(a, 4 * i).angleTo(p2.fromArray(b, 4 * i));
    },
    fromMat3() {
      for (let i = 0; i < n; ++i) p.setFromRotationMatrix(m4.setFromMatrix3(m3.fromArray(a, 9 * i))).toArray(out, 4 * i);
    },
    fromEuler() {
      for (let i = 0, k = 0; i < n; ++i, k += 3) p.setFromEuler(e.set(a[k], a[k + 1], a[k + 2], EULER)).toArray(out, 4 * i);
    },
    toEuler() {
      for (let i = 0; i < n; ++i) {
        e.setFromQuaternion(p.fromArray(a, 4 * i), EULER);
        out[3 * i] = e.x; out[3 * i + 1] = e.y; out[3 * i + 2] = e.z;
      }
    },
  }[d.op];
  return { run, result: () => out };
}

// ---- single-operation API: one call per operation ----

const M = 1024; // inputs cycled through per sample: in cache, not constant-foldable

function singleInputs() {
  const u = rng(0x51), g = gaussian(u);
  const A = new Float64Array(4 * M), B = new Float64Array(4 * M), V = new Float64Array(3 * M), q = new Float64Array(4);
  const U = new Float64Array(3 * M), ANG = new Float64Array(M); // fromAxisAngle: unit axes (gl-matrix and three.js assume them), angles in [−π, π)
  randomQuat(g, q, 0);
  for (let i = 0; i < M; ++i) {
    randomQuat(g, A, 4 * i, 0.5 + 1.5 * u()); // non-unit: normalize has work to do; the others normalize first
    randomQuat(g, B, 4 * i);
    for (let c = 0; c < 3; ++c) V[3 * i + c] = 2 * u() - 1;
    const axis = [g(), g(), g()], n = Math.hypot(...axis);
    for (let c = 0; c < 3; ++c) U[3 * i + c] = axis[c] / n;
    ANG[i] = 2 * Math.PI * u() - Math.PI;
  }
  for (let i = 0; i < 4 * M; i += 4) { // the unit inputs of multiply, rotate and slerp
    const un = ref.unit(A, i);
    for (let c = 0; c < 4; ++c) A[i + c] = un[c];
  }
  return { A, B, V, q, U, ANG };
}

/** The single-op cases of one library: op → { run() (M calls), results() (M outputs, flat x y z w / x y z) }. */
function singleCases(lib, qk, s, normInputs) {
  const { A, B, V, q, U, ANG } = s;
  const rows = {};
  const N = normInputs; // normalize's non-unit inputs
  if (lib === 'quatkit') {
    const obj = (F, i) => ({ w: F[i + 3], x: F[i], y: F[i + 1], z: F[i + 2] });
    const a = [], b = [], v = [], nq = [], qq = obj(q, 0);
    for (let i = 0; i < M; ++i) {
      a.push(obj(A, 4 * i));
      b.push(obj(B, 4 * i));
      nq.push(obj(N, 4 * i));
      v.push({ x: V[3 * i], y: V[3 * i + 1], z: V[3 * i + 2] });
    }
    const o = { w: 0, x: 0, y: 0, z: 0 }, ov = { x: 0, y: 0, z: 0 };
    rows.multiply = { run: () => { for (let i = 0; i < M; ++i) qk.multiply(a[i], b[i], o); }, one: (i) => (qk.multiply(a[i], b[i], o), [o.x, o.y, o.z, o.w]) };
    rows.rotate = { run: () => { for (let i = 0; i < M; ++i) qk.rotate(qq, v[i], ov); }, one: (i) => (qk.rotate(qq, v[i], ov), [ov.x, ov.y, ov.z]) };
    rows.normalize = { run: () => { for (let i = 0; i < M; ++i) qk.normalize(nq[i], o); }, one: (i) => (qk.normalize(nq[i], o), [o.x, o.y, o.z, o.w]) };
    rows.slerp = { run: () => { for (let i = 0; i < M; ++i) qk.slerp(a[i], b[i], T, o); }, one: (i) => (qk.slerp(a[i], b[i], T, o), [o.x, o.y, o.z, o.w]) };
    rows.conjugate = { run: () => { for (let i = 0; i < M; ++i) qk.conjugate(a[i], o); }, one: (i) => (qk.conjugate(a[i], o), [o.x, o.y, o.z, o.w]) };
    rows.inverse = { run: () => { for (let i = 0; i < M; ++i) qk.inverse(a[i], o); }, one: (i) => (qk.inverse(a[i], o), [o.x, o.y, o.z, o.w]) };
    const d = new Float64Array(1), axes = [];
    for (let i = 0; i < M; ++i) axes.push({ x: U[3 * i], y: U[3 * i + 1], z: U[3 * i + 2] });
    rows.dot = { run: () => { for (let i = 0; i < M; ++i) d[0] += qk.dot(a[i], b[i]); }, one: (i) => [qk.dot(a[i], b[i])] };
    rows.fromAxisAngle = { run: () => { for (let i = 0; i < M; ++i) qk.fromAxisAngle(axes[i], ANG[i]); }, one: (i) => { const r = qk.fromAxisAngle(axes[i], ANG[i]); return [r.x, r.y, r.z, r.w]; } };
  } else if (lib === 'gl-matrix') {
    const a = [], b = [], v = [], nq = [], qq = quat.fromValues(q[0], q[1], q[2], q[3]);
    for (let i = 0; i < M; ++i) {
      a.push(quat.fromValues(A[4 * i], A[4 * i + 1], A[4 * i + 2], A[4 * i + 3]));
      b.push(quat.fromValues(B[4 * i], B[4 * i + 1], B[4 * i + 2], B[4 * i + 3]));
      nq.push(quat.fromValues(N[4 * i], N[4 * i + 1], N[4 * i + 2], N[4 * i + 3]));
      v.push(vec3.fromValues(V[3 * i], V[3 * i + 1], V[3 * i + 2]));
    }
    const o = quat.create(), ov = vec3.create();
    rows.multiply = { run: () => { for (let i = 0; i < M; ++i) quat.multiply(o, a[i], b[i]); }, one: (i) => [...quat.multiply(o, a[i], b[i])] };
    rows.rotate = { run: () => { for (let i = 0; i < M; ++i) vec3.transformQuat(ov, v[i], qq); }, one: (i) => [...vec3.transformQuat(ov, v[i], qq)] };
    rows.normalize = { run: () => { for (let i = 0; i < M; ++i) quat.normalize(o, nq[i]); }, one: (i) => [...quat.normalize(o, nq[i])] };
    rows.slerp = { run: () => { for (let i = 0; i < M; ++i) quat.slerp(o, a[i], b[i], T); }, one: (i) => [...quat.slerp(o, a[i], b[i], T)] };
    rows.conjugate = { run: () => { for (let i = 0; i < M; ++i) quat.conjugate(o, a[i]); }, one: (i) => [...quat.conjugate(o, a[i])] };
    rows.inverse = { run: () => { for (let i = 0; i < M; ++i) quat.invert(o, a[i]); }, one: (i) => [...quat.invert(o, a[i])] };
    const d = new Float64Array(1), axes = [];
    for (let i = 0; i < M; ++i) axes.push(vec3.fromValues(U[3 * i], U[3 * i + 1], U[3 * i + 2]));
    rows.dot = { run: () => { for (let i = 0; i < M; ++i) d[0] += quat.dot(a[i], b[i]); }, one: (i) => [quat.dot(a[i], b[i])] };
    rows.fromAxisAngle = { run: () => { for (let i = 0; i < M; ++i) quat.setAxisAngle(o, axes[i], ANG[i]); }, one: (i) => [...quat.setAxisAngle(o, axes[i], ANG[i])] };
  } else {
    const a = [], b = [], v = [], nq = [], qq = new THREE.Quaternion().fromArray(q);
    for (let i = 0; i < M; ++i) {
      a.push(new THREE.Quaternion().fromArray(A, 4 * i));
      b.push(new THREE.Quaternion().fromArray(B, 4 * i));
      nq.push(new THREE.Quaternion().fromArray(N, 4 * i));
      v.push(new THREE.Vector3().fromArray(V, 3 * i));
    }
    const o = new THREE.Quaternion(), ov = new THREE.Vector3();
    rows.multiply = { run: () => { for (let i = 0; i < M; ++i) o.multiplyQuaternions(a[i], b[i]); }, one: (i) => o.multiplyQuaternions(a[i], b[i]).toArray() };
    rows.rotate = { run: () => { for (let i = 0; i < M; ++i) ov.copy(v[i]).applyQuaternion(qq); }, one: (i) => ov.copy(v[i]).applyQuaternion(qq).toArray() };
    rows.normalize = { run: () => { for (let i = 0; i < M; ++i) o.copy(nq[i]).normalize(); }, one: (i) => o.copy(nq[i]).normalize().toArray() };
    rows.slerp = { run: () => { for (let i = 0; i < M; ++i) o.slerpQuaternions(a[i], b[i], T); }, one: (i) => o.slerpQuaternions(a[i], b[i], T).toArray() };
    // three.js's invert() is its conjugate (it assumes a unit quaternion, as the inputs here are).
    rows.conjugate = { run: () => { for (let i = 0; i < M; ++i) o.copy(a[i]).conjugate(); }, one: (i) => o.copy(a[i]).conjugate().toArray() };
    rows.inverse = { run: () => { for (let i = 0; i < M; ++i) o.copy(a[i]).invert(); }, one: (i) => o.copy(a[i]).invert().toArray() };
    const d = new Float64Array(1), axes = [];
    for (let i = 0; i < M; ++i) axes.push(new THREE.Vector3().fromArray(U, 3 * i));
    rows.dot = { run: () => { for (let i = 0; i < M; ++i) d[0] += a[i].dot(b[i]); }, one: (i) => [a[i].dot(b[i])] };
    rows.fromAxisAngle = { run: () => { for (let i = 0; i < M; ++i) o.setFromAxisAngle(axes[i], ANG[i]); }, one: (i) => o.setFromAxisAngle(axes[i], ANG[i]).toArray() };
  }
  return rows;
}

function singleExpected(s, N) {
  const { A, B, V, q, U, ANG } = s;
  const e = { multiply: new Float64Array(4 * M), rotate: new Float64Array(3 * M), normalize: new Float64Array(4 * M), slerp: new Float64Array(4 * M),
    conjugate: new Float64Array(4 * M), inverse: new Float64Array(4 * M), dot: new Float64Array(M), fromAxisAngle: new Float64Array(4 * M) };
  for (let i = 0; i < M; ++i) {
    const k = 4 * i, n2 = A[k] ** 2 + A[k + 1] ** 2 + A[k + 2] ** 2 + A[k + 3] ** 2;
    e.conjugate.set([-A[k], -A[k + 1], -A[k + 2], A[k + 3]], k);
    e.inverse.set([-A[k] / n2, -A[k + 1] / n2, -A[k + 2] / n2, A[k + 3] / n2], k);
    e.dot[i] = A[k] * B[k] + A[k + 1] * B[k + 1] + A[k + 2] * B[k + 2] + A[k + 3] * B[k + 3];
    const h = ANG[i] / 2, sh = Math.sin(h);
    e.fromAxisAngle.set([sh * U[3 * i], sh * U[3 * i + 1], sh * U[3 * i + 2], Math.cos(h)], k);
    ref.mul(A, 4 * i, B, 4 * i, e.multiply, 4 * i);
    ref.rotate(q, V, 3 * i, e.rotate, 3 * i);
    e.normalize.set(ref.unit(N, 4 * i), 4 * i);
    ref.slerp(A, 4 * i, B, 4 * i, T, e.slerp, 4 * i);
  }
  return e;
}

// ---- timing ----

// In Node, process CPU time, not wall time: the machine is shared (2 cores,
// other jobs), and time spent descheduled is not the library's.  A browser
// has no CPU clock: there, performance.now() (wall time; its coarsened
// resolution, 0.1 ms in Chromium, is why samples last ≥ 10 ms).  Nanoseconds.
export const defaultClock =
  typeof process !== 'undefined' && typeof process.cpuUsage === 'function'
    ? () => {
        const u = process.cpuUsage();
        return (u.user + u.system) * 1000;
      }
    : () => performance.now() * 1e6;

/** ns per element: median, min and max of `reps` samples of ≥ `sampleNs` each. */
function measure(run, elements, reps, now, sampleNs = 10e6) {
  const iters = calibrate(run, now, sampleNs);
  const samples = [];
  for (let r = 0; r < reps; ++r) samples.push(sample(run, iters, now) / (iters * elements));
  return summary(samples, reps);
}
/** Warms `run` up (the JIT optimizes each library's loop before anything counts); the runs per sample of ≥ `sampleNs`. */
function calibrate(run, now, sampleNs) {
  for (let k = 0, t0 = now(); k < 5 || now() - t0 < 50e6; ++k) run();
  let iters = 1;
  for (;;) {
    const t0 = now();
    for (let k = 0; k < iters; ++k) run();
    const dt = now() - t0;
    if (dt >= sampleNs) return iters;
    iters = dt > 0 ? Math.max(iters * 2, Math.ceil((iters * sampleNs * 1.2) / dt)) : iters * 8;
  }
}
/** ns of `iters` runs. */
function sample(run, iters, now) {
  const t0 = now();
  for (let k = 0; k < iters; ++k) run();
  return now() - t0;
}
function summary(samples, reps) {
  samples.sort((x, y) => x - y);
  return { median: samples[samples.length >> 1], min: samples[0], max: samples[samples.length - 1], reps };
}
/**
 * The single-op rows of one operation, the libraries timed in turn within
 * each repetition (a change of load in the run falls on all of them alike),
 * each repetition the fastest of `parts` short runs: a page's clock is wall
 * time, and being descheduled only ever adds to it.  ns per call.
 */
function measureInterleaved(runs, elements, reps, now, sampleNs = 20e6, parts = 4) {
  const partNs = sampleNs / parts;
  const iters = runs.map((run) => calibrate(run, now, partNs));
  const samples = runs.map(() => []);
  for (let r = 0; r < reps; ++r) {
    runs.forEach((run, l) => {
      for (;;) {
        let best = Infinity;
        for (let p = 0; p < parts; ++p) best = Math.min(best, sample(run, iters[l], now));
        // Calibrated while descheduled, a part can be too short for the clock (a page's ticks are 0.1 ms): longer, and again.
        if (best >= partNs / 2) {
          samples[l].push(best / (iters[l] * elements));
          break;
        }
        iters[l] *= 2;
      }
    });
  }
  return samples.map((s) => summary(s, reps));
}

/** Error bounds: quatkit's stated accuracy, looser for the peers (they still catch a wrong layout). */
export function bound(lib, kind) {
  if (lib.startsWith('quatkit')) return kind === 'f32' ? 1e-6 : 1e-14;
  return kind === 'f32' ? 1e-4 : 1e-10;
}

/**
 * Runs the JS benchmarks.  `check`: no timing, only the error of every row
 * (tiny N).  `ops`: the batch operations to run (default all).  `clock`: ns now (defaultClock); `yieldEvery`: awaited after each
 * row (a page uses it to repaint).  Returns rows {group, op, kind, n, lib,
 * median, min, max, reps, error, bound}.
 */
export async function runJsBench({
  sizes = [100, 1000, 1000000],
  reps = 7,
  check = false,
  groups = ['f32', 'f64', 'single'],
  ops = Object.keys(shapes),
  log = () => {},
  clock = defaultClock,
  yieldEvery = async () => {},
} = {}) {
  const qk = await createQuatkit();
  const rows = [];
  const record = async (row, run, result, expected, elements, inputs) => {
    run();
    const error = row.group === 'batch' && row.op === 'toEuler' ? eulerRotationError(result(), inputs)
      : maxError(result(), expected, row.group === 'batch' && signFree.has(row.op));
    const timing = check ? {} : measure(run, elements, reps, clock);
    const r = { ...row, ...timing, error, bound: bound(row.lib, row.kind) };
    rows.push(r);
    log(r);
    await yieldEvery();
  };
  for (const [kind, Kind] of [['f32', Float32Array], ['f64', Float64Array]]) {
    if (!groups.includes(kind)) continue;
    glMatrix.setMatrixArrayType(Kind);
    for (const op of Object.keys(shapes).filter((o) => ops.includes(o))) {
      for (const n of sizes) {
        const d = dataset(op, Kind, n);
        const libs = [['quatkit heap', () => quatkitHeap(qk, d)], ['quatkit typed', () => quatkitTyped(qk, d)], ['gl-matrix', () => glmatrix(d)], ['three', () => three(d)]]
          .filter(([lib]) => lib !== 'gl-matrix' || !noGlMatrix.has(op));
        for (const [lib, make] of libs) {
          const c = make();
          d.out.fill(NaN);
          await record({ group: 'batch', op, kind, n, lib }, c.run, c.result, d.expected, n, d.a);
          c.dispose?.();
        }
      }
    }
  }
  if (!groups.includes('single')) return { rows, build: qk.build };
  glMatrix.setMatrixArrayType(Float32Array);
  const s = singleInputs();
  const normInputs = new Float64Array(4 * M);
  { const u = rng(0x52), g = gaussian(u); for (let i = 0; i < M; ++i) randomQuat(g, normInputs, 4 * i, 0.5 + 1.5 * u()); }
  const expected = singleExpected(s, normInputs);
  const libs = ['quatkit', 'gl-matrix', 'three'];
  const cases = libs.map((lib) => singleCases(lib, qk, s, normInputs));
  for (const op of singleOps) {
    const width = op === 'rotate' ? 3 : op === 'dot' ? 1 : 4;
    const timings = check ? libs.map(() => ({})) : measureInterleaved(cases.map((c) => c[op].run), M, reps, clock);
    for (const [l, lib] of libs.entries()) {
      const c = cases[l][op];
      const got = new Float64Array(width * M);
      for (let i = 0; i < M; ++i) got.set(c.one(i), width * i);
      // gl-matrix's single-op rows store Float32Array quats (its default): judged by the float bound.
      const kind = lib === 'gl-matrix' ? 'f32' : 'f64';
      const r = { group: 'single', op, kind, n: 1, lib, ...timings[l], error: maxError(got, expected[op], false), bound: bound(lib, kind) };
      rows.push(r);
      log(r);
      await yieldEvery();
    }
  }
  return { rows, build: qk.build };
}

// CLI: `node bench/js/bench.mjs [--check] [--only=f32,f64,single] [--ops=rotate,…] [--reps=N]`;
// prints JSON rows (or, with --check, one line per row and exit status 1 on
// an error above its bound).  bench/run.mjs runs each group in its own
// process, so one library's types do not make another's code polymorphic.
if (typeof process !== 'undefined' && import.meta.url === `file://${process.argv[1]}`) {
  const arg = (name) => process.argv.find((a) => a.startsWith(`--${name}=`))?.slice(name.length + 3);
  const check = process.argv.includes('--check');
  const options = { check, sizes: check ? [7] : [100, 1000, 1000000] };
  if (arg('only')) options.groups = arg('only').split(',');
  if (arg('reps')) options.reps = Number(arg('reps'));
  if (arg('ops')) options.ops = arg('ops').split(',');
  const { rows, build } = await runJsBench(options);
  if (check) {
    let failed = 0;
    for (const r of rows) {
      const ok = r.error <= r.bound;
      failed += !ok;
      console.log(`${r.group} ${r.op} ${r.kind} ${r.lib}: max error ${r.error.toExponential(2)} (bound ${r.bound}) ${ok ? 'ok' : 'FAIL'}`);
    }
    process.exit(failed === 0 ? 0 : 1);
  }
  console.log(JSON.stringify({ build, rows }));
}
