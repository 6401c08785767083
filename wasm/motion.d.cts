// `require('quatkit/motion')` (dist/motion.cjs): only the asynchronous loader, since
// require() cannot wait for the WebAssembly module; reading any other name
// throws a TypeError that says to `await createMotion()` or import().
import type { QuatkitMotion } from './motion.js';

/** Loads quatkit/motion and resolves to its API: without options, the instance the ES module's exports are bound to. */
export declare function createMotion(options?: { simd?: boolean; wasmBinary?: Uint8Array }): Promise<QuatkitMotion>;
export { createMotion as default };
export type { QuatkitMotion };
