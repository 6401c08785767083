// Euler angles in the 24 conventions of scipy's notation (quatkit/euler.hpp):
// "xyz" … "zyz" extrinsic (fixed axes), "XYZ" … "ZYZ" intrinsic (moving
// axes); angle n is about axis letter n, radians.  The names and their order
// come from the core (all_euler_conventions); a name not among them is
// judged by the core's parser, whose message the RangeError carries — both
// exports of wasm/src/surface.cpp (wasm/js/surface.js); the conversions themselves
// are raw exports taking the convention's index.
import { isQuat, badQuat, num, describe } from './validate.js';

export function euler({ module, raw, out, coreError, fromCore, quatResult }) {
  const fromEuler = raw('from_euler'), toEuler = raw('to_euler');
  const conventions = Object.freeze(module.eulerConventionNames().split(' '));
  const index = new Map(conventions.map((c, i) => [c, i]));

  /** The index of convention `seq`; TypeError / RangeError (the core's words) otherwise. */
  function convention(fn, caller, seq) {
    const i = index.get(seq);
    if (i !== undefined) return i;
    if (typeof seq !== 'string') throw new TypeError(`${fn}: \`seq\` must be a string such as 'xyz' (extrinsic) or 'XYZ' (intrinsic), got ${describe(seq)}`);
    const r = module.parseEulerConvention(seq, caller);
    if (r.ok) return r.index;
    throw new RangeError(`${fromCore(fn, r.error).message}, got ${describe(seq)}`);
  }

  const A = new Float64Array(3);
  return {
    eulerConventions: conventions,
    fromEuler(angles, seq) {
      if (!Array.isArray(angles) && !(ArrayBuffer.isView(angles) && !(angles instanceof DataView))) {
        throw new TypeError(`fromEuler: \`angles\` must be an array [a, b, c] (radians), got ${describe(angles)}`);
      }
      if (angles.length !== 3) throw new RangeError(`fromEuler: \`angles\` must have 3 angles, got ${angles.length}`);
      for (let i = 0; i < 3; ++i) A[i] = num('fromEuler', `angles[${i}]`, angles[i]);
      const status = fromEuler(A[0], A[1], A[2], convention('fromEuler', 1, seq));
      if (status !== 0) throw coreError('fromEuler');
      return quatResult('fromEuler');
    },
    toEuler(q, seq) {
      if (!isQuat(q)) badQuat('toEuler', 'q', q);
      const status = toEuler(q.w, q.x, q.y, q.z, convention('toEuler', 2, seq));
      if (status !== 0) throw coreError('toEuler');
      const s = out();
      return { angles: [s[0], s[1], s[2]], gimbalLock: s[3] !== 0 };
    },
  };
}
