// The engine's own typed-array accessors, captured when the package loads.
// A typed array is measured through them, never through its own `length`,
// `byteOffset` or `buffer`: a subclass can override those getters and a
// Proxy can answer anything, and a kernel sized from a lying `length` writes
// past its block.  None of these runs user code, and on something that is
// not a typed array (a Proxy of one included) `typedArrayName` is undefined.

const TypedArrayPrototype = Object.getPrototypeOf(Uint8Array.prototype);
const uncurry = (f) => Function.prototype.call.bind(f);
const getter = (proto, key) => uncurry(Object.getOwnPropertyDescriptor(proto, key).get);

/** 'Float32Array', 'Float64Array', … for a genuine typed array (any subclass), else undefined. */
export const typedArrayName = getter(TypedArrayPrototype, Symbol.toStringTag);
/** Its length in elements (0 once its buffer is detached or shrunk below it). */
export const typedLength = getter(TypedArrayPrototype, 'length');
export const typedByteOffset = getter(TypedArrayPrototype, 'byteOffset');
export const typedByteLength = getter(TypedArrayPrototype, 'byteLength');
export const typedBuffer = getter(TypedArrayPrototype, 'buffer');
/** %TypedArray%.prototype.set and .subarray, immune to a patched prototype or an own property. */
export const typedSet = uncurry(TypedArrayPrototype.set);
export const typedSubarray = uncurry(TypedArrayPrototype.subarray);
const typedFill = uncurry(TypedArrayPrototype.fill);

/**
 * True when the typed array's buffer is detached or was resized below the
 * view (both read as length 0; an honest empty array does not throw here):
 * fill over an empty range validates the array and writes nothing.
 */
export function unusable(a) {
  if (typedLength(a) !== 0) return false;
  try {
    typedFill(a, typedArrayName(a).startsWith('Big') ? 0n : 0, 0, 0);
    return false;
  } catch {
    return true;
  }
}

/** True for an Array (a Proxy of one included) or a genuine typed array. */
export function isList(v) {
  if (typedArrayName(v) !== undefined) return true;
  try {
    return Array.isArray(v);
  } catch {
    return false; // a revoked Proxy
  }
}
