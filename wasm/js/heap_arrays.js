// Typed arrays that live in the wasm heap, for zero-copy batch calls.
// A heap array owns `length` scalars of malloc'd memory; its `array` getter
// returns a view that stays valid after memory growth (re-created when the
// heap's buffer changes).  Free it with dispose(); a FinalizationRegistry
// frees forgotten ones when they are garbage-collected (a safety net, not a
// schedule: call dispose() in loops).

import { describe } from './validate.js';

/** More bytes than a 32-bit wasm memory can hold: malloc's size_t would wrap such a request to a small one. */
export const maxHeapBytes = 2 ** 31;

export function createHeapArrays(module) {
  /** The live heap arrays' regions, pointer → bytes: what a view of the wasm memory may lie in. */
  const live = new Map();
  const registry = new FinalizationRegistry((ptr) => {
    live.delete(ptr);
    module._free(ptr);
  });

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
      const ptr = bytes <= maxHeapBytes ? module._malloc(bytes) : 0;
      if (ptr === 0) throw new RangeError(`${fn}: cannot allocate \`length\` = ${length} scalars in the wasm heap`);
      live.set(ptr, bytes);
      this.#ptr = ptr;
      this.#length = length;
      this.#kind = kind;
      registry.register(this, ptr, this);
    }

    /** A Float32Array / Float64Array over the heap memory (refreshed after growth). */
    get array() {
      if (this.#ptr === 0) throw new TypeError('HeapArray: used after dispose()');
      const heap = this.#kind === 'f32' ? module.HEAPF32 : module.HEAPF64;
      if (this.#view === null || this.#view.buffer !== heap.buffer) {
        this.#view = this.#kind === 'f32'
          ? new Float32Array(heap.buffer, this.#ptr, this.#length)
          : new Float64Array(heap.buffer, this.#ptr, this.#length);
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

    /** Frees the heap memory now. Idempotent. */
    dispose() {
      if (this.#ptr === 0) return;
      registry.unregister(this);
      live.delete(this.#ptr);
      module._free(this.#ptr);
      this.#ptr = 0;
      this.#view = null;
    }
  }

  /** True when bytes [at, at + length) of the wasm memory lie within one live HeapArray. */
  function owns(at, length) {
    for (const [ptr, bytes] of live) if (at >= ptr && at + length <= ptr + bytes) return true;
    return false;
  }

  return {
    HeapArray,
    owns,
    allocF32: (length) => new HeapArray('f32', length),
    allocF64: (length) => new HeapArray('f64', length),
  };
}
