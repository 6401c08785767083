// Quaternion ↔ rotation matrix (quatkit/to_matrix.hpp, from_matrix.hpp) and
// the matrix measures of matrix.hpp.  Matrices are plain arrays in
// column-major order: Mat3 = 9 numbers, Mat4 = 16 (translation in 12..14).
import { R, readQuat, readVec, readNumbers, tolerance } from './validate.js';

export function matrices({ raw, out, coreError, quatResult }) {
  const toMat3 = raw('to_mat3'), toMat3Normalized = raw('to_mat3_normalized'), toMat4 = raw('to_mat4');
  const fromMat3 = raw('from_mat3'), fromMat3Orthogonalized = raw('from_mat3_orthogonalized'), fromMat4 = raw('from_mat4');
  const orthogonalityError = raw('orthogonality_error'), determinant = raw('determinant'), isRotation = raw('is_rotation');

  const matrixResult = (size) => {
    const s = out();
    const m = new Array(size);
    for (let i = 0; i < size; ++i) m[i] = s[i];
    return m;
  };
  const toMatrix = (fn, f, size) => (q) => {
    readQuat(fn, 'q', q);
    if (f(R[0], R[1], R[2], R[3]) !== 0) throw coreError(fn);
    return matrixResult(size);
  };
  /** Reads matrix `m` of `size` numbers into R (column-major). */
  const readMatrix = (fn, m, size) => readNumbers(fn, 'm', m, size, R, `an array of ${size} numbers (column-major)`, 'numbers (column-major)');
  /** Calls f with the nine entries of the 3×3 block in R, then `extra`. */
  const block = (f, extra) => f(R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8], extra);
  const measure = (fn, f) => (m) => {
    readMatrix(fn, m, 9);
    if (block(f) !== 0) throw coreError(fn);
    return out()[0];
  };

  return {
    toMat3: toMatrix('toMat3', toMat3, 9),
    toMat3Normalized: toMatrix('toMat3Normalized', toMat3Normalized, 9),
    toMat4(q, translation) {
      readQuat('toMat4', 'q', q);
      const w = R[0], x = R[1], y = R[2], z = R[3];
      if (translation === undefined) R.fill(0, 0, 3);
      else readVec('toMat4', 'translation', translation);
      if (toMat4(w, x, y, z, R[0], R[1], R[2]) !== 0) throw coreError('toMat4');
      return matrixResult(16);
    },
    fromMat3(m, tol) {
      readMatrix('fromMat3', m, 9);
      // tolerance() reads a number, no user code: R still holds m.
      if (block(fromMat3, tolerance('fromMat3', 'tol', tol, true)) !== 0) throw coreError('fromMat3');
      return quatResult('fromMat3');
    },
    fromMat3Orthogonalized(m) {
      readMatrix('fromMat3Orthogonalized', m, 9);
      if (block(fromMat3Orthogonalized) !== 0) throw coreError('fromMat3Orthogonalized');
      return quatResult('fromMat3Orthogonalized');
    },
    fromMat4(m, tol) {
      readMatrix('fromMat4', m, 16);
      const t = tolerance('fromMat4', 'tol', tol, true);
      if (fromMat4(R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8], R[9], R[10], R[11], R[12], R[13], R[14], R[15], t) !== 0) throw coreError('fromMat4');
      return quatResult('fromMat4');
    },
    orthogonalityError: measure('orthogonalityError', orthogonalityError),
    determinant: measure('determinant', determinant),
    isRotation(m, tol) {
      readMatrix('isRotation', m, 9);
      return block(isRotation, tolerance('isRotation', 'tol', tol, false)) !== 0;
    },
  };
}
