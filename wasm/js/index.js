// quatkit for JavaScript: `const qk = await createQuatkit()` loads the
// WebAssembly build of the C++ core once and returns the API.
import { loadModule, simdSupported } from './loader.js';
import { createApi } from './api.js';
import { describe } from './validate.js';

export { QuatkitError } from './errors.js';
export { simdSupported };

let loading = null;

/**
 * Loads quatkit (once: later calls return the same promise).
 * @param {{ simd?: boolean, wasmBinary?: Uint8Array }} [options] force the SIMD or scalar build, or pass the .wasm bytes
 */
export function createQuatkit(options) {
  if (options !== undefined) {
    const bad = badOptions(options);
    if (bad !== null) return Promise.reject(bad);
    return loadModule(options).then(createApi);
  }
  loading ??= loadModule().then(createApi);
  return loading;
}

/** The error for options createQuatkit cannot use, else null (checked before loading, so no half-made instance). */
function badOptions(options) {
  if (typeof options !== 'object' || options === null) {
    return new TypeError(`createQuatkit: \`options\` must be an object {simd?, wasmBinary?}, got ${describe(options)}`);
  }
  const { simd, wasmBinary } = options;
  if (simd !== undefined && typeof simd !== 'boolean') return new TypeError(`createQuatkit: \`options.simd\` must be a boolean, got ${describe(simd)}`);
  if (wasmBinary === undefined) return null;
  if (!(wasmBinary instanceof Uint8Array || wasmBinary instanceof ArrayBuffer)) {
    return new TypeError(`createQuatkit: \`options.wasmBinary\` must be a Uint8Array of the .wasm file, got ${describe(wasmBinary)}`);
  }
  let valid = false;
  try {
    valid = WebAssembly.validate(wasmBinary);
  } catch {
    /* a detached buffer */
  }
  return valid ? null : new RangeError('createQuatkit: `options.wasmBinary` is not a valid WebAssembly module');
}

export default createQuatkit;
