// Where the page gets quatkit's motion-over-time functions (sampleTrack,
// rotationSpline, angularVelocities, …): the package's `quatkit/motion`
// entry, its own WebAssembly module (the single-rotation page's `quatkit`
// holds none of it).
import { optionalEntry } from './optional-entry.js';

/** Resolves to the motion functions, or to null when they cannot be loaded (the keyframe mode is then offered disabled). */
export const loadMotionApi = () => optionalEntry('quatkit/motion', () => import('quatkit/motion'));
