// Integrating a constant angular velocity exactly, and its inverse
// (quatkit/integrate.hpp).  `frame` says which axes ω is expressed in:
// 'body' (the rotating body's own, what a strapped-on gyroscope measures)
// or 'world' (the fixed ones).  Radians per second, seconds.
import { R, readQuat, readVec, num, choice } from './validate.js';

const frames = ['body', 'world'];

export function integration({ raw, coreError, quatResult, vecResult }) {
  const integrate = raw('integrate'), angularVelocity = raw('angular_velocity');

  return {
    integrate(q, omega, dt, frame) {
      readQuat('integrate', 'q', q);
      const w = R[0], x = R[1], y = R[2], z = R[3];
      readVec('integrate', 'omega', omega);
      const ox = R[0], oy = R[1], oz = R[2];
      num('integrate', 'dt', dt);
      const f = choice('integrate', 'frame', frame, frames);
      if (integrate(w, x, y, z, ox, oy, oz, dt, f) !== 0) throw coreError('integrate');
      return quatResult('integrate');
    },
    angularVelocity(q0, q1, dt, frame) {
      readQuat('angularVelocity', 'q0', q0);
      const aw = R[0], ax = R[1], ay = R[2], az = R[3];
      readQuat('angularVelocity', 'q1', q1);
      const bw = R[0], bx = R[1], by = R[2], bz = R[3];
      num('angularVelocity', 'dt', dt);
      const f = choice('angularVelocity', 'frame', frame, frames);
      if (angularVelocity(aw, ax, ay, az, bw, bx, by, bz, dt, f) !== 0) throw coreError('angularVelocity');
      return vecResult('angularVelocity');
    },
  };
}
