// quatkit for JavaScript: `const qk = await createQuatkit()` loads the
// WebAssembly build of the C++ core once and returns the API.
import { loadModule, simdSupported } from './loader.js';
import { createApi } from './api.js';

export { QuatkitError } from './errors.js';
export { simdSupported };

let loading = null;

/**
 * Loads quatkit (once: later calls return the same promise).
 * @param {{ simd?: boolean, wasmBinary?: Uint8Array }} [options] force the SIMD or scalar build, or pass the .wasm bytes
 */
export function createQuatkit(options) {
  if (options !== undefined) return loadModule(options).then(({ module, simd }) => createApi(module, simd));
  loading ??= loadModule().then(({ module, simd }) => createApi(module, simd));
  return loading;
}

export default createQuatkit;
