// Matrices in the user's convention.  quatkit's are for column vectors
// (v′ = M v) and stored column-major; for row vectors (v′ = v M) the same
// rotation is the transpose.

/** The transpose of a size × size matrix stored column-major (also: the same matrix, row-major). */
export function transpose(m, size) {
  const out = new Array(size * size);
  for (let r = 0; r < size; ++r) for (let c = 0; c < size; ++c) out[r * size + c] = m[c * size + r];
  return out;
}

/** The matrix of q as the user reads it: M for column vectors, Mᵀ for row vectors (both column-major). */
export const inLayout = (m, size, layout) => (layout === 'row' ? transpose(m, size) : m);
