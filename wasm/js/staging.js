// The heap staging buffer: one malloc'd region through which ordinary
// arrays reach the functions that take pointers (mean, alignVectors, squad
// keys, batches).  It grows to the largest request (freeing the old region
// first, so there is only ever one) and is given back after a call that
// needed more than `keep` bytes, so one huge batch does not pin its memory.
//
// Lists of quaternions, vectors and numbers are first read — each element
// once, its getters run then — and packed into a JS-side Float64Array, then
// copied into the heap in one `set`.  A getter may call quatkit, which packs
// too: a call gets the shared pack only when no outer call is filling it,
// otherwise one of its own.  Nothing runs user code while the heap region
// is in use, and the region is released however the call ends.
import { readQuat, readVec, isNum, badNum } from './validate.js';
import { typedSet } from './intrinsics.js';

const keep = 1 << 20;
/** More bytes than a 32-bit wasm memory can hold: malloc's size_t would wrap such a request to a small one. */
export const maxHeapBytes = 2 ** 31;

export function createStaging(module) {
  let at = 0;
  let capacity = 0;

  /**
   * A pointer to at least `bytes` bytes (8-byte aligned), for function `fn`
   * (named in the RangeError when the heap cannot hold them).  May grow the
   * heap: take views afterwards.
   */
  function reserve(fn, bytes) {
    if (!(bytes <= maxHeapBytes)) throw new RangeError(`${fn}: the wasm heap cannot hold ${bytes} bytes of staging (at most 2 GiB)`);
    if (bytes <= capacity) return at;
    if (at !== 0) module._free(at);
    at = 0;
    capacity = 0;
    const size = Math.max(bytes, 256);
    const p = module._malloc(size);
    if (p === 0) throw new RangeError(`${fn}: cannot allocate ${bytes} bytes of staging in the wasm heap (out of memory)`);
    at = p;
    capacity = size;
    return at;
  }

  /** Gives a large region back; called after each call that reserved, however it ended. */
  function done() {
    if (capacity > keep) {
      module._free(at);
      at = 0;
      capacity = 0;
    }
  }

  // ---- packing lists of doubles ----
  const shared = { data: new Float64Array(64), used: 0, busy: false };
  const grow = (pack, n) => {
    if (pack.used + n <= pack.data.length) return;
    const bigger = new Float64Array(Math.max(2 * pack.data.length, pack.used + n));
    bigger.set(pack.data.subarray(0, pack.used));
    pack.data = bigger;
  };
  const room = (fn, name, pack, doubles) => {
    if (8 * (pack.used + doubles) > maxHeapBytes) throw new RangeError(`${fn}: \`${name}\` is too long for the wasm heap (at most 2 GiB staged)`);
    grow(pack, doubles);
  };

  /** Packs `n` quaternions of `list` (w, x, y, z each); returns their offset in doubles. */
  function quats(fn, name, list, n, pack) {
    room(fn, name, pack, 4 * n);
    const start = pack.used;
    for (let i = 0; i < n; ++i) {
      readQuat(fn, `${name}[${i}]`, list[i], pack.data, pack.used);
      pack.used += 4;
    }
    return start;
  }
  /** Packs `n` vectors of `list` (x, y, z each); returns their offset in doubles. */
  function vectors(fn, name, list, n, pack) {
    room(fn, name, pack, 3 * n);
    const start = pack.used;
    for (let i = 0; i < n; ++i) {
      readVec(fn, `${name}[${i}]`, list[i], pack.data, pack.used);
      pack.used += 3;
    }
    return start;
  }
  /** Packs `n` finite numbers ≥ 0 of `list` (weights); returns their offset in doubles. */
  function weights(fn, name, list, n, pack) {
    room(fn, name, pack, n);
    const start = pack.used;
    for (let i = 0; i < n; ++i) {
      const w = list[i];
      if (!isNum(w)) badNum(fn, `${name}[${i}]`, w);
      if (w < 0) throw new RangeError(`${fn}: \`${name}[${i}]\` must be >= 0, got ${w}`);
      pack.data[pack.used++] = w;
    }
    return start;
  }

  /**
   * Packs with `fill(pack)` (which calls quats / vectors / weights and may
   * run user getters), copies the pack into the heap, and returns
   * `use(address of offset 0)`: the core call, which runs no user code.
   */
  function staged(fn, fill, use) {
    const pack = shared.busy ? { data: new Float64Array(64), used: 0, busy: true } : shared;
    pack.busy = true;
    pack.used = 0;
    try {
      fill(pack);
      const p = reserve(fn, 8 * Math.max(pack.used, 1));
      try {
        typedSet(module.HEAPF64, pack.data.subarray(0, pack.used), p >> 3);
        return use(p);
      } finally {
        done();
      }
    } finally {
      pack.busy = false;
    }
  }

  /** `use(pointer)` with the `n` quaternions of `list` staged. */
  const withQuats = (fn, name, list, n, use) => staged(fn, (pack) => quats(fn, name, list, n, pack), use);

  return { reserve, done, staged, quats, vectors, weights, withQuats };
}
