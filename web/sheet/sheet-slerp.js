// The sheet's §7 evaluated exactly as written — cos θ = q₁·q₂ (quatkit's
// dot), θ = acos of it, coefficients sin((1−t)θ)/sin θ and sin(tθ)/sin θ,
// combined by quatkit (scale, add) — naive on purpose: it is what the
// panel shows breaking (0/0 at q₁·q₂ = 1, huge coefficients at θ = π, the
// long way when q₁·q₂ < 0) beside quatkit's slerp(q₁, q₂, t, 'as_given').

export function sheetSlerp(qk, q1, q2, t) {
  const dot = qk.dot(q1, q2);
  const theta = Math.acos(dot); // NaN when rounding puts the dot past ±1
  const sinTheta = Math.sin(theta);
  const a = Math.sin((1 - t) * theta) / sinTheta;
  const b = Math.sin(t * theta) / sinTheta;
  const finite = Number.isFinite(a) && Number.isFinite(b);
  const combined = finite ? qk.add(qk.scale(q1, a), qk.scale(q2, b)) : null;
  const slerp = qk.slerp(q1, q2, t, 'as_given');
  const shortest = qk.slerp(q1, q2, t, 'shortest');
  const error = combined === null ? NaN : qk.norm(qk.subtract(combined, slerp));
  // θ without acos (which keeps half the digits near ±1): from quatkit's rotation angle 2·acos|q₁·q₂|, exact near 0
  const distance = qk.angularDistance(q1, q2);
  const accurateTheta = dot >= 0 ? distance / 2 : Math.PI - distance / 2;
  return { dot, theta, sinTheta, a, b, combined, slerp, shortest, error, accurateTheta };
}
