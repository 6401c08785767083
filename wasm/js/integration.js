// Integrating a constant angular velocity exactly, and its inverse
// (quatkit/integrate.hpp).  `frame` says which axes ω is expressed in:
// 'body' (the rotating body's own, what a strapped-on gyroscope measures)
// or 'world' (the fixed ones).  Radians per second, seconds.
import { isQuat, badQuat, num, vec, choice } from './validate.js';

const frames = ['body', 'world'];

export function integration({ raw, coreError, quatResult, vecResult }) {
  const integrate = raw('integrate'), angularVelocity = raw('angular_velocity');
  const V = new Float64Array(3);

  return {
    integrate(q, omega, dt, frame) {
      if (!isQuat(q)) badQuat('integrate', 'q', q);
      vec('integrate', 'omega', omega, V, 0);
      num('integrate', 'dt', dt);
      const f = choice('integrate', 'frame', frame, frames);
      const status = integrate(q.w, q.x, q.y, q.z, V[0], V[1], V[2], dt, f);
      if (status !== 0) throw coreError('integrate');
      return quatResult('integrate');
    },
    angularVelocity(q0, q1, dt, frame) {
      if (!isQuat(q0)) badQuat('angularVelocity', 'q0', q0);
      if (!isQuat(q1)) badQuat('angularVelocity', 'q1', q1);
      num('angularVelocity', 'dt', dt);
      const f = choice('angularVelocity', 'frame', frame, frames);
      const status = angularVelocity(q0.w, q0.x, q0.y, q0.z, q1.w, q1.x, q1.y, q1.z, dt, f);
      if (status !== 0) throw coreError('angularVelocity');
      return vecResult('angularVelocity');
    },
  };
}
