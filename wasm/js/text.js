// Quaternions as text (quatkit/text.hpp): format in three notations, exact
// round trip by default, and parse any of them.  Both go through embind
// (wasm/src/embind_surface.cpp): strings and the parse outcome cross by
// value; the core reports a parse error's position in UTF-16 code units.
import { R, readQuat, choice, describe } from './validate.js';

const notations = ['sheet', 'hamilton', 'array_wxyz'];

export function text({ module, fromCore }) {
  // The core's enum values, by the names the API takes.
  const notation = notations.map((n) => module.Notation[n]);

  return {
    format(q, n, digits = 0) {
      readQuat('format', 'q', q);
      const w = R[0], x = R[1], y = R[2], z = R[3];
      const i = choice('format', 'notation', n, notations, 0);
      if (typeof digits !== 'number') throw new TypeError(`format: \`digits\` must be a number, got ${describe(digits)}`);
      if (!Number.isInteger(digits) || digits < 0 || digits > 17) {
        throw new RangeError(`format: \`digits\` must be an integer in [0, 17] (0: the shortest exact text), got ${digits}`);
      }
      return module.formatQuat(w, x, y, z, notation[i], digits);
    },
    parse(s) {
      if (typeof s !== 'string') throw new TypeError(`parse: \`text\` must be a string, got ${describe(s)}`);
      const r = module.parseQuat(s);
      if (!r.ok) throw fromCore('parse', r.error);
      return { w: r.w, x: r.x, y: r.y, z: r.z };
    },
  };
}
