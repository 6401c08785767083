// Closeness and exactness helpers for the wasm suites: ulp distances between
// doubles (and floats), bit-exact comparison, tolerant comparison of
// quaternions, vectors and matrices with messages that say which component
// of which case failed, and a little independent 3×3 linear algebra
// (column-major, as quatkit stores matrices) to check matrix results.
// Test support only: the numbers under test come from quatkit.
import assert from 'node:assert/strict';

const f64 = new Float64Array(1);
const u64 = new BigUint64Array(f64.buffer);
const f32 = new Float32Array(1);
const u32 = new Uint32Array(f32.buffer);
const SIGN64 = 1n << 63n;

/** The IEEE 754 bits of a double, as 16 lower-case hex digits. */
export function bitsOf(x) {
  f64[0] = x;
  return u64[0].toString(16).padStart(16, '0');
}
/** The double whose bits are the 16 hex digits `hex`. */
export function fromBits(hex) {
  u64[0] = BigInt(`0x${hex}`);
  return f64[0];
}
/** The bits of a float (the double rounded to float), as 8 hex digits. */
export function bitsOf32(x) {
  f32[0] = x;
  return u32[0].toString(16).padStart(8, '0');
}

function ordered64(x) {
  f64[0] = x;
  const b = u64[0];
  return b & SIGN64 ? -(b & ~SIGN64) : b; // −0 and +0 both map to 0
}
function ordered32(x) {
  f32[0] = x;
  const b = u32[0];
  return b & 0x80000000 ? -(b & 0x7fffffff) : b;
}

/**
 * Distance in units in the last place between two doubles: the number of
 * representable doubles between them (0 for identical values and for +0/−0;
 * Infinity when exactly one is NaN; 0 when both are).
 */
export function ulp(a, b) {
  if (Number.isNaN(a) || Number.isNaN(b)) return Number.isNaN(a) && Number.isNaN(b) ? 0 : Infinity;
  const d = ordered64(a) - ordered64(b);
  return Number(d < 0n ? -d : d);
}
/** Distance in float ulps between two values that are floats. */
export function ulp32(a, b) {
  if (Number.isNaN(a) || Number.isNaN(b)) return Number.isNaN(a) && Number.isNaN(b) ? 0 : Infinity;
  return Math.abs(ordered32(a) - ordered32(b));
}
/** Largest ulp distance between two equally long lists of doubles. */
export function maxUlp(a, b, distance = ulp) {
  assert.equal(a.length, b.length, 'maxUlp: lengths differ');
  let worst = 0;
  for (let i = 0; i < a.length; ++i) worst = Math.max(worst, distance(a[i], b[i]));
  return worst;
}

/** Same bits (Object.is: −0 ≠ +0, NaN = NaN). */
export function sameBits(a, b) {
  return Object.is(a, b);
}

export const quatComponents = (q) => [q.w, q.x, q.y, q.z];
export const vecComponents = (v) => (Array.isArray(v) || ArrayBuffer.isView(v) ? [v[0], v[1], v[2]] : [v.x, v.y, v.z]);

/** Largest absolute componentwise difference. */
export function maxAbsDiff(a, b) {
  assert.equal(a.length, b.length, 'maxAbsDiff: lengths differ');
  let worst = 0;
  for (let i = 0; i < a.length; ++i) {
    const d = Math.abs(a[i] - b[i]);
    worst = Number.isNaN(d) ? Infinity : Math.max(worst, d);
  }
  return worst;
}

const show = (xs) => `[${Array.from(xs, (x) => (Object.is(x, -0) ? '-0' : String(x))).join(', ')}]`;

/** Asserts |actual − expected| ≤ tol for every component. */
export function assertArrayClose(actual, expected, tol, label = '') {
  const d = maxAbsDiff(Array.from(actual), Array.from(expected));
  if (!(d <= tol)) assert.fail(`${label}: differs by ${d} > ${tol}\n  actual   ${show(actual)}\n  expected ${show(expected)}`);
}
export function assertClose(actual, expected, tol, label = '') {
  assertArrayClose([actual], [expected], tol, label);
}
export function assertQuatClose(actual, expected, tol, label = '') {
  assertArrayClose(quatComponents(actual), quatComponents(expected), tol, label);
}
export function assertVecClose(actual, expected, tol, label = '') {
  assertArrayClose(vecComponents(actual), vecComponents(expected), tol, label);
}
/** q and −q are the same rotation: close to `expected` or to its negation. */
export function assertSameRotation(actual, expected, tol, label = '') {
  const a = quatComponents(actual), e = quatComponents(expected);
  const d = Math.min(maxAbsDiff(a, e), maxAbsDiff(a, e.map((x) => -x)));
  if (!(d <= tol)) assert.fail(`${label}: not the same rotation (off by ${d} > ${tol})\n  actual   ${show(a)}\n  expected ${show(e)}`);
}
/** Every component bit-identical (−0 ≠ +0). */
export function assertSameBits(actual, expected, label = '') {
  const a = Array.from(actual), e = Array.from(expected);
  assert.equal(a.length, e.length, `${label}: lengths differ`);
  for (let i = 0; i < a.length; ++i) {
    if (!sameBits(a[i], e[i])) assert.fail(`${label}: component ${i} differs (${a[i]} vs ${e[i]}, ${ulp(a[i], e[i])} ulp)\n  actual   ${show(a)}\n  expected ${show(e)}`);
  }
}

// ---- independent 3-vector and 3×3 algebra (column-major m[c * 3 + r]) ----
export const dot3 = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
export const cross3 = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
export const norm3 = (a) => Math.hypot(a[0], a[1], a[2]);
export function mat3Mul(a, b) {
  const out = new Array(9).fill(0);
  for (let c = 0; c < 3; ++c) for (let r = 0; r < 3; ++r) for (let k = 0; k < 3; ++k) out[c * 3 + r] += a[k * 3 + r] * b[c * 3 + k];
  return out;
}
export function mat3Transpose(m) {
  return [m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]];
}
export function mat3Det(m) {
  return m[0] * (m[4] * m[8] - m[7] * m[5]) - m[3] * (m[1] * m[8] - m[7] * m[2]) + m[6] * (m[1] * m[5] - m[4] * m[2]);
}
export function mat3Apply(m, v) {
  return [m[0] * v[0] + m[3] * v[1] + m[6] * v[2], m[1] * v[0] + m[4] * v[1] + m[7] * v[2], m[2] * v[0] + m[5] * v[1] + m[8] * v[2]];
}
/** max |MᵀM − I|: 0 for an orthogonal matrix. */
export function orthogonalityError(m) {
  const p = mat3Mul(mat3Transpose(m), m);
  return maxAbsDiff(p, [1, 0, 0, 0, 1, 0, 0, 0, 1]);
}
