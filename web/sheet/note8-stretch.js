// Note 8 measured: how much M_q stretches lengths, by quatkit.  M_q v is
// quatkit's rotate(q, v) (its fast form equals M_q v for any q), and M_q is
// ‖q‖²R + (1 − ‖q‖²)I: it keeps the axis of q and scales every vector
// across it by the same factor.  u ⊥ axis is the vector part of
// [0, axis][0, e] = [−axis·e, axis × e]; lengths are norms of pure quaternions.

const pure = (qk, v) => qk.fromScalarVector(0, v);
const vec = (p) => [p.x, p.y, p.z];

/** { across, along, u }: ‖M_q u‖/‖u‖ for u ⊥ the axis of q, and ‖M_q n‖/‖n‖ along it (1 when q has no axis). */
export function stretchOf(qk, q) {
  const n = [q.x, q.y, q.z];
  const length = (v) => qk.norm(pure(qk, v));
  let u = vec(qk.multiply(pure(qk, n), pure(qk, [1, 0, 0])));
  if (length(u) === 0) u = vec(qk.multiply(pure(qk, n), pure(qk, [0, 1, 0])));
  if (length(u) === 0) u = [1, 0, 0]; // q = [s, 0]: no axis, M_q = I
  const across = length(vec(qk.rotate(q, u))) / length(u);
  const along = length(n) === 0 ? 1 : length(vec(qk.rotate(q, n))) / length(n);
  return { across, along, u };
}
