// Where the page gets quatkit's motion-over-time functions (sampleTrack,
// rotationSpline, angularVelocities, …).  They are meant for their own entry,
// `quatkit/motion`; until it exists they are looked up on the default
// entry's object.  Switching is this one module.
const needed = ['sampleTrack', 'rotationSpline', 'angularVelocities'];

/** Resolves to the motion functions, or to null when this build of the package has none (the keyframe mode is then offered disabled). */
export async function loadMotionApi(qk) {
  return needed.every((name) => typeof qk[name] === 'function') ? qk : null;
}
