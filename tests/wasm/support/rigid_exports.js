// The functions of the package's `quatkit/rigid` entry (wasm/js/rigid.js).
// tests/wasm/rigid.test.js exercises every one of them (and checks that this
// list is complete).
export const rigidExports = [
  'identityPose', 'makePose', 'composePoses', 'invertPose', 'transformPoint', 'transformDirection', 'posesApproxEqual',
  'formatPose', 'parsePose', 'poseToMat4', 'poseFromMat4', 'fromMat4WithoutTranslation', 'composeTrs', 'decomposeTrs',
  'dualQuatFromPose', 'dualQuatToPose', 'multiplyDualQuats', 'dualQuatConjugate', 'dualQuatNorm', 'normalizeDualQuat',
  'invertDualQuat', 'dualQuatExp', 'dualQuatLog', 'dualQuatPow', 'blendDualQuats', 'dualQuatFromXYZW', 'dualQuatFromWXYZ',
  'dualQuatToXYZW', 'dualQuatToWXYZ', 'sclerp', 'toExpCoords', 'fromExpCoords', 'toScrew', 'fromScrew',
  'transformPoints', 'transformPointsEach', 'composePosePairs', 'skinDualQuat', 'skinLinear',
];
