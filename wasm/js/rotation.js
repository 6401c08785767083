// Rotating vectors (quatkit/rotate.hpp), axis–angle (axis_angle.hpp) and the
// rotation vector (rotation_vector.hpp).
import { isQuat, isQuatType, badQuat, recheck, num, vec } from './validate.js';

export function rotation({ raw, out, coreError, quatResult, vecResult }) {
  const rotate = raw('rotate'), rotateSandwich = raw('rotate_sandwich'), rotateInverse = raw('rotate_inverse');
  const fromAxisAngle = raw('from_axis_angle'), toAxisAngle = raw('to_axis_angle'), angle = raw('angle');
  const fromRotationVector = raw('from_rotation_vector'), toRotationVector = raw('to_rotation_vector');
  const V = new Float64Array(3);

  const rotator = (fn, f) => (q, v, o) => {
    if (!isQuat(q)) badQuat(fn, 'q', q);
    vec(fn, 'v', v, V, 0);
    const status = f(q.w, q.x, q.y, q.z, V[0], V[1], V[2]);
    if (status !== 0) throw coreError(fn);
    return vecResult(fn, o);
  };

  return {
    rotate(q, v, o) {
      if (!isQuatType(q)) badQuat('rotate', 'q', q);
      vec('rotate', 'v', v, V, 0);
      const status = rotate(q.w, q.x, q.y, q.z, V[0], V[1], V[2]);
      if (status !== 0) {
        recheck('rotate', 'q', q);
        throw coreError('rotate');
      }
      return vecResult('rotate', o);
    },
    rotateSandwich: rotator('rotateSandwich', rotateSandwich),
    rotateInverse: rotator('rotateInverse', rotateInverse),
    fromAxisAngle(axis, a) {
      vec('fromAxisAngle', 'axis', axis, V, 0);
      const status = fromAxisAngle(V[0], V[1], V[2], num('fromAxisAngle', 'angle', a));
      if (status !== 0) throw coreError('fromAxisAngle');
      return quatResult('fromAxisAngle');
    },
    toAxisAngle(q) {
      if (!isQuat(q)) badQuat('toAxisAngle', 'q', q);
      toAxisAngle(q.w, q.x, q.y, q.z);
      const s = out();
      return { axis: { x: s[0], y: s[1], z: s[2] }, angle: s[3] };
    },
    angle(q) {
      if (!isQuat(q)) badQuat('angle', 'q', q);
      angle(q.w, q.x, q.y, q.z);
      return out()[0];
    },
    fromRotationVector(r) {
      vec('fromRotationVector', 'r', r, V, 0);
      const status = fromRotationVector(V[0], V[1], V[2]);
      if (status !== 0) throw coreError('fromRotationVector');
      return quatResult('fromRotationVector');
    },
    toRotationVector(q) {
      if (!isQuat(q)) badQuat('toRotationVector', 'q', q);
      const status = toRotationVector(q.w, q.x, q.y, q.z);
      if (status !== 0) throw coreError('toRotationVector');
      return vecResult('toRotationVector');
    },
  };
}
