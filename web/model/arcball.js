// Shoemake's arcball (K. Shoemake, "ARCBALL: a user interface for
// specifying three-dimensional orientation using a mouse", Graphics
// Interface 1992).  The ball is the unit sphere drawn in the 3-D view: a
// screen point is lifted onto it (outside its disc, onto its rim) and read
// in world coordinates through the camera's axes.  A drag from a to b is the
// quaternion product of the two points as pure quaternions,
//   b a* = [a·b, a×b],
// the rotation about a×b by twice the angle from a to b: the construction
// is itself quaternion algebra (the product of two unit pure quaternions is
// a rotation), done by quatkit.  Every move is measured from where the drag
// started, so the result depends on the drag's two ends only, not the path.

/** The screen point (CSS pixels) lifted onto the ball { cx, cy, r }, in world coordinates ([x, y, z], unit). */
export function ballPoint(x, y, ball, { right, up, back }) {
  let px = (x - ball.cx) / ball.r;
  let py = -(y - ball.cy) / ball.r;
  const d = px * px + py * py;
  let pz = 0;
  if (d > 1) {
    const s = 1 / Math.sqrt(d);
    px *= s;
    py *= s;
  } else pz = Math.sqrt(1 - d);
  return [0, 1, 2].map((i) => right[i] * px + up[i] * py + back[i] * pz);
}

/** The drag's rotation b a* (quatkit's product of the two points as pure quaternions). */
export function dragRotation(qk, a, b) {
  return qk.multiply(qk.fromWXYZ([0, ...b]), qk.conjugate(qk.fromWXYZ([0, ...a])));
}

/** q turned by the drag from a to b, in world axes: (b a*) q. */
export const dragged = (qk, start, a, b) => qk.multiply(dragRotation(qk, a, b), start);
