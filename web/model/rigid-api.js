// Where the page gets quatkit's rigid-motion functions (poses, ScLERP,
// screws, skinning).  They are meant for their own entry, `quatkit/rigid`;
// until it exists they are looked up on the default entry's object.
// Switching is this one module.
const needed = ['makePose', 'composePoses', 'invertPose', 'transformPoint', 'transformPoints', 'sclerp', 'toScrew', 'poseToMat4', 'skinDualQuat', 'skinLinear'];

/** Resolves to the rigid-motion functions, or to null when this build of the package has none (the rigid mode is then offered disabled). */
export async function loadRigidApi(qk) {
  return needed.every((name) => typeof qk[name] === 'function') ? qk : null;
}
