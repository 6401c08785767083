// The axis and angle the page shows for q: the description that gives back
// q/‖q‖ sign included (quatkit's toAxisAngle returns an angle in [0, π]
// and so describes q or −q; the angle is taken past 180° when it described −q).

/** Axis (unit) and angle (radians, in [0, 2π]) with fromAxisAngle(axis, angle) = q/‖q‖, sign included; q ≠ 0. */
export function axisAngleOf(qk, q) {
  const aa = qk.toAxisAngle(q);
  let axis = [aa.axis.x, aa.axis.y, aa.axis.z];
  let angle = aa.angle;
  if (qk.dot(qk.fromAxisAngle(axis, angle), q) < 0) {
    axis = axis.map((v) => -v);
    angle = 2 * Math.PI - angle;
  }
  return { axis, angle };
}
