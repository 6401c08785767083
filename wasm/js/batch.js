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
import { beyondFloat } from './batch_runner.js';

export function batch({ raw }, runner) {
  const { operand, optionsOf, orderValue } = runner;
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
  /** The runner's run(), its call given this file's kernels of the operands' kind. */
  const run = (fn, inputs, outStride, outValue, call, ...more) =>
    runner.run(fn, inputs, outStride, outValue, (kind, pointers, pout, n) => call(kernels[kind], pointers, pout, n), ...more);

  return {
    rotateVectors(q, vectors, options) {
      const fn = 'rotateVectors';
      readQuat(fn, 'q', q);
      const w = R[0], x = R[1], y = R[2], z = R[3];
      const o = optionsOf(fn, options);
      const v = operand(fn, 'vectors', vectors);
      const Kind = v.kind === 'f32' ? Float32Array : Float64Array;
      const one = { kind: v.kind, length: 4, pointer: -1, array: Kind.of(w, x, y, z), heap: null };
      const lost = [w, x, y, z].findIndex((c, k) => !Number.isFinite(one.array[k]));
      if (lost !== -1) throw beyondFloat(fn, `q.${'wxyz'[lost]}`, [w, x, y, z][lost]);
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
      const o = optionsOf(fn, options, true);
      return run(fn, [['quats', operand(fn, 'quats', quats), 4]], 9, o.out, (k, [pq], pout, n) => k.toMat3(pq, pout, n, o.order), [], o.rowMajor);
    },
    toMat4Array(quats, options) {
      const fn = 'toMat4Array';
      const o = optionsOf(fn, options, true);
      return run(fn, [['quats', operand(fn, 'quats', quats), 4]], 16, o.out, (k, [pq], pout, n) => k.toMat4(pq, pout, n, o.order), [], o.rowMajor);
    },
  };
}
