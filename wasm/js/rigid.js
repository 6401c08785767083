// Rigid motion (quatkit/pose.hpp, trs.hpp, dual_quaternion.hpp, screw.hpp,
// skinning.hpp, rigid_batch.hpp; raw exports in wasm/src/rigid.cpp).
//
// Values cross by value as plain objects:
//   pose            {rotation: {w, x, y, z}, translation: {x, y, z}}   x ↦ R x + t
//   dual quaternion {real: {w, x, y, z}, dual: {w, x, y, z}}          q + ε ½ t q
//   TRS             {translation, rotation, scale}                    M = T · R · S
// (a translation or scale may also be given as [x, y, z]).  4×4 matrices are
// 16 numbers column-major (translation in 12..14) — an array, a typed array
// or a three.js Matrix4 (its column-major `elements` are read, and a Matrix4
// passed as `target` receives the result).  composePoses(a, b) applies b
// first, as multiply(a, b) does for quaternions.
//
// Batches (transformPoints, transformPointsEach, composePosePairs, and the
// skinning kernels) run through batch_runner.js (the kernels return nothing:
// `void … ?? 0` is the runner's success status): Float32Array / Float64Array / HeapArray
// operands, `options.order` ('wxyz' default, 'xyzw' for three.js / glTF) for
// the quaternion part of each 7-number pose [q(4), tx, ty, tz], and
// `options.out`.  Skinning reads glTF's JOINTS_0 (Uint8Array or Uint16Array,
// 4 per vertex) and WEIGHTS_0 (4 per vertex).
//
// Each export reads every argument once — a pose's `rotation` then its
// `translation`, each component once — into locals (validate.js's readers),
// checks them, calls the core, reads the result out of the output area, and
// only then writes a `target`.
import { R, readQuat, readVec, readNumbers, listLength, arrayLength, tolerance, num, choice, describe } from './validate.js';
import { isList, typedArrayName, typedLength, typedBuffer, typedSet, unusable } from './intrinsics.js';
import { maxHeapBytes } from './staging.js';

const conjugates = ['quaternion', 'dual', 'combined'];
const isRecord = (v) => typeof v === 'object' && v !== null && !isList(v);
/** The TypeError for an argument that is not the object {keys} it must be. */
const notA = (fn, name, what, v) => new TypeError(`${fn}: \`${name}\` must be ${what}, got ${describe(v)}`);

/** Reads a quaternion into new locals [w, x, y, z]. */
function quat4(fn, name, q) {
  readQuat(fn, name, q);
  return [R[0], R[1], R[2], R[3]];
}
/** Reads a vector ({x, y, z} or [x, y, z]) into new locals [x, y, z]. */
function vec3(fn, name, v) {
  readVec(fn, name, v);
  return [R[0], R[1], R[2]];
}
/** Reads a pose — `rotation`, then `translation` — into [w, x, y, z, tx, ty, tz]. */
function readPose(fn, name, p) {
  if (!isRecord(p)) throw notA(fn, name, 'a pose {rotation, translation}', p);
  const q = quat4(fn, `${name}.rotation`, p.rotation);
  return [...q, ...vec3(fn, `${name}.translation`, p.translation)];
}
/** Reads a dual quaternion — `real`, then `dual` — into [rw, rx, ry, rz, dw, dx, dy, dz]. */
function readDualQuat(fn, name, d) {
  if (!isRecord(d)) throw notA(fn, name, 'a dual quaternion {real, dual} (for arrays: dualQuatFromXYZW or dualQuatFromWXYZ)', d);
  const real = quat4(fn, `${name}.real`, d.real);
  return [...real, ...quat4(fn, `${name}.dual`, d.dual)];
}
/** Reads the 16 numbers of a 4×4 — an array, a typed array or a three.js Matrix4's `elements` (read once) — into R. */
function readMat4(fn, name, m) {
  const elements = isRecord(m) ? m.elements : undefined;
  const list = isList(elements);
  readNumbers(fn, list ? `${name}.elements` : name, list ? elements : m, 16, R, 'an array of 16 numbers (column-major) or a three.js Matrix4', 'numbers (column-major)');
}
/**
 * Where a 16-number result goes, checked before the core runs: undefined (a
 * new array), an array of 16, or a three.js Matrix4's `elements` (read once).
 */
function targetOf(fn, target) {
  if (target === undefined) return undefined;
  const dest = isRecord(target) ? target.elements : target;
  if (listLength(fn, 'target', dest) !== 16) throw notA(fn, 'target', 'an array of 16 numbers or a three.js Matrix4', target);
  return dest;
}

/** The rigid-motion functions over one instance (instance.js) of quatkit/rigid's module. */
export function rigid({ bridge: { module, raw, out, coreError, fromCore }, staging, runner: { operand, optionsOf, run } }) {
  const { cString, withText, lastError } = module;
  const formatPoseRaw = module._qk_format_pose, parsePoseRaw = module._qk_parse_pose;
  const poseCompose = raw('pose_compose'), poseInverse = raw('pose_inverse'), poseMake = raw('pose_make');
  const transformPointRaw = raw('pose_transform_point'), transformDirectionRaw = raw('pose_transform_direction');
  const poseApproxEqual = raw('pose_approx_equal'), poseToMat4Raw = raw('pose_to_mat4'), poseFromMat4Raw = raw('pose_from_mat4');
  const withoutTranslation = raw('from_mat4_without_translation'), trsToMat4 = raw('trs_to_mat4'), trsDecompose = raw('trs_decompose');
  const dqFromPose = raw('dq_from_pose'), dqToPose = raw('dq_to_pose'), dqMultiply = raw('dq_multiply'), dqConjugate = raw('dq_conjugate');
  const dqNorm = raw('dq_norm'), dqNormalize = raw('dq_normalize'), dqInverse = raw('dq_inverse');
  const dqExp = raw('dq_exp'), dqLog = raw('dq_log'), dqPow = raw('dq_pow'), dqBlend = raw('dq_blend');
  const sclerpRaw = raw('sclerp'), toExpCoordsRaw = raw('to_exp_coords'), fromExpCoordsRaw = raw('from_exp_coords');
  const toScrewRaw = raw('to_screw'), fromScrewRaw = raw('from_screw');
  const kernels = {};
  for (const kind of ['f32', 'f64']) {
    kernels[kind] = {
      transformPoints: raw(`transform_points_${kind}`),
      transformPointsEach: raw(`transform_points_each_${kind}`),
      composePairs: raw(`compose_pose_pairs_${kind}`),
    };
    // Joint indices cross as u16 (a Uint8Array is widened when it is copied in: see skin()).
    kernels[kind].dq = raw(`skin_dq_${kind}_u16`);
    kernels[kind].linear = raw(`skin_linear_${kind}_u16`);
  }

  const check = (fn, status) => {
    if (status !== 0) throw coreError(fn);
  };
  // Results, read out of the output area into new objects at once.
  const q4 = (o, at) => ({ w: o[at], x: o[at + 1], y: o[at + 2], z: o[at + 3] });
  const v3 = (o, at) => ({ x: o[at], y: o[at + 1], z: o[at + 2] });
  const poseOf = (o) => ({ rotation: q4(o, 0), translation: v3(o, 4) });
  const poseResult = () => poseOf(out());
  const dualQuatResult = () => {
    const o = out();
    return { real: q4(o, 0), dual: q4(o, 4) };
  };
  /** The 16-number result: a new array, or written into `dest` (from targetOf) and `target` returned. */
  function mat4Result(fn, target, dest) {
    const o = out();
    const m = new Array(16);
    for (let i = 0; i < 16; ++i) m[i] = o[i];
    if (dest === undefined) return m;
    try {
      for (let i = 0; i < 16; ++i) dest[i] = m[i];
    } catch (error) {
      throw new TypeError(`${fn}: \`target\` cannot be written (${error?.message})`);
    }
    return target;
  }
  /** Calls f(pointer to the 16 doubles of R in the heap, tol). */
  function withMatrix(fn, f, tol) {
    const p = staging.reserve(fn, 128);
    try {
      typedSet(module.HEAPF64, R.subarray(0, 16), p >> 3);
      return f(p, tol);
    } finally {
      staging.done();
    }
  }
  /** A 4×4 (and an optional tolerance) → the core's checked reading of it. */
  const fromMatrix = (fn, f) => (m, tol) => {
    readMat4(fn, 'm', m);
    check(fn, withMatrix(fn, f, tolerance(fn, 'tol', tol, true)));
    return out();
  };

  const unaryPose = (fn, g) => (p) => {
    check(fn, g(...readPose(fn, 'p', p)));
    return poseResult();
  };
  /** A pose and a vector → a vector (transformPoint, transformDirection). */
  const poseAndVector = (fn, g) => (p, v) => {
    const a = readPose(fn, 'p', p);
    check(fn, g(...a, ...vec3(fn, 'v', v)));
    return v3(out(), 0);
  };
  const unaryDualQuat = (fn, g) => (d) => {
    check(fn, g(...readDualQuat(fn, 'd', d)));
    return dualQuatResult();
  };
  const poseFromMat4 = fromMatrix('poseFromMat4', poseFromMat4Raw);
  const quatFromMat4 = fromMatrix('fromMat4WithoutTranslation', withoutTranslation);
  const trsFromMat4 = fromMatrix('decomposeTrs', trsDecompose);

  const api = {
    identityPose: () => ({ rotation: { w: 1, x: 0, y: 0, z: 0 }, translation: { x: 0, y: 0, z: 0 } }),
    makePose(rotation, translation) {
      const q = quat4('makePose', 'rotation', rotation);
      check('makePose', poseMake(...q, ...vec3('makePose', 'translation', translation)));
      return poseResult();
    },
    composePoses(a, b) {
      const pa = readPose('composePoses', 'a', a);
      check('composePoses', poseCompose(...pa, ...readPose('composePoses', 'b', b)));
      return poseResult();
    },
    invertPose: unaryPose('invertPose', poseInverse),
    transformPoint: poseAndVector('transformPoint', transformPointRaw),
    transformDirection: poseAndVector('transformDirection', transformDirectionRaw),
    posesApproxEqual(a, b, tol) {
      const fn = 'posesApproxEqual';
      const pa = readPose(fn, 'a', a), pb = readPose(fn, 'b', b);
      return poseApproxEqual(...pa, ...pb, tolerance(fn, 'tol', tol, false)) !== 0;
    },
    formatPose: (p) => cString(formatPoseRaw(...readPose('formatPose', 'p', p))),
    parsePose(text) {
      if (typeof text !== 'string') throw notA('parsePose', 'text', 'a string', text);
      // The text in the heap (UTF-8), parsed (the pose in the output area, or the error at its UTF-16 position).
      if (withText('parsePose', text, parsePoseRaw) !== 0) throw fromCore('parsePose', lastError());
      return poseResult();
    },

    poseToMat4(p, target) {
      const a = readPose('poseToMat4', 'p', p);
      const dest = targetOf('poseToMat4', target);
      check('poseToMat4', poseToMat4Raw(...a));
      return mat4Result('poseToMat4', target, dest);
    },
    poseFromMat4: (m, tol) => poseOf(poseFromMat4(m, tol)),
    fromMat4WithoutTranslation: (m, tol) => q4(quatFromMat4(m, tol), 0),
    composeTrs(trs, target) {
      const fn = 'composeTrs';
      if (!isRecord(trs)) throw notA(fn, 'trs', '{translation, rotation, scale}', trs);
      const t = vec3(fn, 'trs.translation', trs.translation);
      const q = quat4(fn, 'trs.rotation', trs.rotation);
      const s = vec3(fn, 'trs.scale', trs.scale);
      const dest = targetOf(fn, target);
      check(fn, trsToMat4(...t, ...q, ...s));
      return mat4Result(fn, target, dest);
    },
    decomposeTrs(m, tol) {
      const o = trsFromMat4(m, tol);
      return { translation: v3(o, 0), rotation: q4(o, 3), scale: v3(o, 7) };
    },

    dualQuatFromPose(p) {
      check('dualQuatFromPose', dqFromPose(...readPose('dualQuatFromPose', 'p', p)));
      return dualQuatResult();
    },
    dualQuatToPose(d) {
      check('dualQuatToPose', dqToPose(...readDualQuat('dualQuatToPose', 'd', d)));
      return poseResult();
    },
    multiplyDualQuats(a, b) {
      const da = readDualQuat('multiplyDualQuats', 'a', a);
      check('multiplyDualQuats', dqMultiply(...da, ...readDualQuat('multiplyDualQuats', 'b', b)));
      return dualQuatResult();
    },
    dualQuatConjugate(d, which) {
      const fn = 'dualQuatConjugate';
      const dq = readDualQuat(fn, 'd', d);
      check(fn, dqConjugate(...dq, choice(fn, 'which', which, conjugates, 0)));
      return dualQuatResult();
    },
    dualQuatNorm(d) {
      check('dualQuatNorm', dqNorm(...readDualQuat('dualQuatNorm', 'd', d)));
      const o = out();
      return { real: o[0], dual: o[1] };
    },
    normalizeDualQuat: unaryDualQuat('normalizeDualQuat', dqNormalize),
    invertDualQuat: unaryDualQuat('invertDualQuat', dqInverse),
    dualQuatExp: unaryDualQuat('dualQuatExp', dqExp),
    dualQuatLog: unaryDualQuat('dualQuatLog', dqLog),
    dualQuatPow(d, t) {
      const dq = readDualQuat('dualQuatPow', 'd', d);
      check('dualQuatPow', dqPow(...dq, num('dualQuatPow', 't', t)));
      return dualQuatResult();
    },
    blendDualQuats(influences, weights) {
      const fn = 'blendDualQuats';
      const n = arrayLength(fn, 'influences', influences);
      const m = listLength(fn, 'weights', weights);
      if (m < 0) throw notA(fn, 'weights', 'an array of numbers', weights);
      if (m !== n) throw new RangeError(`${fn}: \`weights\` must have one weight per influence (${n}), got ${m}`);
      if (72 * n > maxHeapBytes) throw new RangeError(`${fn}: ${n} influences do not fit in the wasm heap (at most 2 GiB staged)`);
      // All read (user code runs here), then staged and blended (no user code).
      const packed = new Float64Array(9 * Math.max(1, n));
      for (let i = 0; i < n; ++i) {
        const d = readDualQuat(fn, `influences[${i}]`, influences[i]);
        for (let k = 0; k < 8; ++k) packed[8 * i + k] = d[k];
      }
      for (let i = 0; i < n; ++i) packed[8 * n + i] = num(fn, `weights[${i}]`, weights[i]);
      const p = staging.reserve(fn, 8 * packed.length);
      let status;
      try {
        typedSet(module.HEAPF64, packed, p >> 3);
        status = dqBlend(p, p + 64 * n, n);
      } finally {
        staging.done();
      }
      check(fn, status);
      return dualQuatResult();
    },
    dualQuatFromXYZW: (a) => dualQuatFromOrder('dualQuatFromXYZW', a, 3, 0, 1, 2),
    dualQuatFromWXYZ: (a) => dualQuatFromOrder('dualQuatFromWXYZ', a, 0, 1, 2, 3),
    dualQuatToXYZW(d) {
      const [rw, rx, ry, rz, dw, dx, dy, dz] = readDualQuat('dualQuatToXYZW', 'd', d);
      return [rx, ry, rz, rw, dx, dy, dz, dw];
    },
    dualQuatToWXYZ: (d) => readDualQuat('dualQuatToWXYZ', 'd', d),

    sclerp(a, b, t) {
      const pa = readPose('sclerp', 'a', a), pb = readPose('sclerp', 'b', b);
      check('sclerp', sclerpRaw(...pa, ...pb, num('sclerp', 't', t)));
      return poseResult();
    },
    toExpCoords(p) {
      check('toExpCoords', toExpCoordsRaw(...readPose('toExpCoords', 'p', p)));
      const o = out();
      return [o[0], o[1], o[2], o[3], o[4], o[5]];
    },
    fromExpCoords(xi) {
      const shape = '6 numbers [rx, ry, rz, vx, vy, vz]';
      readNumbers('fromExpCoords', 'xi', xi, 6, R, `an array of ${shape}`, shape.slice(2));
      check('fromExpCoords', fromExpCoordsRaw(R[0], R[1], R[2], R[3], R[4], R[5]));
      return poseResult();
    },
    toScrew(p) {
      check('toScrew', toScrewRaw(...readPose('toScrew', 'p', p)));
      const o = out();
      const pitch = o[8];
      // A pure translation's pitch is infinite: null, as the package returns no non-finite number.
      return { direction: v3(o, 0), moment: v3(o, 3), angle: o[6], displacement: o[7], pitch: pitch - pitch === 0 ? pitch : null };
    },
    fromScrew(screw) {
      const fn = 'fromScrew';
      if (!isRecord(screw)) throw notA(fn, 'screw', '{direction, moment, angle, displacement}', screw);
      const l = vec3(fn, 'screw.direction', screw.direction);
      const m = vec3(fn, 'screw.moment', screw.moment);
      const angle = num(fn, 'screw.angle', screw.angle);
      check(fn, fromScrewRaw(...l, ...m, angle, num(fn, 'screw.displacement', screw.displacement)));
      return poseResult();
    },

    transformPoints(p, points, options) {
      const fn = 'transformPoints';
      const a = readPose(fn, 'pose', p);
      const o = optionsOf(fn, options);
      const v = operand(fn, 'points', points);
      const k = kernels[v.kind];
      return run(fn, [['points', v, 3]], 3, o.out, (_, [pv], pout, n) => void k.transformPoints(...a, pv, pout, n) ?? 0);
    },
    transformPointsEach(poses, points, options) {
      const fn = 'transformPointsEach';
      const o = optionsOf(fn, options);
      const inputs = [['poses', operand(fn, 'poses', poses), 7], ['points', operand(fn, 'points', points), 3]];
      const k = kernels[inputs[0][1].kind];
      return run(fn, inputs, 3, o.out, (_, [pp, pv], pout, n) => void k.transformPointsEach(pp, pv, pout, n, o.order) ?? 0);
    },
    composePosePairs(a, b, options) {
      const fn = 'composePosePairs';
      const o = optionsOf(fn, options);
      const inputs = [['a', operand(fn, 'a', a), 7], ['b', operand(fn, 'b', b), 7]];
      const k = kernels[inputs[0][1].kind];
      return run(fn, inputs, 7, o.out, (_, [pa, pb], pout, n) => void k.composePairs(pa, pb, pout, n, o.order) ?? 0);
    },
    skinDualQuat: (positions, joints, weights, bones, options) => skin('skinDualQuat', 'dq', 'bones', 7, positions, joints, weights, bones, options),
    skinLinear: (positions, joints, weights, boneMatrices, options) =>
      skin('skinLinear', 'linear', 'boneMatrices', 16, positions, joints, weights, boneMatrices, options),
  };

  function dualQuatFromOrder(fn, a, w, x, y, z) {
    readNumbers(fn, 'a', a, 8, R, 'an array of 8 numbers', 'numbers (real part, then dual part)');
    return { real: q4([R[w], R[x], R[y], R[z]], 0), dual: q4([R[4 + w], R[4 + x], R[4 + y], R[4 + z]], 0) };
  }

  /**
   * The skinning kernels: positions and weights through batch.js's runner
   * (counted per vertex), the bones staged beside them (7 numbers per pose
   * for DQ, made dual quaternions in a scratch area; 16 per matrix for LBS),
   * the joint indices copied into their own heap region.  `options` is read
   * first, then every array measured (brand check and the engine's own
   * typed-array getters: no user code).
   */
  function skin(fn, which, bonesName, boneStride, positions, joints, weights, bones, options) {
    const o = optionsOf(fn, options);
    const pos = operand(fn, 'positions', positions);
    const w = operand(fn, 'weights', weights);
    const b = operand(fn, bonesName, bones);
    const kindName = pos.kind === 'f32' ? 'Float32Array' : 'Float64Array';
    if (b.kind !== pos.kind) throw new TypeError(`${fn}: \`${bonesName}\` must be of the kind of \`positions\` (${kindName})`);
    if (b.length % boneStride !== 0) throw new RangeError(`${fn}: \`${bonesName}\`'s length must be a multiple of ${boneStride}, got ${b.length}`);
    const tag = typedArrayName(joints);
    if (tag !== 'Uint8Array' && tag !== 'Uint16Array') throw notA(fn, 'joints', 'a Uint8Array or a Uint16Array (glTF JOINTS_0)', joints);
    if (unusable(joints)) throw new TypeError(`${fn}: \`joints\`'s buffer is detached or was shrunk below it`);
    const jointCount = typedLength(joints);
    if (pos.length % 3 === 0 && jointCount !== (pos.length / 3) * 4) {
      throw new RangeError(`${fn}: \`joints\` must hold 4 indices per vertex (${(pos.length / 3) * 4}), got ${jointCount}`);
    }
    const nBones = b.length / boneStride;
    const extras = [b];
    if (which === 'dq') extras.push({ kind: b.kind, length: 8 * Math.max(1, nBones), pointer: -1, array: null, heap: null });
    // A plain typed array as `options.out` is filled only on success (run()
    // would copy the staged output back even when the kernel refused to write).
    let outValue = o.out, fillAfter = null;
    if (o.out !== undefined) {
      const target = operand(fn, 'options.out', o.out);
      if (target.array !== null) {
        if (pos.heap !== null || w.heap !== null) throw new TypeError(`${fn}: \`options.out\` must be a HeapArray when an input is one`);
        if (target.kind !== pos.kind || target.length !== pos.length) {
          throw new RangeError(`${fn}: \`options.out\` must be a ${kindName} of ${pos.length} numbers, like \`positions\``);
        }
        fillAfter = target.array;
        outValue = undefined;
      }
    }
    // The joints, copied (as u16) out of their buffer — which may be the wasm memory, detached when malloc
    // grows it — then into a heap region of their own, allocated once every argument has been checked.
    if (2 * jointCount > maxHeapBytes) throw new RangeError(`${fn}: \`joints\` (${jointCount} indices) does not fit in the wasm heap (at most 2 GiB)`);
    const indices = new Uint16Array(jointCount);
    typedSet(indices, joints);
    const jp = module._malloc(Math.max(8, 2 * jointCount));
    if (jp === 0) throw new RangeError(`${fn}: cannot allocate ${2 * jointCount} bytes for \`joints\` in the wasm heap`);
    let status = 0;
    try {
      typedSet(module.HEAPU8, new Uint8Array(typedBuffer(indices)), jp);
      const k = kernels[pos.kind][which];
      const result = run(fn, [['positions', pos, 3], ['weights', w, 4]], 3, outValue, (_, pointers, pout, n) => {
        status = which === 'dq'
          ? k(pointers[2], jp, pointers[3], n, pointers[0], nBones, o.order, pointers[1], pout)
          : k(pointers[1], jp, pointers[2], n, pointers[0], nBones, pout);
        return 0; // the core's error is thrown below, after the output is disposed of
      }, extras);
      if (status !== 0) {
        const error = coreError(fn);
        if (outValue === undefined && typeof result?.dispose === 'function') result.dispose();
        throw error;
      }
      if (fillAfter === null) return result;
      typedSet(fillAfter, result);
      return o.out;
    } finally {
      module._free(jp);
    }
  }

  return api;
}
