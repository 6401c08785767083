// Typed arrays that live in the wasm heap, for zero-copy batch calls.
//
// Ownership.  A HeapArray owns `length` scalars of malloc'd memory.  Its
// `array` getter lends a view of them — a HeapFloat32Array / HeapFloat64Array,
// a subclass of Float32Array / Float64Array that holds its HeapArray — and
// every subarray of a lent view is lent too and holds it as well.  So the
// memory is freed (by dispose(), or by the FinalizationRegistry once the
// HeapArray is collected) never while any view it lent is reachable: keeping
// only `qk.allocF64(n).array`, or only `.array` of a HeapArray a batch
// function returned, keeps the memory.  Views are re-made after memory
// growth (the old ones are detached, and still hold their HeapArray, which
// is harmless).  dispose() is the explicit end: the memory is freed at once
// and the views lent before must not be used again (a batch call refuses
// them; reading them shows whatever the heap holds next).  Copies made from
// a view (slice, map, Float64Array.from) are ordinary typed arrays.
//
// Identity.  Only HeapArrays made by this instance are accepted by its batch
// functions: `inspect` reads the private fields (a brand check no Proxy,
// subclass getter or forged prototype passes), and `anyHeapArray` knows the
// HeapArrays of every instance, to say "another instance's" in messages.
// Each entry of the package (quatkit, quatkit/rigid, quatkit/motion) has its
// own module and heap: a HeapArray of another entry is refused too, with a
// message naming that entry (a registered symbol marks every HeapArray with
// its entry), while its `.array` — a view of another memory — is read as an
// ordinary typed array (copied in).
import { describe } from './validate.js';
import { maxHeapBytes } from './staging.js';
import { typedSubarray, typedBuffer, typedByteOffset, typedLength } from './intrinsics.js';

/** Every HeapArray of every instance of this entry (each entry's bundle has its own set). */
export const anyHeapArray = new WeakSet();
/** Marks every HeapArray, whichever entry's bundle made it, with its entry's name ('quatkit', 'quatkit/rigid', …). */
const entryMark = Symbol.for('quatkit.HeapArray.entry');
/** The entry whose module `value` is a HeapArray of (any entry's copy of the class), else undefined; for messages only. */
export function heapArrayEntry(value) {
  try {
    const d = typeof value === 'object' && value !== null ? Object.getOwnPropertyDescriptor(value, entryMark) : undefined;
    return typeof d?.value === 'string' ? d.value : undefined;
  } catch {
    return undefined; // a Proxy's throwing trap
  }
}

/**
 * The lent-view class over `Base` (Float32Array or Float64Array): a view
 * that holds its owner; `ownerOf` reads it (undefined for any other array).
 */
function lentViewClass(Base, name) {
  let ownerOf;
  class LentView extends Base {
    #owner;
    constructor(buffer, byteOffset, length, owner) {
      super(buffer, byteOffset, length);
      this.#owner = owner;
    }
    // Copies (slice, map, filter) are ordinary typed arrays; they own their memory.
    static get [Symbol.species]() {
      return Base;
    }
    /** A view of part of this one, lent as well: it holds the same HeapArray. */
    subarray(begin, end) {
      const part = typedSubarray(this, begin, end);
      return new LentView(typedBuffer(part), typedByteOffset(part), typedLength(part), this.#owner);
    }
    static {
      ownerOf = (view) => (#owner in view ? view.#owner : undefined);
    }
  }
  Object.defineProperty(LentView, 'name', { value: name });
  Object.freeze(LentView.prototype);
  return { View: Object.freeze(LentView), ownerOf };
}
const f32Views = lentViewClass(Float32Array, 'HeapFloat32Array');
const f64Views = lentViewClass(Float64Array, 'HeapFloat64Array');
/** The HeapArray that lent `view` (a typed array), or undefined. */
export const lenderOf = (view) => f32Views.ownerOf(view) ?? f64Views.ownerOf(view);

/** The heap arrays of one instantiated module of entry `entry` (named in messages). */
export function createHeapArrays(module, entry = 'quatkit') {
  /** The live heap arrays' regions, pointer → bytes: what a view of the wasm memory may lie in. */
  const live = new Map();
  const registry = new FinalizationRegistry((ptr) => {
    live.delete(ptr);
    module._free(ptr);
  });
  let inspect;

  class HeapArray {
    #ptr;
    #length;
    #kind;
    #view = null;

    /** @param {'f32' | 'f64'} kind @param {number} length scalars */
    constructor(kind, length) {
      if (kind !== 'f32' && kind !== 'f64') throw new RangeError(`HeapArray: \`kind\` must be 'f32' or 'f64', got ${describe(kind)}`);
      const fn = kind === 'f32' ? 'allocF32' : 'allocF64';
      if (typeof length !== 'number') throw new TypeError(`${fn}: \`length\` must be a number, got ${describe(length)}`);
      if (!Number.isInteger(length) || length < 0) {
        throw new RangeError(`${fn}: \`length\` must be a non-negative integer, got ${length}`);
      }
      const bytes = Math.max(1, length) * (kind === 'f32' ? 4 : 8);
      // Checked first: 2^32 + 8 bytes would reach malloc as 8 (found by tests/wasm/hostile.test.js).
      if (bytes > maxHeapBytes) throw new RangeError(`${fn}: \`length\` = ${length} scalars is ${bytes} bytes, more than the wasm heap can hold (2 GiB)`);
      const ptr = module._malloc(bytes);
      if (ptr === 0) throw new RangeError(`${fn}: cannot allocate \`length\` = ${length} scalars (${bytes} bytes) in the wasm heap (out of memory)`);
      live.set(ptr, bytes);
      this.#ptr = ptr;
      this.#length = length;
      this.#kind = kind;
      registry.register(this, ptr, this);
      anyHeapArray.add(this);
      Object.defineProperty(this, entryMark, { value: entry });
    }

    /** A HeapFloat32Array / HeapFloat64Array over the heap memory (re-made after growth); it keeps this HeapArray alive. */
    get array() {
      if (this.#ptr === 0) throw new TypeError('HeapArray: used after dispose()');
      const buffer = typedBuffer(module.HEAPU8);
      if (this.#view === null || typedBuffer(this.#view) !== buffer) {
        const View = this.#kind === 'f32' ? f32Views.View : f64Views.View;
        this.#view = new View(buffer, this.#ptr, this.#length, this);
      }
      return this.#view;
    }

    get length() { return this.#length; }
    get kind() { return this.#kind; }
    /** @internal the byte address in the heap */
    get pointer() {
      if (this.#ptr === 0) throw new TypeError('HeapArray: used after dispose()');
      return this.#ptr;
    }
    get disposed() { return this.#ptr === 0; }

    /** Frees the heap memory now. Idempotent.  Views lent before must not be used again. */
    dispose() {
      if (this.#ptr === 0) return;
      registry.unregister(this);
      live.delete(this.#ptr);
      module._free(this.#ptr);
      this.#ptr = 0;
      this.#view = null;
    }

    static {
      /** {pointer (0 once disposed), length, kind} of a HeapArray of this instance, else null; runs no user code. */
      inspect = (h) => (typeof h === 'object' && h !== null && #ptr in h ? { pointer: h.#ptr, length: h.#length, kind: h.#kind } : null);
    }
  }

  /** True when bytes [at, at + length) of the wasm memory lie within one live HeapArray. */
  function owns(at, length) {
    for (const [ptr, bytes] of live) if (at >= ptr && at + length <= ptr + bytes) return true;
    return false;
  }

  return {
    entry,
    HeapArray,
    inspect,
    owns,
    allocF32: (length) => new HeapArray('f32', length),
    allocF64: (length) => new HeapArray('f64', length),
  };
}
