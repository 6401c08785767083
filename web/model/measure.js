// Everything the page says about one quaternion, computed by quatkit:
// its norm, whether it is unit, the sheet's matrix M_q (3×3 and 4×4),
// det(M_q) and the orthogonality error ‖MᵀM − I‖ that shows the stretch.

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
