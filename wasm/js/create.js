// `import { createQuatkit } from 'quatkit/create'`: loading the WebAssembly
// build of the C++ core yourself, with nothing loaded on import.
// `await createQuatkit()` loads it once and returns the API; with options (a
// forced build, or the .wasm bytes you fetched) it makes a new instance.
// The package's main entry (index.js) is this plus one default instance.
import { mainFiles, simdSupported } from './loader.js';
import { makeFactory } from './factory.js';
import { createApi } from './api.js';

export { QuatkitError } from './errors.js';
export { simdSupported };

/**
 * Loads quatkit (once: later calls return the same promise).
 * @param {{ simd?: boolean, wasmBinary?: Uint8Array }} [options] force the SIMD or scalar build, or pass the .wasm bytes
 */
export const createQuatkit = makeFactory(mainFiles, createApi);

export default createQuatkit;
