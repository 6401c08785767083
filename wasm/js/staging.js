// The heap staging buffer: one malloc'd region through which ordinary
// arrays reach the functions that take pointers (mean, alignVectors, squad keys,
// batches).  It grows to the largest request (freeing the old region
// first, so there is only ever one) and is given back after a call that
// needed more than `keep` bytes, so one huge batch does not pin its memory.
//
// Lists of quaternions, vectors and numbers are first validated and packed
// into a JS-side Float64Array (so no user getter runs while the heap is in
// use), then copied into the heap in one `set` by `commit`.
import { isQuat, badQuat, isNum, badNum, vec } from './validate.js';

const keep = 1 << 20;

export function createStaging(module) {
  let at = 0;
  let capacity = 0;

  /** A pointer to at least `bytes` bytes (8-byte aligned).  May grow the heap: take views afterwards. */
  function reserve(bytes) {
    if (bytes <= capacity) return at;
    if (at !== 0) module._free(at);
    at = 0;
    capacity = 0;
    const size = Math.max(bytes, 256);
    const p = module._malloc(size);
    if (p === 0) throw new RangeError(`quatkit: cannot allocate ${bytes} bytes in the wasm heap`);
    at = p;
    capacity = size;
    return at;
  }

  /** Gives a large region back; called after each call that reserved. */
  function done() {
    if (capacity > keep) {
      module._free(at);
      at = 0;
      capacity = 0;
    }
  }

  // ---- packing lists of doubles ----
  let pack = new Float64Array(64);
  let used = 0;
  const grow = (n) => {
    if (used + n <= pack.length) return;
    const bigger = new Float64Array(Math.max(2 * pack.length, used + n));
    bigger.set(pack.subarray(0, used));
    pack = bigger;
  };

  /** Starts a new pack. */
  function begin() {
    used = 0;
  }
  /** Packs quaternions (w, x, y, z each); returns their offset in doubles. */
  function quats(fn, name, list) {
    const start = used;
    grow(4 * list.length);
    for (let i = 0; i < list.length; ++i) {
      const q = list[i];
      if (!isQuat(q)) badQuat(fn, `${name}[${i}]`, q);
      pack[used] = q.w;
      pack[used + 1] = q.x;
      pack[used + 2] = q.y;
      pack[used + 3] = q.z;
      used += 4;
    }
    return start;
  }
  /** Packs vectors (x, y, z each); returns their offset in doubles. */
  function vectors(fn, name, list) {
    const start = used;
    grow(3 * list.length);
    for (let i = 0; i < list.length; ++i) {
      vec(fn, `${name}[${i}]`, list[i], pack, used);
      used += 3;
    }
    return start;
  }
  /** Packs finite numbers ≥ 0 (weights); returns their offset in doubles. */
  function weights(fn, name, list) {
    const start = used;
    grow(list.length);
    for (let i = 0; i < list.length; ++i) {
      const w = list[i];
      if (!isNum(w)) badNum(fn, `${name}[${i}]`, w);
      if (w < 0) throw new RangeError(`${fn}: \`${name}[${i}]\` must be >= 0, got ${w}`);
      pack[used++] = w;
    }
    return start;
  }
  /** Copies the pack into the heap; returns the byte address of offset 0. */
  function commit() {
    const p = reserve(8 * Math.max(used, 1));
    module.HEAPF64.set(pack.subarray(0, used), p >> 3);
    return p;
  }

  return { reserve, done, begin, quats, vectors, weights, commit };
}
