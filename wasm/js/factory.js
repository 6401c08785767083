// The loading function of an entry (quatkit's createQuatkit, quatkit/rigid's
// createRigid, quatkit/motion's createMotion): without options it loads the
// entry's module once and later calls return the same promise; with options
// (a forced build, or the .wasm bytes you fetched) it makes a new instance.
import { loadModule } from './loader.js';
import { describe } from './validate.js';
import { createAreaApi } from './instance.js';

/** The factory of the entry whose files are `files` (loader.js) and whose API `createApi(module)` makes. */
export function makeFactory(files, createApi) {
  const fn = files.factory;
  let loading = null;
  const load = (options) => loadModule(files, options).then(({ module }) => createApi(module));

  /** The error for options the factory cannot use, else null (checked before loading, so no half-made instance). */
  function badOptions(options) {
    if (typeof options !== 'object' || options === null) {
      return new TypeError(`${fn}: \`options\` must be an object {simd?, wasmBinary?}, got ${describe(options)}`);
    }
    const { simd, wasmBinary } = options;
    if (simd !== undefined && typeof simd !== 'boolean') return new TypeError(`${fn}: \`options.simd\` must be a boolean, got ${describe(simd)}`);
    if (wasmBinary === undefined) return null;
    if (!(wasmBinary instanceof Uint8Array || wasmBinary instanceof ArrayBuffer)) {
      return new TypeError(`${fn}: \`options.wasmBinary\` must be a Uint8Array of the .wasm file, got ${describe(wasmBinary)}`);
    }
    let valid = false;
    try {
      valid = WebAssembly.validate(wasmBinary);
    } catch {
      /* a detached buffer */
    }
    return valid ? null : new RangeError(`${fn}: \`options.wasmBinary\` is not a valid WebAssembly module`);
  }

  return {
    [fn](options) {
      if (options !== undefined) {
        const bad = badOptions(options);
        return bad !== null ? Promise.reject(bad) : load(options);
      }
      loading ??= load();
      return loading;
    },
  }[fn];
}

/**
 * The default instance an entry's top-level await waits for (index.js,
 * rigid_entry.js, motion_entry.js), with an error that says how to load it
 * yourself when it cannot be loaded on import.
 */
export function loadOnImport(entry, factory) {
  return factory().catch((error) => {
    throw new Error(
      `${entry}: could not load its WebAssembly module on import (${error?.message ?? error}). ` +
        `To load it yourself (e.g. from bytes you fetched), call ${factory.name}({ wasmBinary })` +
        (entry === 'quatkit' ? " of import { createQuatkit } from 'quatkit/create'" : ''),
      { cause: error },
    );
  });
}

/**
 * The factory of an area entry (quatkit/rigid, quatkit/motion): its module
 * `files` (with `entry`, its name), and `area(instance)`, its functions.
 */
export const makeAreaFactory = (files, area) => makeFactory(files, (module) => createAreaApi(module, files.entry, area));
