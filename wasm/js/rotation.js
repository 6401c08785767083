// Rotating vectors (quatkit/rotate.hpp), axis–angle (axis_angle.hpp) and the
// rotation vector (rotation_vector.hpp).
import { R, readQuat, badQuat, readVec, num, checkVecOut } from './validate.js';

export function rotation({ raw, out, coreError, quatResult, vecResult }) {
  const rotate = raw('rotate'), rotateSandwich = raw('rotate_sandwich'), rotateInverse = raw('rotate_inverse');
  const fromAxisAngle = raw('from_axis_angle'), toAxisAngle = raw('to_axis_angle'), angle = raw('angle');
  const fromRotationVector = raw('from_rotation_vector'), toRotationVector = raw('to_rotation_vector');

  const rotator = (fn, f) => (q, v, o) => {
    readQuat(fn, 'q', q);
    const w = R[0], x = R[1], y = R[2], z = R[3];
    readVec(fn, 'v', v);
    const vx = R[0], vy = R[1], vz = R[2];
    checkVecOut(fn, o);
    if (f(w, x, y, z, vx, vy, vz) !== 0) throw coreError(fn);
    return vecResult(fn, o);
  };
  /** One-quaternion export that cannot fail (it returns no status), with the result `result()` reads. */
  const fromQuat = (fn, f, result) => (q) => {
    readQuat(fn, 'q', q);
    f(R[0], R[1], R[2], R[3]);
    return result();
  };

  return {
    // The hot path (bench/): its own function, so its call site sees one wasm function, and its own locals, checked in place (as multiply's).
    rotate(q, v, o) {
      if (typeof q !== 'object' || q === null) badQuat('rotate', 'q', q);
      const w = q.w, x = q.x, y = q.y, z = q.z;
      if (!(typeof w === 'number' && typeof x === 'number' && typeof y === 'number' && typeof z === 'number' && w - w + (x - x) + (y - y) + (z - z) === 0)) badQuat('rotate', 'q', q, w, x, y, z);
      readVec('rotate', 'v', v);
      const vx = R[0], vy = R[1], vz = R[2];
      checkVecOut('rotate', o);
      if (rotate(w, x, y, z, vx, vy, vz) !== 0) throw coreError('rotate');
      return vecResult('rotate', o);
    },
    rotateSandwich: rotator('rotateSandwich', rotateSandwich),
    rotateInverse: rotator('rotateInverse', rotateInverse),
    fromAxisAngle(axis, a) {
      readVec('fromAxisAngle', 'axis', axis);
      const x = R[0], y = R[1], z = R[2];
      if (fromAxisAngle(x, y, z, num('fromAxisAngle', 'angle', a)) !== 0) throw coreError('fromAxisAngle');
      return quatResult('fromAxisAngle');
    },
    toAxisAngle: fromQuat('toAxisAngle', toAxisAngle, () => {
      const s = out();
      return { axis: { x: s[0], y: s[1], z: s[2] }, angle: s[3] };
    }),
    angle: fromQuat('angle', angle, () => out()[0]),
    fromRotationVector(r) {
      readVec('fromRotationVector', 'r', r);
      if (fromRotationVector(R[0], R[1], R[2]) !== 0) throw coreError('fromRotationVector');
      return quatResult('fromRotationVector');
    },
    toRotationVector(q) {
      readQuat('toRotationVector', 'q', q);
      if (toRotationVector(R[0], R[1], R[2], R[3]) !== 0) throw coreError('toRotationVector');
      return vecResult('toRotationVector');
    },
  };
}
