// Batch functions over typed arrays (quatkit/batch.hpp): Float32Array data
// runs the float kernels, Float64Array the double ones.  Quaternion arrays
// are interleaved in the order of `options.order` ('wxyz' default, or
// 'xyzw' for gl-matrix, three.js and glTF), vectors x y z, matrices
// column-major.
//
// Operands are HeapArrays (zero-copy: the kernel works in place in the heap),
// typed-array views of the wasm memory itself (also used in place), or
// ordinary typed arrays, copied in and out through the staging buffer.  The
// result goes to `options.out` when given, else to a new array of the
// input's kind — a HeapArray when any operand is one.
//
// Each function reads its arguments first — `q`, then `options.order` and
// `options.out`, each once: the only reads that can run user code — then
// measures the arrays (brand check and the engine's own typed-array
// getters, no user code), checks every size before allocating anything,
// and releases whatever it allocated if it fails after that.
import { R, readQuat, num, choice, describe, rowMajorOption, transpose } from './validate.js';
import { typedArrayName, typedLength, typedByteOffset, typedBuffer, typedSet, unusable } from './intrinsics.js';
import { anyHeapArray, lenderOf } from './heap_arrays.js';
import { maxHeapBytes } from './staging.js';
import { QuatkitError } from './errors.js';

const orders = ['wxyz', 'xyzw'];
const typeName = { f32: 'Float32Array', f64: 'Float64Array' };
const bytesOf = { f32: 4, f64: 8 };

// NaN, ±Infinity and overflow as the scalar functions have them: the kernels
// scan their output (wasm/src/batch.cpp) and return 1, the first element
// whose result is not finite in the output area, instead of a silent NaN.
// The raw arithmetic's domain, |component| ≤ √max / 2 (README, "Errors and degenerate input").
const domain = { f32: '9.2e18', f64: '6.7e153' };
const F32_MAX = 3.4028234663852886e38;

const inFloat = (x) => Number.isFinite(Math.fround(x));
/** The first of w, x, y, z (0 … 3) that float data cannot hold, else -1. */
const lostInFloat = (w, x, y, z) => (!inFloat(w) ? 0 : !inFloat(x) ? 1 : !inFloat(y) ? 2 : !inFloat(z) ? 3 : -1);
/** The QuatkitError for a finite `value` that float data cannot hold (it would become ±Infinity). */
function beyondFloat(fn, name, value) {
  return new QuatkitError(`${fn}: \`${name}\` = ${value} is beyond the float range of Float32Array data (|x| ≤ ${F32_MAX})`, 'non_finite', 0);
}

/**
 * The QuatkitError for element i, whose result the kernel found not finite: it
 * names the input that was not finite where that input can still be read (one
 * used in place now holds results), else it is an overflow of finite input.
 */
function notFinite(fn, kind, heap, inputs, outPointer, bytes, i) {
  let cause = null;
  let inPlace = false;
  for (const [name, op, stride] of inputs) {
    if (op.pointer === outPointer) inPlace = true;
    else {
      const at = op.pointer / bytes + i * stride;
      if (!heap.subarray(at, at + stride).every(Number.isFinite)) {
        cause = `\`${name}\`[${i}] has a NaN or infinite component`;
        break;
      }
    }
  }
  cause ??= inPlace
    ? `the result for element ${i} is not finite (a NaN or infinite input, or an overflow)`
    : `the result for element ${i} overflows (finite input past the arithmetic's domain, |component| ≤ ${domain[kind]} for ${typeName[kind]} data)`;
  return new QuatkitError(`${fn}: ${cause}`, 'non_finite', i);
}

/** The message for an operand that is not a HeapArray of this instance but is or looks like one; null otherwise. */
function notOurs(fn, name, value, HeapArray) {
  const must = `${fn}: \`${name}\` must be a HeapArray of this instance, a Float32Array or a Float64Array`;
  if (anyHeapArray.has(value)) return `${must}, got a HeapArray of another quatkit instance (each instance has its own heap: copy it with .array.slice())`;
  try {
    if (value instanceof HeapArray || value?.constructor?.name === 'HeapArray') {
      return `${must}, got an object that only looks like a HeapArray (a Proxy or copy of one, or an object with its prototype): pass the HeapArray itself`;
    }
  } catch {
    /* a throwing trap: it is not one */
  }
  return null;
}

export function batch({ module, raw, out: bridgeOut }, staging, { HeapArray, inspect, pointerOf, lengthOf, kindOf, owns }) {
  // The kernels' component_order values, from the core's enum (surface.js).
  const orderValue = orders.map((name) => module.ComponentOrder[name].value);
  const kernels = {};
  for (const kind of ['f32', 'f64']) {
    const k = (name) => raw(`${name}_${kind}`);
    kernels[kind] = {
      rotateVectors: k('rotate_vectors'),
      rotateVectorsEach: k('rotate_vectors_each'),
      multiplyPairs: k('multiply_pairs'),
      slerpPairs: k('slerp_pairs'),
      slerpPairsEach: k('slerp_pairs_each'),
      normalize: k('normalize'),
      toMat3: k('to_mat3'),
      toMat4: k('to_mat4'),
    };
  }

  /** What an argument is: its kind, length, and either a heap pointer or the array to copy.  Runs no user code. */
  function operand(fn, name, value) {
    const h = inspect(value);
    if (h !== null) {
      if (h.pointer === 0) throw new TypeError(`${fn}: \`${name}\` is a HeapArray that was disposed`);
      return { kind: h.kind, length: h.length, pointer: h.pointer, array: null, heap: value };
    }
    const tag = typedArrayName(value);
    if (tag !== 'Float32Array' && tag !== 'Float64Array') {
      throw new TypeError(notOurs(fn, name, value, HeapArray) ?? `${fn}: \`${name}\` must be a Float32Array, a Float64Array or a HeapArray, got ${describe(value)}`);
    }
    if (unusable(value)) {
      throw new TypeError(`${fn}: \`${name}\`'s buffer is detached or was shrunk below it (a view of the wasm heap from before it grew? re-read HeapArray.array)`);
    }
    const kind = tag === 'Float32Array' ? 'f32' : 'f64';
    const length = typedLength(value), at = typedByteOffset(value);
    const inHeap = typedBuffer(value) === typedBuffer(module.HEAPU8);
    if (inHeap) {
      const lender = lenderOf(value);
      if (lender !== undefined && inspect(lender)?.pointer === 0) throw new TypeError(`${fn}: \`${name}\` is a view of a HeapArray that was disposed`);
      // A view of the wasm memory is used in place: only inside a HeapArray, or
      // a kernel would write over the module's own data (found by tests/wasm/hostile.test.js).
      if (!owns(at, length * bytesOf[kind])) {
        throw new RangeError(`${fn}: \`${name}\` views wasm memory that no live HeapArray owns (use a HeapArray's .array or a subarray of it)`);
      }
    }
    return { kind, length, pointer: inHeap ? at : -1, array: inHeap ? null : value, heap: null };
  }

  /**
   * `options.order` and `options.out` — and `options.layout` for the matrix
   * kernels (`matrices`) — each read once: their getters run here, before
   * anything is measured.
   */
  function optionsOf(fn, options, matrices = false) {
    if (options === undefined) return set(orderValue[0], undefined, false);
    if (typeof options !== 'object' || options === null) {
      throw new TypeError(`${fn}: \`options\` must be an object {order?, out?${matrices ? ', layout?' : ''}}, got ${describe(options)}`);
    }
    const order = options.order;
    const out = options.out;
    const rowMajor = matrices && rowMajorOption(fn, options);
    return set(orderValue[choice(fn, 'options.order', order, orders, 0)], out, rowMajor);
  }
  // optionsOf's result, one object reused (no garbage per call): read it into locals at once, before
  // anything can call quatkit again.  Written after the getters ran, so a nested call cannot leave its own.
  const opts = { order: 0, out: undefined, rowMajor: false };
  const set = (order, out, rowMajor) => ((opts.order = order), (opts.out = out), (opts.rowMajor = rowMajor), opts);

  // ---- the allocation-free path: every operand a live HeapArray of this instance, `out` given ----
  let fastKind = 'f32';
  /** No overlap between p (l scalars) and the output at po (lo scalars), or exactly it (in place). */
  const apart = (p, l, po, lo) => (p === po ? l === lo : p + l <= po || po + lo <= p);
  /**
   * The element count n of a call whose inputs `a` (sa scalars per element)
   * and `b` (sb; null when there is none) and output `out` (so) are live
   * HeapArrays of this instance of one kind and matching sizes, the output
   * exactly an input or apart from them; -1 otherwise, and the general path
   * (run) takes the call, to stage typed arrays or to say what is wrong.
   * Runs no user code and allocates nothing; sets fastKind.
   */
  function heapCount(a, sa, b, sb, out, so) {
    const pa = pointerOf(a), po = pointerOf(out);
    if (pa <= 0 || po <= 0) return -1;
    const kind = kindOf(a), la = lengthOf(a), lo = lengthOf(out), B = bytesOf[kind];
    if (kindOf(out) !== kind || la % sa !== 0 || lo !== (la / sa) * so || !apart(pa, la * B, po, lo * B)) return -1;
    if (b !== null) {
      const pb = pointerOf(b);
      if (pb <= 0 || kindOf(b) !== kind || lengthOf(b) !== (la / sa) * sb || !apart(pb, lengthOf(b) * B, po, lo * B)) return -1;
    }
    fastKind = kind;
    return la / sa;
  }
  /** A kernel's status on the fast path: 0, or the error run would give (notFinite) for the inputs named. */
  function fastStatus(fn, status, out, a, nameA, sa, b, nameB, sb) {
    if (status === 0) return out;
    const inputs = [[nameA, { pointer: pointerOf(a) }, sa]];
    if (b !== null) inputs.push([nameB, { pointer: pointerOf(b) }, sb]);
    throw notFinite(fn, fastKind, fastKind === 'f32' ? module.HEAPF32 : module.HEAPF64, inputs, pointerOf(out), bytesOf[fastKind], bridgeOut()[0]);
  }

  /** The output HeapArray of a call, named after `fn` when the heap cannot hold it. */
  function allocateResult(fn, kind, length) {
    try {
      return new HeapArray(kind, length);
    } catch (error) {
      throw new RangeError(`${fn}: cannot allocate the result (${length} scalars) in the wasm heap: ${error.message.replace(/^\w+: /, '')}`);
    }
  }

  /**
   * Runs one kernel.  `inputs`: [name, operand, stride] with stride the
   * scalars per element (all must hold the same number of elements n);
   * `extras`: operands staged as they are (rotateVectors's one quaternion);
   * `outStride`: scalars per result element; `outValue`: options.out;
   * `rowMajor`: the matrix results transposed.
   * Checks kinds, lengths, counts and sizes, then stages what is not in the
   * heap, calls `call(kernels, pointers of extras then inputs, output
   * pointer, n)`, and returns the output array.
   */
  function run(fn, inputs, outStride, outValue, call, extras = [], rowMajor = false) {
    const [firstName, first, firstStride] = inputs[0];
    const kind = first.kind;
    const bytes = bytesOf[kind];
    for (const [name, op, stride] of inputs) {
      if (op.kind !== kind) throw new TypeError(`${fn}: \`${name}\` is a ${typeName[op.kind]} but \`${firstName}\` is a ${typeName[kind]}: use one kind`);
      if (op.length % stride !== 0) throw new RangeError(`${fn}: \`${name}\`'s length must be a multiple of ${stride}, got ${op.length}`);
    }
    const n = first.length / firstStride;
    for (const [name, op, stride] of inputs) {
      if (op.length / stride !== n) {
        throw new RangeError(`${fn}: \`${name}\` must hold ${n} elements (${n * stride} numbers) to match \`${firstName}\`, got ${op.length}`);
      }
    }
    const anyHeap = inputs.some(([, op]) => op.heap !== null);
    const outLength = n * outStride;
    let out;
    if (outValue === undefined) {
      out = { kind, length: outLength, pointer: -1, array: null, heap: null };
    } else {
      out = operand(fn, 'options.out', outValue);
      if (out.kind !== kind) throw new TypeError(`${fn}: \`options.out\` is a ${typeName[out.kind]} but \`${firstName}\` is a ${typeName[kind]}: use one kind`);
      if (anyHeap && out.heap === null) throw new TypeError(`${fn}: \`options.out\` must be a HeapArray when an input is one`);
      if (out.length !== outLength) throw new RangeError(`${fn}: \`options.out\` must have ${outLength} numbers (${n} × ${outStride}), got ${out.length}`);
    }

    // The kernels allow an output that is exactly an input, never a partial
    // overlap (it would read elements already overwritten).
    if (out.pointer >= 0) {
      const outBytes = out.length * bytes;
      for (const [name, op] of inputs) {
        if (op.pointer < 0) continue;
        const opBytes = op.length * bytes;
        const overlap = op.pointer < out.pointer + outBytes && out.pointer < op.pointer + opBytes;
        if (overlap && !(op.pointer === out.pointer && opBytes === outBytes)) {
          throw new RangeError(`${fn}: \`options.out\` partially overlaps \`${name}\` in the wasm heap: use exactly \`${name}\` (in place) or separate memory`);
        }
      }
    }

    // Sizes, in plain arithmetic (no 32-bit wrap), all checked before anything is allocated.
    const operands = [...extras, ...inputs.map(([, op]) => op)];
    const newHeapOut = outValue === undefined && anyHeap;
    const staged = operands.filter((op) => op.pointer < 0);
    if (out.pointer < 0 && !newHeapOut) staged.push(out);
    const size = (op) => Math.ceil((op.length * bytes) / 8) * 8;
    const total = staged.reduce((sum, op) => sum + size(op), 0);
    const resultBytes = newHeapOut ? Math.max(1, outLength) * bytes : 0;
    if (total > maxHeapBytes || resultBytes > maxHeapBytes || total + resultBytes > maxHeapBytes) {
      throw new RangeError(`${fn}: ${n} elements need ${total + resultBytes} bytes in the wasm heap, more than it can hold (2 GiB)`);
    }

    if (newHeapOut) {
      out.heap = allocateResult(fn, kind, outLength);
      out.pointer = inspect(out.heap).pointer;
    }
    let result = outValue;
    try {
      if (staged.length > 0) {
        let at = staging.reserve(fn, total);
        for (const op of staged) {
          op.pointer = at;
          at += size(op);
        }
      }
      const heap = kind === 'f32' ? module.HEAPF32 : module.HEAPF64; // after reserve: it may have grown the memory
      for (const op of operands) if (op.array !== null) typedSet(heap, op.array, op.pointer / bytes);

      if (call(kernels[kind], operands.map((op) => op.pointer), out.pointer, n) !== 0) {
        throw notFinite(fn, kind, heap, inputs, out.pointer, bytes, bridgeOut()[0]);
      }

      const from = out.pointer / bytes;
      // Row-major matrices: each of the n blocks the kernel wrote column-major, transposed where it lies.
      if (rowMajor) for (let i = 0, side = outStride === 9 ? 3 : 4; i < n; ++i) transpose(heap, side, from + i * outStride);
      if (out.heap !== null) result = out.heap;
      else if (outValue === undefined) result = heap.slice(from, from + outLength);
      else if (out.array !== null) typedSet(out.array, heap.subarray(from, from + outLength));
    } catch (error) {
      if (newHeapOut) out.heap.dispose();
      throw error;
    } finally {
      if (staged.length > 0) staging.done();
    }
    return result;
  }

  return {
    rotateVectors(q, vectors, options) {
      const fn = 'rotateVectors';
      readQuat(fn, 'q', q);
      const w = R[0], x = R[1], y = R[2], z = R[3];
      const o = optionsOf(fn, options), out = o.out;
      const n = heapCount(vectors, 3, null, 0, out, 3);
      if (n >= 0) {
        // q staged w x y z in the staging region (no user code runs until the kernel returns).
        const f32 = fastKind === 'f32';
        const lost = f32 ? lostInFloat(w, x, y, z) : -1;
        if (lost >= 0) throw beyondFloat(fn, `q.${'wxyz'[lost]}`, [w, x, y, z][lost]);
        const p = staging.reserve(fn, 32), heap = f32 ? module.HEAPF32 : module.HEAPF64, at = f32 ? p >> 2 : p >> 3;
        heap[at] = w;
        heap[at + 1] = x;
        heap[at + 2] = y;
        heap[at + 3] = z;
        const status = kernels[fastKind].rotateVectors(p, pointerOf(vectors), pointerOf(out), n, orderValue[0]);
        staging.done();
        return fastStatus(fn, status, out, vectors, 'vectors', 3, null);
      }
      const v = operand(fn, 'vectors', vectors);
      const Kind = v.kind === 'f32' ? Float32Array : Float64Array;
      const one = { kind: v.kind, length: 4, pointer: -1, array: Kind.of(w, x, y, z), heap: null };
      const lost = [w, x, y, z].findIndex((c, k) => !Number.isFinite(one.array[k]));
      if (lost !== -1) throw beyondFloat(fn, `q.${'wxyz'[lost]}`, [w, x, y, z][lost]);
      // q is an object, staged w x y z: its kernel order is wxyz whatever `options.order` says.
      return run(fn, [['vectors', v, 3]], 3, out, (k, [pq, pv], pout, n) => k.rotateVectors(pq, pv, pout, n, orderValue[0]), [one]);
    },
    rotateVectorsEach(quats, vectors, options) {
      const fn = 'rotateVectorsEach';
      const { order, out } = optionsOf(fn, options);
      const n = heapCount(quats, 4, vectors, 3, out, 3);
      if (n >= 0) {
        const status = kernels[fastKind].rotateVectorsEach(pointerOf(quats), pointerOf(vectors), pointerOf(out), n, order);
        return fastStatus(fn, status, out, quats, 'quats', 4, vectors, 'vectors', 3);
      }
      const inputs = [['quats', operand(fn, 'quats', quats), 4], ['vectors', operand(fn, 'vectors', vectors), 3]];
      return run(fn, inputs, 3, out, (k, [pq, pv], pout, n) => k.rotateVectorsEach(pq, pv, pout, n, order));
    },
    multiplyPairs(a, b, options) {
      const fn = 'multiplyPairs';
      const { order, out } = optionsOf(fn, options);
      const n = heapCount(a, 4, b, 4, out, 4);
      if (n >= 0) return fastStatus(fn, kernels[fastKind].multiplyPairs(pointerOf(a), pointerOf(b), pointerOf(out), n, order), out, a, 'a', 4, b, 'b', 4);
      const inputs = [['a', operand(fn, 'a', a), 4], ['b', operand(fn, 'b', b), 4]];
      return run(fn, inputs, 4, out, (k, [pa, pb], pout, n) => k.multiplyPairs(pa, pb, pout, n, order));
    },
    slerpPairs(a, b, t, options) {
      const fn = 'slerpPairs';
      const { order, out } = optionsOf(fn, options);
      const n = typeof t === 'number' ? heapCount(a, 4, b, 4, out, 4) : -1;
      if (n >= 0) {
        num(fn, 't', t);
        if (fastKind === 'f32' && !Number.isFinite(Math.fround(t))) throw beyondFloat(fn, 't', t);
        return fastStatus(fn, kernels[fastKind].slerpPairs(pointerOf(a), pointerOf(b), t, pointerOf(out), n, order), out, a, 'a', 4, b, 'b', 4);
      }
      const inputs = [['a', operand(fn, 'a', a), 4], ['b', operand(fn, 'b', b), 4]];
      if (typeof t === 'number') {
        num(fn, 't', t);
        if (inputs[0][1].kind === 'f32' && !Number.isFinite(Math.fround(t))) throw beyondFloat(fn, 't', t);
        return run(fn, inputs, 4, out, (k, [pa, pb], pout, n) => k.slerpPairs(pa, pb, t, pout, n, order));
      }
      inputs.push(['t', operand(fn, 't', t), 1]);
      return run(fn, inputs, 4, out, (k, [pa, pb, pt], pout, n) => k.slerpPairsEach(pa, pb, pt, pout, n, order));
    },
    normalizeArray(quats, options) {
      const fn = 'normalizeArray';
      const { order, out } = optionsOf(fn, options);
      const n = heapCount(quats, 4, null, 0, out, 4);
      if (n >= 0) return fastStatus(fn, kernels[fastKind].normalize(pointerOf(quats), pointerOf(out), n, order), out, quats, 'quats', 4, null);
      return run(fn, [['quats', operand(fn, 'quats', quats), 4]], 4, out, (k, [pq], pout, n) => k.normalize(pq, pout, n, order));
    },
    toMat3Array(quats, options) {
      const fn = 'toMat3Array';
      const { order, out, rowMajor } = optionsOf(fn, options, true);
      const n = rowMajor ? -1 : heapCount(quats, 4, null, 0, out, 9);
      if (n >= 0) return fastStatus(fn, kernels[fastKind].toMat3(pointerOf(quats), pointerOf(out), n, order), out, quats, 'quats', 4, null);
      return run(fn, [['quats', operand(fn, 'quats', quats), 4]], 9, out, (k, [pq], pout, n) => k.toMat3(pq, pout, n, order), [], rowMajor);
    },
    toMat4Array(quats, options) {
      const fn = 'toMat4Array';
      const { order, out, rowMajor } = optionsOf(fn, options, true);
      const n = rowMajor ? -1 : heapCount(quats, 4, null, 0, out, 16);
      if (n >= 0) return fastStatus(fn, kernels[fastKind].toMat4(pointerOf(quats), pointerOf(out), n, order), out, quats, 'quats', 4, null);
      return run(fn, [['quats', operand(fn, 'quats', quats), 4]], 16, out, (k, [pq], pout, n) => k.toMat4(pq, pout, n, order), [], rowMajor);
    },
  };
}
