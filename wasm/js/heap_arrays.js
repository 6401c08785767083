// Typed arrays that live in the wasm heap, for zero-copy batch calls.
// A heap array owns `length` scalars of malloc'd memory; its `array` getter
// returns a view that stays valid after memory growth (re-created when the
// heap's buffer changes).  Free it with dispose(); a FinalizationRegistry
// frees forgotten ones when they are garbage-collected (a safety net, not a
// schedule: call dispose() in loops).

export function createHeapArrays(module) {
  const registry = new FinalizationRegistry((ptr) => module._free(ptr));

  class HeapArray {
    #ptr;
    #length;
    #kind;
    #view = null;

    /** @param {'f32' | 'f64'} kind @param {number} length scalars */
    constructor(kind, length) {
      if (kind !== 'f32' && kind !== 'f64') throw new RangeError(`HeapArray: \`kind\` must be 'f32' or 'f64', got ${String(kind)}`);
      const fn = kind === 'f32' ? 'allocF32' : 'allocF64';
      if (typeof length !== 'number') throw new TypeError(`${fn}: \`length\` must be a number, got ${typeof length}`);
      if (!Number.isInteger(length) || length < 0) {
        throw new RangeError(`${fn}: \`length\` must be a non-negative integer, got ${length}`);
      }
      const bytes = kind === 'f32' ? 4 : 8;
      const ptr = module._malloc(Math.max(1, length) * bytes);
      if (ptr === 0) throw new RangeError(`${fn}: cannot allocate ${length} scalars in the wasm heap`);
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
      module._free(this.#ptr);
      this.#ptr = 0;
      this.#view = null;
    }
  }

  return {
    HeapArray,
    allocF32: (length) => new HeapArray('f32', length),
    allocF64: (length) => new HeapArray('f64', length),
  };
}
