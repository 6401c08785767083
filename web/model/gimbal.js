// The gimbal of an Euler convention: three nested rings, the outer one
// turning about the first axis of the (intrinsic) sequence, each inner one
// carried by the rings outside it.  For intrinsic "ABC", q = qA(a₁) qB(a₂) qC(a₃):
// ring i turns about axis i as the outer rings have turned it, and ring 3's
// frame is q itself.  An extrinsic sequence is the intrinsic one read
// backwards (model/euler-names.js).  Near gimbal lock the pivots of rings 1
// and 3 line up: the three pivots span only a plane, and turning about the
// axis perpendicular to the pivots of rings 1 and 2 is the freedom lost.
// Every rotation and product here is quatkit's.
import { asIntrinsic } from './euler-names.js';

const unit = { X: [1, 0, 0], Y: [0, 1, 0], Z: [0, 0, 1] };
const vec = (v) => [v.x, v.y, v.z];

/** How close to lock a pose must be for the page to say so (degrees between the pivots of rings 1 and 3). */
export const nearLock = 12;

/**
 * The rings of q in `seq`: [{ letter, axis (world, unit), frame (quaternion), m (M_q of the frame) }],
 * outer to inner, and how far from lock: `aligned` (degrees between the pivots
 * of rings 1 and 3, 0 = locked) and `lost` (the world axis no small change of
 * the angles turns about, when locked).
 */
export function gimbalRings(qk, q, seq) {
  const { seq: intrinsic, from } = asIntrinsic(seq);
  const angles = qk.toEuler(q, seq).angles;
  let frame = qk.identity();
  const rings = [];
  for (let i = 0; i < 3; ++i) {
    const letter = intrinsic[i];
    const axis = vec(qk.rotate(frame, unit[letter])); // the pivot, as the outer rings have turned it
    frame = qk.multiply(frame, qk.fromAxisAngle(unit[letter], angles[from[i]]));
    rings.push({ letter, axis, frame, m: qk.toMat3(frame) });
  }
  const between = qk.angle(qk.fromTwoVectors(rings[0].axis, rings[2].axis), { degrees: true });
  const aligned = Math.min(between, 180 - between);
  // axis₁ × axis₂: the vector part of the product of the two pivots as pure quaternions
  const p = qk.multiply(qk.fromWXYZ([0, ...rings[0].axis]), qk.fromWXYZ([0, ...rings[1].axis]));
  const lost = vec(qk.normalize({ w: 0, x: p.x, y: p.y, z: p.z }));
  return { rings, aligned, lost, sequence: intrinsic };
}
