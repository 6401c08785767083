// The runner of the batch kernels over typed arrays, for every area module
// whose functions take arrays (batch.js, rigid.js, motion.js): one set of
// rules for HeapArrays, views of the wasm heap, staging and `options.out`.
//
// Operands are HeapArrays of this instance (zero-copy: the kernel works in
// place in the heap), typed-array views of the wasm memory inside a live
// HeapArray (also used in place), or ordinary typed arrays, copied in and
// out through the staging buffer — among them the views of another module's
// heap (the `.array` of a HeapArray of quatkit/rigid handed to quatkit, say),
// which are ordinary arrays here.  A HeapArray object of another instance or
// entry is refused with a message that says so (each module has its own heap).
// The result goes to `options.out` when given, else to a new array of the
// input's kind — a HeapArray when any operand is one.
import { choice, describe, rowMajorOption, degreesOption, transpose } from './validate.js';
import { typedArrayName, typedLength, typedByteOffset, typedBuffer, typedSet, unusable } from './intrinsics.js';
import { anyHeapArray, lenderOf, heapArrayEntry } from './heap_arrays.js';
import { maxHeapBytes } from './staging.js';
import { QuatkitError } from './errors.js';

export const orders = ['wxyz', 'xyzw'];
const typeName = { f32: 'Float32Array', f64: 'Float64Array' };
export const bytesOf = { f32: 4, f64: 8 };

// NaN, ±Infinity and overflow as the scalar functions have them: the kernels
// scan their output (wasm/src/batch.cpp) and return 1, the first element
// whose result is not finite in the output area, instead of a silent NaN.
// The raw arithmetic's domain, |component| ≤ √max / 2 (README, "Errors and degenerate input").
const domain = { f32: '9.2e18', f64: '6.7e153' };
const F32_MAX = 3.4028234663852886e38;

/** The QuatkitError for a finite `value` that float data cannot hold (it would become ±Infinity). */
export function beyondFloat(fn, name, value) {
  return new QuatkitError(`${fn}: \`${name}\` = ${value} is beyond the float range of Float32Array data (|x| ≤ ${F32_MAX})`, 'non_finite', 0);
}

/**
 * The QuatkitError for element i, whose result the kernel found not finite: it
 * names the input that was not finite where that input can still be read (one
 * used in place now holds results), else it is an overflow of finite input.
 */
export function notFinite(fn, kind, heap, inputs, outPointer, bytes, i) {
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
function notOurs(fn, name, value, HeapArray, entry) {
  const must = `${fn}: \`${name}\` must be a HeapArray of this instance, a Float32Array or a Float64Array`;
  if (anyHeapArray.has(value)) return `${must}, got a HeapArray of another ${entry} instance (each instance has its own heap: copy it with .array.slice())`;
  const other = heapArrayEntry(value);
  if (other !== undefined && other !== entry) {
    return `${must}, got a HeapArray of ${other} (${entry} and ${other} each have their own wasm module and heap: pass its .array, which is copied in, or allocate it with ${entry}'s allocF32 / allocF64)`;
  }
  try {
    if (value instanceof HeapArray || value?.constructor?.name === 'HeapArray') {
      return `${must}, got an object that only looks like a HeapArray (a Proxy or copy of one, or an object with its prototype): pass the HeapArray itself`;
    }
  } catch {
    /* a throwing trap: it is not one */
  }
  return null;
}

/**
 * The operand checks and the kernel runner over one instantiated module
 * (`bridge` of bridge.js), its staging buffer and its heap arrays.
 */
export function createBatchRunner({ module, out: bridgeOut }, staging, { HeapArray, inspect, owns, entry, pointerOf, lengthOf, kindOf }) {
  // The kernels' component_order values, from the core's enum (surface.js).
  const orderValue = orders.map((name) => module.ComponentOrder[name].value);

  /** What an argument is: its kind, length, and either a heap pointer or the array to copy.  Runs no user code. */
  function operand(fn, name, value) {
    const h = inspect(value);
    if (h !== null) {
      if (h.pointer === 0) throw new TypeError(`${fn}: \`${name}\` is a HeapArray that was disposed`);
      return { kind: h.kind, length: h.length, pointer: h.pointer, array: null, heap: value };
    }
    const tag = typedArrayName(value);
    if (tag !== 'Float32Array' && tag !== 'Float64Array') {
      throw new TypeError(notOurs(fn, name, value, HeapArray, entry) ?? `${fn}: \`${name}\` must be a Float32Array, a Float64Array or a HeapArray, got ${describe(value)}`);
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
   * kernels (`matrices`), `options.degrees` for those of angles (`angles`) —
   * each read once: their getters run here, before anything is measured.
   */
  function optionsOf(fn, options, matrices = false, angles = false) {
    if (options === undefined) return set(orderValue[0], undefined, false, false);
    if (typeof options !== 'object' || options === null) {
      throw new TypeError(`${fn}: \`options\` must be an object {order?, out?${matrices ? ', layout?' : ''}${angles ? ', degrees?' : ''}}, got ${describe(options)}`);
    }
    const order = options.order;
    const out = options.out;
    const rowMajor = matrices && rowMajorOption(fn, options);
    const degrees = angles && degreesOption(fn, options);
    return set(orderValue[choice(fn, 'options.order', order, orders, 0)], out, rowMajor, degrees);
  }
  // optionsOf's result, one object reused (no garbage per call): read it into locals at once, before
  // anything can call quatkit again.  Written after the getters ran, so a nested call cannot leave its own.
  const opts = { order: 0, out: undefined, rowMajor: false, degrees: false };
  const set = (order, out, rowMajor, degrees) => ((opts.order = order), (opts.out = out), (opts.rowMajor = rowMajor), (opts.degrees = degrees), opts);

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

      if (call(kind, operands.map((op) => op.pointer), out.pointer, n) !== 0) {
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


  return { operand, optionsOf, run, orderValue, allocateResult, pointerOf, lengthOf, kindOf };
}
