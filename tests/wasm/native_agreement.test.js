// Native ↔ wasm agreement: the same operations on the same seeded inputs,
// computed by the npm package (both builds: SIMD and scalar) and by the core
// compiled natively with g++ (build/native/tests/wasm/native_reference), must
// give the same doubles bit for bit — or, where the two builds' sin, cos,
// atan2, exp, log or hypot differ (in the wasm: the JS engine's Math for the
// first five, wasm/src/js_math.c, and musl's hypot; natively: glibc), stay
// within a stated ulp bound, measured here and printed per operation.
//
// Error paths agree too: an input the core rejects is rejected by both, with
// the same error code (and where the native core's unchecked form overflows
// to ±inf, the wasm API must report errc non_finite instead).
//
// ulp measure: for a result with several components (quaternion, vector,
// matrix, angles), the largest componentwise difference in units of the ulp
// of the largest component — the norm-wise error, which does not blow up for
// a component that happens to be nearly zero.  `exact` counts the cases whose
// every component has the same bits (−0 and +0 distinguished).
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { createQuatkit, QuatkitError } from 'quatkit';
import { createRng } from './support/rng.js';
import { sameBits } from './support/close.js';
import { nativeReferencePath, nativeReferenceExists, runNative, D, F, I, S, Q, V, list } from './support/native.js';

const skip = nativeReferenceExists
  ? false
  : `the native reference program is not built (expected at ${nativeReferencePath}; ` +
    '`npm test` builds it in build/native — or `cmake --build build/native --target native_reference`)';

const CASES = 600; // per operation (the batch operations: per order and precision, each a whole array)

// Worst ulp allowed per operation (norm-wise, see above).  0 = bit-exact:
// everything built from +, −, ×, ÷ and sqrt (correctly rounded in both C
// libraries) agrees bit for bit.  Only operations that call sin, cos, atan2,
// exp or log have a bound: twice the worst measured (Emscripten 3.1.6 musl vs
// Debian 12 glibc 2.36, seeds 0x9a7e, 0x1234, 0x777 of this suite), given
// after each; with the engine's Math in the wasm (Node 20's V8, 2026-12-17)
// every worst stayed within its bound (e.g. slerp 3.5, toEuler 8, pow 8).  QUATKIT_MEASURE_ULP=1 lifts every bound, to re-measure.
const bounds = {
  fromAxisAngle: 2, // measured 1
  toAxisAngle: 2, // 1
  slerp: 9, // 4.5
  squad: 8, // 4: three slerps
  squadControlPoint: 4, // 2
  exp: 4, // 2
  log: 4, // 2
  pow: 26, // 13: exp(t · log q) compounds both
  toRotationVector: 6, // 3
  fromRotationVector: 2, // 1
  fromEuler: 4, // 2
  toEuler: 16, // 8: near gimbal lock the outer angles are ill-conditioned
  angularDistance: 2, // 1
  angle: 2, // 1 (as toAxisAngle: one atan2)
  randomRotation: 2, // 1
  integrate: 4, // 2
  angularVelocity: 6, // 3
};
for (const type of ['f64', 'f32']) {
  for (const order of ['wxyz', 'xyzw']) {
    bounds[`slerpPairs ${type} ${order}`] = 6; // 3
    bounds[`slerpPairs (t per pair) ${type} ${order}`] = 6; // 3
  }
}
const measuring = process.env.QUATKIT_MEASURE_ULP === '1';
const boundOf = (name) => (measuring ? Infinity : bounds[name] ?? 0);

const SEQUENCES = ['xyz', 'xzy', 'yxz', 'yzx', 'zxy', 'zyx', 'xyx', 'xzx', 'yxy', 'yzy', 'zxz', 'zyz'];
const ALL_SEQUENCES = [...SEQUENCES, ...SEQUENCES.map((s) => s.toUpperCase())];

// ---- inputs ----
const rng = createRng(0x9a7e);
const specialQuats = [
  { w: 1, x: 0, y: 0, z: 0 },
  { w: -1, x: 0, y: 0, z: 0 },
  { w: 0, x: 1, y: 0, z: 0 },
  { w: 0, x: 0, y: -1, z: 0 },
  { w: 0, x: 0, y: 0, z: 1 },
  { w: 0, x: 0.6, y: 0, z: -0.8 },
  { w: 0.5, x: 0.5, y: 0.5, z: 0.5 },
  { w: 1, x: -0, y: 0, z: -0 },
  { w: Math.SQRT1_2, x: 0, y: 0, z: Math.SQRT1_2 },
  { w: 1e-9, x: 0.6, y: 0.8, z: 0 }, // near 180°
  { w: -1e-12, x: 0, y: Math.SQRT1_2, z: Math.SQRT1_2 },
  { w: 1, x: 1e-10, y: -2e-10, z: 3e-10 }, // near identity
  { w: 1, x: 3e-17, y: 0, z: 0 },
  { w: 1e200, x: 2e200, y: -3e200, z: 1e199 }, // huge: norm must not overflow
  { w: 1e-200, x: -2e-200, y: 3e-200, z: 0 }, // tiny: norm must not underflow
  { w: 5e-320, x: 0, y: 0, z: 0 }, // subnormal
  { w: 3, x: -4, y: 12, z: 0 },
];
const pickFrom = (xs) => xs[rng.int(xs.length)];
/** Any non-zero quaternion: random unit, random non-unit, or a named edge case. */
const anyQuat = () => (rng.float() < 0.15 ? pickFrom(specialQuats) : rng.float() < 0.5 ? rng.unitQuat() : rng.quat());
/** A unit quaternion (for the operations that assume one), edge cases included. */
const unitQuat = () => {
  if (rng.float() < 0.15) {
    const q = pickFrom(specialQuats.slice(0, 13));
    const n = Math.hypot(q.w, q.x, q.y, q.z);
    return { w: q.w / n, x: q.x / n, y: q.y / n, z: q.z / n };
  }
  return rng.unitQuat();
};
const anyVec = () => (rng.float() < 0.1 ? pickFrom([{ x: 1, y: 0, z: 0 }, { x: 0, y: -0, z: 2 }, { x: 1e-300, y: 1e-300, z: 0 }]) : rng.vec3(rng.pick([1, 10, 1e-6, 1e6])));
const angle = () => rng.pick([() => rng.range(-Math.PI, Math.PI), () => rng.range(-20, 20), () => rng.pick([0, Math.PI, -Math.PI, Math.PI / 2, 1e-9, 2 * Math.PI])])();
const zeroQuat = { w: 0, x: 0, y: 0, z: 0 };
const negate = (q) => ({ w: -q.w, x: -q.x, y: -q.y, z: -q.z });

/** M_q of a unit q, column-major, computed here (an input for fromMat3 / fromMat4, not a result under test). */
function rotationMatrix({ w, x, y, z }) {
  return [1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y), 2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x), 2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)];
}

// ---- results as flat lists ----
const q4 = (q) => [q.w, q.x, q.y, q.z];
const v3 = (v) => [v.x, v.y, v.z];
const n1 = (x) => [x];

// Each operation: native request, wasm call (→ flat list), inputs.  An input
// list may include cases the core rejects (then both must reject, same code).
const operations = [
  // algebra: only +, −, ×, ÷ and sqrt (correctly rounded everywhere): bit-exact
  { name: 'multiply', inputs: () => [anyQuat(), anyQuat()], native: ([a, b]) => `multiply ${Q(a)} ${Q(b)}`, wasm: (qk, [a, b]) => q4(qk.multiply(a, b)) },
  { name: 'add', inputs: () => [anyQuat(), anyQuat()], native: ([a, b]) => `add ${Q(a)} ${Q(b)}`, wasm: (qk, [a, b]) => q4(qk.add(a, b)) },
  { name: 'subtract', inputs: () => [anyQuat(), anyQuat()], native: ([a, b]) => `subtract ${Q(a)} ${Q(b)}`, wasm: (qk, [a, b]) => q4(qk.subtract(a, b)) },
  { name: 'scale', inputs: () => [anyQuat(), rng.range(-3, 3)], native: ([a, k]) => `scale ${Q(a)} ${D(k)}`, wasm: (qk, [a, k]) => q4(qk.scale(a, k)) },
  { name: 'negate', inputs: () => [anyQuat()], native: ([a]) => `negate ${Q(a)}`, wasm: (qk, [a]) => q4(qk.negate(a)) },
  { name: 'divide', inputs: () => [anyQuat(), rng.pick([rng.range(0.1, 3), -rng.range(0.1, 3), 3, 1e-300])], native: ([a, k]) => `divide ${Q(a)} ${D(k)}`, wasm: (qk, [a, k]) => q4(qk.divide(a, k)) },
  { name: 'compose', inputs: () => [anyQuat(), anyQuat()], native: ([a, b]) => `compose ${Q(a)} ${Q(b)}`, wasm: (qk, [a, b]) => q4(qk.compose(a, b)) },
  { name: 'squaredNorm', inputs: () => [anyQuat()], native: ([a]) => `squared_norm ${Q(a)}`, wasm: (qk, [a]) => n1(qk.squaredNorm(a)) },
  { name: 'dot', inputs: () => [anyQuat(), anyQuat()], native: ([a, b]) => `dot ${Q(a)} ${Q(b)}`, wasm: (qk, [a, b]) => n1(qk.dot(a, b)) },
  { name: 'norm', inputs: () => [anyQuat()], native: ([a]) => `norm ${Q(a)}`, wasm: (qk, [a]) => n1(qk.norm(a)) },
  { name: 'conjugate', inputs: () => [anyQuat()], native: ([a]) => `conjugate ${Q(a)}`, wasm: (qk, [a]) => q4(qk.conjugate(a)) },
  { name: 'canonical', inputs: () => [anyQuat()], native: ([a]) => `canonical ${Q(a)}`, wasm: (qk, [a]) => q4(qk.canonical(a)) },
  { name: 'normalize', inputs: () => [rng.float() < 0.02 ? zeroQuat : anyQuat()], native: ([a]) => `normalize ${Q(a)}`, wasm: (qk, [a]) => q4(qk.normalize(a)) },
  { name: 'inverse', inputs: () => [rng.float() < 0.02 ? zeroQuat : anyQuat()], native: ([a]) => `inverse ${Q(a)}`, wasm: (qk, [a]) => q4(qk.inverse(a)) },
  // rotation of vectors
  { name: 'rotate', inputs: () => [unitQuat(), anyVec()], native: ([q, v]) => `rotate ${Q(q)} ${V(v)}`, wasm: (qk, [q, v]) => v3(qk.rotate(q, v)) },
  { name: 'rotateSandwich', inputs: () => [anyQuat(), anyVec()], native: ([q, v]) => `rotate_sandwich ${Q(q)} ${V(v)}`, wasm: (qk, [q, v]) => v3(qk.rotateSandwich(q, v)) },
  // axis–angle (sin, cos / atan2)
  {
    name: 'fromAxisAngle',
    inputs: () => [rng.float() < 0.02 ? { x: 0, y: 0, z: 0 } : anyVec(), angle()],
    native: ([axis, a]) => `from_axis_angle ${V(axis)} ${D(a)}`,
    wasm: (qk, [axis, a]) => q4(qk.fromAxisAngle(axis, a)),
  },
  {
    name: 'toAxisAngle',
    inputs: () => [anyQuat()],
    native: ([q]) => `to_axis_angle ${Q(q)}`,
    wasm: (qk, [q]) => {
      const r = qk.toAxisAngle(q);
      return [...v3(r.axis), r.angle];
    },
  },
  // matrices
  { name: 'toMat3', inputs: () => [unitQuat()], native: ([q]) => `to_mat3 ${Q(q)}`, wasm: (qk, [q]) => qk.toMat3(q) },
  { name: 'toMat4', inputs: () => [unitQuat()], native: ([q]) => `to_mat4 ${Q(q)}`, wasm: (qk, [q]) => qk.toMat4(q) },
  {
    name: 'fromMat3',
    // rotation matrices (M_q of a unit q, perturbed by a few ulp-sized terms), plus a reflection
    inputs: () => {
      if (rng.float() < 0.03) return [[-1, 0, 0, 0, 1, 0, 0, 0, 1]];
      return [rotationMatrix(unitQuat()).map((e) => e + rng.range(-1e-12, 1e-12))];
    },
    native: ([m]) => `from_mat3 ${list(m)}`,
    wasm: (qk, [m]) => q4(qk.fromMat3(m)),
  },
  {
    name: 'fromMat3Orthogonalized',
    inputs: () => [rng.float() < 0.02 ? new Array(9).fill(0) : Array.from(rng.f64(9, rng.pick([1, 100])))],
    native: ([m]) => `from_mat3_orthogonalized ${list(m)}`,
    wasm: (qk, [m]) => q4(qk.fromMat3Orthogonalized(m)),
  },
  {
    name: 'fromMat4',
    // the 3×3 block of a rotation, any translation; the bottom row is ignored by the core, so junk there too
    inputs: () => {
      const r = rotationMatrix(unitQuat()).map((e) => e + rng.range(-1e-12, 1e-12));
      const t = Array.from(rng.f64(3, 10)), junk = rng.float() < 0.2 ? Array.from(rng.f64(4, 5)) : [0, 0, 0, 1];
      return [[r[0], r[1], r[2], junk[0], r[3], r[4], r[5], junk[1], r[6], r[7], r[8], junk[2], t[0], t[1], t[2], junk[3]]];
    },
    native: ([m]) => `from_mat4 ${list(m)}`,
    wasm: (qk, [m]) => q4(qk.fromMat4(m)),
  },
  { name: 'orthogonalityError', inputs: () => [Array.from(rng.f64(9, rng.pick([1, 1e3])))], native: ([m]) => `orthogonality_error ${list(m)}`, wasm: (qk, [m]) => n1(qk.orthogonalityError(m)) },
  { name: 'determinant', inputs: () => [Array.from(rng.f64(9, rng.pick([1, 1e3])))], native: ([m]) => `determinant ${list(m)}`, wasm: (qk, [m]) => n1(qk.determinant(m)) },
  // interpolation
  {
    name: 'squad',
    inputs: () => [anyQuat(), anyQuat(), anyQuat(), anyQuat(), rng.pick([0, 1, rng.float()])],
    native: ([a, b, c, d, t]) => `squad ${Q(a)} ${Q(b)} ${Q(c)} ${Q(d)} ${D(t)}`,
    wasm: (qk, [a, b, c, d, t]) => q4(qk.squad(a, b, c, d, t)),
  },
  {
    name: 'squadControlPoint',
    inputs: () => [anyQuat(), anyQuat(), anyQuat()],
    native: ([a, b, c]) => `squad_control_point ${Q(a)} ${Q(b)} ${Q(c)}`,
    wasm: (qk, [a, b, c]) => q4(qk.squadControlPoint(a, b, c)),
  },
  {
    name: 'slerp',
    inputs: () => {
      const a = anyQuat();
      const b = rng.float() < 0.1 ? pickFrom([a, { w: -a.w, x: -a.x, y: -a.y, z: -a.z }, { w: a.w, x: a.x + 1e-9, y: a.y, z: a.z }]) : anyQuat();
      return [a, b, rng.pick([0, 1, 0.5, rng.float(), rng.range(-1, 2)]), rng.pick(['shortest', 'longest', 'as_given'])];
    },
    native: ([a, b, t, arc]) => `slerp ${Q(a)} ${Q(b)} ${D(t)} ${arc}`,
    wasm: (qk, [a, b, t, arc]) => q4(qk.slerp(a, b, t, arc)),
  },
  {
    name: 'nlerp',
    inputs: () => [anyQuat(), anyQuat(), rng.pick([0, 1, rng.float()]), rng.pick(['shortest', 'longest', 'as_given'])],
    native: ([a, b, t, arc]) => `nlerp ${Q(a)} ${Q(b)} ${D(t)} ${arc}`,
    wasm: (qk, [a, b, t, arc]) => q4(qk.nlerp(a, b, t, arc)),
  },
  // exp / log / pow, rotation vectors
  {
    name: 'exp',
    inputs: () => [rng.pick([() => anyQuat(), () => ({ w: rng.range(-2, 2), x: rng.range(-1e-5, 1e-5), y: rng.range(-1e-5, 1e-5), z: 0 })])()],
    native: ([q]) => `exp ${Q(q)}`,
    wasm: (qk, [q]) => q4(qk.exp(q)),
  },
  { name: 'log', inputs: () => [rng.float() < 0.02 ? zeroQuat : anyQuat()], native: ([q]) => `log ${Q(q)}`, wasm: (qk, [q]) => q4(qk.log(q)) },
  { name: 'pow', inputs: () => [anyQuat(), rng.pick([0, 1, 0.5, -1, rng.range(-3, 3)])], native: ([q, t]) => `pow ${Q(q)} ${D(t)}`, wasm: (qk, [q, t]) => q4(qk.pow(q, t)) },
  {
    name: 'toRotationVector',
    inputs: () => [rng.float() < 0.02 ? zeroQuat : anyQuat()],
    native: ([q]) => `to_rotation_vector ${Q(q)}`,
    wasm: (qk, [q]) => v3(qk.toRotationVector(q)),
  },
  {
    name: 'fromRotationVector',
    inputs: () => [rng.pick([() => rng.vec3(Math.PI), () => rng.vec3(1e-3), () => rng.vec3(30), () => ({ x: Math.PI, y: 0, z: 0 })])()],
    native: ([v]) => `from_rotation_vector ${V(v)}`,
    wasm: (qk, [v]) => q4(qk.fromRotationVector(v)),
  },
  // Euler angles, all 24 conventions
  {
    name: 'fromEuler',
    inputs: () => [[angle(), rng.pick([angle(), Math.PI / 2, -Math.PI / 2, 0, Math.PI]), angle()], rng.pick(ALL_SEQUENCES)],
    native: ([a, seq]) => `from_euler ${seq} ${list(a)}`,
    wasm: (qk, [a, seq]) => q4(qk.fromEuler(a, seq)),
  },
  {
    name: 'toEuler',
    inputs: () => [anyQuat(), rng.pick(ALL_SEQUENCES)],
    native: ([q, seq]) => `to_euler ${seq} ${Q(q)}`,
    wasm: (qk, [q, seq]) => {
      const r = qk.toEuler(q, seq);
      return [...r.angles, r.gimbalLock ? 1 : 0];
    },
  },
  // geometry
  { name: 'angularDistance', inputs: () => [anyQuat(), anyQuat()], native: ([a, b]) => `angular_distance ${Q(a)} ${Q(b)}`, wasm: (qk, [a, b]) => n1(qk.angularDistance(a, b)) },
  {
    name: 'fromTwoVectors',
    inputs: () => {
      const a = anyVec();
      return [a, rng.float() < 0.1 ? pickFrom([{ x: -a.x, y: -a.y, z: -a.z }, a, { x: 2 * a.x, y: 2 * a.y, z: 2 * a.z }]) : anyVec()];
    },
    native: ([a, b]) => `from_two_vectors ${V(a)} ${V(b)}`,
    wasm: (qk, [a, b]) => q4(qk.fromTwoVectors(a, b)),
  },
  { name: 'rotateInverse', inputs: () => [unitQuat(), anyVec()], native: ([q, v]) => `rotate_inverse ${Q(q)} ${V(v)}`, wasm: (qk, [q, v]) => v3(qk.rotateInverse(q, v)) },
  { name: 'angle', inputs: () => [anyQuat()], native: ([q]) => `angle ${Q(q)}`, wasm: (qk, [q]) => n1(qk.angle(q)) },
  { name: 'toMat3Normalized', inputs: () => [anyQuat()], native: ([q]) => `to_mat3_normalized ${Q(q)}`, wasm: (qk, [q]) => qk.toMat3Normalized(q) },
  {
    name: 'lookRotation',
    inputs: () => {
      const f = anyVec();
      return [f, rng.float() < 0.05 ? { x: 3 * f.x, y: 3 * f.y, z: 3 * f.z } : anyVec(), rng.pick(['-z', '+z'])];
    },
    native: ([f, u, axis]) => `look_rotation ${V(f)} ${V(u)} ${axis}`,
    wasm: (qk, [f, u, axis]) => q4(qk.lookRotation(f, u, axis)),
  },
  {
    name: 'swingTwist',
    inputs: () => [anyQuat(), rng.float() < 0.03 ? { x: 0, y: 0, z: 0 } : anyVec()],
    native: ([q, axis]) => `swing_twist ${Q(q)} ${V(axis)}`,
    wasm: (qk, [q, axis]) => {
      const r = qk.swingTwist(q, axis);
      return [...q4(r.swing), ...q4(r.twist)];
    },
  },
  {
    name: 'mean',
    inputs: () => {
      const n = rng.float() < 0.02 ? 0 : 1 + rng.int(12);
      const qs = Array.from({ length: n }, (_, k) => (k % 3 === 2 ? negate(unitQuat()) : rng.float() < 0.5 ? unitQuat() : anyQuat()));
      return [qs, rng.float() < 0.5 ? Array.from({ length: n }, () => rng.range(0, 3)) : undefined];
    },
    native: ([qs, w]) => `mean ${I(qs.length)} ${I(w ? 1 : 0)} ${qs.map(Q).join(' ')} ${w ? list(w) : ''}`,
    wasm: (qk, [qs, w]) => q4(w ? qk.mean(qs, w) : qk.mean(qs)),
  },
  {
    name: 'alignVectors',
    inputs: () => {
      const n = rng.float() < 0.02 ? 0 : 1 + rng.int(10);
      const r = unitQuat();
      const from = Array.from({ length: n }, () => anyVec());
      // `to`: the rotated `from` plus noise (computed here in JS: only an input)
      const to = from.map((v) => {
        const { w, x, y, z } = r;
        const tx = 2 * (y * v.z - z * v.y), ty = 2 * (z * v.x - x * v.z), tz = 2 * (x * v.y - y * v.x);
        return { x: v.x + w * tx + (y * tz - z * ty) + rng.range(-1e-3, 1e-3), y: v.y + w * ty + (z * tx - x * tz), z: v.z + w * tz + (x * ty - y * tx) };
      });
      return [from, to, rng.float() < 0.5 ? Array.from({ length: n }, () => rng.range(0.1, 2)) : undefined];
    },
    native: ([from, to, w]) => `align_vectors ${I(from.length)} ${I(w ? 1 : 0)} ${from.map(V).join(' ')} ${to.map(V).join(' ')} ${w ? list(w) : ''}`,
    wasm: (qk, [from, to, w]) => q4(w ? qk.alignVectors(from, to, w) : qk.alignVectors(from, to)),
  },
  {
    name: 'randomRotation',
    inputs: () => [rng.pick([rng.float(), 0, 1, 0.5]), rng.float(), rng.float()],
    native: (u) => `random_rotation ${list(u)}`,
    wasm: (qk, u) => q4(qk.randomRotation(...u)),
  },
  {
    name: 'integrate',
    inputs: () => [unitQuat(), rng.vec3(rng.pick([1, 10, 1e-6])), rng.pick([0, rng.float(), rng.range(0, 100)]), rng.pick(['body', 'world'])],
    native: ([q, w, dt, frame]) => `integrate ${Q(q)} ${V(w)} ${D(dt)} ${frame}`,
    wasm: (qk, [q, w, dt, frame]) => q4(qk.integrate(q, w, dt, frame)),
  },
  {
    name: 'angularVelocity',
    inputs: () => [unitQuat(), unitQuat(), rng.pick([rng.range(0.01, 2), 1, rng.float() < 0.05 ? 0 : 0.5]), rng.pick(['body', 'world'])],
    native: ([a, b, dt, frame]) => `angular_velocity ${Q(a)} ${Q(b)} ${D(dt)} ${frame}`,
    wasm: (qk, [a, b, dt, frame]) => v3(qk.angularVelocity(a, b, dt, frame)),
  },
  // text: the same strings, and the same doubles parsed back
  {
    name: 'format',
    inputs: () => [anyQuat(), rng.pick(['sheet', 'hamilton', 'array_wxyz']), rng.pick([0, 0, 3, 6, 17])],
    native: ([q, n, digits]) => `format ${Q(q)} ${n} ${I(digits)}`,
    wasm: (qk, [q, n, digits]) => [qk.format(q, n, digits)],
  },
  {
    name: 'parse',
    inputs: () => {
      const q = anyQuat();
      const c = q4(q).map((x) => x.toPrecision(rng.pick([3, 10, 17, 21])));
      return [
        rng.pick([
          `[${c[0]}, (${c[1]}, ${c[2]}, ${c[3]})]`,
          `[${c.join(', ')}]`,
          `${c[0]} + ${c[1]}i + ${c[2]}j + ${c[3]}k`.replace(/\+ -/g, '- '),
          `[${c[0]}, (${c[1]}, ${c[2]})]`, // malformed
          `${c[0]}e999 + 0i + 0j + 0k`, // overflow
          '  [0x1p3, (1, 2, 3)]',
          '[1e-400, (4.9e-324, 2.2250738585072011e-308, 0.1)]',
        ]),
      ];
    },
    native: ([text]) => `parse ${S(text)}`,
    wasm: (qk, [text]) => q4(qk.parse(text)),
  },
];

// ---- batch kernels: f64 and f32, both orders, whole arrays per case ----
const BATCH_CASES = 12;
const sizes = [0, 1, 2, 3, 5, 8, 17, 64, 100, 257, 1000, 33];
const toOrder = (qs, order) => (order === 'xyzw' ? qs.flatMap((q) => [q.x, q.y, q.z, q.w]) : qs.flatMap(q4));
const batchOperations = [];
for (const type of ['f64', 'f32']) {
  const Ctor = type === 'f64' ? Float64Array : Float32Array;
  const T = type === 'f64' ? D : F;
  for (const order of ['wxyz', 'xyzw']) {
    const tag = `${type} ${order}`;
    const quats = (n, unit) => new Ctor(toOrder(Array.from({ length: n }, unit ? unitQuat : anyQuat), order));
    const vecs = (n) => new Ctor(Array.from({ length: n }, () => v3(anyVec())).flat());
    batchOperations.push(
      {
        name: `rotateVectors ${tag}`,
        inputs: (n) => [new Ctor(toOrder([unitQuat()], order)), vecs(n)],
        native: ([q, v]) => `rotate_vectors_${type} ${order} ${I(v.length / 3)} ${list(q, T)} ${list(v, T)}`,
        wasm: (qk, [q, v]) => qk.rotateVectors(order === 'xyzw' ? qk.fromXYZW(q) : qk.fromWXYZ(q), v, { order }),
      },
      {
        name: `rotateVectorsEach ${tag}`,
        inputs: (n) => [quats(n, true), vecs(n)],
        native: ([q, v]) => `rotate_vectors_each_${type} ${order} ${I(v.length / 3)} ${list(q, T)} ${list(v, T)}`,
        wasm: (qk, [q, v]) => qk.rotateVectorsEach(q, v, { order }),
      },
      {
        name: `multiplyPairs ${tag}`,
        inputs: (n) => [quats(n), quats(n)],
        native: ([a, b]) => `multiply_pairs_${type} ${order} ${I(a.length / 4)} ${list(a, T)} ${list(b, T)}`,
        wasm: (qk, [a, b]) => qk.multiplyPairs(a, b, { order }),
      },
      {
        name: `slerpPairs ${tag}`,
        inputs: (n) => [quats(n), quats(n), rng.pick([0, 1, 0.25, rng.float()])],
        native: ([a, b, t]) => `slerp_pairs_${type} ${order} ${I(a.length / 4)} ${list(a, T)} ${list(b, T)} ${T(t)}`,
        wasm: (qk, [a, b, t]) => qk.slerpPairs(a, b, t, { order }),
      },
      {
        name: `slerpPairs (t per pair) ${tag}`,
        inputs: (n) => [quats(n), quats(n), new Ctor(Array.from({ length: n }, () => rng.float()))],
        native: ([a, b, t]) => `slerp_pairs_each_${type} ${order} ${I(a.length / 4)} ${list(a, T)} ${list(b, T)} ${list(t, T)}`,
        wasm: (qk, [a, b, t]) => qk.slerpPairs(a, b, t, { order }),
      },
      {
        name: `normalizeArray ${tag}`,
        inputs: (n) => [quats(n)],
        native: ([q]) => `normalize_${type} ${order} ${I(q.length / 4)} ${list(q, T)}`,
        wasm: (qk, [q]) => qk.normalizeArray(q, { order }),
      },
      {
        name: `toMat3Array ${tag}`,
        inputs: (n) => [quats(n, true)],
        native: ([q]) => `to_mat3_${type} ${order} ${I(q.length / 4)} ${list(q, T)}`,
        wasm: (qk, [q]) => qk.toMat3Array(q, { order }),
      },
      {
        name: `toMat4Array ${tag}`,
        inputs: (n) => [quats(n, true)],
        native: ([q]) => `to_mat4_${type} ${order} ${I(q.length / 4)} ${list(q, T)}`,
        wasm: (qk, [q]) => qk.toMat4Array(q, { order }),
      },
    );
  }
}

// ---- comparison ----
function ulpAt(x, float) {
  const a = Math.abs(x);
  if (a === 0 || !Number.isFinite(a)) return float ? 2 ** -149 : Number.MIN_VALUE;
  const e = Math.floor(Math.log2(a));
  const exponent = Math.max(e, float ? -126 : -1022);
  return 2 ** (exponent - (float ? 23 : 52));
}
/** Norm-wise ulp distance of two equally shaped result lists (strings: 0 or Infinity). */
function distance(wasm, native, float) {
  if (wasm.length !== native.length) return Infinity;
  let scale = 0, diff = 0;
  for (let i = 0; i < native.length; ++i) {
    if (typeof native[i] === 'string' || typeof wasm[i] === 'string') {
      if (wasm[i] !== native[i]) return Infinity;
      continue;
    }
    if (Number.isNaN(wasm[i]) !== Number.isNaN(native[i])) return Infinity;
    if (Number.isNaN(native[i])) continue;
    scale = Math.max(scale, Math.abs(native[i]));
    diff = Math.max(diff, Math.abs(wasm[i] - native[i]));
  }
  return diff === 0 ? 0 : diff / ulpAt(scale, float);
}
const allSameBits = (a, b) => a.length === b.length && a.every((x, i) => sameBits(x, b[i]));

function evaluate(qk, op, input) {
  try {
    return Array.from(op.wasm(qk, input));
  } catch (e) {
    if (e instanceof QuatkitError) return { error: e.code };
    throw e;
  }
}

let builds;
before(async () => {
  builds = [
    ['simd', await createQuatkit({ simd: true })],
    ['scalar', await createQuatkit({ simd: false })],
  ];
});

const stats = new Map(); // name → { cases, exact, worst, build }

const apiName = (op) => op.name.split(' ')[0];

function check(t, ops, casesOf) {
  // A missing API function fails the test (after the others have been checked), never skips.
  const missing = [...new Set(ops.map(apiName).filter((name) => builds.some(([, qk]) => typeof qk[name] !== 'function')))];
  ops = ops.filter((op) => !missing.includes(apiName(op)));
  const requests = [], jobs = [];
  for (const op of ops) {
    for (const input of casesOf(op)) {
      requests.push(op.native(input));
      jobs.push({ op, input });
    }
  }
  const answers = runNative(requests);
  const failures = [];
  for (const [build, qk] of builds) {
    jobs.forEach(({ op, input }, k) => {
      const native = answers[k];
      const wasm = evaluate(qk, op, input);
      const s = stats.get(op.name) ?? { cases: 0, exact: 0, worst: 0, worstAt: null };
      stats.set(op.name, s);
      s.cases += 1;
      const where = () => `${op.name} (${build} build), request ${requests[k].slice(0, 300)}`;
      // the wasm layer reports an overflow of an unchecked core form as non_finite (never a silent ±inf/NaN)
      if (wasm.error === 'non_finite' && Array.isArray(native) && native.some((x) => typeof x === 'number' && !Number.isFinite(x))) {
        s.exact += 1;
        return;
      }
      if (native.error || wasm.error) {
        if (wasm.error !== native.error) failures.push(`${where()}: error paths differ: wasm ${JSON.stringify(wasm)}, native ${JSON.stringify(native)}`);
        else s.exact += 1;
        return;
      }
      if (allSameBits(wasm, native)) {
        s.exact += 1;
        return;
      }
      const d = distance(wasm, native, op.name.includes('f32'));
      if (d > s.worst) {
        s.worst = d;
        s.worstAt = { request: requests[k], wasm, native, build };
      }
      if (!(d <= boundOf(op.name))) {
        failures.push(`${where()}: wasm and native differ by ${d} ulp (bound ${boundOf(op.name)})\n  wasm   ${wasm.join(', ')}\n  native ${native.join(', ')}`);
      }
    });
  }
  for (const op of ops) {
    const s = stats.get(op.name);
    t.diagnostic(`${op.name}: ${s.cases} cases, ${s.exact} bit-exact, worst ${s.worst.toPrecision(3)} ulp (bound ${boundOf(op.name)})`);
  }
  if (failures.length > 0) assert.fail(`${failures.length} disagreements; the first ones:\n${failures.slice(0, 5).join('\n')}`);
  if (missing.length > 0) assert.fail(`the API lacks ${missing.join(', ')}`);
}

test('single operations: wasm (SIMD and scalar builds) = native, bit for bit or within the stated ulp bound', { skip }, (t) => {
  check(t, operations, (op) => Array.from({ length: CASES }, () => op.inputs()));
});

test('Euler angles: every one of the 24 conventions agrees', { skip }, (t) => {
  const ops = [];
  for (const seq of ALL_SEQUENCES) {
    const from = operations.find((o) => o.name === 'fromEuler'), to = operations.find((o) => o.name === 'toEuler');
    ops.push(
      { ...from, name: `fromEuler ${seq}`, inputs: () => [[angle(), angle(), angle()], seq] },
      { ...to, name: `toEuler ${seq}`, inputs: () => [anyQuat(), seq] },
    );
  }
  for (const op of ops) bounds[op.name] ??= bounds[op.name.split(' ')[0]];
  check(t, ops, (op) => Array.from({ length: 60 }, () => op.inputs()));
});

test('batch kernels (Float64Array and Float32Array, wxyz and xyzw): wasm = native', { skip }, (t) => {
  check(t, batchOperations, (op) => sizes.slice(0, BATCH_CASES).map((n) => op.inputs(n)));
});

// Angles of 2^21 and beyond: sin and cos reduce them with the full-precision
// argument reduction (in the wasm the engine's Math.sin and Math.cos, V8's
// fdlibm port; natively glibc's).
// (Last, so that the inputs of the tests above stay as they were.)
test('huge angles (|angle| from 2^21 to 2^1023): fromAxisAngle and exp agree', { skip }, (t) => {
  const huge = () => (rng.float() < 0.5 ? -1 : 1) * 2 ** rng.range(21, 1023);
  const from = operations.find((o) => o.name === 'fromAxisAngle'), exp = operations.find((o) => o.name === 'exp');
  const ops = [
    { ...from, name: 'fromAxisAngle huge', inputs: () => [rng.unitVec3(), huge()] },
    { ...exp, name: 'exp huge', inputs: () => [{ w: 0, x: huge(), y: 0, z: 0 }] },
  ];
  for (const op of ops) bounds[op.name] ??= bounds[op.name.split(' ')[0]];
  check(t, ops, (op) => Array.from({ length: 300 }, () => op.inputs()));
});

test('the worst differences found, for the record', { skip }, (t) => {
  for (const [name, s] of stats) {
    if (s.worstAt) t.diagnostic(`${name}: worst ${s.worst.toPrecision(3)} ulp (${s.worstAt.build}) at ${s.worstAt.request.slice(0, 200)}`);
  }
});
