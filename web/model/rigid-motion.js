// The rigid-motion mode's values, every one from quatkit (model/rigid-api.js):
// two poses (q₁, t₁) and (q₂, t₂) (x ↦ R x + t), the screw taking the first to
// the second, and the pose at t by ScLERP against slerp of the rotations with
// lerp of the translations done separately.  Vector sums are quatkit's
// quaternion arithmetic on pure quaternions [0, v].

const vec = (q) => [q.x, q.y, q.z];
const pure = (qk, v) => qk.fromScalarVector(0, v);

/** a + t (b − a) for 3-vectors, by quatkit's add/subtract/scale. */
export const lerp3 = (qk, a, b, t) => vec(qk.add(pure(qk, a), qk.scale(qk.subtract(pure(qk, b), pure(qk, a)), t)));
/** |a − b| for 3-vectors (quatkit's norm of the difference). */
export const distance3 = (qk, a, b) => qk.norm(qk.subtract(pure(qk, a), pure(qk, b)));
const asArray = (v) => (Array.isArray(v) ? v : [v.x, v.y, v.z]);

export function posesOf(api, state) {
  return { a: api.makePose(state.q1, state.rigid.p1), b: api.makePose(state.q2, state.rigid.p2) };
}

/** The pose at t by both methods: { sclerp, separate }. */
export function posesAt(qk, api, a, b, t) {
  return {
    sclerp: api.sclerp(a, b, t),
    separate: api.makePose(qk.slerp(a.rotation, b.rotation, t, 'shortest'), lerp3(qk, asArray(a.translation), asArray(b.translation), t)),
  };
}

/**
 * The screw of the motion from pose a to pose b, in world coordinates (b a⁻¹,
 * which ScLERP follows: a (a⁻¹ b)ᵗ = (b a⁻¹)ᵗ a): quatkit's toScrew, and the
 * point of the axis nearest the origin, l × m (the vector part of the product
 * of the pure quaternions l and m, as l ⟂ m).
 */
export function screwOf(qk, api, a, b) {
  const screw = api.toScrew(api.composePoses(b, api.invertPose(a)));
  const l = asArray(screw.direction);
  const m = asArray(screw.moment);
  return { ...screw, direction: l, moment: m, point: vec(qk.multiply(pure(qk, l), pure(qk, m))) };
}

/** The points of `model` (Float64Array, 3 per point) moved by `pose` (quatkit's transformPoints). */
export const placed = (api, pose, model) => api.transformPoints(pose, model);

/**
 * The paths of both methods over t = i/n: the poses, and where they put the
 * body point `tip` (quatkit's transformPoint).
 */
export function samplePoses(qk, api, a, b, tip, n = 48) {
  const out = { n, sclerp: [], separate: [] };
  for (let i = 0; i <= n; ++i) {
    const p = posesAt(qk, api, a, b, i / n);
    out.sclerp.push(asArray(api.transformPoint(p.sclerp, tip)));
    out.separate.push(asArray(api.transformPoint(p.separate, tip)));
  }
  return out;
}
