// Quaternion ↔ rotation matrix (quatkit/to_matrix.hpp, from_matrix.hpp) and
// the matrix measures of matrix.hpp.  Matrices are plain arrays in
// column-major order: Mat3 = 9 numbers, Mat4 = 16 (translation in 12..14).
import { isQuat, badQuat, vec, mat, tolerance } from './validate.js';

export function matrices({ raw, out, coreError, quatResult }) {
  const toMat3 = raw('to_mat3'), toMat3Normalized = raw('to_mat3_normalized'), toMat4 = raw('to_mat4');
  const fromMat3 = raw('from_mat3'), fromMat3Orthogonalized = raw('from_mat3_orthogonalized'), fromMat4 = raw('from_mat4');
  const orthogonalityError = raw('orthogonality_error'), determinant = raw('determinant'), isRotation = raw('is_rotation');
  const M = new Float64Array(16);
  const V = new Float64Array(3);

  const matrixResult = (size) => {
    const s = out();
    const m = new Array(size);
    for (let i = 0; i < size; ++i) m[i] = s[i];
    return m;
  };
  const toMatrix = (fn, f, size) => (q) => {
    if (!isQuat(q)) badQuat(fn, 'q', q);
    const status = f(q.w, q.x, q.y, q.z);
    if (status !== 0) throw coreError(fn);
    return matrixResult(size);
  };
  /** Calls f with the nine entries of the 3×3 block of `m` (read into M), then `extra`. */
  const block = (f, extra) => f(M[0], M[1], M[2], M[3], M[4], M[5], M[6], M[7], M[8], extra);
  const measure = (fn, f) => (m) => {
    mat(fn, 'm', m, 9, M);
    const status = block(f);
    if (status !== 0) throw coreError(fn);
    return out()[0];
  };

  return {
    toMat3: toMatrix('toMat3', toMat3, 9),
    toMat3Normalized: toMatrix('toMat3Normalized', toMat3Normalized, 9),
    toMat4(q, translation) {
      if (!isQuat(q)) badQuat('toMat4', 'q', q);
      if (translation === undefined) V.fill(0);
      else vec('toMat4', 'translation', translation, V, 0);
      const status = toMat4(q.w, q.x, q.y, q.z, V[0], V[1], V[2]);
      if (status !== 0) throw coreError('toMat4');
      return matrixResult(16);
    },
    fromMat3(m, tol) {
      mat('fromMat3', 'm', m, 9, M);
      const status = block(fromMat3, tolerance('fromMat3', 'tol', tol, true));
      if (status !== 0) throw coreError('fromMat3');
      return quatResult('fromMat3');
    },
    fromMat3Orthogonalized(m) {
      mat('fromMat3Orthogonalized', 'm', m, 9, M);
      const status = block(fromMat3Orthogonalized);
      if (status !== 0) throw coreError('fromMat3Orthogonalized');
      return quatResult('fromMat3Orthogonalized');
    },
    fromMat4(m, tol) {
      mat('fromMat4', 'm', m, 16, M);
      const t = tolerance('fromMat4', 'tol', tol, true);
      const status = fromMat4(M[0], M[1], M[2], M[3], M[4], M[5], M[6], M[7], M[8], M[9], M[10], M[11], M[12], M[13], M[14], M[15], t);
      if (status !== 0) throw coreError('fromMat4');
      return quatResult('fromMat4');
    },
    orthogonalityError: measure('orthogonalityError', orthogonalityError),
    determinant: measure('determinant', determinant),
    isRotation(m, tol) {
      mat('isRotation', 'm', m, 9, M);
      return block(isRotation, tolerance('isRotation', 'tol', tol, false)) !== 0;
    },
  };
}
