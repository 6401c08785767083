// `import { sampleTrack, rotationSpline, gltfSample } from 'quatkit/motion'`:
// motion over time (keyframe tracks, squad with times, the C² rotation
// spline, glTF samplers, sampled angular velocity, Magnus integration,
// rotate-towards; motion.js), an entry of its own with its own WebAssembly
// module, so that `import … from 'quatkit'` downloads none of it.  Ready on
// import like the main entry (top-level await on the default instance of
// `createMotion()`); `createMotion(options)` loads another instance.  Its
// HeapArrays live in this module's heap: the other entries refuse them (pass
// their `.array`, which is copied), and the reverse.
import { simdSupported } from './loader.js';
import { makeAreaFactory, loadOnImport } from './factory.js';
import { motion } from './motion.js';

export { QuatkitError } from './errors.js';
export { simdSupported };

const files = {
  entry: 'quatkit/motion',
  factory: 'createMotion',
  marker: '_qk_track_slerp_f64',
  moduleId: 20261203,
  glue: (simd) => (simd ? import('./quatkit_motion_simd.mjs') : import('./quatkit_motion_scalar.mjs')),
  wasm: (simd) => (simd ? new URL('./quatkit_motion_simd.wasm', import.meta.url) : new URL('./quatkit_motion_scalar.wasm', import.meta.url)),
  binaries: 'dist/quatkit_motion_simd.wasm or dist/quatkit_motion_scalar.wasm',
};

/**
 * Loads quatkit/motion's module (once without options: the instance this
 * entry's exports are bound to).
 * @param {{ simd?: boolean, wasmBinary?: Uint8Array }} [options] force the SIMD or scalar build, or pass the .wasm bytes
 */
export const createMotion = makeAreaFactory(files, motion);
export default createMotion;

const api = await loadOnImport(files.entry, createMotion);

export const {
  build,
  // keyframe tracks, the C² spline, glTF samplers
  sampleTrack, resampleTrack, rotationSpline, gltfSample,
  // trajectories and stepping
  angularVelocities, integrateAngularVelocity, rotateTowards,
  heapBytes, allocF32, allocF64, HeapArray,
} = api;
