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
 * The files of the package's main module (`import 'quatkit'`).  Each entry
 * names its own: the glue and the .wasm of its SIMD and scalar builds, as
 * literal import() / new URL(…, import.meta.url) so that bundlers find them;
 * `marker`, an export of its glue only that module has, and `moduleId`,
 * what its qk_module_id() returns (wasm/CMakeLists.txt; bytes of another
 * module are refused); `entry` and `factory`, the
 * names the errors give.
 */
export const mainFiles = {
  entry: 'quatkit',
  factory: 'createQuatkit',
  marker: '_qk_multiply',
  moduleId: 20261201,
  glue: (simd) => (simd ? import('./quatkit_simd.mjs') : import('./quatkit_scalar.mjs')),
  wasm: (simd) => (simd ? new URL('./quatkit_simd.wasm', import.meta.url) : new URL('./quatkit_scalar.wasm', import.meta.url)),
  binaries: 'dist/quatkit_simd.wasm or dist/quatkit_scalar.wasm',
};

/**
 * Loads the Emscripten module of `files` (mainFiles, or an area entry's).
 * Bytes the caller handed in that are not that module (another module, or
 * one whose imports the glue does not provide) reject with a RangeError
 * naming `options.wasmBinary`, not with whatever the glue tripped over.
 * @param {{ simd?: boolean, wasmBinary?: Uint8Array }} options force a build, or hand the bytes yourself
 */
export async function loadModule(files, options = {}) {
  const simd = options.simd ?? simdSupported;
  const glue = await files.glue(simd);
  let module;
  if (options.wasmBinary === undefined) {
    module = await glue.default({ wasmBinary: await readBytes(files.wasm(simd)) });
  } else {
    const foreign = (why) =>
      new RangeError(`${files.factory}: \`options.wasmBinary\` is not a ${files.entry} build (${why}); pass ${files.binaries} of this version`);
    try {
      module = await glue.default({ wasmBinary: options.wasmBinary });
    } catch (error) {
      throw foreign(error?.message ?? String(error));
    }
    if (typeof module?.[files.marker] !== 'function' || typeof module._qk_out !== 'function') throw foreign('it does not export its functions');
    // The glue calls exports by minified names: in another module's bytes this runs whatever export has the
    // name (on an instance thrown away here), and no other function returns the id.
    let id;
    try {
      id = module._qk_module_id();
    } catch {
      /* a trap in the foreign instance */
    }
    if (id !== files.moduleId) throw foreign(`it is another module`);
  }
  Object.assign(module, createSurface(module));
  return { module, simd };
}
