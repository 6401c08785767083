// q₁q₂ term by term (sheet §3, multiplication): the sixteen products aᵢbⱼ
// of the components, each computed by quatkit as the Hamilton product of
// the one-component quaternions aᵢeᵢ and bⱼeⱼ (exact: the other products
// are zeros), and each sum taken from quatkit's multiply(q₁, q₂).

export const comps = ['w', 'x', 'y', 'z'];

/** For each component of q₁q₂, its four terms [component of q₁, of q₂, sign], in the usual order. */
export const hamiltonRows = {
  w: [['w', 'w', 1], ['x', 'x', -1], ['y', 'y', -1], ['z', 'z', -1]],
  x: [['w', 'x', 1], ['x', 'w', 1], ['y', 'z', 1], ['z', 'y', -1]],
  y: [['w', 'y', 1], ['x', 'z', -1], ['y', 'w', 1], ['z', 'x', 1]],
  z: [['w', 'z', 1], ['x', 'y', 1], ['y', 'x', -1], ['z', 'w', 1]],
};

const only = (qk, q, c) => qk.fromWXYZ(comps.map((d) => (d === c ? q[c] : 0)));

/** { product: q₁q₂, rows: { w: { terms: [{ i, j, sign, product: aᵢbⱼ }], sum } … } }, every number from quatkit. */
export function hamiltonTerms(qk, a, b) {
  const product = qk.multiply(a, b);
  const rows = {};
  for (const c of comps) {
    const terms = hamiltonRows[c].map(([i, j, sign]) => {
      const term = qk.multiply(only(qk, a, i), only(qk, b, j)); // ±aᵢbⱼ, in component c
      return { i, j, sign, product: sign * term[c] }; // aᵢbⱼ itself (× ±1 is exact)
    });
    rows[c] = { terms, sum: product[c] };
  }
  return { product, rows };
}
