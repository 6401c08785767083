// Quaternion ↔ rotation matrix (quatkit/to_matrix.hpp, from_matrix.hpp) and
// the matrix measures of matrix.hpp.  Matrices are plain arrays in
// column-major order: Mat3 = 9 numbers, Mat4 = 16 (translation in 12..14),
// or row-major (numpy, scipy) with { layout: 'row-major' } on the conversions.
import { R, readQuat, readVec, readNumbers, tolerance, rowMajorOption, transpose } from './validate.js';

export function matrices({ raw, out, coreError, quatResult }) {
  const toMat3 = raw('to_mat3'), toMat3Normalized = raw('to_mat3_normalized'), toMat4 = raw('to_mat4');
  const fromMat3 = raw('from_mat3'), fromMat3Orthogonalized = raw('from_mat3_orthogonalized'), fromMat4 = raw('from_mat4');
  const orthogonalityError = raw('orthogonality_error'), determinant = raw('determinant'), isRotation = raw('is_rotation');

  /** The matrix result (size 9 or 16), column-major or transposed to row-major. */
  const matrixResult = (size, rowMajor) => {
    const s = out();
    const m = new Array(size);
    for (let i = 0; i < size; ++i) m[i] = s[i];
    if (rowMajor) transpose(m, size === 9 ? 3 : 4);
    return m;
  };
  const toMatrix = (fn, f, size) => (q, options) => {
    readQuat(fn, 'q', q);
    const w = R[0], x = R[1], y = R[2], z = R[3];
    const rowMajor = rowMajorOption(fn, options);
    if (f(w, x, y, z) !== 0) throw coreError(fn);
    return matrixResult(size, rowMajor);
  };
  /** Reads matrix `m` of `size` numbers into R, column-major (transposed when `rowMajor`). */
  const readMatrix = (fn, m, size, rowMajor = false) => {
    const layout = rowMajor ? 'row-major' : 'column-major';
    readNumbers(fn, 'm', m, size, R, `an array of ${size} numbers (${layout})`, `numbers (${layout})`);
    if (rowMajor) transpose(R, size === 9 ? 3 : 4);
  };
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
    toMat4(q, translation, options) {
      readQuat('toMat4', 'q', q);
      const w = R[0], x = R[1], y = R[2], z = R[3];
      if (translation === undefined) R.fill(0, 0, 3);
      else readVec('toMat4', 'translation', translation);
      const tx = R[0], ty = R[1], tz = R[2];
      const rowMajor = rowMajorOption('toMat4', options);
      if (toMat4(w, x, y, z, tx, ty, tz) !== 0) throw coreError('toMat4');
      return matrixResult(16, rowMajor);
    },
    fromMat3(m, tol, options) {
      // options first (its getter may call quatkit, which reads into R), then m into R.
      const rowMajor = rowMajorOption('fromMat3', options);
      readMatrix('fromMat3', m, 9, rowMajor);
      // tolerance() reads a number, no user code: R still holds m.
      if (block(fromMat3, tolerance('fromMat3', 'tol', tol, true)) !== 0) throw coreError('fromMat3');
      return quatResult('fromMat3');
    },
    fromMat3Orthogonalized(m, options) {
      const rowMajor = rowMajorOption('fromMat3Orthogonalized', options);
      readMatrix('fromMat3Orthogonalized', m, 9, rowMajor);
      if (block(fromMat3Orthogonalized) !== 0) throw coreError('fromMat3Orthogonalized');
      return quatResult('fromMat3Orthogonalized');
    },
    fromMat4(m, tol, options) {
      const rowMajor = rowMajorOption('fromMat4', options);
      readMatrix('fromMat4', m, 16, rowMajor);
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
