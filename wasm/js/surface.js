// The module's exports that are not numbers in, numbers out, under the
// names and shapes the area modules call them by.  createSurface (every
// module: wasm/src/runtime.cpp, set on `module` by the loader):
// module.lastError, module.heapBytes, module.buildName, module.Notation,
// module.ComponentOrder, and the text helpers module.cString and
// module.withText.  mainSurface (the main module: wasm/src/surface.cpp, set
// by api.js): module.formatQuat, module.parseQuat, module.eulerConventionNames,
// module.parseEulerConvention, module.meanOf.  The strings are converted here: UTF-8 in the wasm heap, in a buffer
// allocated for the call and freed after it.  Outcomes start with `ok` (or
// `code`), keys no quaternion has, so that they never share a hidden class
// with the user's {w, x, y, z} objects (tests/wasm/engine_shapes.test.js).
const encoder = new TextEncoder();
const decoder = new TextDecoder();

/** The functions and enums the area modules expect on `module`. */
export function createSurface(module) {
  const outAt = module._qk_out();
  const out = () => new Float64Array(module.HEAPF64.buffer, outAt, 8);

  /** The NUL-terminated UTF-8 string at `ptr`. */
  function cString(ptr) {
    const heap = module.HEAPU8;
    let end = ptr;
    while (heap[end] !== 0) ++end;
    return decoder.decode(heap.subarray(ptr, end));
  }

  /** Calls `use(pointer, bytes)` with `text` as UTF-8 in the heap. */
  function withText(fn, text, use) {
    const bytes = encoder.encode(text);
    const ptr = module._malloc(bytes.length + 1);
    if (ptr === 0) throw new RangeError(`${fn}: the text (${bytes.length} bytes of UTF-8) does not fit in the wasm heap`);
    try {
      module.HEAPU8.set(bytes, ptr);
      return use(ptr, bytes.length);
    } finally {
      module._free(ptr);
    }
  }

  /** The error of the last export that failed: {code, message, position}. */
  const lastError = () => ({
    code: cString(module._qk_last_error_code()),
    message: cString(module._qk_last_error_message()),
    position: module._qk_last_error_position(),
  });
  module._qk_enum_values();
  const values = Array.from(out().subarray(0, 5));
  const enumOf = (names, first) => Object.freeze(Object.fromEntries(names.map((name, i) => [name, Object.freeze({ value: values[first + i] })])));

  return {
    Notation: enumOf(['sheet', 'hamilton', 'array_wxyz'], 0),
    ComponentOrder: enumOf(['wxyz', 'xyzw'], 3),
    lastError,
    cString,
    withText,
    heapBytes: () => module._qk_heap_bytes(),
    /** 'simd' or 'scalar': which binary this is, as it says itself (qk.build). */
    buildName: () => cString(module._qk_build_name()),
  };
}

/** The main module's text and mean exports, over createSurface's helpers (already on `module`). */
export function mainSurface(module) {
  const { cString, withText, lastError } = module;
  const outAt = module._qk_out();
  const out = () => new Float64Array(module.HEAPF64.buffer, outAt, 8);
  /** A quaternion outcome of a status and the out area. */
  function quatOutcome(status) {
    if (status !== 0) return { ok: false, w: 1, x: 0, y: 0, z: 0, error: lastError() };
    const o = out();
    return { ok: true, w: o[0], x: o[1], y: o[2], z: o[3], error: null };
  }
  return {
    formatQuat: (w, x, y, z, notation, digits) => cString(module._qk_format_quat(w, x, y, z, notation.value, digits)),
    parseQuat: (text) => withText('parse', text, (ptr, bytes) => quatOutcome(module._qk_parse_quat(ptr, bytes))),
    eulerConventionNames: () => cString(module._qk_euler_convention_names()),
    parseEulerConvention(seq, caller) {
      const status = withText('parseEulerConvention', seq, (ptr, bytes) => module._qk_parse_euler_convention(ptr, bytes, caller));
      return status === 0 ? { ok: true, index: out()[0], error: null } : { ok: false, index: -1, error: lastError() };
    },
    meanOf: (quats, weights, n) => quatOutcome(module._qk_mean_of(quats, weights, n)),
  };
}
