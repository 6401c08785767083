// Finds, fetches and instantiates the right WebAssembly build: the SIMD one
// when the engine validates SIMD instructions, the scalar one otherwise.
// The module is handed its bytes (`wasmBinary`), so Emscripten's own file
// loading — fetch() on a path in Node, __dirname — is never reached.
// The exports that take or return strings get their JS side here
// (surface.js), under the names the area modules call.
import { createSurface } from './surface.js';

// A minimal module using one v128 instruction: (func (result v128) i32.const 0 i32x4.splat)
const simdProbe = new Uint8Array([
  0, 97, 115, 109, 1, 0, 0, 0, 1, 5, 1, 96, 0, 1, 123, 3, 2, 1, 0, 10, 10, 1, 8, 0, 65, 0, 253, 15, 253, 98, 11,
]);

/** True when this engine runs WebAssembly SIMD (checked once). */
export const simdSupported = (() => {
  try {
    return WebAssembly.validate(simdProbe);
  } catch {
    return false;
  }
})();

async function readBytes(url) {
  if (url.protocol === 'file:') {
    // Node: fetch() cannot read file: URLs.  The specifier is made at run
    // time (from the URL's scheme, "file:" → "node:") so that no bundler
    // resolves a Node built-in for the browser and no minifier folds it back
    // into a literal.
    const fsModule = `${url.protocol === 'file:' ? 'node' : ''}:fs/promises`;
    const { readFile } = await import(/* @vite-ignore */ fsModule);
    return readFile(url);
  }
  const response = await fetch(url);
  if (!response.ok) throw new Error(`quatkit: could not load ${url}: HTTP ${response.status}`);
  return new Uint8Array(await response.arrayBuffer());
}

/**
 * Loads the Emscripten module.  Bytes the caller handed in that are not a
 * quatkit build (another module, or one whose imports the glue does not
 * provide) reject with a RangeError naming `options.wasmBinary`, not with
 * whatever the glue tripped over.
 * @param {{ simd?: boolean, wasmBinary?: Uint8Array }} options force a build, or hand the bytes yourself
 */
export async function loadModule(options = {}) {
  const simd = options.simd ?? simdSupported;
  const glue = simd ? await import('./quatkit_simd.mjs') : await import('./quatkit_scalar.mjs');
  let module;
  if (options.wasmBinary === undefined) {
    const url = simd ? new URL('./quatkit_simd.wasm', import.meta.url) : new URL('./quatkit_scalar.wasm', import.meta.url);
    module = await glue.default({ wasmBinary: await readBytes(url) });
  } else {
    try {
      module = await glue.default({ wasmBinary: options.wasmBinary });
    } catch (error) {
      throw foreign(error?.message ?? String(error));
    }
    if (typeof module?._qk_build_name !== 'function' || typeof module._qk_out !== 'function') throw foreign('it does not export quatkit\'s functions');
  }
  Object.assign(module, createSurface(module));
  return { module, simd };
}

const foreign = (why) =>
  new RangeError(`createQuatkit: \`options.wasmBinary\` is not a quatkit build (${why}); pass dist/quatkit_simd.wasm or dist/quatkit_scalar.wasm of this version`);
