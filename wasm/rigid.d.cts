// `require('quatkit/rigid')` (dist/rigid.cjs): only the asynchronous loader, since
// require() cannot wait for the WebAssembly module; reading any other name
// throws a TypeError that says to `await createRigid()` or import().
import type { QuatkitRigid } from './rigid.js';

/** Loads quatkit/rigid and resolves to its API: without options, the instance the ES module's exports are bound to. */
export declare function createRigid(options?: { simd?: boolean; wasmBinary?: Uint8Array }): Promise<QuatkitRigid>;
export { createRigid as default };
export type { QuatkitRigid };
