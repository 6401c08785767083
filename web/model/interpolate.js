// The three interpolations the page compares, all computed by quatkit:
//   slerp — constant angular speed, always unit;
//   nlerp — normalized linear interpolation: same path, uneven speed;
//   lerp  — plain q₁ + t(q₂ − q₁), NOT normalized (that is the point: its
//           norm dips below 1 and M_q shrinks the object on the way).
// With the shortest-path option, lerp uses −q₂ when q₁·q₂ < 0, as slerp and
// nlerp do, so the three follow the same arc.

export const methods = ['slerp', 'nlerp', 'lerp'];

/** The arc option of slerp/nlerp for the page's shortest-path toggle. */
export const arcOf = (shortest) => (shortest ? 'shortest' : 'as_given');

/** The end point lerp heads for: q₂, or −q₂ on the shortest arc when q₁·q₂ < 0. */
export function lerpTarget(qk, q1, q2, arc) {
  return arc === 'shortest' && qk.dot(q1, q2) < 0 ? qk.negate(q2) : q2;
}

/**
 * q(t) by one of the three methods, or null where lerp reaches the zero
 * quaternion (q₂ = −q₁ followed as given, t = ½): zero is no rotation, and
 * its M_q (the identity, formally) must not be drawn as one.
 */
export function interpolate(qk, method, q1, q2, t, arc) {
  if (method === 'slerp') return qk.slerp(q1, q2, t, arc);
  if (method === 'nlerp') return qk.nlerp(q1, q2, t, arc);
  const b = lerpTarget(qk, q1, q2, arc);
  const q = qk.add(q1, qk.scale(qk.subtract(b, q1), t));
  return qk.squaredNorm(q) === 0 ? null : q;
}

/**
 * Samples the three methods at t = i / n (i = 0…n): their quaternions, the
 * matrices M_q the view draws with, the angle turned per step
 * (angularDistance between neighbours, radians) and the norm of each q.
 */
export function samplePaths(qk, q1, q2, arc, n = 64) {
  const out = { n, total: attempt(() => qk.angularDistance(q1, q2)) ?? 0 };
  for (const method of methods) {
    const qs = [];
    for (let i = 0; i <= n; ++i) qs.push(attempt(() => interpolate(qk, method, q1, q2, i / n, arc)));
    // (attempt: nlerp through the zero quaternion is a QuatkitError; lerp there is null)
    const mats = qs.map((q) => (q ? qk.toMat3(q) : null));
    const norms = qs.map((q) => (q ? qk.norm(q) : null));
    const steps = [];
    for (let i = 0; i < n; ++i) steps.push(qs[i] && qs[i + 1] ? attempt(() => qk.angularDistance(qs[i], qs[i + 1])) : null);
    out[method] = { qs, mats, norms, steps };
  }
  return out;
}

/**
 * f(), or null where quatkit reports the value undefined (its QuatkitError:
 * nlerp or lerp passing through the zero quaternion when q₂ = −q₁ is
 * followed as given).
 */
export function attempt(f) {
  try {
    return f();
  } catch (error) {
    if (error?.name === 'QuatkitError') return null;
    throw error;
  }
}
