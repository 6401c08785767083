// Geometry of rotations: angular distance, the shortest arc between two
// directions, look rotations and the swing–twist decomposition
// (quatkit/angular_distance.hpp, from_two_vectors.hpp, look_rotation.hpp,
// swing_twist.hpp).
import { R, readQuat, readVec, choice, degreesOption } from './validate.js';

const forwardAxes = ['-z', '+z'];

export function geometry({ raw, coreError, quatResult, pairScalar }) {
  const angularDistance = raw('angular_distance'), fromTwoVectors = raw('from_two_vectors');
  const lookRotation = raw('look_rotation'), swingTwist = raw('swing_twist');

  return {
    angularDistance: pairScalar('angularDistance', angularDistance, degreesOption),
    fromTwoVectors(from, to) {
      readVec('fromTwoVectors', 'from', from);
      const ax = R[0], ay = R[1], az = R[2];
      readVec('fromTwoVectors', 'to', to);
      if (fromTwoVectors(ax, ay, az, R[0], R[1], R[2]) !== 0) throw coreError('fromTwoVectors');
      return quatResult('fromTwoVectors');
    },
    lookRotation(forward, up, forwardAxis) {
      readVec('lookRotation', 'forward', forward);
      const fx = R[0], fy = R[1], fz = R[2];
      readVec('lookRotation', 'up', up);
      const ux = R[0], uy = R[1], uz = R[2];
      const axis = choice('lookRotation', 'forwardAxis', forwardAxis, forwardAxes, 0);
      if (lookRotation(fx, fy, fz, ux, uy, uz, axis) !== 0) throw coreError('lookRotation');
      return quatResult('lookRotation');
    },
    swingTwist(q, axis) {
      readQuat('swingTwist', 'q', q);
      const w = R[0], x = R[1], y = R[2], z = R[3];
      readVec('swingTwist', 'axis', axis);
      if (swingTwist(w, x, y, z, R[0], R[1], R[2]) !== 0) throw coreError('swingTwist');
      return { swing: quatResult('swingTwist', undefined, 0), twist: quatResult('swingTwist', undefined, 4) };
    },
  };
}
