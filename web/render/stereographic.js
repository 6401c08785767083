// Quaternion space in three dimensions: the stereographic projection of the
// unit 3-sphere from its pole −1 = [−1, (0, 0, 0)] onto the hyperplane w = 0,
//   [w, (x, y, z)]  ↦  (x, y, z) / (1 + w).
// Why from −1: the identity lands at the centre, and a unit q = [cos θ/2,
// sin θ/2 n] lands at tan(θ/4) n — on its own rotation axis, at a distance
// that grows with the angle: the 180° turns fill the unit sphere, and −1
// (the 360° turn) is at infinity.  q and −q are antipodes of the 3-sphere;
// here −q lands at −p/|p|², the inversion of q's point through the unit
// sphere, on the same line through the centre.  Great circles of the
// 3-sphere (slerp's arcs) become circles or lines.
// The same formula is the central projection from −1 of the whole space,
// which maps straight lines to straight lines: lerp's points, inside the
// ball (not unit), are drawn by it too, so the chord q₁ → q₂ is drawn as the
// straight segment between the images of its ends.  Drawing code only: the
// quaternions it projects are quatkit's.

/** Where the page draws quaternion q in 3-D (a point [x, y, z]), or null at (or past) the pole −1. */
export function project(q) {
  const d = 1 + q.w;
  if (!(d > 1e-9)) return null;
  return [q.x / d, q.y / d, q.z / d];
}

/** The distance from the centre past which the view stops drawing (points further out are shown at this radius). */
export const reach = 1.75;
