// `import { composePoses, sclerp, skinDualQuat } from 'quatkit/rigid'`: rigid
// motion (poses, 4×4 and TRS, dual quaternions, screws, batches and
// skinning; rigid.js), an entry of its own with its own WebAssembly module,
// so that `import … from 'quatkit'` downloads none of it.  Ready on import
// like the main entry (top-level await on the default instance of
// `createRigid()`); `createRigid(options)` loads another instance (a forced
// build, or the .wasm bytes you fetched).  Its HeapArrays live in this
// module's heap: the main entry's batch functions refuse them (pass their
// `.array`, which is copied), and the reverse.
import { simdSupported } from './loader.js';
import { makeAreaFactory, loadOnImport } from './factory.js';
import { rigid } from './rigid.js';

export { QuatkitError } from './errors.js';
export { simdSupported };

const files = {
  entry: 'quatkit/rigid',
  factory: 'createRigid',
  marker: '_qk_pose_compose',
  moduleId: 20261202,
  glue: (simd) => (simd ? import('./quatkit_rigid_simd.mjs') : import('./quatkit_rigid_scalar.mjs')),
  wasm: (simd) => (simd ? new URL('./quatkit_rigid_simd.wasm', import.meta.url) : new URL('./quatkit_rigid_scalar.wasm', import.meta.url)),
  binaries: 'dist/quatkit_rigid_simd.wasm or dist/quatkit_rigid_scalar.wasm',
};

/**
 * Loads quatkit/rigid's module (once without options: the instance this
 * entry's exports are bound to).
 * @param {{ simd?: boolean, wasmBinary?: Uint8Array }} [options] force the SIMD or scalar build, or pass the .wasm bytes
 */
export const createRigid = makeAreaFactory(files, rigid);
export default createRigid;

const api = await loadOnImport(files.entry, createRigid);

export const {
  build,
  // poses
  identityPose, makePose, composePoses, invertPose, transformPoint, transformDirection, posesApproxEqual, formatPose, parsePose,
  // 4×4 and TRS
  poseToMat4, poseFromMat4, fromMat4WithoutTranslation, composeTrs, decomposeTrs,
  // dual quaternions
  dualQuatFromPose, dualQuatToPose, multiplyDualQuats, dualQuatConjugate, dualQuatNorm, normalizeDualQuat,
  invertDualQuat, dualQuatExp, dualQuatLog, dualQuatPow, blendDualQuats, dualQuatFromXYZW, dualQuatFromWXYZ,
  dualQuatToXYZW, dualQuatToWXYZ,
  // screws and exponential coordinates
  sclerp, toExpCoords, fromExpCoords, toScrew, fromScrew,
  // batches and skinning
  transformPoints, transformPointsEach, composePosePairs, skinDualQuat, skinLinear,
  heapBytes, allocF32, allocF64, HeapArray,
} = api;
