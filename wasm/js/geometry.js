// Geometry of rotations: angular distance, the shortest arc between two
// directions, look rotations and the swing–twist decomposition
// (quatkit/angular_distance.hpp, from_two_vectors.hpp, look_rotation.hpp,
// swing_twist.hpp).
import { isQuat, badQuat, vec, choice } from './validate.js';

const forwardAxes = ['-z', '+z'];

export function geometry({ raw, coreError, quatResult, pairScalar }) {
  const angularDistance = raw('angular_distance'), fromTwoVectors = raw('from_two_vectors');
  const lookRotation = raw('look_rotation'), swingTwist = raw('swing_twist');
  const V = new Float64Array(6);

  return {
    angularDistance: pairScalar('angularDistance', angularDistance),
    fromTwoVectors(from, to) {
      vec('fromTwoVectors', 'from', from, V, 0);
      vec('fromTwoVectors', 'to', to, V, 3);
      const status = fromTwoVectors(V[0], V[1], V[2], V[3], V[4], V[5]);
      if (status !== 0) throw coreError('fromTwoVectors');
      return quatResult('fromTwoVectors');
    },
    lookRotation(forward, up, forwardAxis) {
      vec('lookRotation', 'forward', forward, V, 0);
      vec('lookRotation', 'up', up, V, 3);
      const axis = choice('lookRotation', 'forwardAxis', forwardAxis, forwardAxes, 0);
      const status = lookRotation(V[0], V[1], V[2], V[3], V[4], V[5], axis);
      if (status !== 0) throw coreError('lookRotation');
      return quatResult('lookRotation');
    },
    swingTwist(q, axis) {
      if (!isQuat(q)) badQuat('swingTwist', 'q', q);
      vec('swingTwist', 'axis', axis, V, 0);
      const status = swingTwist(q.w, q.x, q.y, q.z, V[0], V[1], V[2]);
      if (status !== 0) throw coreError('swingTwist');
      return { swing: quatResult('swingTwist', undefined, 0), twist: quatResult('swingTwist', undefined, 4) };
    },
  };
}
