// Batch functions over typed arrays (quatkit/batch.hpp): Float32Array data
// runs the float kernels, Float64Array the double ones.  Quaternion arrays
// are interleaved in the order of `options.order` ('wxyz' default, or
// 'xyzw' for gl-matrix, three.js and glTF), vectors x y z, matrices
// column-major.
//
// Operands and results as batch_runner.js takes and makes them: HeapArrays,
// views of the wasm heap, ordinary typed arrays, `options.out`.
//
// Each function reads its arguments first — `q`, then `options.order` and
// `options.out`, each once: the only reads that can run user code — then
// measures the arrays (brand check and the engine's own typed-array
// getters, no user code), checks every size before allocating anything,
// and releases whatever it allocated if it fails after that.
import { R, readQuat, num } from './validate.js';
import { beyondFloat, notFinite, bytesOf } from './batch_runner.js';
import { eulerConventions } from './euler.js';

const inFloat = (x) => Number.isFinite(Math.fround(x));
/** The first of w, x, y, z (0 … 3) that float data cannot hold, else -1. */
const lostInFloat = (w, x, y, z) => (!inFloat(w) ? 0 : !inFloat(x) ? 1 : !inFloat(y) ? 2 : !inFloat(z) ? 3 : -1);

// The functions of wasm/src/batch_kernels.cpp's qk_batch_kernel_*, in the order of its kernel numbers:
// [name, first array, its scalars per element, the second array (or none) and its, result scalars per
// element, and for the Euler ones the core's caller (1 from_euler, 2 to_euler: its messages for `seq`)].
const kernelTable = [
  ['conjugateArray', 'quats', 4, '', 0, 4], ['inverseArray', 'quats', 4, '', 0, 4], ['canonicalArray', 'quats', 4, '', 0, 4],
  ['rotateVectorsInverseEach', 'quats', 4, 'vectors', 3, 3], ['angularDistancePairs', 'a', 4, 'b', 4, 1],
  ['fromMat3Array', 'mats', 9, '', 0, 4], ['fromEulerArray', 'angles', 3, '', 0, 4, 1], ['toEulerArray', 'quats', 4, '', 0, 3, 2],
  ['fromRotationVectorArray', 'vectors', 3, '', 0, 4], ['toRotationVectorArray', 'quats', 4, '', 0, 3],
];

export function batch(bridge, runner, staging) {
  const { module, raw, out: bridgeOut } = bridge;
  const { convention } = eulerConventions(bridge);
  const { operand, optionsOf, orderValue, pointerOf, lengthOf, kindOf } = runner;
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
      kernel: k('batch_kernel'),
    };
  }
  /** The runner's run(), its call given this file's kernels of the operands' kind. */
  const run = (fn, inputs, outStride, outValue, call, ...more) =>
    runner.run(fn, inputs, outStride, outValue, (kind, pointers, pout, n) => call(kernels[kind], pointers, pout, n), ...more);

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


  /**
   * rotateVectors (s = 1), or rotateVectorsInverse (s = -1): the vectors
   * rotated by q, or by its conjugate, which is rotate_inverse bit for bit
   * (rotate_inverse(q, v) is rotate(conjugate(q), v); negation is exact).
   */
  function byOne(fn, s, q, vectors, options) {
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
      heap[at + 1] = s * x;
      heap[at + 2] = s * y;
      heap[at + 3] = s * z;
      const status = kernels[fastKind].rotateVectors(p, pointerOf(vectors), pointerOf(out), n, orderValue[0]);
      staging.done();
      return fastStatus(fn, status, out, vectors, 'vectors', 3, null);
    }
    const v = operand(fn, 'vectors', vectors);
    const Kind = v.kind === 'f32' ? Float32Array : Float64Array;
    const one = { kind: v.kind, length: 4, pointer: -1, array: Kind.of(w, s * x, s * y, s * z), heap: null };
    const lost = [w, x, y, z].findIndex((c, k) => !Number.isFinite(one.array[k]));
    if (lost !== -1) throw beyondFloat(fn, `q.${'wxyz'[lost]}`, [w, x, y, z][lost]);
    // q is an object, staged w x y z: its kernel order is wxyz whatever `options.order` says.
    return run(fn, [['vectors', v, 3]], 3, out, (k, [pq, pv], pout, n) => k.rotateVectors(pq, pv, pout, n, orderValue[0]), [one]);
  }
  /**
   * Kernel k of qk_batch_kernel_* (kernelTable's row k) as a function: (a, options), (a, b, options)
   * or (a, seq, options).  The fast path when it applies, else run's.
   */
  function tableFunction([fn, nameA, sa, nameB, sb, so, caller], k) {
    return (a, b, options) => {
      let c = 0;
      if (caller) c = convention(fn, caller, b);
      else if (!sb) options = b;
      // Angles (in or out) in degrees with { degrees: true }: angularDistancePairs (4) and the kernels after fromMat3Array (5).
      const { order: o, out, rowMajor, degrees } = optionsOf(fn, options, sa === 9, k === 4 || k > 5);
      // fromMat3Array's row-major matrices: transposed by the kernel as it reads them; degrees: converted as it reads or writes the angles
      const order = o + (rowMajor ? 2 : 0) + (degrees ? 4 : 0);
      const n = heapCount(a, sa, sb ? b : null, sb, out, so);
      if (n >= 0) {
        const status = kernels[fastKind].kernel(k, pointerOf(a), sb ? pointerOf(b) : 0, pointerOf(out), n, order, c);
        return fastStatus(fn, status, out, a, nameA, sa, sb ? b : null, nameB, sb);
      }
      const inputs = [[nameA, operand(fn, nameA, a), sa]];
      if (sb) inputs.push([nameB, operand(fn, nameB, b), sb]);
      return run(fn, inputs, so, out, (ks, [pa, pb = 0], pout, n) => ks.kernel(k, pa, pb, pout, n, order, c));
    };
  }

  return {
    rotateVectors: (q, vectors, options) => byOne('rotateVectors', 1, q, vectors, options),
    rotateVectorsInverse: (q, vectors, options) => byOne('rotateVectorsInverse', -1, q, vectors, options),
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
    ...Object.fromEntries(kernelTable.map((row, k) => [row[0], tableFunction(row, k)])),
  };
}
