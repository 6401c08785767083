// The core suite's truths (tests/core/test_sheet_identities.cpp and friends),
// checked again through the npm package on seeded random inputs: what holds
// for the C++ core must hold for the JavaScript API built on it.
// Conventions (README): Hamilton product, v' = q v q⁻¹, a·b applies b first,
// matrices column-major, Euler in scipy's notation ("xyz" extrinsic, "XYZ" intrinsic).
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { createQuatkit, QuatkitError } from 'quatkit';
import { createRng } from './support/rng.js';
import {
  assertArrayClose, assertClose, assertQuatClose, assertSameBits, assertSameRotation, assertVecClose,
  cross3, dot3, mat3Apply, mat3Det, mat3Mul, maxAbsDiff, norm3, orthogonalityError, quatComponents as q4, vecComponents as v3,
} from './support/close.js';

const N = 1000; // cases per property
const EPS = Number.EPSILON;

let qk;
before(async () => {
  qk = await createQuatkit();
});

const negate = (q) => ({ w: -q.w, x: -q.x, y: -q.y, z: -q.z });
const times = (k, q) => ({ w: k * q.w, x: k * q.x, y: k * q.y, z: k * q.z });
const norm4 = (q) => Math.hypot(q.w, q.x, q.y, q.z);
/** Angle between two unit quaternions in S³, stably: 2·atan2(‖a − b‖, ‖a + b‖) (independent of quatkit). */
const s3Angle = (a, b) => 2 * Math.atan2(Math.hypot(a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z), Math.hypot(a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z));
const cases = (seed, n, body) => {
  const rng = createRng(seed);
  for (let k = 0; k < n; ++k) body(rng, k);
};

const TAIT_BRYAN = ['xyz', 'xzy', 'yxz', 'yzx', 'zxy', 'zyx'];
const PROPER = ['xyx', 'xzx', 'yxy', 'yzy', 'zxz', 'zyz'];
const CONVENTIONS = [...TAIT_BRYAN, ...PROPER].flatMap((s) => [s, s.toUpperCase()]);
const isProper = (seq) => seq[0].toLowerCase() === seq[2].toLowerCase();
const axisOf = (letter) => ({ x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] })[letter.toLowerCase()];

// ---- the algebra of sheet §3–4 ----

test('the product is not commutative: i·j = k but j·i = −k, and random pairs differ', () => {
  const i = { w: 0, x: 1, y: 0, z: 0 }, j = { w: 0, x: 0, y: 1, z: 0 };
  assert.deepEqual(qk.multiply(i, j), { w: 0, x: 0, y: 0, z: 1 });
  assert.deepEqual(qk.multiply(j, i), { w: 0, x: 0, y: 0, z: -1 });
  let differ = 0;
  cases(1, N, (rng) => {
    const p = rng.unitQuat(), q = rng.unitQuat();
    const pq = qk.multiply(p, q), qp = qk.multiply(q, p);
    // pq − qp = 2 (u_p × u_q): they differ exactly when the vector parts are not parallel
    const c = cross3(v3(p), v3(q));
    assertArrayClose([pq.x - qp.x, pq.y - qp.y, pq.z - qp.z], c.map((e) => 2 * e), 8 * EPS, 'pq − qp = 2 u×v');
    assertClose(pq.w, qp.w, 4 * EPS, 'scalar parts agree');
    if (maxAbsDiff(q4(pq), q4(qp)) > 1e-6) ++differ;
    // rotations about one axis commute
    const axis = v3(rng.unitVec3());
    const a = qk.fromAxisAngle(axis, rng.range(-3, 3)), b = qk.fromAxisAngle(axis, rng.range(-3, 3));
    assertQuatClose(qk.multiply(a, b), qk.multiply(b, a), 4 * EPS, 'coaxial rotations commute');
  });
  assert.ok(differ > 0.99 * N, `pq ≠ qp for ${differ} of ${N} random pairs`);
});

test('the product is associative: (pq)r = p(qr)', () => {
  cases(2, N, (rng) => {
    const p = rng.quat(), q = rng.quat(), r = rng.quat();
    const scale = norm4(p) * norm4(q) * norm4(r);
    assertQuatClose(qk.multiply(qk.multiply(p, q), r), qk.multiply(p, qk.multiply(q, r)), 16 * EPS * scale, '(pq)r vs p(qr)');
  });
});

test('the norm is multiplicative: ‖pq‖ = ‖p‖‖q‖', () => {
  cases(3, N, (rng) => {
    const p = rng.quat(), q = rng.quat();
    const np = qk.norm(p), nq = qk.norm(q);
    assertClose(np, norm4(p), 2 * EPS * np, '‖p‖');
    assertClose(qk.norm(qk.multiply(p, q)), np * nq, 8 * EPS * np * nq, '‖pq‖');
  });
  // no overflow, no underflow (the sum of squares would)
  assertClose(qk.norm({ w: 3e200, x: 4e200, y: 0, z: 0 }), 5e200, 4 * EPS * 5e200, 'huge');
  assertClose(qk.norm({ w: 3e-200, x: 0, y: -4e-200, z: 0 }), 5e-200, 4 * EPS * 5e-200, 'tiny');
});

test('q q⁻¹ = q⁻¹ q = 1, and (pq)⁻¹ = q⁻¹ p⁻¹', () => {
  const one = { w: 1, x: 0, y: 0, z: 0 };
  cases(4, N, (rng) => {
    const p = rng.quat(), q = rng.quat();
    const qi = qk.inverse(q);
    assertQuatClose(qk.multiply(q, qi), one, 8 * EPS, 'q q⁻¹');
    assertQuatClose(qk.multiply(qi, q), one, 8 * EPS, 'q⁻¹ q');
    const lhs = qk.inverse(qk.multiply(p, q)), rhs = qk.multiply(qi, qk.inverse(p));
    assertQuatClose(lhs, rhs, 16 * EPS * norm4(rhs), '(pq)⁻¹ vs q⁻¹p⁻¹');
    // for a unit quaternion the inverse is the conjugate
    const u = rng.unitQuat();
    assertQuatClose(qk.inverse(u), qk.conjugate(u), 4 * EPS, 'unit: q⁻¹ = q*');
  });
});

// ---- rotations of vectors (sheet §5) ----

test('rotation preserves lengths and angles, and agrees with the sandwich q v q⁻¹', () => {
  cases(5, N, (rng) => {
    const q = rng.unitQuat(), u = v3(rng.vec3(10)), v = v3(rng.vec3(10));
    const ru = v3(qk.rotate(q, u)), rv = v3(qk.rotate(q, v));
    const scale = norm3(u) * norm3(v);
    assertClose(norm3(ru), norm3(u), 8 * EPS * norm3(u), '|Rv| = |v|');
    assertClose(dot3(ru, rv), dot3(u, v), 16 * EPS * scale, 'Ru·Rv = u·v');
    assertArrayClose(cross3(ru, rv), v3(qk.rotate(q, cross3(u, v))), 32 * EPS * scale, 'R(u×v) = Ru×Rv (a proper rotation)');
    assertArrayClose(v3(qk.rotateSandwich(q, v)), rv, 16 * EPS * norm3(v), 'rotate = rotateSandwich for unit q');
    // the sandwich ignores the norm: (kq) v (kq)⁻¹ = q v q⁻¹
    assertArrayClose(v3(qk.rotateSandwich(times(rng.range(0.1, 10), q), v)), rv, 32 * EPS * norm3(v), 'sandwich of kq');
  });
});

test('composition: Rot_q(Rot_p(v)) = Rot_qp(v)', () => {
  cases(6, N, (rng) => {
    const p = rng.unitQuat(), q = rng.unitQuat(), v = v3(rng.vec3(5));
    const twice = qk.rotate(q, qk.rotate(p, v)), once = qk.rotate(qk.multiply(q, p), v);
    assertVecClose(twice, once, 16 * EPS * norm3(v), 'q(pv) vs (qp)v');
  });
});

test('q and −q rotate alike (vectors, matrices, angles)', () => {
  cases(7, N, (rng) => {
    const q = rng.unitQuat(), m = negate(q), v = v3(rng.vec3(3));
    assertVecClose(qk.rotate(m, v), qk.rotate(q, v), 4 * EPS * norm3(v), 'rotate');
    assertArrayClose(qk.toMat3(m), qk.toMat3(q), 0, 'M_{−q} = M_q');
    assert.equal(qk.sameRotation(q, m, 0), true);
    assertSameBits(q4(qk.canonical(m)), q4(qk.canonical(q)), 'canonical(−q) = canonical(q)');
    const a = qk.toAxisAngle(q), b = qk.toAxisAngle(m);
    assertClose(b.angle, a.angle, 0, 'angle');
    assertVecClose(b.axis, a.axis, 0, 'axis');
    assertClose(qk.angularDistance(q, m), 0, 0, 'angular distance');
  });
});

// ---- matrices (sheet §6, note 8) ----

test('M_q is orthogonal with determinant 1 for unit q, maps v as rotate does, and is not a rotation for ‖q‖ ≠ 1', () => {
  cases(8, N, (rng) => {
    const q = rng.unitQuat(), v = v3(rng.vec3(4));
    const m = qk.toMat3(q);
    assert.equal(m.length, 9);
    assert.ok(orthogonalityError(m) <= 16 * EPS, `orthogonality error ${orthogonalityError(m)}`);
    assertClose(mat3Det(m), 1, 16 * EPS, 'det M_q');
    assertArrayClose(mat3Apply(m, v), v3(qk.rotate(q, v)), 16 * EPS * norm3(v), 'M_q v = rotate(q, v) (column-major)');
    const m4 = qk.toMat4(q);
    assert.equal(m4.length, 16);
    assertArrayClose([m4[0], m4[1], m4[2], m4[4], m4[5], m4[6], m4[8], m4[9], m4[10]], m, 0, 'toMat4 upper-left block');
    assertArrayClose([m4[3], m4[7], m4[11], m4[12], m4[13], m4[14], m4[15]], [0, 0, 0, 0, 0, 0, 1], 0, 'toMat4 rest');
    // note 8: for ‖q‖ = s ≠ 1, M_q = s² R + (1 − s²) I — not orthogonal, det ≠ 1:
    // det M = 1 + 2s²(1 − s²)(cos θ − 1), so take a rotation of θ ≥ 1 rad to see it
    const s = rng.pick([rng.range(0.5, 0.8), rng.range(1.25, 2)]);
    const big = qk.fromAxisAngle(v3(rng.unitVec3()), rng.range(1, Math.PI));
    const mq = qk.toMat3(times(s, big));
    assertArrayClose(mq, qk.toMat3(big).map((e, k) => s * s * e + (k % 4 === 0 ? 1 - s * s : 0)), 32 * EPS * s * s, 'M_{sq} = s²R + (1 − s²)I');
    assert.ok(orthogonalityError(mq) > 0.05, `M_q of ‖q‖ = ${s} must not be orthogonal (error ${orthogonalityError(mq)})`);
    assert.ok(Math.abs(mat3Det(mq) - 1) > 0.05, `det M_q of ‖q‖ = ${s} is ${mat3Det(mq)}`);
  });
});

test('M(pq) = M(p) M(q)', () => {
  cases(9, N, (rng) => {
    const p = rng.unitQuat(), q = rng.unitQuat();
    assertArrayClose(qk.toMat3(qk.multiply(p, q)), mat3Mul(qk.toMat3(p), qk.toMat3(q)), 16 * EPS, 'M(pq) vs M(p)M(q)');
  });
});

test('matrix round trip fromMat3(toMat3(q)) = ±q, near 180° too; fromMat3Orthogonalized finds the rotation of a scaled matrix', () => {
  cases(10, N, (rng, k) => {
    // every fourth case is within 10⁻⁴…10⁻¹⁶ of a half turn (w ≈ 0), or exactly one
    const near180 = k % 4 === 0;
    let q = rng.unitQuat();
    if (near180) q = qk.normalize({ w: k % 8 === 0 ? 0 : 10 ** -rng.range(4, 16), x: q.x, y: q.y, z: q.z });
    const back = qk.fromMat3(qk.toMat3(q));
    assertSameRotation(back, q, 8 * EPS, near180 ? 'near 180°' : 'random');
    assert.ok(back.w >= 0, 'fromMat3 returns the canonical sign (w ≥ 0)');
    const scaled = qk.toMat3(q).map((e) => 3.5 * e);
    assertSameRotation(qk.fromMat3Orthogonalized(scaled), q, 16 * EPS, 'nearest rotation of 3.5 M_q');
  });
});

// ---- slerp (sheet §7, done right) ----

test('slerp: exact endpoints, unit results, constant angular speed, shortest path', () => {
  cases(11, N, (rng) => {
    const a = rng.quat(), b = rng.quat(); // not unit: slerp normalizes
    // slerp(x, ·, 0) is the core's normalized(x) bitwise (slerp.hpp); qk.normalize (try_normalized) may differ by an ulp
    const na = qk.slerp(a, a, 0), nb = qk.slerp(b, b, 0);
    assertQuatClose(na, qk.normalize(a), 2 * EPS, 'slerp(a, ·, 0) = normalize(a)');
    const end = qk.dot(na, nb) >= 0 ? nb : negate(nb);
    assertSameBits(q4(qk.slerp(a, b, 0)), q4(na), 't = 0 gives normalized(a) bitwise');
    assertSameBits(q4(qk.slerp(a, b, 1)), q4(end), 't = 1 gives the nearer of ±normalized(b) bitwise');
    const theta = s3Angle(na, end); // ≤ π/2: the shortest arc
    assert.ok(theta <= Math.PI / 2 + 1e-15);
    const t = rng.range(-0.5, 1.5);
    const s = qk.slerp(a, b, t);
    assertClose(norm4(s), 1, 4 * EPS, '‖slerp‖ = 1');
    assertClose(s3Angle(na, s), Math.abs(t) * theta, 64 * EPS, 'angle from a is |t|·θ');
    assertClose(s3Angle(s, end), Math.abs(1 - t) * theta, 64 * EPS, 'angle to b is |1 − t|·θ');
    // as rotations: angularDistance(a, slerp(t)) = |t| · angularDistance(a, b) (for |t|·2θ ≤ π)
    if (Math.abs(t) * 2 * theta <= Math.PI) {
      assertClose(qk.angularDistance(a, s), Math.abs(t) * qk.angularDistance(a, b), 64 * EPS, 'angular speed');
    }
    // shortest: b and −b are the same rotation and give the same path
    assertQuatClose(qk.slerp(a, negate(b), t), s, 4 * EPS, 'slerp(a, −b) = slerp(a, b)');
    // the longest arc is the other way round the same great circle
    const l = qk.slerp(a, b, 0.5, 'longest');
    assertClose(s3Angle(na, l), (Math.PI - theta) / 2, 64 * EPS, 'longest arc midpoint: half of π − θ from a');
    assertClose(s3Angle(l, negate(end)), (Math.PI - theta) / 2, 64 * EPS, 'and half of π − θ from −b');
  });
});

// ---- Euler angles: all 24 conventions ----

test('Euler round trips in all 24 conventions: q → angles → q, and angles → q → angles', () => {
  assert.deepEqual([...qk.eulerConventions].sort(), [...CONVENTIONS].sort(), 'the API lists the 24 conventions');
  const per = Math.ceil(N / CONVENTIONS.length) * 2;
  for (const seq of CONVENTIONS) {
    cases(12 + CONVENTIONS.indexOf(seq), per, (rng) => {
      const q = rng.quat(); // any norm: toEuler ignores it
      const e = qk.toEuler(q, seq);
      assert.equal(e.angles.length, 3);
      assertSameRotation(qk.fromEuler(e.angles, seq), qk.normalize(q), 16 * EPS, `${seq}: fromEuler(toEuler(q))`);
      // ranges (scipy's): outer angles in [−π, π], middle in [−π/2, π/2] or [0, π]
      assert.ok(Math.abs(e.angles[0]) <= Math.PI && Math.abs(e.angles[2]) <= Math.PI, `${seq}: outer angles ${e.angles}`);
      if (isProper(seq)) assert.ok(e.angles[1] >= 0 && e.angles[1] <= Math.PI, `${seq}: middle ${e.angles[1]}`);
      else assert.ok(Math.abs(e.angles[1]) <= Math.PI / 2, `${seq}: middle ${e.angles[1]}`);
      // q and −q give bit-identical angles
      assertSameBits(qk.toEuler(negate(q), seq).angles, e.angles, `${seq}: toEuler(−q)`);
      // angles inside the ranges, away from gimbal lock, come back
      const mid = isProper(seq) ? rng.range(0.01, Math.PI - 0.01) : rng.range(-Math.PI / 2 + 0.01, Math.PI / 2 - 0.01);
      const angles = [rng.range(-Math.PI, Math.PI), mid, rng.range(-Math.PI, Math.PI)];
      const back = qk.toEuler(qk.fromEuler(angles, seq), seq);
      assert.equal(back.gimbalLock, false, `${seq}: no gimbal lock at ${angles}`);
      assertArrayClose(back.angles, angles, 1e-12, `${seq}: toEuler(fromEuler(angles))`);
    });
  }
});

test('Euler semantics: "xyz" extrinsic = Rz·Ry·Rx, "XYZ" intrinsic = Rx·Ry·Rz = extrinsic "zyx" reversed', () => {
  cases(40, 200, (rng) => {
    const seq = rng.pick([...TAIT_BRYAN, ...PROPER]);
    const [a, b, c] = [rng.range(-3, 3), rng.range(-3, 3), rng.range(-3, 3)];
    const r = (letter, angle) => qk.fromAxisAngle(axisOf(letter), angle);
    const [r0, r1, r2] = [r(seq[0], a), r(seq[1], b), r(seq[2], c)];
    assertQuatClose(qk.fromEuler([a, b, c], seq), qk.multiply(r2, qk.multiply(r1, r0)), 8 * EPS, `extrinsic ${seq}`);
    assertQuatClose(qk.fromEuler([a, b, c], seq.toUpperCase()), qk.multiply(r0, qk.multiply(r1, r2)), 8 * EPS, `intrinsic ${seq.toUpperCase()}`);
    const reversed = [...seq].reverse().join('');
    assertQuatClose(qk.fromEuler([a, b, c], seq.toUpperCase()), qk.fromEuler([c, b, a], reversed), 8 * EPS, `${seq.toUpperCase()} = ${reversed} reversed`);
  });
});

test('Euler at gimbal lock: flagged, third angle 0, and the rotation is reproduced', () => {
  cases(41, 240, (rng, k) => {
    const seq = CONVENTIONS[k % 24];
    const singular = isProper(seq) ? rng.pick([0, Math.PI]) : rng.pick([Math.PI / 2, -Math.PI / 2]);
    const q = qk.fromEuler([rng.range(-3, 3), singular, rng.range(-3, 3)], seq);
    const e = qk.toEuler(q, seq);
    assert.equal(e.gimbalLock, true, `${seq} at middle angle ${singular}`);
    assert.equal(e.angles[2], 0, `${seq}: third angle set to 0`);
    assertSameRotation(qk.fromEuler(e.angles, seq), q, 16 * EPS, `${seq}: reproduced at gimbal lock`);
  });
});

// ---- exp, log, pow, rotation vectors ----

test('exp(log q) = q, log(exp q) = q for |v| < π, pow(q, ½)² = q', () => {
  cases(42, N, (rng) => {
    const q = rng.quat();
    assertQuatClose(qk.exp(qk.log(q)), q, 16 * EPS * norm4(q), 'exp(log q)');
    const v = rng.vec3(1.5), p = { w: rng.range(-2, 2), x: v.x, y: v.y, z: v.z };
    assertQuatClose(qk.log(qk.exp(p)), p, 32 * EPS * norm4(p), 'log(exp p)');
    const h = qk.pow(q, 0.5);
    assertQuatClose(qk.multiply(h, h), q, 32 * EPS * norm4(q), 'pow(q, ½)²');
    assertSameBits(q4(qk.pow(q, 1)), q4(q), 'pow(q, 1) = q exactly');
    assert.deepEqual(qk.pow(q, 0), { w: 1, x: 0, y: 0, z: 0 });
  });
});

test('rotation vectors: exact at 0, accurate near 0 and at/near π, round trip', () => {
  assert.deepEqual(qk.fromRotationVector([0, 0, 0]), { w: 1, x: 0, y: 0, z: 0 });
  const r0 = qk.toRotationVector(qk.identity());
  assert.deepEqual(v3(r0).map(Math.abs), [0, 0, 0]);
  cases(43, N, (rng, k) => {
    const u = v3(rng.unitVec3());
    const theta = [rng.range(0, Math.PI), 10 ** -rng.range(5, 300), Math.PI, Math.PI - 10 ** -rng.range(3, 12)][k % 4];
    const r = u.map((e) => theta * e);
    const q = qk.fromRotationVector(r);
    assertClose(norm4(q), 1, 4 * EPS, '‖q‖');
    assertQuatClose(q, qk.fromAxisAngle(u, theta), 8 * EPS, 'fromRotationVector = fromAxisAngle(r̂, |r|)');
    const back = v3(qk.toRotationVector(q));
    if (theta === Math.PI) {
      // at exactly π, r and −r are the same rotation: either may come back
      const d = Math.min(maxAbsDiff(back, r), maxAbsDiff(back, r.map((e) => -e)));
      assert.ok(d <= 8 * EPS * Math.PI, `rotation vector at π: off by ${d}`);
    } else {
      // relative accuracy near 0, a few ε absolute near π (w = cos(θ/2) is then tiny but atan2 stays well conditioned)
      assertArrayClose(back, r, 8 * EPS * theta, `round trip at θ = ${theta}`);
    }
  });
  // beyond π the returned vector is the equivalent one of length < π
  const far = qk.toRotationVector(qk.fromRotationVector([0, 0, 1.5 * Math.PI]));
  assertVecClose(far, [0, 0, -0.5 * Math.PI], 8 * EPS, '3π/2 about z = −π/2 about z');
});

// ---- text ----

test('text round trip is bit-exact in every notation, for any finite doubles (−0, subnormals, extremes)', () => {
  const rng = createRng(44);
  const f64 = new Float64Array(1), u32 = new Uint32Array(f64.buffer);
  const anyDouble = () => {
    for (;;) {
      u32[0] = rng.u32();
      u32[1] = rng.u32();
      if (Number.isFinite(f64[0])) return f64[0];
    }
  };
  const specials = [0, -0, 5e-324, -5e-324, 2.2250738585072014e-308, Number.MAX_VALUE, -Number.MAX_VALUE, 0.1, 1 / 3, 1, -1, 1e21, 1e-7, 123456789012345680000];
  for (let k = 0; k < N; ++k) {
    const c = k < 50 ? [0, 1, 2, 3].map(() => rng.pick(specials)) : [0, 1, 2, 3].map(() => (rng.float() < 0.5 ? anyDouble() : rng.range(-2, 2)));
    const q = { w: c[0], x: c[1], y: c[2], z: c[3] };
    for (const notation of ['sheet', 'hamilton', 'array_wxyz']) {
      const text = qk.format(q, notation);
      assertSameBits(q4(qk.parse(text)), c, `parse(format(q, '${notation}')) for ${text}`);
    }
  }
});

// ---- named edge cases ----

test('edge: 180° and 0° rotations', () => {
  cases(45, 200, (rng) => {
    const axis = v3(rng.unitVec3());
    const half = qk.fromAxisAngle(axis, Math.PI);
    assert.ok(Math.abs(half.w) < 1e-16, `w of a half turn ${half.w}`);
    const perp = cross3(axis, v3(rng.unitVec3()));
    assertArrayClose(v3(qk.rotate(half, perp)), perp.map((e) => -e), 8 * EPS, 'half turn negates a perpendicular vector');
    assertArrayClose(v3(qk.rotate(half, axis)), axis, 8 * EPS, 'half turn keeps the axis');
    const aa = qk.toAxisAngle(half);
    assertClose(aa.angle, Math.PI, 4 * EPS, 'angle of a half turn');
    assert.ok(Math.abs(dot3(v3(aa.axis), axis)) > 1 - 4 * EPS, 'axis of a half turn (up to sign)');
    assertClose(qk.angularDistance(qk.identity(), half), Math.PI, 4 * EPS, 'angular distance to a half turn');
    assertSameBits(q4(qk.fromAxisAngle(axis, 0)).map(Math.abs), [1, 0, 0, 0], 'zero angle: the identity (±0 vector part)');
  });
  const zero = qk.toAxisAngle(qk.identity());
  assert.equal(zero.angle, 0);
  assert.deepEqual(v3(zero.axis), [1, 0, 0]);
  assert.equal(qk.angularDistance(qk.identity(), qk.identity()), 0);
});

test('edge: antipodal quaternions (b = −a) are one rotation; slerp as_given goes round through i·a', () => {
  cases(46, 200, (rng) => {
    const a = rng.unitQuat(), b = negate(a);
    assert.equal(qk.angularDistance(a, b), 0);
    const t = rng.float();
    assertSameRotation(qk.slerp(a, b, t), a, 4 * EPS, 'shortest slerp between a and −a stays at a');
    assertQuatClose(qk.slerp(a, b, 0.5, 'as_given'), qk.multiply({ w: 0, x: 1, y: 0, z: 0 }, a), 8 * EPS, 'through the perpendicular i·a');
    assertClose(norm4(qk.slerp(a, b, t, 'as_given')), 1, 4 * EPS, 'unit');
  });
});

test('edge: non-unit quaternions — what normalizes and what does not', () => {
  cases(47, 200, (rng) => {
    const q = rng.unitQuat(), k = rng.pick([rng.range(1.5, 100), rng.range(0.01, 0.7)]), kq = times(k, q);
    const v = v3(rng.vec3());
    assertQuatClose(qk.normalize(kq), q, 4 * EPS, 'normalize(kq) = q');
    assert.equal(qk.isUnit(q), true);
    assert.equal(qk.isUnit(kq), false);
    assertArrayClose(v3(qk.rotateSandwich(kq, v)), v3(qk.rotate(q, v)), 32 * EPS, 'the sandwich ignores the norm');
    assertArrayClose(v3(qk.rotate(kq, v)), mat3Apply(qk.toMat3(kq), v), 64 * EPS * Math.max(1, k * k), 'the fast rotate is M_q (note 8)');
    const a = qk.toAxisAngle(kq), b = qk.toAxisAngle(q);
    assertClose(a.angle, b.angle, 8 * EPS, 'toAxisAngle ignores the norm');
    assertSameRotation(qk.fromEuler(qk.toEuler(kq, 'ZYX').angles, 'ZYX'), q, 16 * EPS, 'toEuler ignores the norm');
  });
});

test('edge: extreme norms (10⁻²⁰⁰, 10²⁰⁰) — what ignores the norm ignores it there too (no underflow, no overflow)', () => {
  cases(48, 200, (rng, n) => {
    const q = rng.unitQuat(), k = n % 2 ? 1e-200 : 1e200, kq = times(k, q);
    const label = `‖q‖ = ${k}`;
    assertClose(qk.norm(kq), k, 4 * EPS * k, `${label}: norm`);
    assertQuatClose(qk.normalize(kq), q, 4 * EPS, `${label}: normalize`);
    const a = qk.toAxisAngle(kq), b = qk.toAxisAngle(q);
    assertClose(a.angle, b.angle, 8 * EPS, `${label}: toAxisAngle angle`);
    assertVecClose(a.axis, b.axis, 8 * EPS / Math.max(Math.sin(b.angle / 2), 1e-3), `${label}: toAxisAngle axis`);
    assertVecClose(qk.toRotationVector(kq), qk.toRotationVector(q), 16 * EPS, `${label}: toRotationVector`);
    const lk = qk.log(kq), l1 = qk.log(q);
    assertArrayClose([lk.x, lk.y, lk.z], [l1.x, l1.y, l1.z], 16 * EPS, `${label}: the vector part of log`);
    assertClose(lk.w, Math.log(k), 4 * EPS * Math.abs(Math.log(k)), `${label}: log‖q‖`);
    assertArrayClose(qk.toEuler(kq, 'XYZ').angles, qk.toEuler(q, 'XYZ').angles, 1e-12, `${label}: toEuler`);
    assert.ok(qk.angularDistance(kq, q) < 1e-7, `${label}: angularDistance`);
    assertArrayClose(v3(qk.rotateSandwich(kq, [1, 2, 3])), v3(qk.rotate(q, [1, 2, 3])), 64 * EPS, `${label}: rotateSandwich`);
  });
});

test('edge: the zero quaternion is refused where it has no meaning, and the module keeps working', () => {
  const zero = { w: 0, x: 0, y: 0, z: 0 };
  const refusals = [
    ['normalize', () => qk.normalize(zero)],
    ['inverse', () => qk.inverse(zero)],
    ['log', () => qk.log(zero)],
    ['toRotationVector', () => qk.toRotationVector(zero)],
    ['toEuler', () => qk.toEuler(zero, 'xyz')],
    ['angularDistance', () => qk.angularDistance(zero, qk.identity())],
    ['fromAxisAngle (zero axis)', () => qk.fromAxisAngle([0, 0, 0], 1)],
  ];
  for (const [name, call] of refusals) {
    assert.throws(call, (e) => e instanceof QuatkitError && e.code === 'zero_norm', name);
    assert.deepEqual(qk.multiply(qk.identity(), { w: 0, x: 0, y: 1, z: 0 }), { w: 0, x: 0, y: 1, z: 0 }, `working after ${name}`);
  }
  // where zero is a fine value
  assert.equal(qk.norm(zero), 0);
  assert.deepEqual(q4(qk.add(zero, zero)).map(Math.abs), [0, 0, 0, 0]);
  assert.deepEqual(q4(qk.multiply(zero, qk.fromAxisAngle([1, 2, 3], 1))).map(Math.abs), [0, 0, 0, 0]);
});

test('edge: NaN and infinite components are refused with a RangeError naming the function and the argument', () => {
  const good = { w: 1, x: 0, y: 0, z: 0 };
  for (const bad of [NaN, Infinity, -Infinity]) {
    const q = { w: 1, x: bad, y: 0, z: 0 };
    const v = [0, bad, 0];
    const calls = [
      ['multiply', () => qk.multiply(good, q), 'b.x'],
      ['add', () => qk.add(q, good), 'a.x'],
      ['normalize', () => qk.normalize(q), 'q.x'],
      ['inverse', () => qk.inverse(q), 'q.x'],
      ['norm', () => qk.norm(q), 'q.x'],
      ['rotate', () => qk.rotate(good, v), 'v'],
      ['rotate', () => qk.rotate(q, [1, 0, 0]), 'q.x'],
      ['slerp', () => qk.slerp(good, q, 0.5), 'b.x'],
      ['slerp', () => qk.slerp(good, good, bad), 't'],
      ['toMat3', () => qk.toMat3(q), 'q.x'],
      ['fromMat3', () => qk.fromMat3([1, 0, 0, 0, 1, 0, 0, 0, bad]), 'm'],
      ['fromAxisAngle', () => qk.fromAxisAngle([0, 0, 1], bad), 'angle'],
      ['fromEuler', () => qk.fromEuler([0, bad, 0], 'xyz'), 'angles'],
      ['toEuler', () => qk.toEuler(q, 'xyz'), 'q.x'],
      ['exp', () => qk.exp(q), 'q.x'],
      ['log', () => qk.log(q), 'q.x'],
      ['pow', () => qk.pow(good, bad), 't'],
      ['fromRotationVector', () => qk.fromRotationVector(v), 'r'],
      ['toRotationVector', () => qk.toRotationVector(q), 'q.x'],
      ['angularDistance', () => qk.angularDistance(good, q), 'b.x'],
      ['format', () => qk.format(q), 'q.x'],
    ];
    for (const [fn, call, arg] of calls) {
      assert.throws(
        call,
        (e) => e instanceof RangeError && e.message.startsWith(`${fn}: `) && e.message.includes(`\`${arg}`),
        `${fn} with ${bad} in ${arg}`,
      );
    }
  }
  assert.deepEqual(qk.normalize({ w: 2, x: 0, y: 0, z: 0 }), good, 'still working');
});
