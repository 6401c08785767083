// Where the page gets quatkit's rigid-motion functions (poses, ScLERP,
// screws, skinning).  They are meant for their own entry, `quatkit/rigid`;
// until it exists they are looked up on the default entry's object.
// Switching is this one module.
const needed = ['makePose', 'composePoses', 'invertPose', 'transformPoints', 'sclerp', 'toScrew', 'poseToMat4', 'skinDualQuat', 'skinLinear'];

/** The rigid-motion functions of `qk`, or null when this build of the package has none (the rigid mode then says so). */
export function rigidApi(qk) {
  return needed.every((name) => typeof qk[name] === 'function') ? qk : null;
}
