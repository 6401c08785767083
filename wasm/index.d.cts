// `require('quatkit')` (dist/index.cjs): only the asynchronous loader, since
// require() cannot wait for the WebAssembly module; reading any other name of
// the API throws a TypeError that says to `await createQuatkit()` or import().
import type { Quatkit } from './quatkit.js';

/** Loads quatkit and resolves to the API: without options, the instance the ES module's exports are bound to. */
export declare function createQuatkit(options?: { simd?: boolean; wasmBinary?: Uint8Array }): Promise<Quatkit>;
export { createQuatkit as default };
export type { Quatkit };
