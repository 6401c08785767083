// Motion over time (quatkit/keyframe_track.hpp, squad_track.hpp,
// rotation_spline.hpp, gltf_sampler.hpp, trajectory.hpp, rotate_towards.hpp):
// tracks of times and rotations sampled at one time or many.
//
// Arrays are Float32Array or Float64Array, or HeapArrays (read in place in
// the wasm heap); all the arrays of one call are of one kind.  Sampling by
// slerp (sampleTrack, resampleTrack), gltfSample and angularVelocities run
// float kernels for float data (a float HeapArray, a glTF accessor in the
// heap, is read in place); squad sampling and rotationSpline have double
// kernels only: float data is widened to double, computed there and the
// results rounded to float.  Rotations are interleaved in `options.order` ('wxyz'
// default, or 'xyzw'); glTF accessors are always x y z w, as glTF stores
// them.  `at` is a number (the result is a {w, x, y, z} object) or an array
// of times (the result is an array of the same kind, 4 numbers per time in
// `options.order`, written into `options.out` when given).
//
// Each function reads its arguments once, user code first: `options` (each
// property once: order, extrapolate, path, method, frame, out), then the
// scalars; the arrays are then measured by batch_runner.js's operand() —
// brand check and the engine's own typed-array getters, no user code — and
// checked before anything is staged.  A HeapArray must be one of this
// entry's (quatkit/motion's heap); a view of the wasm memory is read in place
// only inside one of its live HeapArrays; `options.out` is a HeapArray or an
// ordinary typed array that overlaps no input.
import { R, readQuat, readVec, num, choice, integer, describe, checkOut } from './validate.js';
import { typedSet } from './intrinsics.js';
import { orders } from './batch_runner.js';

const paths = ['shortest', 'longest', 'as_given'];
const methods = ['slerp', 'squad'];
const frames = ['body', 'world'];
const modes = ['STEP', 'LINEAR', 'CUBICSPLINE'];
const typeName = { f32: 'Float32Array', f64: 'Float64Array' };

/** The motion functions over one instance (instance.js) of quatkit/motion's module. */
export function motion({ bridge: { module, raw, out, coreError, quatResult }, staging, runner: { operand } }) {
  // Squad and the spline are double only (float data is widened: see run).
  const kernels = {
    f32: { slerp: raw('track_slerp_f32'), angularVelocities: raw('track_angular_velocities_f32'), gltf: raw('gltf_sample_f32') },
    f64: {
      slerp: raw('track_slerp_f64'),
      squad: raw('track_squad_f64'),
      spline: raw('track_spline_f64'),
      angularVelocities: raw('track_angular_velocities_f64'),
      gltf: raw('gltf_sample_f64'),
    },
  };
  const rotateTowards = raw('rotate_towards'), magnus4Step = raw('magnus4_step');
  raw('magnus4_nodes')();
  const nodes = [out()[0], out()[1]];

  /** `options`, each property read once (their getters run here, before any array is measured). */
  function optionsOf(fn, options) {
    if (options === undefined) return { order: 0, outside: 0, path: 0, method: 0, frame: 0, out: undefined };
    if (typeof options !== 'object' || options === null) throw new TypeError(`${fn}: \`options\` must be an object, got ${describe(options)}`);
    const order = options.order, extrapolate = options.extrapolate, path = options.path;
    const method = options.method, frame = options.frame, given = options.out;
    if (extrapolate !== undefined && typeof extrapolate !== 'boolean') {
      throw new TypeError(`${fn}: \`options.extrapolate\` must be a boolean, got ${describe(extrapolate)}`);
    }
    return {
      order: choice(fn, 'options.order', order, orders, 0),
      outside: extrapolate === true ? 1 : 0,
      path: choice(fn, 'options.path', path, paths, 0),
      method: choice(fn, 'options.method', method, methods, 0),
      frame: choice(fn, 'options.frame', frame, frames, 0),
      out: given,
    };
  }

  /** Checks the kinds and the rotation count against the times. */
  function trackOperands(fn, times, rotations) {
    const t = operand(fn, 'times', times), r = operand(fn, 'rotations', rotations);
    if (r.kind !== t.kind) throw new TypeError(`${fn}: \`rotations\` is a ${typeName[r.kind]} but \`times\` is a ${typeName[t.kind]}: use one kind`);
    if (r.length !== 4 * t.length) {
      throw new RangeError(`${fn}: \`rotations\` must hold 4 numbers per time (${4 * t.length} for ${t.length} times), got ${r.length}`);
    }
    return [t, r];
  }

  /** `at` as an operand: a number becomes a one-element array of the kind. */
  function timesOperand(fn, at, kind) {
    if (typeof at === 'number') {
      num(fn, 'at', at);
      const array = kind === 'f32' ? Float32Array.of(at) : Float64Array.of(at);
      return { single: true, op: { kind, length: 1, pointer: -1, array, heap: null } };
    }
    const op = operand(fn, 'at', at);
    if (op.kind !== kind) throw new TypeError(`${fn}: \`at\` is a ${typeName[op.kind]} but \`times\` is a ${typeName[kind]}: use one kind`);
    return { single: false, op };
  }

  /**
   * Stages the inputs not in the heap and `outputs` scalars per output
   * array, calls `call(pointers of inputs, pointers of outputs, kernels)` and
   * returns the outputs as new typed arrays (or writes them into `given`, an
   * array of typed arrays / HeapArrays or undefined per output).
   * `kernel`: the export's name in `kernels`; where it exists for double only
   * (the module stays small), float data is widened, computed in double, and
   * the results rounded to float.
   */
  function run(fn, kind, inputs, outputs, given, kernel, call) {
    const work = kernel in kernels[kind] ? kind : 'f64';
    const bytes = work === 'f32' ? 4 : 8, shift = work === 'f32' ? 2 : 3;
    const size = (n) => Math.ceil((n * bytes) / 8) * 8;
    const outs = outputs.map((n, i) => {
      const g = given?.[i];
      if (g === undefined) return { length: n, pointer: -1, dest: null, inPlace: false };
      const o = operand(fn, 'options.out', g);
      if (o.heap === null && o.pointer >= 0) throw new RangeError(`${fn}: \`options.out\` views wasm memory: pass a HeapArray or an ordinary typed array`);
      if (o.kind !== kind) throw new TypeError(`${fn}: \`options.out\` is a ${typeName[o.kind]} but the inputs are ${typeName[kind]}s`);
      if (o.length !== n) throw new RangeError(`${fn}: \`options.out\` must have ${n} numbers, got ${o.length}`);
      // The kernels read their inputs while they write: an output over any input would corrupt the result.
      for (const op of inputs) {
        if (o.pointer >= 0 && op.pointer >= 0 && op.pointer < o.pointer + n * bytes && o.pointer < op.pointer + op.length * bytes) {
          throw new RangeError(`${fn}: \`options.out\` overlaps an input in the wasm heap: use separate memory`);
        }
      }
      if (work !== kind) return { length: n, pointer: -1, dest: g, inPlace: false, array: o.array };
      return { length: n, pointer: o.pointer, dest: g, inPlace: o.pointer >= 0, array: o.array };
    });
    if (work !== kind) {
      for (const op of inputs) {
        if (op.array === null) op.array = module.HEAPF32.slice(op.pointer >> 2, (op.pointer >> 2) + op.length);
        op.array = Float64Array.from(op.array);
        op.pointer = -1;
      }
    }
    const staged = [...inputs.filter((op) => op.pointer < 0), ...outs.filter((o) => o.pointer < 0)];
    let at = staging.reserve(fn, Math.max(8, staged.reduce((sum, op) => sum + size(op.length), 0)));
    try {
      for (const op of staged) {
        op.pointer = at;
        at += size(op.length);
      }
      let heap = work === 'f32' ? module.HEAPF32 : module.HEAPF64; // after reserve: it may have grown the memory
      for (const op of inputs) if (op.array !== null) typedSet(heap, op.array, op.pointer >> shift);
      if (call(kernels[work][kernel], inputs.map((op) => op.pointer), outs.map((o) => o.pointer)) !== 0) throw coreError(fn);
      heap = work === 'f32' ? module.HEAPF32 : module.HEAPF64; // the call may have grown the memory
      return outs.map((o) => {
        if (o.inPlace) return o.dest;
        const view = heap.subarray(o.pointer >> shift, (o.pointer >> shift) + o.length);
        if (o.dest === null) return work !== kind ? Float32Array.from(view) : view.slice();
        // An ordinary typed array (copied into straight from the heap), or a
        // HeapArray of float data (computed in double, rounded on the way).
        typedSet(o.array ?? heapArrayView(o.dest), work !== kind ? Float32Array.from(view) : view);
        return o.dest;
      });
    } finally {
      staging.done();
    }
  }
  /** The current view of a HeapArray (its `array` getter re-makes it after memory growth). */
  const heapArrayView = (h) => h.array;

  const quatOf = (a, order) => (order === 1 ? { w: a[3], x: a[0], y: a[1], z: a[2] } : { w: a[0], x: a[1], y: a[2], z: a[3] });
  const vecOf = (a) => ({ x: a[0], y: a[1], z: a[2] });

  /** sampleTrack and gltfSample: one time gives an object, many a typed array. */
  const sampled = (single, result, order) => (single ? quatOf(result, order) : result);

  return {
    sampleTrack(times, rotations, at, options) {
      const fn = 'sampleTrack';
      const o = optionsOf(fn, options);
      const [t, r] = trackOperands(fn, times, rotations);
      const q = timesOperand(fn, at, t.kind);
      const squad = o.method === 1;
      const [result] = run(fn, t.kind, [t, r, q.op], [4 * q.op.length], q.single ? undefined : [o.out], squad ? 'squad' : 'slerp', (k, [pt, pr, pa], [po]) =>
        squad
          ? k(pt, pr, t.length, o.order, pa, q.op.length, po, o.outside, t.kind === 'f32' ? 1 : 0)
          : k(pt, pr, t.length, o.order, pa, q.op.length, 0, 0, 0, po, o.outside, o.path));
      return sampled(q.single, result, o.order);
    },
    resampleTrack(times, rotations, start, step, count, options) {
      const fn = 'resampleTrack';
      const o = optionsOf(fn, options);
      const [t, r] = trackOperands(fn, times, rotations);
      num(fn, 'start', start);
      num(fn, 'step', step);
      integer(fn, 'count', count, 0, 2 ** 24);
      const [result] = run(fn, t.kind, [t, r], [4 * count], [o.out], 'slerp', (k, [pt, pr], [po]) =>
        k(pt, pr, t.length, o.order, 0, count, start, step, 1, po, o.outside, o.path));
      return result;
    },
    rotationSpline(times, rotations, at, options) {
      const fn = 'rotationSpline';
      const o = optionsOf(fn, options);
      const [t, r] = trackOperands(fn, times, rotations);
      const q = timesOperand(fn, at, t.kind);
      const m = q.op.length;
      const [rot, vel, acc] = run(fn, t.kind, [t, r, q.op], [4 * m, 3 * m, 3 * m], undefined, 'spline', (k, [pt, pr, pa], [pq, pv, pc]) =>
        k(pt, pr, t.length, o.order, pa, m, pq, pv, pc, o.outside, t.kind === 'f32' ? 1 : 0));
      if (q.single) return { rotation: quatOf(rot, o.order), angularVelocity: vecOf(vel), angularAcceleration: vecOf(acc) };
      return { rotations: rot, angularVelocities: vel, angularAccelerations: acc };
    },
    angularVelocities(times, rotations, options) {
      const fn = 'angularVelocities';
      const o = optionsOf(fn, options);
      const [t, r] = trackOperands(fn, times, rotations);
      const [result] = run(fn, t.kind, [t, r], [3 * t.length], [o.out], 'angularVelocities', (k, [pt, pr], [po]) =>
        k(pt, pr, t.length, o.order, o.frame, po, 0));
      return result;
    },
    gltfSample(input, output, interpolation, at, options) {
      const fn = 'gltfSample';
      const o = optionsOf(fn, options);
      const mode = choice(fn, 'interpolation', interpolation, modes);
      const i = operand(fn, 'input', input), v = operand(fn, 'output', output);
      if (v.kind !== i.kind) throw new TypeError(`${fn}: \`output\` is a ${typeName[v.kind]} but \`input\` is a ${typeName[i.kind]}: use one kind`);
      const q = timesOperand(fn, at, i.kind);
      const [result] = run(fn, i.kind, [i, v, q.op], [4 * q.op.length], q.single ? undefined : [o.out], 'gltf', (k, [pi, pv, pa], [po]) =>
        k(pi, i.length, pv, v.length, mode, pa, q.op.length, po, o.order, 0));
      return sampled(q.single, result, o.order);
    },
    rotateTowards(from, to, maxAngle, o) {
      const fn = 'rotateTowards';
      readQuat(fn, 'from', from);
      const fw = R[0], fx = R[1], fy = R[2], fz = R[3];
      readQuat(fn, 'to', to);
      const tw = R[0], tx = R[1], ty = R[2], tz = R[3];
      // ±Infinity is a step without bound (all the way to `to`); NaN is refused.
      if (typeof maxAngle !== 'number' || Number.isNaN(maxAngle)) num(fn, 'maxAngle', maxAngle);
      checkOut(fn, o);
      if (rotateTowards(fw, fx, fy, fz, tw, tx, ty, tz, maxAngle) !== 0) throw coreError(fn);
      return quatResult(fn, o);
    },
    integrateAngularVelocity(q0, omega, t0, t1, steps, options) {
      const fn = 'integrateAngularVelocity';
      readQuat(fn, 'q0', q0);
      let q = { w: R[0], x: R[1], y: R[2], z: R[3] };
      if (typeof omega !== 'function') throw new TypeError(`${fn}: \`omega\` must be a function of time returning {x, y, z} or [x, y, z], got ${describe(omega)}`);
      num(fn, 't0', t0);
      num(fn, 't1', t1);
      integer(fn, 'steps', steps, 1, 2 ** 20);
      const o = optionsOf(fn, options);
      const w = new Float64Array(6);
      const h = (t1 - t0) / steps;
      for (let s = 0; s < steps; ++s) {
        const start = t0 + s * h; // as the core's integrate_angular_velocity: no accumulated time
        const ta = start + nodes[0] * h, tb = start + nodes[1] * h;
        readVec(fn, `omega(${ta})`, omega(ta), w, 0);
        readVec(fn, `omega(${tb})`, omega(tb), w, 3);
        if (magnus4Step(q.w, q.x, q.y, q.z, w[0], w[1], w[2], w[3], w[4], w[5], h, o.frame) !== 0) throw coreError(fn);
        q = quatResult(fn);
      }
      return q;
    },
  };
}
