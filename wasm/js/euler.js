// Euler angles in the 24 conventions of scipy's notation (quatkit/euler.hpp):
// "xyz" … "zyz" extrinsic (fixed axes), "XYZ" … "ZYZ" intrinsic (moving
// axes); angle n is about axis letter n, radians.  The names and their order
// come from the core (all_euler_conventions); a name not among them is
// judged by the core's parser, whose message the RangeError carries — both
// exports of wasm/src/surface.cpp (wasm/js/surface.js); the conversions themselves
// are raw exports taking the convention's index.
import { R, readQuat, readNumbers, describe, degreesOption } from './validate.js';

/**
 * The conventions' names, and `convention(fn, caller, seq)`: the index of
 * convention `seq`, or the TypeError / RangeError (the core's words, for
 * `caller` 1 from_euler or 2 to_euler) naming `fn` — for euler.js and the
 * Euler batch functions of batch.js.
 */
export function eulerConventions({ module, fromCore }) {
  const conventions = Object.freeze(module.eulerConventionNames().split(' '));
  const index = new Map(conventions.map((c, i) => [c, i]));
  function convention(fn, caller, seq) {
    const i = index.get(seq);
    if (i !== undefined) return i;
    if (typeof seq !== 'string') throw new TypeError(`${fn}: \`seq\` must be a string such as 'xyz' (extrinsic) or 'XYZ' (intrinsic), got ${describe(seq)}`);
    // The core counts bytes of UTF-8; a JS string's length is in UTF-16 units.  Every
    // non-ASCII unit is none of the letters: the core judges one '?' per unit instead.
    const r = module.parseEulerConvention(seq.replace(/[^\0-\x7f]/g, '?'), caller);
    if (r.ok) return r.index;
    throw new RangeError(`${fromCore(fn, r.error).message}, got ${describe(seq)}`);
  }
  return { conventions, convention };
}

export function euler(bridge) {
  const { raw, out, coreError, quatResult, toRadians, toDegrees } = bridge;
  const fromEuler = raw('from_euler'), toEuler = raw('to_euler');
  const { conventions, convention } = eulerConventions(bridge);

  return {
    eulerConventions: conventions,
    fromEuler(angles, seq, options) {
      readNumbers('fromEuler', 'angles', angles, 3, R, 'an array [a, b, c] (radians, or degrees with { degrees: true })', 'angles');
      let a = R[0], b = R[1], c = R[2];
      const i = convention('fromEuler', 1, seq);
      if (degreesOption('fromEuler', options)) {
        a = toRadians(a);
        b = toRadians(b);
        c = toRadians(c);
      }
      if (fromEuler(a, b, c, i) !== 0) throw coreError('fromEuler');
      return quatResult('fromEuler');
    },
    toEuler(q, seq, options) {
      readQuat('toEuler', 'q', q);
      const w = R[0], x = R[1], y = R[2], z = R[3];
      const i = convention('toEuler', 2, seq);
      const degrees = degreesOption('toEuler', options);
      if (toEuler(w, x, y, z, i) !== 0) throw coreError('toEuler');
      const s = out();
      const angles = [s[0], s[1], s[2]], gimbalLock = s[3] !== 0;
      return { angles: degrees ? angles.map((r) => toDegrees(r)) : angles, gimbalLock };
    },
  };
}
