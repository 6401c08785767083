// Everything the page says about one quaternion, computed by quatkit:
// its norm, whether it is unit, the sheet's matrix M_q (3×3 and 4×4),
// det(M_q) and the orthogonality error ‖MᵀM − I‖ that shows the stretch.

/**
 * True when the page can show q: non-zero, and every measure finite (det M_q
 * = ‖q‖⁶ overflows for ‖q‖ beyond ~1e51: quatkit reports it, and the page
 * refuses such a q rather than fail to draw it).
 */
export function usable(qk, q) {
  if (![q.w, q.x, q.y, q.z].every(Number.isFinite)) return false; // the text may spell NaN or inf
  try {
    return measure(qk, q).norm > 0;
  } catch (error) {
    if (error?.name === 'QuatkitError') return false;
    throw error;
  }
}

/**
 * "Unit" on the page means |‖q‖ − 1| ≤ 1e-6: a unit quaternion written with
 * float32 precision (components rounded to 24 bits, ‖q‖ off by up to a few
 * 1e-8, e.g. [0.70710677, (0, 0, 0.70710677)]) is a rotation to that
 * precision, and the page must not call it a stretch.  (quatkit's default,
 * 16 ε, is the double-precision test.)
 */
export const unitTolerance = 1e-6;

/** Angle (radians) below which q/‖q‖ counts as the identity rotation in the note-8 explanation. */
const identityAngle = 1e-12;

export function measure(qk, q) {
  const m3 = qk.toMat3(q);
  const norm = qk.norm(q);
  return {
    q,
    norm,
    unit: qk.isUnit(q, unitTolerance),
    /** q/‖q‖ is the identity (so M_q = I whatever ‖q‖): decided on the rotation, not on M_q looking orthogonal. */
    identity: norm > 0 && qk.angularDistance(q, qk.identity()) <= identityAngle,
    m3,
    m4: qk.toMat4(q),
    det: qk.determinant(m3),
    orthoError: qk.orthogonalityError(m3),
  };
}
