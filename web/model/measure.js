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

export function measure(qk, q) {
  const m3 = qk.toMat3(q);
  return {
    q,
    norm: qk.norm(q),
    unit: qk.isUnit(q),
    m3,
    m4: qk.toMat4(q),
    det: qk.determinant(m3),
    orthoError: qk.orthogonalityError(m3),
  };
}
