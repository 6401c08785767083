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
import { isQuat, badQuat, num, choice, describe } from './validate.js';
import { QuatkitError } from './errors.js';

const orders = ['wxyz', 'xyzw'];
const typeName = { f32: 'Float32Array', f64: 'Float64Array' };

// NaN, ±Infinity and overflow as the scalar functions have them: the kernels
// scan their output (wasm/src/batch.cpp) and return 1, the first element
// whose result is not finite in the output area, instead of a silent NaN.
// The raw arithmetic's domain, |component| ≤ √max / 2 (README, "Errors and degenerate input").
const domain = { f32: '9.2e18', f64: '6.7e153' };
const F32_MAX = 3.4028234663852886e38;

/** The QuatkitError for a finite `value` that float data cannot hold (it would become ±Infinity). */
function beyondFloat(fn, name, value) {
  return new QuatkitError(`${fn}: \`${name}\` = ${value} is beyond the float range of Float32Array data (|x| ≤ ${F32_MAX})`, 'non_finite', 0);
}

function detached(a) {
  if (a.length !== 0) return false;
  try {
    new Uint8Array(a.buffer);
    return false;
  } catch {
    return true;
  }
}

export function batch({ module, raw, out: bridgeOut }, staging, { HeapArray, owns }) {
  // The kernels' component_order values, from the core's enum (embind).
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

  /** What an argument is: its kind, length, and either a heap pointer or the array to copy. */
  function operand(fn, name, value) {
    if (value instanceof HeapArray) {
      if (value.disposed) throw new TypeError(`${fn}: \`${name}\` is a HeapArray that was disposed`);
      return { kind: value.kind, length: value.length, pointer: value.pointer, array: null, heap: value };
    }
    const kind = value instanceof Float32Array ? 'f32' : value instanceof Float64Array ? 'f64' : null;
    if (kind === null) {
      throw new TypeError(`${fn}: \`${name}\` must be a Float32Array, a Float64Array or a HeapArray, got ${describe(value)}`);
    }
    if (detached(value)) {
      throw new TypeError(`${fn}: \`${name}\`'s buffer is detached (a view of the wasm heap from before it grew? re-read HeapArray.array)`);
    }
    const inHeap = value.buffer === module.HEAPU8.buffer;
    // A view of the wasm memory is used in place: only inside a HeapArray, or
    // a kernel would write over the module's own data (found by tests/wasm/hostile.test.js).
    if (inHeap && !owns(value.byteOffset, value.byteLength)) {
      throw new RangeError(`${fn}: \`${name}\` views wasm memory that no live HeapArray owns (use a HeapArray's .array or a subarray of it)`);
    }
    return { kind, length: value.length, pointer: inHeap ? value.byteOffset : -1, array: inHeap ? null : value, heap: null };
  }

  function optionsOf(fn, options) {
    if (options === undefined) return { order: orderValue[0], out: undefined };
    if (typeof options !== 'object' || options === null) throw new TypeError(`${fn}: \`options\` must be an object {order?, out?}, got ${describe(options)}`);
    return { order: orderValue[choice(fn, 'options.order', options.order, orders, 0)], out: options.out };
  }

  /**
   * Runs one kernel.  `inputs`: [name, operand, stride] with stride the
   * scalars per element (all must hold the same number of elements n);
   * `extras`: operands staged as they are (rotateVectors's one quaternion);
   * `outStride`: scalars per result element.  Checks kinds, lengths and
   * counts, stages what is not in the heap, calls
   * `call(kernels, pointers of extras then inputs, output pointer, n)`, and
   * returns the output array.
   */
  function run(fn, inputs, outStride, outValue, call, extras = []) {
    const [firstName, first, firstStride] = inputs[0];
    const kind = first.kind;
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
      if (anyHeap) {
        out.heap = new HeapArray(kind, outLength);
        out.pointer = out.heap.pointer;
      }
    } else {
      out = operand(fn, 'options.out', outValue);
      if (out.kind !== kind) throw new TypeError(`${fn}: \`options.out\` is a ${typeName[out.kind]} but \`${firstName}\` is a ${typeName[kind]}: use one kind`);
      if (anyHeap && out.heap === null) throw new TypeError(`${fn}: \`options.out\` must be a HeapArray when an input is one`);
      if (out.length !== outLength) throw new RangeError(`${fn}: \`options.out\` must have ${outLength} numbers (${n} × ${outStride}), got ${out.length}`);
    }

    // The kernels allow an output that is exactly an input, never a partial
    // overlap (it would read elements already overwritten).
    if (out.pointer >= 0) {
      const outBytes = out.length * (kind === 'f32' ? 4 : 8);
      for (const [name, op] of inputs) {
        if (op.pointer < 0) continue;
        const opBytes = op.length * (kind === 'f32' ? 4 : 8);
        const overlap = op.pointer < out.pointer + outBytes && out.pointer < op.pointer + opBytes;
        if (overlap && !(op.pointer === out.pointer && opBytes === outBytes)) {
          throw new RangeError(`${fn}: \`options.out\` partially overlaps \`${name}\` in the wasm heap: use exactly \`${name}\` (in place) or separate memory`);
        }
      }
    }

    // Staging: every operand not in the heap, and the output when it is not.
    const operands = [...extras, ...inputs.map(([, op]) => op)];
    const bytes = kind === 'f32' ? 4 : 8;
    const staged = operands.filter((op) => op.pointer < 0);
    if (out.pointer < 0) staged.push(out);
    const size = (op) => (op.length * bytes + 7) & ~7;
    if (staged.length > 0) {
      let at = staging.reserve(staged.reduce((sum, op) => sum + size(op), 0));
      for (const op of staged) {
        op.pointer = at;
        at += size(op);
      }
    }
    const heap = kind === 'f32' ? module.HEAPF32 : module.HEAPF64;
    const shift = kind === 'f32' ? 2 : 3;
    for (const op of operands) if (op.array !== null) heap.set(op.array, op.pointer >> shift);

    if (call(kernels[kind], operands.map((op) => op.pointer), out.pointer, n) !== 0) {
      // Element i's result is not finite: name the input that was, where it can still be read
      // (an input used in place now holds results), else it is an overflow of finite input.
      const i = bridgeOut()[0];
      let cause = null, inPlace = false;
      for (const [name, op, stride] of inputs) {
        if (op.pointer === out.pointer) inPlace = true;
        else if (!heap.subarray((op.pointer >> shift) + i * stride, (op.pointer >> shift) + (i + 1) * stride).every(Number.isFinite)) {
          cause = `\`${name}\`[${i}] has a NaN or infinite component`;
          break;
        }
      }
      cause ??= inPlace ? `the result for element ${i} is not finite (a NaN or infinite input, or an overflow)`
        : `the result for element ${i} overflows (finite input past the arithmetic's domain, |component| ≤ ${domain[kind]} for ${typeName[kind]} data)`;
      if (staged.length > 0) staging.done();
      if (outValue === undefined && out.heap !== null) out.heap.dispose();
      throw new QuatkitError(`${fn}: ${cause}`, 'non_finite', i);
    }

    let result = outValue;
    if (out.heap !== null) result = out.heap;
    else if (outValue === undefined) result = heap.slice(out.pointer >> shift, (out.pointer >> shift) + outLength);
    else if (out.array !== null) out.array.set(heap.subarray(out.pointer >> shift, (out.pointer >> shift) + outLength));
    if (staged.length > 0) staging.done();
    return result;
  }

  return {
    rotateVectors(q, vectors, options) {
      const fn = 'rotateVectors';
      if (!isQuat(q)) badQuat(fn, 'q', q);
      const o = optionsOf(fn, options);
      const v = operand(fn, 'vectors', vectors);
      const Kind = v.kind === 'f32' ? Float32Array : Float64Array;
      const one = { kind: v.kind, length: 4, pointer: -1, array: new Kind([q.w, q.x, q.y, q.z]), heap: null };
      const lost = ['w', 'x', 'y', 'z'].find((c, k) => !Number.isFinite(one.array[k]));
      if (lost !== undefined) throw beyondFloat(fn, `q.${lost}`, q[lost]);
      // q is an object, staged w x y z: its kernel order is wxyz whatever `options.order` says.
      return run(fn, [['vectors', v, 3]], 3, o.out, (k, [pq, pv], pout, n) => k.rotateVectors(pq, pv, pout, n, orderValue[0]), [one]);
    },
    rotateVectorsEach(quats, vectors, options) {
      const fn = 'rotateVectorsEach';
      const o = optionsOf(fn, options);
      const inputs = [['quats', operand(fn, 'quats', quats), 4], ['vectors', operand(fn, 'vectors', vectors), 3]];
      return run(fn, inputs, 3, o.out, (k, [pq, pv], pout, n) => k.rotateVectorsEach(pq, pv, pout, n, o.order));
    },
    multiplyPairs(a, b, options) {
      const fn = 'multiplyPairs';
      const o = optionsOf(fn, options);
      const inputs = [['a', operand(fn, 'a', a), 4], ['b', operand(fn, 'b', b), 4]];
      return run(fn, inputs, 4, o.out, (k, [pa, pb], pout, n) => k.multiplyPairs(pa, pb, pout, n, o.order));
    },
    slerpPairs(a, b, t, options) {
      const fn = 'slerpPairs';
      const o = optionsOf(fn, options);
      const inputs = [['a', operand(fn, 'a', a), 4], ['b', operand(fn, 'b', b), 4]];
      if (typeof t === 'number') {
        num(fn, 't', t);
        if (inputs[0][1].kind === 'f32' && !Number.isFinite(Math.fround(t))) throw beyondFloat(fn, 't', t);
        return run(fn, inputs, 4, o.out, (k, [pa, pb], pout, n) => k.slerpPairs(pa, pb, t, pout, n, o.order));
      }
      inputs.push(['t', operand(fn, 't', t), 1]);
      return run(fn, inputs, 4, o.out, (k, [pa, pb, pt], pout, n) => k.slerpPairsEach(pa, pb, pt, pout, n, o.order));
    },
    normalizeArray(quats, options) {
      const fn = 'normalizeArray';
      const o = optionsOf(fn, options);
      return run(fn, [['quats', operand(fn, 'quats', quats), 4]], 4, o.out, (k, [pq], pout, n) => k.normalize(pq, pout, n, o.order));
    },
    toMat3Array(quats, options) {
      const fn = 'toMat3Array';
      const o = optionsOf(fn, options);
      return run(fn, [['quats', operand(fn, 'quats', quats), 4]], 9, o.out, (k, [pq], pout, n) => k.toMat3(pq, pout, n, o.order));
    },
    toMat4Array(quats, options) {
      const fn = 'toMat4Array';
      const o = optionsOf(fn, options);
      return run(fn, [['quats', operand(fn, 'quats', quats), 4]], 16, o.out, (k, [pq], pout, n) => k.toMat4(pq, pout, n, o.order));
    },
  };
}
