// The JavaScript API over the module: validates arguments, moves values
// through the scratch area or the heap, calls the core, and returns plain
// values.  No math here: every number comes from the C++ core.
import { QuatkitError, errorCodes } from './errors.js';
import * as check from './validate.js';
import { createHeapArrays } from './heap_arrays.js';

const orders = { wxyz: 0, xyzw: 1 };
const arcs = { shortest: 0, longest: 1, as_given: 2 };
const notations = { sheet: 0, hamilton: 1, array_wxyz: 2 };

export function createApi(module, simd) {
  const raw = module; // raw exports: module._qk_*
  const scratchIndex = raw._qk_scratch() >> 3; // in doubles
  const I = scratchIndex; // inputs
  const O = scratchIndex + 32; // outputs
  let heap = module.HEAPF64;
  // After memory growth the old view is detached (length 0): re-read it.
  const f64 = () => (heap.length !== 0 ? heap : (heap = module.HEAPF64));

  const putQ = (h, at, q) => {
    h[at] = q.w;
    h[at + 1] = q.x;
    h[at + 2] = q.y;
    h[at + 3] = q.z;
  };
  const putV = (h, at, v) => {
    if (Array.isArray(v) || ArrayBuffer.isView(v)) {
      h[at] = v[0];
      h[at + 1] = v[1];
      h[at + 2] = v[2];
    } else {
      h[at] = v.x;
      h[at + 1] = v.y;
      h[at + 2] = v.z;
    }
  };
  const getQ = (h) => ({ w: h[O], x: h[O + 1], y: h[O + 2], z: h[O + 3] });
  const getV = (h) => ({ x: h[O], y: h[O + 1], z: h[O + 2] });
  const coreError = (status) =>
    new QuatkitError(module.UTF8ToString(raw._qk_error_message()), errorCodes[status - 1] ?? 'unknown');

  function arcOf(fn, value) {
    if (value === undefined) return 0;
    const a = arcs[value];
    if (a === undefined) throw new RangeError(`${fn}: \`arc\` must be 'shortest', 'longest' or 'as_given', got ${check.describe(value)}`);
    return a;
  }

  const heapArrays = createHeapArrays(module);

  return {
    /** Which build is running: 'simd' or 'scalar'. */
    build: simd ? 'simd' : 'scalar',

    // ---- construction, component order named at the call site ----
    identity: () => ({ w: 1, x: 0, y: 0, z: 0 }),
    fromWXYZ(a) {
      if (!Array.isArray(a) && !ArrayBuffer.isView(a)) throw new TypeError(`fromWXYZ: \`array\` must be an array [w, x, y, z], got ${check.describe(a)}`);
      if (a.length !== 4) throw new RangeError(`fromWXYZ: \`array\` must have 4 components, got ${a.length}`);
      for (let i = 0; i < 4; ++i) check.number('fromWXYZ', `array[${i}]`, a[i]);
      return { w: a[0], x: a[1], y: a[2], z: a[3] };
    },
    fromXYZW(a) {
      if (!Array.isArray(a) && !ArrayBuffer.isView(a)) throw new TypeError(`fromXYZW: \`array\` must be an array [x, y, z, w], got ${check.describe(a)}`);
      if (a.length !== 4) throw new RangeError(`fromXYZW: \`array\` must have 4 components, got ${a.length}`);
      for (let i = 0; i < 4; ++i) check.number('fromXYZW', `array[${i}]`, a[i]);
      return { w: a[3], x: a[0], y: a[1], z: a[2] };
    },
    toArray(q, order = 'wxyz') {
      check.quaternion('toArray', 'q', q);
      if (order === 'wxyz') return [q.w, q.x, q.y, q.z];
      if (order === 'xyzw') return [q.x, q.y, q.z, q.w];
      throw new RangeError(`toArray: \`order\` must be 'wxyz' or 'xyzw', got ${check.describe(order)}`);
    },

    // ---- the sheet's operations ----
    multiply(a, b) {
      check.quaternion('multiply', 'a', a);
      check.quaternion('multiply', 'b', b);
      const h = f64();
      putQ(h, I, a);
      putQ(h, I + 4, b);
      raw._qk_multiply();
      return getQ(h);
    },
    normalize(q) {
      check.quaternion('normalize', 'q', q);
      const h = f64();
      putQ(h, I, q);
      const status = raw._qk_try_normalize();
      if (status !== 0) throw coreError(status);
      return getQ(h);
    },
    rotate(q, v) {
      check.quaternion('rotate', 'q', q);
      check.vector('rotate', 'v', v);
      const h = f64();
      putQ(h, I, q);
      putV(h, I + 4, v);
      raw._qk_rotate();
      return getV(h);
    },
    fromAxisAngle(axis, angle) {
      check.vector('fromAxisAngle', 'axis', axis);
      check.number('fromAxisAngle', 'angle', angle);
      const h = f64();
      putV(h, I, axis);
      h[I + 3] = angle;
      const status = raw._qk_try_from_axis_angle();
      if (status !== 0) throw coreError(status);
      return getQ(h);
    },
    slerp(a, b, t, arc) {
      check.quaternion('slerp', 'a', a);
      check.quaternion('slerp', 'b', b);
      check.number('slerp', 't', t);
      const h = f64();
      putQ(h, I, a);
      putQ(h, I + 4, b);
      h[I + 8] = t;
      h[I + 9] = arcOf('slerp', arc);
      raw._qk_slerp();
      return getQ(h);
    },
    toMat3(q) {
      check.quaternion('toMat3', 'q', q);
      const h = f64();
      putQ(h, I, q);
      raw._qk_to_mat3();
      return Array.from(h.subarray(O, O + 9));
    },

    // ---- text ----
    format(q, notation = 'sheet', digits = 0) {
      check.quaternion('format', 'q', q);
      const n = notations[notation];
      if (n === undefined) throw new RangeError(`format: \`notation\` must be 'sheet', 'hamilton' or 'array_wxyz', got ${check.describe(notation)}`);
      if (!Number.isInteger(digits) || digits < 0 || digits > 17) throw new RangeError(`format: \`digits\` must be an integer in [0, 17] (0 = shortest round trip), got ${check.describe(digits)}`);
      return module.formatQuaternion(q.w, q.x, q.y, q.z, n, digits);
    },
    parse(text) {
      if (typeof text !== 'string') throw new TypeError(`parse: \`text\` must be a string, got ${check.describe(text)}`);
      const r = module.parseQuaternion(text);
      if (!r.ok) throw new QuatkitError(r.message, 'parse_error', r.position);
      return { w: r.w, x: r.x, y: r.y, z: r.z };
    },

    // ---- heap arrays and batches ----
    allocF32: heapArrays.allocF32,
    allocF64: heapArrays.allocF64,
    HeapArray: heapArrays.HeapArray,
    orders,
  };
}
