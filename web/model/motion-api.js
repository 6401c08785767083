// Where the page gets quatkit's motion-over-time functions (sampleTrack,
// rotationSpline, angularVelocities, …): the package's `quatkit/motion`
// entry, its own WebAssembly module, loaded only by this import (the
// single-rotation page's `quatkit` holds none of it).

/** Resolves to the motion functions, or to null when they cannot be loaded (the keyframe mode is then offered disabled). */
export async function loadMotionApi() {
  try {
    return await import('quatkit/motion');
  } catch (error) {
    console.info(`quatkit/motion could not be loaded: ${error.message}`);
    return null;
  }
}
